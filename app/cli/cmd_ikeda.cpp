// seaway ikeda: the components of Ikeda's roll damping estimate for a case's ship (simplified
// formula of Kawahara, Maekawa & Ikeda 2011, or Ikeda's original method on the hull's
// sections), at given roll amplitudes, frequency and speed.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "seaway/build/build.h"
#include "seaway/build/roll_damping_section.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway/hydro/rao.h"
#include "seaway/json.h"
#include "seaway/units.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway ikeda CASE.yaml [--method simplified|original] [--amplitudes DEG,...]\n"
    "                    [--omega W] [--speed U] [--json] [--set key=value ...]\n"
    "\n"
    "Ikeda's roll damping estimate for the case's ship at its calm-water equilibrium, by\n"
    "component: friction, wave, eddy making, hull lift and bilge keels (the case's\n"
    "damping.roll.ikeda bilge keels; the estimate is made whether or not the case uses it).\n"
    "  --method       simplified (Kawahara, Maekawa & Ikeda 2011; the default, or the case's)\n"
    "                 or original (Ikeda's component method on 41 sections of the hull)\n"
    "  --amplitudes   roll amplitudes in degrees (default: the case's, else 10)\n"
    "  --omega W      roll frequency (rad/s; default the case's, else the natural roll frequency)\n"
    "  --speed U      forward speed (m/s, or with a unit: 12 kn; default the case's)\n"
    "  --json         machine-readable output\n"
    "With hydrodynamics.radiation the wave component of the original method is the panel\n"
    "method's B44, and a run counts it once (in the radiation model, not again here).\n"
    "Components in N m s/rad; zeta is the total as a fraction of critical damping\n"
    "2 sqrt((I44 + A44) C44) with the case's added inertia. Warnings for particulars outside\n"
    "the regression's range go to stderr (and to summary.json in a run).\n"
    "Exit status: 0 success, 2 bad input.\n";

int runIkeda(Args& args) {
  const std::string path = args.positional(0, "case file");
  const auto method = args.value("method");
  const auto amplitudeText = args.value("amplitudes");
  const std::optional<double> omega =
      args.number("omega", static_cast<int>(Quantity::kAngularRate));
  const std::optional<double> speed = args.number("speed", static_cast<int>(Quantity::kSpeed));
  const bool json = args.flag("json");
  const std::vector<std::string> sets = args.values("set");
  args.finish();
  Case c = loadCase(path, sets);
  build::RollDampingSpec rd = build::rollDampingSpec(c);
  rd.ikeda = true;
  if (method) {
    if (*method != "simplified" && *method != "original")
      throw InputError("must be simplified or original (got '" + *method + "')", "", 0, "--method");
    rd.ikedaOriginal = *method == "original";
  }
  if (speed) {
    if (!(*speed >= 0.0) || !std::isfinite(*speed))
      throw InputError("the speed must be zero or positive", "", 0, "--speed");
    c.ship.speed = *speed;
  }
  if (omega && (!(*omega > 0.0) || !std::isfinite(*omega)))
    throw InputError("the frequency must be positive", "", 0, "--omega");
  std::vector<double> amplitudes;
  if (amplitudeText) {
    for (double a : parseNumberList(*amplitudeText, "--amplitudes")) {
      if (!(a > 0.0) || a >= 90.0)
        throw InputError("roll amplitudes must lie between 0 and 90 deg", "", 0, "--amplitudes");
      amplitudes.push_back(deg2rad(a));
    }
  } else {
    amplitudes.push_back(rd.ikedaRollAmplitude);
  }
  build::setRollDampingSpec(c, rd);
  const build::BuiltModel built = build::buildModel(c);
  const build::CaseRollDamping* damping = build::rollDamping(*built.model);
  if (!damping || !damping->ikeda)
    throw InputError("Ikeda's estimate gave no roll damping for this ship", path, 0,
                     "damping.roll.ikeda");
  const build::IkedaSetup& setup = *damping->ikeda;
  const double w = omega.value_or(setup.input.ship.omega);
  const Mat6 mass = built.model->body.massMatrix() + c.hydro.addedMass;
  double i44 = mass(kRoll, kRoll);
  if (built.coefficients)
    i44 += hydro::interpolateAddedMass(*built.coefficients, w)(kRoll, kRoll);
  const double critical = 2.0 * std::sqrt(i44 * built.restoring(kRoll, kRoll));
  std::vector<forces::IkedaResult> results;
  for (double a : amplitudes)
    results.push_back(build::ikedaEstimate(built, a, w));
  for (const std::string& warning : results.front().warnings)
    std::cerr << "seaway ikeda: warning: " << warning << "\n";
  const char* name = setup.original ? "original" : "simplified";
  std::ostringstream out;
  if (json) {
    out << "{\"case\": " << jsonString(c.name) << ", \"method\": " << jsonString(name)
        << ", \"omega_rad_s\": " << jsonNumber(w) << ", \"speed_m_s\": " << jsonNumber(c.ship.speed)
        << ", \"critical_nms\": " << jsonNumber(critical)
        << ", \"wave_from_radiation\": " << (setup.waveFromRadiation ? "true" : "false")
        << ",\n \"estimates\": [";
    for (std::size_t i = 0; i < results.size(); ++i) {
      const forces::IkedaResult& r = results[i];
      out << (i ? ",\n  " : "\n  ") << "{\"amplitude_deg\": " << jsonNumber(rad2deg(amplitudes[i]))
          << ", \"friction\": " << jsonNumber(r.friction * r.scale)
          << ", \"wave\": " << jsonNumber(r.wave * r.scale)
          << ", \"eddy\": " << jsonNumber(r.eddy * r.scale)
          << ", \"lift\": " << jsonNumber(r.lift * r.scale)
          << ", \"bilge_keel\": " << jsonNumber(r.bilgeKeel * r.scale)
          << ", \"total\": " << jsonNumber(r.b44) << ", \"zeta\": " << jsonNumber(r.b44 / critical)
          << "}";
    }
    out << "],\n \"warnings\": [";
    for (std::size_t i = 0; i < results.front().warnings.size(); ++i)
      out << (i ? ", " : "") << jsonString(results.front().warnings[i]);
    out << "]}\n";
  } else {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "seaway ikeda: %s, Ikeda's %s method, omega %.4g rad/s, speed %.4g m/s\n",
                  c.name.c_str(), name, w, c.ship.speed);
    out << buf;
    out << "amplitude_deg  friction       wave           eddy           lift           "
           "bilge_keel     total          zeta\n";
    for (std::size_t i = 0; i < results.size(); ++i) {
      const forces::IkedaResult& r = results[i];
      std::snprintf(
          buf, sizeof buf, "%-14.4g %-14.6g %-14.6g %-14.6g %-14.6g %-14.6g %-14.6g %.5f\n",
          rad2deg(amplitudes[i]), r.friction * r.scale, r.wave * r.scale, r.eddy * r.scale,
          r.lift * r.scale, r.bilgeKeel * r.scale, r.b44, r.b44 / critical);
      out << buf;
    }
    if (setup.waveFromRadiation)
      out << "(the wave component is the radiation model's; a run counts it there)\n";
  }
  std::cout << out.str();
  return 0;
}

}  // namespace

SEAWAY_COMMAND(Command{"ikeda", "Ikeda's roll damping estimate of a case's ship, by component",
                       kHelp, runIkeda});

}  // namespace seaway::cli
