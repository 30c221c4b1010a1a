// lawrun --shard K/N and lawrun merge (issue #12, item 6), on the shipped lawrun: the merged
// shards are the unsharded run byte for byte (every file, the plot scripts included; the PNG
// figures, gnuplot's rendering of those scripts, are not drawn here); shards that are missing, given twice or cut from something
// else are refused with one error line, exit status 2 and nothing written; and the same sweep
// driven through GNU parallel, as a cluster's array job would, merges to the same output.
// Progress on stderr in its non-terminal form, and --quiet.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "derivation_fixture.hpp"
#include "subprocess.hpp"

namespace {

namespace fs = std::filesystem;

using testproc::read_file;
using testproc::Result;

void write_file(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

// 2 runs (one of them quoting a design, so that the derivation report travels in the shards) and
// a region of 3 x 3 x 2 starts: 20 simulations, a few seconds in all.
constexpr const char* kScenario = R"([run]
duration = 12.0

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

[[scenario]]
name = "bs_bias"
title = "backstepping with an input bias"
ic_coordinates = "chain6"
ic = [0.0, 0.0, 0.18, 0.0, 0.0, 0.0]
laws = ["chain6.thesis_bs_derived"]
input_bias = { input = "u2", value = 0.5, description = "an offset" }

[[region]]
name = "roa"
title = "the chain from a grid"
ic_coordinates = "chain6"
duration = 8.0
grid = { x1 = { from = -1.0, to = 1.0, count = 3 }, x3 = { from = -1.0, to = 1.0, count = 3 }, x5 = { from = 0.0, to = 1.6, count = 2 } }
laws = ["chain6.thesis_bs_derived"]
)";
constexpr int kSimulations = 20;

// Every regular file under `root` (hidden ones too) by relative path, with its contents; PNGs by
// name only.
std::map<std::string, std::string> tree(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string relative = fs::relative(entry.path(), root).string();
    files[relative] = entry.path().extension() == ".png" ? "(a figure)" : read_file(entry.path());
  }
  return files;
}

