#include "seaway/forces/propulsion.h"

#include <algorithm>
#include <cmath>

#include "seaway/error.h"

namespace seaway::forces {

double ittc57Friction(double reynolds) {
  // ITTC 1957 model-ship correlation line.
  const double l = std::log10(std::max(reynolds, 1e3)) - 2.0;
  return 0.075 / (l * l);
}

Resistance::Resistance(const ResistanceSpec& spec, double rho, double wettedArea, double length)
    : m_spec(spec),
      m_rho(rho),
      m_area(spec.wettedArea.value_or(wettedArea)),
      m_length(spec.length.value_or(length)) {
  if (spec.kind == ResistanceKind::kIttc57 && (!(m_area > 0.0) || !(m_length > 0.0)))
    throw InputError("the ITTC-57 resistance needs a positive wetted area and length");
  if (spec.kind == ResistanceKind::kTable) {
    if (spec.speeds.size() < 2 || spec.speeds.size() != spec.forces.size())
      throw InputError("a resistance table needs at least two speeds and as many forces");
    for (std::size_t i = 1; i < spec.speeds.size(); ++i) {
      if (!(spec.speeds[i] > spec.speeds[i - 1]))
        throw InputError("the speeds of a resistance table must be ascending");
    }
  }
}

double Resistance::at(double u) const {
  const double a = std::abs(u);
  double r = 0.0;
  if (m_spec.kind == ResistanceKind::kIttc57) {
    // R = 1/2 rho S u^2 ((1 + k) C_F + C_R).
    const double cf = ittc57Friction(a * m_length / m_spec.viscosity);
    r = 0.5 * m_rho * m_area * a * a *
        ((1.0 + m_spec.formFactor) * cf + m_spec.residualCoefficient);
  } else if (m_spec.kind == ResistanceKind::kTable) {
    // Linear interpolation; below the first speed R scales with u^2 to zero.
    const auto& s = m_spec.speeds;
    const auto& f = m_spec.forces;
    if (a <= s.front()) {
      r = s.front() > 0.0 ? f.front() * (a / s.front()) * (a / s.front()) : f.front();
    } else if (a >= s.back()) {
      r = f.back() * (a / s.back()) * (a / s.back());
    } else {
      const auto it = std::upper_bound(s.begin(), s.end(), a);
      const std::size_t i = static_cast<std::size_t>(it - s.begin());
      const double w = (a - s[i - 1]) / (s[i] - s[i - 1]);
      r = f[i - 1] + w * (f[i] - f[i - 1]);
    }
  }
  return std::copysign(r, u);
}

PropulsionForce::PropulsionForce(const ResistanceSpec& resistance, const ThrustSpec& thrust,
                                 double rho, double wettedArea, double length, double speed)
    : m_resistance(resistance, rho, wettedArea, length), m_thrust(thrust), m_rho(rho) {
  if (!(thrust.thrustDeduction < 1.0) || !(thrust.wake < 1.0))
    throw InputError("thrust deduction and wake fractions must be below 1");
  const double needed = m_resistance.at(speed) / (1.0 - thrust.thrustDeduction);
  if (thrust.kind == ThrustKind::kConstant) {
    m_constant = thrust.thrust.value_or(needed);
  } else if (thrust.kind == ThrustKind::kOpenWater) {
    if (!(thrust.diameter > 0.0))
      throw InputError("an open-water propeller needs a positive diameter");
    if (thrust.rate) {
      m_n = *thrust.rate / (2.0 * kPi);
    } else {
      // Revolutions that give the needed thrust at the case speed (bisection; T grows with n).
      double lo = 1e-3, hi = 100.0;
      if (openWater(speed, hi) < needed)
        throw InputError("the open-water propeller cannot balance the resistance at this speed");
      for (int it = 0; it < 200; ++it) {
        const double mid = 0.5 * (lo + hi);
        (openWater(speed, mid) < needed ? lo : hi) = mid;
      }
      m_n = 0.5 * (lo + hi);
    }
  }
}

double PropulsionForce::openWater(double u, double n) const {
  // T = rho n^2 D^4 K_T(J), J = u (1 - w) / (n D), K_T never negative.
  const double d = m_thrust.diameter;
  const double j = u * (1.0 - m_thrust.wake) / (n * d);
  const auto& k = m_thrust.ktCoefficients;
  double kt = 0.0, jp = 1.0;
  for (double c : k) {
    kt += c * jp;
    jp *= j;
  }
  return m_rho * n * n * d * d * d * d * std::max(kt, 0.0);
}

double PropulsionForce::thrust(double u) const {
  if (m_thrust.kind == ThrustKind::kConstant)
    return m_constant;
  if (m_thrust.kind == ThrustKind::kOpenWater)
    return openWater(u, m_n);
  return 0.0;
}

void PropulsionForce::evaluate(const system::StageContext& ctx, system::StageOutput& out) const {
  const double u = ctx.ship.nu[kSurge];
  out.f[kSurge] += (1.0 - m_thrust.thrustDeduction) * thrust(u) - m_resistance.at(u);
}

std::vector<std::string> PropulsionForce::outputNames() const {
  return {"resistance_kN", "thrust_kN"};
}

void PropulsionForce::outputs(const system::StageContext& ctx, std::vector<double>& values) const {
  const double u = ctx.ship.nu[kSurge];
  values.push_back(m_resistance.at(u) / 1e3);
  values.push_back(thrust(u) / 1e3);
}

}  // namespace seaway::forces
