// Every row of the errata table: the verdict, and for "differs" the correct expression, derived by
// hand independently of lawgen (working in the thesis' own coordinates) and compared symbolically
// with what lawgen derives. A change to a derivation that moves any row fails here, and so does a
// new or vanished erratum (the expected list must cover every claim that does not agree).
#include <gtest/gtest.h>

#include <cctype>
#include <set>

#include "check/identity.hpp"
#include "spec/project.hpp"

namespace lawgen {
namespace {

struct Expected {
  std::string design;   // section
  std::string eq;
  std::string what;     // a substring of the claim's description
  Verdict verdict;
  std::string correct;  // for Differs: the correct right-hand side in the thesis' notation
};

const std::vector<Expected>& expected() {
  static const std::vector<Expected> e{
      // §2.4.1: L has J phi'^2/2 (not m J phi'^2/2); dL/dz = -m g; the gravity term is m g; the
      // first input row is cos(phi) U_y - sin(phi) U_z.
      {"2.4.1", "2.7", "Lagrangian", Verdict::Differs, "m*Ydot^2/2 + m*Zdot^2/2 + Jx*phidot^2/2 - m*g*Z"},
      {"2.4.1", "2.10", "dL/dz", Verdict::Differs, "-m*g"},
      {"2.4.1", "2.13", "gravity term", Verdict::Differs, "m*g"},
      {"2.4.1", "2.13", "input row of the y equation", Verdict::Differs, "cos(phi)*UX - sin(phi)*Uz"},
      {"2.4.1", "2.1", "position vector xi", Verdict::InconsistentNotation, ""},
      {"2.4.1", "2.1", "roll angle", Verdict::InconsistentNotation, ""},
      // §3.1
      {"3.1", "3.8", "two subsystems", Verdict::StructureSlip, ""},
      {"3.1", "§3.1", "non minimum phase", Verdict::DoesNotFollow, ""},
      {"3.1", "Th. 1", "statement and in the proof", Verdict::StructureSlip, ""},
      {"3.1", "Th. 1", "omega' = 0", Verdict::DoesNotFollow, ""},
      {"3.1", "Th. 1", "impose both reaching laws", Verdict::NotRealizable, ""},
      {"3.1", "Th. 1", "laws of the proof", Verdict::Differs,
       "-k*abs(s_1) - k*s_1^2 - k1*abs(s_2) - k1*s_2^2 - k2*w^2"},
      {"3.1", "Th. 1", "as the theorem states them", Verdict::DoesNotFollow, ""},
      {"3.1", "Th. 1", "closed loop that can be realized", Verdict::DoesNotFollow, ""},
      {"3.1", "Th. 1", "therefore z_i -> 0", Verdict::DoesNotFollow, ""},
      {"3.1", "4.1", "printed law stabilizes the aircraft", Verdict::DoesNotFollow, ""},
      // §3.2
      {"3.2", "3.18", "shifted vertical position", Verdict::Differs, "q2 + eps*(cos(theta1) - 1)"},
      {"3.2", "3.22", "independent inputs", Verdict::NotRealizable, ""},
      {"3.2", "3.24", "cos(theta1) v2", Verdict::Differs, "cos(theta1)^2*ubar1 - g*cos(theta1)"},
      {"3.2", "3.25", "ubar1 from v1, v2", Verdict::Differs, "-sin(theta1)*v1 + cos(theta1)*(v2 + g)"},
      {"3.2", "3.25", "thrust u1", Verdict::Differs, "-sin(theta1)*v1 + cos(theta1)*(v2 + g) + eps*theta2^2"},
      {"3.2", "3.26", "chain of integrators", Verdict::NotRealizable, ""},
      {"3.2", "V'", "V' for V = s^2/2", Verdict::Differs, "-k*abs(s) - k*s^2"},
      {"3.2", "4.10", "printed law stabilizes the aircraft", Verdict::DoesNotFollow, ""},
      {"3.2", "4.10", "derived law of this design stabilizes the aircraft", Verdict::DoesNotFollow, ""},
      // §3.3, unit gains. alpha3 = 2x1 + z1 - 3z2 (the thesis' sign of x1 slips); then
      // z3' = x5 - alpha3' = x5 + 3x1 - 4z1 - 4z2 + 3z3, alpha4 = -3x1 + 4z1 + 3z2 - 4z3,
      // z4' = x6 + x1 + 10z1 - 5z2 - 7z3 + 4z4, alpha5 = -x1 - 10z1 + 5z2 + 6z3 - 5z4,
      // z5' = u2 - 11x1 - 4z1 + 21z2 - 4z3 - 11z4 + 5z5, u2 = 11x1 + 4z1 - 21z2 + 4z3 + 10z4 - 6z5.
      {"3.3", "3.29", "shifted vertical position", Verdict::Differs, "q2 + eps*(cos(theta1) - 1)"},
      {"3.3", "3.34", "chain of integrators", Verdict::NotRealizable, ""},
      {"3.3", "3.53", "second line", Verdict::Differs, "-x1^2 - z1^2 + z1*z2 + z2*z2dot"},
      {"3.3", "3.54", "virtual control alpha3", Verdict::Differs, "2*x1 + z1 - 3*z2"},
      {"3.3", "3.54", "V3' with alpha3", Verdict::Differs, "-x1^2 - z1^2 - z2^2 + z2*z3"},
      {"3.3", "3.56", "z3'", Verdict::Differs, "x5 + 3*x1 - 4*z1 - 4*z2 + 3*z3"},
      {"3.3", "3.58", "before alpha4", Verdict::Differs, "3*x1 - 4*z1 - 4*z2 + 3*z3 + z4 + alpha4"},
      {"3.3", "3.60", "V4' before alpha4", Verdict::Differs,
       "-x1^2 - z1^2 - z2^2 + z3*(3*x1 - 4*z1 - 3*z2 + 3*z3 + z4 + alpha4)"},
      {"3.3", "3.61", "virtual control alpha4", Verdict::Differs, "-3*x1 + 4*z1 + 3*z2 - 4*z3"},
      {"3.3", "3.63", "z4'", Verdict::Differs, "x6 + x1 + 10*z1 - 5*z2 - 7*z3 + 4*z4"},
      {"3.3", "3.65", "before alpha5", Verdict::Differs, "x1 + 10*z1 - 5*z2 - 7*z3 + 4*z4 + z5 + alpha5"},
      {"3.3", "3.67", "V5' before alpha5", Verdict::Differs,
       "-x1^2 - z1^2 - z2^2 - z3^2 + z4*(x1 + 10*z1 - 5*z2 - 6*z3 + 4*z4 + z5 + alpha5)"},
      {"3.3", "3.68", "virtual control alpha5", Verdict::Differs, "-x1 - 10*z1 + 5*z2 + 6*z3 - 5*z4"},
      {"3.3", "3.70", "z5' before u2", Verdict::Differs, "u2 - 11*x1 - 4*z1 + 21*z2 - 4*z3 - 11*z4 + 5*z5"},
      {"3.3", "3.72", "V6' before u2", Verdict::Differs,
       "-x1^2 - z1^2 - z2^2 - z3^2 - z4^2 + z5*(u2 - 11*x1 - 4*z1 + 21*z2 - 4*z3 - 10*z4 + 5*z5)"},
      {"3.3", "3.72", "the control u2", Verdict::Differs, "11*x1 + 4*z1 - 21*z2 + 4*z3 + 10*z4 - 6*z5"},
      {"3.3", "see (3.73)", "printed law stabilizes the chain", Verdict::DoesNotFollow, ""},
      {"3.3", "4.16", "printed law stabilizes the aircraft", Verdict::DoesNotFollow, ""},
      {"3.3", "4.16", "derived law of this design stabilizes the aircraft", Verdict::DoesNotFollow, ""},
      {"3.3", "3.53", "label of the last line", Verdict::Mislabelled, ""},
      {"3.3", "3.60", "label of the last line", Verdict::Mislabelled, ""},
      {"3.3", "3.70", "label of the last line", Verdict::Mislabelled, ""},
      {"3.3", "3.43", "z2 the error", Verdict::Misdefined, ""},
      {"3.3", "3.50", "x3 = z3 + alpha3", Verdict::Misdefined, ""},
      {"3.3", "3.77", "x1 in error coordinates", Verdict::Differs, "x1"},
      {"3.3", "3.77", "x3 in error coordinates", Verdict::Differs, "-2*z1 + z2"},
      {"3.3", "3.77", "x5 in error coordinates", Verdict::Differs, "-3*x1 + 4*z1 + 3*z2 - 4*z3 + z4"},
      {"3.3", "3.77", "x6 in error coordinates", Verdict::Differs, "-x1 - 10*z1 + 5*z2 + 6*z3 - 5*z4 + z5"},
  };
  return e;
}

// Parses an expression declaring every name it meets as a fresh real symbol of `scope`, so that
// lawgen's printed text and the hand-written expectation share symbols by name.
GiNaC::ex parse_free(const std::string& text, Scope& scope) {
  static const std::set<std::string> functions{"sin", "cos", "abs", "sign", "sat", "sqrt", "exp", "log"};
  for (size_t i = 0; i < text.size();) {
    if (std::isalpha(static_cast<unsigned char>(text[i]))) {
      size_t j = i;
      while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '_')) ++j;
      const std::string name = text.substr(i, j - i);
      if (!functions.count(name) && !scope.contains(name)) scope.declare(name);
      i = j;
    } else {
      ++i;
    }
  }
  return parse_expression(text, scope, {});
}

