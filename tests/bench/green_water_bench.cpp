// The cost of green water on deck: the sample case resources/cases/s175_green_water_head_seas
// .yaml (S175, LAMP-2, 2,000 panels, regular head seas of 7 m at 10 kn, a 100 x 20 deck grid)
// with the deck flow on and off, as real-time factors (the target: on at most 2x slower).
//   cmake --build build --target green_water_bench && build/tests/green_water_bench
#include <benchmark/benchmark.h>

#include <chrono>

#include "seaway/build/run.h"
#include "seaway/case/case.h"

namespace {

class NullRecorder : public seaway::build::Recorder {
 public:
  void begin(const std::vector<std::string>&) override {}
  void row(const std::vector<double>&) override {}
};

void runSample(benchmark::State& state, bool greenWater) {
  seaway::Case c =
      seaway::loadCase(SEAWAY_SOURCE_DIR "/resources/cases/s175_green_water_head_seas.yaml");
  // Off: the case without its green_water section (case/sections.h).
  if (!greenWater)
    std::erase_if(c.sections, [](const auto& s) { return s->key == "green_water"; });
  double simulated = 0.0, wall = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    seaway::build::Run run(c);
    NullRecorder rec;
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = run.execute(rec);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    simulated += r.simulatedTime;
    if (r.reason != seaway::dynamics::StopReason::kCompleted)
      state.SkipWithError(("the run stopped early: " + r.message).c_str());
  }
  state.counters["realtime_factor"] = simulated / wall;
}

void BM_GreenWaterOff(benchmark::State& state) {
  runSample(state, false);
}
void BM_GreenWaterOn(benchmark::State& state) {
  runSample(state, true);
}

}  // namespace

BENCHMARK(BM_GreenWaterOff)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_GreenWaterOn)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_GreenWaterOff)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_GreenWaterOn)->Unit(benchmark::kMillisecond)->Iterations(3);

BENCHMARK_MAIN();
