// Local scaling of the sweep engine: the same sweep of independent cases run by the local engine
// (analysis::runEntries, what `seaway sweep run DIR --jobs N` calls) on 1 and on 2 workers,
// each case written to its result file as the engines do. The case is the LAMP-2 S175 of
// engine_bench (body-nonlinear Froude-Krylov, 1,964 panels, 100 components, Hs 3 m), one seed
// per case, long enough that a case takes about two minutes on one core of the 2-core machine
// this was written on.
//   build/tests/sweep_bench                  4 cases of 7,200 s simulated (about 2 min each)
//   SEAWAY_BENCH_CASES=2 SEAWAY_BENCH_CASE_SECONDS=600 build/tests/sweep_bench   (shorter)
// Counters: case_s_1 and case_s_2 (wall s a case, on 1 and 2 workers: 2 workers share the
// machine), speedup = wall on 1 worker / wall on 2 for the whole sweep (the target: 1.9 or
// more on 2 cores, on an idle machine).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "seaway/analysis/sweep.h"
#include "seaway/analysis/sweep_manifest.h"

namespace {

namespace fs = std::filesystem;

const char* kCase = R"(
ship:
  hull: {generate: "s175:15.4", panels: 1070}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 10 kn
waves: {type: irregular, spectrum: jonswap, hs: 3 m, tp: 12 s, gamma: 3.3, heading: 150 deg,
        components: 100, seed: 1}
hydrodynamics:
  level: body-nonlinear-fk
  added_mass: {diagonal: [1e6, 1.5e7, 2.5e7, 4e8, 3.5e10, 3.5e10]}
  damping: {diagonal: [0, 1e6, 5e6, 0, 2e9, 2e9]}
damping: {roll: {linear: 0.05 critical}}
simulation: {duration: 600 s, dt: 0.05 s, integrator: rk4, dofs: [heave, roll, pitch]}
output: {every: 0.5 s}
)";

int envInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v ? std::atoi(v) : fallback;
}

double runOnce(const seaway::analysis::SweepManifest& m, const fs::path& dir, int jobs) {
  fs::remove_all(dir / "results");
  std::vector<std::size_t> all(m.entries.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    all[i] = i;
  const auto t0 = std::chrono::steady_clock::now();
  seaway::analysis::runEntries(dir, m, all, jobs);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_SweepLocalScaling(benchmark::State& state) {
  const int cases = std::max(1, envInt("SEAWAY_BENCH_CASES", 4));
  const int seconds = std::max(1, envInt("SEAWAY_BENCH_CASE_SECONDS", 7200));
  const fs::path dir = fs::temp_directory_path() / "seaway_sweep_bench";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream(dir / "case.yaml") << kCase;
    std::ofstream(dir / "sweep.yaml")
        << "case: case.yaml\nset: {simulation.duration: " << seconds
        << " s}\ngrid: {ship.speed: [10 kn]}\nseeds: " << cases << "\nmetrics: [roll_deg.rms]\n";
  }
  const auto spec = seaway::analysis::loadSweep((dir / "sweep.yaml").string());
  const auto m = seaway::analysis::planSweep(spec);
  double one = 0.0, two = 0.0;
  for (auto _ : state) {
    one += runOnce(m, dir, 1);
    two += runOnce(m, dir, 2);
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["cases"] = cases;
  state.counters["simulated_s_a_case"] = seconds;
  state.counters["case_s_1"] = one / n / cases;
  state.counters["case_s_2"] = 2.0 * two / n / cases;
  state.counters["speedup"] = one / two;
  fs::remove_all(dir);
}
BENCHMARK(BM_SweepLocalScaling)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
