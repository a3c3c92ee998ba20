// bench/ratio_reporter.hpp: prints Google Benchmark's table, then each rtf benchmark's time
// as a ratio to the baselines measured in the same run.
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace rtf_bench {

/// One line of the summary: `subject` compared with `baseline`, both benchmark names
/// (including any "/N" argument suffix).
struct Comparison {
  std::string subject;
  std::string baseline;
};

/// The comparisons registered by the benchmark files, printed after the table.
inline std::vector<Comparison>& comparisons() {
  static std::vector<Comparison> all;
  return all;
}

inline void compare(std::string subject, std::string baseline) {
  comparisons().push_back({std::move(subject), std::move(baseline)});
}

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration && !run.error_occurred && run.iterations > 0) {
        // Per-iteration CPU time; with repetitions, the last one wins (use the median
        // aggregates of --benchmark_repetitions for noisy machines).
        cpu_ns_[run.benchmark_name()] = run.GetAdjustedCPUTime();
      } else if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median") {
        median_ns_[run.run_name.str()] = run.GetAdjustedCPUTime();
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nrtf_bench summary: time ratio subject / baseline (1.00 = same cost; < 1 = rtf faster)\n");
    for (const Comparison& c : comparisons()) {
      const double* subject = find(c.subject);
      const double* baseline = find(c.baseline);
      if (subject == nullptr || baseline == nullptr) continue;  // filtered out of this run
      std::printf("  %-44s / %-44s = %6.3f\n", c.subject.c_str(), c.baseline.c_str(), *subject / *baseline);
    }
  }

 private:
  const double* find(const std::string& name) const {
    if (auto it = median_ns_.find(name); it != median_ns_.end()) return &it->second;
    if (auto it = cpu_ns_.find(name); it != cpu_ns_.end()) return &it->second;
    return nullptr;
  }

  std::map<std::string, double> cpu_ns_;
  std::map<std::string, double> median_ns_;
};

}  // namespace rtf_bench
