// The pfl and energy_swing_up steps (transforms/partial_linearization.hpp,
// laws/steps_swing_up.cpp) through the shipped lawgen: the cart-pole's derivation against a hand
// derivation, the same steps on a plant no example uses (a cart held by a spring), and the
// refusals with their machine-made reasons. The swing-up itself is simulated in tests/plants.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "lawgen_process.hpp"

namespace lawgen {
namespace {

using lawgen_test::fresh_dir;
using lawgen_test::read_file;
using lawgen_test::Result;
using lawgen_test::run_lawgen;
namespace fs = std::filesystem;

// A pole on a cart as in examples/cartpole, with a spring of stiffness k on the cart when
// `spring`, and the swing-up recipe's steps below `steps`.
fs::path cart_spec(const std::string& name, bool spring, const std::string& steps) {
  const fs::path dir = fresh_dir(name);
  fs::create_directories(dir / "recipes");
  std::ofstream(dir / "cart.toml") << R"([plant]
name = "cart"
title = "pole on a cart"
coordinates = ["x", "theta"]
velocities = ["vx", "omega"]
inputs = ["F"]
equilibrium = { x = "0", theta = "0" }

[parameters]
mc = { value = 1.0, positive = true, description = "cart mass" }
mp = { value = 0.1, positive = true, description = "pole mass" }
l = { value = 0.5, positive = true, description = "half length" }
g = { value = 9.8, positive = true, description = "gravity" }
k = { value = 2.0, positive = true, description = "spring stiffness" }

[lagrangian]
kinetic = "mc/2*vx^2 + mp/2*((vx + l*cos(theta)*omega)^2 + (l*sin(theta)*omega)^2) + mp*l^2/6*omega^2"
potential = "mp*g*l*cos(theta))" << (spring ? " + k/2*x^2" : "") << R"("

[lagrangian.forces]
x = "F"
theta = "0"

[latex]
theta = "\\theta"
omega = "\\omega"
mc = "m_c"
mp = "m_p"

[laws]
recipes = ["recipes/swing_up.toml"]
)";
  std::ofstream(dir / "recipes" / "swing_up.toml") << R"([law]
name = "swing_up"
title = "swing-up"

[model]
plant = "cart"

[parameters]
k_E = { value = 200.0, positive = true, description = "energy gain" }
width = { value = 0.3, positive = true, description = "blend width" }

[[step]]
kind = "lqr"
name = "lqr"
q = [1, 1, 10, 1]
r = [1]
wrap_angles = true
export = { F = "F_lqr" }
)" << steps;
  return dir;
}

const std::string kSwingSteps = R"(
[[step]]
kind = "pfl"
name = "pfl"
coordinates = ["x"]
new = ["v"]

[[step]]
kind = "energy_swing_up"
name = "swing"
gain = "k_E"
width = "width"
local = { F = "F_lqr" }
)";

