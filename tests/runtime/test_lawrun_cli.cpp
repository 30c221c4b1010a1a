// The lawrun command line: bad input is one error line naming file and key, exit status 2 and
// no output at all; a good run writes trajectories, summaries and the report, quoting the
// derivation report it is given; without gnuplot, everything but the plots is still written and
// the exit status is 1.

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>


#include <gtest/gtest.h>

#include "derivation_fixture.hpp"
#include "json_parse.hpp"
#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

using testproc::read_file;
using testproc::Result;

void write_file(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

const std::string kDerivation =
    testderivation::derivation_json({{"3.3", "§3.3 Backstepping control: the test's sentence about backstepping."}});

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
  fs::path derivation() const { return dir_ / "derivation.json"; }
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

// A region table's "converged" cells: "<n> of <total> | <percent> %".
std::string fmt_fraction(double converged, double total) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(1);
  text << static_cast<int>(converged) << " of " << static_cast<int>(total) << " | " << 100.0 * converged / total << " %";
  return text.str();
}

TEST_F(LawrunCli, AnUnknownKeyIsRejectedWithoutOutput) {
  expect_rejected(replaced(kGoodScenario, "duration = 15.0", "duration = 15.0\nspeed = 2"),
                  "scenarios.toml:3:9: key 'run.speed': unknown key");
}

TEST_F(LawrunCli, AnUnknownLawIsRejectedWithoutOutput) {
  expect_rejected(replaced(kGoodScenario, "chain6.thesis_bs_derived", "chain6.thesis_bs_typo"),
                  "key 'scenario[0].laws': unknown law 'chain6.thesis_bs_typo'");
}

TEST_F(LawrunCli, AWrongInitialConditionLengthIsRejectedWithoutOutput) {
  expect_rejected(replaced(kGoodScenario, "0.18, 0.0, 0.0, 0.0]", "0.18]"), "key 'scenario[0].ic': expected 6 values");
}

TEST_F(LawrunCli, ANaNIsRejectedWithoutOutput) {
  expect_rejected(replaced(kGoodScenario, "0.18", "nan"), "key 'scenario[0].ic[2]': expected a finite number, got nan");
}

TEST_F(LawrunCli, ADesignTheDerivationSummaryLacksIsRejectedWithoutOutput) {
  expect_rejected(replaced(kGoodScenario, "design = \"3.3\"", "design = \"3.9\""),
                  "scenario 'bs' belongs to design §3.9");
}

TEST_F(LawrunCli, AMissingDerivationReportIsRejectedWithoutOutput) {
  fs::remove(derivation());
  expect_rejected(kGoodScenario, "cannot read the derivation report");
}

TEST_F(LawrunCli, ABadLawScaleIsRejectedWithoutOutput) {
  expect_rejected(std::string(kGoodScenario) + "law_scale = { eps = [0.8] }\n",
                  "scenarios.toml:17:21: key 'scenario[0].law_scale.eps': unknown parameter 'eps': no law of the scenario has it");
}

TEST_F(LawrunCli, ABadInputBiasIsRejectedWithoutOutput) {
  expect_rejected(std::string(kGoodScenario) + "input_bias = { input = \"u9\", value = 0.5, description = \"d\" }\n",
                  "scenarios.toml:17:24: key 'scenario[0].input_bias.input': plant 'chain6' of law 'chain6.thesis_bs_derived' has "
                  "no input 'u9'");
}

// A region on the chain: its displacements x1, x3 and its angle x5 on a grid of
// 3 x 3 x 2 starts, the second slice beyond pi/2.
constexpr const char* kRegion = R"(
[[region]]
name = "roa"
title = "the chain from a grid"
ic_coordinates = "chain6"
grid = { x1 = { from = -1.0, to = 1.0, count = 3 }, x3 = { from = -1.0, to = 1.0, count = 3 }, x5 = { from = 0.0, to = 1.6, count = 2 } }
laws = ["chain6.thesis_bs_derived"]
)";

TEST_F(LawrunCli, ABadRegionIsRejectedWithoutOutput) {
  expect_rejected(std::string(kGoodScenario) + replaced(kRegion, "count = 2 }", "count = 0 }"),
                  "scenarios.toml:22:133: key 'region[0].grid.x5.count': expected 1 to 10000 values, got 0");
}

