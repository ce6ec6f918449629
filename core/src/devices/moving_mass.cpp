#include "seaway/devices/moving_mass.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "../case/case_sections.h"
#include "seaway/control/controller.h"
#include "seaway/error.h"
#include "seaway/system/model.h"

namespace seaway::devices {

using Mode = MovingMassParams::Mode;

MovingMass::MovingMass(std::string label, const MovingMassParams& params, double gravity)
    : m_label(std::move(label)), m_p(params), m_g(gravity) {
  m_p.direction.normalize();
  // End stops default to a hundred times the stiffer of the spring and m (1 rad/s)^2.
  if (m_p.stopStiffness <= 0.0)
    m_p.stopStiffness = 100.0 * std::max(m_p.stiffness, m_p.mass);
}

void MovingMass::initialState(Eigen::Ref<Eigen::VectorXd> xi, Eigen::Ref<Eigen::VectorXd> xiDot,
                              Eigen::Ref<Eigen::VectorXd> z) const {
  xi[0] = m_p.initialPosition;
  xiDot.setZero();
  z.setZero();
}

double MovingMass::stopForce(double x, double xDot) const {
  // Elastic end stops beyond the stroke, with half-critical damping while in contact.
  if (m_p.stroke <= 0.0 || std::abs(x) <= m_p.stroke)
    return 0.0;
  const double pen = x - std::copysign(m_p.stroke, x);
  const double c = std::sqrt(m_p.stopStiffness * m_p.mass);
  return -m_p.stopStiffness * pen - c * xDot;
}

double MovingMass::stopEnergy(double x) const {
  if (m_p.stroke <= 0.0 || std::abs(x) <= m_p.stroke)
    return 0.0;
  const double pen = std::abs(x) - m_p.stroke;
  return 0.5 * m_p.stopStiffness * pen * pen;
}

void MovingMass::declareSignals(system::SignalBus& bus) {
  m_positionSignal = bus.declare(m_label + ".position", "m", system::ChannelKind::kSensor);
  m_velocitySignal = bus.declare(m_label + ".velocity", "m/s", system::ChannelKind::kSensor);
  if (m_p.mode == Mode::kActive)
    m_forceCommand =
        bus.declare(m_label + ".force", "N", system::ChannelKind::kCommand, m_p.maxForce);
}

void MovingMass::publish(const system::StageContext& ctx) const {
  if (!ctx.ship.bus || m_positionSignal < 0)
    return;
  ctx.ship.bus->set(m_positionSignal, ctx.xi[0]);
  ctx.ship.bus->set(m_velocitySignal, ctx.xiDot[0]);
}

double MovingMass::actuatorCommand(const system::StageContext& ctx) const {
  // The commanded drive force within the limit.
  const double f = ctx.ship.bus ? ctx.ship.bus->value(m_forceCommand) : 0.0;
  return m_p.maxForce > 0.0 ? std::clamp(f, -m_p.maxForce, m_p.maxForce) : f;
}

void MovingMass::evaluate(const system::StageContext& ctx, system::StageOutput& out) const {
  const double x = ctx.xi[0];
  const double xDot = ctx.xiDot[0];
  const int d = out.deviceOffset;
  const double m = m_p.mass;
  const Vec3& e = m_p.direction;
  const Vec3& r0 = m_p.origin;
  const Vec3 r = r0 + x * e;
  const Vec3 dr = x * e;
  const Vec3 v = ctx.ship.nu.head<3>();
  const Vec3 w = ctx.ship.nu.tail<3>();
  const Vec3 gB = ctx.ship.R_EB.transpose() * Vec3(0.0, 0.0, -m_g);
  const Vec3 rxe = r.cross(e);

  // Ship rows: the point mass at r less the same mass at r0, which the case's rigid body holds
  // (Fossen 2011, eq. 3.44 for a point mass), and the coupling with the track coordinate.
  auto M = out.M;
  M.block<3, 3>(0, 3) -= m * skew(dr);
  M.block<3, 3>(3, 0) += m * skew(dr);
  const Mat3 jr = r.squaredNorm() * Mat3::Identity() - r * r.transpose();
  const Mat3 j0 = r0.squaredNorm() * Mat3::Identity() - r0 * r0.transpose();
  M.block<3, 3>(3, 3) += m * (jr - j0);
  M.block<3, 1>(0, d) += m * e;
  M.block<3, 1>(3, d) += m * rxe;

  // Reaction m (g_B - a) at r: centripetal and Coriolis parts beyond those of the mass at r0,
  // and the weight shift.
  const Vec3 wv = w.cross(v);
  const Vec3 cor = 2.0 * xDot * w.cross(e);
  out.f.head<3>() += -m * (w.cross(w.cross(dr)) + cor);
  out.f.segment<3>(3) += -m * dr.cross(wv) -
                         m * (r.cross(w.cross(w.cross(r))) - r0.cross(w.cross(w.cross(r0)))) -
                         m * r.cross(cor) + m * dr.cross(gB);

  // Track equation.
  if (m_p.mode == Mode::kLocked) {
    M(d, d) = 1.0;
    out.f[d] = 0.0;
    return;
  }
  M.block<1, 3>(d, 0) += m * e.transpose();
  M.block<1, 3>(d, 3) += m * rxe.transpose();
  M(d, d) += m;
  double force = stopForce(x, xDot);
  if (m_p.mode == Mode::kPassive) {
    force += -m_p.stiffness * x - m_p.damping * xDot;
  } else {
    out.zDot[0] = (actuatorCommand(ctx) - ctx.z[0]) / m_p.servoTime;
    force += ctx.z[0];
  }
  out.f[d] += force + m * e.dot(gB) - m * e.dot(wv + w.cross(w.cross(r)));
}

double MovingMass::energy(const system::StageContext& ctx) const {
  // Spring, end stops and the weight shift m g (R_EB e x)_z relative to the track origin.
  const double x = ctx.xi[0];
  const double spring = m_p.mode == Mode::kPassive ? 0.5 * m_p.stiffness * x * x : 0.0;
  return spring + stopEnergy(x) + m_p.mass * m_g * (ctx.ship.R_EB * (x * m_p.direction)).z();
}

std::vector<std::string> MovingMass::outputNames() const {
  std::vector<std::string> n{m_label + "_position_m", m_label + "_velocity_m_s"};
  if (m_p.mode == Mode::kActive)
    n.push_back(m_label + "_force_n");
  return n;
}

void MovingMass::outputs(const system::StageContext& ctx, std::vector<double>& values) const {
  values.push_back(ctx.xi[0]);
  values.push_back(ctx.xiDot[0]);
  if (m_p.mode == Mode::kActive)
    values.push_back(ctx.z[0]);
}

// The case entry, its keys, parser, builder, drawing and placement (case/components.h).

namespace {

std::unique_ptr<DeviceEntry> parseMovingMass(const casefile::YamlReader& r, std::size_t index,
                                             ControlSpec& control) {
  r.allowKeys(movingMassType().keyNames());
  auto e = std::make_unique<MovingMassEntry>();
  MovingMassParams& s = e->params;
  e->name = r.textOr("name", "mass" + std::to_string(index));
  e->key = r.path();
  e->line = r.line();
  if (r.has("mode")) {
    const int k = r["mode"].choice({"passive", "active", "locked"});
    s.mode = k == 0 ? Mode::kPassive : (k == 1 ? Mode::kActive : Mode::kLocked);
  }
  if (r.has("mass") == r.has("mass_fraction"))
    throw r.error("give one of 'mass' or 'mass_fraction'");
  if (r.has("mass"))
    s.mass = r["mass"].positive(Quantity::kMass);
  else
    e->massFraction = r["mass_fraction"].positive(Quantity::kDimensionless);
  if (r.has("position"))
    s.origin = r["position"].vec3(Quantity::kLength);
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
    e->tuningPeriod = r["tuning_period"].positive(Quantity::kTime);
  if (r.has("damping") && r.has("damping_ratio"))
    throw r.error("give one of 'damping' or 'damping_ratio'");
  if (r.has("damping"))
    s.damping = r["damping"].nonNegative(Quantity::kDimensionless);
  if (r.has("damping_ratio"))
    e->dampingRatio = r["damping_ratio"].nonNegative(Quantity::kDimensionless);
  const bool active = s.mode == Mode::kActive;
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
      ControllerSpec law = casefile::shorthandLaw(r, e->name, "pid");
      auto pid = std::make_shared<PidSettings>();
      pid->setpoint = {{"roll", 0.0}, {"roll_rate", 0.0}};
      if (r.has("target"))
        pid->setpoint = casefile::rollFeedback(r["target"]);
      pid->setpointLimit = s.stroke;
      pid->measured = e->name + ".position";
      pid->measuredRate = e->name + ".velocity";
      if (r.has("pid")) {
        const casefile::YamlReader p = r["pid"];
        p.requireMap();
        p.allowKeys({"kp", "ki", "kd"});
        pid->kp = p.quantityOr("kp", Quantity::kDimensionless, 0.0);
        pid->ki = p.quantityOr("ki", Quantity::kDimensionless, 0.0);
        pid->kd = p.quantityOr("kd", Quantity::kDimensionless, 0.0);
      }
      law.settings = pid;
      law.outputs = {e->name + ".force"};
      control.controllers.push_back(law);
    }
    if (r.has("servo_time"))
      s.servoTime = r["servo_time"].positive(Quantity::kTime);
    if (r.has("max_force"))
      s.maxForce = r["max_force"].positive(Quantity::kForce);
  }
  return e;
}

