// Cost of a controller users bring (control/external_law.h), per communication step: one
// sample() of the PD roll-law FMU of the tests (tests/fmu/roll_law_fmu.c: fmi2SetReal of two
// inputs, fmi2DoStep, fmi2GetReal of the output) in this process and isolated in a child
// process, of the same law as a plug-in and as the built-in sampled feedback law; and the
// real-time factor of the S175 stabiliser case (resources/cases/stabilisers_s175_fins.yaml,
// 600 panels, 100 s at dt = 0.1 s, communication step 0.1 s) with the built-in law and with
// the FMU, in process and isolated (counter realtime_factor).
// Run: build/tests/fmu_bench (the FMUs are built with the tests: make seaway_test_fmus).

#include <benchmark/benchmark.h>

#include <string>

#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/case/controller_types.h"
#include "seaway/control/controller.h"
#include "seaway/control/external_law.h"

namespace {

using seaway::ControllerSpec;

ControllerSpec pdSpec(const char* type, bool isolate) {
  ControllerSpec s;
  s.type = type;
  s.name = "pd";
  s.samplePeriod = 0.1;
  s.outputMap = {{"delta", {"fin.angle"}}};
  if (s.type == "feedback") {
    auto f = std::make_shared<seaway::FeedbackSettings>();
    f->gains = {{"roll", -0.5}, {"roll_rate", -4.0}};
    s.settings = f;
    return s;
  }
  auto x = std::make_shared<seaway::ExternalLawSettings>();
  x->isolate = isolate;
  x->inputMap = {{"roll", "roll"}, {"roll_rate", "roll_rate"}};
  x->parameters = {{"kp", 0.5}, {"kd", 4.0}};
  x->file = s.type == "fmu" ? std::string(SEAWAY_TEST_FMU_DIR) + "/seaway_pd_roll.fmu"
                            : std::string(SEAWAY_TEST_PD_PLUGIN);
  s.settings = x;
  return s;
}

void sampleLoop(benchmark::State& state, const ControllerSpec& spec) {
  const auto law = seaway::makeLaw(spec, 0.0);
  const auto data = law->makeData();
  double in[2] = {0.01, 0.02};
  double t = 0.0;
  for (auto _ : state) {
    law->sample(t, in, 0.1, data.get());
    t += 0.1;
    in[0] = -in[0];
    benchmark::ClobberMemory();
  }
}

void BM_FmuCommunicationStep(benchmark::State& state) {
  sampleLoop(state, pdSpec("fmu", false));
}
void BM_FmuCommunicationStepIsolated(benchmark::State& state) {
  sampleLoop(state, pdSpec("fmu", true));
}
void BM_PluginCommunicationStep(benchmark::State& state) {
  sampleLoop(state, pdSpec("plugin", false));
}
void BM_BuiltInSampledLaw(benchmark::State& state) {
  sampleLoop(state, pdSpec("feedback", false));
}

// The stabiliser case with the law: 0 built-in, 1 FMU, 2 FMU isolated.
void BM_StabiliserRunRealtimeFactor(benchmark::State& state) {
  const std::string fmu = std::string(SEAWAY_TEST_FMU_DIR) + "/seaway_pd_roll.fmu";
  const std::string laws[] = {
      "{type: feedback, name: pd, gains: {roll: -0.5, roll_rate: -4 s}, sample: 0.1 s, outputs: "
      "[fin.angle]}",
      "{type: fmu, name: pd, file: " + fmu +
          ", step: 0.1 s, inputs: {roll: roll, roll_rate: roll_rate}, outputs: {delta: "
          "fin.angle}, parameters: {kp: 0.5, kd: 4}}",
      "{type: fmu, name: pd, file: " + fmu +
          ", step: 0.1 s, isolate: true, inputs: {roll: roll, roll_rate: roll_rate}, outputs: "
          "{delta: fin.angle}, parameters: {kp: 0.5, kd: 4}}"};
  const seaway::Case c = seaway::loadCase(
      std::string(SEAWAY_SOURCE_DIR) + "/resources/cases/stabilisers_s175_fins.yaml",
      {"simulation.duration=100 s", "ship.hull.panels=600",
       "control=[{type: autopilot, heading: 0 deg, kp: 2.0, ki: 0.02, kd: 5 s}, " +
           laws[state.range(0)] + "]"});
  double simulated = 0.0, wall = 0.0;
  for (auto _ : state) {
    seaway::build::Run run(c);
    seaway::build::MemoryRecorder rec;
    const auto s = run.execute(rec);
    simulated += s.simulatedTime;
    wall += s.wallTime;
  }
  state.counters["realtime_factor"] = wall > 0.0 ? simulated / wall : 0.0;
}

BENCHMARK(BM_FmuCommunicationStep);
BENCHMARK(BM_FmuCommunicationStepIsolated);
BENCHMARK(BM_PluginCommunicationStep);
BENCHMARK(BM_BuiltInSampledLaw);
BENCHMARK(BM_StabiliserRunRealtimeFactor)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
