#pragma once
// Model (built once from a case, then const while a run reads it) and State (everything that
// changes during a run: the integrated state, each model's run state, the integrator's history
// and the signal bus's values), after MuJoCo's mjModel/mjData split. Force models keep
// preallocated scratch (mutable: it holds nothing from one call to the next), so a stage
// allocates nothing.

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "seaway/frames.h"
#include "seaway/geometry/mesh.h"
#include "seaway/system/force_model.h"

namespace seaway::waves {
class WaveField;
}

namespace seaway::system {

struct RigidBody {
  double mass = 0.0;               // kg
  Vec3 cog = Vec3::Zero();         // centre of gravity in B, m
  Mat3 inertiaCog = Mat3::Zero();  // about the centre of gravity, B axes, kg m2
  // 6x6 rigid-body mass matrix about the body origin (Fossen 2011, eq. 3.44).
  Mat6 massMatrix() const;
  // Inertia tensor about the body origin (parallel axes).
  Mat3 inertiaOrigin() const;
};

// A model's place in the augmented state.
struct ModelSlot {
  std::unique_ptr<ForceModel> model;
  int deviceOffset = 0;  // first device DOF, counted after the 6 ship DOF
  int stateOffset = 0;   // first own state
};

struct Model {
  std::string name;
  double rho = kRhoSeaWater;
  double g = kGravity;
  RigidBody body;
  double speed = 0.0;   // m/s, steady forward speed along the course
  double course = 0.0;  // rad, course in E
  std::array<bool, 6> freeDofs{true, true, true, true, true, true};
  double divergenceAngle = deg2rad(170.0);
  std::vector<ModelSlot> forces;
  // Sensor and command channels of the run's controllers and actuators (declared by the
  // models once the model is built; the values change at every stage).
  system::SignalBus bus;
  int deviceDofs = 0;
  int ownStates = 0;
  std::shared_ptr<const waves::WaveField> waves;  // null in calm water
  // The incident waves grow from calm over this time, 1/2 (1 - cos(pi t / T)), so a run does
  // not start with the full wave on a ship at rest (0: no ramp).
  double waveRamp = 0.0;
  double rampFactor(double t) const {
    if (waveRamp <= 0.0 || t >= waveRamp)
      return 1.0;
    if (t <= 0.0)
      return 0.0;
    return 0.5 * (1.0 - std::cos(kPi * t / waveRamp));
  }
  geometry::Mesh hull;  // body frame, for scenes and diagnostics

  // Adds a force model and assigns its slices of the augmented state.
  ForceModel& add(std::unique_ptr<ForceModel> m);
  // Size of the augmented velocity vector (6 + device DOF).
  int dofCount() const { return 6 + deviceDofs; }
};

// The multistep integrator's past derivatives f_n, f_n-1, f_n-2, f_n-3 (count of them valid,
// taken at time step lastDt), and the body accelerations at the last step's end
// (ShipKinematics::acceleration, where a model reads them).
struct IntegratorHistory {
  std::vector<Eigen::VectorXd> f;
  int count = 0;
  double lastDt = 0.0;
  Vec6 acceleration = Vec6::Zero();
};

// Everything that changes during a run (Simulator::initialState makes it for its model): the
// augmented state x = [q (6 + device DOF), v (6 + device DOF), z (own states)] at time t, the
// models' run states (one entry per Model::forces slot), the integrator's history and the
// signal bus with the values of the last stage. A copy is a whole snapshot of the run.
struct State {
  double t = 0.0;
  int nq = 6;  // size of q and of v
  Eigen::VectorXd x;
  RunData data;
  IntegratorHistory integrator;
  SignalBus bus;
  auto q() { return x.head(nq); }
  auto v() { return x.segment(nq, nq); }
  auto z() { return x.tail(x.size() - 2 * nq); }
  auto q() const { return x.head(nq); }
  auto v() const { return x.segment(nq, nq); }
  auto z() const { return x.tail(x.size() - 2 * nq); }
  Vec6 eta() const { return x.head<6>(); }
  Vec6 nu() const { return x.segment<6>(nq); }
};

// Rotation matrix and Euler-rate transform of the z-y-x attitude (Fossen 2011, eq. 2.29).
Mat3 eulerRateMatrix(double phi, double theta);
// Its time derivative for Euler-angle rates phiDot, thetaDot (analytic).
Mat3 eulerRateMatrixDot(double phi, double theta, double phiDot, double thetaDot);

}  // namespace seaway::system