const Project& project() {
  static const auto p = load_project(LAWGEN_EXAMPLES_DIR "/pvtol/pvtol.toml", Overrides{});
  return *p;
}

const ClaimOutcome* find(const Expected& x) {
  for (const auto& d : project().designs)
    if (d.section == x.design)
      for (const auto& c : d.claims)
        if (c.eq == x.eq && c.what.find(x.what) != std::string::npos) return &c;
  return nullptr;
}

// One test over every row (each failure names its row): ctest runs each test in a process of its
// own, and one derivation of the PVTOL project serves them all (52 rows, 17 s each under ASan).
TEST(Errata, EveryExpectedRowHasItsVerdictAndCorrectForm) {
  for (const Expected& x : expected()) {
    SCOPED_TRACE("§" + x.design + " (" + x.eq + ") " + x.what);
    const ClaimOutcome* c = find(x);
    if (c == nullptr) {
      ADD_FAILURE() << "no such claim";
      continue;
    }
    EXPECT_EQ(verdict_name(c->verdict), verdict_name(x.verdict)) << c->note;
    if (x.verdict != Verdict::Differs) continue;
    Scope s;
    const GiNaC::ex derived = parse_free(c->derived_text, s), correct = parse_free(x.correct, s);
    const IdentityResult same = check_identity(derived, correct);
    EXPECT_TRUE(same.holds) << "lawgen's correct form: " << c->derived_text << "\nexpected: " << x.correct << "\n"
                            << same.witness;
  }
}

