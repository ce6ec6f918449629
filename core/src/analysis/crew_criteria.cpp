#include "seaway/analysis/crew_criteria.h"

#include <cmath>
#include <complex>

#include "seaway/error.h"

namespace seaway::analysis {

namespace {

constexpr double kPi = 3.14159265358979323846;

// One analog second-order section, H(s) = (b2 s^2 + b1 s + b0) / (a2 s^2 + a1 s + a0), and the
// frequency (rad/s) its digital form is prewarped at.
struct AnalogSection {
  double b2, b1, b0, a2, a1, a0, prewarp;
};

// Wf of ISO 2631-1 as the product of its four sections (ISO 8041's parameters).
std::vector<AnalogSection> wfSections() {
  const double w1 = 2.0 * kPi * 0.08, w2 = 2.0 * kPi * 0.63, w4 = 2.0 * kPi * 0.25,
               w5 = 2.0 * kPi * 0.0625, w6 = 2.0 * kPi * 0.10;
  const double q1 = 1.0 / std::sqrt(2.0), q2 = q1, q4 = 0.86, q5 = 0.80, q6 = 0.80;
  return {
      {1.0, 0.0, 0.0, 1.0, w1 / q1, w1 * w1, w1},                          // high-pass at f1
      {0.0, 0.0, w2 * w2, 1.0, w2 / q2, w2 * w2, w2},                      // low-pass at f2
      {0.0, 0.0, 1.0, 1.0 / (w4 * w4), 1.0 / (w4 * q4), 1.0, w4},          // transition
      {1.0, w5 / q5, w5 * w5, 1.0, w6 / q6, w6 * w6, std::sqrt(w5 * w6)},  // upward step
  };
}

double normalCdf(double x) {
  return 0.5 * std::erfc(-x / std::sqrt(2.0));
}

}  // namespace

double motionSicknessWeighting(double frequencyHz) {
  const std::complex<double> s(0.0, 2.0 * kPi * frequencyHz);
  std::complex<double> h(1.0, 0.0);
  for (const AnalogSection& a : wfSections())
    h *= (a.b2 * s * s + a.b1 * s + a.b0) / (a.a2 * s * s + a.a1 * s + a.a0);
  return std::abs(h);
}

MotionSicknessFilter::MotionSicknessFilter(double dt) {
  if (!(dt > 0.0 && dt < 0.5))
    throw InputError("the Wf weighting needs a sampling interval above 0 and below 0.5 s (got " +
                     std::to_string(dt) + " s)");
  for (const AnalogSection& a : wfSections()) {
    // s = K (1 - 1/z) / (1 + 1/z), K = w / tan(w dt / 2): exact at the section's frequency.
    const double k = a.prewarp / std::tan(0.5 * a.prewarp * dt), k2 = k * k;
    const double n0 = a.b2 * k2 + a.b1 * k + a.b0, n1 = 2.0 * (a.b0 - a.b2 * k2),
                 n2 = a.b2 * k2 - a.b1 * k + a.b0;
    const double d0 = a.a2 * k2 + a.a1 * k + a.a0, d1 = 2.0 * (a.a0 - a.a2 * k2),
                 d2 = a.a2 * k2 - a.a1 * k + a.a0;
    sections_.push_back({n0 / d0, n1 / d0, n2 / d0, d1 / d0, d2 / d0});
  }
}

double MotionSicknessFilter::step(double acceleration) {
  double x = acceleration;
  for (Section& s : sections_) {
    const double y = s.b0 * x + s.b1 * s.x1 + s.b2 * s.x2 - s.a1 * s.y1 - s.a2 * s.y2;
    s.x2 = s.x1;
    s.x1 = x;
    s.y2 = s.y1;
    s.y1 = y;
    x = y;
  }
  return x;
}

double motionSicknessDoseValue(const std::vector<Record>& records) {
  if (records.empty())
    throw InputError("a motion sickness dose needs at least one record");
  double dose = 0.0;
  for (const Record& r : records) {
    MotionSicknessFilter wf(r.dt);
    for (const double a : r.values) {
      if (!std::isfinite(a))
        throw InputError("an acceleration of the record is not finite");
      const double w = wf.step(a);
      dose += w * w * r.dt;
    }
  }
  return std::sqrt(dose);
}

double motionSicknessIncidence(double meanAbsAcceleration, double omega, double g) {
  if (!(omega > 0.0) || !(g > 0.0))
    throw InputError("the motion sickness incidence needs a positive frequency");
  if (!(meanAbsAcceleration > 0.0))
    return 0.0;
  const double l = std::log10(omega);
  const double mu = -0.819 + 2.32 * l * l;
  return 100.0 * normalCdf((std::log10(meanAbsAcceleration / g) - mu) / 0.4);
}

double accelerationForIncidence(double percent, double omega, double g) {
  if (!(percent > 0.0 && percent < 100.0))
    throw InputError("a motion sickness incidence limit is a percentage between 0 and 100");
  if (!(omega > 0.0) || !(g > 0.0))
    throw InputError("the motion sickness incidence needs a positive frequency");
  const double l = std::log10(omega);
  const double mu = -0.819 + 2.32 * l * l;
  return g * std::pow(10.0, mu + 0.4 * normalQuantile(percent / 100.0));
}

double gaussianIncidence(double m0, double m2, double g) {
  if (!(m0 > 0.0) || !(m2 > 0.0))
    return 0.0;
  return motionSicknessIncidence(std::sqrt(2.0 * m0 / kPi), std::sqrt(m2 / m0), g);
}

double tippingRate(double m0, double m2, double kappa, double g) {
  if (!(kappa > 0.0))
    throw InputError("a tipping coefficient must be positive");
  if (!(m0 > 0.0) || !(m2 > 0.0))
    return 0.0;
  const double level = kappa * g;
  return 2.0 * std::sqrt(m2 / m0) / (2.0 * kPi) * std::exp(-level * level / (2.0 * m0));
}

long countTips(const std::vector<Record>& records, double kappa, double g) {
  if (!(kappa > 0.0))
    throw InputError("a tipping coefficient must be positive");
  const double level = kappa * g;
  long tips = 0;
  for (const Record& r : records) {
    for (std::size_t i = 1; i < r.values.size(); ++i) {
      const double a = r.values[i - 1], b = r.values[i];
      if (a <= level && b > level)
        ++tips;
      if (a >= -level && b < -level)
        ++tips;
    }
  }
  return tips;
}

}  // namespace seaway::analysis
