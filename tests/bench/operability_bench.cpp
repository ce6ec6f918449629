// Frequency-domain operability of the sample assessment
// resources/assessments/s175_operability_assessment.yaml (the S175 bare and with a passive U-tube
// tank; 3 speeds x 7 headings x 9 zero-crossing periods; RMS roll, motion sickness incidence and
// dose, tipping interruptions): analysis::operability for every variant, on one thread, after
// the panel method's database is in the cache (computed once before the timing, as
// `seaway assess` finds it on a second call). The target (issue #20): all cells under 10 s on
// one core.
//   build/tests/operability_bench
// Counters: cells (speed x heading x Tz x variant), s_per_cell.
// The time domain's cost per condition and its scaling: the first condition of
// resources/assessments/s175_operability_time.yaml (bare, tank, fins), 2 seeds of 1,800 s after
// 100 s each (6 runs), on 1 and 2 threads (BM_TimeDomainConditions/1, /2), each call in a fresh
// folder (no run read back). Counter s_per_run (wall s a run: on 2 threads two share the
// machine).

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "seaway/analysis/operability.h"

namespace {

void BM_SampleAssessment(benchmark::State& state) {
  namespace fs = std::filesystem;
  // The database in a cache of this benchmark's own (the case's BEM settings).
  const fs::path cache = fs::temp_directory_path() / "seaway_operability_bench_cache";
  fs::create_directories(cache);
  setenv("SEAWAY_CACHE_DIR", cache.c_str(), 1);
  const seaway::analysis::Assessment a = seaway::analysis::loadAssessment(
      std::string(SEAWAY_SOURCE_DIR) + "/resources/assessments/s175_operability_assessment.yaml");
  // Warm the cache outside the timing.
  seaway::analysis::operability(a.variants.front().ship, a.scatter, {a.speeds.front()},
                                {a.headings.front()}, a.points, a.criteria, a.frequencies);
  long cells = 0;
  for (auto _ : state) {
    cells = 0;
    for (const auto& v : a.variants) {
      const auto cases = seaway::analysis::operability(v.ship, a.scatter, a.speeds, a.headings,
                                                       a.points, a.criteria, a.frequencies);
      benchmark::DoNotOptimize(cases.data());
      cells += static_cast<long>(cases.size() * a.scatter.tz.size());
    }
  }
  state.counters["cells"] = static_cast<double>(cells);
  state.counters["s_per_cell"] =
      benchmark::Counter(static_cast<double>(cells), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}
BENCHMARK(BM_SampleAssessment)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_TimeDomainConditions(benchmark::State& state) {
  namespace fs = std::filesystem;
  const fs::path cache = fs::temp_directory_path() / "seaway_operability_bench_cache";
  fs::create_directories(cache);
  setenv("SEAWAY_CACHE_DIR", cache.c_str(), 1);
  seaway::analysis::Assessment a = seaway::analysis::loadAssessment(
      std::string(SEAWAY_SOURCE_DIR) + "/resources/assessments/s175_operability_time.yaml");
  a.conditions.resize(1);
  a.seeds = 2;
  const fs::path folder = fs::temp_directory_path() / "seaway_operability_bench_time";
  int runs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(folder);
    state.ResumeTiming();
    const auto results = seaway::analysis::timeDomainConditions(a, folder.string(),
                                                                static_cast<int>(state.range(0)));
    runs = 0;
    for (const auto& r : results)
      runs += r.runsDone;
    benchmark::DoNotOptimize(results.data());
  }
  state.counters["runs"] = runs;
  state.counters["s_per_run"] =
      benchmark::Counter(static_cast<double>(runs), benchmark::Counter::kIsIterationInvariantRate |
                                                        benchmark::Counter::kInvert);
}
BENCHMARK(BM_TimeDomainConditions)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
