#include "seaway/devices/utube_tank.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "../case/case_sections.h"
#include "seaway/control/controller.h"
#include "seaway/error.h"
#include "seaway/system/model.h"

namespace seaway::devices {
namespace {

// Second moment integral of r r^T over a uniform line mass from a to b.
Mat3 lineSecondMoment(double mass, const Vec3& a, const Vec3& b) {
  return mass * ((a * a.transpose() + b * b.transpose()) / 3.0 +
                 (a * b.transpose() + b * a.transpose()) / 6.0);
}

// Darcy friction factor of a smooth duct: laminar 64/Re, turbulent Haaland (1983) with zero
// roughness, the larger of the two in between.
double darcyFriction(double re) {
  const double laminar = 64.0 / re;
  if (re < 2000.0)
    return laminar;
  const double inv = -1.8 * std::log10(6.9 / re);
  return std::max(laminar, 1.0 / (inv * inv));
}

// Pressure loss of wall shear over a length L of hydraulic diameter D at velocity u, signed.
double wallShear(double rho, double nu, double u, double diameter, double length) {
  const double re = std::abs(u) * diameter / nu;
  if (re <= 0.0)
    return 0.0;
  return darcyFriction(re) * (length / diameter) * 0.5 * rho * u * std::abs(u);
}

}  // namespace

double UTubeGeometry::fluidMass() const {
  return density * tankLength * (2.0 * reservoirWidth * fillHeight + ductHeight * centreDistance);
}

double UTubeGeometry::effectiveLength() const {
  return 2.0 * fillHeight + centreDistance * reservoirWidth / ductHeight;
}

UTubeLinearCoefficients linearCoefficients(const UTubeGeometry& g, double gravity) {
  // Lloyd (1989), eqs. 13.x in the form of Holden, Perez & Fossen (2011), eq. 2: Q and the
  // coefficients of the fluid equation; a_tp about the body origin from the derivation in the
  // class comment (z_d is the duct centreline height above the roll axis).
  UTubeLinearCoefficients c;
  const double w = g.centreDistance;
  c.q = g.density * g.reservoirWidth * g.tankLength * w * w / 2.0;
  c.att = c.q * (w * g.reservoirWidth / (2.0 * g.ductHeight) + g.fillHeight);
  c.ctt = c.q * gravity;
  c.atp = c.q * (g.fillHeight - g.position.z());
  c.ctp = c.q * gravity;
  c.omega = std::sqrt(c.ctt / c.att);
  return c;
}

double tunedDuctHeight(const UTubeGeometry& g, double naturalPeriod, double gravity) {
  // w_t^2 = 2 g / (2 h_r + W w_r / h_d) gives the area ratio w_r / h_d.
  const double w = 2.0 * kPi / naturalPeriod;
  const double lEff = 2.0 * gravity / (w * w);
  const double ratio = (lEff - 2.0 * g.fillHeight) / g.centreDistance;
  if (!(ratio > 0.0)) {
    throw InputError("a natural period of " + std::to_string(naturalPeriod) +
                         " s is too short for the fill height of the tank",
                     "", 0, "devices");
  }
  return g.reservoirWidth / ratio;
}

UTubeGeometry sizeTank(UTubeGeometry g, double fluidMass, double naturalPeriod, double gravity) {
  // Period: the duct height (tunedDuctHeight); mass: m = rho x_t (2 w_r h_r + h_d W) gives the
  // tank length.
  g.ductHeight = tunedDuctHeight(g, naturalPeriod, gravity);
  if (!(fluidMass > 0.0))
    throw InputError("the tank mass must be positive", "", 0, "devices");
  g.tankLength =
      fluidMass /
      (g.density * (2.0 * g.reservoirWidth * g.fillHeight + g.ductHeight * g.centreDistance));
  return g;
}

UTubeTank::UTubeTank(std::string label, const UTubeGeometry& geometry, const UTubeLosses& losses,
                     const UTubePump& pump, double gravity, double initialAngle)
    : m_label(std::move(label)),
      m_geom(geometry),
      m_losses(losses),
      m_pump(pump),
      m_g(gravity),
      m_initialAngle(initialAngle) {
  m_lin = linearCoefficients(m_geom, m_g);
  const double w = m_geom.centreDistance;
  m_k = m_geom.density * m_geom.reservoirWidth * m_geom.tankLength * w / 2.0;
  // Derivatives of the coupling vectors: only the free-surface ends move with tau.
  const Vec3& c = m_geom.position;
  const Vec3 ductStarboard = c + Vec3(0.0, -w / 2.0, 0.0);
  const Vec3 ductPort = c + Vec3(0.0, w / 2.0, 0.0);
  m_bvPrime = m_k * Vec3(0.0, 0.0, w);
  m_bwPrime = m_k * (Vec3(0.0, 0.0, -w / 2.0).cross(ductStarboard) +
                     ductPort.cross(Vec3(0.0, 0.0, w / 2.0)));
  m_rest = distribution(0.0);
  m_linearDamping = 2.0 * m_losses.dampingRatio * std::sqrt(m_lin.att * m_lin.ctt);
  // Hydraulic diameters 4 A / P of the duct and the reservoirs.
  const double xt = m_geom.tankLength;
  m_ductDiameter = 2.0 * m_geom.ductHeight * xt / (m_geom.ductHeight + xt);
  m_reservoirDiameter = 2.0 * m_geom.reservoirWidth * xt / (m_geom.reservoirWidth + xt);
}

void UTubeTank::initialState(Eigen::Ref<Eigen::VectorXd> xi, Eigen::Ref<Eigen::VectorXd> xiDot,
                             Eigen::Ref<Eigen::VectorXd> z) const {
  xi[0] = m_initialAngle;
  xiDot.setZero();
  z.setZero();
}

UTubeTank::Distribution UTubeTank::distribution(double tau) const {
  // The U as three straight segments from the starboard free surface to the port one; the
  // fluid as line masses rho A along them (the one-dimensional flow model).
  const double w = m_geom.centreDistance;
  const double hs = m_geom.fillHeight - w * tau / 2.0;
  const double hp = m_geom.fillHeight + w * tau / 2.0;
  const Vec3& c = m_geom.position;
  const Vec3 surfStarboard = c + Vec3(0.0, -w / 2.0, hs);
  const Vec3 ductStarboard = c + Vec3(0.0, -w / 2.0, 0.0);
  const Vec3 ductPort = c + Vec3(0.0, w / 2.0, 0.0);
  const Vec3 surfPort = c + Vec3(0.0, w / 2.0, hp);
  const double areaR = m_geom.reservoirWidth * m_geom.tankLength;
  const double areaD = m_geom.ductHeight * m_geom.tankLength;
  const double rho = m_geom.density;
  const double ms = rho * areaR * hs, md = rho * areaD * w, mp = rho * areaR * hp;
  Distribution d;
  d.s1 = 0.5 * (ms * (ductStarboard + surfStarboard) + md * (ductStarboard + ductPort) +
                mp * (ductPort + surfPort));
  const Mat3 rr = lineSecondMoment(ms, ductStarboard, surfStarboard) +
                  lineSecondMoment(md, ductStarboard, ductPort) +
                  lineSecondMoment(mp, ductPort, surfPort);
  d.j = rr.trace() * Mat3::Identity() - rr;
  d.bv = m_k * (surfPort - surfStarboard);
  // Along the path: integral of r x t ds = sum of p_a x p_b, of t r^T ds = sum of
  // (p_b - p_a)(p_a + p_b)^T / 2 per segment.
  const Vec3 pts[4] = {surfStarboard, ductStarboard, ductPort, surfPort};
  d.bw.setZero();
  d.gm.setZero();
  for (int i = 0; i < 3; ++i) {
    d.bw += pts[i].cross(pts[i + 1]);
    d.gm += 0.5 * (pts[i + 1] - pts[i]) * (pts[i] + pts[i + 1]).transpose();
  }
  d.bw *= m_k;
  d.gm *= m_k;
  return d;
}

Vec3 UTubeTank::firstMoment(double tau) const {
  return distribution(tau).s1;
}

double UTubeTank::pressureLoss(double tauDot) const {
  // Wall shear in the duct and the two reservoir columns, elbow and valve losses at the duct
  // velocity (continuity: u_d = u_r w_r / h_d, u_r = W tau' / 2).
  const double rho = m_geom.density;
  const double ur = m_geom.centreDistance * tauDot / 2.0;
  const double ud = ur * m_geom.reservoirWidth / m_geom.ductHeight;
  double dp = (2.0 * m_losses.elbowLoss + m_losses.valveLoss) * 0.5 * rho * ud * std::abs(ud);
  if (m_losses.wallFriction) {
    dp += wallShear(rho, m_losses.viscosity, ud, m_ductDiameter, m_geom.centreDistance);
    dp += wallShear(rho, m_losses.viscosity, ur, m_reservoirDiameter, 2.0 * m_geom.fillHeight);
  }
  return dp;
}

void UTubeTank::declareSignals(system::SignalBus& bus) {
  m_angleSignal = bus.declare(m_label + ".angle", "rad", system::ChannelKind::kSensor);
  m_rateSignal = bus.declare(m_label + ".angle_rate", "rad/s", system::ChannelKind::kSensor);
  if (m_pump.active)
    m_pressureCommand =
        bus.declare(m_label + ".pressure", "Pa", system::ChannelKind::kCommand, m_pump.maxPressure);
}

void UTubeTank::publish(const system::StageContext& ctx) const {
  if (!ctx.ship.bus || m_angleSignal < 0)
    return;
  ctx.ship.bus->set(m_angleSignal, ctx.xi[0]);
  ctx.ship.bus->set(m_rateSignal, ctx.xiDot[0]);
}

double UTubeTank::pumpCommand(const system::ShipKinematics& ship) const {
  const double cmd = ship.bus ? ship.bus->value(m_pressureCommand) : 0.0;
  if (m_pump.maxPressure > 0.0)
    return std::clamp(cmd, -m_pump.maxPressure, m_pump.maxPressure);
  return cmd;
}

void UTubeTank::evaluate(const system::StageContext& ctx, system::StageOutput& out) const {
  const double tau = ctx.xi[0];
  const double tauDot = ctx.xiDot[0];
  const int d = out.deviceOffset;
  const Vec3 v = ctx.ship.nu.head<3>();
  const Vec3 w = ctx.ship.nu.tail<3>();
  const Vec3 gB = ctx.ship.R_EB.transpose() * Vec3(0.0, 0.0, -m_g);
  const Distribution dist = distribution(tau);
  const Vec3 ds = dist.s1 - m_rest.s1;
  const Mat3 dj = dist.j - m_rest.j;

  // Augmented mass matrix: the change of the fluid's rigid-body inertia from rest (the case's
  // ship mass holds the fluid at rest), the fluid inertia a_tt and its coupling with the ship.
  auto M = out.M;
  M.block<3, 3>(0, 3) -= skew(ds);
  M.block<3, 3>(3, 0) += skew(ds);
  M.block<3, 3>(3, 3) += dj;
  M(d, d) += m_lin.att;
  M.block<3, 1>(0, d) += dist.bv;
  M.block<1, 3>(d, 0) += dist.bv.transpose();
  M.block<3, 1>(3, d) += dist.bw;
  M.block<1, 3>(d, 3) += dist.bw.transpose();

  // Reaction on the ship, -integral dm (a - g_B) less the inertia terms above: centripetal,
  // Coriolis and relative-flow terms, and the weight shift of the fluid.
  const double td2 = tauDot * tauDot;
  out.f.head<3>() += -w.cross(w.cross(ds)) - 2.0 * tauDot * w.cross(dist.bv) - m_bvPrime * td2;
  out.f.segment<3>(3) += -ds.cross(w.cross(v)) - w.cross(dj * w) -
                         2.0 * tauDot * (dist.gm.trace() * w - dist.gm * w) - m_bwPrime * td2 +
                         ds.cross(gB);

  // Fluid equation (Kane): gravity and the ship's velocity terms along the U, losses, pump.
  double ft = dist.bv.dot(gB) - dist.bv.dot(w.cross(v)) -
              (w.dot(dist.gm * w) - w.squaredNorm() * dist.gm.trace());
  const double ar = m_geom.reservoirWidth * m_geom.tankLength;
  const double lever = ar * m_geom.centreDistance / 2.0;
  ft -= m_linearDamping * tauDot + lever * pressureLoss(tauDot);
  if (m_pump.active) {
    const double p = ctx.z[0];
    ft += lever * p;
    out.zDot[0] = (pumpCommand(ctx.ship) - p) / m_pump.time;
  }
  out.f[d] += ft;
}

double UTubeTank::energy(const system::StageContext& ctx) const {
  // Potential of the fluid's weight relative to rest, -(S1 - S1_0).g_B.
  const Vec3 gB = ctx.ship.R_EB.transpose() * Vec3(0.0, 0.0, -m_g);
  return -(distribution(ctx.xi[0]).s1 - m_rest.s1).dot(gB);
}

std::vector<std::string> UTubeTank::outputNames() const {
  std::vector<std::string> n{m_label + "_tau_deg", m_label + "_tau_rate_deg_s",
                             m_label + "_level_difference_m"};
  if (m_pump.active)
    n.push_back(m_label + "_pump_pa");
  return n;
}

void UTubeTank::outputs(const system::StageContext& ctx, std::vector<double>& values) const {
  values.push_back(rad2deg(ctx.xi[0]));
  values.push_back(rad2deg(ctx.xiDot[0]));
  values.push_back(m_geom.centreDistance * ctx.xi[0]);
  if (m_pump.active)
    values.push_back(ctx.z[0]);
}

// The case entry, its keys, parser, builder, drawing and placement (case/components.h).

namespace {

std::unique_ptr<DeviceEntry> parseTank(const casefile::YamlReader& r, std::size_t index,
                                       ControlSpec& control) {
  r.allowKeys(uTubeTankType().keyNames());
  auto t = std::make_unique<UTubeTankEntry>();
  t->name = r.textOr("name", "tank" + std::to_string(index));
  t->key = r.path();
  t->line = r.line();
  UTubeGeometry& g = t->geometry;
  g.density = 0.0;
  if (r.has("position"))
    g.position = r["position"].vec3(Quantity::kLength);
  g.centreDistance = r["centre_distance"].positive(Quantity::kLength);
  g.reservoirWidth = r["reservoir_width"].positive(Quantity::kLength);
  g.fillHeight = r["fill_height"].positive(Quantity::kLength);
  if (r.has("density"))
    g.density = r["density"].positive(Quantity::kDensity);
  if (r.has("mass_fraction")) {
    // Sized from the mass and the period: duct height and tank length follow.
    if (!r.has("natural_period"))
      throw r.error("sizing needs both 'mass_fraction' and 'natural_period'");
    if (r.has("duct_height") || r.has("tank_length"))
      throw r.error("give 'duct_height' and 'tank_length', or the sizing keys, not both");
    t->massFraction = r["mass_fraction"].nonNegative(Quantity::kDimensionless);
    if (*t->massFraction >= 0.2)
      throw r["mass_fraction"].error("a tank of 20 % of the displacement or more is not sensible");
    t->naturalPeriod = r["natural_period"].positive(Quantity::kTime);
  } else if (r.has("natural_period")) {
    // Tuned by its duct: the tank length given, the duct height from the period (the tank's
    // coupling Q = rho w_r x_t W^2 / 2 stays as it is while the period changes).
    if (r.has("duct_height"))
      throw r.error("give 'natural_period' or 'duct_height', not both");
    g.tankLength = r["tank_length"].positive(Quantity::kLength);
    t->naturalPeriod = r["natural_period"].positive(Quantity::kTime);
  } else {
    g.ductHeight = r["duct_height"].positive(Quantity::kLength);
    g.tankLength = r["tank_length"].positive(Quantity::kLength);
  }
  UTubeLosses& l = t->losses;
  l.dampingRatio = r.quantityOr("damping_ratio", Quantity::kDimensionless, 0.0);
  if (l.dampingRatio < 0.0)
    throw r["damping_ratio"].error("must not be negative");
  if (r.has("wall_friction"))
    l.wallFriction = r["wall_friction"].boolean();
  if (r.has("viscosity"))
    l.viscosity = r["viscosity"].positive(Quantity::kDimensionless);
  if (r.has("elbow_loss"))
    l.elbowLoss = r["elbow_loss"].nonNegative(Quantity::kDimensionless);
  if (r.has("valve_loss"))
    l.valveLoss = r["valve_loss"].nonNegative(Quantity::kDimensionless);
  t->initialAngle = r.quantityOr("initial_angle", Quantity::kAngle, 0.0);
  if (std::abs(t->initialAngle) * g.centreDistance / 2.0 >= g.fillHeight)
    throw r["initial_angle"].error("empties a reservoir");
  if (r.has("pump")) {
    const casefile::YamlReader p = r["pump"];
    p.requireMap();
    p.allowKeys({"angle_gain", "rate_gain", "time", "max_pressure"});
    t->pump.active = true;
    // The gains: pressure command = angle_gain phi + rate_gain p, a feedback law.
    if (p.has("angle_gain") || p.has("rate_gain")) {
      ControllerSpec law = casefile::shorthandLaw(p, t->name + "_pump", "feedback");
      auto feedback = std::make_shared<FeedbackSettings>();
      feedback->gains = {{"roll", p.quantityOr("angle_gain", Quantity::kDimensionless, 0.0)},
                         {"roll_rate", p.quantityOr("rate_gain", Quantity::kDimensionless, 0.0)}};
      law.settings = feedback;
      law.outputs = {t->name + ".pressure"};
      control.controllers.push_back(law);
    }
    if (p.has("time"))
      t->pump.time = p["time"].positive(Quantity::kTime);
    if (p.has("max_pressure"))
      t->pump.maxPressure = p["max_pressure"].nonNegative(Quantity::kDimensionless);
  }
  return t;
}

PlacedEntry placeTank(const PlaceContext& c) {
  // Inside the hull on the centre plane, a fifth of the draft above the keel; sized from the
  // S175's (W 16 m, w_r 3 m, h_r 2 m, tuned to 20 s) by the beam and the draft, the period
  // Froude scaled with the beam.
  const bool known = c.length > 0.0 && c.beam > 0.0 && c.draft > 0.0;
  const double b = known ? c.beam / 25.4 : 1.0, t = known ? c.draft / 9.5 : 1.0;
  PlacedEntry e;
  e.position = Vec3(c.picked.x(), 0.0, known ? c.keelZ + 0.2 * c.draft : c.picked.z());
  e.yaml =
      "{type: u-tube-tank, name: tank" + std::to_string(c.index) +
      ", position: " + placedPoint(e.position) + ", centre_distance: " + placedMetres(16.0 * b) +
      ", reservoir_width: " + placedMetres(3.0 * b) + ", fill_height: " + placedMetres(2.0 * t) +
      ", mass_fraction: 0.5 %, natural_period: " + placedSeconds(20.0 * std::sqrt(b)) +
      ", damping_ratio: 0.25}";
  return e;
}

}  // namespace

std::vector<std::string> UTubeTankEntry::sensors() const {
  return {name + ".angle", name + ".angle_rate"};
}

std::vector<std::string> UTubeTankEntry::commands() const {
  if (!pump.active)
    return {};
  return {name + ".pressure"};
}

void UTubeTankEntry::build(const Case& c, system::Model& m) const {
  // The case's ship mass is the loaded ship with its devices at rest: the displacement that
  // the mass fraction refers to.
  const double displacement = m.body.mass;
  UTubeGeometry g = geometry;
  if (!(g.density > 0.0))
    g.density = m.rho;
  if (massFraction) {
    // A zero fraction leaves the tank out (the "no tank" point of a sweep).
    if (*massFraction <= 0.0)
      return;
    try {
      g = sizeTank(g, *massFraction * displacement, *naturalPeriod, m.g);
    } catch (const InputError& e) {
      throw InputError(e.what(), c.path, line, key);
    }
  } else if (naturalPeriod) {
    try {
      g.ductHeight = tunedDuctHeight(g, *naturalPeriod, m.g);
    } catch (const InputError& e) {
      throw InputError(e.detail(), c.path, line, key + ".natural_period");
    }
  }
  if (g.fluidMass() >= displacement)
    throw InputError("the tank fluid outweighs the ship", c.path, line, key);
  m.add(std::make_unique<UTubeTank>(name, g, losses, pump, m.g, initialAngle));
}

void UTubeTank::draw(const system::DrawContext& ctx, scene::Scene& scene) const {
  if (ctx.devices)
    scene::addMarker(scene, "tanks", {0.10, 0.45, 0.95}, 12.0,
                     ctx.R_EB * m_geom.position + ctx.p_EB);
}

const DeviceType& uTubeTankType() {
  static const DeviceType type = [] {
    DeviceType t;
    t.type = "u-tube-tank";
    t.menu = SEAWAY_TRANSLATABLE("Components", "U-tube &tank");
    t.summary =
        "`type: u-tube-tank` (Lloyd 1989 ch. 13; Holden, Perez & Fossen 2011; "
        "`seaway/devices/utube_tank.h`): reservoirs at y = +-W/2 joined by a cross duct along "
        "y; fluid angle tau (port level h_r + W tau / 2). Columns `<name>_tau_deg`, "
        "`<name>_tau_rate_deg_s`, `<name>_level_difference_m`, and `<name>_pump_pa` when "
        "active; signals `<name>.angle`, `<name>.angle_rate`, and the command `<name>.pressure` "
        "(Pa) of an active tank.";
    const auto L = Quantity::kLength;
    const auto N = Quantity::kDimensionless;
    t.keys = {
        {"name", std::nullopt, "prefix of the time-series columns and signals", "`tank<index>`"},
        {"position", L, "duct centreline midway between the reservoirs, body frame", "[0, 0, 0]"},
        {"centre_distance", L, "W, between the reservoir centrelines", "required"},
        {"reservoir_width", L, "w_r, athwartships", "required"},
        {"fill_height", L, "h_r, fluid height above the duct centreline at rest", "required"},
        {"duct_height", L, "h_d", "required unless sized or tuned"},
        {"tank_length", L, "x_t, along the ship", "required unless sized"},
        {"mass_fraction", N,
         "sizing: fluid mass as a fraction of the ship mass (with `natural_period`, gives h_d "
         "from w_t^2 = 2g/(2h_r + W w_r/h_d) and x_t from the mass); `0 %` leaves the tank out",
         "-"},
        {"natural_period", Quantity::kTime,
         "sizing: the tank's undamped period; with `tank_length` and no `mass_fraction`, the "
         "duct height that tunes the tank to it (the coupling Q = rho w_r x_t W^2 / 2 stays "
         "fixed: the classic duct-tuned tank)",
         "-"},
        {"density", Quantity::kDensity, "fluid density", "the case's water"},
        {"damping_ratio", N, "extra linear damping, fraction of critical sqrt(a_tt c_tt)", "0"},
        {"wall_friction", std::nullopt,
         "Darcy wall shear in duct and reservoirs (laminar 64/Re, Haaland smooth)", "true"},
        {"viscosity", N, "kinematic viscosity, m2/s", "1.19e-6"},
        {"elbow_loss", N, "loss coefficient K of each of the two elbows at the duct velocity",
         "0.3"},
        {"valve_loss", N, "loss coefficient K of a valve in the duct", "0"},
        {"initial_angle", Quantity::kAngle, "tau at time 0", "0 deg"},
        {"pump", std::nullopt,
         "active tank: `{time: s, max_pressure: Pa}`, a pump that follows the command "
         "`<name>.pressure` (positive pushes fluid to port) with a first-order lag, within the "
         "limit; `angle_gain: Pa/rad, rate_gain: Pa s/rad` add the law pressure = angle_gain "
         "phi + rate_gain p (see `control`)",
         "passive"}};
    t.parse = parseTank;
    t.place = placeTank;
    return t;
  }();
  return type;
}

}  // namespace seaway::devices