PlacedEntry placeMovingMass(const PlaceContext& c) {
  // On the centre plane at the waterline (a pick on the deck or the bottom gives only the
  // station), a stroke of 5 m and a tuning period of 20 s scaled from the S175's beam of
  // 25.4 m (the period as Froude scaling does).
  const bool known = c.length > 0.0 && c.beam > 0.0 && c.draft > 0.0;
  const double b = known ? c.beam / 25.4 : 1.0;
  PlacedEntry e;
  e.position = Vec3(c.picked.x(), 0.0, known ? c.keelZ + c.draft : c.picked.z());
  e.yaml = "{type: moving-mass, name: mass" + std::to_string(c.index) +
           ", mode: passive, mass_fraction: 0.5 %, position: " + placedPoint(e.position) +
           ", direction: [0, 1, 0], stroke: " + placedMetres(5.0 * b) +
           ", tuning_period: " + placedSeconds(20.0 * std::sqrt(b)) + ", damping_ratio: 0.2}";
  return e;
}

}  // namespace

std::vector<std::string> MovingMassEntry::sensors() const {
  return {name + ".position", name + ".velocity"};
}

std::vector<std::string> MovingMassEntry::commands() const {
  if (params.mode != Mode::kActive)
    return {};
  return {name + ".force"};
}

