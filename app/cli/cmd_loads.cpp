// seaway loads: the still-water or quasi-static wave hull-girder loads of a case's ship with
// the mass distribution of its `loads` section: vertical shear force and bending moment at the
// stations (geometry/girder_loads.h).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "command.h"
#include "seaway/atomic_file.h"
#include "seaway/build/build.h"
#include "seaway/build/hull_girder_loads.h"
#include "seaway/build/hull_pressure.h"
#include "seaway/build/run.h"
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
    "       seaway loads CASE.yaml --at T|max:COLUMN [--nastran FILE.bdf] [--vtu FILE.vtu]\n"
    "                    [--structure MESH] [--set key=value ...]\n"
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
    "                   of the wetted hull shows here).\n"
    "\n"
    "With --at: the case is simulated (body-nonlinear level) to the instant T, or to the\n"
    "recorded row with the largest |COLUMN| of the run's time series (e.g.\n"
    "max:load_0m_My_kNm with loads.time_series), and the hull's total pressure there is\n"
    "mapped: hydrostatic and Froude-Krylov on the instantaneous wetted hull, plus the\n"
    "panels' radiation and diffraction pressure where the case has the panel method at zero\n"
    "speed (build/hull_pressure.h). The balance line compares the mapped load with the\n"
    "hull's resultant of the same pressure (percent of the ship's weight, and of weight x\n"
    "length for the moment).\n";

// The export's files: not each other, not an input.
void refuseExportPaths(const std::optional<std::string>& nastran,
                       const std::optional<std::string>& vtu,
                       const std::vector<std::filesystem::path>& inputs) {
  if (nastran && vtu && std::filesystem::path(*nastran) == std::filesystem::path(*vtu))
    throw InputError("--nastran and --vtu name the same file", *vtu, 0, "--vtu");
  if (nastran)
    refuseOverwritingInput(*nastran, inputs, "--nastran");
  if (vtu)
    refuseOverwritingInput(*vtu, inputs, "--vtu");
}

// The mapped pressure as Nastran bulk data (load set 1) and VTU, each written whole or not at all.
void writeExport(const std::optional<std::string>& nastran, const std::optional<std::string>& vtu,
                 const geometry::Mesh& structure, const geometry::MappedPressure& mapped,
                 const std::string& title) {
  if (nastran) {
    AtomicFile f(*nastran);
    geometry::writeNastranPressure(f.stream(), structure, mapped, 1, title);
    f.commit();
  }
  if (vtu) {
    AtomicFile f(*vtu);
    geometry::writeVtuPressure(f.stream(), structure, mapped);
    f.commit();
  }
}

