// What lawrun writes about the runs: a JSON summary per run and for all runs (report_json.cpp),
// the Markdown report (verdict tables, and per thesis design what happened and the derivation
// report's reason; the robustness comparison, report_robustness.cpp; the regions of attraction,
// report_region.cpp), and a compact table for the terminal.
//
// Nothing in the report's prose is written by hand about a law: every "converged", "diverged"
// and the like is counted from the runs' verdicts, and the "why" is the design's sentence of the
// derivation report's "## Summary" section, read at run time.
#pragma once

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "lawrun/report/derivation_summary.hpp"
#include "lawrun/running/region.hpp"
#include "lawrun/running/runner.hpp"
#include "lawrun/scenario/scenario.hpp"
#include "output/json.hpp"

namespace lawrun {

// An image of a figure set, as the report links it.
struct PlotImage {
  std::string title;
  std::string path;  // relative to the output folder
};

// The images of one scenario at one sweep point.
struct PlotSet {
  const Scenario* scenario = nullptr;
  SweepPoint point;
  std::vector<PlotImage> images;
};

struct ReportInput {
  const ScenarioFile* file = nullptr;
  const Registry* registry = nullptr;
  const DerivationSummary* derivation = nullptr;  // nullptr when no scenario names a design
  const std::vector<PlannedRun>* runs = nullptr;
  const std::vector<RunOutcome>* outcomes = nullptr;  // parallel to runs
  const std::vector<PlotSet>* plots = nullptr;
  const std::vector<RegionJob>* region_jobs = nullptr;
  const std::vector<RegionResult>* region_results = nullptr;  // parallel to region_jobs
  const std::vector<PlotImage>* region_images = nullptr;      // parallel to region_jobs, or empty: no plots
};

// Writes `text` to `path` atomically (output/atomic_file.hpp). Throws std::system_error.
void write_text_file(const std::string& path, const std::string& text);

// Writes run i as the next JSON value (an object).
void write_run_json(lawsim::JsonWriter& json, const ReportInput& in, std::size_t i);

// Writes out_dir/<stem>.json for every run and out_dir/summary.json with all of them, the
// robustness comparison and the regions of attraction.
void write_json_files(const ReportInput& in, const std::string& out_dir);

// The Markdown report.
std::string report_markdown(const ReportInput& in);

// A compact verdict table: one line per scenario, law and method, one column per sweep point.
void print_table(const ReportInput& in, std::FILE* out);

}  // namespace lawrun
