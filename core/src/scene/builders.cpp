#include "seaway/scene/builders.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "seaway/error.h"

namespace seaway::scene {

namespace {

// Key of the undirected edge (a, b).
std::uint64_t edgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

// Appends a convex polygon (3 to 5 vertices) as faces: a triangle, a quad, or a quad and a
// triangle.
void emitPolygon(const std::vector<int>& poly, std::vector<geometry::Face>& faces) {
  if (poly.size() < 3)
    return;
  geometry::Face f;
  if (poly.size() == 3) {
    f.v = {poly[0], poly[1], poly[2], -1};
    faces.push_back(f);
  } else if (poly.size() == 4) {
    f.v = {poly[0], poly[1], poly[2], poly[3]};
    faces.push_back(f);
  } else {
    f.v = {poly[0], poly[1], poly[2], poly[3]};
    faces.push_back(f);
    for (std::size_t k = 3; k + 1 < poly.size(); ++k) {
      geometry::Face t;
      t.v = {poly[0], poly[k], poly[k + 1], -1};
      faces.push_back(t);
    }
  }
}

}  // namespace

SceneMesh hullWithHydrostaticPressure(const geometry::Mesh& hull_E, double rho, double g) {
  if (!(rho > 0.0) || !(g > 0.0)) {
    throw InputError("hydrostatic pressure needs positive density and gravity");
  }
  SceneMesh out;
  out.name = "hull";
  out.role = MeshRole::kHull;
  out.vertices = hull_E.vertices();
  out.faces.reserve(hull_E.faceCount());

  // Vertices within a tolerance of the free surface are put on it, so that no sliver faces
  // appear and the sign of each vertex is clean.
  const geometry::BoundingBox box = hull_E.bounds();
  const double tol = 1e-9 * std::max(1.0, box.extent().norm());
  std::vector<int> side(out.vertices.size());
  for (std::size_t i = 0; i < out.vertices.size(); ++i) {
    double& z = out.vertices[i].z();
    if (std::abs(z) <= tol)
      z = 0.0;
    side[i] = z < 0.0 ? -1 : (z > 0.0 ? 1 : 0);
  }

  // Faces crossing z = 0 are cut along it into a wet and a dry polygon; the cut vertex on an
  // edge is made once and shared by both faces of that edge.
  std::unordered_map<std::uint64_t, int> cuts;
  std::vector<int> below;
  std::vector<int> above;
  for (const geometry::Face& f : hull_E.faces()) {
    const int n = f.size();
    bool anyBelow = false;
    bool anyAbove = false;
    for (int k = 0; k < n; ++k) {
      const int s = side[static_cast<std::size_t>(f.v[static_cast<std::size_t>(k)])];
      anyBelow = anyBelow || s < 0;
      anyAbove = anyAbove || s > 0;
    }
    if (!(anyBelow && anyAbove)) {
      out.faces.push_back(f);
      continue;
    }
    below.clear();
    above.clear();
    for (int k = 0; k < n; ++k) {
      const int a = f.v[static_cast<std::size_t>(k)];
      const int b = f.v[static_cast<std::size_t>((k + 1) % n)];
      const int sa = side[static_cast<std::size_t>(a)];
      const int sb = side[static_cast<std::size_t>(b)];
      if (sa <= 0)
        below.push_back(a);
      if (sa >= 0)
        above.push_back(a);
      if (sa * sb < 0) {
        const std::uint64_t key = edgeKey(a, b);
        auto it = cuts.find(key);
        int c = 0;
        if (it == cuts.end()) {
          const Vec3 pa = out.vertices[static_cast<std::size_t>(a)];
          const Vec3 pb = out.vertices[static_cast<std::size_t>(b)];
          const double t = pa.z() / (pa.z() - pb.z());
          Vec3 p = pa + t * (pb - pa);
          p.z() = 0.0;
          c = static_cast<int>(out.vertices.size());
          out.vertices.push_back(p);
          side.push_back(0);
          cuts.emplace(key, c);
        } else {
          c = it->second;
        }
        below.push_back(c);
        above.push_back(c);
      }
    }
    emitPolygon(below, out.faces);
    emitPolygon(above, out.faces);
  }

  // Hydrostatic pressure p = -rho g z (Pa) below the free surface, shown in kPa.
  out.scalar.name = "pressure";
  out.scalar.unit = "kPa";
  out.scalar.location = ScalarLocation::kVertex;
  out.scalar.values.resize(out.vertices.size());
  for (std::size_t i = 0; i < out.vertices.size(); ++i) {
    out.scalar.values[i] = std::max(0.0, -rho * g * out.vertices[i].z()) / 1000.0;
  }
  out.colour = {0.75, 0.75, 0.72};
  return out;
}

SceneMesh waveSurfacePatch(const std::function<double(double x, double y)>& eta, const Rect& rect,
                           int nx, int ny) {
  if (!(rect.xMax > rect.xMin) || !(rect.yMax > rect.yMin)) {
    throw InputError("wave surface patch: the rectangle is empty");
  }
  if (nx < 1 || ny < 1)
    throw InputError("wave surface patch: needs at least one cell a side");
  SceneMesh out;
  out.name = "wave surface";
  out.role = MeshRole::kWaveSurface;
  out.colour = {0.12, 0.38, 0.62};
  out.opacity = 0.6;
  out.scalar.name = "elevation";
  out.scalar.unit = "m";
  out.scalar.location = ScalarLocation::kVertex;

  // Grid vertices, x fastest.
  const std::size_t count = static_cast<std::size_t>(nx + 1) * static_cast<std::size_t>(ny + 1);
  out.vertices.reserve(count);
  out.scalar.values.reserve(count);
  for (int j = 0; j <= ny; ++j) {
    const double y = rect.yMin + (rect.yMax - rect.yMin) * j / ny;
    for (int i = 0; i <= nx; ++i) {
      const double x = rect.xMin + (rect.xMax - rect.xMin) * i / nx;
      const double z = eta(x, y);
      if (!std::isfinite(z))
        throw InputError("wave surface patch: the elevation is not finite");
      out.vertices.emplace_back(x, y, z);
      out.scalar.values.push_back(z);
    }
  }
  // Quads counter-clockwise seen from above (normals up, out of the water).
  out.faces.reserve(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int v00 = j * (nx + 1) + i;
      geometry::Face f;
      f.v = {v00, v00 + 1, v00 + nx + 2, v00 + nx + 1};
      out.faces.push_back(f);
    }
  }
  return out;
}

