// The `appendages` section (doc/case-file.md), and the registry of the
// appendages' roles and keys (case/appendage_types.h) the parser reads them by.

#include <algorithm>
#include <cmath>
#include <string>

#include "case_sections.h"
#include "seaway/case/appendage_types.h"

namespace seaway::casefile {
namespace {

// `servo: {time_constant, rate, max_angle}`.
ServoSpec parseServo(const YamlReader& r, ServoSpec s) {
  r.allowKeys(keyNamesOf({}, appendageServoKeys()));
  if (r.has("time_constant"))
    s.timeConstant = r["time_constant"].positive(Quantity::kTime);
  if (r.has("rate"))
    s.rateMax = r["rate"].positive(Quantity::kAngularRate);
  if (r.has("max_angle"))
    s.maxAngle = r["max_angle"].positive(Quantity::kAngle);
  return s;
}

// `lift: {model: low-aspect-ratio | table | vortex-lattice | ideal-force, ...}`.
void parseLift(const YamlReader& r, LiftingSurfaceSpec& s) {
  r.allowKeys(keyNamesOf({}, appendageLiftKeys()));
  if (r.has("model")) {
    const int m = r["model"].choice({"low-aspect-ratio", "table", "vortex-lattice", "ideal-force"});
    const LiftModelKind kinds[] = {LiftModelKind::kLowAspectRatio, LiftModelKind::kTable,
                                   LiftModelKind::kVortexLattice, LiftModelKind::kIdealForce};
    s.model = kinds[m];
  }
  if (s.model == LiftModelKind::kVortexLattice) {
    if (r.has("spanwise"))
      s.latticeSpanwise = r["spanwise"].integer(1, 100);
    if (r.has("chordwise"))
      s.latticeChordwise = r["chordwise"].integer(1, 40);
    if (r.has("wake_rows"))
      s.latticeWakeRows = r["wake_rows"].integer(1, 2000);
    if (r.has("reference_speed"))
      s.latticeReferenceSpeed = r["reference_speed"].positive(Quantity::kSpeed);
    if (r.has("root"))
      s.latticeRootWall = r["root"].choice({"wall", "free"}) == 0;
  } else {
    for (const char* key : {"spanwise", "chordwise", "wake_rows", "reference_speed", "root"}) {
      if (r.has(key))
        throw r[key].error("read only with model: vortex-lattice");
    }
  }
  if (r.has("stall_angle"))
    s.stallAngle = r["stall_angle"].positive(Quantity::kAngle);
  if (r.has("cross_flow_drag"))
    s.crossFlowDrag = r["cross_flow_drag"].nonNegative(Quantity::kDimensionless);
  if (r.has("zero_lift_drag"))
    s.zeroLiftDrag = r["zero_lift_drag"].nonNegative(Quantity::kDimensionless);
  if (r.has("section_efficiency"))
    s.sectionEfficiency = r["section_efficiency"].positive(Quantity::kDimensionless);
  if (s.model == LiftModelKind::kTable) {
    // Rows [angle, C_L, C_D], angles ascending.
    const YamlReader t = r["table"];
    if (!t.isSequence() || t.size() < 2)
      throw t.error("expected at least two rows [angle, C_L, C_D]");
    for (std::size_t i = 0; i < t.size(); ++i) {
      const YamlReader row = t.at(i);
      if (!row.isSequence() || row.size() != 3)
        throw row.error("expected a row [angle, C_L, C_D]");
      const double a = row.at(0).quantity(Quantity::kAngle);
      if (!s.table.alpha.empty() && !(a > s.table.alpha.back()))
        throw row.error("the angles of a lift table must be ascending");
      s.table.alpha.push_back(a);
      s.table.cl.push_back(row.at(1).quantity(Quantity::kDimensionless));
      s.table.cd.push_back(row.at(2).nonNegative(Quantity::kDimensionless));
    }
  } else if (r.has("table")) {
    throw r["table"].error("a table is read only with model: table");
  }
}

LiftingSurfaceSpec parseSurface(const YamlReader& r) {
  r.requireMap();
  r.allowKeys(keyNamesOf({}, appendageKeys()));
  LiftingSurfaceSpec s;
  s.name = r["name"].text();
  if (s.name.empty() || s.name.find_first_of(" ,.\t") != std::string::npos)
    throw r["name"].error(
        "a name without spaces, commas or dots is needed (it names output columns and the "
        "command channel <name>.angle)");
  std::vector<std::string> roles;
  for (const AppendageType* t : appendageTypes())
    roles.push_back(t->role);
  s.role = appendageTypes()[static_cast<std::size_t>(r["role"].choice(roles))]->kind;
  s.position = r["position"].vec3(Quantity::kLength);
  if (r.has("dihedral"))
    s.dihedral = r["dihedral"].quantity(Quantity::kAngle);
  s.span = r["span"].positive(Quantity::kLength);
  s.rootChord = r["root_chord"].positive(Quantity::kLength);
  s.tipChord = r.has("tip_chord") ? r["tip_chord"].nonNegative(Quantity::kLength) : s.rootChord;
  if (r.has("sweep")) {
    s.sweep = r["sweep"].quantity(Quantity::kAngle);
    if (std::abs(s.sweep) >= deg2rad(80.0))
      throw r["sweep"].error("sweep must be below 80 deg");
  }
  if (r.has("mirrored"))
    s.mirrored = r["mirrored"].boolean();
  if (r.has("aspect_ratio"))
    s.aspectRatio = r["aspect_ratio"].positive(Quantity::kDimensionless);
  if (r.has("lift"))
    parseLift(r["lift"], s);
  if (s.model == LiftModelKind::kIdealForce && s.role != SurfaceRole::kFin)
    throw r["lift"]["model"].error("an ideal-force surface is a fin (role: fin)");
  if (r.has("servo")) {
    if (s.role == SurfaceRole::kKeel)
      throw r["servo"].error("a keel has no servo");
    s.servo = parseServo(r["servo"], s.servo);
  }
  if (r.has("angle")) {
    s.fixedAngle = r["angle"].quantity(Quantity::kAngle);
    if (s.role != SurfaceRole::kKeel && std::abs(s.fixedAngle) > s.servo.maxAngle)
      throw r["angle"].error("angle beyond the servo's max_angle");
  }
  return s;
}

}  // namespace

void parseAppendages(const YamlReader& root, Case& c) {
  AppendagesSpec& a = c.appendages;
  if (auto list = root.optional("appendages")) {
    if (!list->isSequence())
      throw list->error("expected a list of appendages");
    for (std::size_t i = 0; i < list->size(); ++i) {
      const YamlReader item = list->at(i);
      a.surfaces.push_back(parseSurface(item));
      for (std::size_t j = 0; j + 1 < a.surfaces.size(); ++j) {
        if (a.surfaces[j].name == a.surfaces.back().name)
          throw item["name"].error("appendage names must be unique");
      }
    }
  }
}

}  // namespace seaway::casefile

