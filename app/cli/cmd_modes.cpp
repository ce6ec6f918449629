// seaway modes: the natural modes of a case's hull girder (its `loads: elastic:` section), the
// free-free Timoshenko beam of the `loads` mass distribution, dry and wet
// (build/hull_modes.h).

#include <cmath>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <sstream>

#include "command.h"
#include "seaway/atomic_file.h"
#include "seaway/build/build.h"
#include "seaway/build/hull_modes.h"
#include "seaway/error.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway modes CASE.yaml [--set key=value ...] [--csv FILE] [--json]\n"
    "\n"
    "The natural modes of the case's hull girder: a free-free Timoshenko beam with the mass\n"
    "distribution of its `loads` section and the stiffness of `loads: elastic:` (EI and kGA\n"
    "along the ship), in the vertical and the horizontal plane. Dry: the structure alone. Wet\n"
    "(unless elastic.wet is false): with the added mass of the modes' motion of the wetted hull\n"
    "from the panel method at omega -> infinity and the waterplane's restoring, the modes again\n"
    "in the basis of the dry ones (the rigid ones included). Per mode: the frequency dry and\n"
    "wet, and the generalised mass (the mode scaled to a deflection of 1 m at its largest).\n"
    "\n"
    "  --csv FILE  the modes along the ship: x_m, then per plane and mode its deflection\n"
    "              (m per m of modal amplitude) and bending moment (kN m per m; body axes, the\n"
    "              loads' signs: vertical hogging positive), of the wet modes when computed\n"
    "  --json      the table as JSON on standard output\n";

int runModes(Args& args) {
  const std::string path = args.positional(0, "case file");
  const std::vector<std::string> sets = args.values("set");
  const std::optional<std::string> csv = args.value("csv");
  const bool json = args.flag("json");
  args.finish();
  const Case c = loadCase(path, sets);
  if (csv)
    refuseOverwritingInput(*csv, {path, c.ship.hull.file}, "--csv");
  const build::HullModes hm = build::caseHullModes(c);
  const double twoPi = 2.0 * std::numbers::pi;
  if (csv) {
    AtomicFile f(*csv);
    f.stream() << build::hullModesCsv(hm);
    f.commit();
  }
  if (json) {
    std::cout << build::hullModesJson(hm);
    return 0;
  }
  const geometry::BeamModel& vb = hm.beam[0];
  double mass = 0.0;
  for (double m : vb.mass)
    mass += m;
  std::cout << std::setprecision(5) << "seaway modes: " << c.name
            << "; Timoshenko beam x = " << vb.nodes.front() << " .. " << vb.nodes.back() << " m, "
            << vb.elements() << " elements, " << mass / 1e3 << " t";
  if (hm.wetModes)
    std::cout << "; wet: the panel method's added mass at omega -> infinity (" << hm.panels
              << " panels) and the waterplane's restoring";
  std::cout << "\n  plane        mode     dry (Hz)  dry (rad/s)  generalised mass dry (t)";
  if (hm.wetModes)
    std::cout << "   wet (Hz)  wet (rad/s)  wet/dry  generalised mass wet (t)";
  std::cout << '\n';
  for (int p = 0; p < 2; ++p)
    for (int k = 2; k < 2 + hm.elastic; ++k) {
      const double dry = hm.dry[p].omega[k];
      std::cout << "  " << std::left << std::setw(12) << (p == 0 ? "vertical" : "horizontal")
                << std::right << std::setw(2) << k << "-node" << std::setw(12) << dry / twoPi
                << std::setw(13) << dry << std::setw(26) << hm.dry[p].mass[k] / 1e3;
      if (hm.wetModes) {
        const double wet = hm.wet[p].omega[k];
        std::cout << std::setw(11) << wet / twoPi << std::setw(13) << wet << std::setw(9)
                  << wet / dry << std::setw(26) << hm.wet[p].mass[k] / 1e3;
      }
      std::cout << '\n';
    }
  return 0;
}

}  // namespace

SEAWAY_COMMAND(Command{"modes", "the hull girder's natural modes, dry and wet (Timoshenko beam)",
                       kHelp, runModes});

}  // namespace seaway::cli
