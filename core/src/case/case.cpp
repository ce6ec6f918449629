#include "seaway/case/case.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../common/text_fields.h"
#include "case_sections.h"
#include "case_waves.h"
#include "seaway/case/case_keys.h"
#include "yaml_reader.h"

namespace seaway {

using casefile::YamlReader;

namespace {

// The case name names the output folder out/NAME and goes into summary.json: one file name
// (no folder parts), valid UTF-8, no control characters.
void checkCaseName(const std::string& name, const YamlReader& at) {
  if (name.empty() || name == "." || name == ".." || name.find_first_of("/\\") != std::string::npos)
    throw at.error("the case name must be a file name, without folders ('" + name + "')");
  for (std::size_t i = 0; i < name.size();) {
    const auto c = static_cast<unsigned char>(name[i]);
    int n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + static_cast<std::size_t>(n) > name.size())
      throw at.error("the case name is not valid UTF-8");
    for (int k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(name[i + static_cast<std::size_t>(k)]) >> 6) != 0x2)
        throw at.error("the case name is not valid UTF-8");
    if (c < 0x20 || c == 0x7F)
      throw at.error("the case name holds a control character");
    i += static_cast<std::size_t>(n);
  }
}

const std::optional<Quantity> kNone = std::nullopt;
constexpr Quantity kLen = Quantity::kLength;

}  // namespace

