// seaway mesh: generate panel meshes, report on mesh files, convert them to the body frame.

#include <array>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "seaway/atomic_file.h"
#include "seaway/error.h"
#include "seaway/geometry/diagnosis.h"
#include "seaway/geometry/generators.h"
#include "seaway/geometry/hull_spec.h"
#include "seaway/geometry/mesh_io.h"
#include "seaway/json.h"
#include "seaway/units.h"

namespace seaway::cli {
namespace {

using geometry::Mesh;
using geometry::MeshDiagnosis;

const char* kHelp =
    "usage: seaway mesh generate KIND [parameters] [--panels N] --out FILE\n"
    "       seaway mesh info MESH [--scale S] [--axes X,Y,Z] [--json]\n"
    "       seaway mesh convert MESH OUT [--scale S] [--axes X,Y,Z] [--origin X,Y,Z] [--centre]\n"
    "                           [--draft T] [--weld TOL] [--repair]\n"
    "\n"
    "generate: a panel mesh in the body frame (x forward, y to port, z up, design waterline at\n"
    "  z = 0, origin midship on the centre plane), outward normals, closed unless stated.\n"
    "  KIND and parameters (values take units, '100 m'; bare numbers are metres):\n"
    "    box        --length L --beam B --draft T [--depth D]      (D defaults to 2 T)\n"
    "    sphere     --radius R                                     (centre at z = 0)\n"
    "    hemisphere --radius R                                     (the half below z = 0, open)\n"
    "    cylinder   --radius R --draft T [--freeboard F]           (vertical; F defaults to T)\n"
    "    hcylinder  --radius R --length L --draft T                (axis along x at z = R - T)\n"
    "    wigley     --length L --beam B --draft T [--depth D] [--coefficients a1,a2,a3]\n"
    "               (Journee 1992 family; a = 0,0,0 by default, 0.2,0,1 for Wigley I-III)\n"
    "    s175       [--depth D] (S175 containership from its offsets, T = 9.5 m; D extends\n"
    "               the sides wall-sided to D above the base line, real ship 15.4 m)\n"
    "  --panels N: about N panels below the waterline (default 2000, at least 8).\n"
    "  --out FILE: .stl (binary), .obj or .ply.\n"
    "info: panel and vertex counts, extents, watertightness, open edges and their loops,\n"
    "  non-manifold and inconsistently oriented edges, degenerate and duplicate faces, NaN or\n"
    "  Inf vertices, enclosed volume and its sign. MESH is a file (scaled by --scale, axes\n"
    "  mapped by --axes, e.g. x,-z,y) or a hull spec such as s175, box:100,20,5@4000.\n"
    "convert: reads MESH, maps it to the body frame and writes OUT: p = axes (scale p_file -\n"
    "  origin), origin in the file's scaled coordinates; --centre centres x and y, --draft T\n"
    "  puts the lowest point at z = -T, --weld TOL merges vertices closer than TOL, --repair\n"
    "  drops degenerate faces and makes the normals consistent and outward.\n";

// Reads a parameter of a generator: a length with units, required or with a default.
double length(Args& args, const std::string& name, std::optional<double> fallback = std::nullopt) {
  const auto v = args.number(name, static_cast<int>(Quantity::kLength));
  if (v)
    return *v;
  if (fallback)
    return *fallback;
  throw InputError("required option is missing", "", 0, "--" + name);
}

// Three comma-separated values, as lengths or plain numbers.
std::array<double, 3> triple(const std::string& text, const std::string& key, Quantity q) {
  const std::vector<double> v = parseQuantityList(text, static_cast<int>(q), "--" + key);
  if (v.size() != 3) {
    throw InputError("expected three comma-separated values, got '" + text + "'", "", 0,
                     "--" + key);
  }
  return {v[0], v[1], v[2]};
}

// Faces with every vertex at or below z = 0.
int facesBelowWaterline(const Mesh& m) {
  int n = 0;
  for (const geometry::Face& f : m.faces()) {
    bool below = true;
    for (int k = 0; k < f.size(); ++k)
      below = below && m.vertices()[f.v[k]].z() <= 1e-9;
    n += below ? 1 : 0;
  }
  return n;
}

// seaway mesh generate KIND ...: builds the mesh and writes it.
int generate(Args& args) {
  const std::string kind =
      args.positional(1, "mesh kind (box, sphere, hemisphere, cylinder, hcylinder, wigley, s175)");
  const double panelValue = args.number("panels").value_or(geometry::kDefaultPanels);
  if (!(std::abs(panelValue) <= geometry::kMaxPanels) || panelValue != std::floor(panelValue)) {
    throw InputError("must be a whole number of at most " + std::to_string(geometry::kMaxPanels),
                     "", 0, "--panels");
  }
  const int panels = static_cast<int>(panelValue);
  const std::string out = args.required("out");
  Mesh mesh;
  try {
    if (kind == "box") {
      const double l = length(args, "length"), b = length(args, "beam"), t = length(args, "draft");
      const double d = length(args, "depth", 2.0 * t);
      args.finish();
      mesh = geometry::makeBox(l, b, t, d, panels);
    } else if (kind == "sphere" || kind == "hemisphere") {
      const double r = length(args, "radius");
      args.finish();
      mesh =
          kind == "sphere" ? geometry::makeSphere(r, panels) : geometry::makeHemisphere(r, panels);
    } else if (kind == "cylinder") {
      const double r = length(args, "radius"), t = length(args, "draft");
      const double f = length(args, "freeboard", t);
      args.finish();
      mesh = geometry::makeVerticalCylinder(r, t, f, panels);
    } else if (kind == "hcylinder") {
      const double r = length(args, "radius"), l = length(args, "length"),
                   t = length(args, "draft");
      args.finish();
      mesh = geometry::makeHorizontalCylinder(r, l, t, panels);
    } else if (kind == "wigley") {
      const double l = length(args, "length"), b = length(args, "beam"), t = length(args, "draft");
      const double d = length(args, "depth", 2.0 * t);
      const auto coefficients = args.value("coefficients");
      args.finish();
      const std::array<double, 3> a =
          coefficients ? triple(*coefficients, "coefficients", Quantity::kDimensionless)
                       : std::array<double, 3>{0.0, 0.0, 0.0};
      mesh = geometry::makeWigley(l, b, t, d, a, panels);
    } else if (kind == "s175") {
      const double depth = args.number("depth", static_cast<int>(Quantity::kLength)).value_or(0.0);
      args.finish();
      mesh = geometry::makeS175(panels, depth);
    } else {
      throw InputError(
          "unknown mesh kind '" + kind +
              "' (expected box, sphere, hemisphere, cylinder, hcylinder, wigley or s175)",
          "", 0, "mesh generate");
    }
  } catch (const InputError& e) {
    // Generator errors name the parameter: name the option instead.
    if (!e.key().empty() && e.key().rfind("--", 0) != 0 && e.key().find(' ') == std::string::npos) {
      throw InputError(e.detail(), "", 0, "--" + e.key());
    }
    throw;
  }
  geometry::writeMesh(mesh, out);
  const MeshDiagnosis d = geometry::diagnose(mesh);
  std::cout << "seaway mesh: wrote " << out << ": " << kind << ", " << d.faces << " panels ("
            << facesBelowWaterline(mesh) << " below the waterline), " << d.vertices
            << " vertices, volume " << std::setprecision(8)
            << (d.watertight ? d.signedVolume : d.openVolume) << " m3\n";
  return 0;
}

// The import options shared by info and convert.
geometry::ImportOptions importOptions(Args& args) {
  geometry::ImportOptions o;
  if (const auto s = args.number("scale"))
    o.scale = *s;
  if (const auto a = args.value("axes")) {
    try {
      o.axes = geometry::parseAxes(*a);
    } catch (const InputError& e) {
      throw InputError(e.detail(), "", 0, "--axes");
    }
  }
  return o;
}

// A JSON array of three numbers.
std::string jsonVector(const Vec3& v) {
  std::ostringstream s;
  s << std::setprecision(10) << '[' << v.x() << ", " << v.y() << ", " << v.z() << ']';
  return s.str();
}

// The diagnosis as one JSON object.
void printJson(const std::string& spec, const Mesh& m, const MeshDiagnosis& d) {
  const auto& b = d.bounds;
  std::cout << std::setprecision(10) << "{\n"
            << "  \"mesh\": " << jsonString(spec) << ",\n"
            << "  \"faces\": " << d.faces << ",\n"
            << "  \"triangles\": " << d.triangles << ",\n"
            << "  \"quads\": " << d.quads << ",\n"
            << "  \"faces_below_waterline\": " << facesBelowWaterline(m) << ",\n"
            << "  \"vertices\": " << d.vertices << ",\n"
            << "  \"edges\": " << d.edges << ",\n"
            << "  \"watertight\": " << (d.watertight ? "true" : "false") << ",\n"
            << "  \"open_edges\": " << d.boundaryEdges << ",\n"
            << "  \"open_edge_loops\": " << d.boundaryLoops << ",\n"
            << "  \"non_manifold_edges\": " << d.nonManifoldEdges << ",\n"
            << "  \"inconsistent_edges\": " << d.inconsistentEdges << ",\n"
            << "  \"degenerate_faces\": " << d.degenerateFaces << ",\n"
            << "  \"duplicate_faces\": " << d.duplicateFaces << ",\n"
            << "  \"non_finite_vertices\": " << d.nonFiniteVertices << ",\n"
            << "  \"unreferenced_vertices\": " << d.unreferencedVertices << ",\n"
            << "  \"components\": " << d.components << ",\n"
            << "  \"signed_volume_m3\": " << d.signedVolume << ",\n"
            << "  \"open_volume_m3\": " << d.openVolume << ",\n"
            << "  \"area_m2\": " << d.area << ",\n"
            << "  \"bounds_min\": " << jsonVector(b.min) << ",\n"
            << "  \"bounds_max\": " << jsonVector(b.max) << ",\n"
            << "  \"extent\": " << jsonVector(b.extent()) << "\n"
            << "}\n";
}

// The diagnosis as aligned text lines.
void printText(const std::string& spec, const Mesh& m, const MeshDiagnosis& d) {
  const auto& b = d.bounds;
  const double volume = d.watertight ? d.signedVolume : d.openVolume;
  std::cout << std::setprecision(6) << "mesh          " << spec << "\n"
            << "panels        " << d.faces << " (" << d.triangles << " triangles, " << d.quads
            << " quads), " << facesBelowWaterline(m) << " below z = 0\n"
            << "vertices      " << d.vertices << " (" << d.unreferencedVertices
            << " unreferenced)\n"
            << "extents       x " << b.min.x() << " .. " << b.max.x() << ", y " << b.min.y()
            << " .. " << b.max.y() << ", z " << b.min.z() << " .. " << b.max.z() << " m\n"
            << "size          " << b.extent().x() << " x " << b.extent().y() << " x "
            << b.extent().z() << " m\n"
            << "watertight    " << (d.watertight ? "yes" : "no") << "\n"
            << "open edges    " << d.boundaryEdges << " in " << d.boundaryLoops << " loops\n"
            << "non-manifold  " << d.nonManifoldEdges << " edges\n"
            << "orientation   " << d.inconsistentEdges << " inconsistent edges; normals "
            << (volume > 0.0   ? "outward"
                : volume < 0.0 ? "inward"
                               : "undetermined")
            << "\n"
            << "volume        " << volume << " m3"
            << (d.watertight
                    ? ""
                    : " (flux of (0,0,z - ztop): an open mesh, assuming openings at the top)")
            << "\n"
            << "degenerate    " << d.degenerateFaces << " faces\n"
            << "duplicates    " << d.duplicateFaces << " faces\n"
            << "NaN/Inf       " << d.nonFiniteVertices << " vertices\n"
            << "components    " << d.components << "\n"
            << "area          " << d.area << " m2\n";
}

// seaway mesh info MESH: loads and diagnoses a mesh file or hull spec.
int info(Args& args) {
  const std::string spec = args.positional(1, "mesh file or hull spec");
  const bool json = args.flag("json");
  const geometry::ImportOptions o = importOptions(args);
  args.finish();
  const Mesh m = geometry::loadHull(spec, o);
  const MeshDiagnosis d = geometry::diagnose(m);
  if (json) {
    printJson(spec, m, d);
  } else {
    printText(spec, m, d);
  }
  return 0;
}

// seaway mesh convert MESH OUT: maps a mesh to the body frame, repairs it, writes it.
int convert(Args& args) {
  const std::string in = args.positional(1, "input mesh");
  const std::string out = args.positional(2, "output mesh");
  geometry::ImportOptions o = importOptions(args);
  if (const auto origin = args.value("origin")) {
    const auto p = triple(*origin, "origin", Quantity::kLength);
    o.origin = Vec3(p[0], p[1], p[2]);
  }
  o.centreXY = args.flag("centre");
  o.draft = args.number("draft", static_cast<int>(Quantity::kLength));
  const auto weld = args.number("weld", static_cast<int>(Quantity::kLength));
  const bool repair = args.flag("repair");
  args.finish();
  refuseOverwritingInput(out, {in}, "output mesh");
  if (o.draft && !(*o.draft >= 0.0))
    throw InputError("must be zero or positive", "", 0, "--draft");
  if (weld && !(*weld >= 0.0))
    throw InputError("must be zero or positive", "", 0, "--weld");
  Mesh m = geometry::loadHull(in, o);
  std::size_t merged = 0, removed = 0, flipped = 0;
  if (weld)
    merged = geometry::mergeVertices(m, *weld);
  if (repair) {
    removed = geometry::removeDegenerate(m);
    geometry::removeUnreferencedVertices(m);
    flipped = geometry::repairOrientation(m).flippedFaces;
  }
  geometry::writeMesh(m, out);
  const MeshDiagnosis d = geometry::diagnose(m);
  std::cout << "seaway mesh: wrote " << out << ": " << d.faces << " panels, " << d.vertices
            << " vertices (" << merged << " merged, " << removed << " degenerate faces removed, "
            << flipped << " faces flipped); " << (d.watertight ? "watertight" : "not watertight")
            << "\n";
  return 0;
}

// Dispatches the verb.
int mesh(Args& args) {
  const std::string verb = args.positional(0, "verb (generate, info or convert)");
  if (verb == "generate")
    return generate(args);
  if (verb == "info")
    return info(args);
  if (verb == "convert")
    return convert(args);
  throw InputError("unknown verb '" + verb + "' (expected generate, info or convert)", "", 0,
                   "mesh");
}

}  // namespace

SEAWAY_COMMAND(Command{"mesh", "generate panel meshes, report on and convert mesh files", kHelp,
                       mesh});

}  // namespace seaway::cli