class LawrunShards : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "lawrun-shards-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    write_file(scenarios(), kScenario);
    write_file(dir_ / "derivation.json",
               testderivation::derivation_json({{"3.3", "§3.3 Backstepping control: the test's sentence."}}));
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path scenarios() const { return dir_ / "scenarios.toml"; }

  Result lawrun(std::vector<std::string> args) {
    args.insert(args.begin(), LAWRUN_EXE);
    return testproc::run(args, dir_);
  }

  // lawrun on `file` into `out`, with `extra` arguments.
  Result run(const fs::path& file, const fs::path& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{file.string(), "--out", out.string(), "--derivation",
                                  (dir_ / "derivation.json").string(), "--jobs", "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    return lawrun(args);
  }

  // Shard k of n of `file` into dir_/name; fails the test unless it succeeded.
  fs::path shard(int k, int n, const std::string& name, const fs::path& file) {
    const fs::path out = dir_ / name;
    const Result r = run(file, out, {"--shard", std::to_string(k) + "/" + std::to_string(n)});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  }

  Result merge(const fs::path& out, const std::vector<fs::path>& shards) {
    std::vector<std::string> args{"merge", out.string()};
    for (const auto& s : shards) args.push_back(s.string());
    args.insert(args.end(), plots_.begin(), plots_.end());
    return lawrun(args);
  }

  // Exit status 2, one error line holding `part`, and no merged output.
  void expect_refused(const std::vector<fs::path>& shards, const std::string& part) {
    const fs::path out = dir_ / "merged";
    const Result r = merge(out, shards);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err.rfind("lawrun: error: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << "'" << part << "' not in: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << "a refused merge must not write anything";
  }

  fs::path dir_;
  // The plot scripts are written and compared; the figures are not drawn (gnuplot is `true`),
  // which keeps the test at a few seconds: they are gnuplot's rendering of the compared scripts.
  std::vector<std::string> plots_{"--gnuplot", "/bin/true"};
};

TEST_F(LawrunShards, MergedShardsAreTheUnshardedRunByteForByte) {
  const Result whole = run(scenarios(), dir_ / "whole", plots_);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  std::vector<fs::path> shards;
  for (int k = 1; k <= 3; ++k) shards.push_back(shard(k, 3, "shard" + std::to_string(k), scenarios()));
  // Given in another order than 1, 2, 3: the order does not matter.
  const Result merged = merge(dir_ / "merged", {shards[2], shards[0], shards[1]});
  ASSERT_EQ(merged.exit_code, 0) << merged.err;

  const auto expected = tree(dir_ / "whole");
  const auto got = tree(dir_ / "merged");
  ASSERT_GT(expected.size(), 8u);
  EXPECT_TRUE(expected.count("plots/bs_nominal.gp") && expected.count("plots/region_roa_nominal_chain6.thesis_bs_derived.gp"));
  for (const auto& [path, text] : expected) {
    const auto it = got.find(path);
    ASSERT_NE(it, got.end()) << path << " is missing from the merged output";
    EXPECT_TRUE(it->second == text) << path << " differs";
  }
  EXPECT_EQ(got.size(), expected.size());
  EXPECT_TRUE(expected.count("summary.json") && expected.count("report.md"));
  // The verdict table on stdout too.
  EXPECT_EQ(merged.out.substr(0, merged.out.rfind("region roa")), whole.out.substr(0, whole.out.rfind("region roa")));
}

TEST_F(LawrunShards, EachShardHoldsItsSliceOnly) {
  const fs::path one = shard(1, 2, "one", scenarios());
  const fs::path two = shard(2, 2, "two", scenarios());
  // Run 0 (bs) is shard 1's, run 1 (bs_bias) shard 2's; no shard writes a report.
  EXPECT_TRUE(fs::exists(one / "runs" / "bs" / "nominal" / "chain6.thesis_bs_derived__dopri5.csv"));
  EXPECT_FALSE(fs::exists(one / "runs" / "bs_bias"));
  EXPECT_TRUE(fs::exists(two / "runs" / "bs_bias" / "nominal" / "chain6.thesis_bs_derived__dopri5.csv"));
  EXPECT_FALSE(fs::exists(two / "runs" / "bs"));
  EXPECT_FALSE(fs::exists(one / "report.md") || fs::exists(one / "summary.json"));
  EXPECT_TRUE(fs::exists(one / "shard.json"));
}

TEST_F(LawrunShards, MissingDuplicateAndIncompatibleShardsAreRefused) {
  const fs::path s1 = shard(1, 3, "s1", scenarios());
  const fs::path s2 = shard(2, 3, "s2", scenarios());
  const fs::path s3 = shard(3, 3, "s3", scenarios());
  expect_refused({s1, s2}, "merge: shard 3/3 is missing");
  expect_refused({s1, s2, s2, s3}, "s2/shard.json: shard 2/3 is given twice");
  const Result into_shard = merge(s1, {s1, s2, s3});
  EXPECT_EQ(into_shard.exit_code, 2) << into_shard.err;
  EXPECT_NE(into_shard.err.find("is also a shard given"), std::string::npos) << into_shard.err;
  EXPECT_TRUE(fs::exists(s1 / "shard.json")) << "the shard is left as it was";

  // Another scenario file (the same name, another duration): its shard does not fit.
  fs::create_directories(dir_ / "other");
  std::string other = kScenario;
  other.replace(other.find("duration = 12.0"), 15, "duration = 11.0");
  write_file(dir_ / "other" / "scenarios.toml", other);
  const fs::path foreign = shard(3, 3, "foreign", dir_ / "other" / "scenarios.toml");
  expect_refused({s1, s2, foreign}, "foreign/shard.json: cut from scenario file");

  // Another split.
  const fs::path half = shard(2, 2, "half", scenarios());
  expect_refused({s1, half, s3}, "half/shard.json: shard 2/2 of another split");

  // Another lawrun version.
  fs::copy(s3, dir_ / "old", fs::copy_options::recursive);
  std::string text = read_file(dir_ / "old" / "shard.json");
  const std::string key = "\"lawrun_version\": \"";
  const auto at = text.find(key) + key.size();
  text.replace(at, text.find('"', at) - at, "0.0.1");
  write_file(dir_ / "old" / "shard.json", text);
  expect_refused({s1, s2, dir_ / "old"}, "old/shard.json: written by lawrun 0.0.1, this is lawrun ");

  // Results edited to another shape (the writers index them by the plant's states).
  fs::copy(s1, dir_ / "edited", fs::copy_options::recursive);
  text = read_file(dir_ / "edited" / "shard.json");
  const std::string state = "\"final_state\": [";
  text.insert(text.find(state) + state.size(), "1.0,");
  write_file(dir_ / "edited" / "shard.json", text);
  expect_refused({dir_ / "edited", s2, s3}, "edited/shard.json: run 0 (runs/bs/nominal/chain6.thesis_bs_derived__dopri5): "
                                            "its results do not match the states of law 'chain6.thesis_bs_derived'");

  // A folder that is no shard output, and a shard whose trajectory was lost.
  expect_refused({s1, s2, dir_ / "other"}, "other/shard.json: cannot read the shard file");
  fs::remove(s1 / "runs" / "bs" / "nominal" / "chain6.thesis_bs_derived__dopri5.csv");
  expect_refused({s1, s2, s3}, "chain6.thesis_bs_derived__dopri5.csv: missing (a shard's trajectory)");
}

TEST_F(LawrunShards, ABadShardOptionIsRefused) {
  for (const char* bad : {"0/3", "4/3", "3", "1/0", "a/b", "1/3/5", "-1/3"}) {
    const Result r = run(scenarios(), dir_ / "out", {"--shard", bad});
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_NE(r.err.find("--shard: expected K/N with 1 <= K <= N"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out"));
  }
}

// examples/cluster's array job script, driven locally: GNU parallel runs its N tasks as Slurm
// would (the array variables set, one process per shard), and the merge equals the single run.
TEST_F(LawrunShards, TheClusterScriptThroughGnuParallelMergesToTheSingleRun) {
  if (std::system("parallel --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "GNU parallel is not installed";
  ASSERT_EQ(run(scenarios(), dir_ / "whole", {"--no-plots"}).exit_code, 0);
  const std::string task = std::string("SLURM_ARRAY_TASK_ID={} SLURM_ARRAY_TASK_COUNT=4 LAWRUN=") + LAWRUN_EXE +
                           " bash " + LAWRUN_CLUSTER_SCRIPT + " " + scenarios().string() + " " +
                           (dir_ / "sweep").string() + " --derivation " + (dir_ / "derivation.json").string();
  const Result p = testproc::run(
      {"/usr/bin/parallel", "--will-cite", "--halt", "now,fail=1", "-j", "2", task, ":::", "1", "2", "3", "4"}, dir_);
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_EQ(p.err, "") << "--quiet: no progress in a batch log";
  const fs::path shards = dir_ / "sweep.shards";
  const Result m = lawrun({"merge", (dir_ / "merged").string(), (shards / "1").string(), (shards / "2").string(),
                           (shards / "3").string(), (shards / "4").string(), "--no-plots"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(tree(dir_ / "merged"), tree(dir_ / "whole"));
}

TEST_F(LawrunShards, ProgressIsPlainLinesOffATerminalAndNothingWhenQuiet) {
  const Result r = run(scenarios(), dir_ / "out", {"--no-plots"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // A job of a second: only the last line, plain text.
  EXPECT_EQ(r.err.rfind("lawrun: " + std::to_string(kSimulations) + "/" + std::to_string(kSimulations) +
                            " runs (100.0 %), ",
                        0),
            0u)
      << r.err;
  EXPECT_NE(r.err.find(" runs/s, done in "), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.find_first_of("\r\x1b"), std::string::npos) << "no control codes off a terminal";

  const Result quiet = run(scenarios(), dir_ / "out", {"--no-plots", "--quiet"});
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
}

TEST_F(LawrunShards, VersionIsTheProjectVersion) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"--version"}, {"merge", "--version"}}) {
    const Result r = lawrun(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, std::string(LAWGEN_VERSION) + "\n");
  }
}

}  // namespace
