// Region-of-attraction grids ([[region]]): parsing and its bad inputs, the verdicts of a tiny
// grid of real runs (a start known to converge converges, one on its side is flagged), the grid
// CSV, and the report's robustness and region sections and summary.json carrying the runs'
// numbers.

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "derivation_fixture.hpp"
#include "json_parse.hpp"
#include "lawrun/report/derivation_summary.hpp"
#include "lawrun/running/region.hpp"
#include "lawrun/report/report.hpp"
#include "lawrun/running/runner.hpp"
#include "lawrun/scenario/scenario.hpp"
#include "lawrun_registry.hpp"
#include "scenario_parsing.hpp"
#include "subprocess.hpp"

namespace {

using lawrun_test::error_of;
using lawrun_test::expect_error;
using lawrun_test::parse;
using lawrun_test::registry;

namespace fs = std::filesystem;

using lawsim::RunClass;
using lawrun::ScenarioFile;

// One flat scenario (the file needs one) and a region whose grid is `grid` and whose other keys
// are `keys`: flat_bs by dopri5 from x0 = 0.5, y0 = 0.3 at theta0 = 0 (converges) and 1.6
// (beyond pi/2, on its side), vy0 = 0.1 off the grid.
std::string region_text(const std::string& keys = "",
                        const std::string& grid = "grid = { x = { from = 0.5, to = 0.5, count = 1 }, y = { from = 0.3, "
                                                  "to = 0.3, count = 1 }, theta = { from = 0.0, to = 1.6, count = 2 } }") {
  return std::string("[run]\nduration = 30.0\n[sweep]\neps = [0.1]\ng = [9.81]\n") + lawrun_test::kPlantsToml + R"(
[[scenario]]
name = "flat"
title = "flat"
figures = "-"
design = "flat"
ic_coordinates = "pvtol"
ic = [0.5, 0.0, 0.3, 0.1, 0.0, 0.0]
laws = ["pvtol.flat_bs"]
law_scale = { eps = [0.8] }

[[region]]
name = "roa"
title = "tiny"
ic_coordinates = "pvtol"
ic = [0.0, 0.0, 0.0, 0.1, 0.0, 0.0]
laws = ["pvtol.flat_bs"]
)" + grid + "\n" + keys;
}

TEST(LawrunRegion, ParsesTheGridInFileOrderWithTheDocumentedDefaults) {
  const ScenarioFile file = parse(region_text());
  ASSERT_EQ(file.regions.size(), 1u);
  const auto& r = file.regions[0];
  EXPECT_EQ(r.axes[0].state, "x");
  EXPECT_EQ(r.axes[1].state, "y");
  EXPECT_EQ(r.axes[2].state, "theta");
  EXPECT_EQ(r.axes[2].index, 4);
  EXPECT_EQ(r.axes[2].values(), (std::vector<double>{0.0, 1.6}));
  EXPECT_EQ(r.grid_size(), 2u);
  EXPECT_EQ(r.method.label(), "dopri5");
  EXPECT_EQ(r.duration, 30.0);
  ASSERT_EQ(r.points.size(), 1u);  // every sweep point
  const lawrun::GridAxis five{"x", 0, -20.0, 20.0, 5};
  EXPECT_EQ(five.values(), (std::vector<double>{-20.0, -10.0, 0.0, 10.0, 20.0}));
}

