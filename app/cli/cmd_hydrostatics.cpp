// seaway hydrostatics: hydrostatic properties of a hull at a draft, heel and
// trim, with an optional free-trim GZ curve.

#include <cctype>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "seaway/error.h"
#include "seaway/geometry/hull_spec.h"
#include "seaway/geometry/hydrostatics.h"
#include "seaway/geometry/wave_hydrostatics.h"
#include "seaway/json.h"
#include "seaway/units.h"

namespace seaway::cli {
namespace {

using geometry::FloatingPosition;
using geometry::Hydrostatics;

const char* kHelp =
    "usage: seaway hydrostatics --hull FILE|GENERATOR [--scale S] [--draft T] "
    "[--heel A]\n"
    "                           [--trim A] [--kg KG] [--rho RHO] [--lpp L] "
    "[--midship X]\n"
    "                           [--gz START:STEP:END [--wave LENGTH,HEIGHT[,CREST]]] [--json]\n"
    "\n"
    "Hydrostatics of a hull: volume, displacement, centre of buoyancy, "
    "waterplane, metacentric\n"
    "heights, form coefficients, wetted surface and the 6x6 restoring matrix.\n"
    "\n"
    "  --hull SPEC     a mesh file (STL, OBJ, PLY, ...) or a generator: s175, "
    "box:L,B,T[,D],\n"
    "                  sphere:R, wigley:L,B,T[,a1,a2,a3], ... with an optional "
    "@panels\n"
    "  --scale S       scale factor applied to the mesh (default 1)\n"
    "  --draft T       draft from the baseline (the lowest point of the hull) "
    "along body z at\n"
    "                  the body origin (default: the mesh's design waterline z "
    "= 0)\n"
    "  --heel A        heel, positive starboard down (default 0)\n"
    "  --trim A        trim, positive bow down (default 0)\n"
    "                  Angles take units ('5 deg'); a bare number is in "
    "radians (the project\n"
    "                  rule: bare numbers are SI).\n"
    "  --kg KG         height of the centre of gravity above the baseline (m); "
    "gives GMt, GMl\n"
    "                  and the gravity terms of the restoring matrix\n"
    "  --rho RHO       water density (default 1025 kg/m3)\n"
    "  --lpp L         length for the form coefficients (default: the wetted "
    "length)\n"
    "  --midship X     body x of the midship section used for Cm (default 0)\n"
    "  --gz A:S:B      free-trim GZ curve for heels A, A+S, ..., B in degrees "
    "(a part may\n"
    "                  carry its own unit, e.g. 0:0.1rad:1rad); needs --kg. "
    "The curve is for\n"
    "                  the displacement of the upright hull at --draft and "
    "--trim, with G on\n"
    "                  the vertical through B at height KG.\n"
    "  --wave L,H[,X]  the GZ curve on a static sinusoidal wave along the ship: length L,\n"
    "                  height H (crest to trough), a crest at X from the body origin along\n"
    "                  the earth x axis (default 0: crest amidships; L/2 puts a trough there);\n"
    "                  draft and trim balanced on it at each heel, hydrostatic pressure under\n"
    "                  the wave profile (the second-generation stability criteria's GZ in\n"
    "                  waves). Lengths take units.\n"
    "  --json          machine-readable output (SI, metres from the body "
    "origin)\n"
    "\n"
    "The free surface is the plane through the body point (0, 0, zBaseline + "
    "T) normal to the\n"
    "earth vertical after rotating the hull by heel (about x) and then trim "
    "(about y).\n"
    "Exit status: 0 success, 2 bad input.\n";

// Parses START:STEP:END (degrees unless a part has a unit) into heel angles in
// radians.
std::vector<double> parseGzRange(const std::string& text) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : text) {
    if (c == ':') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  parts.push_back(cur);
  if (parts.size() != 3) {
    throw InputError("expected START:STEP:END in degrees, e.g. 0:5:60, got '" + text + "'", "", 0,
                     "--gz");
  }
  double v[3];
  for (std::size_t i = 0; i < 3; ++i) {
    try {
      const double rad = parseQuantity(parts[i], Quantity::kAngle);
      // A part ending in a letter carries a unit ("5 deg", "0.1rad"); 1e-3 does
      // not.
      std::string part = parts[i];
      while (!part.empty() && std::isspace(static_cast<unsigned char>(part.back())))
        part.pop_back();
      const bool hasUnit = !part.empty() && std::isalpha(static_cast<unsigned char>(part.back()));
      v[i] = hasUnit ? rad : deg2rad(rad);
    } catch (const InputError& e) {
      throw InputError(e.detail(), "", 0, "--gz");
    }
  }
  if (!(v[1] > 0.0))
    throw InputError("the step must be positive", "", 0, "--gz");
  if (v[2] < v[0])
    throw InputError("END must not be less than START", "", 0, "--gz");
  const double count = std::floor((v[2] - v[0]) / v[1] * (1.0 + 1e-12)) + 1.0;
  if (count > 10000.0)
    throw InputError("more than 10000 heel angles", "", 0, "--gz");
  const double lim = deg2rad(89.9);
  if (std::abs(v[0]) > lim || std::abs(v[2]) > lim) {
    throw InputError("heel angles must lie between -89.9 and 89.9 deg", "", 0, "--gz");
  }
  std::vector<double> heels;
  for (int i = 0; i < static_cast<int>(count); ++i)
    heels.push_back(v[0] + i * v[1]);
  return heels;
}

// A JSON number with 12 significant digits, or null for NaN and infinities.
std::string num(double x) {
  return jsonNumber(x, 12);
}

void printJson(const std::string& hull, const Hydrostatics& h, double rho,
               const std::optional<double>& kg, const std::vector<geometry::GzPoint>& gz,
               bool withGz) {
  std::ostringstream o;
  auto kv = [&](const char* key, const std::string& value) {
    o << "  \"" << key << "\": " << value << ",\n";
  };
  o << "{\n";
  kv("hull", jsonString(hull));
  kv("rho_kg_m3", num(rho));
  kv("draft_m", num(h.position.draft));
  kv("heel_deg", num(rad2deg(h.position.heel)));
  kv("trim_deg", num(rad2deg(h.position.trim)));
  kv("z_baseline_m", num(h.zBaseline));
  kv("volume_m3", num(h.volume));
  kv("displacement_t", num(h.displacement / 1000.0));
  kv("lcb_m", num(h.lcb));
  kv("tcb_m", num(h.tcb));
  kv("vcb_m", num(h.vcb));
  kv("kb_m", num(h.kb));
  kv("awp_m2", num(h.waterplaneArea));
  kv("lcf_m", num(h.lcf));
  kv("tcf_m", num(h.tcf));
  kv("it_m4", num(h.it));
  kv("il_m4", num(h.il));
  kv("bmt_m", num(h.bmt));
  kv("bml_m", num(h.bml));
  kv("kmt_m", num(h.kmt));
  kv("kml_m", num(h.kml));
  kv("kg_m", kg ? num(*kg) : "null");
  kv("gmt_m", num(h.gmt));
  kv("gml_m", num(h.gml));
  kv("cb", num(h.cb));
  kv("cm", num(h.cm));
  kv("cw", num(h.cw));
  kv("cp", num(h.cp));
  kv("wetted_area_m2", num(h.wettedArea));
  kv("midship_area_m2", num(h.midshipArea));
  kv("wetted_length_m", num(h.wettedLength));
  kv("wetted_beam_m", num(h.wettedBeam));
  kv("wetted_depth_m", num(h.wettedDepth));
  kv("closure_error_m2", num(h.closureError));
  std::string c = "[";
  for (int i = 0; i < 6; ++i) {
    c += i ? ",\n    [" : "\n    [";
    for (int j = 0; j < 6; ++j)
      c += (j ? ", " : "") + num(h.restoring(i, j));
    c += "]";
  }
  c += "\n  ]";
  kv("restoring_matrix", c);
  if (withGz) {
    std::string list = "[";
    std::string detail = "[";
    for (std::size_t i = 0; i < gz.size(); ++i) {
      const geometry::GzPoint& p = gz[i];
      const std::string sep = i ? ", " : "";
      list += sep + "[" + num(rad2deg(p.heel)) + ", " + num(p.gz) + "]";
      detail += sep + "{\"heel_deg\": " + num(rad2deg(p.heel)) + ", \"gz_m\": " + num(p.gz) +
                ", \"draft_m\": " + num(p.draft) + ", \"trim_deg\": " + num(rad2deg(p.trim)) +
                ", \"converged\": " + (p.converged ? "true" : "false") + "}";
    }
    kv("gz", list + "]");
    kv("gz_points", detail + "]");
  }
  std::string text = o.str();
  text.erase(text.size() - 2);  // the last ",\n"
  std::cout << text << "\n}\n";
}

void printTable(const std::string& hull, const Hydrostatics& h,
                const std::vector<geometry::GzPoint>& gz, bool withGz) {
  auto row = [](const char* name, double value, const char* unit) {
    // Rounding residue of quantities that vanish by symmetry prints as 0.
    if (std::abs(value) < 1e-9)
      value = 0.0;
    char buf[128];
    if (std::isfinite(value)) {
      std::snprintf(buf, sizeof buf, "  %-30s %16.6g %s\n", name, value, unit);
    } else {
      std::snprintf(buf, sizeof buf, "  %-30s %16s %s\n", name, "-", unit);
    }
    std::cout << buf;
  };
  std::cout << "Hydrostatics of " << hull << "\n";
  row("draft (from baseline)", h.position.draft, "m");
  row("heel", rad2deg(h.position.heel), "deg");
  row("trim", rad2deg(h.position.trim), "deg");
  row("baseline z", h.zBaseline, "m");
  row("volume", h.volume, "m3");
  row("displacement", h.displacement / 1000.0, "t");
  row("LCB (x from body origin)", h.lcb, "m");
  row("TCB (y from body origin)", h.tcb, "m");
  row("VCB (z from body origin)", h.vcb, "m");
  row("KB", h.kb, "m");
  row("waterplane area", h.waterplaneArea, "m2");
  row("LCF", h.lcf, "m");
  row("TCF", h.tcf, "m");
  row("IT (about CF)", h.it, "m4");
  row("IL (about CF)", h.il, "m4");
  row("BMt", h.bmt, "m");
  row("BMl", h.bml, "m");
  row("KMt", h.kmt, "m");
  row("KMl", h.kml, "m");
  row("GMt", h.gmt, "m");
  row("GMl", h.gml, "m");
  row("Cb", h.cb, "");
  row("Cm", h.cm, "");
  row("Cw", h.cw, "");
  row("Cp", h.cp, "");
  row("wetted surface", h.wettedArea, "m2");
  row("midship section area", h.midshipArea, "m2");
  row("wetted length", h.wettedLength, "m");
  row("wetted beam", h.wettedBeam, "m");
  row("wetted depth", h.wettedDepth, "m");
  std::cout << "  restoring matrix about the body origin (N/m, N, N m/rad):\n";
  for (int i = 0; i < 6; ++i) {
    std::cout << "   ";
    for (int j = 0; j < 6; ++j) {
      char buf[32];
      std::snprintf(buf, sizeof buf, " %13.5e", h.restoring(i, j));
      std::cout << buf;
    }
    std::cout << "\n";
  }
  if (withGz) {
    std::cout << "  GZ curve (free trim, constant displacement):\n"
                 "    heel_deg         GZ_m    draft_m   trim_deg\n";
    for (const geometry::GzPoint& p : gz) {
      char buf[128];
      if (p.converged) {
        std::snprintf(buf, sizeof buf, "  %10.3f %12.5f %10.4f %10.4f\n", rad2deg(p.heel), p.gz,
                      p.draft, rad2deg(p.trim));
      } else {
        std::snprintf(buf, sizeof buf, "  %10.3f %12s\n", rad2deg(p.heel), "(no solution)");
      }
      std::cout << buf;
    }
  }
}

int runHydrostatics(Args& args) {
  const std::string spec = args.required("hull");
  const double scale =
      args.number("scale", static_cast<int>(Quantity::kDimensionless)).value_or(1.0);
  const std::optional<double> draftOpt = args.number("draft", static_cast<int>(Quantity::kLength));
  const double heel = args.number("heel", static_cast<int>(Quantity::kAngle)).value_or(0.0);
  const double trim = args.number("trim", static_cast<int>(Quantity::kAngle)).value_or(0.0);
  const std::optional<double> kg = args.number("kg", static_cast<int>(Quantity::kLength));
  const double rho =
      args.number("rho", static_cast<int>(Quantity::kDensity)).value_or(kRhoSeaWater);
  const std::optional<double> lpp = args.number("lpp", static_cast<int>(Quantity::kLength));
  const double midship = args.number("midship", static_cast<int>(Quantity::kLength)).value_or(0.0);
  const std::optional<std::string> gzText = args.value("gz");
  const std::optional<std::string> waveText = args.value("wave");
  const bool json = args.flag("json");
  args.finish();

  // Validate the numbers before loading the hull.
  if (!(scale > 0.0))
    throw InputError("the scale must be positive", "", 0, "--scale");
  if (!(rho > 0.0))
    throw InputError("the density must be positive", "", 0, "--rho");
  const double lim = 0.5 * kPi;
  if (!(std::abs(heel) < lim)) {
    throw InputError("heel must lie strictly between -90 and 90 deg", "", 0, "--heel");
  }
  if (!(std::abs(trim) < lim)) {
    throw InputError("trim must lie strictly between -90 and 90 deg", "", 0, "--trim");
  }
  if (lpp && !(*lpp > 0.0))
    throw InputError("Lpp must be positive", "", 0, "--lpp");
  if (draftOpt && !(*draftOpt > 0.0)) {
    throw InputError(
        "the draft must be positive (it is measured from the "
        "lowest point of the "
        "hull)",
        "", 0, "--draft");
  }
  std::vector<double> heels;
  if (gzText) {
    heels = parseGzRange(*gzText);
    if (!kg)
      throw InputError("a GZ curve needs the centre of gravity: give --kg", "", 0, "--gz");
  }
  std::optional<geometry::StaticWave> wave;
  if (waveText) {
    if (!gzText)
      throw InputError("a wave is for the GZ curve: give --gz as well", "", 0, "--wave");
    wave = parseStaticWave(*waveText, "--wave");
  }

  const geometry::Mesh mesh = geometry::loadHull(spec, scale);
  if (mesh.empty())
    throw InputError("the hull has no faces", spec);
  const double zBase = geometry::baselineZ(mesh);
  const double height = mesh.bounds().max.z() - zBase;
  const double draft = draftOpt ? *draftOpt : geometry::designDraft(mesh);
  if (!(draft > 0.0)) {
    throw InputError(
        "the mesh has no part below z = 0, so there is no design "
        "waterline; give "
        "--draft",
        spec);
  }
  if (draft > height) {
    std::ostringstream msg;
    msg << "the draft " << draft << " m exceeds the height of the hull (" << height << " m)";
    throw InputError(msg.str(), "", 0, "--draft");
  }

  geometry::HydrostaticsOptions opt;
  opt.rho = rho;
  opt.kg = kg;
  opt.lpp = lpp;
  opt.midshipX = midship;
  const FloatingPosition pos{draft, heel, trim};
  const Hydrostatics h = geometry::hydrostatics(mesh, pos, opt);
  if (h.closureError > 1e-6 * h.wettedArea) {
    std::cerr << "seaway hydrostatics: warning: the wetted surface is not closed by "
                 "the "
                 "waterplane (an opening of the mesh is under water, closure error "
              << h.closureError << " m2); the results are not reliable\n";
  }

  std::vector<geometry::GzPoint> gz;
  if (gzText) {
    // Loading condition: the upright hull at this draft and trim, G above B at
    // height KG.
    const Hydrostatics upright = geometry::hydrostatics(mesh, {draft, 0.0, trim}, opt);
    geometry::FloatOptions fopt;
    fopt.rho = rho;
    gz = wave ? geometry::gzCurveInWave(mesh, upright.displacement, upright.centreOfGravity, heels,
                                        *wave, fopt)
              : geometry::gzCurve(mesh, upright.displacement, upright.centreOfGravity, heels, fopt);
  }
  if (json) {
    printJson(spec, h, rho, kg, gz, static_cast<bool>(gzText));
  } else {
    printTable(spec, h, gz, static_cast<bool>(gzText));
  }
  return 0;
}

SEAWAY_COMMAND(Command{"hydrostatics", "hydrostatic properties, restoring matrix and GZ curve",
                       kHelp, runHydrostatics});

}  // namespace
}  // namespace seaway::cli
