#pragma once
// A roll gyrostabiliser (Perez & Steinmann 2009, "Analysis of ship roll gyrostabiliser
// control", IFAC MCMC; PHYSICS.md section 6): a flywheel of spin angular momentum h spinning
// about the ship's vertical axis at rest, in a gimbal that precesses by the angle alpha about
// the athwartships axis e_y. Spin axis s = (sin alpha, 0, cos alpha) in B; one degree of
// freedom alpha. With H = h s + I_p (q + alpha_dot) e_y, the ship receives -dH/dt:
//   the moment  -h [alpha_dot (cos alpha, 0, -sin alpha) + omega x s]   (inertia I_p apart),
// and the precession obeys
//   I_p (q_dot + alpha_ddot) = h (p cos alpha - r sin alpha) - B_p alpha_dot - C_p alpha
//                              + tau_c + stop torques,
// the gyroscopic pair doing no work (their powers cancel). Linearised on a rolling ship:
//   I_44 phi_ddot + ... = tau_wave - h alpha_dot,   I_p alpha_ddot + B_p alpha_dot + C_p alpha = h
//   p,
// the coupled roll-precession equations of the paper. tau_c is the precession torque command
// <label>.torque (N m, within max_torque; a control law writes it, e.g. a precession-rate
// feedback); without one the gimbal is passive (damper and spring). The precession angle is
// held within +-max_precession by stiff end stops, and its rate within max_precession_rate by
// a brake that acts beyond it.
#include <string>
#include <vector>

#include "seaway/case/components.h"
#include "seaway/system/force_model.h"

namespace seaway::devices {

struct GyrostabiliserParams {
  double angularMomentum = 0.0;    // h = I_spin Omega, N m s
  double gimbalInertia = 0.0;      // I_p about the precession axis, kg m2
  double damping = 0.0;            // B_p, N m s/rad
  double stiffness = 0.0;          // C_p, N m/rad (a centring spring, or the gimbal's gravity)
  double maxPrecession = 0.0;      // rad, end stops (0: none)
  double maxPrecessionRate = 0.0;  // rad/s, brake beyond it (0: none)
  bool commanded = false;          // a precession torque command <label>.torque
  double maxTorque = 0.0;          // N m (0: no limit)
  double initialPrecession = 0.0;  // rad
};

class Gyrostabiliser : public system::ForceModel {
 public:
  // Throws InputError for a non-positive angular momentum or gimbal inertia.
  Gyrostabiliser(std::string label, const GyrostabiliserParams& params);
  std::string name() const override { return "gyrostabiliser " + m_label; }
  // A passive gimbal (damper and spring) is linearised; a commanded one follows a law the
  // frequency domain does not take yet.
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return m_p.commanded ? system::FrequencyDomainRole::kAbsent
                         : system::FrequencyDomainRole::kLinearised;
  }
  std::string frequencyDomainObstacle() const override {
    return "a commanded gimbal follows a control law, not in the frequency domain yet; run the "
           "case in the time domain";
  }
  int deviceDofCount() const override { return 1; }
  // The hull-girder loads take its moment on the hull at its seat's x (setSeat); the scene
  // marks it there.
  system::LoadPlacement loadPlacement() const override { return system::LoadPlacement::kStation; }
  double loadStation() const override { return m_seat.x(); }
  void setSeat(const Vec3& position) { m_seat = position; }
  void draw(const system::DrawContext& ctx, scene::Scene& scene) const override;
  void initialState(Eigen::Ref<Eigen::VectorXd> xi, Eigen::Ref<Eigen::VectorXd> xiDot,
                    Eigen::Ref<Eigen::VectorXd> z) const override;
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override;
  // Sensors <label>.precession (rad), <label>.precession_rate (rad/s); with a command, the
  // command <label>.torque (N m).
  void declareSignals(system::SignalBus& bus) override;
  void publish(const system::StageContext& ctx) const override;
  std::vector<std::string> outputNames() const override;
  void outputs(const system::StageContext& ctx, std::vector<double>& values) const override;
  // Spring and end-stop energy of the gimbal (the gyroscopic pair stores none).
  double energy(const system::StageContext& ctx) const override;
  const GyrostabiliserParams& params() const { return m_p; }

 private:
  // The gyroscopic moment on the ship (B) at a state.
  Vec3 gyroMoment(double alpha, double alphaDot, const Vec3& omega) const;
  double gimbalTorque(const system::StageContext& ctx) const;
  std::string m_label;
  GyrostabiliserParams m_p;
  double m_stopStiffness = 0.0;
  int m_angleSignal = -1, m_rateSignal = -1, m_torqueCommand = -1;
  Vec3 m_seat = Vec3::Zero();
};

// One `type: gyrostabiliser` entry of the case.
struct GyrostabiliserEntry : DeviceEntry {
  GyrostabiliserParams params;
  Vec3 position = Vec3::Zero();  // where it sits (drawn there; the moments do not depend on it)
  std::vector<std::string> sensors() const override;
  std::vector<std::string> commands() const override;
  void build(const Case& c, system::Model& m) const override;
};
const DeviceType& gyrostabiliserType();

}  // namespace seaway::devices
