// Controllers users bring (control/external_law.h): FMI 2.0 co-simulation FMUs and plug-ins
// built by the test suite from the project's own C sources (tests/fmu/), driving the fins of
// the S175 stabiliser case (resources/cases/stabilisers_s175_fins.yaml): the PD FMU and the
// plug-in reproduce the built-in fin law sampled on the same grid, the PI FMU with its state
// and parameters follows the same law written here, and every fault of the issue ends in a
// clear error (at the build: InputError naming the case entry; during the run: a failed run
// with the record so far).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/case/controller_types.h"
#include "seaway/control/controller.h"
#include "seaway/control/external_law.h"
#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway {
namespace {

const char* const kCase = "resources/cases/stabilisers_s175_fins.yaml";

std::string fmu(const std::string& name) {
  return std::string(SEAWAY_TEST_FMU_DIR) + "/" + name + ".fmu";
}

const std::string kAutopilot =
    "{type: autopilot, heading: 0 deg, kp: 2.0, ki: 0.02, kd: 5 s, integral_limit: 5 deg}";

std::string pdFmu(const std::string& extra = "", const std::string& file = fmu("seaway_pd_roll")) {
  return "{type: fmu, name: pd, file: " + file +
         ", step: 0.1 s, inputs: {roll: roll, roll_rate: roll_rate}, outputs: {delta: fin.angle}, "
         "parameters: {kp: 0.5, kd: 4}" +
         extra + "}";
}

// A law of the PD FMU with the given keys after its file ("step: ..., inputs: ..., ...").
std::string pdFmuWith(const std::string& keys) {
  return "{type: fmu, file: " + fmu("seaway_pd_roll") + ", " + keys + "}";
}

struct Result {
  build::MemoryRecorder rec;
  build::RunSummary summary;
};

Result run(const std::string& law, double duration = 120.0, std::vector<std::string> more = {}) {
  std::vector<std::string> o = {"simulation.duration=" + std::to_string(duration) + " s",
                                "ship.hull.panels=600", "output.every=0.1 s",
                                "control=[" + kAutopilot + ", " + law + "]"};
  o.insert(o.end(), more.begin(), more.end());
  const Case c = loadCase(test::sourcePath(kCase), o);
  build::Run r(c);
  Result res;
  res.summary = r.execute(res.rec);
  return res;
}

double worstRelative(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    worst = std::max(worst, std::abs(a[i] - b[i]));
    scale = std::max(scale, std::abs(a[i]));
  }
  return scale > 0.0 ? worst / scale : worst;
}

