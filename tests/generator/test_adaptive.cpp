// Certainty-equivalence adaptation (laws/adaptive.hpp, step kinds unknown and adaptive): exact
// answers on small loops, the PVTOL offset design against a hand derivation, and bad recipes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "check/identity.hpp"
#include "laws/adaptive.hpp"
#include "spec/project.hpp"
#include "symbolic/functions.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {
namespace {

using GiNaC::ex;
namespace fs = std::filesystem;

// The unknown theta, its estimate and the adaptation gain of the small loops below.
const GiNaC::realsymbol th("th"), th_hat("th_hat"), gamma_("gamma");

AdaptationProblem one_surface(std::vector<ex> states, std::vector<ex> true_field, const ex& s, const ex& target) {
  return {std::move(states), std::move(true_field), {s}, {target}, th, th_hat, gamma_};
}

// x' = v + theta, v' = u on the true plant; designed with theta_hat for theta: on the model
// s = lambda x + v has s' = lambda (v + theta_hat) + u, and u = -lambda (v + theta_hat) - k s
// gives s' = -k s. On the true loop s' = -k s + lambda (theta - theta_hat).
TEST(Adapt, DoubleIntegratorWithAnUnknownDrift) {
  GiNaC::realsymbol x("x"), v("v"), lambda("lambda"), k("k");
  const ex s = lambda * x + v;
  const ex u = -lambda * (v + th_hat) - k * s;
  const AdaptationDesign d = adapt(one_surface({x, v}, {v + th, u}, s, -k * s));
  ASSERT_TRUE(d.holds()) << d.rate.witness;
  EXPECT_TRUE(check_identity(d.regressor[0], lambda).holds) << d.regressor[0];
  EXPECT_TRUE(check_identity(d.estimate_rhs, gamma_ * lambda * s).holds) << d.estimate_rhs;
  EXPECT_TRUE(check_identity(d.claimed_rate, -k * s * s).holds);
  EXPECT_EQ(d.rate.method, IdentityMethod::Expansion);
}

TEST(Adapt, ASurfaceThatUsesTheEstimateBreaksTheIdentity) {
  // s = x + v - theta_hat: once theta_hat moves, s' gains -theta_hat', which the estimate law
  // does not cancel (tuning functions would). The check must see it.
  GiNaC::realsymbol x("x"), v("v"), k("k");
  const ex s = x + v - th_hat;
  // With theta_hat held: s' = -k s + (theta - theta_hat).
  const AdaptationDesign d = adapt(one_surface({x, v}, {v, -v - k * s + th - th_hat}, s, -k * s));
  EXPECT_TRUE(d.surface_rate[0].holds);
  EXPECT_FALSE(d.rate.holds);
  EXPECT_FALSE(d.holds());
}

TEST(Adapt, AnUnknownThatEntersNonlinearlyIsRefused) {
  GiNaC::realsymbol x("x"), k("k");
  EXPECT_THROW(adapt(one_surface({x}, {-k * x + th * th - th_hat * th_hat}, x, -k * x)), std::invalid_argument);
}

const Law& law_named(const Project& p, const std::string& qualified) {
  for (const auto& l : p.laws)
    if (l.qualified_name() == qualified) return l;
  throw std::invalid_argument("no law " + qualified);
}

TEST(PvtolOffset, EstimateLawIsTheHandDerivedOne) {
  // By hand (recipes/flat_asmc.toml's comment): with ubar = u1 - eps omega^2 extended twice, the
  // flat outputs' fourth derivatives are v1 - ubar cos(theta) b and v2 - ubar sin(theta) b, so
  // phi = -ubar (cos theta, sin theta) and b_hat' = gamma (sx phi_x + sy phi_y), with
  //   sx = lambda^3 xb + 3 lambda^2 xb' + 3 lambda xb'' + xb''',  xb = x - eps sin(theta),
  //   xb' = vx - eps omega cos(theta), xb'' = -ubar sin(theta), xb''' = -ubard sin(theta) - ubar omega cos(theta)
  // and sy likewise with yb = y + eps (cos(theta) - 1).
  const auto project = load_project(LAWGEN_EXAMPLES_DIR "/pvtol/pvtol.toml", Overrides{});
  const Law& law = law_named(*project, "pvtol.flat_asmc");
  std::map<std::string, ex> sym;
  for (const auto& s : law.plant->state) sym[s.get_name()] = s;
  for (const auto& s : law.ctrl_state) sym[s.get_name()] = s;
  for (const auto& p : law.plant->params) sym[p.name] = p.symbol;
  for (const auto& p : law.params) sym[p.name] = p.symbol;
  const ex th = sym.at("theta"), om = sym.at("omega"), eps = sym.at("eps"), g = sym.at("g");
  const ex ub = sym.at("ubar"), ubd = sym.at("ubard"), l = sym.at("lambda");
  const ex xb = sym.at("x") - eps * GiNaC::sin(th), xb1 = sym.at("vx") - eps * om * GiNaC::cos(th);
  const ex xb2 = -ub * GiNaC::sin(th), xb3 = -ubd * GiNaC::sin(th) - ub * om * GiNaC::cos(th);
  const ex yb = sym.at("y") + eps * (GiNaC::cos(th) - 1), yb1 = sym.at("vy") - eps * om * GiNaC::sin(th);
  const ex yb2 = ub * GiNaC::cos(th) - g, yb3 = ubd * GiNaC::cos(th) - ub * om * GiNaC::sin(th);
  const ex sx = l * l * l * xb + 3 * l * l * xb1 + 3 * l * xb2 + xb3;
  const ex sy = l * l * l * yb + 3 * l * l * yb1 + 3 * l * yb2 + yb3;
  const ex expected = sym.at("gamma") * (-sx * ub * GiNaC::cos(th) - sy * ub * GiNaC::sin(th));
  size_t i = 0;
  while (i < law.ctrl_state.size() && law.ctrl_state[i].get_name() != "b_hat") ++i;
  ASSERT_LT(i, law.ctrl_state.size()) << "b_hat is not a controller state";
  const IdentityResult r = check_identity(law.ctrl_rhs[i], expected);
  EXPECT_TRUE(r.holds) << r.witness;
  EXPECT_EQ(law.ctrl_init[i], 0.0);
  // The law never sees the unknown itself.
  for (const auto& u : law.output) {
    for_each_node(u, [](const ex& e) {
      if (GiNaC::is_a<GiNaC::symbol>(e)) {
        EXPECT_NE(GiNaC::ex_to<GiNaC::symbol>(e).get_name(), "b");
      }
    });
  }
}

// A bad recipe on the mass of specs/base.toml: the message names the recipe, the key and the
// problem.
struct BadRecipe {
  std::string name, steps, key, problem;
};

class AdaptiveBadRecipe : public ::testing::TestWithParam<BadRecipe> {};

const std::string kUnknown = R"([[step]]
kind = "unknown"
name = "offset"
unknown = "b"
estimate = "b_hat"
[step.inputs]
u = "u + b"
)";
const std::string kSliding = R"([[step]]
kind = "sliding_mode"
name = "s"
chain = ["q", "v"]
lambda = "1"
input = "u"
reaching = "sign"
gains = ["1", "1"]
)";
const std::string kAdapt = R"([[step]]
kind = "adaptive"
name = "adapt"
surfaces = ["s"]
gain = "1"
)";

