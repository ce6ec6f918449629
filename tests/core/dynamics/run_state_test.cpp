// All of a run's mutable state is in its State (system/model.h, after MuJoCo's mjData): the
// radiation memory's history, the vortex-lattice fins' wakes and held loads, the sensors'
// lags, noise and generators, the sampled laws' held outputs, the learner's weights and its
// optimiser's moments, the multistep integrator's history and the signal bus. The Model is
// const while it runs, and the simulator keeps nothing from one step to the next. Shown two
// ways on a LAMP-2 case with all of them:
//  - two runs of one model, from two initial rolls, stepped in turn by one simulator, each equal
//    bit for bit to the same run stepped alone: any run state left in a model (or in the
//    simulator) would carry one run's history into the other;
//  - a State copied mid-run is a snapshot: stepped on after the original has gone further, it
//    retraces the original's steps bit for bit.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "lamp2_controlled_case.h"
#include "seaway/build/build.h"
#include "seaway/case/case.h"
#include "seaway/dynamics/simulator.h"
#include "seaway_test.h"

namespace seaway {
namespace {

const std::string kCase = "name: run_state\n" + test::kLamp2ControlledShip + R"(
sensors:
  - {name: gyro, signal: roll_rate, lag: 0.3 s, noise: 0.2 deg/s, noise_period: 0.4 s,
     period: 0.2 s, seed: 5}
control:
  - {type: feedback, name: rate, gains: {gyro: -2 s}, outputs: [fin.angle]}
  - {type: feedback, name: sampled, gains: {roll: -0.5}, sample: 0.3 s, outputs: [fin.angle]}
  - {type: learning, outputs: [fin.angle]}
simulation: {duration: 20 s, dt: 0.1 s, integrator: abm4, dofs: [heave, roll, pitch]}
)";

using Trace = std::vector<Eigen::VectorXd>;

class RunState : public test::ScratchFolderTest {
 protected:
  void SetUp() override {
    test::ScratchFolderTest::SetUp();
    c = parseCase(kCase, path("case.yaml"), {"appendages.0.lift={model: vortex-lattice}"});
    built = build::buildModel(c);
  }
  system::State start(dynamics::Simulator& sim, double rollDeg) const {
    Vec6 eta = built.equilibrium;
    eta[kRoll] += deg2rad(rollDeg);
    return sim.initialState(eta, Vec6::Zero());
  }
  // Steps s n times, the state after each.
  static Trace steps(dynamics::Simulator& sim, system::State& s, int n, double dt) {
    Trace t;
    for (int i = 0; i < n; ++i) {
      EXPECT_TRUE(sim.step(s, dt).ok) << "at " << s.t << " s";
      t.push_back(s.x);
    }
    return t;
  }
  Case c;
  build::BuiltModel built;
};

TEST_F(RunState, TwoRunsOfOneModelSteppedInTurnEqualEachRunAlone) {
  const system::Model& model = *built.model;  // const: the runs only read it
  const double dt = c.simulation.dt;
  const int n = 150;
  Trace aAlone, bAlone;
  {
    dynamics::Simulator sim(model, c.simulation.integrator);
    system::State a = start(sim, 4.0);
    aAlone = steps(sim, a, n, dt);
  }
  {
    dynamics::Simulator sim(model, c.simulation.integrator);
    system::State b = start(sim, -7.0);
    bAlone = steps(sim, b, n, dt);
  }
  dynamics::Simulator sim(model, c.simulation.integrator);
  system::State a = start(sim, 4.0), b = start(sim, -7.0);
  Trace aTurn, bTurn;
  for (int i = 0; i < n; ++i) {
    aTurn.push_back(steps(sim, a, 1, dt).front());
    bTurn.push_back(steps(sim, b, 1, dt).front());
  }
  ASSERT_EQ(aTurn.size(), aAlone.size());
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(aTurn[i], aAlone[i]) << "run a, step " << i + 1;
    EXPECT_EQ(bTurn[i], bAlone[i]) << "run b, step " << i + 1;
  }
  // The two runs differ (so the comparison could fail), and each grew a run state: the
  // learner's network and the fin's wake are in it.
  EXPECT_GT(std::abs(aAlone.back()[kRoll] - bAlone.back()[kRoll]), deg2rad(0.1));
  std::vector<double> saved;
  for (std::size_t i = 0; i < a.data.size(); ++i)
    a.data.save(i, saved);
  EXPECT_GT(saved.size(), 1000u);
}

TEST_F(RunState, ACopiedStateIsASnapshotOfTheWholeRun) {
  const system::Model& model = *built.model;
  const double dt = c.simulation.dt;
  dynamics::Simulator sim(model, c.simulation.integrator);
  system::State s = start(sim, 4.0);
  steps(sim, s, 60, dt);
  const system::State snapshot = s;  // the multistep history full, wakes shed, weights learned
  const Trace original = steps(sim, s, 80, dt);
  system::State again = snapshot;
  const Trace retraced = steps(sim, again, 80, dt);
  ASSERT_EQ(retraced.size(), original.size());
  for (std::size_t i = 0; i < original.size(); ++i)
    EXPECT_EQ(retraced[i], original[i]) << "step " << i + 1 << " after the copy";
  // Against a copy of the integrated state alone (the models' run state and the integrator's
  // history from the start): another run, so the snapshot is more than x.
  system::State bare = start(sim, 4.0);
  bare.t = snapshot.t;
  bare.x = snapshot.x;
  const Trace fromBare = steps(sim, bare, 80, dt);
  EXPECT_NE(fromBare.back(), original.back());
}

}  // namespace
}  // namespace seaway
