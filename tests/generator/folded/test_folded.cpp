// `lawgen generate --fold`: the PVTOL laws generated with every gain of flat_bs and the plant's g
// folded into the code (namespace `folded`, built by tests/generator/CMakeLists.txt) against the
// shipped, fully parametric flat_bs (generated/pvtol/laws/flat_bs.hpp).
//
// What folding promises: the same law at the folded values (to rounding: the folded constants
// are computed exactly, the parametric code rounds c1*c2 at run time), params entries that are
// not read, kFixed on exactly the folded parameters, a new fingerprint, and fewer operations.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <regex>
#include <string>

#include "folded_text.hpp"
#include "folded/pvtol/laws/flat_bs.hpp"
#include "pvtol/laws/flat_bs.hpp"

namespace {

namespace shipped = lawgen_generated::pvtol_flat_bs;
namespace folded = ::folded::pvtol_flat_bs;

static_assert(shipped::kNumParams == folded::kNumParams, "folding keeps every params[] entry and index");
static_assert(LAWGEN_GENERATED_PVTOL_FLAT_BS_FINGERPRINT != FOLDED_PVTOL_FLAT_BS_FINGERPRINT,
              "a folded generation is another generation");

// The names --fold flat_bs.* and --fold g select.
bool is_folded_name(const std::string& name) { return name != "m" && name != "J" && name != "eps"; }

// "/// Total ops: N" of eval, the first function of a law header.
long eval_ops(const std::string& header) {
  std::ifstream in(header);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(R"(/// Total ops: (\d+)\ntemplate <typename Scalar>\ninline void eval\()")))
    return -1;
  return std::stol(m[1]);
}

TEST(Fold, FoldedLawEqualsTheParametricOneAtItsValuesAndReadsNoFoldedEntry) {
  double params[shipped::kNumParams];
  shipped::param_defaults(params);
  // What the folded law must not read: a NaN there would reach every output.
  double poisoned[shipped::kNumParams];
  for (int i = 0; i < shipped::kNumParams; ++i)
    poisoned[i] = is_folded_name(folded::kParamNames[i]) ? std::numeric_limits<double>::quiet_NaN() : params[i];

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-2.0, 2.0);
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    double x[6], c[2];
    for (double& v : x) v = d(rng);
    c[0] = 1.0 + 0.5 * d(rng);  // the thrust away from its singular value 0
    c[1] = d(rng);
    double u0[2], cd0[2], u1[2], cd1[2];
    shipped::eval(x, c, params, u0, cd0);
    folded::eval(x, c, poisoned, u1, cd1);
    for (int i = 0; i < 2; ++i) {
      ASSERT_TRUE(std::isfinite(u1[i]) && std::isfinite(cd1[i])) << "the folded law read a folded entry";
      worst = std::max({worst, std::abs(u1[i] - u0[i]) / std::max(1.0, std::abs(u0[i])),
                        std::abs(cd1[i] - cd0[i]) / std::max(1.0, std::abs(cd0[i]))});
    }
    double m0[shipped::kNumMonitors], m1[shipped::kNumMonitors];
    shipped::monitors(x, c, params, m0);
    folded::monitors(x, c, poisoned, m1);
    for (int i = 0; i < shipped::kNumMonitors; ++i) worst = std::max(worst, std::abs(m1[i] - m0[i]) / std::max(1.0, std::abs(m0[i])));
  }
  EXPECT_LT(worst, 1e-12) << "folding changed the law beyond rounding";

  double init0[2], init1[2];
  shipped::ctrl_init(params, init0);
  folded::ctrl_init(poisoned, init1);
  EXPECT_EQ(init0[0], init1[0]) << "ctrl_init starts the thrust at the folded g";
  EXPECT_EQ(init0[1], init1[1]);
}

TEST(Fold, ExactlyTheFoldedParametersAreMarkedFixed) {
  using Constraint = ::folded::ParamConstraint;
  for (int i = 0; i < folded::kNumParams; ++i) {
    const std::string name = folded::kParamNames[i];
    EXPECT_EQ(folded::kParamConstraints[i] == Constraint::kFixed, is_folded_name(name)) << name;
    EXPECT_EQ(folded::kParamDefaults[i], shipped::kParamDefaults[i]) << name;
  }
}

TEST(Fold, FoldingTheGainsRemovesTheirArithmetic) {
  const long parametric = eval_ops(LAWGEN_SHIPPED_FLAT_BS);
  const long fixed = eval_ops(LAWGEN_FOLDED_FLAT_BS);
  ASSERT_GT(parametric, 0);
  ASSERT_GT(fixed, 0);
  std::printf("flat_bs eval: %ld ops parametric, %ld with its gains and g folded\n", parametric, fixed);
  // The gain-only products (c1*c2, c3*(c1*c2 + 1), ...) are over a third of the parametric law
  // (117 ops, 67 folded, when this test was written).
  EXPECT_LE(fixed * 3, parametric * 2);

  // The README and docs/embedding.md quote both counts.
  const std::string readme = testtext::folded_text(LAWGEN_README), embedding = testtext::folded_text(LAWGEN_EMBEDDING_DOC);
  const std::string claim = "whose `eval` has " + std::to_string(fixed) + " operations instead of " + std::to_string(parametric);
  EXPECT_NE(readme.find(claim), std::string::npos) << "README.md does not say \"" << claim << "\"";
  EXPECT_NE(embedding.find("Total ops: " + std::to_string(fixed)), std::string::npos) << "docs/embedding.md";
  EXPECT_NE(embedding.find("(" + std::to_string(parametric) + " operations with every parameter at run time"),
            std::string::npos)
      << "docs/embedding.md";
}

}  // namespace