namespace seaway {
namespace {

// A placed surface entry: named <name><index>, at `at` with the dihedral (deg), span and
// chords; `tip` 0 leaves the tip chord out (the root's), `mirrored` adds its twin at -y.
struct PlacedSurface {
  const char* name;
  const char* role;
  double dihedral, span, root, tip;
  bool mirrored;
};

PlacedEntry placedSurface(const PlaceContext& c, const Vec3& at, const PlacedSurface& s) {
  std::string yaml =
      std::string("{name: ") + s.name + std::to_string(c.index) + ", role: " + s.role +
      ", position: " + placedPoint(at) + ", dihedral: " + placedNumber(s.dihedral) +
      " deg, span: " + placedMetres(s.span) + ", root_chord: " + placedMetres(s.root);
  if (s.tip > 0.0)
    yaml += ", tip_chord: " + placedMetres(s.tip);
  yaml += s.mirrored ? ", mirrored: true}" : "}";
  return {yaml, at};
}

// The picked point on the hull's side (y >= 0), where a pair's first surface goes.
Vec3 onSide(const Vec3& p) {
  return Vec3(p.x(), std::abs(p.y()), p.z());
}

const AppendageType& finType() {
  static const AppendageType t{
      "fin", SurfaceRole::kFin, SEAWAY_TRANSLATABLE("Components", "&Fin pair"),
      [](const PlaceContext& c) {
        const AppendageSizes z = appendageSizes(c.length, c.beam, c.draft);
        return placedSurface(c, onSide(c.picked),
                             {"fin", "fin", 0.0, z.finSpan, z.finRootChord, z.finTipChord, true});
      }};
  return t;
}

const AppendageType& rudderType() {
  static const AppendageType t{
      "rudder", SurfaceRole::kRudder, SEAWAY_TRANSLATABLE("Components", "&Rudder"),
      [](const PlaceContext& c) {
        const AppendageSizes z = appendageSizes(c.length, c.beam, c.draft);
        // On the centre plane.
        return placedSurface(
            c, Vec3(c.picked.x(), 0.0, c.picked.z()),
            {"rudder", "rudder", 90.0, z.rudderSpan, z.rudderRootChord, z.rudderTipChord, false});
      }};
  return t;
}

const AppendageType& keelType() {
  static const AppendageType t{
      "keel", SurfaceRole::kKeel, SEAWAY_TRANSLATABLE("Components", "&Bilge keels"),
      [](const PlaceContext& c) {
        const AppendageSizes z = appendageSizes(c.length, c.beam, c.draft);
        return placedSurface(c, onSide(c.picked),
                             {"bilge_keel", "keel", 45.0, z.keelSpan, z.keelLength, 0.0, true});
      }};
  return t;
}

}  // namespace

const std::vector<const AppendageType*>& appendageTypes() {
  static const std::vector<const AppendageType*> types = {&finType(), &rudderType(), &keelType()};
  return types;
}

const AppendageType* findAppendageType(const std::string& role) {
  for (const AppendageType* t : appendageTypes())
    if (t->role == role)
      return t;
  return nullptr;
}

const std::vector<ComponentKey>& appendageKeys() {
  static const std::vector<ComponentKey> keys = {
      {"name", std::nullopt, "unique, no spaces (names the output columns)", "required"},
      {"role", std::nullopt,
       "rudder (autopilot and rudder roll commands), fin (fin laws) or keel (fixed, no servo)",
       "required"},
      {"position", Quantity::kLength, "quarter-chord point of the root chord in B, [x, y, z]",
       "required"},
      {"dihedral", Quantity::kAngle, "angle of the span below the outboard horizontal", "0"},
      {"span", Quantity::kLength, "of the surface", "required"},
      {"root_chord", Quantity::kLength, "at the root", "required"},
      {"tip_chord", Quantity::kLength, "at the tip", "root_chord"},
      {"sweep", Quantity::kAngle, "quarter-chord sweep (below 80 deg)", "0"},
      {"mirrored", std::nullopt, "also a surface at -y with the mirrored span", "false"},
      {"aspect_ratio", Quantity::kDimensionless, "effective aspect ratio", "span^2 / area"},
      {"lift", std::nullopt, "the lift model and its settings (a map)", "low-aspect-ratio"},
      {"angle", Quantity::kAngle, "fixed deflection when no law commands the surface", "0"},
      {"servo", std::nullopt, "the servo's time constant, rate and angle limits (a map)",
       "0.5 s, 5 deg/s, 35 deg"},
  };
  return keys;
}

const std::vector<ComponentKey>& appendageLiftKeys() {
  static const std::vector<ComponentKey> keys = {
      {"model", std::nullopt, "low-aspect-ratio, table, vortex-lattice or ideal-force",
       "low-aspect-ratio"},
      {"stall_angle", Quantity::kAngle, "where the lift blends to a flat plate's", "25 deg"},
      {"cross_flow_drag", Quantity::kDimensionless, "Hoerner's cross-flow drag coefficient", "0.9"},
      {"zero_lift_drag", Quantity::kDimensionless, "drag coefficient at zero lift", "0.01"},
      {"section_efficiency", Quantity::kDimensionless, "of the lift slope", "0.95"},
      {"table", std::nullopt, "rows [angle, C_L, C_D], ascending angles (model: table)",
       "required with table"},
      {"spanwise", std::nullopt, "lattice panels along the span (1-100, vortex-lattice)", "8"},
      {"chordwise", std::nullopt, "lattice panels along the chord (1-40, vortex-lattice)", "4"},
      {"wake_rows", std::nullopt, "rows of the frozen wake (1-2000, vortex-lattice)", "40"},
      {"reference_speed", Quantity::kSpeed, "spaces the wake (vortex-lattice)", "ship.speed"},
      {"root", std::nullopt, "wall (mirrored in the root plane) or free (vortex-lattice)", "wall"},
  };
  return keys;
}

const std::vector<ComponentKey>& appendageServoKeys() {
  static const std::vector<ComponentKey> keys = {
      {"time_constant", Quantity::kTime, "of the first-order servo", "0.5 s"},
      {"rate", Quantity::kAngularRate, "largest deflection rate", "5 deg/s"},
      {"max_angle", Quantity::kAngle, "largest deflection", "35 deg"},
  };
  return keys;
}

std::optional<Quantity> appendageKeyQuantity(const std::vector<std::string>& path) {
  if (path.empty())
    return std::nullopt;
  if (path.size() == 1 ||
      (path.size() == 2 && path[0] == "position" && casefile::isListIndex(path[1])))
    return keyQuantity(appendageKeys(), path[0]);
  if (path.size() == 2 && path[0] == "lift")
    return keyQuantity(appendageLiftKeys(), path[1]);
  if (path.size() == 2 && path[0] == "servo")
    return keyQuantity(appendageServoKeys(), path[1]);
  return std::nullopt;
}

AppendageSizes appendageSizes(double length, double beam, double draft) {
  AppendageSizes s;
  if (!(length > 0.0 && beam > 0.0 && draft > 0.0))
    return s;
  const double l = length / 175.0, b = beam / 25.4, t = draft / 9.5;
  s.finSpan *= b;
  s.finRootChord *= l;
  s.finTipChord *= l;
  s.rudderSpan *= t;
  s.rudderRootChord *= l;
  s.rudderTipChord *= l;
  s.keelSpan *= b;
  s.keelLength *= l;
  return s;
}

}  // namespace seaway
