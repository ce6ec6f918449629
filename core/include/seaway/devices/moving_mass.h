#pragma once
// A point mass on a ship-fixed straight track (PHYSICS.md section 6; the paper's section 3.2):
// one degree of freedom x along the unit direction e from the track origin r0 (in B). Its
// equation carries the track components of the ship's 6-DOF acceleration and of gravity,
//   m (e.vdot + (r x e).wdot + xddot) = F + m e.g_B - m e.(w x v + w x (w x r)),
// solved in the augmented mass matrix, and the ship receives the full 6-DOF reaction
// m g_B - m a at r = r0 + x e. Passive: spring and damper; active: a drive that follows the
// force command <label>.force (N; a PID law toward a roll-dependent position writes it,
// control/controller.h) through a first-order servo within the force limit, end stops at the
// stroke; locked: the mass held at its initial position.

#include <string>
#include <vector>

#include <optional>

#include "seaway/case/components.h"
#include "seaway/system/force_model.h"

namespace seaway::devices {

struct MovingMassParams {
  enum class Mode { kPassive, kActive, kLocked };
  Mode mode = Mode::kPassive;
  double mass = 0.0;               // kg
  Vec3 origin = Vec3::Zero();      // track origin (neutral position) in B, m
  Vec3 direction = Vec3::UnitY();  // unit track direction in B
  double stroke = 0.0;             // m either side (0: unlimited)
  double stopStiffness = 0.0;      // N/m of the end stops
  double initialPosition = 0.0;    // m
  double stiffness = 0.0;          // N/m (passive)
  double damping = 0.0;            // N s/m (passive)
  double servoTime = 0.2;          // s
  double maxForce = 0.0;           // N (0: no limit)
};

class MovingMass : public system::ForceModel {
 public:
  MovingMass(std::string label, const MovingMassParams& params, double gravity);
  std::string name() const override { return "moving mass " + m_label; }
  // Passive (spring and damper) and locked masses are linearised; a driven one follows a law
  // the frequency domain does not take yet.
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return m_p.mode == MovingMassParams::Mode::kActive ? system::FrequencyDomainRole::kAbsent
                                                       : system::FrequencyDomainRole::kLinearised;
  }
  std::string frequencyDomainObstacle() const override {
    return "an active moving mass's drive follows a control law, not in the frequency domain "
           "yet; run the case in the time domain";
  }
  int deviceDofCount() const override { return 1; }
  // The hull-girder loads take its force on the hull at its track origin's x.
  system::LoadPlacement loadPlacement() const override { return system::LoadPlacement::kStation; }
  double loadStation() const override { return m_p.origin.x(); }
  // Active: the drive force (servo lag).
  int stateCount() const override { return m_p.mode == MovingMassParams::Mode::kActive ? 1 : 0; }
  void initialState(Eigen::Ref<Eigen::VectorXd> xi, Eigen::Ref<Eigen::VectorXd> xiDot,
                    Eigen::Ref<Eigen::VectorXd> z) const override;
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override;
  std::vector<std::string> outputNames() const override;
  void outputs(const system::StageContext& ctx, std::vector<double>& values) const override;
  double energy(const system::StageContext& ctx) const override;
  // The scene marks the mass at its track position in the frame shown.
  void draw(const system::DrawContext& ctx, scene::Scene& scene) const override;

  const MovingMassParams& params() const { return m_p; }
  // Sensors <label>.position (m), <label>.velocity (m/s); an active mass's command
  // <label>.force (N).
  void declareSignals(system::SignalBus& bus) override;
  void publish(const system::StageContext& ctx) const override;

 private:
  double stopForce(double x, double xDot) const;
  double stopEnergy(double x) const;
  double actuatorCommand(const system::StageContext& ctx) const;
  std::string m_label;
  MovingMassParams m_p;
  double m_g;
  int m_positionSignal = -1, m_velocitySignal = -1, m_forceCommand = -1;
};

// One `type: moving-mass` entry of the case: the mass given or a fraction of the ship's, the
// spring and damper given or from a tuning period and a damping ratio (resolved when built).
struct MovingMassEntry : DeviceEntry {
  MovingMassParams params;  // mass 0 when given as a fraction
  std::optional<double> massFraction;
  std::optional<double> tuningPeriod;  // s
  std::optional<double> dampingRatio;
  std::vector<std::string> sensors() const override;
  std::vector<std::string> commands() const override;
  void build(const Case& c, system::Model& m) const override;
};
const DeviceType& movingMassType();

}  // namespace seaway::devices
