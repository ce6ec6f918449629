#include "seaway/devices/gyrostabiliser.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "../case/case_sections.h"
#include "seaway/error.h"
#include "seaway/system/model.h"

namespace seaway::devices {

Gyrostabiliser::Gyrostabiliser(std::string label, const GyrostabiliserParams& params)
    : m_label(std::move(label)), m_p(params) {
  if (!(m_p.angularMomentum > 0.0) || !(m_p.gimbalInertia > 0.0))
    throw InputError("gyrostabiliser '" + m_label +
                     "' needs a positive angular momentum and gimbal inertia");
  // End stops: a hundred times the stiffer of the spring and I_p (1 rad/s)^2.
  m_stopStiffness = 100.0 * std::max(m_p.stiffness, m_p.gimbalInertia);
}

void Gyrostabiliser::initialState(Eigen::Ref<Eigen::VectorXd> xi, Eigen::Ref<Eigen::VectorXd> xiDot,
                                  Eigen::Ref<Eigen::VectorXd> z) const {
  xi[0] = m_p.initialPrecession;
  xiDot.setZero();
  z.setZero();
}

Vec3 Gyrostabiliser::gyroMoment(double alpha, double alphaDot, const Vec3& omega) const {
  const double c = std::cos(alpha), s = std::sin(alpha);
  const Vec3 spin(s, 0.0, c);
  return -m_p.angularMomentum * (alphaDot * Vec3(c, 0.0, -s) + omega.cross(spin));
}

double Gyrostabiliser::gimbalTorque(const system::StageContext& ctx) const {
  const double a = ctx.xi[0], aDot = ctx.xiDot[0];
  double tau = -m_p.damping * aDot - m_p.stiffness * a;
  if (m_p.maxPrecession > 0.0 && std::abs(a) > m_p.maxPrecession) {
    // Elastic stops with half-critical damping while in contact.
    const double pen = a - std::copysign(m_p.maxPrecession, a);
    tau += -m_stopStiffness * pen - std::sqrt(m_stopStiffness * m_p.gimbalInertia) * aDot;
  }
  if (m_p.maxPrecessionRate > 0.0 && std::abs(aDot) > m_p.maxPrecessionRate) {
    // The brake: a damping of 10 I_p / (1 s) on the excess rate.
    const double excess = aDot - std::copysign(m_p.maxPrecessionRate, aDot);
    tau += -10.0 * m_p.gimbalInertia * excess;
  }
  if (m_p.commanded && ctx.ship.bus) {
    const double c = ctx.ship.bus->value(m_torqueCommand);
    tau += m_p.maxTorque > 0.0 ? std::clamp(c, -m_p.maxTorque, m_p.maxTorque) : c;
  }
  return tau;
}

void Gyrostabiliser::evaluate(const system::StageContext& ctx, system::StageOutput& out) const {
  const int d = out.deviceOffset;
  const double a = ctx.xi[0], aDot = ctx.xiDot[0];
  const Vec3 w = ctx.ship.nu.tail<3>();
  // Inertia: the gimbal about e_y, coupled with the ship's pitch (H carries I_p (q + alpha_dot);
  // I_p q is in the case's rigid body already, which holds the device at rest). The gimbal's
  // own centripetal terms, omega x I_p (q + alpha_dot) e_y, are left out (of order I_p w^2).
  auto M = out.M;
  M(d, d) += m_p.gimbalInertia;
  M(d, kPitch) += m_p.gimbalInertia;
  M(kPitch, d) += m_p.gimbalInertia;
  // The gyroscopic moment on the ship and the precession torque from the ship's rotation.
  out.f.segment<3>(3) += gyroMoment(a, aDot, w);
  out.f[d] += m_p.angularMomentum * (w.x() * std::cos(a) - w.z() * std::sin(a)) + gimbalTorque(ctx);
}

double Gyrostabiliser::energy(const system::StageContext& ctx) const {
  const double a = ctx.xi[0];
  double e = 0.5 * m_p.stiffness * a * a;
  if (m_p.maxPrecession > 0.0 && std::abs(a) > m_p.maxPrecession) {
    const double pen = std::abs(a) - m_p.maxPrecession;
    e += 0.5 * m_stopStiffness * pen * pen;
  }
  return e;
}

void Gyrostabiliser::declareSignals(system::SignalBus& bus) {
  m_angleSignal = bus.declare(m_label + ".precession", "rad", system::ChannelKind::kSensor);
  m_rateSignal = bus.declare(m_label + ".precession_rate", "rad/s", system::ChannelKind::kSensor);
  if (m_p.commanded)
    m_torqueCommand =
        bus.declare(m_label + ".torque", "N m", system::ChannelKind::kCommand, m_p.maxTorque);
}

void Gyrostabiliser::publish(const system::StageContext& ctx) const {
  if (!ctx.ship.bus || m_angleSignal < 0)
    return;
  ctx.ship.bus->set(m_angleSignal, ctx.xi[0]);
  ctx.ship.bus->set(m_rateSignal, ctx.xiDot[0]);
}

std::vector<std::string> Gyrostabiliser::outputNames() const {
  return {m_label + "_precession_deg", m_label + "_precession_rate_deg_s",
          m_label + "_roll_moment_kNm"};
}

void Gyrostabiliser::outputs(const system::StageContext& ctx, std::vector<double>& values) const {
  values.push_back(rad2deg(ctx.xi[0]));
  values.push_back(rad2deg(ctx.xiDot[0]));
  values.push_back(gyroMoment(ctx.xi[0], ctx.xiDot[0], ctx.ship.nu.tail<3>()).x() / 1e3);
}

// The case entry, its keys, parser, builder, drawing and placement (case/components.h).

namespace {

std::unique_ptr<DeviceEntry> parseGyro(const casefile::YamlReader& r, std::size_t index,
                                       ControlSpec&) {
  r.allowKeys(gyrostabiliserType().keyNames());
  auto e = std::make_unique<GyrostabiliserEntry>();
  GyrostabiliserParams& g = e->params;
  g.maxPrecession = deg2rad(70.0);
  e->name = r.textOr("name", "gyro" + std::to_string(index));
  e->key = r.path();
  e->line = r.line();
  if (r.has("position"))
    e->position = r["position"].vec3(Quantity::kLength);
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
  return e;
}

PlacedEntry placeGyro(const PlaceContext& c) {
  // On the centre plane at the waterline, sized as the marine units are: about 0.3 N m s of
  // angular momentum per kilogram of displacement (0.6 L B T of water), a gimbal of 2 % of it
  // (kg m2 per N m s), and a precession damper that adds h^2 / B_p = h of roll damping.
  const bool known = c.length > 0.0 && c.beam > 0.0 && c.draft > 0.0;
  const double lbt = known ? c.length * c.beam * c.draft : 60.0;
  const double h = 0.3 * 0.6 * 1025.0 * lbt;
  PlacedEntry e;
  e.position = Vec3(c.picked.x(), 0.0, known ? c.keelZ + c.draft : c.picked.z());
  e.yaml = "{type: gyrostabiliser, name: gyro" + std::to_string(c.index) +
           ", position: " + placedPoint(e.position) + ", angular_momentum: " + placedNumber(h) +
           ", gimbal_inertia: " + placedNumber(0.02 * h) + ", damping: " + placedNumber(h) +
           ", stiffness: " + placedNumber(0.05 * h) + ", max_precession: 70 deg}";
  return e;
}

}  // namespace

std::vector<std::string> GyrostabiliserEntry::sensors() const {
  return {name + ".precession", name + ".precession_rate"};
}

std::vector<std::string> GyrostabiliserEntry::commands() const {
  if (!params.commanded)
    return {};
  return {name + ".torque"};
}

void GyrostabiliserEntry::build(const Case& c, system::Model& m) const {
  try {
    auto gyro = std::make_unique<Gyrostabiliser>(name, params);
    gyro->setSeat(position);
    m.add(std::move(gyro));
  } catch (const InputError& e) {
    throw InputError(e.what(), c.path, line, key);
  }
}

void Gyrostabiliser::draw(const system::DrawContext& ctx, scene::Scene& scene) const {
  if (ctx.devices)
    scene::addMarker(scene, "gyrostabilisers", {0.80, 0.20, 0.75}, 12.0,
                     ctx.R_EB * m_seat + ctx.p_EB);
}

const DeviceType& gyrostabiliserType() {
  static const DeviceType type = [] {
    DeviceType t;
    t.type = "gyrostabiliser";
    t.menu = SEAWAY_TRANSLATABLE("Components", "&Gyrostabiliser");
    t.summary =
        "`type: gyrostabiliser` (Perez & Steinmann 2009; `seaway/devices/gyrostabiliser.h`): a "
        "flywheel of angular momentum h spinning about the ship's vertical at rest, in a gimbal "
        "that precesses by alpha about the athwartships axis; the ship feels -dH/dt (roll moment "
        "-h alpha_dot cos alpha at small pitch and yaw rates), the gimbal h (p cos alpha - r sin "
        "alpha). Its mass is in the ship's. Columns `<name>_precession_deg`, "
        "`<name>_precession_rate_deg_s`, `<name>_roll_moment_kNm`; signals `<name>.precession`, "
        "`<name>.precession_rate`; with `control: torque` the command `<name>.torque` (N m) for "
        "a precession law in `control`. Example: `resources/cases/boat45_beam_seas_gyro.yaml`.";
    const auto N = Quantity::kDimensionless;
    t.keys = {
        {"name", std::nullopt, "prefix of the columns and signals", "`gyro<index>`"},
        {"position", Quantity::kLength,
         "where it sits (drawn there; the moments do not depend on it)", "[0, 0, 0]"},
        {"angular_momentum", N, "h = I_spin Omega, N m s", "required (or the spin pair)"},
        {"spin_inertia", N, "the flywheel's inertia about its spin axis, kg m2", "-"},
        {"spin_rate", Quantity::kAngularRate, "its spin rate (`9000 rpm`)", "-"},
        {"gimbal_inertia", N, "I_p about the precession axis, kg m2", "required"},
        {"damping", N, "B_p of the gimbal, N m s/rad (a brake)", "0"},
        {"stiffness", N, "C_p of the gimbal, N m/rad (a centring spring or its pendulum)", "0"},
        {"max_precession", Quantity::kAngle,
         "end stops (stiff, half-critical damping in contact); below 90 deg, 0: none", "70 deg"},
        {"max_precession_rate", Quantity::kAngularRate,
         "a brake (10 I_p per second) on the rate beyond it", "none"},
        {"control", std::nullopt, "`torque`: the precession torque command `<name>.torque`",
         "none"},
        {"max_torque", Quantity::kMoment, "limit of that command", "none"},
        {"initial_precession", Quantity::kAngle, "alpha at time 0", "0"}};
    t.parse = parseGyro;
    t.place = placeGyro;
    return t;
  }();
  return type;
}

}  // namespace seaway::devices