TEST(LawrunRegion, BadValuesAreErrorsAtTheirLineNamingTheKey) {
  const std::string grid = "grid = ";
  const auto with_grid = [](const std::string& g) { return region_text("", g); };
  expect_error(with_grid("grid = { x = { from = 0.0, to = 1.0, count = 2 }, y = { from = 0.0, to = 1.0, count = 2 } }"),
               grid, "key 'region[0].grid': expected 3 states (the picture's two axes and its slices), got 2");
  expect_error(with_grid("grid = { x = { from = 0.0, to = 1.0, count = 2 }, y = { from = 0.0, to = 1.0, count = 2 }, "
                         "phi = { from = 0.0, to = 1.0, count = 2 } }"),
               grid, "key 'region[0].grid.phi': plant 'pvtol' has no state 'phi' (it has: x, vx, y, vy, theta, omega)");
  expect_error(with_grid("grid = { x = { from = 0.0, to = 1.0, count = 0 }, y = { from = 0.0, to = 1.0, count = 2 }, "
                         "theta = { from = 0.0, to = 1.0, count = 2 } }"),
               grid, "key 'region[0].grid.x.count': expected 1 to 10000 values, got 0");
  expect_error(with_grid("grid = { x = { from = 0.0, to = 1.0, count = 2.5 }, y = { from = 0.0, to = 1.0, count = 2 }, "
                         "theta = { from = 0.0, to = 1.0, count = 2 } }"),
               grid, "key 'region[0].grid.x.count': expected an integer");
  expect_error(with_grid("grid = { x = { from = 1.0, to = -1.0, count = 3 }, y = { from = 0.0, to = 1.0, count = 2 }, "
                         "theta = { from = 0.0, to = 1.0, count = 2 } }"),
               grid, "key 'region[0].grid.x.to': expected from < to, got from = 1, to = -1");
  expect_error(with_grid("grid = { x = { from = 0.0, to = 1.0, count = 1 }, y = { from = 0.0, to = 1.0, count = 2 }, "
                         "theta = { from = 0.0, to = 1.0, count = 2 } }"),
               grid, "key 'region[0].grid.x.to': a single value (count = 1) needs from = to");
  expect_error(with_grid("grid = { x = { from = nan, to = 1.0, count = 2 }, y = { from = 0.0, to = 1.0, count = 2 }, "
                         "theta = { from = 0.0, to = 1.0, count = 2 } }"),
               grid, "key 'region[0].grid.x.from': expected a finite number, got nan");
  expect_error(with_grid("grid = { x = { from = 0.0, to = 1.0, count = 2, step = 1 }, y = { from = 0.0, to = 1.0, "
                         "count = 2 }, theta = { from = 0.0, to = 1.0, count = 2 } }"),
               grid, "key 'region[0].grid.x.step': unknown key");
  expect_error(with_grid("grid = { x = { from = 0.0, to = 1.0, count = 2 }, y = { from = 0.0, to = 1.0, count = 2 }, "
                         "theta = { from = 0.0, to = 1.0, count = 13 } }"),
               grid, "the third state, 'theta', has 13 values; the picture draws a panel for each, at most 12");
  expect_error(with_grid("grid = { x = { from = 0.0, to = 1.0, count = 101 }, y = { from = 0.0, to = 1.0, count = 101 }, "
                         "theta = { from = 0.0, to = 1.0, count = 2 } }"),
               grid, "key 'region[0].grid': 20402 points; at most 10000 per law and sweep point");
  expect_error(region_text("method = \"rk45\"\n"), "method = ", "key 'region[0].method': expected \"dopri5\" or \"sampled:HZ\"");
  expect_error(region_text("duration = -1.0\n"), "duration = -1", "key 'region[0].duration': must be positive, got -1");
  expect_error(region_text("points = [{ eps = 0.2, g = 9.81 }]\n"), "points = ",
               "key 'region[0].points[0]': eps = 0.2, g = 9.81 is not a point of the sweep");
  expect_error(region_text("colour = \"red\"\n"), "colour = ", "key 'region[0].colour': unknown key");
  std::string unknown_law = region_text();
  unknown_law.replace(unknown_law.rfind("pvtol.flat_bs"), 13, "pvtol.flat_bx");
  expect_error(unknown_law, "laws = [\"pvtol.flat_bx\"]", "key 'region[0].laws': unknown law 'pvtol.flat_bx'");
  std::string short_ic = region_text();
  short_ic.replace(short_ic.find("ic = [0.0, 0.0, 0.0, 0.1, 0.0, 0.0]"), 35, "ic = [0.0, 0.1]");
  expect_error(short_ic, "ic = [0.0, 0.1]", "key 'region[0].ic': expected 6 values");
  const std::string twice = region_text() + region_text().substr(region_text().find("[[region]]"));
  EXPECT_NE(error_of(twice).find("key 'region[1].name': region 'roa' is defined twice"), std::string::npos) << error_of(twice);
}

TEST(LawrunRegion, ATinyGridGivesTheExpectedVerdicts) {
  const ScenarioFile file = parse(region_text());
  const auto jobs = lawrun::plan_regions(file, registry());
  ASSERT_EQ(jobs.size(), 1u);
  const auto& job = jobs[0];
  EXPECT_EQ(job.stem, "regions/roa/eps0.1_g9.81/pvtol.flat_bs");
  ASSERT_EQ(job.starts.size(), 2u);
  EXPECT_EQ(job.starts[1], (std::array<double, 3>{0.5, 0.3, 1.6}));
  // The grid's states replace those of `ic`; the others stay.
  EXPECT_EQ(job.requests[1].x0, (Eigen::VectorXd(6) << 0.5, 0.0, 0.3, 0.1, 1.6, 0.0).finished());
  EXPECT_EQ(job.requests[1].sim.output_dt, 0.0) << "no output rows for a grid run";

  const auto result = lawrun::run_region(job, 2);
  ASSERT_EQ(result.cells.size(), 2u);
  // Fig. 4.1's start, which the flat design settles (tests/plants/test_pvtol_flat.cpp).
  EXPECT_EQ(result.cells[0].verdict, RunClass::kConverged);
  EXPECT_FALSE(result.cells[0].roll_left_band);
  ASSERT_TRUE(result.cells[0].settling_time.has_value());
  EXPECT_LT(*result.cells[0].settling_time, 30.0);
  EXPECT_LT(result.cells[0].max_abs_roll, 1.5707963267948966);
  // Started on its side: flagged as having left (-pi/2, pi/2), beside its class; the flat design
  // rights it and brings it to rest by t = 30.
  EXPECT_TRUE(result.cells[1].roll_left_band);
  EXPECT_EQ(result.cells[1].verdict, RunClass::kConverged);
  EXPECT_GE(result.cells[1].max_abs_roll, 1.6);
  EXPECT_EQ(result.count(RunClass::kConverged), 2u);
  EXPECT_EQ(result.count_left_band(), 1u);
  EXPECT_DOUBLE_EQ(result.converged_fraction(), 1.0);
}

