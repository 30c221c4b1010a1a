// The lawrun command line: bad input is one error line naming file and key, exit status 2 and
// no output at all; a good run writes trajectories, summaries and the report, quoting the
// derivation report it is given; without gnuplot, everything but the plots is still written and
// the exit status is 1.

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>


#include <gtest/gtest.h>

#include "json_parse.hpp"
#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

using testproc::read_file;
using testproc::Result;

void write_file(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

constexpr const char* kDerivation = R"(# Derivation report

## Summary

- §3.3 Backstepping control: the test's sentence about backstepping.

## Errata
)";

// One converging run: lawgen's derivation of the thesis' backstepping, on the chain.
constexpr const char* kGoodScenario = R"([run]
duration = 15.0

[plants.chain6]
horizontal = ["x1", "x2"]
vertical = ["x3", "x4"]
roll = ["x5", "x6"]

[[scenario]]
name = "bs"
title = "backstepping"
figures = "4.16-4.17"
design = "3.3"
ic_coordinates = "chain6"
ic = [0.0, 0.0, 0.18, 0.0, 0.0, 0.0]
laws = ["chain6.thesis_bs_derived"]
)";

class LawrunCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "lawrun-cli-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    write_file(derivation(), kDerivation);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path scenarios() const { return dir_ / "scenarios.toml"; }
  fs::path derivation() const { return dir_ / "derivation.md"; }
  fs::path out() const { return dir_ / "out"; }

  // Runs lawrun on scenarios() into out(), with `extra` arguments.
  Result run(const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{LAWRUN_EXE, scenarios().string(), "--out", out().string(), "--derivation",
                                  derivation().string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return testproc::run(args, dir_);
  }

  // Expects exit status 2, one error line containing `part`, and no output folder.
  void expect_rejected(const std::string& scenario_text, const std::string& part) {
    write_file(scenarios(), scenario_text);
    const Result r = run();
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.rfind("lawrun: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' not in: " << r.err;
    EXPECT_FALSE(fs::exists(out())) << "bad input must not write anything";
  }

  fs::path dir_;
};

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

TEST_F(LawrunCli, AnUnknownKeyIsRejectedWithoutOutput) {
  expect_rejected(replaced(kGoodScenario, "duration = 15.0", "duration = 15.0\nspeed = 2"),
                  "scenarios.toml:3: run.speed: unknown key");
}

TEST_F(LawrunCli, AnUnknownLawIsRejectedWithoutOutput) {
  expect_rejected(replaced(kGoodScenario, "chain6.thesis_bs_derived", "chain6.thesis_bs_typo"),
                  "scenario[0].laws: unknown law 'chain6.thesis_bs_typo'");
}

TEST_F(LawrunCli, AWrongInitialConditionLengthIsRejectedWithoutOutput) {
  expect_rejected(replaced(kGoodScenario, "0.18, 0.0, 0.0, 0.0]", "0.18]"), "scenario[0].ic: expected 6 values");
}

TEST_F(LawrunCli, ANaNIsRejectedWithoutOutput) {
  expect_rejected(replaced(kGoodScenario, "0.18", "nan"), "scenario[0].ic[2]: expected a finite number, got nan");
}

TEST_F(LawrunCli, ADesignTheDerivationSummaryLacksIsRejectedWithoutOutput) {
  expect_rejected(replaced(kGoodScenario, "design = \"3.3\"", "design = \"3.9\""),
                  "scenario 'bs' belongs to design §3.9");
}

TEST_F(LawrunCli, AMissingDerivationReportIsRejectedWithoutOutput) {
  fs::remove(derivation());
  expect_rejected(kGoodScenario, "cannot read the derivation report");
}

TEST_F(LawrunCli, WithoutGnuplotEverythingButThePlotsIsWritten) {
  write_file(scenarios(), kGoodScenario);
  const Result r = run({"--gnuplot", (dir_ / "no-such-gnuplot").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("not found"), std::string::npos) << r.err;

  const fs::path stem = out() / "runs" / "bs" / "nominal" / "chain6.thesis_bs_derived__dopri5";
  EXPECT_TRUE(fs::exists(stem.string() + ".csv"));
  const auto run_json = testjson::parse(read_file(stem.string() + ".json"));
  EXPECT_EQ(run_json["verdict"]["kind"].string, "converged");

  const auto summary = testjson::parse(read_file(out() / "summary.json"));
  ASSERT_EQ(summary["runs"].items.size(), 1u);
  EXPECT_EQ(summary["runs"].items[0]["law"].string, "chain6.thesis_bs_derived");

  const std::string report = read_file(out() / "report.md");
  EXPECT_NE(report.find("the test's sentence about backstepping"), std::string::npos) << "quoted at run time";
  EXPECT_NE(report.find("`chain6.thesis_bs_derived` on `chain6`: dopri5: converged in 1 of 1"), std::string::npos)
      << report;
  EXPECT_NE(r.out.find("conv@9.53"), std::string::npos) << r.out;
}

TEST_F(LawrunCli, WithGnuplotTheFiguresAreWritten) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  write_file(scenarios(), kGoodScenario);
  const Result r = run();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* figure : {"states", "phase", "surfaces", "inputs"}) {
    const fs::path png = out() / "plots" / (std::string("bs_nominal_") + figure + ".png");
    EXPECT_TRUE(fs::exists(png) && fs::file_size(png) > 0) << png;
  }
}

}  // namespace
