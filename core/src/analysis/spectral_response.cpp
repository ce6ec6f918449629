#include "seaway/analysis/spectral_response.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "seaway/analysis/case_raos.h"
#include "seaway/analysis/crew_criteria.h"
#include "seaway/build/build.h"
#include "seaway/error.h"
#include "seaway/frames.h"
#include "seaway/waves/spectrum.h"

namespace seaway::analysis {

namespace {

// What the frequency domain can take: an irregular long-crested sea and the coefficients.
void checkSpectralCase(const Case& c) {
  if (c.waves.type != waves::WaveType::kIrregular)
    throw InputError("frequency-domain statistics need an irregular sea (waves.type: irregular)",
                     c.path, 0, "waves.type");
  if (c.waves.spreading != waves::SpreadingType::kNone)
    throw InputError("frequency-domain statistics take long-crested seas (no spreading) so far",
                     c.path, 0, "waves.spreading");
  if (c.hydro.radiation.source == RadiationSource::kNone)
    throw InputError(
        "frequency-domain statistics need frequency-domain coefficients: set "
        "hydrodynamics.radiation",
        c.path, 0, "hydrodynamics.radiation");
}

}  // namespace

SpectralResponse spectralResponse(const Case& c, int frequencies,
                                  const std::vector<ShipPoint>& shipPoints) {
  checkSpectralCase(c);
  return spectralResponse(c, build::buildModel(c), frequencies, shipPoints);
}

SpectralResponse spectralResponse(const Case& c, const build::BuiltModel& built, int frequencies,
                                  const std::vector<ShipPoint>& shipPoints) {
  checkSpectralCase(c);
  if (frequencies < 100)
    throw InputError("at least 100 frequencies are needed");
  const auto spectrum =
      waves::makeSpectrum(c.waves.spectrum, c.waves.hs, c.waves.tp, c.waves.gamma);
  const auto& db = *built.coefficients;
  auto [lo, hi] = waves::spectrumRange(*spectrum, 1e-4);
  SpectralResponse out;
  out.source = built.coefficientsSource;
  out.waveM0Total = waves::spectralMoment(*spectrum, 0);
  // The encounter frequency must lie in the database's band (motionRaos leaves the others out):
  // at zero speed the same band; at speed the grid is kept and the points outside are dropped.
  if (c.ship.speed == 0.0) {
    lo = std::max(lo, db.omegas.front());
    hi = std::min(hi, db.omegas.back());
  }
  if (!(hi > lo))
    throw InputError("the sea's spectrum lies outside the coefficients' frequencies", c.path, 0,
                     "hydrodynamics.radiation");
  hydro::RaoSpec spec = caseRaoSpec(c, built);
  const double dw = (hi - lo) / (frequencies - 1);
  for (int i = 0; i < frequencies; ++i)
    spec.frequencies.push_back(lo + dw * i);
  const std::vector<double> heading{c.waves.heading};
  // The trapezoidal weight of a grid frequency: dw, half at the grid's two ends. At speed,
  // frequencies whose encounter frequency falls outside the coefficients' band are left out of
  // motionRaos' points; they then contribute nothing (and the wave variance integrated says
  // how much is missing), rather than stretching a neighbour's weight over the gap.
  auto trapezoid = [&](double omega) {
    const auto i = std::lround((omega - lo) / dw);
    return (i == 0 || i == frequencies - 1) ? 0.5 * dw : dw;
  };
  // The roll damping at one amplitude for the whole spectrum: sqrt 2 sigma of roll; the
  // devices' losses by statistical linearisation at the standard deviation of each device rate
  // (from rest at the start).
  double amplitude = deg2rad(1.0);
  const auto baseRollDamping = spec.rollDamping;
  const auto baseDeviceDamping = spec.deviceDampingGaussian;
  const int nd = spec.deviceDofs;
  Eigen::VectorXd rates = Eigen::VectorXd::Zero(nd);
  std::vector<hydro::RaoPoint> points;
  // The responses of the last solve: when a solve at a new amplitude gives the same ones, the
  // damping does not depend on it (a linear damping, linear devices) and there is nothing to
  // iterate (the amplitude's own relaxation would take some 20 solves to settle).
  double previousNext = -1.0;
  Eigen::VectorXd previousRates = Eigen::VectorXd::Constant(nd, -1.0);
  for (out.iterations = 1; out.iterations <= 100; ++out.iterations) {
    spec.rollDamping = [&](double w, double) { return baseRollDamping(w, amplitude); };
    if (baseDeviceDamping) {
      const Eigen::MatrixXd d = baseDeviceDamping(rates);
      spec.deviceDampingAt = [d](const Eigen::VectorXd&) { return d; };
    }
    points = hydro::motionRaos(db, spec, heading);
    double m0 = 0.0;
    Eigen::VectorXd rateM0 = Eigen::VectorXd::Zero(nd);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const double weight = trapezoid(points[k].omega) * spectrum->density(points[k].omega);
      m0 += weight * std::norm(points[k].motion[kRoll]);
      for (int j = 0; j < nd; ++j)
        rateM0[j] += weight * std::norm(points[k].omegaE * points[k].devices[j]);
    }
    const double next = std::max(std::sqrt(2.0 * m0), 1e-9);
    double change = std::abs(next - amplitude) / amplitude;
    double responseChange = std::abs(next - previousNext) / next;
    previousNext = next;
    amplitude = std::sqrt(amplitude * next);
    if (baseDeviceDamping) {
      for (int j = 0; j < nd; ++j) {
        const double nextRate = std::sqrt(rateM0[j]);
        responseChange = std::max(
            responseChange, std::abs(nextRate - previousRates[j]) / std::max(nextRate, 1e-300));
        previousRates[j] = nextRate;
        if (rates[j] > 0.0) {
          change = std::max(change, std::abs(nextRate - rates[j]) / rates[j]);
          rates[j] = std::sqrt(rates[j] * nextRate);
        } else {
          change = std::max(change, nextRate > 0.0 ? 1.0 : 0.0);
          rates[j] = nextRate;
        }
      }
    }
    if (change < 1e-6 || responseChange < 1e-9)
      break;
  }
  out.rollAmplitude = amplitude;
  out.omegaLow = lo;
  out.omegaHigh = hi;
  out.frequencies = static_cast<int>(points.size());
  const char* names[6] = {"surge_m", "sway_m", "heave_m", "roll_deg", "pitch_deg", "yaw_deg"};
  const std::size_t deviceBase = 7 + 3 * shipPoints.size();
  out.channels.resize(deviceBase + static_cast<std::size_t>(nd));
  for (int j = 0; j < nd; ++j)
    out.channels[deviceBase + static_cast<std::size_t>(j)].name =
        spec.deviceColumns[static_cast<std::size_t>(j)];
  for (int d = 0; d < 6; ++d)
    out.channels[d].name = names[d];
  out.channels[6].name = "vertical_acceleration_m_s2";
  for (std::size_t q = 0; q < shipPoints.size(); ++q) {
    out.channels[7 + 3 * q].name = shipPoints[q].name + "_vertical_m";
    out.channels[8 + 3 * q].name = shipPoints[q].name + "_vertical_acceleration_m_s2";
    out.channels[9 + 3 * q].name = shipPoints[q].name + "_lateral_acceleration_m_s2";
  }
  const double g = c.waves.gravity;
  // Trapezoidal sums over the wave frequency (the spectrum is a density in it); m2 with the
  // encounter frequency, the response's own.
  for (std::size_t k = 0; k < points.size(); ++k) {
    const hydro::RaoPoint& p = points[k];
    const double weight = trapezoid(p.omega) * spectrum->density(p.omega);
    out.waveM0 += weight;
    const double we2 = p.omegaE * p.omegaE;
    const double wf = motionSicknessWeighting(p.omegaE / (2.0 * kPi));
    const double wf2 = wf * wf;
    for (int d = 0; d < 6; ++d) {
      const double scale = d >= 3 ? rad2deg(1.0) : 1.0;
      const double h2 = std::norm(p.motion[d]) * scale * scale;
      out.channels[d].m0 += weight * h2;
      out.channels[d].m0Wf += weight * h2 * wf2;
      out.channels[d].m2 += weight * h2 * we2;
    }
    const double a2 = std::norm(p.motion[kHeave]) * we2 * we2;
    out.channels[6].m0 += weight * a2;
    out.channels[6].m0Wf += weight * a2 * wf2;
    out.channels[6].m2 += weight * a2 * we2;
    // A point's small displacement: the translation plus theta x r (theta = roll, pitch, yaw).
    for (std::size_t q = 0; q < shipPoints.size(); ++q) {
      const Vec3& r = shipPoints[q].r;
      const std::complex<double> roll = p.motion[kRoll], pitch = p.motion[kPitch],
                                 yaw = p.motion[kYaw];
      const std::complex<double> vertical = p.motion[kHeave] + roll * r.y() - pitch * r.x();
      const std::complex<double> lateral = p.motion[kSway] + yaw * r.x() - roll * r.z();
      // Along body y, the force per unit mass: -omega_e^2 y_P - g_B,y with g_B,y = -g phi.
      const std::complex<double> lateralForce = -we2 * lateral + g * roll;
      const double v2 = std::norm(vertical);
      const double l2 = std::norm(lateralForce);
      out.channels[7 + 3 * q].m0 += weight * v2;
      out.channels[7 + 3 * q].m0Wf += weight * v2 * wf2;
      out.channels[7 + 3 * q].m2 += weight * v2 * we2;
      out.channels[8 + 3 * q].m0 += weight * v2 * we2 * we2;
      out.channels[8 + 3 * q].m0Wf += weight * v2 * we2 * we2 * wf2;
      out.channels[8 + 3 * q].m2 += weight * v2 * we2 * we2 * we2;
      out.channels[9 + 3 * q].m0 += weight * l2;
      out.channels[9 + 3 * q].m0Wf += weight * l2 * wf2;
      out.channels[9 + 3 * q].m2 += weight * l2 * we2;
    }
    for (int j = 0; j < nd; ++j) {
      const double scale = spec.deviceScales[static_cast<std::size_t>(j)];
      const double h2 = std::norm(p.devices[j]) * scale * scale;
      SpectralChannel& ch = out.channels[deviceBase + static_cast<std::size_t>(j)];
      ch.m0 += weight * h2;
      ch.m0Wf += weight * h2 * wf2;
      ch.m2 += weight * h2 * we2;
    }
  }
  for (SpectralChannel& ch : out.channels) {
    ch.rms = std::sqrt(ch.m0);
    ch.tz = ch.m2 > 0.0 ? 2.0 * kPi * std::sqrt(ch.m0 / ch.m2) : 0.0;
  }
  return out;
}

}  // namespace seaway::analysis