// The pressure at an instant of the run mapped onto the structural mesh (seaway loads --at).
int loadsAtInstant(const std::string& path, const std::vector<std::string>& sets,
                   const std::string& at, const std::optional<std::string>& nastran,
                   const std::optional<std::string>& vtu,
                   const std::optional<std::string>& structurePath) {
  const Case c = loadCase(path, sets);
  if (!nastran && !vtu)
    throw InputError("nothing to write: give --nastran FILE or --vtu FILE", "", 0, "--at");
  const std::vector<std::filesystem::path> inputs = {path, c.ship.hull.file,
                                                     structurePath.value_or("")};
  refuseExportPaths(nastran, vtu, inputs);
  if (c.hydro.level != HydroLevel::kBodyNonlinearFk)
    throw InputError(
        "the pressure at an instant is taken on the instantaneous wetted hull: set "
        "hydrodynamics.level: body-nonlinear-fk",
        c.path, 0, "hydrodynamics.level");
  const double dt = c.simulation.dt;
  // The instant: a time, or the recorded row of the largest |COLUMN|.
  double tAt = 0.0;
  std::string why;
  if (at.rfind("max:", 0) == 0) {
    const std::string column = at.substr(4);
    build::Run first(c);
    const std::vector<std::string> columns = first.columns();
    if (std::find(columns.begin(), columns.end(), column) == columns.end())
      throw InputError("the run records no column '" + column +
                           "' (the columns of its timeseries.csv; loads need loads.time_series)",
                       "", 0, "--at");
    build::MemoryRecorder rec;
    const build::RunSummary sum = first.execute(rec);
    if (sum.reason != build::StopReason::kCompleted)
      std::cerr << "seaway loads: the run stopped at " << sum.simulatedTime << " s: " << sum.message
                << "\n";
    const std::vector<double> t = rec.series("time_s"), v = rec.series(column);
    double largest = -1.0;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (std::abs(v[i]) > largest) {
        largest = std::abs(v[i]);
        tAt = t[i];
      }
    std::ostringstream o;
    o << "the largest |" << column << "|, " << largest;
    why = o.str();
  } else {
    std::ostringstream o;
    o << "takes a time within the run (0 to " << c.simulation.duration << " s) or max:COLUMN, not '"
      << at << "'";
    const std::string message = o.str();
    try {
      tAt = parseQuantity(at, Quantity::kTime);
    } catch (const InputError&) {
      throw InputError(message, "", 0, "--at");
    }
    if (!(tAt >= 0.0) || tAt > c.simulation.duration + 1e-9)
      throw InputError(message, "", 0, "--at");
  }
  build::Run run(c);
  std::unique_ptr<build::HullPressureParts> parts;
  if (c.hydro.radiation.source == RadiationSource::kBem && c.ship.speed == 0.0)
    parts = std::make_unique<build::HullPressureParts>(run);
  bool ok = true;
  while (ok && run.state().t < tAt - 0.5 * dt)
    ok = run.simulator().step(run.state(), dt).ok;
  const build::InstantPressure p = build::instantPressure(run, parts.get());
  const geometry::Mesh structure =
      structurePath ? geometry::importMesh(*structurePath) : build::caseHull(c);
  const geometry::MappedPressure mapped = geometry::mapPressure(structure, p.field);
  const system::Model& m = run.simulator().model();
  const double weight = m.body.mass * m.g;
  const double length = m.hull.bounds().extent().x();
  const double forceError = (mapped.force - p.force).norm() / weight;
  const double momentError = (mapped.moment - p.moment).norm() / (weight * length);
  std::ostringstream title;
  title << c.name << ": t = " << p.t << " s" << (why.empty() ? "" : " (" + why + ")")
        << (parts ? ", hydrostatic, Froude-Krylov, radiation and diffraction pressure"
                  : ", hydrostatic and Froude-Krylov pressure");
  writeExport(nastran, vtu, structure, mapped, title.str());
  std::cout << std::setprecision(6) << "seaway loads: " << title.str()
            << (ok ? "" : " (the run stopped early)") << "\n"
            << "  hull resultant (body axes, kN): force (" << p.force.x() / 1e3 << ", "
            << p.force.y() / 1e3 << ", " << p.force.z() / 1e3 << "); of it radiation ("
            << p.radiation[0] / 1e3 << ", " << p.radiation[1] / 1e3 << ", " << p.radiation[2] / 1e3
            << "), diffraction (" << p.diffraction[0] / 1e3 << ", " << p.diffraction[1] / 1e3
            << ", " << p.diffraction[2] / 1e3 << ")\n"
            << "  balance of the mapped pressure (" << structure.faceCount() << " elements): force "
            << 100.0 * forceError << " % of the weight, moment " << 100.0 * momentError
            << " % of weight x length, from the hull's resultant\n";
  if (forceError > 0.005 || momentError > 0.005)
    std::cout << "  warning: the mapped load is not the hull's: does the structural mesh cover "
                 "the wetted hull, in the hull's body frame and metres?\n";
  for (const std::string& file : {nastran.value_or(""), vtu.value_or("")})
    if (!file.empty())
      std::cout << "wrote " << file << "\n";
  return 0;
}

int runLoads(Args& args) {
  const std::string path = args.positional(0, "case file");
  const std::vector<std::string> sets = args.values("set");
  const std::optional<std::string> waveText = args.value("wave");
  const std::optional<std::string> csv = args.value("csv");
  const bool json = args.flag("json");
  const std::optional<std::string> nastran = args.value("nastran");
  const std::optional<std::string> vtu = args.value("vtu");
  const std::optional<std::string> structurePath = args.value("structure");
  const std::optional<std::string> at = args.value("at");
  args.finish();
  if (at) {
    if (waveText)
      throw InputError("--wave is the static wave's; --at takes an instant of the run", "", 0,
                       "--wave");
    if (csv || json)
      throw InputError("--at writes the pressure (--nastran, --vtu), not the static loads", "", 0,
                       csv ? "--csv" : "--json");
    return loadsAtInstant(path, sets, *at, nastran, vtu, structurePath);
  }
  geometry::StaticWave wave{1.0, 0.0, 0.0};
  if (waveText)
    wave = parseStaticWave(*waveText, "--wave");
  const Case c = loadCase(path, sets);
  const LoadsSpec& spec = build::loadsSpec(c);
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
    refuseExportPaths(nastran, vtu, inputs);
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
    std::ostringstream title;
    title << c.name << ": " << (wave.height > 0.0 ? "static wave" : "still water") << ", draft "
          << r.position.draft << " m, trim " << rad2deg(r.position.trim) << " deg";
    writeExport(nastran, vtu, structure, mapped, title.str());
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
