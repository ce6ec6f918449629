#pragma once
// The controllers of a run as one model (doc/case-file.md, `control`): it measures the ship's
// motions onto the signal bus, and at every integrator stage runs every law of the case on the
// signals it names and adds its outputs to the command channels it names (several laws on one
// actuator add up: the autopilot and rudder roll stabilisation on a rudder, a fin law and a
// learner on a fin). Its own states are the laws' states (integrators), one after another.
//
// Ship sensors (SI, radians): time, surge_speed, sway_speed, heave_speed (u v w in B),
// roll, pitch, yaw (the Euler angles), roll_rate, pitch_rate, yaw_rate (p q r in B), heave
// (z of the body origin in E, up). The devices add theirs (tank.angle, mass.position, ...).

#include <array>
#include <complex>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "seaway/control/control_spec.h"
#include "seaway/control/controller.h"
#include "seaway/dynamics/system_types.h"
#include "seaway/system/integrator.h"

namespace seaway::dynamics {

class ControlSystem : public ForceModel {
 public:
  // The law of a spec (the model builder's: the registry of law types builds it by its type).
  using LawMaker = std::function<std::unique_ptr<control::Controller>(const ControllerSpec&)>;
  // make: builds each spec's law; dt: the run's time step (a sampled law's period is a
  // multiple of it) and integrator the run's (a law's own dynamics must be within its reach);
  // casePath names the case in messages.
  ControlSystem(const std::vector<ControllerSpec>& specs, const LawMaker& make, double dt,
                IntegratorKind integrator, std::string casePath);

  std::string name() const override { return "control"; }
  std::string frequencyDomainObstacle() const override {
    return "control laws are not in the frequency domain yet; run the case in the time domain";
  }
  int stateCount() const override { return m_stateCount; }
  void initialState(Eigen::Ref<Eigen::VectorXd> xi, Eigen::Ref<Eigen::VectorXd> xiDot,
                    Eigen::Ref<Eigen::VectorXd> z) const override;
  void declareSignals(system::SignalBus& bus) override;
  void bindSignals(const system::SignalBus& bus) override;
  // Its run state: each law's clock (a sampled law's communication points) and the law's own
  // (control::Controller::makeData).
  std::unique_ptr<system::ModelData> makeData() const override;
  void publish(const StageContext& ctx) const override;
  void control(const StageContext& ctx) const override;
  void evaluate(const StageContext& ctx, StageOutput& out) const override;
  void afterStep(const StageContext& ctx, double dt) const override;
  void finish(const StageContext& ctx) const override;
  std::vector<std::string> outputNames() const override;
  void outputs(const StageContext& ctx, std::vector<double>& values) const override;
  std::string checkpointObstacle() const override;

  int controllerCount() const { return static_cast<int>(m_laws.size()); }

 private:
  // Refuses a law whose own poles the integrator is not stable for at the time step (an
  // InputError naming its entry, with the longest time step that would do).
  void checkPoles(const std::vector<std::complex<double>>& poles, double dt,
                  IntegratorKind integrator, const ControllerSpec& s) const;
  struct Law {
    ControllerSpec spec;
    std::unique_ptr<control::Controller> controller;
    int stateOffset = 0;
    std::vector<int> inputs;                  // bus channels, in the law's input order
    std::vector<std::pair<int, int>> routes;  // (output index, command channel)
    mutable std::vector<double> in, out;      // scratch
    double period = 0.0;                      // sampled law: its communication step
  };
  // A law's communication points in the run: whether the first (at the start) is taken, how
  // many so far, and the first's time.
  struct Clock {
    bool started = false;
    long samples = 0;
    double t0 = 0.0;
  };
  struct RunState : system::ModelDataOf<RunState> {
    std::vector<Clock> clocks;
    system::RunData laws;
    void save(std::vector<double>& out) const override;
    void load(system::RunStateReader& in) override;
  };
  // Samples a law at a communication point.
  static void sampleAt(const Law& law, Clock& clock, system::ModelData* data,
                       const system::SignalBus& bus, double t);
  // Reads a law's inputs from the bus into its scratch.
  static void gather(const Law& law, const system::SignalBus& bus);

  std::vector<Law> m_laws;
  std::string m_casePath;
  double m_dt = 0.0;
  int m_stateCount = 0;
  // Ship sensor channels: time, u v w, phi theta psi, p q r, z.
  int m_time = -1;
  std::array<int, 3> m_speed{-1, -1, -1};
  std::array<int, 3> m_angle{-1, -1, -1};
  std::array<int, 3> m_rate{-1, -1, -1};
  int m_heave = -1;
  // The accelerations (ShipKinematics::acceleration): surge, sway, heave, roll, pitch, yaw.
  std::array<int, 6> m_acceleration{-1, -1, -1, -1, -1, -1};
};

// Declares and binds the signals of every model of m (once, after the model is built).
void connectSignals(Model& m);

// The ship's sensors the control system publishes: time, u v w, phi theta psi, p q r, z, and
// the accelerations at the last step's end (surge_acceleration ... yaw_acceleration; m/s2 and
// rad/s2, in B).
std::vector<std::string> shipSignals();
// Whether a model reads one of the acceleration signals (then the simulator evaluates them).
bool accelerationsRead(const system::SignalBus& bus);

}  // namespace seaway::dynamics
