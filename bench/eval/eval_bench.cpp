// fsnav-eval's own costs at the paper's scale (2000 episodes x 7 arms): the statistics with
// 10 000 bootstrap resamples per arm, and reading / writing a 14 000-line results file.
// The stack's episode throughput is measured by `fsnav-eval run` itself (docs/evaluation.md).
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <random>

#include "fsnav/eval/results_file.hpp"
#include "fsnav/eval/stats.hpp"

namespace {

using fsnav::eval::EpisodeRecord;
using fsnav::eval::FailureClass;

const std::vector<std::string> kArms{"full",          "greedy_frontier", "always_deliberate", "one_shot",
                                     "no_semantic_grid", "no_rescan",    "reactive_only"};

std::vector<EpisodeRecord> synthetic_results(int episodes) {
  std::mt19937_64 rng(7);
  std::vector<EpisodeRecord> records;
  for (int e = 0; e < episodes; ++e)
    for (const auto& arm : kArms) {
      EpisodeRecord r;
      r.episode_id = "hm3d-b" + std::to_string(e / 20) + ":" + std::to_string(e);
      r.arm = arm;
      r.benchmark = "hm3d-like";
      r.building = "hm3d-b" + std::to_string(e / 20);
      r.goal = "chair";
      r.success = rng() % 100 < 66;
      r.failure = r.success ? FailureClass::None : static_cast<FailureClass>(1 + rng() % 4);
      r.spl = r.success ? 0.5 : 0;
      r.steps = static_cast<long>(rng() % 500);
      r.counters.calls = static_cast<long>(rng() % 9);
      r.counters.image_calls = r.counters.calls / 2;
      records.push_back(r);
    }
  return records;
}

void BM_StatisticsPaperScale(benchmark::State& state) {
  const auto records = synthetic_results(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(fsnav::eval::compute_statistics(records, kArms, {10000, 1}));
  state.counters["records"] = static_cast<double>(records.size());
}
BENCHMARK(BM_StatisticsPaperScale)->Arg(300)->Arg(2000)->Unit(benchmark::kMillisecond);

void BM_ResultsFileRoundTrip(benchmark::State& state) {
  const auto records = synthetic_results(2000);
  const auto path = std::filesystem::temp_directory_path() / ("bench_eval_" + std::to_string(::getpid()) + ".jsonl");
  for (auto _ : state) {
    fsnav::eval::write_results(path.string(), records);
    benchmark::DoNotOptimize(fsnav::eval::load_results(path.string()).records.size());
  }
  std::filesystem::remove(path);
  state.counters["lines/s"] =
      benchmark::Counter(static_cast<double>(records.size()) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ResultsFileRoundTrip)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
