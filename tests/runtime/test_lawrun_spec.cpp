// A lawrun scenario file that names a spec (`spec = "..."`): the shipped lawrun, whose registry is
// the PVTOL set, runs the quadrotor's law from a copy of its spec beside the scenario file in a
// folder outside the repository, started from another folder, and its summary agrees with what
// `lawsim --spec` says of the same start; a spec that is missing, wrong or cannot be compiled is
// bad input naming the scenario file, the line and the key.
//
// The run compiles the spec with the system compiler into the cache lawsim's --spec tests share
// (the same loader, the same key), so it is a codegen test like those; the refusals compile
// nothing and run under the sanitizers too.

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "json_parse.hpp"
#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

using testproc::Result;

const fs::path kExamples = LAWGEN_EXAMPLES_DIR;

void write_file(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// The quadrotor's start of lawsim's --spec tests (tests/plants/test_quadrotor_flat.cpp's numeric
// expectation): from this offset the flat backstepping law settles within 40 s.
const std::vector<std::string> kQuadrotorIc = {"1", "0", "0.5", "0", "0.2", "0"};

std::string comma_list(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

// A scenario file whose only plant and law are the spec's; `spec_line` is its first line.
std::string quadrotor_scenario(const std::string& spec_line) {
  return spec_line + R"(
[run]
duration = 40.0

[plants.quadrotor]
horizontal = ["x", "vx"]
vertical = ["y", "vy"]
roll = ["theta", "omega"]

[[scenario]]
name = "hover"
title = "the quadrotor back to hover"
ic_coordinates = "quadrotor"
ic = [)" + comma_list(kQuadrotorIc) + R"(]
laws = ["quadrotor.flat_bs"]
)";
}

class LawrunSpec : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "lawrun-spec-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    // The spec and its recipes in a folder of the scenario file's, the run started from another.
    fs::create_directories(scenario_dir() / "plant");
    fs::copy(kExamples / "quadrotor" / "recipes", scenario_dir() / "plant" / "recipes", fs::copy_options::recursive);
    fs::copy_file(kExamples / "quadrotor" / "quadrotor.toml", spec());
    fs::create_directories(elsewhere());
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path scenario_dir() const { return dir_ / "scenarios"; }
  fs::path scenarios() const { return scenario_dir() / "scenarios.toml"; }
  fs::path spec() const { return scenario_dir() / "plant" / "quadrotor.toml"; }
  fs::path elsewhere() const { return dir_ / "elsewhere"; }
  fs::path out() const { return dir_ / "out"; }

  // lawrun on scenarios() into out(), from elsewhere(), with the build's compiler unless `environment`
  // sets CXX.
  Result lawrun(std::vector<std::string> environment = {}, const std::string& cache = LAWRUN_SPEC_CACHE) const {
    if (std::none_of(environment.begin(), environment.end(), [](const std::string& e) { return e.rfind("CXX", 0) == 0; }))
      environment.push_back("CXX");
    return testproc::run({LAWRUN_EXE, scenarios().string(), "--out", out().string(), "--no-plots", "--quiet",
                          "--cache-dir", cache},
                         dir_, {elsewhere(), environment});
  }

  // Expects exit status 2, one error line holding every one of `words`, and no output folder.
  void expect_refused(const Result& r, const std::vector<std::string>& words) const {
    EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(r.err.rfind("lawrun: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    for (const auto& word : words) EXPECT_NE(r.err.find(word), std::string::npos) << "'" << word << "' not in: " << r.err;
    EXPECT_FALSE(fs::exists(out())) << "bad input must not write anything";
  }

  const std::string kCache = LAWRUN_SPEC_CACHE;
  fs::path dir_;
};

// The quadrotor is not among lawrun's built-in laws: without `spec` the file is refused.
TEST_F(LawrunSpec, AScenarioFileNamingASpecRunsItsLawsAsLawsimSpecDoes) {
  write_file(scenarios(), quadrotor_scenario("# no spec"));
  expect_refused(lawrun(), {"scenarios.toml:", "unknown plant 'quadrotor'"});

  // Relative to the scenario file's folder, not to lawrun's working folder (elsewhere()).
  write_file(scenarios(), quadrotor_scenario("spec = \"plant/quadrotor.toml\""));
  const Result r = lawrun();
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("lawrun: note: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find((scenario_dir() / "plant" / "quadrotor.toml").string()), std::string::npos) << r.err;
  const testjson::Value summary = testjson::parse(testproc::read_file(out() / "summary.json"));
  ASSERT_EQ(summary["runs"].items.size(), 1u);
  const testjson::Value& run = summary["runs"].items[0];
  EXPECT_EQ(run["law"].string, "quadrotor.flat_bs");
  EXPECT_TRUE(summary["derivation_report"].is_null()) << "no design named, no derivation report read";

  // lawsim --spec from the same start, with lawrun's [run] defaults where lawsim's differ.
  std::vector<std::string> args{LAWSIM_EXE, "--spec", spec().string(), "--cache-dir", kCache, "--law",
                                "quadrotor.flat_bs", "--ic", comma_list(kQuadrotorIc), "--t-end", "40",
                                "--divergence-bound", "1e4", "--max-steps", "1000000", "--json"};
  const Result lawsim = testproc::run(args, dir_, {elsewhere(), {"CXX"}});
  ASSERT_EQ(lawsim.exit_code, 0) << lawsim.err;
  const testjson::Value expected = testjson::parse(lawsim.out);
  EXPECT_EQ(run["verdict"]["class"].string, "converged");
  EXPECT_EQ(run["verdict"]["class"].string, expected["verdict"]["class"].string);
  // The same generated code, compiled alike, driven by the same integrator: the same numbers.
  for (const char* state : {"x", "vx", "y", "vy", "theta", "omega"}) {
    EXPECT_EQ(run["summary"]["final_state"][state].number, expected["summary"]["final_state"][state].number) << state;
  }
  EXPECT_EQ(run["summary"]["accepted_steps"].number, expected["summary"]["accepted_steps"].number);
  EXPECT_GT(run["summary"]["max_abs_state"]["x"].number, 0.9) << "the run did not start off hover";
}

// Refused before anything runs, at the `spec` key's line and column: a spec that does not exist,
// one lawgen rejects, and one that cannot be compiled for want of a compiler.
TEST_F(LawrunSpec, ABadSpecIsTheScenarioFilesKeyProblem) {
  write_file(scenarios(), quadrotor_scenario("spec = \"plant/missing.toml\""));
  expect_refused(lawrun(), {scenarios().string() + ":1:8: key 'spec': ", "missing.toml", "does not exist"});

  write_file(spec(), "[plant]\nname = \"x\"\nstates = [\n");
  write_file(scenarios(), quadrotor_scenario("\nspec = \"plant/quadrotor.toml\""));
  expect_refused(lawrun(), {scenarios().string() + ":2:8: key 'spec': ", spec().string() + ":3:", "malformed TOML"});

  fs::copy_file(kExamples / "quadrotor" / "quadrotor.toml", spec(), fs::copy_options::overwrite_existing);
  expect_refused(lawrun({"CXX=" + (dir_ / "no-such-c++").string()}),
                 {scenarios().string() + ":2:8: key 'spec': ", "no-such-c++", "not an executable file"});

  // docs/SECURITY.md's cache rules hold for lawrun as for lawsim: the loader is the same.
  const fs::path open_cache = dir_ / "open-cache";
  fs::create_directory(open_cache);
  fs::permissions(open_cache, fs::perms::all);
  expect_refused(lawrun({}, open_cache.string()),
                 {scenarios().string() + ":2:8: key 'spec': ", "refusing the cache folder", "writable by others"});

  write_file(scenarios(), quadrotor_scenario("spec = 3"));
  expect_refused(lawrun(), {scenarios().string() + ":1:8: key 'spec': expected a string"});
}

}  // namespace
