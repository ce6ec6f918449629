#include "seaway/geometry/girder_loads.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "seaway/error.h"
#include "seaway/geometry/clip.h"

namespace seaway::geometry {
namespace {

// Integral of the product of two linear fields over a triangle of area A, divided by A:
// (sum u_i v_i + sum u_i sum v_i) / 12.
double productMean(const double* u, const double* v) {
  return (u[0] * v[0] + u[1] * v[1] + u[2] * v[2] + (u[0] + u[1] + u[2]) * (v[0] + v[1] + v[2])) /
         12.0;
}

}  // namespace

void MassItem::aftOf(double x, double& massAft, double& momentAft) const {
  massAft = momentAft = 0.0;
  if (x <= xAft)
    return;
  const double len = xFore - xAft;
  if (!(len > 0.0)) {
    massAft = mass;
    momentAft = mass * xAft;
    return;
  }
  const double a = xAft, u = std::min(x, xFore), c = 0.5 * (xAft + xFore);
  // w(xi) = (mass / len) (1 + k (xi - c)), k = 2 slope / len.
  const double k = 2.0 * slope / len, w0 = mass / len;
  massAft = w0 * ((u - a) + 0.5 * k * ((u - c) * (u - c) - (a - c) * (a - c)));
  const double m2 = (u * u - a * a) / 2.0, m3 = (u * u * u - a * a * a) / 3.0;
  momentAft = w0 * (m2 + k * (m3 - c * m2));
}

double MassItem::centreX() const {
  return 0.5 * (xAft + xFore) + slope * (xFore - xAft) / 6.0;
}

double HullPressure::height(const Vec3& p) const {
  const Vec3 q = R * p;
  return q.z() - (zw + wave.elevation(q.x()));
}

double HullPressure::at(const Vec3& p) const {
  return std::max(0.0, -rhoG * height(p));
}

namespace {

// A triangle mesh from a soup of triangles, vertices closer than 1e-9 of the mesh's size
// welded into one (the corners a cut plane makes on a shared edge from either side).
Mesh weldTriangles(const std::vector<std::array<Vec3, 3>>& triangles, double size) {
  const double grid = 1e-9 * std::max(size, 1e-12);
  std::map<std::array<long long, 3>, int> index;
  std::vector<Vec3> verts;
  std::vector<Face> faces;
  auto vertex = [&](const Vec3& p) {
    const std::array<long long, 3> key{std::llround(p.x() / grid), std::llround(p.y() / grid),
                                       std::llround(p.z() / grid)};
    const auto [it, added] = index.emplace(key, static_cast<int>(verts.size()));
    if (added)
      verts.push_back(p);
    return it->second;
  };
  for (const auto& t : triangles) {
    const int a = vertex(t[0]), b = vertex(t[1]), c = vertex(t[2]);
    if (a != b && b != c && c != a)
      faces.push_back(Face{{a, b, c, -1}});
  }
  return Mesh(std::move(verts), std::move(faces));
}

}  // namespace

std::vector<Mesh> slabsAlongX(const Mesh& hull, const std::vector<double>& cuts) {
  for (std::size_t k = 1; k < cuts.size(); ++k)
    if (!(cuts[k] > cuts[k - 1]))
      throw InputError("the load stations must go forward along the ship");
  const std::size_t ns = cuts.size() + 1;
  std::vector<std::vector<std::array<Vec3, 3>>> soup(ns);
  const auto& vs = hull.vertices();
  for (const Face& f : hull.faces()) {
    for (int k = 1; k + 1 < f.size(); ++k) {
      const Vec3& a = vs[std::size_t(f.v[0])];
      const Vec3& b = vs[std::size_t(f.v[std::size_t(k)])];
      const Vec3& c = vs[std::size_t(f.v[std::size_t(k + 1)])];
      for (std::size_t s = 0; s < ns; ++s) {
        const double lo = s == 0 ? -1e300 : cuts[s - 1];
        const double hi = s + 1 == ns ? 1e300 : cuts[s];
        if (std::max({a.x(), b.x(), c.x()}) <= lo || std::min({a.x(), b.x(), c.x()}) > hi)
          continue;
        // Aft of the slab's fore plane, then fore of its aft plane.
        clipTriangle(a, b, c, a.x() - hi, b.x() - hi, c.x() - hi,
                     [&](const ClipVertex& u, const ClipVertex& v, const ClipVertex& w) {
                       clipTriangle(
                           u.p, v.p, w.p, lo - u.p.x(), lo - v.p.x(), lo - w.p.x(),
                           [&](const ClipVertex& i, const ClipVertex& j, const ClipVertex& l) {
                             if ((j.p - i.p).cross(l.p - i.p).squaredNorm() > 0.0)
                               soup[s].push_back({i.p, j.p, l.p});
                           });
                     });
      }
    }
  }
  const double size = hull.bounds().extent().norm();
  std::vector<Mesh> out;
  for (const auto& triangles : soup)
    out.push_back(weldTriangles(triangles, size));
  return out;
}

Mesh joinSlabs(const std::vector<Mesh>& slabs) {
  std::vector<std::array<Vec3, 3>> all;
  double size = 0.0;
  for (const Mesh& m : slabs) {
    size = std::max(size, m.bounds().extent().norm());
    const auto& vs = m.vertices();
    for (const Face& f : m.faces())
      all.push_back({vs[std::size_t(f.v[0])], vs[std::size_t(f.v[1])], vs[std::size_t(f.v[2])]});
  }
  return weldTriangles(all, size);
}

GirderLoads quasiStaticGirderLoads(const Mesh& hull, const std::vector<MassItem>& items,
                                   const std::vector<double>& stations, double neutralAxisZ,
                                   const StaticWave& wave, const FloatOptions& options) {
  if (items.empty())
    throw InputError("the loads need a mass distribution: at least one mass item");
  GirderLoads out;
  Vec3 first = Vec3::Zero();
  for (const MassItem& m : items) {
    if (!(m.mass >= 0.0) || !std::isfinite(m.mass))
      throw InputError("mass item '" + m.name + "': the mass must be a finite value >= 0");
    if (!(m.xFore >= m.xAft) || !std::isfinite(m.xAft) || !std::isfinite(m.xFore))
      throw InputError("mass item '" + m.name + "': give its span as [aft, fore]");
    if (!(std::abs(m.slope) <= 1.0))
      throw InputError("mass item '" + m.name + "': its density must not be negative anywhere");
    out.mass += m.mass;
    first += m.mass * Vec3(m.centreX(), m.y, m.z);
  }
  if (!(out.mass > 0.0))
    throw InputError("the mass items weigh nothing");
  out.cog = first / out.mass;
  const std::vector<GzPoint> balance = gzCurveInWave(hull, out.mass, out.cog, {0.0}, wave, options);
  if (balance.empty() || !balance[0].converged)
    throw InputError("the ship does not float balanced with these mass items on this wave");
  out.position = {balance[0].draft, 0.0, balance[0].trim};
  // As wave_hydrostatics.cpp's pose: q = R p, the still-water surface at q_z = zw.
  const Mat3 R = rotationEB(0.0, out.position.trim, 0.0);
  const double rhoG = options.rho * options.g;
  out.pressure = {R, (baselineZ(hull) + out.position.draft) * R(2, 2), wave, rhoG};
  const Vec3 gB = R.transpose() * Vec3(0.0, 0.0, -options.g);
  const auto& vs = hull.vertices();

  auto loadsAt = [&](double xs, Vec3& force, Vec3& moment) {
    force.setZero();
    moment.setZero();
    const Vec3 rs(xs, 0.0, neutralAxisZ);
    auto triangle = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
      clipTriangle(a, b, c, a.x() - xs, b.x() - xs, c.x() - xs,
                   [&](const ClipVertex& u, const ClipVertex& v, const ClipVertex& w) {
                     // The depth below the wave surface at the piece's corners, then its wet
                     // part (depth >= 0, pressure linear over it).
                     const HullPressure& hp = out.pressure;
                     const Vec3 hv(hp.height(u.p), hp.height(v.p), hp.height(w.p));
                     clipTriangle(
                         u.p, v.p, w.p, hv[0], hv[1], hv[2],
                         [&](const ClipVertex& i, const ClipVertex& j, const ClipVertex& k) {
                           const Vec3 area = 0.5 * (j.p - i.p).cross(k.p - i.p);  // n dA
                           const double p[3] = {-rhoG * i.w.dot(hv), -rhoG * j.w.dot(hv),
                                                -rhoG * k.w.dot(hv)};
                           force -= (p[0] + p[1] + p[2]) / 3.0 * area;
                           Vec3 pr;  // mean of p (r - rs)
                           for (int d = 0; d < 3; ++d) {
                             const double r[3] = {i.p[d] - rs[d], j.p[d] - rs[d], k.p[d] - rs[d]};
                             pr[d] = productMean(p, r);
                           }
                           moment -= pr.cross(area);
                         });
                   });
    };
    for (const Face& f : hull.faces()) {
      const Vec3& a = vs[static_cast<std::size_t>(f.v[0])];
      triangle(a, vs[static_cast<std::size_t>(f.v[1])], vs[static_cast<std::size_t>(f.v[2])]);
      if (f.isQuad())
        triangle(a, vs[static_cast<std::size_t>(f.v[2])], vs[static_cast<std::size_t>(f.v[3])]);
    }
    for (const MassItem& m : items) {
      double aft = 0.0, firstAft = 0.0;
      m.aftOf(xs, aft, firstAft);
      if (aft <= 0.0)
        continue;
      const Vec3 w = aft * gB;
      force += w;
      moment += (Vec3(firstAft / aft, m.y, m.z) - rs).cross(w);
    }
  };
  const BoundingBox box = hull.bounds();
  for (double xs : stations) {
    Vec3 f, m;
    loadsAt(xs, f, m);
    out.stations.push_back({xs, -f.z(), -m.y()});
  }
  Vec3 f, m;
  const double past = box.max.x() + 1.0 + 0.01 * box.extent().x();
  loadsAt(past, f, m);
  out.endShear = -f.z();
  out.endMoment = -m.y();
  // Less the items' weight, about the origin: the pressure's resultant.
  const Vec3 rs(past, 0.0, neutralAxisZ);
  Vec3 weightMoment = Vec3::Zero();
  for (const MassItem& item : items)
    weightMoment += (Vec3(item.centreX(), item.y, item.z) - rs).cross(item.mass * gB);
  out.pressureForce = f - out.mass * gB;
  out.pressureMoment = m - weightMoment + rs.cross(out.pressureForce);
  return out;
}

}  // namespace seaway::geometry
