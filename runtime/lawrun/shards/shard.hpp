// Sweeps that outgrow one machine: `lawrun --shard K/N` runs a deterministic slice of a scenario
// file's simulations and writes a shard output; `lawrun merge OUT SHARD...` joins the N shard
// outputs into the report and summary.json one unsharded run writes, byte for byte (the PNG
// figures are drawn by gnuplot at the merge, from the same scripts).
//
// The slice: every simulation has a global index, the scenarios' runs first (in plan_runs order),
// then every region's starts (plan_regions order, each job's starts in grid order); shard K of N
// takes the indices i with i % N == K - 1. Round robin rather than blocks, so that each shard gets
// its share of every scenario and region (neighbouring runs cost alike, distant ones do not).
//
// A shard output is a folder holding the CSV trajectories of its runs (runs/..., as in a full
// output) and kShardFile: the per-run results as data (everything the report is written from:
// lawsim's Summary, lawrun's metrics, the columns' extents for the plots, each region start's
// verdict), and what the merge needs to check and to rebuild the plan without the original
// files: lawrun's version, the registry's law names, the scenario file's path and text, and the
// derivation report's path and text when the file names designs. Doubles are written at full
// precision (shortest round trip), non-finite ones as the strings "inf", "-inf", "nan".
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "lawrun/running/region.hpp"
#include "lawrun/running/runner.hpp"
#include "lawrun/scenario/scenario.hpp"

namespace lawrun {

// Shard `index` (1-based) of `count`.
struct ShardSpec {
  int index = 1;
  int count = 1;

  bool operator==(const ShardSpec& other) const { return index == other.index && count == other.count; }
  std::string text() const;  // "2/8"
  bool holds(std::size_t global_index) const {
    return global_index % static_cast<std::size_t>(count) == static_cast<std::size_t>(index - 1);
  }
};

// At most this many shards: more would leave most of them empty on any file lawrun accepts.
constexpr int kMaxShards = 100'000;

// "K/N" with 1 <= K <= N <= kMaxShards. Throws InputError "--shard: ...".
ShardSpec parse_shard_spec(const std::string& text);

// What a shard was cut from: the merge refuses shards whose sources differ.
struct ShardSource {
  std::string lawrun_version;
  std::vector<std::string> laws;  // the registry's law names, in order
  std::string scenario_path;      // as given on the command line; the report quotes it
  std::string scenario_text;
  std::optional<std::string> derivation_path;  // when the file names designs
  std::optional<std::string> derivation_text;
};

struct ShardRun {
  std::size_t index = 0;  // into plan_runs()
  std::string stem;       // the run's, checked against the merge's plan
  RunOutcome outcome;
};

struct ShardCell {
  std::size_t index = 0;  // into the regions' starts, all jobs in plan_regions order
  RegionCell cell;
};

struct ShardData {
  std::string folder;  // where it was read from (empty when written)
  ShardSource source;
  ShardSpec spec;
  std::size_t total_runs = 0;           // of the whole file
  std::size_t total_region_starts = 0;  // of the whole file
  std::vector<ShardRun> runs;
  std::vector<ShardCell> cells;
};

// The shard file in a shard output folder.
constexpr const char* kShardFile = "shard.json";
// Its size limit on reading: the results of up to limits::kMaxRuns simulations.
constexpr std::uintmax_t kMaxShardFileBytes = std::uintmax_t{1} << 30;

// The number of region starts over all jobs.
std::size_t region_start_count(const std::vector<RegionJob>& jobs);

// Writes out_dir/kShardFile.
void write_shard_file(const ShardData& shard, const std::string& out_dir);

// Reads folder/kShardFile. Throws InputError naming the file when it cannot be read or is not a
// shard file of a format this lawrun reads.
ShardData read_shard_file(const std::string& folder);

// Checks that `shards` are the N shards of one job, each once, cut by this lawrun (`version`,
// `laws`) from the same scenario file. Throws InputError saying which shard is missing, given
// twice or incompatible, and how.
void check_shard_set(const std::vector<ShardData>& shards, const std::string& version,
                     const std::vector<std::string>& laws);

// The shards' results in the order of the merge's plan: every run's outcome and CSV file (in its
// shard's folder), every region job's result. Throws InputError when a shard's results do not fit
// the plan (a result missing or twice, a stem that differs, a CSV file that is not there).
struct MergedResults {
  std::vector<RunOutcome> outcomes;     // parallel to runs
  std::vector<std::string> csv_files;   // parallel to runs
  std::vector<RegionResult> regions;    // parallel to region_jobs
};
MergedResults merge_results(const std::vector<ShardData>& shards, const std::vector<PlannedRun>& runs,
                            const std::vector<RegionJob>& region_jobs);

}  // namespace lawrun
