// Ratios between benchmarks of one run, computed from the times just measured: each pair names a
// benchmark and its reference, and the summary printed after the run says how many times the
// reference's CPU time per iteration the benchmark took. Nothing here holds a number of its own.
#pragma once

#include <cstdio>
#include <unistd.h>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

namespace lawgen_bench {

struct RatioPair {
  std::string name;       // the benchmark compared, as Google Benchmark names it
  std::string reference;  // what it is compared with
};

// The console output as usual, and every run's CPU time per iteration kept for the ratios (CPU
// time rather than wall time, so that other load on the shared machine counts less).
// Coloured only on a terminal: a reporter of one's own does not see --benchmark_color.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  RatioReporter() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_Defaults : OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred || run.run_type != Run::RT_Iteration) continue;
      seconds_[run.benchmark_name()] = run.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
    }
  }

  // One line per pair of which both ends ran ("ratio NAME / REFERENCE = R"); 1 when a pair is
  // missing, so that a filtered run does not pass for a complete one.
  int print_ratios(const std::vector<RatioPair>& pairs) const {
    int missing = 0;
    for (const RatioPair& p : pairs) {
      const auto a = seconds_.find(p.name);
      const auto b = seconds_.find(p.reference);
      if (a == seconds_.end() || b == seconds_.end()) {
        ++missing;
        continue;
      }
      std::printf("ratio %s / %s = %.3f\n", p.name.c_str(), p.reference.c_str(), a->second / b->second);
    }
    std::fflush(stdout);
    return missing == 0 ? 0 : 1;
  }

 private:
  std::map<std::string, double> seconds_;
};

// main() of a benchmark binary: runs what the command line selects, then prints the ratios.
// Exit status 1 when a pair did not run both ends (e.g. under --benchmark_filter).
inline int run_with_ratios(int argc, char** argv, const std::vector<RatioPair>& pairs) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return reporter.print_ratios(pairs);
}

}  // namespace lawgen_bench
