#pragma once
// The simulation loop: assembles the augmented equations of motion from the force models each
// stage and integrates them with classic RK4 or a 4th-order Adams-Bashforth-Moulton
// predictor-corrector (started with RK4). Divergence ends the run with the time, the degree of
// freedom and the reason; the record so far is kept.

#include <string>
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

class Simulator {
 public:
  Simulator(Model& model, IntegratorKind kind);

  // State in the steadily moving frame at time 0: eta0 offsets the position (x y z in E,
  // phi theta psi), nuPerturbation0 is added to the steady velocity.
  State initialState(const Vec6& eta0, const Vec6& nuPerturbation0) const;
  // The ship kinematics of a state (also used by recorders and scenes).
  ShipKinematics kinematics(double t, const Eigen::VectorXd& x) const;
  // Time derivative of the augmented state. Allocates nothing after construction.
  void derivative(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xDot);
  // Advances s by dt. A failed step leaves s at the last good state.
  StepStatus step(State& s, double dt);
  // Sum of the models' generalized forces (6 ship DOF) at a state, without inertia.
  Vec6 modelForces(const State& s);
  // Kinetic energy 1/2 v^T M v with the augmented mass matrix at the state.
  double kineticEnergy(const State& s);
  // Kinetic energy plus the energies the models store (restoring, device potentials).
  double totalEnergy(const State& s);
  // Calls afterStep on every model (done by step(); exposed for drivers that reset states).
  void afterStep(const State& s, double dt);
  // Fills the signal bus for the state: every model publishes its sensors, then the control
  // system writes the commands (done at every stage; call it before reading the models'
  // outputs at a recorded instant).
  void updateSignals(const ShipKinematics& kin, const Eigen::VectorXd& x);
  // Checkpoints: the integrator's own history (the multistep method's past derivatives) and
  // the held accelerations where they are read.
  void saveRunState(std::vector<double>& out) const;
  void loadRunState(RunStateReader& in);
  // Calls finish on every model (the end of a run).
  void finish(const State& s);

  // Calls f(slot, ctx) for every force model, ctx holding the model's slices of the device
  // coordinates, device rates and own states of x.
  template <class F>
  void forEachModel(const ShipKinematics& kin, const Eigen::VectorXd& x, F&& f) const {
    const auto xi = x.segment(6, m_model.deviceDofs);
    const auto xiDot = x.segment(m_nq + 6, m_model.deviceDofs);
    const auto z = x.tail(m_model.ownStates);
    for (ModelSlot& slot : m_model.forces) {
      const int nd = slot.model->deviceDofCount();
      const StageContext ctx{kin, xi.segment(slot.deviceOffset, nd),
                             xiDot.segment(slot.deviceOffset, nd),
                             z.segment(slot.stateOffset, slot.model->stateCount())};
      f(slot, ctx);
    }
  }

  Model& model() { return m_model; }
  const Model& model() const { return m_model; }

 private:
  void assemble(double t, const Eigen::VectorXd& x, Eigen::VectorXd* zDot);
  // The rigid body's Coriolis-centripetal force -C_RB(nu) nu about the body origin (the one
  // place it is written).
  Vec6 rigidBodyCoriolis(const ShipKinematics& kin) const;
  StepStatus checkState(const Eigen::VectorXd& x) const;
  void rk4(double t, Eigen::VectorXd& x, double dt);
  // One step of the integrator on s.x (not s.t).
  void integrate(State& s, double dt);

  Model& m_model;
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
  std::vector<Eigen::VectorXd> m_history;  // ABM4 derivatives f_n, f_n-1, f_n-2, f_n-3
  int m_historyCount = 0;
  double m_lastDt = 0.0;
  // The accelerations at the last step's end (ShipKinematics::acceleration), evaluated after
  // each step when a model reads the acceleration signals.
  bool m_accelerationsRead = false;
  Vec6 m_acceleration = Vec6::Zero();
  Eigen::VectorXd m_kEnd;
};

}  // namespace seaway::dynamics
