// Time-domain engine speed: body-nonlinear Froude-Krylov ("LAMP-2") and body-linear, S175 with
// sides to 15.4 m, 100 wave components (JONSWAP Hs 5 m, 3 m for the 600 s
// run, Tp 12 s), RK4, dt = 0.05 s, 3-DOF
// heave-roll-pitch plus steady speed.
//  - BM_BodyNonlinearFk, BM_BodyLinear: 1,964 panels (1,024 below the waterline), one thread.
//  - BM_Lamp2S175/threads: 3,650 panels (2,020 below), 600 s, on 1 and 2 threads.
//  - BM_Lamp2Scaling/panels/components: 60 s on one thread over panels below the waterline and
//    wave components; ns_per_vertex_component shows whether the cost is linear in both.
//  - BM_Lamp2LoadsS175/loads: the sample resources/cases/s175_loads.yaml (zero speed, the panel
//    method's radiation memory and scattering, JONSWAP Hs 3 m Tp 12 s from 150 deg, 300 s, rows
//    every 0.1 s) with the hull-girder loads at its nine stations off (0) and on (1), one
//    thread: the issue's target is at most 2x slower (build/hull_girder_loads.h). The panel
//    method's solve with the panel potentials at the run's start is not timed. loads:2 records
//    the loads every 0.05 s, loads:3 with the elastic hull girder's 2-node modes as well
//    (build/hull_modes.h; the wet modes' solve at the start not timed).
//  - BM_Lamp2PressureFieldS175/field: the same case with the loads on, stepped and recorded
//    every 0.1 s, with (1) or without (0) the panels' radiation and diffraction pressure at
//    every recorded row as well (build/hull_pressure.h; its panel solve or cache read at the
//    start not timed): the cost of the whole pressure field in time against the loads alone.
// Run: build/tests/engine_bench [--benchmark_filter=Lamp2S175]. Counters: realtime_factor =
// simulated s / wall s of the run (on an idle machine), realtime_factor_cpu = simulated s / CPU
// s of the process (all threads).

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#include "seaway/build/hull_pressure.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/parallel.h"

namespace {

const char* kCase = R"(
ship:
  hull: {generate: "s175:15.4", panels: PANELS}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 10 kn
waves: {type: irregular, spectrum: jonswap, hs: HS, tp: 12 s, gamma: 3.3, heading: 150 deg,
        components: COMPONENTS, seed: 1}
hydrodynamics:
  level: LEVEL
  added_mass: {diagonal: [1e6, 1.5e7, 2.5e7, 4e8, 3.5e10, 3.5e10]}
  damping: {diagonal: [0, 1e6, 5e6, 0, 2e9, 2e9]}
damping: {roll: {linear: 0.05 critical}}
simulation: {duration: DURATION, dt: 0.05 s, integrator: rk4, dofs: [heave, roll, pitch]}
output: {every: 0.5 s}
)";

class NullRecorder : public seaway::build::Recorder {
 public:
  void begin(const std::vector<std::string>&) override {}
  void row(const std::vector<double>&) override {}
};

struct Setting {
  std::string level = "body-nonlinear-fk";
  std::string duration = "100 s";
  int panels = 1070;
  int components = 100;
  int threads = 1;
  std::string hs = "5 m";
};

void replace(std::string& text, const std::string& key, const std::string& value) {
  text.replace(text.find(key), key.size(), value);
}

void runCase(benchmark::State& state, const seaway::Case& c, const Setting& s) {
  seaway::setStageThreads(s.threads);
  double simulated = 0.0, wall = 0.0, cpu = 0.0;
  long vertices = 0;
  for (auto _ : state) {
    state.PauseTiming();
    seaway::build::Run run(c);
    NullRecorder rec;
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const auto r = run.execute(rec);
    cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    simulated += r.simulatedTime;
    if (r.reason != seaway::dynamics::StopReason::kCompleted)
      state.SkipWithError(("the run stopped early: " + r.message).c_str());
    vertices = static_cast<long>(run.built().model->hull.vertexCount());
  }
  seaway::setStageThreads(1);
  state.counters["realtime_factor"] = simulated / wall;
  state.counters["realtime_factor_cpu"] = simulated / cpu;
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["simulated_s"] = simulated / static_cast<double>(state.iterations());
  // Four stages a step of dt = 0.05 s.
  const double evaluations = simulated / 0.05 * 4.0 * static_cast<double>(vertices) * s.components;
  state.counters["ns_per_vertex_component"] = wall / evaluations * 1e9;
}

