// The C++ generation called from C (extern_c_host.c, compiled as C99) through its extern "C"
// entry points (extern_c_entry_points.cpp): the same numbers as the templates' double
// instantiation, bit for bit, at random states.
#include <gtest/gtest.h>

#include <random>

#include "extern_c_host.h"
#include "registry.hpp"

namespace {

namespace law = lawgen_generated::pvtol_flat_bs;
namespace plant = lawgen_generated::pvtol;

TEST(ExternC, ACHostGetsWhatTheTemplatesCompute) {
  static_assert(law::kNumParams == 13, "extern_c_host.c sizes its params for pvtol.flat_bs");
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    double x[plant::kNumStates], u[plant::kNumInputs];
    for (double& v : x) v = d(rng);
    for (double& v : u) v = d(rng);
    double params[law::kNumParams], c[law::kNumCtrlStates], want_u[law::kNumInputs], want_c_dot[law::kNumCtrlStates];
    law::param_defaults(params);
    law::ctrl_init(params, c);
    law::eval(x, c, params, want_u, want_c_dot);
    double got_u[law::kNumInputs], got_c[law::kNumCtrlStates], got_c_dot[law::kNumCtrlStates];
    host_flat_bs(x, got_u, got_c, got_c_dot);
    for (int i = 0; i < law::kNumInputs; ++i) EXPECT_EQ(got_u[i], want_u[i]) << "input " << i;
    for (int i = 0; i < law::kNumCtrlStates; ++i) {
      EXPECT_EQ(got_c[i], c[i]) << "ctrl " << i;
      EXPECT_EQ(got_c_dot[i], want_c_dot[i]) << "ctrl_dot " << i;
    }
    double want_dot[plant::kNumStates], got_dot[plant::kNumStates];
    plant::rhs(x, u, params, want_dot);
    host_pvtol_rhs(x, u, got_dot);
    for (int i = 0; i < plant::kNumStates; ++i) EXPECT_EQ(got_dot[i], want_dot[i]) << "state_dot " << i;
  }
}

}  // namespace
