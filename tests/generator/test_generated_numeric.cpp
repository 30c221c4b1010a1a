// Every generated function against GiNaC's evaluation of the same symbolic expression (a law's eval also as
// eval_prepared after prepare), at 1000 random points each, in double and in float.
//
// Reference: the expressions lawgen derives from the same spec (the regeneration test makes sure
// generated/ is what this spec gives), evaluated at 40 significant digits. Error measure per
// output: |generated - reference| / max(scale, 1), where the scale is the magnitude of the sum the
// value comes from (every sum evaluated as the sum of its terms' magnitudes, the terms of a
// product multiplied, denominators and function values taken as they are): the textbook bound on
// a floating-point sum's error is proportional to it, not to the (possibly cancelled) result. A
// value that is 1e-3 after cancelling terms of size 100 is held to 1e-13 of 100.
// Bounds: 1e-13 in double (about 450 ulps); 1e-4 in float (about 1700 ulps: float code rounds every
// temporary to 24 bits, and the backstepping law sums ~20 terms of size ~10).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "generated_float.hpp"
#include "generated_prepared.hpp"
#include "registry.hpp"
#include "spec/project.hpp"
#include "symbolic/evaluate.hpp"

namespace lawgen {
namespace {

constexpr int kPoints = 1000;
constexpr double kDoubleBound = 1e-13;
constexpr double kFloatBound = 1e-4;

class Sampler {
 public:
  explicit Sampler(unsigned seed) : rng_(seed) {}
  double state() { return std::uniform_real_distribution<double>(-1.5, 1.5)(rng_); }
  double param(const Parameter& p) {
    if (p.positive) return std::uniform_real_distribution<double>(0.5, 2.0)(rng_);
    double v = std::uniform_real_distribution<double>(0.05, 1.5)(rng_);
    if (!p.nonzero && std::uniform_int_distribution<int>(0, 1)(rng_)) v = -v;
    return v;
  }

