// Ratios between benchmarks of one run, computed from the times just measured: each pair names a
// benchmark and its reference, and the summary printed after the run says how many times the
// reference's CPU time per iteration the benchmark took. Nothing here holds a number of its own.
#pragma once

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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
      if (run.error_occurred) continue;
      const double seconds = run.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
      // With --benchmark_repetitions, the median of the repetitions; otherwise the one run.
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median") {
        medians_[run.run_name.str()] = seconds;
      } else if (run.run_type == Run::RT_Iteration) {
        singles_[run.run_name.str()] = seconds;
      }
    }
  }

  // One line per pair of which both ends ran ("ratio NAME / REFERENCE = R"); 1 when a pair is
  // missing, so that a filtered run does not pass for a complete one.
  int print_ratios(const std::vector<RatioPair>& pairs) const {
    int missing = 0;
    for (const RatioPair& p : pairs) {
      const std::optional<double> a = seconds_of(p.name);
      const std::optional<double> b = seconds_of(p.reference);
      if (!a || !b) {
        std::fprintf(stderr, "no ratio %s / %s: not both of them ran\n", p.name.c_str(), p.reference.c_str());
        ++missing;
        continue;
      }
      std::printf("ratio %s / %s = %.3f\n", p.name.c_str(), p.reference.c_str(), *a / *b);
    }
    std::fflush(stdout);
    return missing == 0 ? 0 : 1;
  }

 private:
  std::optional<double> seconds_of(const std::string& name) const {
    for (const auto* times : {&medians_, &singles_}) {
      const auto it = times->find(name);
      if (it != times->end()) return it->second;
    }
    return std::nullopt;
  }

  std::map<std::string, double> medians_;  // CPU seconds per iteration, by benchmark name
  std::map<std::string, double> singles_;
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