void extendToHorizon(SceneMesh& patch, int nx, int ny, double factor, int rings) {
  const std::size_t count = static_cast<std::size_t>(nx + 1) * static_cast<std::size_t>(ny + 1);
  if (nx < 1 || ny < 1 || patch.vertices.size() != count)
    throw InputError("extend to horizon: not a patch of nx x ny cells");
  if (!(factor > 1.0) || rings < 1)
    return;
  // The edge, counter-clockwise seen from above.
  std::vector<int> edge;
  for (int i = 0; i < nx; ++i)
    edge.push_back(i);
  for (int j = 0; j < ny; ++j)
    edge.push_back(j * (nx + 1) + nx);
  for (int i = nx; i > 0; --i)
    edge.push_back(ny * (nx + 1) + i);
  for (int j = ny; j > 0; --j)
    edge.push_back(j * (nx + 1));
  const Vec3& lo = patch.vertices.front();
  const Vec3& hi = patch.vertices.back();
  const double cx = 0.5 * (lo.x() + hi.x()), cy = 0.5 * (lo.y() + hi.y());
  std::vector<int> inner = edge;
  const int n = static_cast<int>(edge.size());
  for (int r = 1; r <= rings; ++r) {
    const double s = std::pow(factor, static_cast<double>(r) / rings);
    std::vector<int> outer(edge.size());
    for (int k = 0; k < n; ++k) {
      const Vec3& p = patch.vertices[static_cast<std::size_t>(edge[static_cast<std::size_t>(k)])];
      outer[static_cast<std::size_t>(k)] = static_cast<int>(patch.vertices.size());
      patch.vertices.emplace_back(cx + s * (p.x() - cx), cy + s * (p.y() - cy), 0.0);
      if (patch.scalar.location == ScalarLocation::kVertex)
        patch.scalar.values.push_back(0.0);
    }
    for (int k = 0; k < n; ++k) {
      const auto a = static_cast<std::size_t>(k), b = static_cast<std::size_t>((k + 1) % n);
      geometry::Face f;
      f.v = {inner[a], outer[a], outer[b], inner[b]};
      patch.faces.push_back(f);
    }
    inner = std::move(outer);
  }
}

Rect surroundingRect(const geometry::BoundingBox& box, double margin) {
  const double side = std::max(box.extent().x(), box.extent().y());
  const double grow = margin * side;
  return {box.min.x() - grow, box.max.x() + grow, box.min.y() - grow, box.max.y() + grow};
}

LineSet waterline(const SceneMesh& hull, double tolerance) {
  LineSet out;
  out.name = "waterline";
  auto onPlane = [&](int v) {
    return std::abs(hull.vertices[static_cast<std::size_t>(v)].z()) <= tolerance;
  };
  // Edges on z = 0 of faces that reach below it, each once.
  std::unordered_map<std::uint64_t, std::pair<int, int>> edges;
  for (const geometry::Face& f : hull.faces) {
    const int n = f.size();
    bool wet = false;
    for (int k = 0; k < n; ++k) {
      wet = wet || hull.vertices[static_cast<std::size_t>(f.v[static_cast<std::size_t>(k)])].z() <
                       -tolerance;
    }
    if (!wet)
      continue;
    for (int k = 0; k < n; ++k) {
      const int a = f.v[static_cast<std::size_t>(k)];
      const int b = f.v[static_cast<std::size_t>((k + 1) % n)];
      if (onPlane(a) && onPlane(b))
        edges.emplace(edgeKey(a, b), std::make_pair(a, b));
    }
  }
  // Chain the segments into polylines, starting from open ends so open curves come out whole.
  std::unordered_map<int, std::vector<std::uint64_t>> byVertex;
  for (const auto& [key, e] : edges) {
    byVertex[e.first].push_back(key);
    byVertex[e.second].push_back(key);
  }
  std::unordered_map<std::uint64_t, bool> used;
  auto walk = [&](int start) {
    std::vector<Vec3> line{hull.vertices[static_cast<std::size_t>(start)]};
    int at = start;
    for (;;) {
      std::uint64_t next = 0;
      bool found = false;
      for (std::uint64_t key : byVertex[at]) {
        if (!used[key]) {
          next = key;
          found = true;
          break;
        }
      }
      if (!found)
        break;
      used[next] = true;
      const auto& e = edges.at(next);
      at = e.first == at ? e.second : e.first;
      line.push_back(hull.vertices[static_cast<std::size_t>(at)]);
    }
    if (line.size() > 1)
      out.polylines.push_back(std::move(line));
  };
  for (const auto& [v, keys] : byVertex) {
    if (keys.size() == 1)
      walk(v);
  }
  for (const auto& [key, e] : edges) {
    if (!used[key])
      walk(e.first);
  }
  return out;
}

}  // namespace seaway::scene
