// bench/batch_runner.hpp: the loop the per-call benchmarks share: a function applied to each
// input of a fixed batch per iteration, every result kept.
#pragma once

#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

namespace rtf_bench {

/// Applies f to each of the batch's inputs per iteration, keeping every result; items
/// processed are the calls.
template <class Input, class F>
void run_batch(benchmark::State& state, const std::vector<Input>& inputs, F f) {
  using Output = decltype(f(inputs[0]));
  std::vector<Output> out(inputs.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < inputs.size(); ++i) out[i] = f(inputs[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<benchmark::IterationCount>(inputs.size()));
}

}  // namespace rtf_bench
