// The lqr step (laws/riccati.hpp, laws/steps_lqr.cpp): Riccati solutions known in closed form,
// refusal of an unstabilizable pair, and the step through the shipped lawgen on a small plant.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include "laws/riccati.hpp"
#include "lawgen_process.hpp"

namespace lawgen {
namespace {

using Eigen::MatrixXd;
using lawgen_test::fresh_dir;
using lawgen_test::read_file;
using lawgen_test::Result;
using lawgen_test::run_lawgen;
namespace fs = std::filesystem;

MatrixXd mat(Eigen::Index rows, Eigen::Index cols, std::initializer_list<double> v) {
  MatrixXd m(rows, cols);
  auto it = v.begin();
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < cols; ++j) m(i, j) = *it++;
  return m;
}

TEST(Riccati, DoubleIntegratorWithUnitWeightsHasGainOneRootThree) {
  // x1' = x2, x2' = u, Q = I, R = 1: P = [[sqrt 3, 1], [1, sqrt 3]], K = [1, sqrt 3].
  const RiccatiSolution s = solve_care(mat(2, 2, {0, 1, 0, 0}), mat(2, 1, {0, 1}), MatrixXd::Identity(2, 2), mat(1, 1, {1}));
  EXPECT_NEAR(s.K(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(s.K(0, 1), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(s.P(0, 0), std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(s.P(0, 1), 1.0, 1e-12);
  EXPECT_NEAR(s.P(1, 1), std::sqrt(3.0), 1e-12);
  EXPECT_LT(s.relative_residual, 1e-14);
}

TEST(Riccati, UnstableScalarPlantHasGainOnePlusRootTwo) {
  // x' = x + u, q = r = 1: 2p - p^2 + 1 = 0, stabilizing root p = 1 + sqrt 2 = K.
  const RiccatiSolution s = solve_care(mat(1, 1, {1}), mat(1, 1, {1}), mat(1, 1, {1}), mat(1, 1, {1}));
  EXPECT_NEAR(s.K(0, 0), 1.0 + std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.max_closed_loop_real, -std::sqrt(2.0), 1e-12);
}

TEST(Riccati, WeightedTwoInputPlantMatchesTheScalarFormulaPerChannel) {
  // Two decoupled channels x_i' = a_i x_i + b_i u_i: p_i = r_i (a_i + sqrt(a_i^2 + b_i^2 q_i / r_i)) / b_i^2.
  const double a1 = -0.5, b1 = 2, q1 = 3, r1 = 0.25, a2 = 2, b2 = 0.5, q2 = 1, r2 = 4;
  const RiccatiSolution s = solve_care(mat(2, 2, {a1, 0, 0, a2}), mat(2, 2, {b1, 0, 0, b2}), mat(2, 2, {q1, 0, 0, q2}),
                                       mat(2, 2, {r1, 0, 0, r2}));
  const double p1 = r1 * (a1 + std::sqrt(a1 * a1 + b1 * b1 * q1 / r1)) / (b1 * b1);
  const double p2 = r2 * (a2 + std::sqrt(a2 * a2 + b2 * b2 * q2 / r2)) / (b2 * b2);
  EXPECT_NEAR(s.K(0, 0), b1 * p1 / r1, 1e-12);
  EXPECT_NEAR(s.K(1, 1), b2 * p2 / r2, 1e-12);
  EXPECT_NEAR(s.K(0, 1), 0, 1e-12);
  EXPECT_NEAR(s.K(1, 0), 0, 1e-12);
}

TEST(Riccati, UnreachableUnstableModeIsRefusedWithTheReason) {
  // x1' = x1 (no input reaches it), x2' = u.
  try {
    solve_care(mat(2, 2, {1, 0, 0, 0}), mat(2, 1, {0, 1}), MatrixXd::Identity(2, 2), mat(1, 1, {1}));
    FAIL() << "an unstabilizable pair was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not stabilizable: the mode at eigenvalue 1"), std::string::npos) << e.what();
  }
}

TEST(Riccati, AnUnreachableOscillationIsRefusedAndAReachableOneSolved) {
  // An undamped oscillator (eigenvalues +-i, on the axis) beside an integrator x3' = u: the
  // oscillation is reached only when B has a component in its plane (the complex Hautus test).
  const MatrixXd A = mat(3, 3, {0, 1, 0, -1, 0, 0, 0, 0, 0});
  try {
    solve_care(A, mat(3, 1, {0, 0, 1}), MatrixXd::Identity(3, 3), mat(1, 1, {1}));
    FAIL() << "an unstabilizable pair was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not stabilizable: the mode at eigenvalue "), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("1.000000i"), std::string::npos) << e.what();
  }
  const RiccatiSolution s = solve_care(A, mat(3, 1, {0, 1, 1}), MatrixXd::Identity(3, 3), mat(1, 1, {1}));
  EXPECT_LT(s.max_closed_loop_real, 0);
}

TEST(Riccati, UnreachableStableModeIsNoObstacle) {
  // x1' = -x1 is not reached but decays: stabilizable; K's first entry is 0.
  const RiccatiSolution s = solve_care(mat(2, 2, {-1, 0, 0, 0}), mat(2, 1, {0, 1}), MatrixXd::Identity(2, 2), mat(1, 1, {1}));
  EXPECT_NEAR(s.K(0, 0), 0, 1e-12);
  EXPECT_NEAR(s.K(0, 1), 1, 1e-12);
}

// --- through the shipped lawgen ----------------------------------------------------------------

// A double integrator as a spec (a mass pushed by u, at rest at p = 1) and its lqr recipe.
fs::path double_integrator(const std::string& name, const std::string& weights, const std::string& limits = "") {
  const fs::path dir = fresh_dir(name);
  fs::create_directories(dir / "recipes");
  std::ofstream(dir / "di.toml") << R"([plant]
name = "di"
title = "double integrator"
coordinates = ["p"]
velocities = ["v"]
inputs = ["u"]
equilibrium = { p = "1" }

[parameters]
m = { value = 1.0, positive = true, description = "mass" }

[lagrangian]
kinetic = "m/2*v^2"
potential = "0"

[lagrangian.forces]
p = "u"

[laws]
recipes = ["recipes/lqr.toml"]
)" << limits;
  std::ofstream(dir / "recipes" / "lqr.toml") << R"([law]
name = "lqr"
title = "LQR"

[model]
plant = "di"

[[step]]
kind = "lqr"
name = "lq"
)" << weights;
  return dir;
}

