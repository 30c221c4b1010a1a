// The lawgen command: reproducible output, and bad input that names file, key and problem, exits
// non-zero and leaves the output folder untouched.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string output;  // stdout and stderr
};

// `stderr_to`: "2>&1" merges stderr into the output, "2>/dev/null" drops it (under the sanitizers
// LeakSanitizer reports its suppressions there).
Result run(const std::string& args, const std::string& stderr_to = "2>&1") {
  const std::string cmd = std::string(LAWGEN_BINARY) + " " + args + " " + stderr_to;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

std::map<std::string, std::string> read_tree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    files[fs::relative(e.path(), root).generic_string()] = os.str();
  }
  return files;
}

fs::path fresh_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("lawgen_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

const std::string kSpec = LAWGEN_EXAMPLES_DIR "/pvtol/pvtol.toml";

// The files a generation owns in `folder`: those its MANIFEST lists, and the MANIFEST (a project
// may hold another project's folder inside it).
std::map<std::string, std::string> manifest_tree(const fs::path& folder) {
  std::map<std::string, std::string> all = read_tree(folder), owned;
  std::istringstream manifest(all["MANIFEST"]);
  owned["MANIFEST"] = all["MANIFEST"];
  for (std::string line; std::getline(manifest, line);)
    if (!line.empty() && line[0] != '#') owned[line] = all[line];
  return owned;
}

struct GeneratedProject {
  std::string name, spec, folder;
};

class Regeneration : public ::testing::TestWithParam<GeneratedProject> {};

TEST_P(Regeneration, IsByteIdenticalToCheckedInGeneratedFolder) {
  // Two separate processes (GiNaC's term order differs between processes), both compared with
  // the checked-in generated/ folder. On failure the diff is printed.
  const GeneratedProject& p = GetParam();
  const fs::path a = fresh_dir("regen_a"), b = fresh_dir("regen_b");
  ASSERT_EQ(run("generate " + p.spec + " --out " + a.string()).code, 0);
  ASSERT_EQ(run("generate " + p.spec + " --out " + b.string()).code, 0);
  const auto checked_in = manifest_tree(p.folder), first = read_tree(a), second = read_tree(b);
  if (first != second) {
    std::system(("diff -ru " + a.string() + " " + b.string()).c_str());
    ADD_FAILURE() << "two runs of lawgen on the same spec differ (diff above)";
  }
  if (first != checked_in) {
    const std::string diff = "diff -ru -x quadrotor " + p.folder + " " + a.string();
    std::system(diff.c_str());
    ADD_FAILURE() << "generated/ differs from what the spec gives (diff above); regenerate with "
                     "`cmake --build build --target regenerate`";
  }
  fs::remove_all(a);
  fs::remove_all(b);
}

INSTANTIATE_TEST_SUITE_P(
    Projects, Regeneration,
    ::testing::Values(GeneratedProject{"pvtol", LAWGEN_EXAMPLES_DIR "/pvtol/pvtol.toml", LAWGEN_GENERATED_DIR},
                      GeneratedProject{"quadrotor", LAWGEN_EXAMPLES_DIR "/quadrotor/quadrotor.toml",
                                       LAWGEN_GENERATED_DIR "/quadrotor"},
                      GeneratedProject{"cartpole", LAWGEN_EXAMPLES_DIR "/cartpole/cartpole.toml", LAWGEN_GENERATED_DIR "/cartpole"},
                      GeneratedProject{"acrobot", LAWGEN_EXAMPLES_DIR "/acrobot/acrobot.toml", LAWGEN_GENERATED_DIR "/acrobot"},
                      GeneratedProject{"inertia_wheel", LAWGEN_EXAMPLES_DIR "/inertia_wheel/inertia_wheel.toml",
                                       LAWGEN_GENERATED_DIR "/inertia_wheel"},
                      GeneratedProject{"tora", LAWGEN_EXAMPLES_DIR "/tora/tora.toml", LAWGEN_GENERATED_DIR "/tora"},
                      GeneratedProject{"pendubot", LAWGEN_EXAMPLES_DIR "/pendubot/pendubot.toml", LAWGEN_GENERATED_DIR "/pendubot"},
                      GeneratedProject{"ball_beam", LAWGEN_EXAMPLES_DIR "/ball_beam/ball_beam.toml",
                                       LAWGEN_GENERATED_DIR "/ball_beam"},
                      GeneratedProject{"furuta", LAWGEN_EXAMPLES_DIR "/furuta/furuta.toml", LAWGEN_GENERATED_DIR "/furuta"},
                      // The C99 variant of the PVTOL set (examples/embed_c includes it).
                      GeneratedProject{"pvtol_c99", "--lang c99 " LAWGEN_EXAMPLES_DIR "/pvtol/pvtol.toml",
                                       LAWGEN_GENERATED_DIR "/c99"}),
    [](const ::testing::TestParamInfo<GeneratedProject>& i) { return i.param.name; });

TEST(Regeneration, RewritesOnlyChangedFiles) {
  const fs::path a = fresh_dir("regen_incremental");
  ASSERT_EQ(run("generate " + kSpec + " --out " + a.string()).code, 0);
  const Result again = run("generate " + kSpec + " --out " + a.string());
  EXPECT_NE(again.output.find(", 0 changed"), std::string::npos) << again.output;
  fs::remove_all(a);
}

struct BadInput {
  std::string name;      // test name
  std::string args;      // after "generate"
  std::string file;      // expected in the message
  std::string key;       // expected in the message
  std::string problem;   // expected in the message
};

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, NamesFileKeyAndProblemAndWritesNothing) {
  const BadInput& c = GetParam();
  const fs::path out = fresh_dir("bad_input");
  { std::ofstream(out / "sentinel.hpp") << "untouched"; }
  const auto before = read_tree(out);
  const Result r = run("generate " + c.args + " --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(c.file), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(c.key), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(c.problem), std::string::npos) << r.output;
  EXPECT_EQ(read_tree(out), before) << "the output folder was touched";
  fs::remove_all(out);
}

const std::string kSpecs = LAWGEN_TEST_SPECS_DIR;

INSTANTIATE_TEST_SUITE_P(
    Cases, BadInputTest,
    ::testing::Values(
        BadInput{"malformed_toml", kSpecs + "/malformed.toml", "malformed.toml:", "", "malformed TOML"},
        BadInput{"unknown_key", kSpecs + "/unknown_key.toml", "unknown_key.toml:", "lagrangian.kinetik", "unknown key"},
        BadInput{"bad_expression", kSpecs + "/bad_expression.toml", "bad_expression.toml:", "lagrangian.forces.q", "cannot parse"},
        BadInput{"undeclared_symbol", kSpecs + "/undeclared_symbol.toml", "undeclared_symbol.toml:", "lagrangian.forces.q",
                 "undeclared symbol 'c'"},
        BadInput{"singular_mass", kSpecs + "/singular_mass.toml", "singular_mass.toml:", "lagrangian.kinetic", "singular"},
        BadInput{"missing_recipe", kSpecs + "/missing_recipe.toml", "missing_recipe.toml:", "laws.recipes", "does not exist"},
        BadInput{"nan_parameter", kSpecs + "/nan_parameter.toml", "nan_parameter.toml:", "parameters.k", "finite"},
        BadInput{"missing_spec", kSpecs + "/no_such_file.toml", "no_such_file.toml", "", "file does not exist"},
        BadInput{"set_eps_zero", kSpec + " --set eps=0", "--set", "eps", "must be nonzero"},
        BadInput{"set_negative_mass", kSpec + " --set m=-1", "--set", "m", "must be positive"},
        BadInput{"set_zero_gain", kSpec + " --set c3=0", "--set", "c3", "must be positive"},
        BadInput{"set_unknown_parameter", kSpec + " --set epsilon=0.2", "--set", "epsilon", "no parameter of that name"},
        BadInput{"set_nan", kSpec + " --set eps=nan", "--set", "eps", "is not a number"},
        BadInput{"set_not_a_number", kSpec + " --set eps=abc", "--set", "eps", "not a number"},
        BadInput{"unknown_language", kSpec + " --lang fortran", "--lang", "fortran", "not in {cxx,c99}"},
        // Two names, one index constant: refused before anything is written, in either language.
        BadInput{"index_constant_collision", kSpecs + "/index_collision.toml", "index_collision.toml", "plant mass",
                 "parameter 'K' and parameter 'k' both become the identifier 'kParamK'"},
        BadInput{"unit_ending_a_comment", kSpecs + "/bad_unit.toml", "bad_unit.toml:", "units.v", "must not contain '*/'"},
        BadInput{"unit_of_an_unknown_name", kSpecs + "/unit_of_unknown.toml", "unit_of_unknown.toml:", "units.w",
                 "not a coordinate, velocity, state or input"},
        BadInput{"index_constant_collision_c99", "--lang c99 " + kSpecs + "/index_collision.toml", "index_collision.toml",
                 "plant mass", "both become the identifier"},
        BadInput{"index_constant_of_the_units_array", kSpecs + "/units_collision.toml", "units_collision.toml",
                 "plant mass", "state 'units' and the header's kStateUnits both become the identifier 'kStateUnits'"},
        // A C-only collision (kStateUNITS in C++): refused in both languages, as every collision is.
        BadInput{"index_constant_of_the_units_array_c99", "--lang c99 " + kSpecs + "/units_collision_c99.toml",
                 "units_collision_c99.toml", "plant mass",
                 "state 'uNITS' and the header's LAWGEN_GENERATED_MASS_STATE_UNITS both become the identifier "
                 "'LAWGEN_GENERATED_MASS_STATE_UNITS'"}),
    [](const ::testing::TestParamInfo<BadInput>& i) { return i.param.name; });

TEST(Cli, CheckOfTheShippedSpecExitsZeroWithItsFindings) {
  // The thesis' designs rest on steps the aircraft cannot realize: their laws failing on it are
  // findings (exit 0). The super-twisting law has no linearization: undecided, not a failure.
  const Result r = run("check " + kSpec);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("derived law on pvtol: fails (a finding)"), std::string::npos);
  EXPECT_NE(r.output.find("derived law on pvtol: undecided: not differentiable"), std::string::npos);
  EXPECT_NE(r.output.find("derived law on pvtol: ok"), std::string::npos);
  EXPECT_EQ(r.output.find("FAILS"), std::string::npos) << r.output;
}

