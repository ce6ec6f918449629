#pragma once
// A control law as a component with declared inputs and outputs (seaway/system/signals.h):
// it reads named signals (the ship's motions, the devices' coordinates), may integrate
// first-order states (an integrator) or update itself once per accepted step (a sampled law,
// a learner), and writes outputs that the case routes to actuator commands. The laws of the
// case file (control/control_spec.h) are built by their types in the registry of law types
// (case/controller_types.h: makeLaw); the control system of the model
// (dynamics/control_system.h) runs them all at every integrator stage.

#include <Eigen/Dense>
#include <complex>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "seaway/control/autopilot.h"
#include "seaway/control/control_spec.h"
#include "seaway/control/neural_controller.h"
#include "seaway/system/run_state.h"

namespace seaway {

// A feedback law's settings (type feedback): command = offset + sum gain_i signal_i.
struct FeedbackSettings : LawSettings {
  SignalGains gains;
  double offset = 0.0;  // in the command's unit
};

// A PID law's settings (type pid): error = clamp(set point, +-setpointLimit) - measured;
// command = kp error + ki int(error) - kd measured_rate, integration frozen while the command
// saturates at the output's limit in the error's direction.
struct PidSettings : LawSettings {
  SignalGains setpoint;
  double setpointLimit = 0.0;  // 0: none
  std::string measured;
  std::string measuredRate;
  double kp = 0.0, ki = 0.0, kd = 0.0;
};

}  // namespace seaway

namespace seaway::control {

class Controller {
 public:
  explicit Controller(std::string name) : m_name(std::move(name)) {}
  virtual ~Controller() = default;
  Controller(const Controller&) = delete;
  Controller& operator=(const Controller&) = delete;

  const std::string& name() const { return m_name; }
  // Signals read, in the order compute() receives them.
  virtual std::vector<std::string> inputNames() const = 0;
  // Number of outputs (compute() writes out[0 .. outputCount()-1]).
  virtual int outputCount() const { return 1; }
  // Names of the outputs of a law with several (an FMU's output variables), in order; empty
  // for a law of one output (the case's `outputs` list all take it).
  virtual std::vector<std::string> outputVariables() const { return {}; }
  // The communication step of a sampled law (s): sample() at t = 0 and every period after,
  // compute() returning what it holds. 0: sample() after every accepted step (the learner),
  // compute() at every stage.
  virtual double samplePeriod() const { return 0.0; }
  // Called once when the outputs are bound: the smallest limit of the actuators output 0
  // drives (0: none), for saturation and anti-windup. Throws InputError when the law cannot
  // work with them (the learner needs a limited fin).
  virtual void setOutputLimit(double /*limit*/) {}
  // Called once when the inputs are bound: the SI unit of each input ("m", "rad/s"); and of
  // each output (the unit of the commands it drives; empty where it drives none). Throw
  // InputError where a declared unit disagrees.
  virtual void setInputUnits(const std::vector<std::string>& /*units*/) {}
  virtual void setOutputUnits(const std::vector<std::string>& /*units*/) {}
  virtual int stateCount() const { return 0; }
  virtual void initialState(Eigen::Ref<Eigen::VectorXd> z) const { z.setZero(); }
  // The poles (1/s, the eigenvalues) of the own states' linear dynamics, for the check that the
  // run's integrator is stable for them at its time step; none where none is known.
  virtual std::vector<std::complex<double>> poles() const { return {}; }
  // What the law keeps from one call to the next beyond its states z (a held output, learned
  // weights), at the start of a run: it lives in the run's State (the control system's run
  // state holds one for each law) and is given to the calls below; null: it keeps none.
  virtual std::unique_ptr<system::ModelData> makeData() const { return nullptr; }
  // The outputs at an integrator stage from the inputs, the own states and the run state.
  // Must not allocate.
  virtual void compute(double t, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
                       const system::ModelData* data, double* out) const = 0;
  // Rates of the own states at that stage.
  virtual void rates(double /*t*/, const double* /*in*/, Eigen::Ref<const Eigen::VectorXd> /*z*/,
                     Eigen::Ref<Eigen::VectorXd> zDot) const {
    zDot.setZero();
  }
  // Once per accepted step with the inputs at its end (sampled laws update what they hold in
  // their run state).
  virtual void sample(double /*t*/, const double* /*in*/, double /*dt*/,
                      system::ModelData* /*data*/) const {}
  // The end of a run (save what was learned).
  virtual void finish(const system::ModelData* /*data*/) const {}
  // Checkpoints: why the law's state cannot be saved (empty: it can; its run state saves
  // itself).
  virtual std::string checkpointObstacle() const { return {}; }
  // Time-series columns (names with units) and their values at a recorded instant.
  virtual std::vector<std::string> columnNames() const { return {}; }
  virtual void columns(double /*t*/, const double* /*in*/, Eigen::Ref<const Eigen::VectorXd> /*z*/,
                       const system::ModelData* /*data*/, std::vector<double>& /*values*/) const {}