namespace casefile {

const std::vector<CaseMap>& mainCaseMaps() {
  static const std::vector<CaseMap> maps = {
      {"",
       {{"name", kNone, "names the output folder out/NAME and goes into summary.json",
         "the file's name"},
        {"ship", kNone, "the hull, its mass, speed and course (a map)", "required"},
        {"waves", kNone, "calm or a wave field (a map with a type)", "calm"},
        {"hydrodynamics", kNone, "the hydrodynamic level, water, radiation (a map)", "LAMP-2"},
        {"simulation", kNone, "duration, time step, integrator (a map)", "100 s, 0.05 s, rk4"},
        {"output", kNone, "what is recorded (a map)", "every 0.1 s"},
        {"appendages", kNone, "rudders, fins and bilge keels (a list)", "none"},
        {"control", kNone, "the control laws (a list, or the shorthand map)", "none"},
        {"sensors", kNone, "sensors with lag, noise and sampling (a list)", "none"},
        {"devices", kNone, "tanks, moving masses and other devices (a list)", "none"}}},
      {"ship",
       {{"hull", kNone, "a generator spec, or {generate, panels} or {file, scale, axes, origin}",
         "required"},
        {"draft", kLen, "at the body origin from the baseline", "the mesh's waterline"},
        {"mass", Quantity::kMass, "displacement mass", "the displacement at draft"},
        {"kg", kLen, "centre of gravity above the baseline", "required unless cog"},
        {"cog", kLen, "centre of gravity [x, y, z] in the body frame", "from kg, lcg"},
        {"lcg", kLen, "longitudinal centre of gravity from the body origin", "the LCB"},
        {"gyradius", kLen, "[kxx, kyy, kzz] about the centre of gravity", "required"},
        {"speed", Quantity::kSpeed, "steady forward speed along the course", "0"},
        {"heading", Quantity::kAngle, "initial course in the earth frame", "0"},
        {"initial", kNone, "offsets and velocities at t = 0 (a map)", "all 0"}}},
      {"ship.hull",
       {{"file", kNone, "a mesh file, relative to the case file", "file or generate"},
        {"generate", kNone, "a generator spec (seaway mesh generate --help)", "file or generate"},
        {"scale", Quantity::kDimensionless, "of the file's coordinates", "1"},
        {"axes", kNone, "file axes to body axes (\"-x,y,z\")", "x,y,z"},
        {"origin", kLen, "the point of the scaled file that becomes the body origin", "0, 0, 0"},
        {"panels", kNone, "panel count of a generated hull (8-2000000)", "the generator's"}}},
      {"ship.initial",
       {{"surge", kLen, "offset along x", "0"},
        {"sway", kLen, "offset along y", "0"},
        {"heave", kLen, "offset along z", "0"},
        {"roll", Quantity::kAngle, "offset", "0"},
        {"pitch", Quantity::kAngle, "offset", "0"},
        {"yaw", Quantity::kAngle, "offset", "0"},
        {"u", Quantity::kSpeed, "velocity along x of the body", "0"},
        {"v", Quantity::kSpeed, "velocity along y of the body", "0"},
        {"w", Quantity::kSpeed, "velocity along z of the body", "0"},
        {"p", Quantity::kAngularRate, "roll rate", "0"},
        {"q", Quantity::kAngularRate, "pitch rate", "0"},
        {"r", Quantity::kAngularRate, "yaw rate", "0"}}},
      {"hydrodynamics",
       {{"level", kNone, "body-nonlinear-fk (LAMP-2) or body-linear (LAMP-1)", "body-nonlinear-fk"},
        {"rho", Quantity::kDensity, "water density", "1025 kg/m3"},
        {"g", Quantity::kAcceleration, "gravity", "9.81 m/s2"},
        {"added_mass", kNone, "constant 6x6 added mass (SI), {diagonal} or 6 rows", "zero"},
        {"damping", kNone, "constant 6x6 linear damping (SI), same forms", "zero"},
        {"radiation", kNone, "none, bem, or a map naming the coefficients' source", "none"},
        {"memory", Quantity::kTime, "truncation of the impulse responses", "automatic"},
        {"diffraction", kNone, "linear scattering excitation", "true with radiation"}}},
      {"hydrodynamics.added_mass", {{"diagonal", kNone, "the 6 diagonal values (SI)", "-"}}},
      {"hydrodynamics.damping", {{"diagonal", kNone, "the 6 diagonal values (SI)", "-"}}},
      {"hydrodynamics.radiation",
       {{"bem", kNone, "the panel method (a map of its frequencies, or empty)", "-"},
        {"wamit", kNone, "the prefix of WAMIT .1 and .3 files", "-"},
        {"length", kLen, "WAMIT's unit length (with wamit)", "1 m"},
        {"capytaine", kNone, "a Capytaine NetCDF file", "-"},
        {"bemio", kNone, "a BEMIO HDF5 file", "-"}}},
      {"hydrodynamics.radiation.bem",
       {{"omegas", Quantity::kAngularRate, "the frequencies, ascending", "from count"},
        {"omega_min", Quantity::kAngularRate, "lowest frequency", "automatic"},
        {"omega_max", Quantity::kAngularRate, "highest frequency", "six panels a wave"},
        {"count", kNone, "number of frequencies (3-400)", "40"},
        {"heading_step", Quantity::kAngle, "between the diffraction headings (<= 45 deg)",
         "15 deg"},
        {"lid", kNone, "a lid on the waterplane against irregular frequencies", "true"}}},
      {"simulation",
       {{"duration", Quantity::kTime, "simulated time", "100 s"},
        {"dt", Quantity::kTime, "time step", "0.05 s"},
        {"integrator", kNone, "rk4 or abm4", "rk4"},
        {"dofs", kNone, "all, or the list of free degrees of freedom", "all"},
        {"capsize_angle", Quantity::kAngle, "a roll beyond it ends the run", "170 deg"},
        {"wave_ramp", Quantity::kTime, "the incident waves grow from calm over it", "0"}}},
      {"output",
       {{"every", Quantity::kTime, "between recorded rows", "0.1 s"},
        {"points", kNone, "points of the ship to record, {name, position}", "none"}}},
      {"output.points.N",
       {{"name", kNone, "letters, digits and _ (names its columns)", "required"},
        {"position", kLen, "in the body frame", "required"}}},
  };
  return maps;
}

}  // namespace casefile

