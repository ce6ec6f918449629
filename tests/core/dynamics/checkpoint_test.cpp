// Checkpoint and resume (RunOptions::checkpointEvery, resumeFrom): a LAMP-2 run with radiation
// memory from the panel method, a U-tube tank under its pump law, fins under a continuous
// rate law, a sampled law and the learning controller together, stopped after a checkpoint
// and resumed in a fresh run, records exactly the rows and statistics of the uninterrupted
// run, with RK4 and with the multistep integrator (whose history is part of the state); a
// checkpoint of another case, a damaged one and a case with an FMU are refused.

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>

#include "lamp2_controlled_case.h"
#include "seaway/build/run.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway {
namespace {

const std::string kCase = "name: checkpoint\n" + test::kLamp2ControlledShip + R"(
control:
  - {type: feedback, name: rate, gains: {roll_rate: -2 s}, outputs: [fin.angle]}
  - {type: feedback, name: sampled, gains: {roll: -0.5}, sample: 0.3 s, outputs: [fin.angle]}
  - {type: learning, outputs: [fin.angle]}
simulation: {duration: 36 s, dt: 0.1 s, integrator: rk4, dofs: [heave, roll, pitch]}
output: {every: 0.2 s}
)";

class Checkpoint : public test::ScratchFolderTest {
 protected:
  struct Result {
    build::MemoryRecorder rec;
    build::RunSummary summary;
  };
  Result runIt(const Case& c, build::RunOptions o, double stopAt = -1.0) {
    build::Run run(c);
    Result r;
    std::atomic<bool> cancel{false};
    if (stopAt > 0.0) {
      o.cancel = &cancel;
      o.progressInterval = 0.0;
      o.progress = [&](double t, double) {
        if (t >= stopAt)
          cancel = true;
      };
    }
    r.summary = run.execute(r.rec, o);
    return r;
  }
  void expectResumeEqualsUninterrupted(const std::string& integrator) {
    const Case c = parseCase(kCase, path("case.yaml"), {"simulation.integrator=" + integrator});
    expectResumeEqualsUninterrupted(c, 10.0, 25.0);
  }
  void expectResumeEqualsUninterrupted(const Case& c, double every, double stopAt) {
    const Result whole = runIt(c, {});
    ASSERT_EQ(whole.summary.reason, dynamics::StopReason::kCompleted) << whole.summary.message;
    build::RunOptions save;
    save.checkpointEvery = every;
    save.checkpointPath = path("checkpoint.bin");
    save.fingerprint = "case A";
    const Result stopped = runIt(c, save, stopAt);  // stopped after a checkpoint
    ASSERT_EQ(stopped.summary.reason, dynamics::StopReason::kCancelled);
    build::RunOptions resume;
    resume.resumeFrom = path("checkpoint.bin");
    resume.fingerprint = "case A";
    const Result resumed = runIt(c, resume);
    ASSERT_EQ(resumed.summary.reason, dynamics::StopReason::kCompleted) << resumed.summary.message;
    ASSERT_EQ(resumed.rec.rows().size(), whole.rec.rows().size());
    EXPECT_EQ(resumed.rec.rows(), whole.rec.rows());  // bit for bit
    EXPECT_EQ(resumed.summary.steps, whole.summary.steps);
    for (const auto& [name, s] : whole.summary.stats) {
      EXPECT_EQ(resumed.summary.stats.at(name).sum, s.sum) << name;
      EXPECT_EQ(resumed.summary.stats.at(name).maxAbs, s.maxAbs) << name;
    }
  }
};

TEST_F(Checkpoint, ResumedRk4RunEqualsTheUninterruptedOne) {
  expectResumeEqualsUninterrupted("rk4");
  // The learner acted (its weights are in the checkpoint, not only the ship's state).
  const Case c = parseCase(kCase, path("case.yaml"));
  const Result r = runIt(c, {});
  double learned = 0.0;
  for (const double v : r.rec.series("learning_command_deg"))
    learned = std::max(learned, std::abs(v));
  EXPECT_GT(learned, 0.01);
}

