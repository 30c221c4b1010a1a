// One call of the flat_bs law: lawgen's generated eval against the hand-written law
// (hand_flat_bs.hpp), in double and float, and the generated eval_prepared (its parameter-only
// part computed once by the generated prepare) against the hand-written law with its gain-only
// coefficients computed once beforehand (hand_prepared).
// Built twice (bench/CMakeLists.txt): at -O2 and at -O3 -march=native. The laws are compiled
// into this file (templates, inlinable), as a user's controller would compile them; the states
// come from a pool of random ones so that nothing is constant-folded. Before timing, both laws
// must give the same outputs on those states.

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "bench/hand_flat_bs.hpp"
#include "bench/ratio_report.hpp"
#include "bench/scenario.hpp"
#include "pvtol/laws/flat_bs.hpp"

namespace {

namespace law = lawgen_generated::pvtol_flat_bs;

constexpr std::size_t kPool = 256;  // a power of two, for the index mask

struct Point {
  std::array<double, law::kNumStates> state;
  std::array<double, law::kNumCtrlStates> ctrl;
};

// States over the region grid's range, thrust away from its singular value 0 on either side.
std::vector<Point> random_points() {
  std::mt19937_64 rng(12);
  const auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  std::vector<Point> points(kPool);
  for (Point& p : points) {
    p.state = {uniform(-20, 20), uniform(-2, 2), uniform(-20, 20), uniform(-2, 2), uniform(-1.5, 1.5), uniform(-1, 1)};
    p.ctrl = {std::copysign(uniform(0.5, 20), uniform(-1, 1)), uniform(-5, 5)};
  }
  return points;
}

template <typename Scalar>
struct Pool {
  std::vector<std::array<Scalar, law::kNumStates>> states;
  std::vector<std::array<Scalar, law::kNumCtrlStates>> ctrls;
  std::array<Scalar, law::kNumParams> params;
};

template <typename Scalar>
Pool<Scalar> make_pool() {
  Pool<Scalar> pool;
  for (const Point& p : random_points()) {
    pool.states.push_back({});
    pool.ctrls.push_back({});
    for (std::size_t i = 0; i < p.state.size(); ++i) pool.states.back()[i] = static_cast<Scalar>(p.state[i]);
    for (std::size_t i = 0; i < p.ctrl.size(); ++i) pool.ctrls.back()[i] = static_cast<Scalar>(p.ctrl[i]);
  }
  const auto params = lawgen_bench::flat_bs_params();
  for (std::size_t i = 0; i < params.size(); ++i) pool.params[i] = static_cast<Scalar>(params[i]);
  return pool;
}

// Aborts unless the two laws agree to 1e-12 relative to each output's size (at least 1) on
// every state of the pool, so that the timings compare the same function.
void require_agreement() {
  const Pool<double> pool = make_pool<double>();
  double worst = 0.0;
  for (std::size_t k = 0; k < kPool; ++k) {
    double u_gen[law::kNumInputs], cd_gen[law::kNumCtrlStates], u_hand[law::kNumInputs], cd_hand[law::kNumCtrlStates];
    double u_prep[law::kNumInputs], cd_prep[law::kNumCtrlStates];
    std::array<double, law::kNumCoeffs> coeffs;
    law::eval(pool.states[k].data(), pool.ctrls[k].data(), pool.params.data(), u_gen, cd_gen);
    law::prepare(pool.params.data(), coeffs.data());
    law::eval_prepared(pool.states[k].data(), pool.ctrls[k].data(), pool.params.data(), coeffs.data(), u_prep, cd_prep);
    hand_flat_bs::eval(pool.states[k].data(), pool.ctrls[k].data(), pool.params.data(), u_hand, cd_hand);
    const auto compare = [&](double a, double b) {
      worst = std::max(worst, std::abs(a - b) / std::max(1.0, std::abs(a)));
    };
    for (int i = 0; i < law::kNumInputs; ++i) compare(u_gen[i], u_hand[i]), compare(u_prep[i], u_hand[i]);
    for (int i = 0; i < law::kNumCtrlStates; ++i) compare(cd_gen[i], cd_hand[i]), compare(cd_prep[i], cd_hand[i]);
  }
  if (!(worst <= 1e-12)) {
    std::fprintf(stderr, "bench_law: the hand-written flat_bs differs from the generated one by %g (> 1e-12)\n", worst);
    std::abort();
  }
  std::printf("agreement: generated (eval and eval_prepared) and hand-written flat_bs within %.1e (relative) on %zu random states\n", worst,
              kPool);
}

enum class Variant { kGenerated, kGeneratedPrepared, kHand, kHandPrepared };

template <typename Scalar, Variant kVariant>
void BM_law(benchmark::State& st) {
  const Pool<Scalar> pool = make_pool<Scalar>();
  const hand_flat_bs::Coeffs<Scalar> coeffs = hand_flat_bs::prepare(pool.params.data());
  std::array<Scalar, law::kNumCoeffs> generated_coeffs;
  law::prepare(pool.params.data(), generated_coeffs.data());
  Scalar input[law::kNumInputs], ctrl_dot[law::kNumCtrlStates];
  std::size_t k = 0;
  for (auto _ : st) {
    const Scalar* x = pool.states[k].data();
    const Scalar* c = pool.ctrls[k].data();
    if constexpr (kVariant == Variant::kGenerated) {
      law::eval(x, c, pool.params.data(), input, ctrl_dot);
    } else if constexpr (kVariant == Variant::kGeneratedPrepared) {
      law::eval_prepared(x, c, pool.params.data(), generated_coeffs.data(), input, ctrl_dot);
    } else if constexpr (kVariant == Variant::kHand) {
      hand_flat_bs::eval(x, c, pool.params.data(), input, ctrl_dot);
    } else {
      hand_flat_bs::eval_prepared(x, c, pool.params.data(), coeffs, input, ctrl_dot);
    }
    benchmark::DoNotOptimize(input);
    benchmark::DoNotOptimize(ctrl_dot);
    benchmark::ClobberMemory();
    k = (k + 1) & (kPool - 1);
  }
}

BENCHMARK(BM_law<double, Variant::kGenerated>)->Name("law/generated/double");
BENCHMARK(BM_law<double, Variant::kGeneratedPrepared>)->Name("law/generated_prepared/double");
BENCHMARK(BM_law<double, Variant::kHand>)->Name("law/hand/double");
BENCHMARK(BM_law<double, Variant::kHandPrepared>)->Name("law/hand_prepared/double");
BENCHMARK(BM_law<float, Variant::kGenerated>)->Name("law/generated/float");
BENCHMARK(BM_law<float, Variant::kGeneratedPrepared>)->Name("law/generated_prepared/float");
BENCHMARK(BM_law<float, Variant::kHand>)->Name("law/hand/float");
BENCHMARK(BM_law<float, Variant::kHandPrepared>)->Name("law/hand_prepared/float");

}  // namespace

int main(int argc, char** argv) {
  std::printf("bench_law, built with %s\n", LAWGEN_BENCH_FLAGS);
  require_agreement();
  return lawgen_bench::run_with_ratios(argc, argv,
                                       {{"law/generated/double", "law/hand/double"},
                                        {"law/generated_prepared/double", "law/hand_prepared/double"},
                                        {"law/generated/float", "law/hand/float"},
                                        {"law/generated_prepared/float", "law/hand_prepared/float"}});
}
