// The PVTOL model derived from energies and forces must be exactly the thesis' eq. (3.3).
#include <gtest/gtest.h>

#include <map>

#include "model/lagrange.hpp"
#include "spec/project.hpp"

namespace lawgen {
namespace {

TEST(Lagrange, PvtolSpecGivesThesisEquation3_3) {
  auto project = load_project(LAWGEN_EXAMPLES_DIR "/pvtol/pvtol.toml", Overrides{});
  const Plant& p = project->main_plant();
  ASSERT_EQ(p.name, "pvtol");
  ASSERT_EQ(p.state.size(), 6u);
  ASSERT_NE(p.lagrange, nullptr);

  // (3.3) with x1..x6 = x, x', y, y', theta, theta' (3.2), written out here independently of the
  // spec: the test fails if the spec or the derivation changes the model.
  Scope s(&project->root());
  for (int i = 1; i <= 6; ++i) s.define("x" + std::to_string(i), p.state[static_cast<size_t>(i - 1)]);
  const char* thesis[6] = {"x2",
                           "-u1*sin(x5) + eps*u2*cos(x5)",
                           "x4",
                           "u1*cos(x5) + eps*u2*sin(x5) - g",
                           "x6",
                           "u2"};
  for (size_t i = 0; i < 6; ++i) {
    const GiNaC::ex claim = parse_expression(thesis[i], s, {});
    EXPECT_TRUE((p.rhs[i] - claim).expand().is_zero()) << "x" << i + 1 << "': derived " << p.rhs[i] << ", (3.3) "
                                                        << claim;
  }
}

TEST(Lagrange, MassMatrixAndBiasOfPvtol) {
  auto project = load_project(LAWGEN_EXAMPLES_DIR "/pvtol/pvtol.toml", Overrides{});
  const auto& d = *project->main_plant().lagrange;
  const GiNaC::ex m = project->root().lookup("m"), J = project->root().lookup("J"), g = project->root().lookup("g");
  EXPECT_TRUE((d.mass(0, 0) - m).is_zero());
  EXPECT_TRUE((d.mass(2, 2) - J).is_zero());
  EXPECT_TRUE(d.mass(0, 1).is_zero());
  // dL/dq = [0, -m g, 0]: §2.4.1's (2.10) prints +m g.
  EXPECT_TRUE((d.dL_dq[1] + m * g).is_zero()) << d.dL_dq[1];
}

TEST(Lagrange, DampedCartPoleHasFullMassMatrix) {
  GiNaC::realsymbol q("q"), th("th"), v("v"), w("w"), M("M"), mm("mm"), l("l"), g("g"), F("F"), b("b");
  LagrangeInput in;
  in.q = {q, th};
  in.v = {v, w};
  in.kinetic = (M + mm) * v * v / 2 + mm * l * v * w * GiNaC::cos(th) + mm * l * l * w * w / 2;
  in.potential = mm * g * l * GiNaC::cos(th);
  in.forces = {F - b * v, 0};
  const LagrangeDerivation d = derive_euler_lagrange(in);
  EXPECT_TRUE((d.mass(0, 1) - mm * l * GiNaC::cos(th)).is_zero());
  // M q'' + h = Q holds for the derived accelerations.
  for (unsigned i = 0; i < 2; ++i) {
    GiNaC::ex lhs = d.bias[i] - d.forces[i];
    for (unsigned j = 0; j < 2; ++j) lhs += d.mass(i, j) * d.acceleration[j];
    EXPECT_TRUE(lhs.normal().is_zero()) << lhs.normal();
  }
}

TEST(Lagrange, SingularMassMatrixIsAnError) {
  GiNaC::realsymbol q1("q1"), q2("q2"), v1("v1"), v2("v2");
  LagrangeInput in;
  in.q = {q1, q2};
  in.v = {v1, v2};
  in.kinetic = GiNaC::pow(v1 + v2, 2) / 2;  // rank 1
  in.potential = 0;
  in.forces = {0, 0};
  in.kinetic_where = Location{"s.toml", "lagrangian.kinetic", 3, 1};
  EXPECT_THROW(derive_euler_lagrange(in), SpecError);
}

TEST(Lagrange, KineticEnergyMustBeQuadraticInVelocities) {
  GiNaC::realsymbol q("q"), v("v");
  LagrangeInput in;
  in.q = {q};
  in.v = {v};
  in.kinetic = GiNaC::pow(v, 4);
  in.potential = 0;
  in.forces = {0};
  EXPECT_THROW(derive_euler_lagrange(in), SpecError);
}

}  // namespace
}  // namespace lawgen