TEST(Cli, CheckStrictFailsEveryDerivedLawNotShownHurwitzEverywhere) {
  // The aircraft's thesis designs rest on unrealizable steps, the super-twisting law has no
  // linearization: findings by default, failures under --strict.
  const Result pvtol = run("check --strict " + kSpec);
  EXPECT_EQ(pvtol.code, 1) << pvtol.output;
  EXPECT_NE(pvtol.output.find("derived law on pvtol: FAILS (--strict: its design rests on a step the plant cannot "
                              "realize)"),
            std::string::npos)
      << pvtol.output;
  EXPECT_NE(pvtol.output.find("derived law on pvtol: FAILS (--strict: not decided at every point)"), std::string::npos);
  EXPECT_NE(pvtol.output.find("derived law check(s) FAIL (--strict)"), std::string::npos);
}

// A sweep over seven derivations (a second each in release): label slow (tests/generator/CMakeLists.txt).
TEST(CliSlow, CheckStrictPassesTheSevenBenchmarkPlants) {
  // Their LQR laws are Hurwitz at the defaults and at every point of their ranges (what the
  // README says).
  for (const std::string plant : {"inertia_wheel", "cartpole", "acrobot", "pendubot", "tora", "ball_beam", "furuta"}) {
    const Result r = run("check --strict " LAWGEN_EXAMPLES_DIR "/" + plant + "/" + plant + ".toml");
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("derived law on " + plant + ": ok"), std::string::npos) << r.output;
  }
}

