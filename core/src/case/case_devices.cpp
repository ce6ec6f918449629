#include <cmath>
#include <string>

#include "case_sections.h"

namespace seaway::casefile {
namespace {

// Gains of a roll feedback: {angle_gain, rate_gain}, bare SI numbers, as the weights of roll
// and roll_rate.
SignalGains parseFeedback(const YamlReader& r) {
  r.requireMap();
  r.allowKeys({"angle_gain", "rate_gain"});
  return {{"roll", r.quantityOr("angle_gain", Quantity::kDimensionless, 0.0)},
          {"roll_rate", r.quantityOr("rate_gain", Quantity::kDimensionless, 0.0)}};
}

// A law written by a device's shorthand.
ControllerSpec deviceLaw(const YamlReader& r, const std::string& name, ControllerKind kind) {
  ControllerSpec s;
  s.kind = kind;
  s.name = name;
  s.key = r.path();
  s.line = r.line();
  s.shorthand = true;
  return s;
}

// One U-tube tank: geometry given in full, or sized from a mass fraction and a period.
UTubeTankSpec parseTank(const YamlReader& r, std::size_t index, ControlSpec& control) {
  r.allowKeys({"type", "name", "position", "centre_distance", "reservoir_width", "duct_height",
               "tank_length", "fill_height", "density", "mass_fraction", "natural_period",
               "damping_ratio", "wall_friction", "viscosity", "elbow_loss", "valve_loss",
               "initial_angle", "pump"});
  UTubeTankSpec t;
  t.name = r.textOr("name", "tank" + std::to_string(index));
  t.key = r.path();
  t.line = r.line();
  if (r.has("position"))
    t.position = r["position"].vec3(Quantity::kLength);
  t.centreDistance = r["centre_distance"].positive(Quantity::kLength);
  t.reservoirWidth = r["reservoir_width"].positive(Quantity::kLength);
  t.fillHeight = r["fill_height"].positive(Quantity::kLength);
  if (r.has("density"))
    t.density = r["density"].positive(Quantity::kDensity);
  const bool sized = r.has("mass_fraction") || r.has("natural_period");
  if (sized) {
    if (!r.has("mass_fraction") || !r.has("natural_period"))
      throw r.error("sizing needs both 'mass_fraction' and 'natural_period'");
    if (r.has("duct_height") || r.has("tank_length"))
      throw r.error("give 'duct_height' and 'tank_length', or the sizing keys, not both");
    t.massFraction = r["mass_fraction"].nonNegative(Quantity::kDimensionless);
    if (*t.massFraction >= 0.2)
      throw r["mass_fraction"].error("a tank of 20 % of the displacement or more is not sensible");
    t.naturalPeriod = r["natural_period"].positive(Quantity::kTime);
  } else {
    t.ductHeight = r["duct_height"].positive(Quantity::kLength);
    t.tankLength = r["tank_length"].positive(Quantity::kLength);
  }
  t.dampingRatio = r.quantityOr("damping_ratio", Quantity::kDimensionless, 0.0);
  if (t.dampingRatio < 0.0)
    throw r["damping_ratio"].error("must not be negative");
  if (r.has("wall_friction"))
    t.wallFriction = r["wall_friction"].boolean();
  if (r.has("viscosity"))
    t.viscosity = r["viscosity"].positive(Quantity::kDimensionless);
  if (r.has("elbow_loss"))
    t.elbowLoss = r["elbow_loss"].nonNegative(Quantity::kDimensionless);
  if (r.has("valve_loss"))
    t.valveLoss = r["valve_loss"].nonNegative(Quantity::kDimensionless);
  t.initialAngle = r.quantityOr("initial_angle", Quantity::kAngle, 0.0);
  if (std::abs(t.initialAngle) * t.centreDistance / 2.0 >= t.fillHeight)
    throw r["initial_angle"].error("empties a reservoir");
  if (r.has("pump")) {
    const YamlReader p = r["pump"];
    p.requireMap();
    p.allowKeys({"angle_gain", "rate_gain", "time", "max_pressure"});
    t.active = true;
    // The gains: pressure command = angle_gain phi + rate_gain p.
    if (p.has("angle_gain") || p.has("rate_gain")) {
      ControllerSpec law = deviceLaw(p, t.name + "_pump", ControllerKind::kFeedback);
      law.gains = {{"roll", p.quantityOr("angle_gain", Quantity::kDimensionless, 0.0)},
                   {"roll_rate", p.quantityOr("rate_gain", Quantity::kDimensionless, 0.0)}};
      law.outputs = {t.name + ".pressure"};
      control.controllers.push_back(law);
    }
    if (p.has("time"))
      t.pumpTime = p["time"].positive(Quantity::kTime);
    if (p.has("max_pressure"))
      t.maxPressure = p["max_pressure"].nonNegative(Quantity::kDimensionless);
  }
  return t;
}

// One moving mass on a straight track.
MovingMassSpec parseMovingMass(const YamlReader& r, std::size_t index, ControlSpec& control) {
  r.allowKeys({"type", "name", "mode", "mass", "mass_fraction", "position", "direction", "stroke",
               "stop_stiffness", "initial_position", "stiffness", "tuning_period", "damping",
               "damping_ratio", "target", "pid", "servo_time", "max_force"});
  MovingMassSpec s;
  s.name = r.textOr("name", "mass" + std::to_string(index));
  s.key = r.path();
  s.line = r.line();
  if (r.has("mode")) {
    const int k = r["mode"].choice({"passive", "active", "locked"});
    s.mode = k == 0 ? MovingMassSpec::Mode::kPassive
                    : (k == 1 ? MovingMassSpec::Mode::kActive : MovingMassSpec::Mode::kLocked);
  }
  if (r.has("mass") == r.has("mass_fraction"))
    throw r.error("give one of 'mass' or 'mass_fraction'");
  if (r.has("mass"))
    s.mass = r["mass"].positive(Quantity::kMass);
  else
    s.massFraction = r["mass_fraction"].positive(Quantity::kDimensionless);
  if (r.has("position"))
    s.position = r["position"].vec3(Quantity::kLength);
  if (r.has("direction")) {
    s.direction = r["direction"].vec3(Quantity::kDimensionless);
    if (!(s.direction.norm() > 0.0))
      throw r["direction"].error("the track direction must not be zero");
    s.direction.normalize();
  }
  s.stroke = r.quantityOr("stroke", Quantity::kLength, 0.0);
  if (s.stroke < 0.0)
    throw r["stroke"].error("must not be negative");
  if (r.has("stop_stiffness"))
    s.stopStiffness = r["stop_stiffness"].positive(Quantity::kDimensionless);
  s.initialPosition = r.quantityOr("initial_position", Quantity::kLength, 0.0);
  if (s.stroke > 0.0 && std::abs(s.initialPosition) > s.stroke)
    throw r["initial_position"].error("outside the stroke");
  if (r.has("stiffness") && r.has("tuning_period"))
    throw r.error("give one of 'stiffness' or 'tuning_period'");
  if (r.has("stiffness"))
    s.stiffness = r["stiffness"].nonNegative(Quantity::kDimensionless);
  if (r.has("tuning_period"))
    s.tuningPeriod = r["tuning_period"].positive(Quantity::kTime);
  if (r.has("damping") && r.has("damping_ratio"))
    throw r.error("give one of 'damping' or 'damping_ratio'");
  if (r.has("damping"))
    s.damping = r["damping"].nonNegative(Quantity::kDimensionless);
  if (r.has("damping_ratio"))
    s.dampingRatio = r["damping_ratio"].nonNegative(Quantity::kDimensionless);
  const bool active = s.mode == MovingMassSpec::Mode::kActive;
  for (const char* key : {"target", "pid", "servo_time", "max_force"}) {
    if (r.has(key) && !active)
      throw r[key].error("only for an active moving mass (mode: active)");
  }
  if (active) {
    if (r.has("stiffness") || r.has("tuning_period") || r.has("damping") || r.has("damping_ratio"))
      throw r.error("an active moving mass has no spring or damper (use 'pid')");
    // The target from roll feedback and the PID on the position error: a PID law on the drive
    // force (without them the force is what the control section's laws command).
    if (r.has("target") || r.has("pid")) {
      ControllerSpec law = deviceLaw(r, s.name, ControllerKind::kPid);
      law.setpoint = {{"roll", 0.0}, {"roll_rate", 0.0}};
      if (r.has("target"))
        law.setpoint = parseFeedback(r["target"]);
      law.setpointLimit = s.stroke;
      law.measured = s.name + ".position";
      law.measuredRate = s.name + ".velocity";
      if (r.has("pid")) {
        const YamlReader p = r["pid"];
        p.requireMap();
        p.allowKeys({"kp", "ki", "kd"});
        law.kp = p.quantityOr("kp", Quantity::kDimensionless, 0.0);
        law.ki = p.quantityOr("ki", Quantity::kDimensionless, 0.0);
        law.kd = p.quantityOr("kd", Quantity::kDimensionless, 0.0);
      }
      law.outputs = {s.name + ".force"};
      control.controllers.push_back(law);
    }
    if (r.has("servo_time"))
      s.servoTime = r["servo_time"].positive(Quantity::kTime);
    if (r.has("max_force"))
      s.maxForce = r["max_force"].positive(Quantity::kForce);
  }
  return s;
}

// One roll gyrostabiliser: {name, position, angular_momentum | (spin_inertia, spin_rate),
// gimbal_inertia, damping, stiffness, max_precession, max_precession_rate, control: torque,
// max_torque, initial_precession}.
GyrostabiliserSpec parseGyro(const YamlReader& r, std::size_t index) {
  r.allowKeys({"type", "name", "position", "angular_momentum", "spin_inertia", "spin_rate",
               "gimbal_inertia", "damping", "stiffness", "max_precession", "max_precession_rate",
               "control", "max_torque", "initial_precession"});
  GyrostabiliserSpec g;
  g.name = r.textOr("name", "gyro" + std::to_string(index));
  g.key = r.path();
  g.line = r.line();
  if (r.has("position"))
    g.position = r["position"].vec3(Quantity::kLength);
  const bool spin = r.has("spin_inertia") || r.has("spin_rate");
  if (spin == r.has("angular_momentum"))
    throw r.error("give 'angular_momentum' (N m s) or 'spin_inertia' and 'spin_rate'");
  if (spin)
    g.angularMomentum = r["spin_inertia"].positive(Quantity::kDimensionless) *
                        r["spin_rate"].positive(Quantity::kAngularRate);
  else
    g.angularMomentum = r["angular_momentum"].positive(Quantity::kDimensionless);
  g.gimbalInertia = r["gimbal_inertia"].positive(Quantity::kDimensionless);
  g.damping = r.quantityOr("damping", Quantity::kDimensionless, 0.0);
  g.stiffness = r.quantityOr("stiffness", Quantity::kDimensionless, 0.0);
  if (g.damping < 0.0 || g.stiffness < 0.0)
    throw r.error("damping and stiffness must not be negative");
  if (r.has("max_precession")) {
    g.maxPrecession = r["max_precession"].nonNegative(Quantity::kAngle);
    if (g.maxPrecession >= deg2rad(90.0))
      throw r["max_precession"].error("below 90 deg (the spin axis would lie flat)");
  }
  if (r.has("max_precession_rate"))
    g.maxPrecessionRate = r["max_precession_rate"].positive(Quantity::kAngularRate);
  if (r.has("control")) {
    r["control"].choice({"torque"});
    g.commanded = true;
  }
  if (r.has("max_torque")) {
    if (!g.commanded)
      throw r["max_torque"].error("only with control: torque");
    g.maxTorque = r["max_torque"].positive(Quantity::kMoment);
  }
  g.initialPrecession = r.quantityOr("initial_precession", Quantity::kAngle, 0.0);
  if (g.maxPrecession > 0.0 && std::abs(g.initialPrecession) > g.maxPrecession)
    throw r["initial_precession"].error("beyond max_precession");
  return g;
}

}  // namespace

void parseDevices(const YamlReader& root, Case& c) {
  if (!root.has("devices"))
    return;
  const YamlReader list = root["devices"];
  if (!list.isSequence())
    throw list.error("expected a list of devices");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YamlReader d = list.at(i);
    d.requireMap();
    const int type = d["type"].choice({"u-tube-tank", "moving-mass", "gyrostabiliser"});
    if (type == 0)
      c.devices.tanks.push_back(parseTank(d, i, c.control));
    else if (type == 1)
      c.devices.movingMasses.push_back(parseMovingMass(d, i, c.control));
    else
      c.devices.gyrostabilisers.push_back(parseGyro(d, i));
  }
}

}  // namespace seaway::casefile
