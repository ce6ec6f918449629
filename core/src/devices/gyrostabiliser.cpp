#include "seaway/devices/gyrostabiliser.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "seaway/error.h"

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

double Gyrostabiliser::gimbalTorque(const dynamics::StageContext& ctx) const {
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

void Gyrostabiliser::evaluate(const dynamics::StageContext& ctx, dynamics::StageOutput& out) {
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

double Gyrostabiliser::energy(const dynamics::StageContext& ctx) const {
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

void Gyrostabiliser::publish(const dynamics::StageContext& ctx) const {
  if (!ctx.ship.bus || m_angleSignal < 0)
    return;
  ctx.ship.bus->set(m_angleSignal, ctx.xi[0]);
  ctx.ship.bus->set(m_rateSignal, ctx.xiDot[0]);
}

std::vector<std::string> Gyrostabiliser::outputNames() const {
  return {m_label + "_precession_deg", m_label + "_precession_rate_deg_s",
          m_label + "_roll_moment_kNm"};
}

void Gyrostabiliser::outputs(const dynamics::StageContext& ctx, std::vector<double>& values) const {
  values.push_back(rad2deg(ctx.xi[0]));
  values.push_back(rad2deg(ctx.xiDot[0]));
  values.push_back(gyroMoment(ctx.xi[0], ctx.xiDot[0], ctx.ship.nu.tail<3>()).x() / 1e3);
}

}  // namespace seaway::devices