TEST(Cli, CheckJsonPrintsTheShippedDerivationJson) {
  const Result r = run("check --json " + kSpec, "2>/dev/null");
  EXPECT_EQ(r.code, 0);
  std::ifstream in(LAWGEN_GENERATED_DIR "/report/derivation.json", std::ios::binary);
  std::ostringstream shipped;
  shipped << in.rdbuf();
  EXPECT_EQ(r.output, shipped.str()) << "lawgen check --json differs from generated/report/derivation.json";
}

TEST(Cli, HelpDocumentsExitCodesAndVersionIsEverywhere) {
  for (const std::string args : {"--help", "generate --help", "check --help"}) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 0) << args;
    EXPECT_NE(r.output.find("Exit codes:"), std::string::npos) << args << ": " << r.output;
    EXPECT_NE(r.output.find("2  bad input"), std::string::npos) << args;
    EXPECT_NE(r.output.find("--allow-read"), std::string::npos) << args;
  }
  for (const std::string args : {"--version", "generate --version", "check --version"}) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 0) << args;
    EXPECT_EQ(r.output.find("error"), std::string::npos) << args << ": " << r.output;
  }
}

TEST(Cli, AllowReadAdmitsAFolderOutsideTheProject) {
  const fs::path project = fresh_dir("allow_project"), shared = fresh_dir("allow_shared");
  {
    std::ifstream base(LAWGEN_TEST_SPECS_DIR "/base.toml");
    std::ofstream spec(project / "plant.toml");
    spec << base.rdbuf() << "\n[laws]\nrecipes = [\"" << (shared / "r.toml").string() << "\"]\n";
    std::ofstream(shared / "r.toml") << "[law]\nname = \"a\"\n\n[model]\nplant = \"mass\"\n\n[[step]]\nkind = \"include\"\n"
                                        "file = \"steps.toml\"\n";
    std::ofstream(shared / "steps.toml") << "[[step]]\nkind = \"backstepping\"\nname = \"bs\"\nchain = [\"q\", \"v\"]\n"
                                            "input = \"u\"\ngains = [\"1\", \"1\"]\n";
  }
  const std::string spec = (project / "plant.toml").string();
  const Result confined = run("check " + spec);
  EXPECT_EQ(confined.code, 2) << confined.output;
  EXPECT_NE(confined.output.find("leaves the project folder"), std::string::npos) << confined.output;
  const Result allowed = run("check " + spec + " --allow-read " + shared.string());
  EXPECT_EQ(allowed.code, 0) << allowed.output;
  EXPECT_NE(allowed.output.find("derived law on mass: ok"), std::string::npos) << allowed.output;
  fs::remove_all(project);
  fs::remove_all(shared);
}

