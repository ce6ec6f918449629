#include "seaway/devices/moving_mass.h"

#include <algorithm>
#include <cmath>
#include <utility>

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

void MovingMass::publish(const dynamics::StageContext& ctx) const {
  if (!ctx.ship.bus || m_positionSignal < 0)
    return;
  ctx.ship.bus->set(m_positionSignal, ctx.xi[0]);
  ctx.ship.bus->set(m_velocitySignal, ctx.xiDot[0]);
}

double MovingMass::actuatorCommand(const dynamics::StageContext& ctx) const {
  // The commanded drive force within the limit.
  const double f = ctx.ship.bus ? ctx.ship.bus->value(m_forceCommand) : 0.0;
  return m_p.maxForce > 0.0 ? std::clamp(f, -m_p.maxForce, m_p.maxForce) : f;
}

void MovingMass::evaluate(const dynamics::StageContext& ctx, dynamics::StageOutput& out) {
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

double MovingMass::energy(const dynamics::StageContext& ctx) const {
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

void MovingMass::outputs(const dynamics::StageContext& ctx, std::vector<double>& values) const {
  values.push_back(ctx.xi[0]);
  values.push_back(ctx.xiDot[0]);
  if (m_p.mode == Mode::kActive)
    values.push_back(ctx.z[0]);
}

}  // namespace seaway::devices
