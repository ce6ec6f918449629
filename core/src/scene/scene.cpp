#include "seaway/scene/scene.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "seaway/error.h"

namespace seaway::scene {

namespace {

struct PresetName {
  CameraPreset preset;
  const char* name;
};

constexpr std::array<PresetName, 4> kPresetNames{{
    {CameraPreset::kThreeQuarter, "three-quarter"},
    {CameraPreset::kBeam, "beam"},
    {CameraPreset::kBow, "bow"},
    {CameraPreset::kUnderwater, "underwater"},
}};

// Grows box to hold p (the first point sets it).
void grow(geometry::BoundingBox& box, bool& first, const Vec3& p) {
  if (first) {
    box.min = p;
    box.max = p;
    first = false;
  } else {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
}

}  // namespace

std::size_t SceneMesh::triangleCount() const {
  std::size_t n = 0;
  for (const geometry::Face& f : faces)
    n += f.isQuad() ? 2 : 1;
  return n;
}

const char* cameraPresetName(CameraPreset preset) {
  for (const PresetName& p : kPresetNames) {
    if (p.preset == preset)
      return p.name;
  }
  return "three-quarter";
}

CameraPreset parseCameraPreset(std::string_view text) {
  for (const PresetName& p : kPresetNames) {
    if (text == p.name)
      return p.preset;
  }
  throw InputError("unknown view '" + std::string(text) +
                   "' (views: three-quarter, beam, bow, underwater)");
}

void addMarker(Scene& scene, const std::string& set, const Colour& colour, double size,
               const Vec3& point) {
  for (MarkerSet& existing : scene.markers) {
    if (existing.name == set) {
      existing.points.push_back(point);
      return;
    }
  }
  MarkerSet fresh;
  fresh.name = set;
  fresh.size = size;
  fresh.colour = colour;
  fresh.points.push_back(point);
  scene.markers.push_back(std::move(fresh));
}

void validate(const SceneMesh& mesh) {
  const std::string where = mesh.name.empty() ? "scene mesh" : "scene mesh '" + mesh.name + "'";
  const int n = static_cast<int>(mesh.vertices.size());
  // Faces: 3 or 4 valid indices.
  for (const geometry::Face& f : mesh.faces) {
    if (f.v[0] < 0 || f.v[1] < 0 || f.v[2] < 0) {
      throw InputError(where + ": a face has fewer than 3 vertices");
    }
    for (int k = 0; k < f.size(); ++k) {
      if (f.v[static_cast<std::size_t>(k)] >= n) {
        throw InputError(where + ": face vertex index " +
                         std::to_string(f.v[static_cast<std::size_t>(k)]) + " out of range (" +
                         std::to_string(n) + " vertices)");
      }
    }
  }
  // Vertices: finite.
  for (const Vec3& p : mesh.vertices) {
    if (!p.allFinite())
      throw InputError(where + ": a vertex is not finite");
  }
  // Scalar: one finite value per vertex or face.
  if (mesh.scalar.location != ScalarLocation::kNone) {
    const std::size_t expected =
        mesh.scalar.location == ScalarLocation::kVertex ? mesh.vertices.size() : mesh.faces.size();
    if (mesh.scalar.values.size() != expected) {
      throw InputError(where + ": scalar '" + mesh.scalar.name + "' has " +
                       std::to_string(mesh.scalar.values.size()) + " values, expected " +
                       std::to_string(expected));
    }
    for (double v : mesh.scalar.values) {
      if (!std::isfinite(v)) {
        throw InputError(where + ": scalar '" + mesh.scalar.name +
                         "' has a value that is not finite");
      }
    }
  }
  if (!(mesh.opacity >= 0.0 && mesh.opacity <= 1.0)) {
    throw InputError(where + ": opacity must be in [0, 1]");
  }
}

void validate(const Scene& scene) {
  for (const SceneMesh& m : scene.meshes)
    validate(m);
  for (const Label& l : scene.labels) {
    if (!l.at.allFinite())
      throw InputError("scene: the label '" + l.text + "' is not at a finite point");
  }
  if (scene.scalarRange && !(scene.scalarRange->max > scene.scalarRange->min)) {
    throw InputError("scene: the scalar range needs max > min");
  }
}

geometry::BoundingBox sceneBounds(const Scene& scene) {
  geometry::BoundingBox box;
  bool first = true;
  for (const SceneMesh& m : scene.meshes) {
    for (const Vec3& p : m.vertices)
      grow(box, first, p);
  }
  for (const LineSet& l : scene.lines) {
    for (const auto& line : l.polylines) {
      for (const Vec3& p : line)
        grow(box, first, p);
    }
  }
  for (const MarkerSet& s : scene.markers) {
    for (const Vec3& p : s.points)
      grow(box, first, p);
  }
  return box;
}

geometry::BoundingBox fitBounds(const Scene& scene) {
  if (scene.fitBox)
    return *scene.fitBox;
  geometry::BoundingBox box;
  bool first = true;
  for (const SceneMesh& m : scene.meshes) {
    if (m.role != MeshRole::kHull)
      continue;
    for (const Vec3& p : m.vertices)
      grow(box, first, p);
  }
  return first ? sceneBounds(scene) : box;
}

std::string colouredScalar(const Scene& scene) {
  if (scene.colourBy)
    return *scene.colourBy;
  for (const SceneMesh& m : scene.meshes) {
    if (!m.scalar.empty())
      return m.scalar.name;
  }
  return {};
}

std::string colouredScalarUnit(const Scene& scene) {
  const std::string name = colouredScalar(scene);
  for (const SceneMesh& m : scene.meshes) {
    if (!m.scalar.empty() && m.scalar.name == name)
      return m.scalar.unit;
  }
  return {};
}

namespace {

// The min and max of the coloured scalar over all meshes, widened when they are equal.
std::optional<ScalarRange> dataRange(const Scene& scene) {
  const std::string name = colouredScalar(scene);
  if (name.empty())
    return std::nullopt;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const SceneMesh& m : scene.meshes) {
    if (m.scalar.empty() || m.scalar.name != name)
      continue;
    for (double v : m.scalar.values) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (lo > hi)
    return std::nullopt;
  // A constant field still needs a range to map through.
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(hi))) {
    const double pad = std::max(1.0, std::abs(hi)) * 0.5;
    lo -= pad;
    hi += pad;
  }
  return ScalarRange{lo, hi};
}

}  // namespace

ColourMap effectiveColourMap(const Scene& scene) {
  if (scene.colourMap != ColourMap::kAuto)
    return scene.colourMap;
  const auto range = scene.scalarRange ? scene.scalarRange : dataRange(scene);
  if (range && range->min < 0.0 && range->max > 0.0)
    return ColourMap::kDiverging;
  return ColourMap::kViridis;
}

std::optional<ScalarRange> effectiveScalarRange(const Scene& scene) {
  if (colouredScalar(scene).empty())
    return std::nullopt;
  if (scene.scalarRange)
    return scene.scalarRange;
  auto range = dataRange(scene);
  // A diverging map is centred on zero.
  if (range && effectiveColourMap(scene) == ColourMap::kDiverging) {
    const double m = std::max(std::abs(range->min), std::abs(range->max));
    range = ScalarRange{-m, m};
  }
  return range;
}

}  // namespace seaway::scene