namespace {

const char* kDofWords[] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

HullSpec parseHull(const YamlReader& r) {
  HullSpec h;
  if (r.isScalar()) {
    h.generate = r.text();
    return h;
  }
  r.allowKeys(caseMapKeyNames("ship.hull"));
  if (r.has("file") == r.has("generate")) {
    throw r.error("give exactly one of 'file' or 'generate'");
  }
  if (r.has("file"))
    h.file = r["file"].text();
  if (r.has("generate"))
    h.generate = r["generate"].text();
  if (r.has("scale"))
    h.scale = r["scale"].positive(Quantity::kDimensionless);
  if (r.has("axes"))
    h.axes = r["axes"].text();
  if (r.has("origin"))
    h.origin = r["origin"].vec3(Quantity::kLength);
  if (r.has("panels"))
    h.panels = r["panels"].integer(8, 2000000);
  return h;
}

void parseShip(const YamlReader& r, Case& c) {
  r.allowKeys(caseMapKeyNames("ship"));
  ShipSpec& s = c.ship;
  s.hull = parseHull(r["hull"]);
  if (!s.hull.file.empty())
    s.hull.file = casefile::resolvePath(c.folder, s.hull.file);
  if (r.has("draft"))
    s.draft = r["draft"].positive(Quantity::kLength);
  if (r.has("mass"))
    s.mass = r["mass"].positive(Quantity::kMass);
  if (r.has("kg"))
    s.kg = r["kg"].quantity(Quantity::kLength);
  if (r.has("cog"))
    s.cog = r["cog"].vec3(Quantity::kLength);
  if (r.has("lcg"))
    s.lcg = r["lcg"].quantity(Quantity::kLength);
  if (!s.kg && !s.cog)
    throw r.error("give the centre of gravity: 'kg' or 'cog'");
  const YamlReader gy = r["gyradius"];
  s.gyradius = gy.vec3(Quantity::kLength);
  for (int i = 0; i < 3; ++i) {
    if (!(s.gyradius[i] > 0.0))
      throw gy.at(static_cast<std::size_t>(i)).error("must be positive");
  }
  if (r.has("speed"))
    s.speed = r["speed"].nonNegative(Quantity::kSpeed);
  if (r.has("heading"))
    s.heading = r["heading"].quantity(Quantity::kAngle);
  if (auto init = r.optional("initial")) {
    init->allowKeys(caseMapKeyNames("ship.initial"));
    const Quantity pos[6] = {Quantity::kLength, Quantity::kLength, Quantity::kLength,
                             Quantity::kAngle,  Quantity::kAngle,  Quantity::kAngle};
    const Quantity vel[6] = {Quantity::kSpeed,       Quantity::kSpeed,
                             Quantity::kSpeed,       Quantity::kAngularRate,
                             Quantity::kAngularRate, Quantity::kAngularRate};
    const char* velWords[6] = {"u", "v", "w", "p", "q", "r"};
    for (int i = 0; i < 6; ++i) {
      s.initialOffset[i] = init->quantityOr(kDofWords[i], pos[i], 0.0);
      s.initialVelocity[i] = init->quantityOr(velWords[i], vel[i], 0.0);
    }
  }
}

// A 6x6 matrix given as {diagonal: [6 values]} or as 6 rows of 6 values (SI).
Mat6 parseMatrix6(const YamlReader& r) {
  Mat6 m = Mat6::Zero();
  if (r.isMap()) {
    r.allowKeys(caseMapKeyNames(r.path()));
    const auto d = r["diagonal"].quantities(Quantity::kDimensionless, 6);
    for (int i = 0; i < 6; ++i)
      m(i, i) = d[static_cast<std::size_t>(i)];
    return m;
  }
  if (!r.isSequence() || r.size() != 6)
    throw r.error("expected {diagonal: [6 values]} or 6 rows");
  for (std::size_t i = 0; i < 6; ++i) {
    const auto row = r.at(i).quantities(Quantity::kDimensionless, 6);
    for (std::size_t j = 0; j < 6; ++j)
      m(static_cast<int>(i), static_cast<int>(j)) = row[j];
  }
  return m;
}

// radiation: none | bem | {bem: {omegas | omega_min, omega_max, count, heading_step, lid}}
//            | {wamit: PREFIX, length: L} | {capytaine: FILE.nc} | {bemio: FILE.h5}
void parseRadiation(const YamlReader& r, Case& c) {
  RadiationSpec& rad = c.hydro.radiation;
  if (r.isScalar()) {
    rad.source = r.choice({"none", "bem"}) == 0 ? RadiationSource::kNone : RadiationSource::kBem;
    return;
  }
  r.requireMap();
  r.allowKeys(caseMapKeyNames("hydrodynamics.radiation"));
  const int sources =
      int(r.has("bem")) + int(r.has("wamit")) + int(r.has("capytaine")) + int(r.has("bemio"));
  if (sources != 1)
    throw r.error("give one of 'bem', 'wamit', 'capytaine' or 'bemio'");
  if (r.has("length") && !r.has("wamit"))
    throw r["length"].error("'length' belongs to 'wamit'");
  for (const char* key : {"capytaine", "bemio"}) {
    if (!r.has(key))
      continue;
    rad.source =
        std::string(key) == "capytaine" ? RadiationSource::kCapytaine : RadiationSource::kBemio;
    const std::string file = r[key].text();
    if (file.empty())
      throw r[key].error("expected a file name");
    rad.coefficientFile = casefile::resolvePath(c.folder, file);
    return;
  }
  if (r.has("wamit")) {
    rad.source = RadiationSource::kWamit;
    rad.wamitPrefix = casefile::resolvePath(c.folder, r["wamit"].text());
    if (r.has("length"))
      rad.wamitLength = r["length"].positive(Quantity::kLength);
    return;
  }
  rad.source = RadiationSource::kBem;
  const YamlReader b = r["bem"];
  if (b.isScalar() && b.text().empty())
    return;
  b.requireMap();
  b.allowKeys(caseMapKeyNames("hydrodynamics.radiation.bem"));
  if (b.has("omegas")) {
    const YamlReader w = b["omegas"];
    if (!w.isSequence() || w.size() < 3)
      throw w.error("expected a list of three or more frequencies");
    rad.omegas = w.quantities(Quantity::kAngularRate, w.size());
    for (std::size_t i = 0; i < rad.omegas.size(); ++i) {
      if (!(rad.omegas[i] > 0.0) || (i > 0 && !(rad.omegas[i] > rad.omegas[i - 1])))
        throw w.error("the frequencies must be positive and ascending");
    }
    if (b.has("omega_min") || b.has("omega_max") || b.has("count"))
      throw b.error("give 'omegas' or 'omega_min'/'omega_max'/'count', not both");
  }
  if (b.has("omega_min"))
    rad.omegaMin = b["omega_min"].positive(Quantity::kAngularRate);
  if (b.has("omega_max"))
    rad.omegaMax = b["omega_max"].positive(Quantity::kAngularRate);
  if (rad.omegaMax > 0.0 && rad.omegaMin >= rad.omegaMax)
    throw b["omega_min"].error("must be below omega_max");
  if (b.has("count"))
    rad.count = b["count"].integer(3, 400);
  if (b.has("heading_step")) {
    rad.headingStep = b["heading_step"].positive(Quantity::kAngle);
    if (rad.headingStep > deg2rad(45.0) + 1e-12)
      throw b["heading_step"].error("must be 45 deg or less");
  }
  if (b.has("lid"))
    rad.lid = b["lid"].boolean();
}

void parseHydro(const YamlReader& r, Case& c) {
  r.allowKeys(caseMapKeyNames("hydrodynamics"));
  if (r.has("level")) {
    c.hydro.level = r["level"].choice({"body-linear", "body-nonlinear-fk"}) == 0
                        ? HydroLevel::kBodyLinear
                        : HydroLevel::kBodyNonlinearFk;
  }
  if (r.has("rho"))
    c.hydro.rho = r["rho"].positive(Quantity::kDensity);
  if (r.has("g"))
    c.hydro.g = r["g"].positive(Quantity::kAcceleration);
  if (r.has("added_mass"))
    c.hydro.addedMass = parseMatrix6(r["added_mass"]);
  if (r.has("damping"))
    c.hydro.damping = parseMatrix6(r["damping"]);
  if (r.has("radiation"))
    parseRadiation(r["radiation"], c);
  if (r.has("memory"))
    c.hydro.radiation.memory = r["memory"].positive(Quantity::kTime);
  if (r.has("diffraction"))
    c.hydro.radiation.diffraction = r["diffraction"].boolean();
  if ((r.has("memory") || r.has("diffraction")) &&
      c.hydro.radiation.source == RadiationSource::kNone)
    throw r.error(
        "'memory' and 'diffraction' need 'radiation: bem' or 'radiation: {wamit | capytaine | "
        "bemio: ...}'");
}

void parseSimulation(const YamlReader& r, Case& c) {
  r.allowKeys(caseMapKeyNames("simulation"));
  SimulationSpec& s = c.simulation;
  if (r.has("duration"))
    s.duration = r["duration"].positive(Quantity::kTime);
  if (r.has("dt"))
    s.dt = r["dt"].positive(Quantity::kTime);
  if (r.has("integrator")) {
    s.integrator =
        r["integrator"].choice({"rk4", "abm4"}) == 0 ? IntegratorKind::kRk4 : IntegratorKind::kAbm4;
  }
  if (r.has("dofs")) {
    const YamlReader d = r["dofs"];
    s.freeDofs.fill(false);
    if (d.isScalar()) {
      if (d.text() != "all")
        throw d.error("expected 'all' or a list of surge, sway, ...");
      s.freeDofs.fill(true);
    } else {
      if (!d.isSequence())
        throw d.error("expected a list of degrees of freedom");
      for (std::size_t i = 0; i < d.size(); ++i) {
        const int k = d.at(i).choice({"surge", "sway", "heave", "roll", "pitch", "yaw"});
        s.freeDofs[static_cast<std::size_t>(k)] = true;
      }
    }
  }
  if (r.has("capsize_angle")) {
    s.divergenceAngle = r["capsize_angle"].positive(Quantity::kAngle);
  }
  if (r.has("wave_ramp"))
    s.waveRamp = r["wave_ramp"].nonNegative(Quantity::kTime);
  if (s.dt > s.duration)
    throw r["dt"].error("time step is longer than the duration");
}

void parseOutput(const YamlReader& r, Case& c) {
  r.allowKeys(caseMapKeyNames("output"));
  if (r.has("every"))
    c.output.every = r["every"].positive(Quantity::kTime);
  if (auto points = r.optional("points")) {
    if (!points->isSequence())
      throw points->error("a list of {name, position}");
    for (std::size_t i = 0; i < points->size(); ++i) {
      const YamlReader e = points->at(i);
      e.requireMap();
      e.allowKeys(caseMapKeyNames("output.points.N"));
      OutputPoint p;
      p.name = e["name"].text();
      const bool plain = !p.name.empty() && std::all_of(p.name.begin(), p.name.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
      });
      if (!plain)
        throw e["name"].error("a point's name is letters, digits and '_' (it names columns)");
      for (const OutputPoint& q : c.output.points) {
        if (q.name == p.name)
          throw e["name"].error("the point '" + p.name + "' is named twice");
      }
      p.position = e["position"].vec3(Quantity::kLength);
      c.output.points.push_back(p);
    }
  }
}

}  // namespace