// The same law three ways (and the FMU in its own process): the roll histories agree to
// 1e-9 relative (they agree to the bit: the same operations on the same inputs).
TEST(ExternalLaw, PdFmuAndPluginReproduceTheBuiltInFinLaw) {
  const Result builtIn =
      run("{type: feedback, name: pd, gains: {roll: -0.5, roll_rate: -4 s}, sample: 0.1 s, "
          "outputs: [fin.angle]}");
  ASSERT_EQ(builtIn.summary.reason, dynamics::StopReason::kCompleted) << builtIn.summary.message;
  const auto roll = builtIn.rec.series("roll_deg");
  ASSERT_GT(roll.size(), 1000u);
  EXPECT_GT(*std::max_element(roll.begin(), roll.end()), 0.5);  // it rolls
  const Result viaFmu = run(pdFmu());
  ASSERT_EQ(viaFmu.summary.reason, dynamics::StopReason::kCompleted) << viaFmu.summary.message;
  EXPECT_LE(worstRelative(roll, viaFmu.rec.series("roll_deg")), 1e-9);
  EXPECT_LE(
      worstRelative(builtIn.rec.series("fin_command_deg"), viaFmu.rec.series("fin_command_deg")),
      1e-9);
  const Result viaPlugin =
      run("{type: plugin, name: pd, library: " + std::string(SEAWAY_TEST_PD_PLUGIN) +
          ", step: 0.1 s, inputs: {roll: roll, roll_rate: roll_rate}, outputs: {delta: "
          "fin.angle}, parameters: {kp: 0.5, kd: 4}}");
  ASSERT_EQ(viaPlugin.summary.reason, dynamics::StopReason::kCompleted)
      << viaPlugin.summary.message;
  EXPECT_LE(worstRelative(roll, viaPlugin.rec.series("roll_deg")), 1e-9);
  const Result pluginIsolated =
      run("{type: plugin, name: pd, library: " + std::string(SEAWAY_TEST_PD_PLUGIN) +
          ", step: 0.1 s, isolate: true, inputs: {roll: roll, roll_rate: roll_rate}, outputs: "
          "{delta: fin.angle}, parameters: {kp: 0.5, kd: 4}}");
  ASSERT_EQ(pluginIsolated.summary.reason, dynamics::StopReason::kCompleted)
      << pluginIsolated.summary.message;
  EXPECT_LE(worstRelative(roll, pluginIsolated.rec.series("roll_deg")), 1e-9);
  const Result isolated = run(pdFmu(", isolate: true"));
  ASSERT_EQ(isolated.summary.reason, dynamics::StopReason::kCompleted) << isolated.summary.message;
  EXPECT_LE(worstRelative(roll, isolated.rec.series("roll_deg")), 1e-9);
  // The law's output column is the command it holds (rad).
  const auto held = viaFmu.rec.series("pd_delta");
  ASSERT_EQ(held.size(), roll.size());
}

// The PI FMU (state: its integral; parameters from the case; a communication step of two time
// steps, outputs held between) against the same law written here on the recorded roll rate.
TEST(ExternalLaw, PiFmuWithStateFollowsTheLawWrittenHere) {
  const double kp = 2.0, ki = 0.8, limit = 0.05, h = 0.2;
  const Result r = run("{type: fmu, name: pi, file: " + fmu("seaway_pi_roll") +
                           ", step: 0.2 s, inputs: {roll_rate: roll_rate}, outputs: {delta: "
                           "fin.angle}, parameters: {kp: 2, ki: 0.8, limit: 0.05}}",
                       120.0);
  ASSERT_EQ(r.summary.reason, dynamics::StopReason::kCompleted) << r.summary.message;
  const auto t = r.rec.series("time_s"), p = r.rec.series("p_deg_s"),
             delta = r.rec.series("pi_delta");
  ASSERT_EQ(delta.size(), p.size());
  double integral = 0.0, held = 0.0, worst = 0.0;
  int saturatedRows = 0, samples = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Rows every 0.1 s; communication points every 0.2 s from t = 0.
    if (i % 2 == 0) {
      const double e = -deg2rad(p[i]);
      const double raw = kp * e + ki * integral;
      held = std::clamp(raw, -limit, limit);
      const bool saturated = (raw > limit && e > 0.0) || (raw < -limit && e < 0.0);
      if (!saturated)
        integral += e * h;
      saturatedRows += std::abs(raw) > limit;
      ++samples;
    }
    worst = std::max(worst, std::abs(delta[i] - held));
    ASSERT_NEAR(t[i], 0.1 * static_cast<double>(i), 1e-9);
  }
  EXPECT_LT(worst, 1e-12 * limit + 1e-15) << "rad";
  EXPECT_GT(saturatedRows, 0);  // the anti-windup acted
  EXPECT_LT(saturatedRows, samples);
  EXPECT_GT(std::abs(integral), 0.0);
}

