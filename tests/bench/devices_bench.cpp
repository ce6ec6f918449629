// Cost of the internal stabiliser models per integrator stage (PHYSICS.md section 6): one
// evaluate() of the U-tube tank (passive, and active with its pump state) and of the moving
// mass (passive and active) on a rolling, pitching, heaving ship, into the 7x7 augmented
// system of a ship with one device DOF. The S175 tank of resources/cases/s175_*_tank.yaml
// (0.71 % of the displacement, 25 s) and the 1 % moving mass of the beam-sea cases. The
// active devices evaluate their pump or drive lag on the command channel (no bus here: a
// command of zero); the control laws that write the commands run in the control system.
// Run: build/tests/devices_bench.

#include <benchmark/benchmark.h>

#include <cmath>

#include "seaway/devices/moving_mass.h"
#include "seaway/devices/utube_tank.h"

namespace {

using seaway::Vec3;
using seaway::devices::MovingMass;
using seaway::devices::MovingMassParams;
using seaway::devices::UTubeGeometry;
using seaway::devices::UTubeLosses;
using seaway::devices::UTubePump;
using seaway::devices::UTubeTank;

constexpr double kDisplacement = 2.4e7;  // kg, S175 at the parametric-roll loading

// The ship and device state of one stage, varied with the iteration so nothing is constant.
struct Stage {
  seaway::system::ShipKinematics ship;
  Eigen::VectorXd xi = Eigen::VectorXd::Zero(1), xiDot = Eigen::VectorXd::Zero(1);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(2), zDot = Eigen::VectorXd::Zero(2);
  Eigen::VectorXd f = Eigen::VectorXd::Zero(7);
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(7, 7);

  // Ship and device motion at time t: roll 15 deg, pitch 3 deg, device coordinate a.
  void set(double t, double a) {
    const double phi = 0.26 * std::sin(0.25 * t), theta = 0.05 * std::sin(0.5 * t);
    ship.t = t;
    ship.eta << 0.0, 0.0, 0.5 * std::sin(0.5 * t), phi, theta, 0.0;
    ship.nu << 0.0, 0.1, 0.25 * std::cos(0.5 * t), 0.065 * std::cos(0.25 * t),
        0.025 * std::cos(0.5 * t), 0.0;
    ship.R_EB = seaway::rotationEB(phi, theta, 0.0);
    xi[0] = a * std::sin(0.25 * t + 1.0);
    xiDot[0] = 0.25 * a * std::cos(0.25 * t + 1.0);
    z[0] = 0.1 * std::sin(t);
  }
};

// Evaluates one model per iteration on a fresh stage output.
template <class Device>
void evaluateStages(benchmark::State& state, Device& device, double amplitude) {
  Stage s;
  double t = 0.0;
  for (auto _ : state) {
    s.set(t, amplitude);
    s.f.setZero();
    s.M.setZero();
    const seaway::system::StageContext ctx{s.ship, s.xi, s.xiDot, s.z.head(device.stateCount())};
    seaway::system::StageOutput out{s.f, s.M, s.zDot.head(device.stateCount()), 6};
    device.evaluate(ctx, out);
    benchmark::DoNotOptimize(s.f.data());
    benchmark::DoNotOptimize(s.M.data());
    t += 0.05;
  }
}

// The 0.71 % S175 tank of the case files, sized for a 25 s natural period.
UTubeGeometry s175Tank() {
  UTubeGeometry g;
  g.position = Vec3(-10.0, 0.0, -7.0);
  g.centreDistance = 21.0;
  g.reservoirWidth = 3.0;
  g.fillHeight = 2.0;
  return seaway::devices::sizeTank(g, 0.0071 * kDisplacement, 25.0, seaway::kGravity);
}

void BM_UTubeTankPassive(benchmark::State& state) {
  UTubeTank tank("tank", s175Tank(), UTubeLosses{}, UTubePump{}, seaway::kGravity, 0.0);
  evaluateStages(state, tank, 0.2);
}

void BM_UTubeTankActive(benchmark::State& state) {
  UTubePump pump;
  pump.active = true;
  pump.maxPressure = 2e4;
  UTubeTank tank("tank", s175Tank(), UTubeLosses{}, pump, seaway::kGravity, 0.0);
  evaluateStages(state, tank, 0.2);
}

// The 1 % moving mass on the main deck with an 8 m stroke.
MovingMassParams s175Mass(MovingMassParams::Mode mode) {
  MovingMassParams p;
  p.mode = mode;
  p.mass = 0.01 * kDisplacement;
  p.origin = Vec3(0.0, 0.0, 6.0);
  p.stroke = 8.0;
  p.stiffness = p.mass * std::pow(2.0 * seaway::kPi / 25.0, 2);
  p.damping = 0.3 * p.mass * 2.0 * seaway::kPi / 25.0;
  p.maxForce = 2e6;
  return p;
}

void BM_MovingMassPassive(benchmark::State& state) {
  MovingMass mass("mass", s175Mass(MovingMassParams::Mode::kPassive), seaway::kGravity);
  evaluateStages(state, mass, 9.0);
}

void BM_MovingMassActive(benchmark::State& state) {
  MovingMass mass("mass", s175Mass(MovingMassParams::Mode::kActive), seaway::kGravity);
  evaluateStages(state, mass, 9.0);
}

BENCHMARK(BM_UTubeTankPassive);
BENCHMARK(BM_UTubeTankActive);
BENCHMARK(BM_MovingMassPassive);
BENCHMARK(BM_MovingMassActive);

}  // namespace

BENCHMARK_MAIN();
