// The parameter constraints lawsim and lawrun enforce before a run (runtime/simulation/
// parameters.hpp), on a law table entry of the generated shape: positive and nonzero as a spec
// declares them, and kFixed, which `lawgen generate --fold` puts on a parameter whose value the
// law's code holds as a constant (a run with another value would silently use the folded one).
#include <gtest/gtest.h>

#include "simulation/parameters.hpp"

namespace {

namespace gen = lawgen_generated;
using gen::ParamConstraint;

constexpr const char* kNames[] = {"m", "eps", "k", "c1"};
constexpr double kDefaults[] = {1.0, 0.1, 2.0, 0.5};
constexpr ParamConstraint kPlant[] = {ParamConstraint::kPositive, ParamConstraint::kNonzero};
constexpr ParamConstraint kLaw[] = {ParamConstraint::kPositive, ParamConstraint::kNonzero, ParamConstraint::kNone,
                                    ParamConstraint::kFixed};

// Set by name, so that a field added to the table does not shift these.
gen::PlantInfo plant_info() {
  gen::PlantInfo p{};
  p.name = "toy";
  p.num_params = 2;
  p.param_names = kNames;
  p.param_defaults = kDefaults;
  p.param_constraints = kPlant;
  return p;
}
const gen::PlantInfo kPlantInfo = plant_info();

gen::LawInfo law_info() {
  gen::LawInfo l{};
  l.name = "toy.folded";
  l.plant = &kPlantInfo;
  l.num_params = 4;
  l.param_names = kNames;
  l.param_defaults = kDefaults;
  l.param_constraints = kLaw;
  return l;
}
const gen::LawInfo kLawInfo = law_info();

std::optional<std::string> check(double m, double eps, double k, double c1) {
  Eigen::VectorXd plant(2), law(4);
  plant << m, eps;
  law << m, eps, k, c1;
  return lawsim::check_constraints(kLawInfo, plant, law);
}

TEST(ParamConstraints, AFoldedParameterTakesItsDefaultOnly) {
  EXPECT_EQ(check(1.0, 0.1, 2.0, 0.5), std::nullopt);
  EXPECT_EQ(check(1.0, 0.1, -7.0, 0.5), std::nullopt) << "k is unconstrained";
  const auto folded = check(1.0, 0.1, 2.0, 0.8);
  ASSERT_TRUE(folded.has_value());
  EXPECT_EQ(*folded, "parameter 'c1' of law 'toy.folded' is folded into its code at 0.5 (lawgen generate --fold), "
                     "so the run cannot use 0.8: regenerate without folding it");
}

TEST(ParamConstraints, PositiveAndNonzeroAreCheckedOnThePlantFirst) {
  EXPECT_EQ(check(0.0, 0.1, 2.0, 0.5).value_or(""), "parameter 'm' of plant 'toy' must be positive, got 0");
  EXPECT_EQ(check(1.0, 0.0, 2.0, 0.5).value_or(""), "parameter 'eps' of plant 'toy' must be nonzero, got 0");
}

}  // namespace