class LawrunReportSections : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "lawrun-region-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(LawrunReportSections, TheGridCsvTheReportAndSummaryJsonCarryTheRunsNumbers) {
  const ScenarioFile file = parse(region_text("\n[robustness]\nscenarios = [\"flat\"]\n"));
  const auto runs = lawrun::plan_runs(file, registry());
  ASSERT_EQ(runs.size(), 2u);  // nominal and law eps x 0.8
  const auto outcomes = lawrun::execute_all(runs, dir_.string(), 2);
  const auto jobs = lawrun::plan_regions(file, registry());
  const std::vector<lawrun::RegionResult> results{lawrun::run_region(jobs[0], 1)};
  const auto derivation = lawrun::DerivationSummary::parse(
      testderivation::derivation_json({{"flat", "§flat Flat outputs: a sentence."}}), "d.json");
  const std::vector<lawrun::PlotSet> plots;
  const std::vector<lawrun::PlotImage> images{{"the picture", "plots/region_roa.png"}};
  const lawrun::ReportInput in{&file, &registry(), &derivation, &runs, &outcomes, &plots, &jobs, &results, &images};

  lawrun::write_region_csv(jobs[0], results[0], file, dir_.string());
  EXPECT_EQ(testproc::read_file(dir_ / "regions/roa/eps0.1_g9.81/pvtol.flat_bs.csv"),
            "x0,y0,theta0,verdict,settling_time,max_abs_theta\n" +
                fmt::format("0.5,0.3,0,converged,{},{}\n", *results[0].cells[0].settling_time,
                            results[0].cells[0].max_abs_roll) +
                fmt::format("0.5,0.3,1.6,converged,{},{}\n", *results[0].cells[1].settling_time,
                            results[0].cells[1].max_abs_roll));

  const std::string md = lawrun::report_markdown(in);
  const auto robustness = md.find("## Robustness");
  ASSERT_NE(robustness, std::string::npos) << md;
  ASSERT_EQ(outcomes[0].verdict.run_class, RunClass::kConverged) << outcomes[0].verdict.text;
  const std::string nominal_cell = fmt::format("| nominal | `flat` | eps = 0.1, g = 9.81 | converged, t_s = {:.3g}, "
                                               "\\|x(T)\\| = {:.2g} |",
                                               *outcomes[0].summary.settling_time, outcomes[0].summary.final_state_norm);
  EXPECT_NE(md.find(nominal_cell, robustness), std::string::npos) << nominal_cell << "\n" << md.substr(robustness);
  EXPECT_NE(md.find("| law eps = 0.8 × plant's | `flat` |", robustness), std::string::npos);
  const auto regions = md.find("## Regions of attraction");
  ASSERT_NE(regions, std::string::npos);
  EXPECT_GT(regions, robustness);
  // converged, fraction, converged after a full roll, bounded, tumbling, diverged, stalled, median
  // settling time, left (-pi/2, pi/2).
  EXPECT_NE(md.find(fmt::format("| `pvtol.flat_bs` | eps = 0.1, g = 9.81 | 2 of 2 | 100.0 % | 0 | 0 | 0 | 0 | 0 | {:.3g} | 1 |",
                                std::max(*results[0].cells[0].settling_time, *results[0].cells[1].settling_time)),
                    regions),
            std::string::npos)
      << md.substr(regions);
  EXPECT_NE(md.find("not a proof", regions), std::string::npos);
  EXPECT_NE(md.find("![the picture](plots/region_roa.png)", regions), std::string::npos);

  lawrun::write_json_files(in, dir_.string());
  const auto summary = testjson::parse(testproc::read_file(dir_ / "summary.json"));
  const auto& rows = summary["robustness"]["runs"].items;
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1]["condition"].string, "law eps = 0.8 × plant's");
  EXPECT_EQ(rows[0]["final_error"].number, outcomes[0].summary.final_state_norm);
  EXPECT_EQ(summary["runs"].items[1]["law_scale"]["factor"].number, 0.8);
  const auto& region = summary["regions"].items.at(0);
  EXPECT_EQ(region["converged"].number, 2.0);
  EXPECT_EQ(region["tumbling"].number, 0.0);
  EXPECT_EQ(region["roll_left_band"].number, 1.0);
  EXPECT_EQ(region["converged_fraction"].number, 1.0);
  EXPECT_EQ(region["image"].string, "plots/region_roa.png");
}

}  // namespace