void MovingMassEntry::build(const Case& c, system::Model& m) const {
  // Fractions of the case's ship mass: the loaded ship with its devices at rest.
  const double displacement = m.body.mass;
  MovingMassParams p = params;
  if (massFraction)
    p.mass = *massFraction * displacement;
  if (p.mass >= displacement)
    throw InputError("the moving mass outweighs the ship", c.path, line, key);
  if (tuningPeriod) {
    const double w = 2.0 * kPi / *tuningPeriod;
    p.stiffness = p.mass * w * w;
  }
  if (dampingRatio)
    p.damping = 2.0 * *dampingRatio * std::sqrt(p.stiffness * p.mass);
  m.add(std::make_unique<MovingMass>(name, p, m.g));
}

void MovingMass::draw(const system::DrawContext& ctx, scene::Scene& scene) const {
  if (!ctx.devices)
    return;
  const double x = ctx.value(m_label + "_position_m").value_or(0.0);
  const Vec3 at = m_p.origin + x * m_p.direction.normalized();
  scene::addMarker(scene, "moving masses", {0.10, 0.70, 0.30}, 10.0, ctx.R_EB * at + ctx.p_EB);
}

const DeviceType& movingMassType() {
  static const DeviceType type = [] {
    DeviceType t;
    t.type = "moving-mass";
    t.menu = SEAWAY_TRANSLATABLE("Components", "&Moving mass");
    t.summary =
        "`type: moving-mass` (`seaway/devices/moving_mass.h`): a point mass on a straight "
        "ship-fixed track, position x along `direction` from `position`. Columns "
        "`<name>_position_m`, `<name>_velocity_m_s`, and `<name>_force_n` (the drive's force) "
        "when active, `<name>_target_m` from its PID law; signals `<name>.position`, "
        "`<name>.velocity`, and the command `<name>.force` (N) when active.";
    const auto L = Quantity::kLength;
    const auto N = Quantity::kDimensionless;
    t.keys = {
        {"name", std::nullopt, "prefix of the time-series columns and signals", "`mass<index>`"},
        {"mode", std::nullopt,
         "`passive` (spring, damper), `active` (a drive that follows the command "
         "`<name>.force`), `locked` (held at `initial_position`)",
         "passive"},
        {"mass", Quantity::kMass, "the moving mass", "required (or `mass_fraction`)"},
        {"mass_fraction", N, "the moving mass as a fraction of the ship mass", "-"},
        {"position", L, "track origin (neutral position), body frame", "[0, 0, 0]"},
        {"direction", N, "track direction, body frame", "[0, 1, 0]"},
        {"stroke", L, "travel either side of the origin; elastic end stops beyond (0: unlimited)",
         "0"},
        {"stop_stiffness", N, "N/m of the end stops", "100 max(k, m)"},
        {"initial_position", L, "x at time 0", "0 m"},
        {"stiffness", N, "passive spring, N/m", "0"},
        {"tuning_period", Quantity::kTime, "passive spring k = m (2 pi / T)^2", "-"},
        {"damping", N, "passive damper, N s/m", "0"},
        {"damping_ratio", N, "passive damper as a fraction of critical of m on k", "-"},
        {"target", std::nullopt,
         "active: `{angle_gain: m/rad, rate_gain: m s/rad}`, target = angle_gain phi + "
         "rate_gain p, clamped to the stroke (with `pid`, the shorthand of a `pid` law, see "
         "`control`)",
         "-"},
        {"pid", std::nullopt,
         "active: `{kp: N/m, ki: N/(m s), kd: N s/m}` on the position error (derivative on "
         "velocity)",
         "-"},
        {"servo_time", Quantity::kTime, "active: actuator lag", "0.2 s"},
        {"max_force", Quantity::kForce, "active: force limit", "none"}};
    t.parse = parseMovingMass;
    t.place = placeMovingMass;
    return t;
  }();
  return type;
}

}  // namespace seaway::devices