// Vortex-lattice fins (their wakes) and water on deck (the deck flow) are in the checkpoint too.
TEST_F(Checkpoint, VortexLatticeWakesAndGreenWaterResume) {
  expectResumeEqualsUninterrupted(
      loadCase(test::sourcePath("resources/cases/stabilisers_s175_fins.yaml"),
               {"simulation.duration=60 s", "ship.hull.panels=600",
                "control.roll_stabiliser.mode=active_fins",
                "appendages.1.lift={model: vortex-lattice}"}),
      20.0, 45.0);
  expectResumeEqualsUninterrupted(
      loadCase(test::sourcePath("resources/cases/s175_green_water_head_seas.yaml"),
               {"simulation.duration=60 s"}),
      20.0, 45.0);
}

// A sensor's lag, held noise, sampling clock and generator continue where they were.
TEST_F(Checkpoint, SensorsWithLagAndNoiseResume) {
  const Case c = parseCase("name: checkpoint\n" + test::kLamp2ControlledShip + R"(
sensors:
  - {name: gyro, signal: roll_rate, lag: 0.3 s, noise: 0.2 deg/s, noise_period: 0.4 s,
     period: 0.2 s, seed: 5}
control:
  - {type: feedback, name: rate, gains: {gyro: -2 s}, outputs: [fin.angle]}
simulation: {duration: 36 s, dt: 0.1 s, integrator: rk4, dofs: [heave, roll, pitch]}
output: {every: 0.2 s}
)",
                           path("case.yaml"));
  expectResumeEqualsUninterrupted(c, 10.0, 25.0);
}

// The accelerations held from a step's end, which a law reads and a sensor samples, come back
// with the run state.
TEST_F(Checkpoint, HeldAccelerationsResume) {
  const Case c = parseCase("name: checkpoint\n" + test::kLamp2ControlledShip + R"(
sensors:
  - {name: accelerometer, signal: heave_acceleration, lag: 0.2 s}
control:
  - {type: feedback, name: rate, gains: {roll_rate: -2 s, roll_acceleration: -0.5},
     outputs: [fin.angle]}
simulation: {duration: 36 s, dt: 0.1 s, integrator: rk4, dofs: [heave, roll, pitch]}
output: {every: 0.2 s}
)",
                           path("case.yaml"));
  expectResumeEqualsUninterrupted(c, 10.0, 25.0);
}

TEST_F(Checkpoint, ResumedMultistepRunEqualsTheUninterruptedOne) {
  expectResumeEqualsUninterrupted("abm4");
}

TEST_F(Checkpoint, AnotherCaseADamagedFileAndAnFmuAreRefused) {
  const Case c = parseCase(kCase, path("case.yaml"));
  build::RunOptions save;
  save.checkpointEvery = 10.0;
  save.checkpointPath = path("checkpoint.bin");
  save.fingerprint = "case A";
  runIt(c, save, 15.0);
  const auto resumeError = [&](const std::string& file, const std::string& fingerprint) {
    build::RunOptions o;
    o.resumeFrom = file;
    o.fingerprint = fingerprint;
    try {
      runIt(c, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "resumed from " << file;
    return std::string();
  };
  EXPECT_NE(resumeError(path("checkpoint.bin"), "case B").find("another case"), std::string::npos);
  const std::string bytes = test::readText(path("checkpoint.bin"));
  write("cut.bin", bytes.substr(0, bytes.size() / 2));
  EXPECT_NE(resumeError(path("cut.bin"), "case A").find("not a usable checkpoint"),
            std::string::npos);
  write("junk.bin", "not a checkpoint at all");
  EXPECT_NE(resumeError(path("junk.bin"), "case A").find("not a Seaway checkpoint"),
            std::string::npos);
  // A case with an FMU cannot be checkpointed (its state is inside its binary).
  const Case withFmu = parseCase(
      kCase, path("case.yaml"),
      {"control=[{type: fmu, file: " + std::string(SEAWAY_TEST_FMU_DIR) +
       "/seaway_pd_roll.fmu, step: 0.1 s, inputs: {roll_rate: roll_rate}, outputs: {delta: "
       "fin.angle}}]"});
  try {
    runIt(withFmu, save);
    ADD_FAILURE() << "an FMU case was checkpointed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("checkpoints cannot be used"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace seaway