TEST_P(AdaptiveBadRecipe, NamesRecipeKeyAndProblem) {
  const BadRecipe& c = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("lawgen_adaptive_" + c.name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ifstream base(LAWGEN_TEST_SPECS_DIR "/base.toml");
    std::ofstream spec(dir / "plant.toml");
    spec << base.rdbuf() << "\n[laws]\nrecipes = [\"r.toml\"]\n";
    std::ofstream(dir / "r.toml") << "[law]\nname = \"a\"\n\n[model]\nplant = \"mass\"\n\n" << c.steps;
  }
  try {
    load_project((dir / "plant.toml").string(), Overrides{});
    ADD_FAILURE() << "accepted";
  } catch (const SpecError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("r.toml:"), std::string::npos) << m;
    EXPECT_NE(m.find(c.key), std::string::npos) << m;
    EXPECT_NE(m.find(c.problem), std::string::npos) << m;
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, AdaptiveBadRecipe,
    ::testing::Values(
        BadRecipe{"never_adapted", kUnknown + kSliding, "step", "is never adapted"},
        BadRecipe{"no_unknown", kSliding + kAdapt, "step[1].kind", "no unknown to adapt"},
        BadRecipe{"not_first",
                  "[[step]]\nkind = \"inputs\"\nname = \"w\"\nnew = [\"w\"]\n[step.define]\nu = \"2*w\"\n\n" + kUnknown,
                  "step[1].kind", "before any step transforms the plant"},
        BadRecipe{"not_involved", "[[step]]\nkind = \"unknown\"\nname = \"o\"\nunknown = \"b\"\nestimate = \"b_hat\"\n"
                                  "[step.inputs]\nu = \"2*u\"\n",
                  "step[0].inputs.u", "does not involve the unknown"},
        BadRecipe{"not_an_input", "[[step]]\nkind = \"unknown\"\nname = \"o\"\nunknown = \"b\"\nestimate = \"b_hat\"\n"
                                  "[step.inputs]\nq = \"q + b\"\n",
                  "step[0].inputs.q", "not an input"},
        BadRecipe{"not_sliding", kUnknown + kSliding + "[[step]]\nkind = \"adaptive\"\nname = \"ad\"\nsurfaces = [\"q\"]\ngain = \"1\"\n",
                  "step[2].surfaces", "not a sliding_mode step"},
        BadRecipe{"zero_gain", kUnknown + kSliding + "[[step]]\nkind = \"adaptive\"\nname = \"ad\"\nsurfaces = [\"s\"]\ngain = \"0\"\n",
                  "step[2].gain", "must be positive"},
        BadRecipe{"not_last", kUnknown + kSliding + kAdapt + "[[step]]\nkind = \"define\"\nname = \"d\"\n[step.define]\nz = \"q\"\n",
                  "step[3].kind", "must be the recipe's last"},
        BadRecipe{"nonlinear", "[[step]]\nkind = \"unknown\"\nname = \"o\"\nunknown = \"b\"\nestimate = \"b_hat\"\n"
                               "[step.inputs]\nu = \"u + b^2\"\n\n" + kSliding + kAdapt,
                  "step[2].surfaces", "does not enter the loop affinely"}),
    [](const ::testing::TestParamInfo<BadRecipe>& i) { return i.param.name; });

}  // namespace
}  // namespace lawgen