TEST_F(LawrunCli, AMissingRegionTemplateIsRejectedWithoutOutput) {
  fs::create_directories(dir_ / "templates");
  write_file(dir_ / "templates" / "figures.gp.mustache", "# no figures\n");
  write_file(scenarios(), std::string(kGoodScenario) + kRegion);
  const Result r = run({"--templates", (dir_ / "templates").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("region.gp.mustache: cannot read the region plot template"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out()));
}

TEST_F(LawrunCli, RobustnessAndRegionsAreWrittenToTheReportTheJsonAndTheGridCsv) {
  write_file(scenarios(), std::string(kGoodScenario) + kRegion + R"(
[[scenario]]
name = "bs_bias"
title = "backstepping with an input bias"
figures = "4.16-4.17"
design = "3.3"
ic_coordinates = "chain6"
ic = [0.0, 0.0, 0.18, 0.0, 0.0, 0.0]
laws = ["chain6.thesis_bs_derived"]
input_bias = { input = "u2", value = 0.5, description = "an offset" }

[robustness]
scenarios = ["bs", "bs_bias"]
)");
  const Result r = run({"--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("region roa  chain6.thesis_bs_derived  nominal: "), std::string::npos) << r.out;

  const std::string grid = read_file(out() / "regions" / "roa" / "nominal" / "chain6.thesis_bs_derived.csv");
  EXPECT_EQ(grid.rfind("x10,x30,x50,verdict,settling_time,max_abs_x5\n", 0), 0u) << grid;
  EXPECT_EQ(std::count(grid.begin(), grid.end(), '\n'), 1 + 18);

  const auto summary = testjson::parse(read_file(out() / "summary.json"));
  const auto& region = summary["regions"].items.at(0);
  EXPECT_EQ(region["starts"].number, 18.0);
  EXPECT_EQ(region["converged"].number + region["converged_after_roll"].number + region["bounded"].number +
                region["tumbling"].number + region["diverged"].number + region["stalled"].number,
            18.0);
  EXPECT_TRUE(region["image"].is_null()) << "no plots were asked for";
  const auto& rows = summary["robustness"]["runs"].items;
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1]["condition"].string, "input bias 0.5 on u2 (an offset)");
  const auto biased = testjson::parse(read_file(out() / "runs" / "bs_bias" / "nominal" /
                                                "chain6.thesis_bs_derived__dopri5.json"));
  EXPECT_EQ(biased["input_bias"]["value"].number, 0.5);

  const std::string report = read_file(out() / "report.md");
  EXPECT_NE(report.find("## Robustness"), std::string::npos);
  EXPECT_NE(report.find("| input bias 0.5 on u2 (an offset) | `bs_bias` | nominal parameters | "), std::string::npos)
      << report;
  EXPECT_NE(report.find(fmt_fraction(region["converged"].number, 18.0)), std::string::npos) << report;
}

TEST_F(LawrunCli, WithoutGnuplotEverythingButThePlotsIsWritten) {
  write_file(scenarios(), kGoodScenario);
  const Result r = run({"--gnuplot", (dir_ / "no-such-gnuplot").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("not found"), std::string::npos) << r.err;

  const fs::path stem = out() / "runs" / "bs" / "nominal" / "chain6.thesis_bs_derived__dopri5";
  EXPECT_TRUE(fs::exists(stem.string() + ".csv"));
  const auto run_json = testjson::parse(read_file(stem.string() + ".json"));
  EXPECT_EQ(run_json["verdict"]["class"].string, "converged");
  EXPECT_EQ(run_json["verdict"]["label"].string, "converged");

  const auto summary = testjson::parse(read_file(out() / "summary.json"));
  ASSERT_EQ(summary["runs"].items.size(), 1u);
  EXPECT_EQ(summary["runs"].items[0]["law"].string, "chain6.thesis_bs_derived");

  const std::string report = read_file(out() / "report.md");
  EXPECT_NE(report.find("the test's sentence about backstepping"), std::string::npos) << "quoted at run time";
  EXPECT_NE(report.find("`chain6.thesis_bs_derived` on `chain6`: dopri5: converged in 1 of 1"), std::string::npos)
      << report;
  EXPECT_NE(r.out.find("conv@9.53"), std::string::npos) << r.out;
}

// Issue #11's "done when": a scenario file of one's own, outside the repository, with neither
// `design` nor `figures`, run from another folder by relative paths; it needs no derivation report
// (the one given does not exist) and gets no thesis sections.
TEST_F(LawrunCli, AScenarioWithoutDesignRunsFromAnotherFolderWithoutADerivationReport) {
  fs::create_directories(dir_ / "mine");
  fs::create_directories(dir_ / "elsewhere");
  std::string own = replaced(kGoodScenario, "figures = \"4.16-4.17\"\n", "");
  own = replaced(own, "design = \"3.3\"\n", "");
  write_file(dir_ / "mine" / "own.toml", own);
  const Result r = testproc::run({"/usr/bin/env", "-C", (dir_ / "elsewhere").string(), LAWRUN_EXE, "../mine/own.toml",
                                  "--out", "result", "--no-plots", "--derivation", "/nonexistent/derivation.json"},
                                 dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path result = dir_ / "elsewhere" / "result";
  const std::string report = read_file(result / "report.md");
  EXPECT_EQ(report.rfind("# Simulation runs\n", 0), 0u) << report;
  EXPECT_EQ(report.find("thesis'"), std::string::npos) << report;
  EXPECT_EQ(report.find("thesis figs."), std::string::npos) << report;
  EXPECT_EQ(report.find("derivation report"), std::string::npos) << report;
  EXPECT_NE(report.find("## Scenarios\n\n### `bs`: backstepping\n"), std::string::npos) << report;
  const auto summary = testjson::parse(read_file(result / "summary.json"));
  EXPECT_TRUE(summary["derivation_report"].is_null());
  EXPECT_EQ(summary["scenario_file"].string, "../mine/own.toml");
  ASSERT_EQ(summary["runs"].items.size(), 1u);
  EXPECT_TRUE(summary["runs"].items[0]["design"].is_null());
  EXPECT_TRUE(summary["runs"].items[0]["figures"].is_null());
  EXPECT_EQ(summary["runs"].items[0]["verdict"]["class"].string, "converged");
}

// With plots: the default templates are found relative to lawrun, not to the current folder.
TEST_F(LawrunCli, AScenarioWithoutFiguresIsPlottedFromAnotherFolder) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  write_file(scenarios(), replaced(kGoodScenario, "figures = \"4.16-4.17\"\n", ""));
  const Result r = testproc::run({"/usr/bin/env", "-C", "/", LAWRUN_EXE, scenarios().string(), "--out",
                                  out().string(), "--derivation", derivation().string()},
                                 dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string script = read_file(out() / "plots" / "bs_nominal.gp");
  EXPECT_NE(script.find("'bs, "), std::string::npos) << script;
  EXPECT_EQ(script.find("thesis figs."), std::string::npos) << script;
  EXPECT_TRUE(fs::exists(out() / "plots" / "bs_nominal_states.png"));
}

TEST_F(LawrunCli, WithGnuplotTheRegionPictureIsWritten) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  write_file(scenarios(), std::string(kGoodScenario) + kRegion);
  const Result r = run();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path png = out() / "plots" / "region_roa_nominal_chain6.thesis_bs_derived.png";
  EXPECT_TRUE(fs::exists(png) && fs::file_size(png) > 0) << png;
  EXPECT_NE(read_file(out() / "report.md").find("](plots/region_roa_nominal_chain6.thesis_bs_derived.png)"),
            std::string::npos);
}

// The figures read at a glance: from the chain's start of figs. 4.16-4.17 the thesis' printed
// backstepping spins x5 (the roll angle) up to thousands of radians, so its panels show the
// angle wrapped and say how far it went; chain6.bs draws the very curves of
// chain6.thesis_bs_derived, and the legend says so (of that pair only); the aircraft's axes carry
// the spec's units.
TEST_F(LawrunCli, TheFiguresMarkARunawayAngleCoincidingCurvesAndUnits) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  std::string text = replaced(kGoodScenario, R"(laws = ["chain6.thesis_bs_derived"])",
                              R"(laws = ["chain6.thesis_bs_derived", "chain6.bs", "chain6.thesis_bs_printed", )"
                              R"("pvtol.thesis_bs_derived"])");
  write_file(scenarios(), replaced(text, "[plants.chain6]",
                                   "[plants.pvtol]\nhorizontal = [\"x\", \"vx\"]\nvertical = [\"y\", \"vy\"]\n"
                                   "roll = [\"theta\", \"omega\"]\n\n[plants.chain6]"));
  const Result r = run();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Titles are wrapped into lines joined by ."\n".: joined back by spaces here.
  std::string script = read_file(out() / "plots" / "bs_nominal.gp");
  const std::string join = "'.\"\\n\".'";
  for (std::size_t at = script.find(join); at != std::string::npos; at = script.find(join, at)) script.replace(at, join.size(), " ");
  // The states figure's roll-angle panel and the roll phase portrait, both wrapped.
  EXPECT_NE(script.find("set title 'roll angle, wrapped to (-π, π]: chain6.thesis_bs_printed reaches |x5| = "),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("roll: angle against rate, wrapped to (-π, π]"), std::string::npos) << script;
  EXPECT_NE(script.find("using 1:(wrapped($6)) with points"), std::string::npos) << script;
  EXPECT_NE(script.find("using (wrapped($6)):7 with points"), std::string::npos) << script;
  EXPECT_NE(script.find("set ylabel 'x5 / theta [rad], wrapped'"), std::string::npos) << script;
  // Unwrapped panels stay lines.
  EXPECT_NE(script.find("using 1:2 lw 1.5"), std::string::npos) << script;
  // The legend entries of a figure: the lines from its output to the next.
  const auto legend_entry = [&](const std::string& figure, const std::string& law) {
    const std::size_t from = script.find("set output 'plots/bs_nominal_" + figure + ".png'");
    const std::size_t at = script.find("title '" + law + ": ", from);
    return from == std::string::npos || at == std::string::npos ? std::string()
                                                                 : script.substr(at, script.find('\n', at) - at);
  };
  for (const char* figure : {"states", "phase"}) {
    EXPECT_NE(legend_entry(figure, "chain6.bs").find("; coincides with chain6.thesis_bs_derived (drawn over it)"),
              std::string::npos)
        << figure << "\n" << script;
    for (const char* other : {"chain6.thesis_bs_derived", "chain6.thesis_bs_printed", "pvtol.thesis_bs_derived"}) {
      const std::string entry = legend_entry(figure, other);
      EXPECT_FALSE(entry.empty()) << other;
      EXPECT_EQ(entry.find("coincides"), std::string::npos) << entry;
    }
  }
  EXPECT_NE(script.find("set xlabel 't [s]'"), std::string::npos) << script;
  EXPECT_NE(script.find("set ylabel 'x1 / x [m]'"), std::string::npos) << script;
  EXPECT_NE(script.find("set ylabel 'x6 / omega [rad/s]'"), std::string::npos) << script;
  EXPECT_TRUE(fs::exists(out() / "plots" / "bs_nominal_states.png"));
  // The run JSON gives the units too: the aircraft's from its spec, the chain's none.
  const auto summary = testjson::parse(read_file(out() / "summary.json"));
  for (const auto& run : summary["runs"].items) {
    const bool aircraft = run["law"].string == "pvtol.thesis_bs_derived";
    ASSERT_GT(run["columns"].items.size(), 5u);
    EXPECT_EQ(run["columns"].items[0]["name"].string, "t");
    EXPECT_EQ(run["columns"].items[0]["unit"].string, "s");
    EXPECT_EQ(run["columns"].items[5]["name"].string, aircraft ? "theta" : "x5");
    EXPECT_EQ(run["columns"].items[5]["unit"].string, aircraft ? "rad" : "") << run["law"].string;
    if (aircraft) {
      EXPECT_EQ(run["parameter_units"]["plant"]["eps"].string, "m");
    }
  }
}

// A region picture colours every run class of the runtime its own way, with a legend entry
// (and count) each: a slow start that converges is green like a fast one.
TEST_F(LawrunCli, TheRegionPictureHasAColourAndALegendEntryPerRunClass) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  write_file(scenarios(), std::string(kGoodScenario) + kRegion);
  const Result r = run();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string script = read_file(out() / "plots" / "region_roa_nominal_chain6.thesis_bs_derived.gp");
  std::vector<std::string> colours;
  const std::vector<std::pair<std::string, std::string>> classes{{"converged", "converged ("},
                                                                 {"converged_after_roll", "converged after a full roll ("},
                                                                 {"bounded", "bounded without converging ("},
                                                                 {"tumbling", "tumbling ("},
                                                                 {"diverged", "diverged ("},
                                                                 {"stalled", "integrator stalled ("}};
  for (std::size_t i = 0; i < classes.size(); ++i) {
    const auto& [token, label] = classes[i];
    const std::size_t clause = script.find("strcol(4) eq '" + token + "')");
    ASSERT_NE(clause, std::string::npos) << token << "\n" << script;
    const std::string line = script.substr(clause, script.find('\n', clause) - clause);
    const std::size_t rgb = line.find("lc rgb '");
    if (token == "converged") {
      EXPECT_NE(line.find("lc palette"), std::string::npos) << line;  // shaded by settling time
    } else {
      ASSERT_NE(rgb, std::string::npos) << line;
      colours.push_back(line.substr(rgb + 8, 7));
    }
    EXPECT_NE(script.find("set label " + std::to_string(i + 1) + " '" + label), std::string::npos)
        << label << "\n" << script;
  }
  std::sort(colours.begin(), colours.end());
  EXPECT_EQ(std::unique(colours.begin(), colours.end()), colours.end()) << "a colour per class";
  EXPECT_NE(script.find("set palette defined (0 '#00441b', 1 '#a1d99b')"), std::string::npos) << "greens only";
  EXPECT_NE(script.find("set xlabel 'x10'"), std::string::npos) << script;  // chain6 has no units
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