TEST(Cli, SetChangesDefaultsInGeneratedCode) {
  const fs::path out = fresh_dir("set");
  ASSERT_EQ(run("generate " + kSpec + " --set eps=0.3 --set bs.c2=2.5 --out " + out.string()).code, 0);
  const auto files = read_tree(out);
  EXPECT_NE(files.at("pvtol/plant.hpp").find("kParamDefaults[] = { 1.0, 1.0, 1.0, 0.3 }"), std::string::npos);
  EXPECT_NE(files.at("chain6/laws/bs.hpp").find("{ 1.0, 2.5, 1.0, 1.0, 1.0, 1.0 }"), std::string::npos);
  // Scoped: the other laws with a c2 keep theirs (flat_bs: 0.5).
  EXPECT_NE(files.at("pvtol/laws/flat_bs.hpp").find("{ 1.0, 1.0, 1.0, 0.3, 0.5, 0.5, 0.5, 0.5,"), std::string::npos);
  // The banners say so, and the fingerprint is not the unmodified generation's.
  for (const char* f : {"pvtol/plant.hpp", "chain6/laws/bs.hpp", "registry.hpp"})
    EXPECT_NE(files.at(f).find("// With --set bs.c2=2.5 --set eps=0.3 (in the fingerprint)."), std::string::npos) << f;
  const auto shipped = read_tree(LAWGEN_GENERATED_DIR);
  auto hash = [](const std::string& text) { return text.substr(text.find("fnv1a64 "), 24); };
  EXPECT_NE(hash(files.at("chain6/laws/bs.hpp")), hash(shipped.at("chain6/laws/bs.hpp")));
  EXPECT_NE(hash(files.at("registry.hpp")), hash(shipped.at("registry.hpp")));
  fs::remove_all(out);
}

