// Smoke tests of the shipped executables on the real generated registry and the shipped examples:
// --help and --version, lawsim's law list against generated/MANIFEST, an unknown law, a minimal
// run of a real law, the constraints the spec declares, lawgen check and generate on the PVTOL
// spec, lawgen's depfile, and lawrun on a tiny scenario file, also with its own defaults from
// outside the repository root. None may end by a signal.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "json_parse.hpp"
#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

using testproc::read_file;
using testproc::Result;

const fs::path kGenerated = LAWGEN_GENERATED_DIR;
const fs::path kPvtolSpec = fs::path(LAWGEN_EXAMPLES_DIR) / "pvtol" / "pvtol.toml";

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The laws of the shipped registry, "<plant>.<law>", from the headers generated/MANIFEST lists.
std::vector<std::string> manifest_laws() {
  std::vector<std::string> laws;
  const std::regex law_header(R"(([A-Za-z_][A-Za-z0-9_]*)/laws/([A-Za-z_][A-Za-z0-9_]*)\.hpp)");
  for (const auto& line : lines_of(read_file(kGenerated / "MANIFEST"))) {
    std::smatch m;
    if (std::regex_match(line, m, law_header)) laws.push_back(m[1].str() + "." + m[2].str());
  }
  return laws;
}

class Smoke : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "lawgen-smoke-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Runs `exe` with `args`; every run is also checked not to have ended by a signal.
  Result run(const char* exe, const std::vector<std::string>& args) {
    std::vector<std::string> argv{exe};
    argv.insert(argv.end(), args.begin(), args.end());
    Result r = testproc::run(argv, dir_);
    EXPECT_LT(r.exit_code, 128) << exe << " ended by signal " << r.exit_code - 128 << "\n" << r.err;
    return r;
  }

  // Expects exit status 2 and one line "lawsim: error: ..." containing every one of `parts`.
  void expect_lawsim_refuses(const std::vector<std::string>& args, const std::vector<std::string>& parts) {
    const Result r = run(LAWSIM_EXE, args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    const auto lines = lines_of(r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_EQ(lines[0].rfind("lawsim: error: ", 0), 0u) << lines[0];
    for (const auto& part : parts) EXPECT_NE(lines[0].find(part), std::string::npos) << part << " not in: " << lines[0];
  }

  fs::path dir_;
};

TEST_F(Smoke, EveryExecutableHasHelpAndVersion) {
  for (const char* exe : {LAWGEN_EXE, LAWSIM_EXE, LAWRUN_EXE}) {
    SCOPED_TRACE(exe);
    const Result help = run(exe, {"--help"});
    EXPECT_EQ(help.exit_code, 0) << help.err;
    EXPECT_NE(help.out.find("Usage:"), std::string::npos) << help.out;
    const Result version = run(exe, {"--version"});
    EXPECT_EQ(version.exit_code, 0) << version.err;
    EXPECT_NE(version.out.find(LAWGEN_VERSION), std::string::npos) << version.out;
  }
}

TEST_F(Smoke, LawsimListsEveryLawOfTheShippedRegistry) {
  const auto laws = manifest_laws();
  ASSERT_GE(laws.size(), 10u) << "generated/MANIFEST lists too few laws";
  const Result r = run(LAWSIM_EXE, {"--list-laws"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = lines_of(r.out);
  EXPECT_EQ(lines.size(), laws.size()) << r.out;
  for (const auto& law : laws) {
    bool listed = false;
    for (const auto& line : lines) listed = listed || line.rfind(law + " ", 0) == 0;
    EXPECT_TRUE(listed) << law << " not listed in:\n" << r.out;
  }
}

TEST_F(Smoke, LawsimRefusesAnUnknownLaw) {
  expect_lawsim_refuses({"--law", "no_such.law"}, {"--law", "unknown law 'no_such.law'", "--list-laws"});
  expect_lawsim_refuses({"--law", "pvtol.flat_bss"}, {"unknown law 'pvtol.flat_bss'"});
  expect_lawsim_refuses({"--law"}, {"--law"});
}

TEST_F(Smoke, LawsimRunsARealLaw) {
  const Result r = run(LAWSIM_EXE, {"--law", "pvtol.flat_bs", "--ic", "1,0,0.3,0,0,0", "--t-end", "1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const testjson::Value v = testjson::parse(r.out);
  EXPECT_EQ(v["law"].string, "pvtol.flat_bs");
  EXPECT_EQ(v["summary"]["termination"].string, "completed");
  EXPECT_EQ(v["summary"]["final_time"].number, 1.0);
  EXPECT_EQ(v["initial_state"]["x"].number, 1.0);
}

TEST_F(Smoke, LawsimEnforcesTheConstraintsOfTheSpecAndRecipe) {
  // examples/pvtol/pvtol.toml: eps nonzero, m positive; recipes/flat_backstepping.toml: c1 positive.
  const std::string csv = (dir_ / "run.csv").string();
  expect_lawsim_refuses({"--law", "pvtol.flat_bs", "--set", "eps=0", "--csv", csv},
                        {"--set", "parameter 'eps' of plant 'pvtol' must be nonzero, got 0"});
  expect_lawsim_refuses({"--law", "pvtol.flat_bs", "--set", "law.eps=0"},
                        {"parameter 'eps' of law 'pvtol.flat_bs' must be nonzero, got 0"});
  expect_lawsim_refuses({"--law", "pvtol.flat_bs", "--set", "c1=-1"},
                        {"parameter 'c1' of law 'pvtol.flat_bs' must be positive, got -1"});
  expect_lawsim_refuses({"--law", "pvtol.thesis_asmc_derived", "--set", "plant.m=0"},
                        {"parameter 'm' of plant 'pvtol' must be positive, got 0"});
  // Gravity is declared positive: the hover thrust is g, and the Hurwitz regions hold for g > 0.
  expect_lawsim_refuses({"--law", "pvtol.flat_bs", "--set", "g=-1", "--csv", csv},
                        {"parameter 'g' of plant 'pvtol' must be positive, got -1"});
  EXPECT_FALSE(fs::exists(csv));
}

TEST_F(Smoke, LawsimStepsFromTheStartOfAFarEndTime) {
  // From the hover the steps grow tenfold each and reach t_end in a few; a step floor of
  // 16 eps t_end (3.6e-6) used to stop this run at t = 0 with step_size_too_small.
  const Result r = run(LAWSIM_EXE, {"--law", "pvtol.flat_bs", "--t-end", "1e9", "--max-steps", "1000", "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const testjson::Value v = testjson::parse(r.out);
  EXPECT_EQ(v["summary"]["termination"].string, "completed");
  EXPECT_EQ(v["summary"]["final_time"].number, 1e9);
  EXPECT_LT(v["summary"]["accepted_steps"].number, 1000);
}

TEST_F(Smoke, LawsimRefusesACsvThatWouldFillTheDisk) {
  const fs::path csv = dir_ / "run.csv";
  expect_lawsim_refuses({"--law", "pvtol.flat_bs", "--output-dt", "1e-9", "--csv", csv.string()},
                        {"--output-dt", "more than 100000 CSV rows"});
  EXPECT_FALSE(fs::exists(csv));
}

TEST_F(Smoke, LawgenChecksAndGeneratesThePvtolSpec) {
  const Result check = run(LAWGEN_EXE, {"check", kPvtolSpec.string()});
  EXPECT_LT(check.exit_code, 128) << check.err;
  EXPECT_NE(check.out.find("law pvtol.flat_bs: "), std::string::npos) << check.out;

  const fs::path out = dir_ / "generated";
  const Result generate = run(LAWGEN_EXE, {"generate", kPvtolSpec.string(), "--out", out.string()});
  ASSERT_EQ(generate.exit_code, 0) << generate.err;
  // What it writes is what is checked in (and what lawsim and lawrun are built from).
  for (const char* file : {"MANIFEST", "registry.hpp", "law_table.hpp", "pvtol/laws/flat_bs.hpp"}) {
    EXPECT_EQ(read_file(out / file), read_file(kGenerated / file)) << file;
  }
}

// --depfile names the spec, its recipe and every template, in make's syntax whatever the folder
// is called; a name no depfile can hold is bad input, and nothing is written.
TEST_F(Smoke, LawgenWritesADepfileOfEverythingItRead) {
  const fs::path project = dir_ / "my $project #1";
  fs::copy(fs::path(LAWGEN_EXAMPLES_DIR) / "quadrotor", project, fs::copy_options::recursive);
  const fs::path depfile = dir_ / "laws.d";
  const Result r = run(LAWGEN_EXE, {"generate", (project / "quadrotor.toml").string(), "--out", (dir_ / "out").string(),
                                    "--depfile", depfile.string(), "--depfile-target", (dir_ / "st amp").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string folder = dir_.string() + "/my\\ $$project\\ \\#1";
  std::vector<std::string> expected = {dir_.string() + "/st\\ amp: \\", "  " + folder + "/quadrotor.toml \\",
                                       "  " + folder + "/recipes/flat_backstepping.toml \\"};
  std::vector<std::string> templates;
  for (const auto& e : fs::directory_iterator(fs::path(LAWGEN_EXAMPLES_DIR).parent_path() / "templates"))
    if (e.path().extension() == ".mustache") templates.push_back(e.path().lexically_normal().string());
  std::sort(templates.begin(), templates.end());
  for (std::size_t i = 0; i < templates.size(); ++i)
    expected.push_back("  " + templates[i] + (i + 1 < templates.size() ? " \\" : ""));
  EXPECT_EQ(lines_of(read_file(depfile)), expected) << read_file(depfile);

  const fs::path broken = dir_ / "line\nbreak";
  fs::copy(fs::path(LAWGEN_EXAMPLES_DIR) / "quadrotor", broken, fs::copy_options::recursive);
  const fs::path refused = dir_ / "refused.d";
  const Result bad = run(LAWGEN_EXE, {"generate", (broken / "quadrotor.toml").string(), "--out",
                                      (dir_ / "out2").string(), "--depfile", refused.string()});
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("has a line break or a backslash, which a depfile cannot hold"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(refused));
  EXPECT_FALSE(fs::exists(dir_ / "out2"));
}

// A tiny scenario file over real laws: the derived backstepping law on its chain, for 1 s.
std::string tiny_scenario(const std::string& sweep) {
  return sweep + R"(
[run]
duration = 1.0

[plants.pvtol]
horizontal = ["x", "vx"]
vertical = ["y", "vy"]
roll = ["theta", "omega"]

[plants.chain6]
horizontal = ["x1", "x2"]
vertical = ["x3", "x4"]
roll = ["x5", "x6"]

[[scenario]]
name = "tiny"
title = "tiny"
figures = "4.16"
design = "3.3"
ic_coordinates = "chain6"
ic = [0.0, 0.0, 0.18, 0.0, 0.0, 0.0]
laws = ["chain6.thesis_bs_derived", "pvtol.thesis_bs_derived"]
)";
}

TEST_F(Smoke, LawrunRunsATinyScenarioFile) {
  const fs::path scenarios = dir_ / "tiny.toml";
  std::ofstream(scenarios) << tiny_scenario("");
  const fs::path out = dir_ / "out";
  const Result r = run(LAWRUN_EXE, {scenarios.string(), "--out", out.string(), "--derivation",
                                    (kGenerated / "report" / "derivation.json").string(), "--no-plots", "--jobs", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const testjson::Value summary = testjson::parse(read_file(out / "summary.json"));
  EXPECT_TRUE(summary.kind == testjson::Value::Kind::kObject || summary.kind == testjson::Value::Kind::kArray);
  EXPECT_TRUE(fs::exists(out / "report.md"));
}

// No --derivation, no --templates, and not run from the repository root (ctest runs this in the
// build tree): lawrun finds the derivation report of its laws and its templates next to itself.
TEST_F(Smoke, LawrunRunsFromAnyFolderWithItsOwnDefaults) {
  const fs::path scenarios = dir_ / "tiny.toml";
  std::ofstream(scenarios) << tiny_scenario("");
  const fs::path out = dir_ / "out";
  ASSERT_FALSE(fs::exists("generated/report/derivation.json")) << "run from a folder holding generated/";
  const Result r = run(LAWRUN_EXE, {scenarios.string(), "--out", out.string(), "--no-plots", "--jobs", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(read_file(out / "report.md").find("3.3"), std::string::npos);
  const Result help = run(LAWRUN_EXE, {"--help"});
  EXPECT_NE(help.out.find((kGenerated / "report" / "derivation.json").lexically_normal().string()), std::string::npos)
      << help.out;
}

TEST_F(Smoke, LawrunEnforcesTheConstraintsOfTheSpec) {
  const fs::path scenarios = dir_ / "tiny.toml";
  std::ofstream(scenarios) << tiny_scenario("[sweep]\neps = [0.0]\n");
  const fs::path out = dir_ / "out";
  const Result r = run(LAWRUN_EXE, {scenarios.string(), "--out", out.string(), "--derivation",
                                    (kGenerated / "report" / "derivation.json").string(), "--no-plots"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("lawrun: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("parameter 'eps' of plant 'pvtol' must be nonzero, got 0"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