TEST(Errata, EveryClaimThatDoesNotAgreeIsExpected) {
  for (const auto& d : project().designs)
    for (const auto& c : d.claims) {
      if (c.verdict == Verdict::Agrees) continue;
      bool known = false;
      for (const auto& x : expected()) known = known || (x.design == d.section && x.eq == c.eq && c.what.find(x.what) != std::string::npos);
      EXPECT_TRUE(known) << "unexpected " << verdict_name(c.verdict) << " in §" << d.section << " (" << c.eq << ") "
                         << c.what << ": " << c.note;
    }
}

TEST(Errata, SummaryStatesWhichPrintedLawsAreWrongOrUnrealizable) {
  // The report's plain statements, assembled from the verdicts above.
  bool bs = false, asmc = false;
  for (const auto& d : project().designs) {
    if (d.section == "3.3") {
      bs = true;
      bool wrong_final = false;
      for (const auto& c : d.claims) wrong_final = wrong_final || (c.final_law && c.verdict == Verdict::Differs);
      EXPECT_TRUE(wrong_final) << "the printed backstepping law (3.72) is wrong";
    }
    if (d.section == "3.1") {
      asmc = true;
      bool unrealizable = false;
      for (const auto& c : d.claims) unrealizable = unrealizable || c.verdict == Verdict::NotRealizable;
      EXPECT_TRUE(unrealizable) << "Theorem 1 rests on a step that cannot be realized";
    }
  }
  EXPECT_TRUE(bs && asmc);
}

}  // namespace
}  // namespace lawgen

