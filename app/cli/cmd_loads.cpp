// seaway loads: the still-water or quasi-static wave hull-girder loads of a case's ship with
// the mass distribution of its `loads` section: vertical shear force and bending moment at the
// stations (geometry/girder_loads.h).

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "command.h"
#include "seaway/atomic_file.h"
#include "seaway/build/build.h"
#include "seaway/build/hull_girder_loads.h"
#include "seaway/error.h"
#include "seaway/geometry/fe_export.h"
#include "seaway/geometry/girder_loads.h"
#include "seaway/geometry/mesh_io.h"
#include "seaway/json.h"
#include "seaway/units.h"

namespace seaway::cli {
namespace {

const char* kHelp =
    "usage: seaway loads CASE.yaml [--set key=value ...] [--wave LENGTH,HEIGHT[,CREST]]\n"
    "                    [--csv FILE] [--json] [--nastran FILE.bdf] [--vtu FILE.vtu]\n"
    "                    [--structure MESH]\n"
    "\n"
    "Hull-girder loads of the case's ship with the mass items of its `loads` section (their\n"
    "total within 0.5 % of the ship's mass and their centre within 0.5 % of the length of the\n"
    "ship's centre of gravity, or the case is refused): the ship balanced in heave and trim in\n"
    "still water or on a static wave along it (a crest at x = CREST, default 0: hogging;\n"
    "CREST = LENGTH/2: sagging), then at each station the vertical shear force (weight less\n"
    "buoyancy aft of the station, kN) and bending moment (about the neutral axis, hogging\n"
    "positive, kN m) from the hydrostatic pressure on the wetted hull aft of the station and\n"
    "the weight of the items aft of it. The last line is the closure check: what is left past\n"
    "the bow. --csv writes x_m,shear_kN,moment_kNm.\n"
    "\n"
    "  --nastran FILE   the hull pressure at this pose mapped onto a structural mesh as\n"
    "                   Nastran bulk data: GRID, CQUAD4/CTRIA3 (PID 1) and PLOAD4 corner\n"
    "                   pressures (load set 1, Pa, positive along the element normal, so the\n"
    "                   water's pressure is negative on a mesh whose normals point out of\n"
    "                   the hull) for an INCLUDE in the structural model\n"
    "  --vtu FILE       the same mesh and pressure as a VTK XML unstructured grid (ParaView)\n"
    "  --structure MESH the structural mesh (any mesh file, metres in the ship's body frame);\n"
    "                   default: the case's hull. The balance line compares the mapped\n"
    "                   load's resultant with the ship's weight and centre of gravity (the\n"
    "                   ship is balanced, so they should agree; a mesh that leaves out part\n"
    "                   of the wetted hull shows here).\n";

int runLoads(Args& args) {
  const std::string path = args.positional(0, "case file");
  const std::vector<std::string> sets = args.values("set");
  const std::optional<std::string> waveText = args.value("wave");
  const std::optional<std::string> csv = args.value("csv");
  const bool json = args.flag("json");
  const std::optional<std::string> nastran = args.value("nastran");
  const std::optional<std::string> vtu = args.value("vtu");
  const std::optional<std::string> structurePath = args.value("structure");
  args.finish();
  geometry::StaticWave wave{1.0, 0.0, 0.0};
  if (waveText)
    wave = parseStaticWave(*waveText, "--wave");
  const Case c = loadCase(path, sets);
  const LoadsSpec& spec = c.loads;
  if (!spec.enabled)
    throw InputError("the case has no `loads` section (stations and mass items)", c.path, 0,
                     "loads");
  const geometry::Mesh hull = build::caseHull(c);
  // The mass items, checked against the ship's mass and centre of gravity.
  const build::CaseMassDistribution dist = build::caseMassDistribution(c, hull);
  const std::vector<geometry::MassItem>& items = dist.items;
  const double length = dist.length;
  const double neutral = dist.neutralAxis;
  geometry::FloatOptions fo;
  fo.rho = c.hydro.rho;
  fo.g = c.hydro.g;
  geometry::GirderLoads r;
  try {
    r = geometry::quasiStaticGirderLoads(hull, items, spec.stations, neutral, wave, fo);
  } catch (const InputError& e) {
    if (!e.file().empty())
      throw;
    throw InputError(e.detail(), c.path, spec.line, spec.key);
  }
  if (csv) {
    refuseOverwritingInput(*csv, {path, c.ship.hull.file}, "--csv");
    AtomicFile f(*csv);
    f.stream() << std::setprecision(10) << "x_m,shear_kN,moment_kNm\n";
    for (const auto& s : r.stations)
      f.stream() << s.x << ',' << s.shear / 1e3 << ',' << s.moment / 1e3 << '\n';
    f.commit();
  }
  // The pressure at this pose on the structural mesh, and the balance of its resultant.
  std::optional<std::string> balance;
  if (nastran || vtu || structurePath) {
    const std::vector<std::filesystem::path> inputs = {path, c.ship.hull.file,
                                                       structurePath.value_or("")};
    if (nastran && vtu && std::filesystem::path(*nastran) == std::filesystem::path(*vtu))
      throw InputError("--nastran and --vtu name the same file", *vtu, 0, "--vtu");
    if (nastran)
      refuseOverwritingInput(*nastran, inputs, "--nastran");
    if (vtu)
      refuseOverwritingInput(*vtu, inputs, "--vtu");
    const geometry::Mesh structure = structurePath ? geometry::importMesh(*structurePath) : hull;
    const geometry::MappedPressure mapped =
        geometry::mapPressure(structure, [&](const Vec3& p) { return r.pressure.at(p); });
    // The mapped load against the hull's resultant of the same pressure (the clipped
    // integration of the loads), and its earth-vertical part against the weight it carries.
    const double weight = r.mass * fo.g;
    const double forceError = (mapped.force - r.pressureForce).norm() / weight;
    const double momentError = (mapped.moment - r.pressureMoment).norm() / (weight * length);
    const double vertical = (r.pressure.R * mapped.force).z();
    std::ostringstream o;
    o << std::setprecision(6) << "  balance of the mapped pressure (" << structure.faceCount()
      << " elements): vertical force " << vertical / 1e3 << " kN against the weight's "
      << weight / 1e3 << " kN (" << 100.0 * (vertical / weight - 1.0)
      << " %); from the hull's resultant: force (" << 100.0 * forceError
      << " % of the weight), moment (" << 100.0 * momentError << " % of weight x length)\n";
    if (forceError > 0.005 || momentError > 0.005)
      o << "  warning: the mapped load is not the hull's: does the structural mesh cover the "
           "wetted hull, in the hull's body frame and metres?\n";
    balance = o.str();
    if (nastran) {
      AtomicFile f(*nastran);
      std::ostringstream title;
      title << c.name << ": " << (wave.height > 0.0 ? "static wave" : "still water") << ", draft "
            << r.position.draft << " m, trim " << rad2deg(r.position.trim) << " deg";
      geometry::writeNastranPressure(f.stream(), structure, mapped, 1, title.str());
      f.commit();
    }
    if (vtu) {
      AtomicFile f(*vtu);
      geometry::writeVtuPressure(f.stream(), structure, mapped);
      f.commit();
    }
  }
  if (json) {
    std::ostringstream o;
    o << "{\"draft_m\": " << jsonNumber(r.position.draft)
      << ", \"trim_deg\": " << jsonNumber(rad2deg(r.position.trim))
      << ", \"mass_t\": " << jsonNumber(r.mass / 1e3)
      << ", \"neutral_axis_m\": " << jsonNumber(neutral) << ", \"stations\": [";
    for (std::size_t i = 0; i < r.stations.size(); ++i)
      o << (i ? ", " : "") << "{\"x_m\": " << jsonNumber(r.stations[i].x)
        << ", \"shear_kN\": " << jsonNumber(r.stations[i].shear / 1e3)
        << ", \"moment_kNm\": " << jsonNumber(r.stations[i].moment / 1e3) << "}";
    o << "], \"end_shear_kN\": " << jsonNumber(r.endShear / 1e3)
      << ", \"end_moment_kNm\": " << jsonNumber(r.endMoment / 1e3) << "}\n";
    std::cout << o.str();
    return 0;
  }
  std::cout << std::setprecision(6) << "seaway loads: " << c.name << ", "
            << (wave.height > 0.0 ? "on a static wave" : "in still water") << "; draft "
            << r.position.draft << " m, trim " << rad2deg(r.position.trim) << " deg, "
            << r.mass / 1e3 << " t; moments about z = " << neutral << " m, hogging positive\n"
            << "      x (m)     shear (kN)   moment (kN m)\n";
  for (const auto& s : r.stations)
    std::cout << std::setw(11) << s.x << std::setw(15) << s.shear / 1e3 << std::setw(16)
              << s.moment / 1e3 << '\n';
  std::cout << "  past the bow: shear " << r.endShear / 1e3 << " kN, moment " << r.endMoment / 1e3
            << " kN m\n";
  if (balance)
    std::cout << *balance;
  return 0;
}

}  // namespace

SEAWAY_COMMAND(Command{"loads",
                       "still-water and static-wave shear force and bending moment at stations",
                       kHelp, runLoads});

}  // namespace seaway::cli