// An Integer output (the FMU's step count) and the Real one through the law's own interface:
// fmi2GetInteger and fmi2GetReal after each fmi2DoStep, the values held.
TEST(ExternalLaw, IntegerAndRealOutputsAreHeldAfterEachStep) {
  ControllerSpec spec;
  spec.type = "fmu";
  spec.name = "pd";
  auto settings = std::make_shared<ExternalLawSettings>();
  settings->file = fmu("seaway_pd_roll");
  settings->inputMap = {{"roll", "roll"}, {"roll_rate", "roll_rate"}};
  settings->parameters = {{"kp", 0.5}, {"kd", 4.0}};
  spec.settings = settings;
  spec.samplePeriod = 0.1;
  spec.outputMap = {{"delta", {"fin.angle"}}, {"steps", {}}};
  const auto law = makeLaw(spec, 0.0);
  ASSERT_EQ(law->outputCount(), 2);
  EXPECT_EQ(law->outputVariables(), (std::vector<std::string>{"delta", "steps"}));
  const double in[2] = {0.02, -0.01};
  double out[2] = {0.0, 0.0};
  const Eigen::VectorXd z;
  const auto data = law->makeData();
  for (int k = 0; k < 3; ++k)
    law->sample(0.1 * k, in, 0.1, data.get());
  law->compute(0.3, in, z, data.get(), out);
  EXPECT_EQ(out[0], -(0.5 * 0.02) + -(4.0 * -0.01));
  EXPECT_EQ(out[1], 3.0);
  EXPECT_EQ(law->columnNames(), (std::vector<std::string>{"pd_delta", "pd_steps"}));
}

std::string buildError(const std::string& law) {
  try {
    const Case c = loadCase(test::sourcePath(kCase), {"control=[" + law + "]"});
    build::Run r(c);
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "control.0") << e.what();
    EXPECT_NE(e.file().find("stabilisers_s175_fins.yaml"), std::string::npos) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error for " << law;
  return {};
}

bool says(const std::string& message, const std::string& part) {
  return message.find(part) != std::string::npos;
}

class ExternalLawErrors : public test::ScratchFolderTest {};