namespace lawgen {
namespace {

// The linearization check of the law named `qualified` (a design's law_checks parallel its laws).
const LawCheck& law_check(const std::string& qualified) {
  for (const auto& d : project().designs)
    for (size_t i = 0; i < d.laws.size(); ++i)
      if (d.laws[i] == qualified) return d.law_checks.at(i);
  throw std::runtime_error("no law check of " + qualified);
}

// The verdict of `lc` at the range point whose text is `at`.
std::string verdict_at(const LawCheck& lc, const std::string& at) {
  for (const auto& p : lc.range)
    if (p.at == at) return p.verdict;
  return "no point '" + at + "'";
}

// Linearization verdicts over the declared range g in {1, 9.81} x eps in {0.01, 0.1, 0.5, 1}: the
// dropped-g slips show at g = 9.81 only, and the sign terms' double zero root is inconclusive.
TEST(StabilityOverTheRange, FosmcIsInconclusiveAtGOneAndUnstableAtGravity) {
  const LawCheck& fosmc = law_check("pvtol.thesis_fosmc_derived");
  EXPECT_FALSE(fosmc.decided);
  EXPECT_EQ(fosmc.at, "g = 1, eps = 0.1");
  EXPECT_EQ(fosmc.verdict, "inconclusive: 2 root(s) on the imaginary axis") << fosmc.detail;
  ASSERT_EQ(fosmc.range.size(), 8u);
  EXPECT_EQ(verdict_at(fosmc, "g = 1, eps = 0.5"), "inconclusive: 2 root(s) on the imaginary axis");
  EXPECT_EQ(verdict_at(fosmc, "g = 9.81, eps = 0.1"), "unstable: 2 root(s) in the right half-plane");
  EXPECT_EQ(verdict_at(fosmc, "g = 9.81, eps = 1"), "unstable: 2 root(s) in the right half-plane");
}

TEST(StabilityOverTheRange, DerivedBacksteppingIsUnstableOnTheAircraftEverywhere) {
  const LawCheck& bs = law_check("pvtol.thesis_bs_derived");
  for (const auto& p : bs.range) EXPECT_EQ(p.verdict.rfind("unstable", 0), 0u) << p.at << ": " << p.detail;
  EXPECT_TRUE(law_check("chain6.thesis_bs_derived").holds);
  EXPECT_TRUE(law_check("chain6.thesis_bs_derived").range.empty());  // the chain has no parameters
}

TEST(StabilityOverTheRange, FlatBacksteppingIsHurwitzAtEveryPoint) {
  const LawCheck& flat = law_check("pvtol.flat_bs");
  ASSERT_EQ(flat.range.size(), 8u);
  for (const auto& p : flat.range) EXPECT_EQ(p.verdict, "Hurwitz") << p.at << ": " << p.detail;
}

}  // namespace
}  // namespace lawgen
