// seaway assess: operability of a ship over a wave scatter diagram, speeds and headings, in
// the frequency domain (limiting significant wave heights per criterion and the share of the
// year operable).

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "command.h"
#include "seaway/analysis/operability.h"
#include "seaway/atomic_file.h"
#include "seaway/error.h"
#include "seaway/frames.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway assess ASSESSMENT.yaml [--out DIR]\n"
    "\n"
    "Operability in the frequency domain. An assessment file:\n"
    "  case: s175.yaml                  # the ship and its sea's spectrum shape (relative)\n"
    "  scatter: scatter.csv             # Hs x Tz probabilities (rows hs_m, columns tz_s)\n"
    "  speeds: [0 kn, 10 kn]\n"
    "  headings: {from: 0 deg, to: 180 deg, count: 7}   # or a list; relative to the ship\n"
    "  points: {bridge: [-60 m, 0 m, 20 m]}             # optional, body frame\n"
    "  criteria:                        # RMS limits in the channel's unit (seaway spectral)\n"
    "    roll_deg: 4\n"
    "    bridge_vertical_acceleration_m_s2: 1.0\n"
    "    bridge_msi_pct: 10              # motion sickness incidence in 2 h (O'Hanlon-McCauley)\n"
    "    bridge_msdv: {limit: 30, hours: 2}   # ISO 2631-1 dose value, m/s^1.5\n"
    "    bridge_mii_per_min: {limit: 1, tipping: 0.25}  # interruptions (Graham) a minute;\n"
    "                                   # tipping: half the stance over the height of the\n"
    "                                   # person's centre of gravity, l / h\n"
    "For every speed, heading and Tz of the diagram, the responses in a 1 m sea (the spectrum's\n"
    "peak period from Tz through its own moments) give each criterion's limiting Hs (motions\n"
    "linear in the wave height: limit / RMS for an RMS limit). Writes DIR/limiting_hs.csv\n"
    "(speed, heading, Tz, limiting Hs per criterion and overall) and DIR/operability.csv\n"
    "(speed, heading, percent of the diagram's probability operable per criterion and by all\n"
    "of them).\n";

int runAssess(Args& args) {
  const std::string path = args.positional(0, "assessment file");
  const auto outOpt = args.value("out");
  args.finish();
  const analysis::Assessment a = analysis::loadAssessment(path);
  const auto cases = analysis::operability(a.ship, a.scatter, a.speeds, a.headings, a.points,
                                           a.criteria, a.frequencies);
  const std::filesystem::path dir =
      outOpt ? std::filesystem::path(*outOpt)
             : std::filesystem::path("out") / std::filesystem::path(path).stem();
  std::filesystem::create_directories(dir);
  refuseOverwritingInput(dir / "operability.csv", {path, a.scatter.path, a.ship.path}, "--out");
  refuseOverwritingInput(dir / "limiting_hs.csv", {path, a.scatter.path, a.ship.path}, "--out");
  const double knot = 1852.0 / 3600.0;
  {
    AtomicFile out(dir / "limiting_hs.csv");
    auto& o = out.stream();
    o << "speed_kn,heading_deg,tz_s";
    for (const auto& c : a.criteria)
      o << "," << c.name << "_hs_m";
    o << ",overall_hs_m\n" << std::setprecision(6);
    for (const auto& oc : cases) {
      for (std::size_t j = 0; j < a.scatter.tz.size(); ++j) {
        o << oc.speed / knot << "," << rad2deg(oc.heading) << "," << a.scatter.tz[j];
        double overall = HUGE_VAL;
        for (const double h : oc.limitingHs[j]) {
          o << "," << h;
          overall = std::min(overall, h);
        }
        o << "," << overall << "\n";
      }
    }
    out.commit();
  }
  {
    AtomicFile out(dir / "operability.csv");
    auto& o = out.stream();
    o << "speed_kn,heading_deg";
    for (const auto& c : a.criteria)
      o << "," << c.name << "_pct";
    o << ",overall_pct\n" << std::setprecision(6);
    for (const auto& oc : cases) {
      o << oc.speed / knot << "," << rad2deg(oc.heading);
      for (const double f : oc.operable)
        o << "," << 100.0 * f;
      o << "," << 100.0 * oc.overall << "\n";
    }
    out.commit();
  }
  double worst = 1.0;
  for (const auto& oc : cases)
    worst = std::min(worst, oc.overall);
  std::cout << "seaway assess: " << cases.size() << " speed-heading cases x " << a.scatter.tz.size()
            << " periods; operable " << std::setprecision(4) << 100.0 * worst
            << " % in the worst -> " << (dir / "operability.csv").string() << "\n";
  return 0;
}

}  // namespace

SEAWAY_COMMAND(Command{"assess", "operability over a scatter diagram (frequency domain)", kHelp,
                       runAssess});

}  // namespace seaway::cli