TEST(Cli, APlainSetThatSeveralLawsHaveMustNameOne) {
  const fs::path out = fresh_dir("set_ambiguous");
  const Result r = run("generate " + kSpec + " --set c1=0.8 --out " + out.string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--set: key 'c1': 3 laws have a parameter 'c1' (bs, flat_bs, thesis_bs): name one, as "
                          "--set bs.c1=VALUE"),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::is_empty(out));
  fs::remove_all(out);
}

TEST(Cli, AnotherEpsGivesAConsistentDerivationAndReport) {
  // eps enters the ASMC zero dynamics eps*theta'' = g*sin(theta): with g = 1 their roots are
  // +-sqrt(1/eps), +-3.16 at the default eps = 0.1 and +-1.83 at eps = 0.3.
  const fs::path out = fresh_dir("eps03");
  ASSERT_EQ(run("generate " + kSpec + " --set eps=0.3 --out " + out.string()).code, 0);
  const auto files = read_tree(out);
  const std::string& report = files.at("report/derivation.md");
  EXPECT_NE(report.find("zero dynamics: characteristic polynomial s^2 - 10/3"), std::string::npos);
  EXPECT_NE(report.find("roots 1.83, -1.83"), std::string::npos);
  EXPECT_EQ(report.find("s^2 - 10:"), std::string::npos);
  fs::remove_all(out);
}

}  // namespace

namespace {

TEST(Cli, TheNamespaceComesFromTheSpecAndTheCommandLineOverridesIt) {
  const fs::path project = fresh_dir("namespace_project");
  {
    std::ifstream base(LAWGEN_TEST_SPECS_DIR "/base.toml");
    std::ofstream(project / "plant.toml") << base.rdbuf() << "\n[output]\nnamespace = \"acme_ctl\"\n";
  }
  const std::string spec = (project / "plant.toml").string();
  const fs::path from_spec = project / "a", from_cli = project / "b";
  ASSERT_EQ(run("generate " + spec + " --out " + from_spec.string()).code, 0);
  ASSERT_EQ(run("generate " + spec + " --namespace rig2 --out " + from_cli.string()).code, 0);
  for (const auto& [folder, ns, macro] : {std::tuple{from_spec, "acme_ctl", "ACME_CTL"}, std::tuple{from_cli, "rig2", "RIG2"}}) {
    const auto files = read_tree(folder);
    for (const char* header : {"mass/plant.hpp", "registry.hpp", "law_table.hpp"}) {
      const std::string& text = files.at(header);
      EXPECT_NE(text.find(std::string("namespace ") + ns + " {"), std::string::npos) << header;
      EXPECT_EQ(text.find("lawgen_generated"), std::string::npos) << header;
      EXPECT_EQ(text.find("LAWGEN_GENERATED"), std::string::npos) << header;
    }
    EXPECT_NE(files.at("mass/plant.hpp").find(std::string("#ifndef ") + macro + "_PARAM_CONSTRAINT"), std::string::npos);
    EXPECT_NE(files.at("registry.hpp").find(std::string("#define ") + macro + "_PLANTS(X)"), std::string::npos);
  }
  fs::remove_all(project);
}

}  // namespace

