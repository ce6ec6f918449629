// seaway spectral: frequency-domain statistics of a case's motions in its irregular sea
// (RAOs times the wave spectrum): RMS and mean zero-up-crossing period per response.

#include <cctype>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command.h"
#include "seaway/analysis/crew_criteria.h"
#include "seaway/analysis/spectral_response.h"
#include "seaway/error.h"
#include "seaway/json.h"
#include "seaway/units.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway spectral CASE.yaml [--set key=value ...] [--point NAME=x,y,z ...]\n"
    "                       [--frequencies N] [--json]\n"
    "\n"
    "Frequency-domain statistics of the case's ship in its irregular long-crested sea: the\n"
    "motion RAOs (as seaway rao solves them, the coefficients interpolated to N frequencies,\n"
    "default 4000, over the band holding all but 1e-4 of the wave variance at each tail) times\n"
    "the wave spectrum give, for surge, sway, heave (m), roll, pitch, yaw (deg) and the vertical\n"
    "acceleration at the origin (m/s2), the RMS sqrt(m0) and Tz = 2 pi sqrt(m0 / m2) over the\n"
    "encounter frequency. An amplitude-dependent roll damping is linearised at sqrt(2) times\n"
    "the RMS roll. Each --point (body frame, m or with units: x forward, y to port, z up from\n"
    "the reference point) adds NAME_vertical_m, NAME_vertical_acceleration_m_s2 and\n"
    "NAME_lateral_acceleration_m_s2 (along the deck's y, with gravity's component g roll: the\n"
    "force per unit mass on what stands there). For the vertical accelerations also the RMS\n"
    "weighted by ISO 2631-1's Wf, the motion sickness dose value of two hours in this sea and\n"
    "O'Hanlon and McCauley's incidence in two hours (percent; its mean absolute acceleration\n"
    "sqrt(2 / pi) sigma at the frequency sqrt(m2 / m0)). The case needs hydrodynamics.radiation "
    "(bem or\n"
    "wamit). Compare with the time domain: seaway run with several waves.seed, then seaway\n"
    "stats.\n";

bool isVerticalAcceleration(const std::string& name) {
  const std::string tail = "vertical_acceleration_m_s2";
  return name.size() >= tail.size() &&
         name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
}

int runSpectral(Args& args) {
  const std::string path = args.positional(0, "case file");
  const std::vector<std::string> sets = args.values("set");
  std::vector<analysis::ShipPoint> points;
  for (const std::string& p : args.values("point")) {
    const auto eq = p.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("'" + p + "' is not NAME=x,y,z", "", 0, "--point");
    analysis::ShipPoint sp;
    sp.name = p.substr(0, eq);
    for (const char ch : sp.name) {
      if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'))
        throw InputError("a point's name is letters, digits and '_' ('" + sp.name + "')", "", 0,
                         "--point");
    }
    const std::vector<double> xyz =
        parseQuantityList(p.substr(eq + 1), static_cast<int>(Quantity::kLength), "--point");
    if (xyz.size() != 3)
      throw InputError("'" + p + "' needs three coordinates x,y,z", "", 0, "--point");
    sp.r = Vec3(xyz[0], xyz[1], xyz[2]);
    points.push_back(sp);
  }
  const int n = args.integer("frequencies", 4000, 100, 1000000);
  const bool json = args.flag("json");
  args.finish();
  const Case c = loadCase(path, sets);
  const analysis::SpectralResponse r = analysis::spectralResponse(c, n, points);
  if (json) {
    std::ostringstream o;
    o << "{\"source\": " << jsonString(r.source) << ", \"frequencies\": " << r.frequencies
      << ", \"omega_low\": " << jsonNumber(r.omegaLow)
      << ", \"omega_high\": " << jsonNumber(r.omegaHigh)
      << ", \"wave_m0\": " << jsonNumber(r.waveM0)
      << ", \"wave_m0_total\": " << jsonNumber(r.waveM0Total) << ", \"roll_amplitude_deg\": "
      << jsonNumber(r.rollAmplitude * 180.0 / 3.14159265358979323846) << ", \"channels\": {";
    for (std::size_t i = 0; i < r.channels.size(); ++i) {
      const auto& ch = r.channels[i];
      o << (i ? ", " : "") << jsonString(ch.name) << ": {\"rms\": " << jsonNumber(ch.rms)
        << ", \"tz_s\": " << jsonNumber(ch.tz);
      if (isVerticalAcceleration(ch.name)) {
        o << ", \"wf_rms\": " << jsonNumber(std::sqrt(ch.m0Wf))
          << ", \"msdv_2h\": " << jsonNumber(std::sqrt(ch.m0Wf * 7200.0))
          << ", \"msi_2h_pct\": " << jsonNumber(analysis::gaussianIncidence(ch.m0, ch.m2));
      }
      o << "}";
    }
    o << "}}\n";
    std::cout << o.str();
    return 0;
  }
  std::cout << std::setprecision(5) << "seaway spectral: " << r.source << "; " << r.frequencies
            << " frequencies " << r.omegaLow << " - " << r.omegaHigh << " rad/s holding "
            << 100.0 * r.waveM0 / r.waveM0Total << " % of the wave variance\n";
  for (const auto& ch : r.channels) {
    std::cout << "  " << std::left << std::setw(36) << ch.name << std::right << " rms "
              << std::setw(11) << ch.rms << "   Tz " << std::setw(8) << ch.tz << " s";
    if (isVerticalAcceleration(ch.name))
      std::cout << "   Wf rms " << std::sqrt(ch.m0Wf) << ", MSDV 2 h "
                << std::sqrt(ch.m0Wf * 7200.0) << ", MSI 2 h "
                << analysis::gaussianIncidence(ch.m0, ch.m2) << " %";
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

SEAWAY_COMMAND(Command{"spectral",
                       "frequency-domain RMS and Tz of the motions in the case's irregular sea",
                       kHelp, runSpectral});

}  // namespace seaway::cli