std::string derivation_report(const fs::path& dir) {
  const Result r = run_lawgen("generate " + (dir / "cart.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 0) << r.output;
  return read_file(dir / "out" / "report" / "derivation.md");
}

TEST(SwingUpSteps, CartPoleGivesTheHandDerivedPflEnergyAndBlend) {
  // By hand: M = [[mc + mp, mp l c], [mp l c, 4/3 mp l^2]], V = mp g l cos(theta). x'' = 4/(4 mc + mp +
  // 3 mp sin^2) F + ..., so det B = 4/(4 mc + mp + 3 mp sin^2(theta)); with x'' = v the pole obeys
  // omega' = 3 (g sin - v cos)/(4 l); E = (2/3) mp l^2 omega^2 + mp g l (cos - 1) and E' = -mp l omega cos(theta) v.
  const fs::path dir = cart_spec("swing_cart", false, kSwingSteps);
  const std::string report = derivation_report(dir);
  EXPECT_NE(report.find("$$ \\det B(x) = \\frac{4}{3 m_p \\sin\\left(\\theta\\right)^{2} + 4 m_c + m_p} $$"), std::string::npos) << report;
  EXPECT_NE(report.find("\\dot{\\omega} = \\frac{3 g \\sin\\left(\\theta\\right)}{4 l} - \\frac{3 v \\cos\\left(\\theta\\right)}{4 l}"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("$$ E = g l m_p \\cos\\left(\\theta\\right) + \\frac{2 m_p \\omega^{2} l^{2}}{3} - g l m_p $$"), std::string::npos)
      << report;
  EXPECT_NE(report.find("$$ \\dot E = -\\omega l m_p \\cos\\left(\\theta\\right)\\, v $$"), std::string::npos) << report;
  EXPECT_NE(report.find("Partial (collocated) feedback linearization: x'' = v (proved by expansion after the change)"), std::string::npos)
      << report;
  // The blend leaves the linearization at the top the LQR's: the law check finds it Hurwitz.
  EXPECT_NE(report.find("| as derived | cart | defaults: "), std::string::npos) << report;
  EXPECT_EQ(report.find("not Hurwitz"), std::string::npos) << report;
  const std::string law = read_file(dir / "out" / "cart" / "laws" / "swing_up.hpp");
  EXPECT_NE(law.find("exp("), std::string::npos) << "the blend weight";
  EXPECT_EQ(law.find(" ? "), std::string::npos) << "no conditional in the law";
  fs::remove_all(dir);
}

TEST(SwingUpSteps, ASpringOnTheCartStaysOutOfThePolesEnergy) {
  // The unactuated part's energy holds the actuated coordinate's potential out: V - V(theta = 0)
  // drops k x^2/2, and E' = beta v still holds exactly.
  const fs::path dir = cart_spec("swing_spring", true, kSwingSteps);
  const std::string report = derivation_report(dir);
  EXPECT_NE(report.find("$$ E = g l m_p \\cos\\left(\\theta\\right) + \\frac{2 m_p \\omega^{2} l^{2}}{3} - g l m_p $$"), std::string::npos)
      << report;
  EXPECT_NE(report.find("$$ \\dot E = -\\omega l m_p \\cos\\left(\\theta\\right)\\, v $$"), std::string::npos) << report;
  // The spring pulls the cart: the pfl's force cancels it (F = x k + ...), the pole's energy never sees it.
  EXPECT_NE(report.find("$$ F = x k + \\frac{3 v m_p"), std::string::npos) << report;
  fs::remove_all(dir);
}

TEST(SwingUpSteps, TheFurutaPendulumIsRefusedWithItsCentrifugalTerm) {
  // The shipped Furuta spec with the pendulum's own energy (the default, the arm's angle
  // linearized): the pendulum's equation holds (Jp + m l^2) sin cos wphi^2, so E' has a part v does
  // not multiply (the README quotes it; the shipped recipe subtracts the arm-rotation part).
  const fs::path dir = fresh_dir("swing_furuta");
  fs::create_directories(dir / "recipes");
  std::string spec = read_file(fs::path(LAWGEN_EXAMPLES_DIR) / "furuta" / "furuta.toml");
  const std::string recipes = "recipes = [\"recipes/structure.toml\", \"recipes/lqr.toml\", \"recipes/swing_up.toml\"]";
  ASSERT_NE(spec.find(recipes), std::string::npos) << "the Furuta spec's recipe list changed";
  spec.replace(spec.find(recipes), recipes.size(), "recipes = [\"recipes/swing_up.toml\"]");
  std::ofstream(dir / "furuta.toml") << spec;
  std::ofstream(dir / "recipes" / "swing_up.toml") << R"([law]
name = "swing_up"
title = "swing-up"

[model]
plant = "furuta"

[parameters]
k_E = { value = 1.0, positive = true, description = "energy gain" }

[[step]]
kind = "pfl"
name = "pfl"
coordinates = ["phi"]
new = ["v"]

[[step]]
kind = "energy_swing_up"
name = "swing"
gain = "k_E"
width = "0.3"
local = { tau = "0" }
)";
  const Result r = run_lawgen("check " + (dir / "furuta.toml").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("energy swing-up does not apply: E' = beta*v + (Jp*wtheta*wphi^2*cos(theta)*sin(theta) + "
                          "m*wtheta*l^2*wphi^2*cos(theta)*sin(theta)), a part the input does not multiply"),
            std::string::npos)
      << r.output;
  fs::remove_all(dir);
}

// The shipped acrobot and pendubot recipes ask whether the energy swing-up applies, with
// on_failure = "report": a finding, not an error (exit 0), with the term the input does not
// multiply; gravity's sin(q1 + q2) couples the links. Release only (the acrobot's term is large).
TEST(SwingUpStepsSlow, TheAcrobotAndPendubotReportWhyTheEnergySwingUpDoesNotApply) {
  for (const std::string plant : {"acrobot", "pendubot"}) {
    const Result r = run_lawgen("check " + (fs::path(LAWGEN_EXAMPLES_DIR) / plant / (plant + ".toml")).string());
    EXPECT_EQ(r.code, 0) << plant << ": " << r.output;
    const size_t at = r.output.find("energy swing-up does not apply: E' = beta*v + (");
    ASSERT_NE(at, std::string::npos) << plant << ": " << r.output;
    EXPECT_NE(r.output.substr(at, 200000).find("cos(q1 + q2)"), std::string::npos) << plant << ": " << r.output.substr(at, 2000);
  }
}

struct Refusal {
  std::string name, steps, message;
};

class SwingUpRefusals : public ::testing::TestWithParam<Refusal> {};

TEST_P(SwingUpRefusals, AreBadInputsWithFileLineKeyAndReason) {
  const Refusal& b = GetParam();
  const fs::path dir = cart_spec("swing_" + b.name, false, b.steps);
  const Result r = run_lawgen("generate " + (dir / "cart.toml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("swing_up.toml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(b.message), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out")) << "nothing written";
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, SwingUpRefusals,
    ::testing::Values(
        // The pole's own energy with the pole linearized: theta'' = v leaves the cart's energy,
        // which the cart's drift changes without v: the machine-made reason names that part.
        Refusal{"drift", R"(
[[step]]
kind = "pfl"
name = "pfl"
coordinates = ["theta"]
new = ["v"]

[[step]]
kind = "energy_swing_up"
name = "swing"
gain = "k_E"
width = "width"
energy = "mp*g*l*(cos(theta) - 1) + 2/3*mp*l^2*omega^2"
local = { F = "F_lqr" }
)",
                "energy swing-up does not apply: E' = beta*v + ("},
        Refusal{"no_pfl", R"(
[[step]]
kind = "energy_swing_up"
name = "swing"
gain = "k_E"
width = "width"
local = { F = "F_lqr" }
)",
                "the energy of the unactuated part needs a pfl step first"},
        Refusal{"pfl_velocity", R"(
[[step]]
kind = "pfl"
name = "pfl"
coordinates = ["vx"]
new = ["v"]
)",
                "partial linearization: vx' = "},
        Refusal{"width", kSwingSteps.substr(0, kSwingSteps.find("width = ")) + "width = \"4\"\nlocal = { F = \"F_lqr\" }\n",
                "the width must be an angle in (0, pi)"},
        Refusal{"gain", kSwingSteps.substr(0, kSwingSteps.find("gain = ")) + "gain = \"-k_E\"\nwidth = \"width\"\nlocal = { F = \"F_lqr\" }\n",
                "the gain must be positive"}),
    [](const ::testing::TestParamInfo<Refusal>& i) { return i.param.name; });

}  // namespace
}  // namespace lawgen