 private:
  std::mt19937_64 rng_;
};

// The exact binary value of a double as a rational (GiNaC::numeric(double) would make a
// double-precision float, and CLN's float contagion would then cap the reference at 53 bits).
GiNaC::numeric exact(double v) {
  int e = 0;
  const double m = std::frexp(v, &e);
  const auto mantissa = static_cast<long long>(std::ldexp(m, 53));
  return GiNaC::numeric(mantissa) * GiNaC::ex_to<GiNaC::numeric>(GiNaC::pow(GiNaC::numeric(2), e - 53));
}

double error_of(double value, const GiNaC::numeric& ref, double scale) {
  return std::fabs(value - ref.to_double()) / std::max({std::fabs(ref.to_double()), scale, 1.0});
}

// The magnitude of the sums `e` is made of at `at` (see the header comment).
double magnitude(const GiNaC::ex& e, const GiNaC::exmap& at) {
  if (GiNaC::is_a<GiNaC::add>(e)) {
    double m = 0;
    for (const auto& term : e) m += magnitude(term, at);
    return m;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    double m = 1;
    for (const auto& factor : e) m *= magnitude(factor, at);
    return m;
  }
  if (GiNaC::is_a<GiNaC::power>(e) && e.op(1).info(GiNaC::info_flags::posint))
    return std::pow(magnitude(e.op(0), at), GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double());
  if (GiNaC::is_a<GiNaC::numeric>(e)) return std::fabs(GiNaC::ex_to<GiNaC::numeric>(e).to_double());
  if (auto it = at.find(e); it != at.end() && GiNaC::is_a<GiNaC::numeric>(it->second))
    return std::fabs(GiNaC::ex_to<GiNaC::numeric>(it->second).to_double());
  return std::fabs(evaluate_float(e, at).to_double());
}

struct Worst {
  double f64 = 0, f32 = 0;
  void add(double v64, double v32, const GiNaC::ex& e, const GiNaC::exmap& at) {
    const GiNaC::numeric ref = evaluate_float(e, at);
    const double scale = magnitude(e, at);
    f64 = std::max(f64, error_of(v64, ref, scale));
    f32 = std::max(f32, error_of(v32, ref, scale));
  }
};

// The spec whose generated folder this binary was compiled against (see CMakeLists.txt).
std::unique_ptr<Project> project() { return load_project(LAWGEN_NUMERIC_SPEC, Overrides{}); }

TEST(GeneratedNumeric, RegistryMatchesProject) {
  auto p = project();
  ASSERT_EQ(lawgen_generated::kPlants.size(), p->plants.size());
  ASSERT_EQ(lawgen_generated::kLaws.size(), p->laws.size());
}

TEST(GeneratedNumeric, PlantsMatchGinac) {
  auto proj = project();
  Sampler s(1);
  for (size_t k = 0; k < lawgen_generated::kPlants.size(); ++k) {
    const auto& info = *lawgen_generated::kPlants[k];
    const Plant* plant = proj->find_plant(info.name);
    ASSERT_NE(plant, nullptr) << info.name;
    Worst worst;
    for (int n = 0; n < kPoints; ++n) {
      std::vector<double> x, u, prm;
      GiNaC::exmap at;
      for (const auto& sym : plant->state) at[sym] = exact(x.emplace_back(s.state()));
      for (const auto& sym : plant->input) at[sym] = exact(u.emplace_back(s.state()));
      for (const auto& p : plant->params) at[p.symbol] = exact(prm.emplace_back(s.param(p)));
      std::vector<double> out(x.size());
      info.rhs(x.data(), u.data(), prm.data(), out.data());
      std::vector<float> xf(x.begin(), x.end()), uf(u.begin(), u.end()), pf(prm.begin(), prm.end()), of(x.size());
      kPlantsF32[k].rhs(xf.data(), uf.data(), pf.data(), of.data());
      for (size_t i = 0; i < plant->rhs.size(); ++i) worst.add(out[i], of[i], plant->rhs[i], at);
    }
    EXPECT_LE(worst.f64, kDoubleBound) << info.name;
    EXPECT_LE(worst.f32, kFloatBound) << info.name;
    std::printf("[ numeric  ] plant %-24s worst error double %.2e, float %.2e over %d points\n", info.name,
                worst.f64, worst.f32, kPoints);
  }
}

TEST(GeneratedNumeric, LawsMatchGinac) {
  auto proj = project();
  Sampler s(2);
  for (size_t k = 0; k < lawgen_generated::kLaws.size(); ++k) {
    const auto& info = *lawgen_generated::kLaws[k];
    const Law* law = nullptr;
    for (const auto& l : proj->laws)
      if (l.qualified_name() == info.name) law = &l;
    ASSERT_NE(law, nullptr) << info.name;
    const Plant& plant = *law->plant;
    Worst worst;
    for (int n = 0; n < kPoints; ++n) {
      std::vector<double> x, xc, prm;
      GiNaC::exmap at;
      for (const auto& sym : plant.state) at[sym] = exact(x.emplace_back(s.state()));
      for (const auto& sym : law->ctrl_state) at[sym] = exact(xc.emplace_back(s.state()));
      for (const auto& p : plant.params) at[p.symbol] = exact(prm.emplace_back(s.param(p)));
      for (const auto& p : law->params) at[p.symbol] = exact(prm.emplace_back(s.param(p)));
      std::vector<double> u(plant.input.size()), xcd(xc.size() + 1), mon(law->monitors.size() + 1);
      info.eval(x.data(), xc.data(), prm.data(), u.data(), xcd.data());
      info.monitors(x.data(), xc.data(), prm.data(), mon.data());
      std::vector<float> xf(x.begin(), x.end()), xcf(xc.begin(), xc.end()), pf(prm.begin(), prm.end());
      std::vector<float> uf(u.size()), xcdf(xcd.size()), monf(mon.size());
      kLawsF32[k].eval(xf.data(), xcf.data(), pf.data(), uf.data(), xcdf.data());
      kLawsF32[k].monitors(xf.data(), xcf.data(), pf.data(), monf.data());
      for (size_t i = 0; i < law->output.size(); ++i) worst.add(u[i], uf[i], law->output[i], at);
      for (size_t i = 0; i < law->ctrl_rhs.size(); ++i) worst.add(xcd[i], xcdf[i], law->ctrl_rhs[i], at);
      // eval_prepared after prepare: the same outputs, held to the same bounds.
      const auto& pd = kLawsPrepared<double>[k];
      const auto& pfl = kLawsPrepared<float>[k];
      std::vector<double> coeffs(static_cast<size_t>(pd.num_coeffs) + 1);
      std::vector<float> coeffsf(coeffs.size());
      pd.prepare(prm.data(), coeffs.data());
      pfl.prepare(pf.data(), coeffsf.data());
      pd.eval_prepared(x.data(), xc.data(), prm.data(), coeffs.data(), u.data(), xcd.data());
      pfl.eval_prepared(xf.data(), xcf.data(), pf.data(), coeffsf.data(), uf.data(), xcdf.data());
      for (size_t i = 0; i < law->output.size(); ++i) worst.add(u[i], uf[i], law->output[i], at);
      for (size_t i = 0; i < law->ctrl_rhs.size(); ++i) worst.add(xcd[i], xcdf[i], law->ctrl_rhs[i], at);
      for (size_t i = 0; i < law->monitors.size(); ++i)
        worst.add(mon[i], monf[i], law->monitors[i].value, at);
      std::vector<double> c0(xc.size() + 1);
      std::vector<float> c0f(c0.size());
      info.ctrl_init(prm.data(), c0.data());
      kLawsF32[k].ctrl_init(pf.data(), c0f.data());
      for (size_t i = 0; i < law->ctrl_init_expr.size(); ++i)
        worst.add(c0[i], c0f[i], law->ctrl_init_expr[i], at);
    }
    EXPECT_LE(worst.f64, kDoubleBound) << info.name;
    EXPECT_LE(worst.f32, kFloatBound) << info.name;
    std::printf("[ numeric  ] law   %-24s worst error double %.2e, float %.2e over %d points\n", info.name,
                worst.f64, worst.f32, kPoints);
  }
}

TEST(GeneratedNumeric, DesignMapsMatchGinacAndInvertEachOther) {
  auto proj = project();
  Sampler s(3);
  for (size_t k = 0; k < lawgen_generated::kDesignMaps.size(); ++k) {
    const auto& info = *lawgen_generated::kDesignMaps[k];
    const Law* law = nullptr;
    for (const auto& l : proj->laws)
      if (l.qualified_name() == info.law->name) law = &l;
    ASSERT_NE(law, nullptr) << info.law->name;
    ASSERT_NE(law->true_plant, nullptr);
    const Plant& plant = *law->true_plant;
    double worst = 0, roundtrip = 0;
    for (int n = 0; n < kPoints; ++n) {
      std::vector<double> x, prm;
      GiNaC::exmap at;
      for (const auto& sym : plant.state) at[sym] = exact(x.emplace_back(s.state()));
      for (const auto& p : plant.params) at[p.symbol] = exact(prm.emplace_back(s.param(p)));
      std::vector<double> z(law->plant->state.size()), back(x.size());
      info.design_from_plant(x.data(), prm.data(), z.data());
      info.plant_from_design(z.data(), prm.data(), back.data());
      for (size_t i = 0; i < z.size(); ++i) worst = std::max(worst, error_of(z[i], evaluate_float(law->design_from_plant[i], at), magnitude(law->design_from_plant[i], at)));
      for (size_t i = 0; i < x.size(); ++i) roundtrip = std::max(roundtrip, std::fabs(back[i] - x[i]) / std::max(std::fabs(x[i]), 1.0));
    }
    EXPECT_LE(worst, kDoubleBound) << info.law->name;
    EXPECT_LE(roundtrip, kDoubleBound) << info.law->name << ": plant -> design -> plant is not the identity";
    std::printf("[ numeric  ] map   %-24s worst error %.2e, round trip %.2e over %d points\n", info.law->name, worst,
                roundtrip, kPoints);
  }
}

}  // namespace
}  // namespace lawgen
