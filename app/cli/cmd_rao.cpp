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
#include "seaway/analysis/case_raos.h"
#include "seaway/analysis/load_raos.h"
#include "seaway/atomic_file.h"
#include "seaway/case/case.h"
#include "seaway/error.h"
#include "seaway/units.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway rao CASE.yaml [--headings deg,...] [--wave-amplitude A] [--out FILE.csv]\n"
    "                  [--loads FILE.csv] [--set key=value ...]\n"
    "\n"
    "Motion RAOs of the case's ship at the frequencies of its coefficient database (the\n"
    "case needs hydrodynamics.radiation: bem, {wamit: PREFIX}, {capytaine: FILE.nc} or\n"
    "{bemio: FILE.h5}): for each heading (relative to the ship, 180 = head seas; default the\n"
    "case's wave heading, else 180) and frequency,\n"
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
    "\n"
    "  --loads FILE  hull-girder load RAOs at the stations of the case's `loads` section\n"
    "                (zero speed, hydrodynamics.radiation: bem; the panel method is solved\n"
    "                again with its panel pressures kept, at the exact headings): per\n"
    "                frequency, heading and station the axial force, horizontal and vertical\n"
    "                shear (kN/m), torsion, vertical and horizontal bending (kN m/m) about\n"
    "                the neutral axis in body axes, amplitude and phase, from the pressure\n"
    "                on the wetted hull aft of the station and the inertia and weight of the\n"
    "                mass distribution aft of it (doc/loads.md). The closure (what is left\n"
    "                past the bow, against the largest load) goes to standard error.\n"
    "Exit status: 0 success, 2 bad input.\n";

int runRao(Args& args) {
  const std::string path = args.positional(0, "case file");
  const auto headingText = args.value("headings");
  const auto outPath = args.value("out");
  const auto loadsPath = args.value("loads");
  const std::optional<double> waveAmplitude =
      args.number("wave-amplitude", static_cast<int>(Quantity::kLength));
  const std::vector<std::string> sets = args.values("set");
  args.finish();
  if (outPath)
    refuseOverwritingInput(*outPath, {path}, "--out");
  if (loadsPath) {
    refuseOverwritingInput(*loadsPath, {path}, "--loads");
    if (outPath && std::filesystem::path(*outPath) == std::filesystem::path(*loadsPath))
      throw InputError("--out and --loads name the same file", *loadsPath, 0, "--loads");
  }
  const Case c = loadCase(path, sets);
  std::vector<double> headings;
  if (headingText)
    for (double h : parseNumberList(*headingText, "--headings"))
      headings.push_back(deg2rad(h));
  std::optional<analysis::CaseLoadRaos> loads;
  if (loadsPath)
    loads = analysis::caseLoadRaos(c, headings, waveAmplitude);
  const analysis::CaseRaos raos =
      loads ? loads->motions : analysis::caseRaos(c, headings, waveAmplitude);
  const std::string text = analysis::raoCsv(raos);
  std::cerr << "seaway rao: " << raos.source << "; roll damping linearised at wave "
            << "amplitude " << raos.waveAmplitude << " m\n";
  if (raos.unconverged > 0)
    std::cerr << "seaway rao: warning: the equivalent linearisation did not converge at "
              << raos.unconverged << " points\n";
  if (loads) {
    std::cerr << "seaway rao: loads at " << loads->stations.size() << " stations (" << loads->panels
              << " panels solved again in " << loads->solveSeconds
              << " s); closure past the bow: " << 100.0 * loads->worstClosure
              << " % of the largest load\n";
    const Vec3& r = loads->radii;
    const Vec3& s = loads->shipRadii;
    if ((r - s).cwiseAbs().maxCoeff() > 0.01 * std::max(s.maxCoeff(), 1e-9)) {
      std::cerr << "seaway rao: warning: the mass items' radii of gyration (" << r.x() << ", "
                << r.y() << ", " << r.z() << ") m are not the ship's (" << s.x() << ", " << s.y()
                << ", " << s.z()
                << ") m: the loads do not close (give the items roll_radius, or the ship the "
                   "items' gyradius)\n";
    }
    AtomicFile out(*loadsPath);
    out.stream() << analysis::loadRaoCsv(*loads);
    out.commit();
  }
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
