// bench/ratio_reporter.hpp: prints Google Benchmark's table, then each rtf benchmark's time
// as a ratio to the baselines measured in the same run, and the ratios that benchmarks
// measured themselves, each call paired with its baseline (a `per_floor` counter).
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
/// Which time a comparison divides: CPU time of the benchmark thread (robust to a shared
/// machine's preemption), or wall-clock time (for benchmarks that run on several threads).
enum class Clock { cpu, wall };

struct Comparison {
  std::string subject;
  std::string baseline;
  Clock clock;
};

/// The comparisons registered by the benchmark files, printed after the table.
inline std::vector<Comparison>& comparisons() {
  static std::vector<Comparison> all;
  return all;
}

inline void compare(std::string subject, std::string baseline, Clock clock = Clock::cpu) {
  comparisons().push_back({std::move(subject), std::move(baseline), clock});
}

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration && !run.error_occurred && run.iterations > 0) {
        // Per-iteration CPU time; with repetitions, the last one wins (use the median
        // aggregates of --benchmark_repetitions for noisy machines).
        last_[static_cast<std::size_t>(Clock::cpu)][run.benchmark_name()] = run.GetAdjustedCPUTime();
        last_[static_cast<std::size_t>(Clock::wall)][run.benchmark_name()] = run.GetAdjustedRealTime();
        if (auto it = run.counters.find("per_floor"); it != run.counters.end())
          paired_[run.benchmark_name()] = it->second;
      } else if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median") {
        median_[static_cast<std::size_t>(Clock::cpu)][run.run_name.str()] = run.GetAdjustedCPUTime();
        median_[static_cast<std::size_t>(Clock::wall)][run.run_name.str()] = run.GetAdjustedRealTime();
        if (auto it = run.counters.find("per_floor"); it != run.counters.end())
          paired_[run.run_name.str()] = it->second;
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nrtf_bench summary: time ratio subject / baseline (1.00 = same cost; < 1 = rtf faster)\n");
    for (const Comparison& c : comparisons()) {
      const double* subject = find(c.subject, c.clock);
      const double* baseline = find(c.baseline, c.clock);
      if (subject == nullptr || baseline == nullptr) continue;  // filtered out of this run
      std::printf("  %-44s / %-44s = %6.3f%s\n", c.subject.c_str(), c.baseline.c_str(), *subject / *baseline,
                  c.clock == Clock::wall ? "  (wall clock)" : "");
    }
    if (paired_.empty()) return;
    std::printf("\nrtf_bench paired: each call timed right after floor_memory_copy, the median of call / copy\n");
    for (const auto& [name, ratio] : paired_) std::printf("  %-80s = %6.3f\n", name.c_str(), ratio);
  }

 private:
  const double* find(const std::string& name, Clock clock) const {
    const auto& median = median_[static_cast<std::size_t>(clock)];
    const auto& last = last_[static_cast<std::size_t>(clock)];
    if (auto it = median.find(name); it != median.end()) return &it->second;
    if (auto it = last.find(name); it != last.end()) return &it->second;
    return nullptr;
  }

  // Indexed by Clock: one run per benchmark (no repetitions), and the median aggregate of
  // --benchmark_repetitions.
  std::map<std::string, double> last_[2];
  std::map<std::string, double> median_[2];
  // The `per_floor` counter of each paired benchmark (its median aggregate's, with repetitions).
  std::map<std::string, double> paired_;
};

}  // namespace rtf_bench
