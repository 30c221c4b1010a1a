// The C99 generation (generated/c99, lawgen generate --lang c99) computes exactly what the C++
// templates of the same spec compute: every plant, law, monitor, ctrl_init and design map of the
// PVTOL set, in double and in float, bit for bit at random points (NaN where the C++ gives NaN).
// Both come from one expression graph; what differs is the dialect (literals, libm names, the
// scalar), and that must not change a single rounding: C's (float)(1.0/3.0) is C++'s
// Scalar(1.0/3.0), sinf is what std::sin(float) calls. The C functions are compiled as C99
// (c99_entry_points.c, which defines LAWGEN_GENERATED_C_API empty to get linkable definitions);
// their prototypes are declared here from the registry's X-macros.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "registry.hpp"

#define C_FN(ns, fn) lawgen_generated_##ns##_##fn
#define DECLARE_PLANT(ns)                                                                      \
  void C_FN(ns, rhs)(const double*, const double*, const double*, double*);                    \
  void C_FN(ns, rhsf)(const float*, const float*, const float*, float*);
#define DECLARE_LAW(ns)                                                                        \
  void C_FN(ns, eval)(const double*, const double*, const double*, double*, double*);          \
  void C_FN(ns, evalf)(const float*, const float*, const float*, float*, float*);              \
  void C_FN(ns, monitors)(const double*, const double*, const double*, double*);               \
  void C_FN(ns, monitorsf)(const float*, const float*, const float*, float*);                  \
  void C_FN(ns, ctrl_init)(const double*, double*);                                            \
  void C_FN(ns, ctrl_initf)(const float*, float*);                                             \
  void C_FN(ns, param_defaults)(double*);                                                      \
  void C_FN(ns, param_defaultsf)(float*);
#define DECLARE_MAPS(ns)                                                                       \
  void C_FN(ns, design_state_from_plant)(const double*, const double*, double*);               \
  void C_FN(ns, design_state_from_plantf)(const float*, const float*, float*);                 \
  void C_FN(ns, plant_state_from_design)(const double*, const double*, double*);               \
  void C_FN(ns, plant_state_from_designf)(const float*, const float*, float*);
extern "C" {
LAWGEN_GENERATED_PLANTS(DECLARE_PLANT)
LAWGEN_GENERATED_LAWS(DECLARE_LAW)
LAWGEN_GENERATED_DESIGN_MAPS(DECLARE_MAPS)
}

namespace {

constexpr int kPoints = 200;

template <typename Scalar>
std::vector<Scalar> random_values(std::mt19937_64& rng, int n, double lo, double hi) {
  std::vector<Scalar> v(static_cast<size_t>(n) + 1);  // +1: a zero-length array is still an address
  for (auto& x : v) x = static_cast<Scalar>(std::uniform_real_distribution<double>(lo, hi)(rng));
  return v;
}

template <typename Scalar>
bool same(const std::vector<Scalar>& a, const std::vector<Scalar>& b) {
  for (size_t i = 0; i < a.size(); ++i)
    if (!(std::isnan(a[i]) && std::isnan(b[i])) && std::memcmp(&a[i], &b[i], sizeof(Scalar)) != 0) return false;
  return true;
}

// The generated functions' signatures: (inputs..., outputs...), caller-owned arrays.
template <typename S>
using Arrays = std::vector<std::vector<S>>;
template <typename S>
void call(void (*fn)(const S*, S*), Arrays<S>& in, Arrays<S>& out) { fn(in[0].data(), out[0].data()); }
template <typename S>
void call(void (*fn)(const S*, const S*, S*), Arrays<S>& in, Arrays<S>& out) {
  fn(in[0].data(), in[1].data(), out[0].data());
}
template <typename S>
void call(void (*fn)(const S*, const S*, const S*, S*), Arrays<S>& in, Arrays<S>& out) {
  fn(in[0].data(), in[1].data(), in[2].data(), out[0].data());
}
template <typename S>
void call(void (*fn)(const S*, const S*, const S*, S*, S*), Arrays<S>& in, Arrays<S>& out) {
  fn(in[0].data(), in[1].data(), in[2].data(), out[0].data(), out[1].data());
}

// One function of one generation: fn_cxx and fn_c have the same signature, `in` the sizes of its
// inputs, `out` of its outputs. Positive params keep the divisions by masses and gains defined.
template <typename Scalar, typename Cxx, typename C>
void expect_same(const char* what, Cxx fn_cxx, C fn_c, std::vector<int> in, std::vector<int> out, int params_at) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < kPoints; ++k) {
    Arrays<Scalar> inputs;
    for (size_t a = 0; a < in.size(); ++a)
      inputs.push_back(static_cast<int>(a) == params_at ? random_values<Scalar>(rng, in[a], 0.5, 2.0)
                                                        : random_values<Scalar>(rng, in[a], -1.5, 1.5));
    Arrays<Scalar> a_out, b_out;
    for (int n : out) {
      a_out.emplace_back(static_cast<size_t>(n) + 1, Scalar(0));
      b_out.emplace_back(static_cast<size_t>(n) + 1, Scalar(0));
    }
    call(fn_cxx, inputs, a_out);
    call(fn_c, inputs, b_out);
    for (size_t i = 0; i < out.size(); ++i)
      ASSERT_TRUE(same(a_out[i], b_out[i])) << what << (sizeof(Scalar) == 4 ? " (float)" : " (double)") << " point " << k
                                            << " output " << i;
  }
}