TEST(LqrStep, DoubleIntegratorLawHasTheKnownGainsAsParametersAndIsHurwitz) {
  const fs::path dir = double_integrator("lqr_di", "q = [1, 1]\nr = [1]\n");
  const Result r = run_lawgen("generate " + (dir / "di.toml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string law = read_file(dir / "out" / "di" / "laws" / "lqr.hpp");
  // K = [1, sqrt 3] as the law's parameter defaults, and u = -K (x - x_eq) around p = 1.
  EXPECT_NE(law.find("k_u_p"), std::string::npos) << law;
  EXPECT_NE(law.find("1.7320508075688772"), std::string::npos) << law;
  const std::string report = read_file(dir / "out" / "report" / "derivation.md");
  EXPECT_NE(report.find("Linearization at the equilibrium p = 1, v = 0, u = 0 (exact)"), std::string::npos) << report;
  // The closed loop s^2 + sqrt(3) s + 1, decided exactly with K's decimal defaults.
  EXPECT_NE(report.find("| as derived | di | defaults: m = 1 | Hurwitz | characteristic polynomial s^2 + "
                        "4330127018922193/2500000000000000\\*s + "),
            std::string::npos)
      << report;
  fs::remove_all(dir);
}

TEST(LqrStep, WrongWeightSizeIsABadInput) {
  const fs::path dir = double_integrator("lqr_bad_q", "q = [1, 1, 1]\nr = [1]\n");
  const Result r = run_lawgen("check " + (dir / "di.toml").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("lqr.toml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("key 'q': 3 entries for 2 states"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(LqrStep, NegativeInputWeightIsABadInput) {
  const fs::path dir = double_integrator("lqr_bad_r", "q = [1, 1]\nr = [-1]\n");
  const Result r = run_lawgen("check " + (dir / "di.toml").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("r must be positive definite"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// --- actuator limits ([limits] in the spec) -----------------------------------------------------

TEST(Limits, AreCarriedIntoThePlantHeaderAndPlantInfo) {
  const fs::path dir = double_integrator("limits_ok", "q = [1, 1]\nr = [1]\n", "\n[limits]\nu = [-0.5, 2]\n");
  const Result r = run_lawgen("generate " + (dir / "di.toml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string plant = read_file(dir / "out" / "di" / "plant.hpp");
  EXPECT_NE(plant.find("//   u in [-0.5, 2.0]"), std::string::npos) << plant;
  EXPECT_NE(plant.find("kLimitedInputs[] = { 0 };"), std::string::npos) << plant;
  EXPECT_NE(plant.find("kInputMin[] = { -0.5 };"), std::string::npos) << plant;
  EXPECT_NE(plant.find("kInputMax[] = { 2.0 };"), std::string::npos) << plant;
  const std::string registry = read_file(dir / "out" / "registry.hpp");
  EXPECT_NE(registry.find("di::kNumLimitedInputs, di::kLimitedInputs, di::kInputMin, di::kInputMax"), std::string::npos)
      << registry;
  fs::remove_all(dir);
}

struct BadLimit {
  std::string name, limits, message;
};

class BadLimits : public ::testing::TestWithParam<BadLimit> {};

TEST_P(BadLimits, AreRefusedWithFileLineKeyAndProblemAndNothingWritten) {
  const BadLimit& b = GetParam();
  const fs::path dir = double_integrator("limits_" + b.name, "q = [1, 1]\nr = [1]\n", "\n[limits]\n" + b.limits + "\n");
  const Result r = run_lawgen("generate " + (dir / "di.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("di.toml:23:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(b.message), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out")) << r.output;
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Spec, BadLimits,
    ::testing::Values(BadLimit{"unknown_input", "w = [-1, 1]", "key 'limits.w': 'w' is not an input of the plant"},
                      BadLimit{"empty_range", "u = [1, 1]", "key 'limits.u': the lower limit must be below the upper one"},
                      BadLimit{"reversed", "u = [2, -2]", "key 'limits.u': the lower limit must be below the upper one"},
                      BadLimit{"one_number", "u = [1]", "key 'limits.u': expected [lo, hi], two numbers, found 1"},
                      BadLimit{"nan", "u = [nan, 1]", "key 'limits.u': must hold finite numbers"},
                      BadLimit{"infinite", "u = [-inf, 1]", "key 'limits.u': must hold finite numbers"},
                      BadLimit{"string", "u = [\"-1\", 1]", "key 'limits.u': expected an array of numbers"}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace lawgen