TEST_F(ExternalLawErrors, EachFaultIsAClearErrorAtTheBuild) {
  EXPECT_TRUE(says(buildError(pdFmu("", path("none.fmu"))), "no FMU file"));
  const std::string corrupt = write("corrupt.fmu", std::string(4096, '\x5a'));
  EXPECT_TRUE(says(buildError(pdFmu("", corrupt)), "not a readable FMU"));
  // A zip of the right name that holds no model description: a truncated FMU.
  std::string truncated;
  {
    std::ifstream in(fmu("seaway_pd_roll"), std::ios::binary);
    truncated.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(truncated.size(), 200u);
  truncated.resize(truncated.size() / 2);
  EXPECT_TRUE(says(buildError(pdFmu("", write("half.fmu", truncated))), "FMU"));
  EXPECT_TRUE(says(buildError(pdFmu("", fmu("me_only"))), "model-exchange FMU"));
  const std::string v1 = buildError(pdFmu("", fmu("fmi1")));
  EXPECT_TRUE(says(v1, "FMI version 1.0") && says(v1, "FMI 2.0")) << v1;
  EXPECT_TRUE(says(buildError(pdFmu("", fmu("fmi3"))), "FMI version 3.0"));
  EXPECT_TRUE(says(buildError(pdFmu("", fmu("no_binary"))), "no linux64 binary"));
  EXPECT_TRUE(says(buildError(pdFmu("", fmu("deg_units"))), "declared in deg"));
  // Names and causalities.
  EXPECT_TRUE(says(
      buildError(pdFmuWith("step: 0.1 s, inputs: {pitch: pitch}, outputs: {delta: fin.angle}")),
      "no variable 'pitch'"));
  EXPECT_TRUE(
      says(buildError(pdFmuWith("step: 0.1 s, inputs: {delta: roll}, outputs: {delta: fin.angle}")),
           "'delta' is output, not input"));
  EXPECT_TRUE(
      says(buildError(pdFmuWith("step: 0.1 s, inputs: {roll: roll}, outputs: {roll: fin.angle}")),
           "'roll' is input, not output"));
  EXPECT_TRUE(says(
      buildError(pdFmuWith(
          "step: 0.1 s, inputs: {roll: roll}, outputs: {delta: fin.angle}, parameters: {roll: 1}")),
      "'roll' is input, not parameter"));
  EXPECT_TRUE(
      says(buildError(pdFmuWith("step: 0.15 s, inputs: {roll: roll}, outputs: {delta: fin.angle}")),
           "multiple of the time step"));
  EXPECT_TRUE(
      says(buildError(pdFmuWith("step: 0.1 s, inputs: {roll: heel}, outputs: {delta: fin.angle}")),
           "no signal 'heel'"));
  // Plug-ins.
  EXPECT_TRUE(says(buildError("{type: plugin, library: " + std::string(SEAWAY_TEST_ABI99_PLUGIN) +
                              ", step: 0.1 s, inputs: {roll: roll}, outputs: {delta: fin.angle}}"),
                   "ABI version 99"));
  EXPECT_TRUE(says(buildError("{type: plugin, library: " + std::string(SEAWAY_TEST_PD_PLUGIN) +
                              ", step: 0.1 s, inputs: {yaw: yaw}, outputs: {delta: fin.angle}}"),
                   "no input 'yaw'"));
  EXPECT_TRUE(says(buildError("{type: plugin, library: " + std::string(SEAWAY_TEST_PD_PLUGIN) +
                              ", step: 0.1 s, inputs: {roll: roll}, outputs: {delta: fin.angle}, "
                              "parameters: {gain: 2}}"),
                   "no parameter 'gain'"));
  EXPECT_TRUE(says(buildError("{type: plugin, library: " + corrupt +
                              ", step: 0.1 s, inputs: {roll: roll}, outputs: {delta: fin.angle}}"),
                   "does not load"));
}

void expectFailedWithRecord(const Result& r, double at, const std::string& part) {
  EXPECT_EQ(r.summary.reason, dynamics::StopReason::kFailed) << r.summary.message;
  EXPECT_TRUE(says(r.summary.message, part)) << r.summary.message;
  const auto t = r.rec.series("time_s");
  ASSERT_FALSE(t.empty());
  EXPECT_NEAR(t.back(), at, 0.15);  // the record up to the failure is kept
}

TEST(ExternalLaw, DoStepErrorDiscardAndPluginFailureEndTheRun) {
  const auto law = [](const std::string& params) {
    return "{type: fmu, name: pd, file: " + fmu("seaway_pd_roll") +
           ", step: 0.1 s, inputs: {roll: roll, roll_rate: roll_rate}, outputs: {delta: "
           "fin.angle}, parameters: {" +
           params + "}}";
  };
  expectFailedWithRecord(run(law("kd: 4, fail_at: 20")), 20.0, "fmi2DoStep returned fmi2Error");
  expectFailedWithRecord(run(law("kd: 4, discard_at: 30")), 30.0, "fmi2Discard");
  expectFailedWithRecord(
      run("{type: plugin, name: pd, library: " + std::string(SEAWAY_TEST_PD_PLUGIN) +
          ", step: 0.1 s, inputs: {roll: roll, roll_rate: roll_rate}, outputs: {delta: "
          "fin.angle}, parameters: {fail_at: 12}}"),
      12.0, "asked to fail at t = 12");
}

// An FMU that calls abort() in fmi2DoStep, run in its own process: the run ends as failed
// with the signal named and the record kept (in-process, it would take the program down).
TEST(ExternalLaw, IsolatedFmuSurvivesAnAbortInDoStep) {
  const Result r = run("{type: fmu, name: pd, file: " + fmu("seaway_pd_roll") +
                       ", step: 0.1 s, isolate: true, inputs: {roll: roll, roll_rate: "
                       "roll_rate}, outputs: {delta: fin.angle}, parameters: {abort_at: 15}}");
  expectFailedWithRecord(r, 15.0, "signal 6");
}

}  // namespace
}  // namespace seaway