Case parseCase(const std::string& yamlText, const std::string& path,
               const std::vector<std::string>& overrides) {
  YAML::Node root = casefile::parseYaml(yamlText, path);
  if (!root.IsMap())
    throw InputError("a case file is a mapping of sections (ship, waves, ...)", path, 1);
  for (const std::string& o : overrides)
    casefile::applyOverride(root, o, path);
  auto file = std::make_shared<const std::string>(path);
  const YamlReader r(root, "", file);
  r.allowKeys(caseMapKeyNames(""));
  Case c;
  c.path = path;
  c.folder = std::filesystem::path(path).parent_path().string();
  if (c.folder.empty())
    c.folder = ".";
  c.name = r.textOr("name", std::filesystem::path(path).stem().string());
  checkCaseName(c.name, r.has("name") ? r["name"] : r);
  parseShip(r["ship"], c);
  if (r.has("hydrodynamics"))
    parseHydro(r["hydrodynamics"], c);
  if (r.has("simulation"))
    parseSimulation(r["simulation"], c);
  if (r.has("output"))
    parseOutput(r["output"], c);
  if (r.has("waves"))
    c.waves = casefile::parseWaves(r["waves"], c);
  casefile::parseAppendages(r, c);
  casefile::parseControl(r, c);
  casefile::parseSensors(r, c);
  casefile::parseDevices(r, c);
  // The force-model sections, each parsed by its registered type (case/sections.h).
  for (const SectionType* t : sectionTypes())
    if (r.has(t->key))
      c.sections.push_back(t->parse(r[t->key]));
  if (c.output.every < c.simulation.dt)
    c.output.every = c.simulation.dt;
  // A step count the run can take: dt 1e-300 s (or a duration of 1e30 s) was "completed" in
  // no steps.
  const double steps = c.simulation.duration / c.simulation.dt;
  if (!(steps <= 1e9)) {
    std::ostringstream msg;
    msg << "duration / dt = " << steps
        << " steps: more than 1e9 (choose a larger dt or a shorter duration)";
    const bool dtGiven = r.has("simulation") && r["simulation"].has("dt");
    if (dtGiven)
      throw r["simulation"]["dt"].error(msg.str());
    throw InputError(msg.str(), path, 0, "simulation.duration");
  }
  if (steps < 1.0 && r.has("simulation") && r["simulation"].has("dt"))
    throw r["simulation"]["dt"].error("the time step is longer than the duration");
  return c;
}

Case loadCase(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string text = text::readFile(path, "cannot open the case file");
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError("the case file is empty", path);
  }
  return parseCase(text, path, overrides);
}

}  // namespace seaway
