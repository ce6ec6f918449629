#include "seaway/analysis/case_raos.h"

#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>

#include "seaway/build/build.h"
#include "seaway/build/linear_devices.h"
#include "seaway/build/roll_damping_section.h"
#include "seaway/error.h"
#include "seaway/frames.h"

namespace seaway::analysis {

hydro::RaoSpec caseRaoSpec(const Case& c, const build::BuiltModel& built) {
  const system::Model& m = *built.model;
  hydro::RaoSpec spec;
  spec.mass = m.body.massMatrix() + c.hydro.addedMass;
  spec.restoring = built.restoring;
  spec.extraDamping = c.hydro.damping;
  spec.rollDamping = [&built](double w, double amplitude) {
    return build::equivalentRollDamping(built, w, amplitude);
  };
  spec.speed = m.speed;
  spec.depth = c.waves.depth;
  spec.freeDofs = c.simulation.freeDofs;
  // The passive devices linearised about equilibrium; a model the frequency domain cannot take
  // (fins, control laws, green water) is refused here rather than left out.
  auto devices = std::make_shared<const build::LinearDevices>(build::linearDevices(c, built));
  if (devices->dofs > 0) {
    spec.deviceDofs = devices->dofs;
    spec.deviceMass = devices->mass;
    spec.deviceDamping = devices->damping;
    spec.deviceStiffness = devices->stiffness;
    spec.deviceColumns = devices->columns;
    spec.deviceScales = devices->columnScale;
    spec.deviceDampingAt = [devices](const Eigen::VectorXd& rates) {
      return devices->dampingAt(rates);
    };
    spec.deviceDampingGaussian = [devices](const Eigen::VectorXd& sigmas) {
      return devices->dampingGaussian(sigmas);
    };
  }
  return spec;
}

CaseRaos caseRaos(const Case& c, const std::vector<double>& headingsIn,
                  std::optional<double> waveAmplitude) {
  if (c.hydro.radiation.source == RadiationSource::kNone)
    throw InputError("RAOs need frequency-domain coefficients: set hydrodynamics.radiation", c.path,
                     0, "hydrodynamics.radiation");
  std::vector<double> headings = headingsIn;
  if (headings.empty())
    headings = {c.waves.type != waves::WaveType::kCalm ? c.waves.heading : kPi};
  const build::BuiltModel built = build::buildModel(c);
  hydro::RaoSpec spec = caseRaoSpec(c, built);
  spec.waveAmplitude =
      waveAmplitude.value_or(c.waves.type == waves::WaveType::kRegular ? c.waves.amplitude : 1.0);
  if (!(spec.waveAmplitude > 0.0) || !std::isfinite(spec.waveAmplitude))
    throw InputError("the wave amplitude must be positive", "", 0, "--wave-amplitude");
  CaseRaos out;
  out.points = hydro::motionRaos(*built.coefficients, spec, headings);
  out.deviceColumns = spec.deviceColumns;
  out.deviceScales = spec.deviceScales;
  out.source = built.coefficientsSource;
  out.waveAmplitude = spec.waveAmplitude;
  for (const hydro::RaoPoint& p : out.points) {
    if (!p.converged)
      out.unconverged++;
  }
  return out;
}

std::string raoCsv(const CaseRaos& raos) {
  const std::vector<hydro::RaoPoint>& points = raos.points;
  std::string text =
      "omega_rad_s,omega_e_rad_s,heading_deg,surge_m_per_m,surge_phase_deg,sway_m_per_m,"
      "sway_phase_deg,heave_m_per_m,heave_phase_deg,roll_deg_per_m,roll_phase_deg,"
      "pitch_deg_per_m,pitch_phase_deg,yaw_deg_per_m,yaw_phase_deg,roll_damping_nms";
  for (const std::string& col : raos.deviceColumns)
    text += "," + col + "_per_m," + col + "_phase_deg";
  text += "\n";
  char buf[128];
  for (const hydro::RaoPoint& p : points) {
    std::snprintf(buf, sizeof buf, "%.8g,%.8g,%.6g", p.omega, p.omegaE, rad2deg(p.heading));
    text += buf;
    for (int d = 0; d < 6; ++d) {
      const double scale = d >= 3 ? rad2deg(1.0) : 1.0;
      std::snprintf(buf, sizeof buf, ",%.8g,%.6g", scale * std::abs(p.motion[d]),
                    rad2deg(std::arg(p.motion[d])));
      text += buf;
    }
    std::snprintf(buf, sizeof buf, ",%.8g", p.rollDamping);
    text += buf;
    for (std::size_t j = 0; j < raos.deviceColumns.size(); ++j) {
      const auto dj = static_cast<Eigen::Index>(j);
      const std::complex<double> v = dj < p.devices.size() ? p.devices[dj] : 0.0;
      std::snprintf(buf, sizeof buf, ",%.8g,%.6g", raos.deviceScales[j] * std::abs(v),
                    rad2deg(std::arg(v)));
      text += buf;
    }
    text += "\n";
  }
  return text;
}

}  // namespace seaway::analysis
