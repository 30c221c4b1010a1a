// The flat-output design (recipes/flat_backstepping.toml) on the true PVTOL: what issue #5 asks
// of a stabilizing law, asserted as invariants of whole runs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "pvtol_cases.hpp"

namespace {

using namespace pvtol_cases;
using lawgen_generated::LawInfo;

TEST(PvtolFlat, EveryThesisInitialConditionSettlesWithinThirtySecondsForAnyEpsAndG) {
  for (const Ic& ic : kThesisIcs)
    for (double eps : {0.01, 0.1, 0.5, 1.0})
      for (double g : {1.0, 9.81}) {
        const lawsim::Summary s = lawgen_test::simulate(flat_run(ic, eps, g));
        SCOPED_TRACE(std::string("fig. ") + ic.figure + " eps " + std::to_string(eps) + " g " + std::to_string(g));
        EXPECT_TRUE(s.settled) << "final |x| = " << s.final_state_norm;
        ASSERT_TRUE(s.settling_time.has_value());
        EXPECT_LT(*s.settling_time, 30.0);
        EXPECT_LT(s.max_abs_state(4), kHalfPi) << "theta left (-pi/2, pi/2)";
      }
}

// The sliding-mode designs on the same flat outputs: sign and super-twisting switch, so they run
// as on hardware, sampled at 1 kHz; the boundary-layer law is continuous and runs under dopri5.
struct SlidingCase {
  const char* law;
  lawsim::Method method;
};

class PvtolFlatSliding : public ::testing::TestWithParam<SlidingCase> {};

TEST_P(PvtolFlatSliding, EveryThesisInitialConditionSettlesWithinThirtySecondsForAnyEpsAndG) {
  for (const Ic& ic : kThesisIcs)
    for (double eps : {0.01, 0.1, 0.5, 1.0})
      for (double g : {1.0, 9.81}) {
        auto r = flat_run(ic, eps, g, GetParam().law);
        r.options.method = GetParam().method;
        r.options.sample_rate = 1000;
        const lawsim::Summary s = lawgen_test::simulate(r);
        SCOPED_TRACE(std::string(GetParam().law) + " fig. " + ic.figure + " eps " + std::to_string(eps) + " g " +
                     std::to_string(g));
        EXPECT_TRUE(s.settled) << "final |x| = " << s.final_state_norm;
        ASSERT_TRUE(s.settling_time.has_value());
        EXPECT_LT(*s.settling_time, 30.0);
        EXPECT_LT(s.max_abs_state(4), kHalfPi) << "theta left (-pi/2, pi/2)";
      }
}

INSTANTIATE_TEST_SUITE_P(Laws, PvtolFlatSliding,
                         ::testing::Values(SlidingCase{"pvtol.flat_smc", lawsim::Method::kSampled},
                                           SlidingCase{"pvtol.flat_smc_bl", lawsim::Method::kDopri5},
                                           SlidingCase{"pvtol.flat_sta", lawsim::Method::kSampled}),
                         [](const ::testing::TestParamInfo<SlidingCase>& i) {
                           std::string n = i.param.law;
                           return n.substr(n.find('.') + 1);
                         });

// Robustness of every flat design, each run by the method of its nominal test above (the
// switching laws sampled at 1 kHz, as on hardware).
class PvtolFlatRobust : public ::testing::TestWithParam<SlidingCase> {
 protected:
  lawgen_test::Run<LawInfo> run(const Ic& ic, double eps, double g) const {
    auto r = flat_run(ic, eps, g, GetParam().law);
    r.options.method = GetParam().method;
    r.options.sample_rate = 1000;
    return r;
  }
};

TEST_P(PvtolFlatRobust, SettlesWithTwentyPercentEpsMismatchBetweenLawAndAircraft) {
  for (const Ic& ic : kThesisIcs)
    for (double mismatch : {0.8, 1.2})
      for (double g : {1.0, 9.81}) {
        auto r = run(ic, 0.1, g);
        r.plant_set["eps"] = 0.1 * mismatch;
        const lawsim::Summary s = lawgen_test::simulate(r);
        SCOPED_TRACE(std::string("fig. ") + ic.figure + " eps_plant/eps_law " + std::to_string(mismatch) + " g " +
                     std::to_string(g));
        EXPECT_TRUE(s.settled) << "final |x| = " << s.final_state_norm;
        EXPECT_LT(s.max_abs_state(4), kHalfPi);
      }
}

TEST_P(PvtolFlatRobust, SettlesUnderSampledDataControlAtOneHundredHertzAndOneKilohertz) {
  for (const Ic& ic : kThesisIcs)
    for (double rate : {100.0, 1000.0}) {
      auto r = run(ic, 0.1, 9.81);
      r.options.method = lawsim::Method::kSampled;
      r.options.sample_rate = rate;
      const lawsim::Summary s = lawgen_test::simulate(r);
      SCOPED_TRACE(std::string("fig. ") + ic.figure + " at " + std::to_string(rate) + " Hz");
      EXPECT_TRUE(s.settled) << "final |x| = " << s.final_state_norm;
    }
}

TEST_P(PvtolFlatRobust, BoundedDisturbancesLeaveABoundedSmallError) {
  // d(t) = 0.1 sin(t): matched (on omega', the channel of u2) and unmatched (on vx'). The laws
  // have no integral action, so the state does not settle to 0; it must stay bounded and near it.
  for (int channel : {5, 1})
    for (const Ic& ic : kThesisIcs) {
      auto r = run(ic, 0.1, 9.81);
      r.disturbance = [channel](double t, const double*, double* d) {
        for (int i = 0; i < 6; ++i) d[i] = 0;
        d[channel] = 0.1 * std::sin(t);
      };
      const lawsim::Summary s = lawgen_test::simulate(r);
      SCOPED_TRACE(std::string("fig. ") + ic.figure + (channel == 5 ? " matched" : " unmatched"));
      EXPECT_FALSE(s.diverged());
      EXPECT_LT(s.final_state_norm, 0.5);
      EXPECT_LT(s.max_abs_state(4), kHalfPi);
    }
}

INSTANTIATE_TEST_SUITE_P(Laws, PvtolFlatRobust,
                         ::testing::Values(SlidingCase{"pvtol.flat_bs", lawsim::Method::kDopri5},
                                           SlidingCase{"pvtol.flat_smc", lawsim::Method::kSampled},
                                           SlidingCase{"pvtol.flat_smc_bl", lawsim::Method::kDopri5},
                                           SlidingCase{"pvtol.flat_sta", lawsim::Method::kSampled},
                                           SlidingCase{"pvtol.flat_asmc", lawsim::Method::kSampled}),
                         [](const ::testing::TestParamInfo<SlidingCase>& i) {
                           std::string n = i.param.law;
                           return n.substr(n.find('.') + 1);
                         });

TEST(PvtolFlat, NoNanOrInfAtAndNearZeroThrust) {
  // The decoupling matrix is singular at ubar = 0; each flat law shifts it to
  // ubar + delta*sign_nz(ubar) in every denominator. At ubar = 0 exactly, at +-1e-300 and +-1e-9,
  // from random states (and random other controller states), every output is finite.
  for (const char* name : {"pvtol.flat_bs", "pvtol.flat_smc", "pvtol.flat_smc_bl", "pvtol.flat_sta", "pvtol.flat_asmc"}) {
    SCOPED_TRACE(name);
    const LawInfo& law = law_named(name);
    const std::vector<std::string> ctrl_names(law.ctrl_state_names, law.ctrl_state_names + law.num_ctrl_states);
    const auto ubar_at = std::find(ctrl_names.begin(), ctrl_names.end(), "ubar") - ctrl_names.begin();
    ASSERT_LT(ubar_at, law.num_ctrl_states) << "no controller state ubar";
    std::vector<double> p(law.param_defaults, law.param_defaults + law.num_params);
    std::vector<double> c(static_cast<size_t>(law.num_ctrl_states)), dc(c.size()), m(static_cast<size_t>(law.num_monitors));
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> d(-2, 2);
    for (double ubar : {0.0, 1e-300, -1e-300, 1e-9, -1e-9, 1e-3, -1e-3}) {
      for (int n = 0; n < 200; ++n) {
        double x[6], u[2];
        for (double& xi : x) xi = d(rng);
        for (double& ci : c) ci = d(rng);
        c[static_cast<size_t>(ubar_at)] = ubar;
        law.eval(x, c.data(), p.data(), u, dc.data());
        law.monitors(x, c.data(), p.data(), m.data());
        for (double v : {u[0], u[1]}) ASSERT_TRUE(std::isfinite(v)) << "ubar = " << ubar;
        for (double v : dc) ASSERT_TRUE(std::isfinite(v)) << "ubar = " << ubar;
        for (double v : m) ASSERT_TRUE(std::isfinite(v)) << "ubar = " << ubar;
      }
    }
  }
}

TEST(PvtolFlat, StartingAtZeroThrustStaysFinite) {
  // Started on the singular set (ubar(0) = 0, not the hover value) the run stays finite; what it
  // does is reported, not assumed: it either settles or at least does not diverge.
  auto r = flat_run(kThesisIcs[0], 0.1, 9.81);
  r.c0 = {0, 0};  // instead of ctrl_init's hover thrust
  const lawsim::Summary s = lawgen_test::simulate(r);
  EXPECT_FALSE(s.diverged());
  EXPECT_TRUE(std::isfinite(s.final_state_norm));
}

}  // namespace
