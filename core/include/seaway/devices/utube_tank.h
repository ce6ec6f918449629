#pragma once
// U-tube anti-roll tank as one fluid degree of freedom tau (Lloyd 1989, Seakeeping, ch. 13;
// Holden, Perez & Fossen 2011, Ocean Eng. 38:341-359), coupled nonlinearly with all six ship
// motions. The fluid is a one-dimensional incompressible flow along the U: two vertical
// reservoirs (width w_r, fluid height h_r above the duct centreline at rest) at y = +-W/2 and
// a cross duct (height h_d) along y, all of length x_t along the ship. tau is the fluid angle:
// the port level is h_r + W tau / 2, the starboard level h_r - W tau / 2. The fluid's equation
// comes from Kane's method in the ship frame with the ship's accelerations and gravity; the
// reaction on the ship is the full 6-DOF one of the moving fluid mass (weight shift included).
// Small motions recover a_tt tau'' + b_tt tau' + c_tt tau = -a_tp phi'' - c_tp phi.

#include <string>
#include <vector>

#include <optional>

#include "seaway/case/components.h"
#include "seaway/system/force_model.h"

namespace seaway::devices {

struct UTubeGeometry {
  Vec3 position = Vec3::Zero();  // duct centreline midway between the reservoirs, in B, m
  double centreDistance = 0.0;   // W, m
  double reservoirWidth = 0.0;   // w_r, m
  double ductHeight = 0.0;       // h_d, m
  double tankLength = 0.0;       // x_t, m
  double fillHeight = 0.0;       // h_r, m
  double density = kRhoSeaWater;
  // Fluid mass (reservoirs to the duct centreline plus the duct), kg.
  double fluidMass() const;
  // Effective length of the U, 2 h_r + W w_r / h_d, m.
  double effectiveLength() const;
};

// Coefficients of the linear tank equation about the body origin (roll axis through it).
struct UTubeLinearCoefficients {
  double q = 0.0;      // Q = rho w_r x_t W^2 / 2, kg m
  double att = 0.0;    // Q (W w_r / (2 h_d) + h_r), kg m2
  double ctt = 0.0;    // Q g
  double atp = 0.0;    // Q (h_r - z_d): z_d the duct height above the roll axis
  double ctp = 0.0;    // Q g
  double omega = 0.0;  // undamped natural frequency sqrt(c_tt / a_tt), rad/s
};
UTubeLinearCoefficients linearCoefficients(const UTubeGeometry& g, double gravity);

// The duct height that gives an undamped natural period with W, w_r, h_r as given. Throws
// InputError (key "devices") when the period is too short for the fill height.
double tunedDuctHeight(const UTubeGeometry& g, double naturalPeriod, double gravity);

// Tank sizing: for a fluid mass and an undamped natural period, with W, w_r, h_r given, the
// duct height follows from the period (w_t^2 = 2 g / L_eff) and the tank length from the
// mass. Throws InputError (key "devices") when the period is too short for the fill height.
UTubeGeometry sizeTank(UTubeGeometry g, double fluidMass, double naturalPeriod, double gravity);

struct UTubeLosses {
  double dampingRatio = 0.0;  // linear, fraction of critical sqrt(a_tt c_tt)
  bool wallFriction = true;
  double viscosity = 1.19e-6;
  double elbowLoss = 0.3;
  double valveLoss = 0.0;
};

// A pump in the cross duct: it follows the command channel `<label>.pressure` (Pa, positive
// pushes fluid to port) within +-maxPressure with a first-order lag.
struct UTubePump {
  bool active = false;
  double time = 1.0;         // s
  double maxPressure = 0.0;  // Pa (0: no limit)
};

class UTubeTank : public system::ForceModel {
 public:
  UTubeTank(std::string label, const UTubeGeometry& geometry, const UTubeLosses& losses,
            const UTubePump& pump, double gravity, double initialAngle);
  std::string name() const override { return "U-tube tank " + m_label; }
  // A passive tank is linearised (its losses by equivalent linearisation at the fluid's rate);
  // a pumped one follows a law the frequency domain does not take yet.
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return m_pump.active ? system::FrequencyDomainRole::kAbsent
                         : system::FrequencyDomainRole::kLinearised;
  }
  std::string frequencyDomainObstacle() const override {
    return "an active tank's pump follows a control law, not in the frequency domain yet; run "
           "the case in the time domain";
  }
  int deviceDofCount() const override { return 1; }
  int stateCount() const override { return m_pump.active ? 1 : 0; }
  // The hull-girder loads take the tank's force on the hull at its duct's x.
  system::LoadPlacement loadPlacement() const override { return system::LoadPlacement::kStation; }
  double loadStation() const override { return m_geom.position.x(); }
  void initialState(Eigen::Ref<Eigen::VectorXd> xi, Eigen::Ref<Eigen::VectorXd> xiDot,
                    Eigen::Ref<Eigen::VectorXd> z) const override;
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override;
  std::vector<std::string> outputNames() const override;
  void outputs(const system::StageContext& ctx, std::vector<double>& values) const override;
  double energy(const system::StageContext& ctx) const override;
  // The scene marks the tank at its duct centre.
  void draw(const system::DrawContext& ctx, scene::Scene& scene) const override;
  // Sensors <label>.angle (rad), <label>.angle_rate (rad/s); an active tank's command
  // <label>.pressure (Pa).
  void declareSignals(system::SignalBus& bus) override;
  void publish(const system::StageContext& ctx) const override;

  const UTubeGeometry& geometry() const { return m_geom; }
  const UTubeLinearCoefficients& coefficients() const { return m_lin; }
  // Pressure loss along the U (Pa, signed with the flow) at a fluid angle rate.
  double pressureLoss(double tauDot) const;
  // First moment of the fluid mass about the body origin in B at a fluid angle, kg m.
  Vec3 firstMoment(double tau) const;

 private:
  struct Distribution {
    Vec3 s1;  // first moment
    Mat3 j;   // inertia tensor about the body origin
    Vec3 bv;  // d(s1)/d(tau)
    Vec3 bw;  // relative angular momentum per tau rate
    Mat3 gm;  // rho A_r W/2 * integral of t r^T ds
  };
  Distribution distribution(double tau) const;
  double pumpCommand(const system::ShipKinematics& ship) const;
  int m_angleSignal = -1, m_rateSignal = -1, m_pressureCommand = -1;

  std::string m_label;
  UTubeGeometry m_geom;
  UTubeLosses m_losses;
  UTubePump m_pump;
  double m_g;
  double m_initialAngle;
  UTubeLinearCoefficients m_lin;
  double m_k = 0.0;  // rho A_r W / 2
  Vec3 m_bvPrime, m_bwPrime;
  Distribution m_rest;
  double m_linearDamping = 0.0;
  double m_ductDiameter = 0.0, m_reservoirDiameter = 0.0;
};

// One `type: u-tube-tank` entry of the case: the geometry given in full, sized from a fluid
// mass fraction and a natural period (duct height and tank length zero until built), or tuned
// by its duct (tank length given, the duct height from the natural period when built).
struct UTubeTankEntry : DeviceEntry {
  UTubeGeometry geometry;  // density 0: the case's water
  std::optional<double> massFraction;
  std::optional<double> naturalPeriod;  // s
  UTubeLosses losses;
  UTubePump pump;
  double initialAngle = 0.0;  // rad
  std::vector<std::string> sensors() const override;
  std::vector<std::string> commands() const override;
  void build(const Case& c, system::Model& m) const override;
};
const DeviceType& uTubeTankType();

}  // namespace seaway::devices
