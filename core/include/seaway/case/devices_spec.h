#pragma once
// The `devices` section of a case (see doc/case-file.md), parsed by
// core/src/case/case_devices.cpp and turned into force models by the model builder.
//
// The ship's mass, centre of gravity and gyradii in the case are those of the loaded ship with
// every device at rest in its neutral position (tank fluid level, mass at the track origin):
// the device models add only the change of the mass distribution from that position, the
// device degrees of freedom and their coupling with the ship.

#include <optional>
#include <string>
#include <vector>

#include "seaway/frames.h"

namespace seaway {

// U-tube anti-roll tank across the ship (Lloyd 1989, ch. 13; Holden, Perez & Fossen 2011).
struct UTubeTankSpec {
  std::string name;
  std::string key;  // dotted key and line of the entry, for messages
  int line = 0;
  Vec3 position = Vec3::Zero();  // duct centreline, midway between the reservoirs, in B, m
  double centreDistance = 0.0;   // W, between the reservoir centrelines, m
  double reservoirWidth = 0.0;   // w_r, m
  double ductHeight = 0.0;       // h_d, m (0: from the sizing)
  double tankLength = 0.0;       // x_t, along the ship, m (0: from the sizing)
  double fillHeight = 0.0;       // h_r, fluid height in each reservoir above the duct, m
  double density = 0.0;          // kg/m3 (0: the water density of the case)
  // Sizing: a fluid mass as a fraction of the displacement and a natural period give the duct
  // height and the tank length (both zero above).
  std::optional<double> massFraction;
  std::optional<double> naturalPeriod;  // s
  // Losses: linear damping as a fraction of the tank's critical damping, wall shear (Darcy
  // friction from the Reynolds number), elbow and valve loss coefficients at the duct velocity.
  double dampingRatio = 0.0;
  bool wallFriction = true;
  double viscosity = 1.19e-6;  // m2/s
  double elbowLoss = 0.3;      // per elbow (two elbows)
  double valveLoss = 0.0;
  double initialAngle = 0.0;  // rad, fluid angle tau at time 0
  // Active tank: a pump in the cross duct that follows the pressure command `<name>.pressure`
  // (Pa, positive pushes fluid to port; the `pump` gains of the case are a feedback law on it,
  // case/control_spec.h) with a first-order lag and a limit.
  bool active = false;
  double pumpTime = 1.0;     // s, first-order lag of the pump pressure
  double maxPressure = 0.0;  // Pa (0: no limit)
};

// Moving mass on a ship-fixed straight track.
struct MovingMassSpec {
  std::string name;
  std::string key;  // dotted key and line of the entry, for messages
  int line = 0;
  enum class Mode { kPassive, kActive, kLocked };
  Mode mode = Mode::kPassive;
  std::optional<double> mass;          // kg
  std::optional<double> massFraction;  // of the displacement
  Vec3 position = Vec3::Zero();        // track origin (neutral position) in B, m
  Vec3 direction = Vec3::UnitY();      // track direction in B (normalised)
  double stroke = 0.0;                 // m either side of the origin (0: unlimited)
  double stopStiffness = 0.0;          // N/m of the end stops (0: 100 x the spring or m w^2)
  double initialPosition = 0.0;        // m along the track at time 0
  // Passive: spring (or a tuning period) and damper.
  double stiffness = 0.0;              // N/m
  std::optional<double> tuningPeriod;  // s: stiffness = m (2 pi / T)^2
  double damping = 0.0;                // N s/m
  std::optional<double> dampingRatio;  // fraction of critical of the mass on its spring
  // Active: a drive that follows the force command `<name>.force` (N) with a first-order servo
  // lag and a force limit (the `target` and `pid` of the case are a PID law on it,
  // case/control_spec.h).
  double servoTime = 0.2;  // s
  double maxForce = 0.0;   // N (0: no limit)
};

// Roll gyrostabiliser (devices/gyrostabiliser.h): a flywheel spinning about the vertical in a
// gimbal precessing about the athwartships axis.
struct GyrostabiliserSpec {
  std::string name;
  std::string key;  // dotted key and line of the entry, for messages
  int line = 0;
  Vec3 position = Vec3::Zero();  // where it sits (drawn there; the moments do not depend on it)
  double angularMomentum = 0.0;  // h, N m s (or spin inertia x spin rate)
  double gimbalInertia = 0.0;    // I_p, kg m2
  double damping = 0.0;          // B_p, N m s/rad
  double stiffness = 0.0;        // C_p, N m/rad
  double maxPrecession = deg2rad(70.0);
  double maxPrecessionRate = 0.0;  // rad/s (0: none)
  bool commanded = false;          // `control`: a law writes <name>.torque
  double maxTorque = 0.0;          // N m (0: none)
  double initialPrecession = 0.0;
};

struct DevicesSpec {
  std::vector<UTubeTankSpec> tanks;
  std::vector<MovingMassSpec> movingMasses;
  std::vector<GyrostabiliserSpec> gyrostabilisers;
};

}  // namespace seaway
