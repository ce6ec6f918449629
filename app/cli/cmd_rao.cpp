// seaway rao: motion response amplitude operators of a case's ship from its frequency-domain
// coefficients (hydrodynamics.radiation: bem or wamit), mass, restoring and extra damping.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "command.h"
#include "seaway/atomic_file.h"
#include "seaway/case/case.h"
#include "seaway/dynamics/build.h"
#include "seaway/error.h"
#include "seaway/hydro/rao.h"
#include "seaway/units.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway rao CASE.yaml [--headings deg,...] [--wave-amplitude A] [--out FILE.csv]\n"
    "                  [--set key=value ...]\n"
    "\n"
    "Motion RAOs of the case's ship at the frequencies of its coefficient database (the\n"
    "case needs hydrodynamics.radiation: bem, or {wamit: PREFIX}): for each heading (relative\n"
    "to the ship, 180 = head seas; default the case's wave heading, else 180) and frequency,\n"
    "[-w_e^2 (M + A) + i w_e (B + B_extra) + C] xi = X, with the case's mass matrix, the\n"
    "linearised restoring at equilibrium, B_extra the case's constant damping and its viscous\n"
    "roll damping (linear, quadratic, cubic, Ikeda's estimate) linearised at the response's\n"
    "roll amplitude, iterated per frequency for waves of amplitude A (--wave-amplitude, m or\n"
    "with a unit; default the case's regular wave amplitude, else 1 m), the speed terms of\n"
    "Salvesen, Tuck & Faltinsen at forward speed (radiation and diffraction; a run's\n"
    "radiation memory and scattering carry the same), and the case's simulation.dofs (locked\n"
    "ones stay zero).\n"
    "Writes CSV (stdout unless --out): omega_rad_s, omega_e_rad_s, heading_deg, then for\n"
    "surge sway heave (m/m) and roll pitch yaw (deg/m) the amplitude and the phase (deg,\n"
    "motion e^{i w_e t} against the wave crest at the body origin), and the equivalent linear\n"
    "viscous roll damping used (roll_damping_nms, N m s).\n"
    "Exit status: 0 success, 2 bad input.\n";

int runRao(Args& args) {
  const std::string path = args.positional(0, "case file");
  const auto headingText = args.value("headings");
  const auto outPath = args.value("out");
  const std::optional<double> waveAmplitude =
      args.number("wave-amplitude", static_cast<int>(Quantity::kLength));
  const std::vector<std::string> sets = args.values("set");
  args.finish();
  if (outPath)
    refuseOverwritingInput(*outPath, {path}, "--out");
  const Case c = loadCase(path, sets);
  if (c.hydro.radiation.source == RadiationSource::kNone)
    throw InputError("RAOs need frequency-domain coefficients: set hydrodynamics.radiation", c.path,
                     0, "hydrodynamics.radiation");
  std::vector<double> headings;
  if (headingText)
    for (double h : parseNumberList(*headingText, "--headings"))
      headings.push_back(deg2rad(h));
  else
    headings = {c.waves.type != waves::WaveType::kCalm ? c.waves.heading : kPi};

  const dynamics::BuiltModel built = dynamics::buildModel(c);
  const dynamics::Model& m = *built.model;
  hydro::RaoSpec spec;
  spec.mass = m.body.massMatrix() + c.hydro.addedMass;
  spec.restoring = built.restoring;
  spec.extraDamping = c.hydro.damping;
  spec.waveAmplitude =
      waveAmplitude.value_or(c.waves.type == waves::WaveType::kRegular ? c.waves.amplitude : 1.0);
  if (!(spec.waveAmplitude > 0.0) || !std::isfinite(spec.waveAmplitude))
    throw InputError("the wave amplitude must be positive", "", 0, "--wave-amplitude");
  spec.rollDamping = [&built](double w, double amplitude) {
    return dynamics::equivalentRollDamping(built, w, amplitude);
  };
  spec.speed = m.speed;
  spec.depth = c.waves.depth;
  spec.freeDofs = c.simulation.freeDofs;
  const auto raos = hydro::motionRaos(*built.coefficients, spec, headings);

  std::string text =
      "omega_rad_s,omega_e_rad_s,heading_deg,surge_m_per_m,surge_phase_deg,sway_m_per_m,"
      "sway_phase_deg,heave_m_per_m,heave_phase_deg,roll_deg_per_m,roll_phase_deg,"
      "pitch_deg_per_m,pitch_phase_deg,yaw_deg_per_m,yaw_phase_deg,roll_damping_nms\n";
  char buf[128];
  int unconverged = 0;
  for (const hydro::RaoPoint& p : raos) {
    std::snprintf(buf, sizeof buf, "%.8g,%.8g,%.6g", p.omega, p.omegaE, rad2deg(p.heading));
    text += buf;
    for (int d = 0; d < 6; ++d) {
      const double scale = d >= 3 ? rad2deg(1.0) : 1.0;
      std::snprintf(buf, sizeof buf, ",%.8g,%.6g", scale * std::abs(p.motion[d]),
                    rad2deg(std::arg(p.motion[d])));
      text += buf;
    }
    std::snprintf(buf, sizeof buf, ",%.8g\n", p.rollDamping);
    text += buf;
    if (!p.converged)
      unconverged++;
  }
  std::cerr << "seaway rao: " << built.coefficientsSource << "; roll damping linearised at wave "
            << "amplitude " << spec.waveAmplitude << " m\n";
  if (unconverged > 0)
    std::cerr << "seaway rao: warning: the equivalent linearisation did not converge at "
              << unconverged << " points\n";
  if (!outPath) {
    std::cout << text;
    return 0;
  }
  AtomicFile out(*outPath);
  out.stream() << text;
  out.commit();
  return 0;
}

}  // namespace

SEAWAY_COMMAND(Command{"rao", "motion RAOs of a case's ship from its panel-method coefficients",
                       kHelp, runRao});

}  // namespace seaway::cli