namespace g = lawgen_generated;

#define PLANT_TEST(ns)                                                                                         \
  TEST(C99MatchesCxx, ns##_rhs) {                                                                              \
    const std::vector<int> in = {g::ns::kNumStates, g::ns::kNumInputs, g::ns::kNumParams};                     \
    expect_same<double>(#ns, &g::ns::rhs<double>, &lawgen_generated_##ns##_rhs, in, {g::ns::kNumStates}, 2);   \
    expect_same<float>(#ns, &g::ns::rhs<float>, &lawgen_generated_##ns##_rhsf, in, {g::ns::kNumStates}, 2);    \
  }
#define LAW_TEST(ns)                                                                                           \
  TEST(C99MatchesCxx, ns) {                                                                                    \
    const std::vector<int> in = {g::ns::kNumStates, g::ns::kNumCtrlStates, g::ns::kNumParams};                 \
    const std::vector<int> eval_out = {g::ns::kNumInputs, g::ns::kNumCtrlStates};                              \
    expect_same<double>(#ns " eval", &g::ns::eval<double>, &lawgen_generated_##ns##_eval, in, eval_out, 2);    \
    expect_same<float>(#ns " eval", &g::ns::eval<float>, &lawgen_generated_##ns##_evalf, in, eval_out, 2);     \
    expect_same<double>(#ns " monitors", &g::ns::monitors<double>, &lawgen_generated_##ns##_monitors, in,      \
                        {g::ns::kNumMonitors}, 2);                                                             \
    expect_same<float>(#ns " monitors", &g::ns::monitors<float>, &lawgen_generated_##ns##_monitorsf, in,       \
                       {g::ns::kNumMonitors}, 2);                                                              \
    expect_same<double>(#ns " ctrl_init", &g::ns::ctrl_init<double>, &lawgen_generated_##ns##_ctrl_init,      \
                        {g::ns::kNumParams}, {g::ns::kNumCtrlStates}, 0);                                      \
    expect_same<float>(#ns " ctrl_init", &g::ns::ctrl_init<float>, &lawgen_generated_##ns##_ctrl_initf,       \
                       {g::ns::kNumParams}, {g::ns::kNumCtrlStates}, 0);                                       \
  }
// The design maps' sizes are the true plant's state and params (pvtol for every PVTOL design map).
#define MAP_TEST(ns)                                                                                           \
  TEST(C99MatchesCxx, ns##_maps) {                                                                             \
    const std::vector<int> in = {g::ns::kNumStates, g::pvtol::kNumParams};                                     \
    const std::vector<int> out = {g::ns::kNumStates};                                                          \
    expect_same<double>(#ns " from", &g::ns::design_state_from_plant<double>,                                  \
                        &lawgen_generated_##ns##_design_state_from_plant, in, out, 1);                         \
    expect_same<float>(#ns " from", &g::ns::design_state_from_plant<float>,                                    \
                       &lawgen_generated_##ns##_design_state_from_plantf, in, out, 1);                         \
    expect_same<double>(#ns " to", &g::ns::plant_state_from_design<double>,                                    \
                        &lawgen_generated_##ns##_plant_state_from_design, in, out, 1);                         \
    expect_same<float>(#ns " to", &g::ns::plant_state_from_design<float>,                                      \
                       &lawgen_generated_##ns##_plant_state_from_designf, in, out, 1);                         \
  }
LAWGEN_GENERATED_PLANTS(PLANT_TEST)
LAWGEN_GENERATED_LAWS(LAW_TEST)
LAWGEN_GENERATED_DESIGN_MAPS(MAP_TEST)

// The parameter defaults: the C functions fill what kParamDefaults holds, the float one rounded once.
#define DEFAULTS_TEST(ns)                                                                                      \
  TEST(C99MatchesCxx, ns##_param_defaults) {                                                                   \
    double d[g::ns::kNumParams + 1];                                                                           \
    float f[g::ns::kNumParams + 1];                                                                            \
    lawgen_generated_##ns##_param_defaults(d);                                                                 \
    lawgen_generated_##ns##_param_defaultsf(f);                                                                \
    for (int i = 0; i < g::ns::kNumParams; ++i) {                                                              \
      EXPECT_EQ(d[i], g::ns::kParamDefaults[i]) << i;                                                          \
      EXPECT_EQ(f[i], static_cast<float>(g::ns::kParamDefaults[i])) << i;                                      \
    }                                                                                                          \
  }
LAWGEN_GENERATED_LAWS(DEFAULTS_TEST)

}  // namespace
