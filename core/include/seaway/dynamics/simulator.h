#pragma once
// The simulation loop: assembles the augmented equations of motion from the force models each
// stage and integrates them with classic RK4 or a 4th-order Adams-Bashforth-Moulton
// predictor-corrector (started with RK4). Divergence ends the run with the time, the degree of
// freedom and the reason; the record so far is kept.

#include <string>
#include <utility>
#include <vector>

#include "seaway/dynamics/system_types.h"
#include "seaway/system/integrator.h"

namespace seaway::dynamics {

// kFailed: a model stopped the run (ModelFailure: a controller's FMU returned an error).
enum class StopReason { kCompleted, kCapsized, kDiverged, kCancelled, kFailed };
const char* stopReasonName(StopReason r);

struct StepStatus {
  bool ok = true;
  StopReason reason = StopReason::kCompleted;
  std::string message;  // why the step failed
  int dof = -1;         // the offending degree of freedom, when known
};

// The simulator reads its Model (const) and changes only the State it is given and its own
// scratch; the State holds the whole run (system/model.h), so a run is continued from a copy
// of it, and two simulators may run one model.
class Simulator {
 public:
  Simulator(const Model& model, IntegratorKind kind);

  // The run's state at time 0 in the steadily moving frame: eta0 offsets the position (x y z in
  // E, phi theta psi), nuPerturbation0 is added to the steady velocity; the models' run states
  // as they start, the integrator's history empty, the signal bus as the model declared it.
  State initialState(const Vec6& eta0, const Vec6& nuPerturbation0) const;
  // The ship kinematics of a pose and velocity (scenes, recorders; no signal bus).
  ShipKinematics kinematics(double t, const Eigen::VectorXd& x) const;
  // The kinematics of a state, with its signal bus and held accelerations (the models' view).
  ShipKinematics kinematics(State& s) const;
  // Time derivative of the augmented state at s (its signals updated). Allocates nothing
  // after construction.
  void derivative(State& s, Eigen::VectorXd& xDot);
  // Advances s by dt. A failed step leaves s at the last good state.
  StepStatus step(State& s, double dt);
  // Sum of the models' generalized forces (6 ship DOF) at a state, without inertia.
  Vec6 modelForces(State& s);
  // Kinetic energy 1/2 v^T M v with the augmented mass matrix at the state.
  double kineticEnergy(State& s);
  // Kinetic energy plus the energies the models store (restoring, device potentials).
  double totalEnergy(State& s);
  // Calls afterStep on every model (done by step(); exposed for drivers that reset states).
  void afterStep(State& s, double dt);
  // Fills the signal bus of s for the kinematics kin (of s) and the augmented state x: every
  // model publishes its sensors, then the control system writes the commands (done at every
  // stage; call it before reading the models' outputs at a recorded instant).
  void updateSignals(State& s, const ShipKinematics& kin, const Eigen::VectorXd& x) const;
  // Checkpoints: the integrator's history of s (the multistep method's past derivatives, the
  // held accelerations where they are read) as numbers, and read back.
  void saveIntegrator(const State& s, std::vector<double>& out) const;
  void loadIntegrator(State& s, RunStateReader& in) const;
  // Calls finish on every model (the end of a run).
  void finish(State& s);

  // Calls f(model, ctx) for every force model, ctx holding the model's slices of the device
  // coordinates, device rates and own states of x and its run state in s.
  template <class F>
  void forEachModel(const ShipKinematics& kin, const State& s, const Eigen::VectorXd& x,
                    F&& f) const {
    const auto xi = x.segment(6, m_model.deviceDofs);
    const auto xiDot = x.segment(m_nq + 6, m_model.deviceDofs);
    const auto z = x.tail(m_model.ownStates);
    for (std::size_t i = 0; i < m_model.forces.size(); ++i) {
      const ModelSlot& slot = m_model.forces[i];
      const ForceModel& m = *slot.model;
      const int nd = m.deviceDofCount();
      const StageContext ctx{kin, xi.segment(slot.deviceOffset, nd),
                             xiDot.segment(slot.deviceOffset, nd),
                             z.segment(slot.stateOffset, m.stateCount()), s.data[i]};
      f(slot, m, ctx);
    }
  }
  template <class F>
  void forEachModel(const ShipKinematics& kin, const State& s, F&& f) const {
    forEachModel(kin, s, s.x, std::forward<F>(f));
  }

  const Model& model() const { return m_model; }

 private:
  void assemble(State& s, double t, const Eigen::VectorXd& x, Eigen::VectorXd* zDot);
  void derivative(State& s, double t, const Eigen::VectorXd& x, Eigen::VectorXd& xDot);
  ShipKinematics kinematics(State& s, double t, const Eigen::VectorXd& x) const;
  // The rigid body's Coriolis-centripetal force -C_RB(nu) nu about the body origin (the one
  // place it is written).
  Vec6 rigidBodyCoriolis(const ShipKinematics& kin) const;
  StepStatus checkState(const Eigen::VectorXd& x) const;
  void rk4(State& s, double t, Eigen::VectorXd& x, double dt);
  // One step of the integrator on s.x (not s.t).
  void integrate(State& s, double dt);

  const Model& m_model;
  IntegratorKind m_kind;
  int m_nq = 6;
  Mat6 m_massRigid;
  Mat3 m_inertiaOrigin;
  // Workspace, sized once.
  Eigen::VectorXd m_f, m_zDot, m_k1, m_k2, m_k3, m_k4, m_tmp, m_vdot, m_saved;
  Eigen::MatrixXd m_M;
  Eigen::PartialPivLU<Eigen::MatrixXd> m_lu;
  // Locked ship DOF (simulation.dofs): their rates in the steady-course frame stay as they
  // start, as a towing carriage holds a model: G nu_dot = -G' nu with Lagrange multipliers.
  std::vector<int> m_locked;
  Eigen::MatrixXd m_kkt;
  Eigen::VectorXd m_kktRhs, m_kktSol;
  Eigen::PartialPivLU<Eigen::MatrixXd> m_kktLu;
  // Whether a model reads the acceleration signals: the simulator then evaluates the
  // accelerations after each step (State::integrator.acceleration).
  bool m_accelerationsRead = false;
  Eigen::VectorXd m_kEnd;
};

}  // namespace seaway::dynamics