void runCase(benchmark::State& state, const Setting& s) {
  std::string yaml = kCase;
  replace(yaml, "LEVEL", s.level);
  replace(yaml, "DURATION", s.duration);
  replace(yaml, "HS", s.hs);
  replace(yaml, "PANELS", std::to_string(s.panels));
  replace(yaml, "COMPONENTS", std::to_string(s.components));
  runCase(state, seaway::parseCase(yaml, "bench.yaml"), s);
}

void BM_BodyNonlinearFk(benchmark::State& state) {
  runCase(state, Setting{});
}
void BM_BodyLinear(benchmark::State& state) {
  Setting s;
  s.level = "body-linear";
  s.duration = "2000 s";
  runCase(state, s);
}
void BM_Lamp2S175(benchmark::State& state) {
  Setting s;
  s.duration = "600 s";
  s.panels = 2000;
  s.hs = "3 m";  // in 5 m this ship, with this GM and heading, capsizes after about 220 s
  s.threads = static_cast<int>(state.range(0));
  runCase(state, s);
}
void BM_Lamp2Scaling(benchmark::State& state) {
  Setting s;
  s.duration = "60 s";
  s.panels = static_cast<int>(state.range(0));
  s.components = static_cast<int>(state.range(1));
  runCase(state, s);
}

void BM_Lamp2LoadsS175(benchmark::State& state) {
  std::vector<std::string> sets = {
      "waves={type: irregular, spectrum: jonswap, hs: 3 m, tp: 12 s, heading: 150 deg, "
      "components: 100, seed: 1}",
      "simulation.duration=300 s", "simulation.wave_ramp=20 s",
      std::string("loads.time_series=") + (state.range(0) ? "true" : "false")};
  // 2 and 3: rows every 0.05 s (the horizontal 2-node mode's period is 0.95 s), 3 with the
  // elastic hull girder of resources/cases/s175_elastic.yaml.
  if (state.range(0) >= 2)
    sets.push_back("output.every=0.05 s");
  if (state.range(0) == 3)
    sets.push_back(
        "loads.elastic={stiffness: [[0 m, 7.0e12, 4.9e10, 1.4e13, 8.1e10]], modes: 1, damping: "
        "0.01, rotary_radius: 5 m}");
  const seaway::Case c =
      seaway::loadCase(std::string(SEAWAY_SOURCE_DIR) + "/resources/cases/s175_loads.yaml", sets);
  Setting s;
  s.panels = 800;
  runCase(state, c, s);
}

void BM_Lamp2PressureFieldS175(benchmark::State& state) {
  const std::vector<std::string> sets = {
      "waves={type: irregular, spectrum: jonswap, hs: 3 m, tp: 12 s, heading: 150 deg, "
      "components: 100, seed: 1}",
      "simulation.duration=300 s", "simulation.wave_ramp=20 s", "loads.time_series=true",
      "output.every=0.1 s"};
  const seaway::Case c =
      seaway::loadCase(std::string(SEAWAY_SOURCE_DIR) + "/resources/cases/s175_loads.yaml", sets);
  seaway::setStageThreads(1);
  double simulated = 0.0, wall = 0.0, checksum = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    seaway::build::Run run(c);
    std::unique_ptr<seaway::build::HullPressureParts> parts;
    if (state.range(0))
      parts = std::make_unique<seaway::build::HullPressureParts>(run);
    std::vector<double> row;
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const double dt = c.simulation.dt;
    const long steps = std::lround(c.simulation.duration / dt);
    const long every = std::lround(c.output.every / dt);
    for (long n = 1; n <= steps; ++n) {
      if (!run.simulator().step(run.state(), dt).ok) {
        state.SkipWithError("the run stopped early");
        break;
      }
      if (n % every == 0) {
        run.currentRow(row);
        if (parts) {
          const seaway::build::HullPressureParts::Instant i = parts->at(run);
          checksum += i.radiation[0] + i.diffraction[0];
        }
      }
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    simulated += run.state().t;
  }
  benchmark::DoNotOptimize(checksum);
  state.counters["realtime_factor"] = simulated / wall;
}

BENCHMARK(BM_BodyNonlinearFk)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_BodyLinear)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Lamp2S175)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_Lamp2LoadsS175)
    ->ArgName("loads")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_Lamp2PressureFieldS175)
    ->ArgName("field")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_Lamp2Scaling)
    ->ArgNames({"panels", "components"})
    ->Args({500, 100})
    ->Args({1000, 100})
    ->Args({2000, 100})
    ->Args({4000, 100})
    ->Args({2000, 25})
    ->Args({2000, 50})
    ->Args({2000, 200})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
