// SPDX-License-Identifier: MIT
//
// The PVTOL flat_bs law (backstepping on the flat outputs) in a fixed-rate loop, as firmware
// runs it: every 1 ms the law is sampled once and its outputs are held (zero-order hold) while
// the plant is integrated to the next sample. C++17 on the header-only templates of generated/
// (instantiated here for double; float works the same); nothing else but the standard library.
//
//   embed_cpp [T_END] [--csv]     T_END in seconds (default 5); --csv prints a row every 10 ms
//
// Prints the final time, state, input and controller state as one CSV row under a header.
// `lawsim --law pvtol.flat_bs --method sampled:1000 --ic 1,0,1,0,0,0 --t-end 5` simulates the
// same loop (README.md). examples/embed_c is the same program in C99.
#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "pvtol/laws/flat_bs.hpp"
#include "pvtol/plant.hpp"

namespace plant = lawgen_generated::pvtol;
namespace law = lawgen_generated::pvtol_flat_bs;

// The law this loop was written and checked against: regenerating it from another spec or with
// other --set overrides changes the fingerprint, and the build stops here until someone looks.
static_assert(LAWGEN_GENERATED_PVTOL_FLAT_BS_FINGERPRINT == 0x78e1ae3e900a2f8cULL,
              "pvtol.flat_bs was regenerated: check the loop against the new law, then update this value");

namespace {

constexpr int kRateHz = 1000;
constexpr int kSubsteps = 4;  // RK4 steps of the plant per sample

using State = std::array<double, plant::kNumStates>;
using Input = std::array<double, plant::kNumInputs>;
using Ctrl = std::array<double, law::kNumCtrlStates>;

// One classic RK4 step of the plant with the input held.
void rk4_step(State& x, const Input& u, const double* p, double h) {
  State k1, k2, k3, k4, tmp;
  plant::rhs(x.data(), u.data(), p, k1.data());
  for (int i = 0; i < plant::kNumStates; ++i) tmp[i] = x[i] + 0.5 * h * k1[i];
  plant::rhs(tmp.data(), u.data(), p, k2.data());
  for (int i = 0; i < plant::kNumStates; ++i) tmp[i] = x[i] + 0.5 * h * k2[i];
  plant::rhs(tmp.data(), u.data(), p, k3.data());
  for (int i = 0; i < plant::kNumStates; ++i) tmp[i] = x[i] + h * k3[i];
  plant::rhs(tmp.data(), u.data(), p, k4.data());
  for (int i = 0; i < plant::kNumStates; ++i) x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

void print_header() {
  std::printf("t");
  for (const char* n : plant::kStateNames) std::printf(",%s", n);
  for (const char* n : plant::kInputNames) std::printf(",%s", n);
  for (const char* n : law::kCtrlStateNames) std::printf(",%s", n);
  std::printf("\n");
}

void print_row(double t, const State& x, const Input& u, const Ctrl& c) {
  std::printf("%.17g", t);
  for (double v : x) std::printf(",%.17g", v);
  for (double v : u) std::printf(",%.17g", v);
  for (double v : c) std::printf(",%.17g", v);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const double ts = 1.0 / kRateHz;
  double t_end = 5.0;
  bool csv = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--csv") == 0) {
      csv = true;
      continue;
    }
    char* end = nullptr;
    t_end = std::strtod(argv[i], &end);
    if (*end != '\0' || !(t_end > 0.0)) {
      std::fprintf(stderr, "usage: %s [T_END > 0] [--csv]\n", argv[0]);
      return 2;
    }
  }

  // The law's parameters are the plant's (in the plant's order) followed by its own gains; the
  // plant here is the one the law was designed for, with the same values.
  std::array<double, law::kNumParams> law_params;
  law::param_defaults(law_params.data());
  std::array<double, plant::kNumParams> plant_params;
  for (int i = 0; i < plant::kNumParams; ++i) plant_params[i] = law_params[i];

  // Start 1 m off the hover point in x and in y, at rest, level.
  State x{};
  x[plant::kStateX] = 1.0;
  x[plant::kStateY] = 1.0;
  Input u{};
  Ctrl c, c_dot;
  law::ctrl_init(law_params.data(), c.data());

  if (csv) print_header();
  const long samples = static_cast<long>(t_end * kRateHz + 0.5);
  for (long k = 0; k < samples; ++k) {
    // Sample: the law once; then hold u and ctrl_dot for one period.
    law::eval(x.data(), c.data(), law_params.data(), u.data(), c_dot.data());
    if (csv && k % 10 == 0) print_row(static_cast<double>(k) * ts, x, u, c);
    for (int i = 0; i < kSubsteps; ++i) rk4_step(x, u, plant_params.data(), ts / kSubsteps);
    // The law's own state is the caller's to integrate: ctrl_dot is held, so this is exact.
    for (int i = 0; i < law::kNumCtrlStates; ++i) c[i] += ts * c_dot[i];
  }
  if (!csv) print_header();
  print_row(static_cast<double>(samples) * ts, x, u, c);
  return 0;
}