 private:
  std::string m_name;
};

// command = offset + sum gain_i signal_i: active fins (delta_c = -K p), rudder roll
// stabilisation, a force-specified fin, a tank pump's pressure, a moving mass's set point.
// With a sample period, the law is evaluated at the communication points and held.
class FeedbackLaw : public Controller {
 public:
  FeedbackLaw(std::string name, SignalGains gains, double offset, double samplePeriod = 0.0);
  std::vector<std::string> inputNames() const override;
  double samplePeriod() const override { return m_period; }
  // A sampled law holds its output between communication points.
  std::unique_ptr<system::ModelData> makeData() const override;
  void compute(double t, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
               const system::ModelData* data, double* out) const override;
  void sample(double t, const double* in, double dt, system::ModelData* data) const override;

 private:
  SignalGains m_gains;
  double m_offset;
  double m_period;
};

// PID course keeping (control/autopilot.h) on yaw and yaw_rate, saturating at the rudders'
// limit, with the heading-error integral as its state.
class AutopilotLaw : public Controller {
 public:
  AutopilotLaw(std::string name, const AutopilotSpec& spec, double heading);
  std::vector<std::string> inputNames() const override { return {"yaw", "yaw_rate"}; }
  void setOutputLimit(double limit) override;
  int stateCount() const override { return 1; }
  void compute(double t, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
               const system::ModelData* data, double* out) const override;
  void rates(double t, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
             Eigen::Ref<Eigen::VectorXd> zDot) const override;
  std::vector<std::string> columnNames() const override;
  void columns(double t, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
               const system::ModelData* data, std::vector<double>& values) const override;

 private:
  AutopilotSpec m_spec;
  double m_heading;
  std::optional<PidAutopilot> m_pid;
};

// The learning fin controller (control/neural_controller.h) on roll and roll_rate: it learns
// and sets its command once per accepted step and holds it over the next (sample and hold).
class LearningLaw : public Controller {
 public:
  LearningLaw(std::string name, const NeuralControllerSpec& spec);
  std::vector<std::string> inputNames() const override { return {"roll", "roll_rate"}; }
  void setOutputLimit(double limit) override;
  // The network as it starts (its initial weights) and the command it holds.
  std::unique_ptr<system::ModelData> makeData() const override;
  void compute(double t, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
               const system::ModelData* data, double* out) const override;
  void sample(double t, const double* in, double dt, system::ModelData* data) const override;
  void finish(const system::ModelData* data) const override;
  std::vector<std::string> columnNames() const override;
  void columns(double t, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
               const system::ModelData* data, std::vector<double>& values) const override;

 private:
  NeuralControllerSpec m_spec;
  std::optional<NeuralController> m_net;  // as it starts (each run learns in its own copy)
};

// PID on a measured signal toward a set point made of signals (a moving mass's drive force
// toward a roll-dependent position), derivative on the measured rate, anti-windup by
// conditional integration at the output limit.
class PidLaw : public Controller {
 public:
  PidLaw(std::string name, const PidSettings& settings);
  std::vector<std::string> inputNames() const override;
  // The measured signal's unit names the set-point column (<name>_target_<unit>).
  void setInputUnits(const std::vector<std::string>& units) override;
  void setOutputLimit(double limit) override { m_limit = limit; }
  int stateCount() const override { return 1; }
  void compute(double t, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
               const system::ModelData* data, double* out) const override;
  void rates(double t, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
             Eigen::Ref<Eigen::VectorXd> zDot) const override;
  std::vector<std::string> columnNames() const override;
  void columns(double t, const double* in, Eigen::Ref<const Eigen::VectorXd> z,
               const system::ModelData* data, std::vector<double>& values) const override;

 private:
  double target(const double* in) const;
  double raw(const double* in, double integral) const;
  SignalGains m_setpoint;
  double m_setpointLimit;
  std::string m_measured, m_rate, m_unit;
  double m_kp, m_ki, m_kd;
  double m_limit = 0.0;
};

}  // namespace seaway::control