namespace {

const std::string kQuadrotor = LAWGEN_EXAMPLES_DIR "/quadrotor/quadrotor.toml";

TEST(Cli, GenerateCheckPassesOnTheCheckedInFolderAndWritesNothing) {
  const fs::path folder = fs::path(LAWGEN_GENERATED_DIR) / "quadrotor";
  const auto before = read_tree(folder);
  const Result r = run("generate " + kQuadrotor + " --check --out " + folder.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("is up to date"), std::string::npos) << r.output;
  EXPECT_EQ(read_tree(folder), before);
}

TEST(Cli, GenerateCheckPrintsWhatWouldChangeAndExits1) {
  const fs::path out = fresh_dir("check_stale");
  ASSERT_EQ(run("generate " + kQuadrotor + " --out " + out.string()).code, 0);
  std::ofstream(out / "MANIFEST", std::ios::app) << "quadrotor/laws/old_law.hpp\n";
  std::ofstream(out / "quadrotor" / "laws" / "old_law.hpp") << "// a law the spec no longer has\n";
  const auto before = read_tree(out);
  const Result r = run("generate " + kQuadrotor + " --check --set g=1 --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("would change " + (out / "quadrotor" / "plant.hpp").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("would remove " + (out / "quadrotor" / "laws" / "old_law.hpp").string()), std::string::npos)
      << r.output;
  // The changed default, line by line: old and new value.
  EXPECT_NE(r.output.find("\n-inline constexpr double kParamDefaults[] = { 1.0, 0.02, 0.2, 9.81 };"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("\n+inline constexpr double kParamDefaults[] = { 1.0, 0.02, 0.2, 1.0 };"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("is out of date"), std::string::npos) << r.output;
  EXPECT_EQ(read_tree(out), before) << "--check wrote into the folder";
  fs::remove_all(out);
}

TEST(Cli, GenerateCheckOnAMissingFolderCreatesNothing) {
  const fs::path parent = fresh_dir("check_missing");
  const fs::path out = parent / "none";
  const Result r = run("generate " + kQuadrotor + " --check --out " + out.string());
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("would add " + (out / "MANIFEST").string()), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(parent)) << "no folder, lock or probe left";
  const Result with_depfile = run("generate " + kQuadrotor + " --check --depfile " + (parent / "d").string() + " --out " +
                                  out.string());
  EXPECT_EQ(with_depfile.code, 2) << with_depfile.output;
  EXPECT_TRUE(fs::is_empty(parent));
  fs::remove_all(parent);
}

}  // namespace

namespace {

// The angle states, which the runtime's run classes wrap: a state the dynamics see only through
// sines and cosines of integer multiples of it, alone or in sums (the acrobot's cos(q1 + q2)).
TEST(Cli, TheGeneratedPlantsMarkTheirAngles) {
  const std::map<std::string, std::string> expected{
      {"pvtol/plant.hpp", "kAngleStates[] = { 4 };"},
      {"acrobot/acrobot/plant.hpp", "kAngleStates[] = { 0, 2 };"},
      {"pendubot/pendubot/plant.hpp", "kAngleStates[] = { 0, 2 };"},
      {"cartpole/cartpole/plant.hpp", "kAngleStates[] = { 2 };"},
      {"inertia_wheel/inertia_wheel/plant.hpp", "kAngleStates[] = { 0 };"},  // the wheel's angle is unseen
      {"chain6/plant.hpp", "kNumAngleStates = 0;"}};
  for (const auto& [file, text] : expected) {
    std::ifstream in(fs::path(LAWGEN_GENERATED_DIR) / file);
    std::stringstream ss;
    ss << in.rdbuf();
    EXPECT_NE(ss.str().find(text), std::string::npos) << file << " lacks " << text;
  }
}

}  // namespace

namespace {

// The hash of a header's banner "(fnv1a64 H)" and its FINGERPRINT macro's value "0xHULL".
std::pair<std::string, std::string> banner_and_macro(const std::string& text) {
  const size_t b = text.find("(fnv1a64 ");
  const size_t m = text.find("_FINGERPRINT 0x");
  if (b == std::string::npos || m == std::string::npos) return {};
  const std::string banner = text.substr(b + 9, 16), macro = text.substr(m + 15, 16);
  return {banner, text.compare(m + 31, 3, "ULL") == 0 ? macro : ""};
}

TEST(Cli, TheFingerprintMacroIsTheBannersHashAndFollowsTheOverrides) {
  for (const char* header : {"pvtol/laws/flat_bs.hpp", "c99/pvtol/laws/flat_bs.h", "pvtol/plant.hpp", "c99/pvtol/plant.h"}) {
    const auto [banner, macro] = banner_and_macro(read_tree(LAWGEN_GENERATED_DIR).at(header));
    EXPECT_FALSE(banner.empty()) << header;
    EXPECT_EQ(macro, banner) << header;
  }
  const fs::path out = fresh_dir("fingerprint_set");
  ASSERT_EQ(run("generate " + kSpec + " --set flat_bs.c1=0.8 --out " + out.string()).code, 0);
  const auto changed = banner_and_macro(read_tree(out).at("pvtol/laws/flat_bs.hpp"));
  const auto shipped = banner_and_macro(read_tree(LAWGEN_GENERATED_DIR).at("pvtol/laws/flat_bs.hpp"));
  EXPECT_EQ(changed.second, changed.first);
  EXPECT_NE(changed.second, shipped.second) << "--set flat_bs.c1=0.8 must change flat_bs's fingerprint";
  fs::remove_all(out);
}

}  // namespace

namespace {

// Units are spec data: a parameter's `unit` and the [units] of coordinates, velocities and inputs
// reach the doc blocks of both languages' headers.
TEST(Cli, UnitsReachTheHeadersDocBlocks) {
  const fs::path out = fresh_dir("units");
  for (const char* lang : {"cxx", "c99"}) {
    const fs::path folder = out / lang;
    ASSERT_EQ(run(std::string("generate --lang ") + lang + " " + kSpecs + "/units.toml --out " + folder.string()).code, 0);
    const std::string text = read_tree(folder).at(std::string("mass/plant.") + (lang == std::string("cxx") ? "hpp" : "h"));
    EXPECT_NE(text.find("state[i], i = 0, 1, ...: q [m], v [m/s]; input[i]: u [N]."), std::string::npos) << lang << text;
    EXPECT_NE(text.find("params[0] m = 2.0 kg: the mass"), std::string::npos) << lang;
    EXPECT_NE(text.find("params[1] k = 0.5 N/m"), std::string::npos) << lang;
  }
  fs::remove_all(out);
}

// ... and the arrays a simulator reads: the plant header's kStateUnits, kInputUnits and
// kParamUnits (the C99 header's *_UNITS macros), which the registry's PlantInfo points to.
TEST(Cli, UnitsReachTheHeadersArraysAndTheRegistry) {
  const fs::path out = fresh_dir("unit_arrays");
  ASSERT_EQ(run("generate " + kSpecs + "/units.toml --out " + (out / "cxx").string()).code, 0);
  const auto cxx = read_tree(out / "cxx");
  const std::string& plant = cxx.at("mass/plant.hpp");
  EXPECT_NE(plant.find(R"(kStateUnits[] = { "m", "m/s" };)"), std::string::npos) << plant;
  EXPECT_NE(plant.find(R"(kInputUnits[] = { "N" };)"), std::string::npos) << plant;
  EXPECT_NE(plant.find(R"(kParamUnits[] = { "kg", "N/m" };)"), std::string::npos) << plant;
  const std::string& registry = cxx.at("registry.hpp");
  EXPECT_NE(registry.find("mass::kStateUnits, mass::kInputUnits, mass::kParamUnits};"), std::string::npos) << registry;
  ASSERT_EQ(run("generate --lang c99 " + kSpecs + "/units.toml --out " + (out / "c99").string()).code, 0);
  const auto c99 = read_tree(out / "c99");
  const std::string& c_plant = c99.at("mass/plant.h");
  EXPECT_NE(c_plant.find(R"(_STATE_UNITS { "m", "m/s" })"), std::string::npos) << c_plant;
  EXPECT_NE(c_plant.find(R"(_INPUT_UNITS { "N" })"), std::string::npos) << c_plant;
  EXPECT_NE(c_plant.find(R"(_PARAM_UNITS { "kg", "N/m" })"), std::string::npos) << c_plant;
  fs::remove_all(out);
}

}  // namespace
