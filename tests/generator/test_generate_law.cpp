// lawgen generate --law: the shipped lawgen on specs/law_selection (mass.lqr on the spec's plant,
// chain2.bs and chain3.bs on two integrator chains). A selection writes the named laws, the
// plants they need and, for C++, the law table and a registry of just those; the MANIFEST names
// them; the headers are those of a full generation byte for byte; --check compares with it; and
// --law never removes the files of a generation made without it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "lawgen_process.hpp"

namespace {

namespace fs = std::filesystem;
using lawgen_test::fresh_dir;
using lawgen_test::read_file;
using lawgen_test::read_tree;
using lawgen_test::Result;
using lawgen_test::run_command;
using lawgen_test::run_lawgen;

const std::string kSpec = LAWGEN_TEST_SPECS_DIR "/law_selection/laws.toml";

Result generate(const std::string& args, const fs::path& out) {
  return run_lawgen("generate " + kSpec + " " + args + " --out " + out.string());
}

// The MANIFEST's entries (its lines that are not comments).
std::set<std::string> manifest_entries(const fs::path& folder) {
  std::set<std::string> entries;
  std::istringstream in(read_file(folder / "MANIFEST"));
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') entries.insert(line);
  return entries;
}

// Every regular file below `folder`, relative to it.
std::set<std::string> files_in(const fs::path& folder) {
  std::set<std::string> files;
  for (const auto& [path, content] : read_tree(folder))
    if (content != "/") files.insert(path);
  return files;
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// The registry in `out` compiles on its own and lists that many plants, laws and design maps.
void expect_registry_compiles(const fs::path& out, int plants, int laws, int maps) {
  const fs::path source = out.parent_path() / "use_registry.cpp";
  std::ostringstream code;
  code << "#include \"registry.hpp\"\n"
       << "static_assert(lawgen_generated::kPlants.size() == " << plants << ", \"plants\");\n"
       << "static_assert(lawgen_generated::kLaws.size() == " << laws << ", \"laws\");\n"
       << "static_assert(lawgen_generated::kDesignMaps.size() == " << maps << ", \"design maps\");\n";
  write_file(source, code.str());
  const Result compiled = run_command(std::string(LAWGEN_TEST_CXX) + " -std=c++17 -fsyntax-only -Wall -Wextra -Werror -I" +
                                      out.string() + " " + source.string());
  EXPECT_EQ(compiled.code, 0) << compiled.output;
}

class GenerateLaw : public ::testing::Test {
 protected:
  // One full generation of the spec, for the byte comparisons.
  static void SetUpTestSuite() {
    full_ = new fs::path(fresh_dir("law_full"));
    const Result r = generate("", *full_);
    ASSERT_EQ(r.code, 0) << r.output;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*full_);
    delete full_;
  }
  static fs::path* full_;
};

fs::path* GenerateLaw::full_ = nullptr;

TEST_F(GenerateLaw, WritesTheNamedLawItsPlantAndARegistryOfJustThat) {
  const fs::path out = fresh_dir("law_lqr") / "out";
  const Result r = generate("--law mass.lqr", out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("1 plant(s), 1 law(s) of 3 (--law); 4 file(s)"), std::string::npos) << r.output;
  const std::set<std::string> expected = {"law_table.hpp", "mass/laws/lqr.hpp", "mass/plant.hpp", "registry.hpp"};
  EXPECT_EQ(manifest_entries(out), expected);
  std::set<std::string> on_disk = expected;
  on_disk.insert("MANIFEST");
  EXPECT_EQ(files_in(out), on_disk);
  EXPECT_EQ(read_file(out / "MANIFEST").rfind("# Laws (generate --law): mass.lqr\n# Files written by lawgen ", 0), 0u)
      << read_file(out / "MANIFEST");
  for (const char* header : {"mass/laws/lqr.hpp", "mass/plant.hpp", "law_table.hpp"})
    EXPECT_EQ(read_file(out / header), read_file(*full_ / header)) << header << " differs from the full generation's";

  // The registry describes the one law, and compiles on its own.
  const std::string registry = read_file(out / "registry.hpp");
  EXPECT_NE(registry.find("\"mass.lqr\""), std::string::npos);
  EXPECT_EQ(registry.find("chain2"), std::string::npos) << registry;
  EXPECT_NE(registry.find("std::array<const LawInfo*, 1> kLaws"), std::string::npos) << registry;
  expect_registry_compiles(out, 1, 1, 0);
}

TEST_F(GenerateLaw, TakesTheShortNameWhenOnlyOnePlantHasIt) {
  const fs::path root = fresh_dir("law_short");
  ASSERT_EQ(generate("--law lqr", root / "short").code, 0);
  ASSERT_EQ(generate("--law mass.lqr", root / "qualified").code, 0);
  EXPECT_EQ(read_tree(root / "short"), read_tree(root / "qualified"));
  // One name per --law: a SPEC after it is the spec, not a second name.
  const Result spec_after = run_lawgen("generate --law lqr " + kSpec + " --out " + (root / "spec_after").string());
  ASSERT_EQ(spec_after.code, 0) << spec_after.output;
  EXPECT_EQ(read_tree(root / "spec_after"), read_tree(root / "qualified"));
  // So do --set and --allow-read, the other repeatable options.
  const Result set_before_spec = run_lawgen("generate --law lqr --set k=0.7 " + kSpec + " --out " + (root / "set").string());
  ASSERT_EQ(set_before_spec.code, 0) << set_before_spec.output;
  EXPECT_NE(read_file(root / "set" / "mass" / "plant.hpp").find("--set k=0.7"), std::string::npos);
  const Result allow_before_spec =
      run_lawgen("generate --law lqr --allow-read " + root.string() + " " + kSpec + " --out " + (root / "allow").string());
  ASSERT_EQ(allow_before_spec.code, 0) << allow_before_spec.output;
  EXPECT_EQ(read_tree(root / "allow"), read_tree(root / "qualified"));

  // Two laws, in the project's order whatever the command line's; a repeated name counts once.
  const Result two = generate("--law chain3.bs --law lqr --law mass.lqr", root / "two");
  ASSERT_EQ(two.code, 0) << two.output;
  EXPECT_EQ(manifest_entries(root / "two"),
            (std::set<std::string>{"chain3/laws/bs.hpp", "chain3/plant.hpp", "law_table.hpp", "mass/laws/lqr.hpp",
                                   "mass/plant.hpp", "registry.hpp"}));
  EXPECT_EQ(read_file(root / "two" / "MANIFEST").rfind("# Laws (generate --law): mass.lqr, chain3.bs\n", 0), 0u);
}

TEST_F(GenerateLaw, UnknownOrAmbiguousNamesAreBadInputAndWriteNothing) {
  const fs::path root = fresh_dir("law_bad");
  const fs::path out = root / "out";
  ASSERT_EQ(generate("--law chain2.bs", out).code, 0);
  const auto before = read_tree(root);

  const Result unknown = generate("--law chain2.bs --law nosuch", out);
  EXPECT_EQ(unknown.code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("lawgen: error: --law: no law 'nosuch' in " + kSpec +
                                " (laws: mass.lqr, chain2.bs, chain3.bs)"),
            std::string::npos)
      << unknown.output;
  const Result ambiguous = generate("--law bs", out);
  EXPECT_EQ(ambiguous.code, 2) << ambiguous.output;
  EXPECT_NE(ambiguous.output.find("--law: law 'bs' is ambiguous in " + kSpec + ": chain2.bs, chain3.bs"),
            std::string::npos)
      << ambiguous.output;
  EXPECT_EQ(read_tree(root), before);
}

TEST_F(GenerateLaw, NeverThinsOutAGenerationMadeWithoutIt) {
  const fs::path root = fresh_dir("law_full_kept");
  fs::copy(*full_, root / "out", fs::copy_options::recursive);
  const auto before = read_tree(root);
  for (const std::string check : {"", " --check"}) {
    const Result r = generate("--law mass.lqr" + check, root / "out");
    EXPECT_EQ(r.code, 2) << check << "\n" << r.output;
    EXPECT_NE(r.output.find("holds a generation made without --law; writing only the laws named would remove"),
              std::string::npos)
        << r.output;
  }
  // The lock file beside the folder is all the refused write leaves.
  fs::remove(root / "out.lawgen-lock");
  EXPECT_EQ(read_tree(root), before);

  // A full generation replaces a --law one, and one selection another: the MANIFEST says which.
  ASSERT_EQ(generate("--law mass.lqr", root / "sel").code, 0);
  ASSERT_EQ(generate("--law chain2.bs", root / "sel").code, 0);
  EXPECT_FALSE(fs::exists(root / "sel" / "mass" / "laws" / "lqr.hpp"));
  EXPECT_EQ(manifest_entries(root / "sel"),
            (std::set<std::string>{"chain2/laws/bs.hpp", "chain2/plant.hpp", "law_table.hpp", "registry.hpp"}));
  ASSERT_EQ(generate("", root / "sel").code, 0);
  EXPECT_EQ(manifest_entries(root / "sel"), manifest_entries(*full_));
}

TEST_F(GenerateLaw, CheckComparesWithTheSelectionsFiles) {
  const fs::path out = fresh_dir("law_check") / "out";
  ASSERT_EQ(generate("--law chain3.bs", out).code, 0);
  const Result same = generate("--law chain3.bs --check", out);
  EXPECT_EQ(same.code, 0) << same.output;
  EXPECT_NE(same.output.find("is up to date"), std::string::npos) << same.output;

  const fs::path law = out / "chain3" / "laws" / "bs.hpp";
  const std::string text = read_file(law);
  const size_t line = text.find('\n', text.size() / 2) + 1;  // an edit between two lines
  write_file(law, text.substr(0, line) + "// edited\n" + text.substr(line));
  const auto edited = read_tree(out);
  const Result changed = generate("--law chain3.bs --check", out);
  EXPECT_EQ(changed.code, 1) << changed.output;
  EXPECT_NE(changed.output.find("would change " + law.string()), std::string::npos) << changed.output;
  EXPECT_NE(changed.output.find("-// edited"), std::string::npos) << changed.output;
  EXPECT_NE(changed.output.find("1 file(s) differ"), std::string::npos) << changed.output;

  // Another selection would remove this one's law and write its own.
  const Result other = generate("--law mass.lqr --check", out);
  EXPECT_EQ(other.code, 1) << other.output;
  EXPECT_NE(other.output.find("would remove " + law.string()), std::string::npos) << other.output;
  EXPECT_NE(other.output.find("would add " + (out / "mass" / "laws" / "lqr.hpp").string()), std::string::npos)
      << other.output;
  EXPECT_EQ(read_tree(out), edited);
}

TEST_F(GenerateLaw, C99HoldsTheLawAndItsPlantOnly) {
  const fs::path out = fresh_dir("law_c99") / "out";
  const Result r = generate("--lang c99 --law chain3.bs", out);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(manifest_entries(out), (std::set<std::string>{"chain3/laws/bs.h", "chain3/plant.h"}));
  const fs::path full_c99 = out.parent_path() / "full";
  ASSERT_EQ(generate("--lang c99", full_c99).code, 0);
  EXPECT_EQ(read_file(out / "chain3" / "laws" / "bs.h"), read_file(full_c99 / "chain3" / "laws" / "bs.h"));
}

// [output] lang in the spec chooses the language; --lang overrides it.
TEST_F(GenerateLaw, TheSpecsOutputLangIsTheDefault) {
  const fs::path root = fresh_dir("law_lang");
  fs::copy(fs::path(kSpec).parent_path(), root / "spec", fs::copy_options::recursive);
  const fs::path spec = root / "spec" / "laws.toml";
  write_file(spec, read_file(kSpec) + "\n[output]\nlang = \"c99\"\n");
  ASSERT_EQ(run_lawgen("generate " + spec.string() + " --law chain2.bs --out " + (root / "c").string()).code, 0);
  EXPECT_EQ(manifest_entries(root / "c"), (std::set<std::string>{"chain2/laws/bs.h", "chain2/plant.h"}));
  ASSERT_EQ(run_lawgen("generate " + spec.string() + " --lang cxx --law chain2.bs --out " + (root / "cxx").string()).code, 0);
  EXPECT_EQ(manifest_entries(root / "cxx"),
            (std::set<std::string>{"chain2/laws/bs.hpp", "chain2/plant.hpp", "law_table.hpp", "registry.hpp"}));
}

// A law on a design model brings the true plant its design map leads to: the registry's map
// needs that plant's entry. On the shipped PVTOL spec (a whole derivation: release only), every
// header the same bytes as the checked-in generated/.
TEST(GenerateLawSlow, ADesignModelsLawBringsTheTruePlant) {
  const fs::path out = fresh_dir("law_pvtol") / "out";
  const Result r = run_lawgen("generate " LAWGEN_EXAMPLES_DIR "/pvtol/pvtol.toml --law chain6.thesis_bs_derived --out " +
                              out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::set<std::string> expected = {"chain6/laws/thesis_bs_derived.hpp", "chain6/plant.hpp", "law_table.hpp",
                                          "pvtol/plant.hpp", "registry.hpp"};
  EXPECT_EQ(manifest_entries(out), expected);
  for (const auto& file : expected) {
    if (file == "registry.hpp") continue;  // of this selection, compiled below
    EXPECT_EQ(read_file(out / file), read_file(fs::path(LAWGEN_GENERATED_DIR) / file)) << file;
  }
  expect_registry_compiles(out, 2, 1, 1);
}

}  // namespace
