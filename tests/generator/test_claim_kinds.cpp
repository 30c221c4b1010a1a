// The claim kinds beyond expressions (label, definition, structure, notation, text): their
// verdicts on the thesis rows, read from the shipped derivation.json (what lawgen writes), and a
// mutated copy of the recipes in which each claim is corrected, so that each verdict must turn:
// a check that always says "mislabelled" or "misdefined" fails here.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "json_parse.hpp"
#include "subprocess.hpp"
#include "spec/project.hpp"

namespace {

using testjson::Value;

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const Value& shipped() {
  static const Value doc = testjson::parse(read(std::filesystem::path(LAWGEN_GENERATED_DIR) / "report" / "derivation.json"));
  return doc;
}

// The one claim of `kind` in §section at (eq) whose description contains `what`.
const Value& claim(const std::string& section, const std::string& eq, const std::string& kind, const std::string& what = "") {
  const Value* found = nullptr;
  for (const auto& d : shipped()["designs"].items)
    if (d["section"].string == section)
      for (const auto& c : d["claims"].items)
        if (c["eq"].string == eq && c["kind"].string == kind && c["what"].string.find(what) != std::string::npos) {
          EXPECT_EQ(found, nullptr) << "two claims match (" << eq << ") " << kind;
          found = &c;
        }
  if (!found) throw std::runtime_error("no " + kind + " claim (" + eq + ") in §" + section);
  return *found;
}

TEST(ClaimKinds, LabelsNameTheQuantityTheLineIs) {
  EXPECT_EQ(claim("3.3", "3.53", "label")["verdict"].string, "mislabelled");
  EXPECT_EQ(claim("3.3", "3.53", "label")["note"].string, "mislabelled: is V3', labelled V2'");
  EXPECT_EQ(claim("3.3", "3.60", "label")["note"].string.rfind("mislabelled: is V4', labelled V3'", 0), 0u);
  EXPECT_EQ(claim("3.3", "3.70", "label")["note"].string.rfind("mislabelled: is z5', labelled z4'", 0), 0u);
}

TEST(ClaimKinds, DefinitionsAgainstTheRecursionsVariables) {
  EXPECT_EQ(claim("3.3", "3.36", "definition")["verdict"].string, "agrees");
  EXPECT_EQ(claim("3.3", "3.43", "definition")["note"].string, "misdefined: the right side is x3, defined as x2");
  EXPECT_EQ(claim("3.3", "3.50", "definition")["note"].string, "misdefined: the right side is x4, defined as x3");
}

TEST(ClaimKinds, StructureNotationAndText) {
  EXPECT_EQ(claim("3.1", "3.8", "structure")["verdict"].string, "structure slip");
  EXPECT_EQ(claim("3.1", "Th. 1", "structure")["verdict"].string, "structure slip");
  EXPECT_NE(claim("3.1", "Th. 1", "structure")["note"].string.find("(statement) - (proof) = -2*k2*w + 2*s_2"),
            std::string::npos);
  EXPECT_EQ(claim("2.4.1", "2.1", "notation", "xi")["verdict"].string, "inconsistent notation");
  EXPECT_EQ(claim("2.4.1", "2.1", "notation", "roll")["verdict"].string, "inconsistent notation");
  const Value& phase = claim("3.1", "§3.1", "text");
  EXPECT_EQ(phase["verdict"].string, "does not follow");
  EXPECT_NE(phase["note"].string.find("at all 8 points"), std::string::npos) << phase["note"].string;
  EXPECT_EQ(claim("3.1", "Th. 1", "text")["verdict"].string, "does not follow");
}

// Replaces the one occurrence of `from` in `text` (failing the test when it is not there once).
void replace_once(std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  ASSERT_EQ(text.find(from, at + 1), std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// Each slip corrected in a copy of the recipes (only the three thesis designs, to stay quick):
// the verdict must become "agrees", or turn where the claim was right.
TEST(ClaimKinds, CorrectedClaimsTurnTheirVerdicts) {
  namespace fs = std::filesystem;
  std::string dir = (fs::temp_directory_path() / "claimkinds-XXXXXX").string();
  ASSERT_NE(::mkdtemp(dir.data()), nullptr);
  fs::copy(LAWGEN_EXAMPLES_DIR "/pvtol", dir, fs::copy_options::recursive);
  auto edit = [&](const std::string& file, const std::vector<std::pair<std::string, std::string>>& changes) {
    std::string text = read(fs::path(dir) / file);
    for (const auto& [from, to] : changes) replace_once(text, from, to);
    std::ofstream(fs::path(dir) / file) << text;
  };
  const std::string recipes = read(fs::path(dir) / "pvtol.toml");
  const size_t begin = recipes.find("recipes = ["), end = recipes.find(']', begin);
  edit("pvtol.toml", {{recipes.substr(begin, end - begin + 1),
                       R"(recipes = ["recipes/thesis_model.toml", "recipes/thesis_asmc.toml", "recipes/thesis_backstepping.toml"])"}});
  edit("recipes/thesis_backstepping.toml",
       {{"label = \"V2'\"", "label = \"V3'\""},                     // (3.53) labelled as what it is
        {"defines = \"x2\"\nthesis = \"z2 + alpha2\"", "defines = \"x3\"\nthesis = \"z2 + alpha2\""},  // (3.43)
        {"defines = \"x2\"\nthesis = \"z1 + alpha1\"", "defines = \"x3\"\nthesis = \"z1 + alpha1\""},  // (3.36) broken
        {"thesis = \"-z1 - z2 + z3\"", "thesis = \"-4*x1 - z1 - z2 + z3\""}});  // (3.55) as the printed alpha3 gives
  edit("recipes/thesis_asmc.toml",
       {{"second = [\"-s_2 + k2*w\"]", "second = [\"s_2 - k2*w\"]"},  // Theorem 1 consistent
        {"relation = \"distinct\"", "relation = \"same\""},
        {"acceleration = \"g/eps*sin(theta)\"", "acceleration = \"-g/eps*sin(theta)\""}});
  edit("recipes/thesis_model.toml", {{"\"(2.1)\" = \"xi = [y, z]\"", "\"(2.1)\" = \"xi = [x, y]\""}});
  const auto project = lawgen::load_project(dir + "/pvtol.toml", lawgen::Overrides{});
  fs::remove_all(dir);
  auto find = [&](const std::string& section, const std::string& eq, const std::string& kind, const std::string& what) {
    for (const auto& d : project->designs)
      if (d.section == section)
        for (const auto& c : d.claims)
          if (c.eq == eq && c.kind == kind && c.what.find(what) != std::string::npos) return c;
    throw std::runtime_error("no " + kind + " claim (" + eq + ")");
  };
  auto verdict = [&](const std::string& section, const std::string& eq, const std::string& kind, const std::string& what) {
    return lawgen::verdict_name(find(section, eq, kind, what).verdict);
  };
  const lawgen::ClaimOutcome z2 = find("3.3", "3.55", "expression", "");
  EXPECT_EQ(lawgen::verdict_name(z2.verdict), "differs");
  EXPECT_NE(z2.note.find("inherited from (3.54): it agrees with the printed alpha3"), std::string::npos) << z2.note;
  EXPECT_EQ(verdict("3.3", "3.53", "label", ""), "agrees");
  EXPECT_EQ(verdict("3.3", "3.43", "definition", ""), "agrees");
  EXPECT_EQ(verdict("3.3", "3.36", "definition", ""), "misdefined");
  EXPECT_EQ(verdict("3.1", "Th. 1", "structure", ""), "agrees");
  EXPECT_EQ(verdict("3.1", "3.8", "structure", ""), "agrees");
  EXPECT_EQ(verdict("3.1", "§3.1", "text", ""), "agrees");
  EXPECT_EQ(verdict("2.4.1", "2.1", "notation", "xi"), "agrees");
}

}  // namespace

namespace {

// Expression rows say what they were checked against; (3.55) agrees only with the corrected
// alpha3, which shows (3.54)'s printed alpha3 to be a typo; (3.54)'s V3' is a slip of its own.
TEST(ClaimKinds, RowsSayWhatTheyAreCheckedAgainst) {
  const std::string z2 = claim("3.3", "3.55", "expression")["note"].string;
  EXPECT_EQ(z2.rfind("checked against the corrected predecessors: ", 0), 0u) << z2;
  EXPECT_NE(z2.find("agrees only with the corrected alpha3: with the printed alpha3 of (3.54) in (3.51) it would be "
                    "-4*x1 - z1 - z2 + z3"),
            std::string::npos)
      << z2;
  EXPECT_NE(z2.find("(3.54)'s printed alpha3 is a typo"), std::string::npos) << z2;
  EXPECT_NE(claim("3.3", "3.54", "expression", "V3'")["note"].string.find("new slip: "), std::string::npos);
  // (3.58) flips the sign of (3.56)'s 3*x1: a slip of its own, beside the 2*z2 it inherits.
  EXPECT_NE(claim("3.3", "3.58", "expression")["note"].string.find("new slip: with the printed (3.56) it would be "
                                                                  "3*x1 - 4*z1 - 2*z2 + 3*z3 + z4 + alpha4 (thesis - that = -6*x1)"),
            std::string::npos);
  int rows_373 = 0;
  for (const auto& d : shipped()["designs"].items)
    for (const auto& c : d["claims"].items) rows_373 += c["eq"].string == "3.73";
  EXPECT_EQ(rows_373, 1);
}

}  // namespace

namespace {

// A label that names no candidate is bad input: the file, line and key, exit 2, nothing written.
TEST(ClaimKinds, UnknownLabelIsAClearErrorOfTheShippedBinary) {
  namespace fs = std::filesystem;
  std::string dir = (fs::temp_directory_path() / "claimlabel-XXXXXX").string();
  ASSERT_NE(::mkdtemp(dir.data()), nullptr);
  fs::copy(LAWGEN_EXAMPLES_DIR "/pvtol", dir, fs::copy_options::recursive);
  std::string spec = read(fs::path(dir) / "pvtol.toml");
  const size_t begin = spec.find("recipes = ["), end = spec.find(']', begin);
  spec.replace(begin, end - begin + 1, R"(recipes = ["recipes/thesis_backstepping.toml"])");
  std::ofstream(fs::path(dir) / "pvtol.toml") << spec;
  std::string recipe = read(fs::path(dir) / "recipes" / "thesis_backstepping.toml");
  replace_once(recipe, "label = \"V2'\"", "label = \"V9'\"");
  std::ofstream(fs::path(dir) / "recipes" / "thesis_backstepping.toml") << recipe;
  const auto r = testproc::run({LAWGEN_BINARY, "generate", dir + "/pvtol.toml", "--out", dir + "/out"}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("thesis_backstepping.toml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("label 'V9'' is not one of the candidates"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out"));
  fs::remove_all(dir);
}

}  // namespace
