// Frequency-domain source-distribution panel method (bem.h).
#include "seaway/hydro/bem.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <tuple>

#define lapack_complex_double std::complex<double>
#include <lapacke.h>

#include "seaway/error.h"
#include "seaway/hydro/green_finite_depth.h"

namespace seaway::hydro {
namespace {

constexpr double kPi = std::numbers::pi;
using Complex = std::complex<double>;
// Parity of the modes under the reflection y -> -y: surge, heave, pitch symmetric.
constexpr std::array<int, 6> kModeParity = {1, -1, 1, -1, 1, -1};

// Generalised normal (n, (x - ref) x n) of the six rigid-body modes.
Vec6 generalisedNormal(const Vec3& x, const Vec3& n, const Vec3& ref) {
  Vec6 out;
  out.head<3>() = n;
  out.tail<3>() = (x - ref).cross(n);
  return out;
}

// Mirror image of a panel in y = 0, reordered to keep the normal out of the body.
Panel mirrorPanel(const Panel& p) {
  std::array<Vec3, 4> v{};
  for (int k = 0; k < p.n; ++k) {
    const Vec3& a = p.v[p.n - 1 - k];
    v[k] = Vec3(a.x(), -a.y(), a.z());
  }
  return makePanel(v.data(), p.n);
}

// Incident potential of unit amplitude and its gradient (bem.h).
struct Incident {
  Complex phi;
  Eigen::Vector3cd grad;
};
Incident incident(const Vec3& x, double k, double omega, double g, double beta, double depth) {
  const double phase = k * (x.x() * std::cos(beta) + x.y() * std::sin(beta));
  // Z(z) and Z'(z)/k: e^{kz} in deep water; cosh k(z+h) / cosh kh and sinh k(z+h) / cosh kh
  // in depth h, written with decaying exponentials.
  double z = std::exp(k * x.z()), zz = z;
  if (!waves::isDeepWater(depth)) {
    const double b = std::exp(-k * (x.z() + 2.0 * depth));
    const double den = 1.0 + std::exp(-2.0 * k * depth);
    zz = (z - b) / den;
    z = (z + b) / den;
  }
  const Complex e = Complex(0.0, g / omega) * std::exp(Complex(0.0, -phase));
  const Complex phi = e * z;
  Eigen::Vector3cd grad;
  grad << Complex(0.0, -k * std::cos(beta)) * phi, Complex(0.0, -k * std::sin(beta)) * phi,
      k * zz * e;
  return {phi, grad};
}

// d phi / dn = grad phi . n for a complex gradient: a plain sum of products. (Eigen's dot()
// conjugates its first argument, which for the incident wave reversed the heave-type
// diffraction force and conjugated the wave's phase along the hull.)
Complex normalDerivative(const Eigen::Vector3cd& grad, const Vec3& n) {
  return grad.x() * n.x() + grad.y() * n.y() + grad.z() * n.z();
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// LU factorisation (in place) and solve of a dense complex system by LAPACK (zgetrf once, then
// zgetrs for all right-hand sides); throws on a singular matrix.
// `factorSeconds` gains zgetrf's wall time.
Eigen::MatrixXcd luSolve(Eigen::MatrixXcd& a, Eigen::MatrixXcd b, double& factorSeconds) {
  const int n = static_cast<int>(a.rows());
  std::vector<lapack_int> ipiv(static_cast<std::size_t>(n));
  const auto t0 = std::chrono::steady_clock::now();
  lapack_int info = LAPACKE_zgetrf(LAPACK_COL_MAJOR, n, n, a.data(), n, ipiv.data());
  factorSeconds += secondsSince(t0);
  if (info != 0)
    throw Error("panel method: singular influence matrix (zgetrf info " + std::to_string(info) +
                ")");
  info = LAPACKE_zgetrs(LAPACK_COL_MAJOR, 'N', n, static_cast<int>(b.cols()), a.data(), n,
                        ipiv.data(), b.data(), n);
  if (info != 0)
    throw Error("panel method: zgetrs failed");
  return b;
}

// Depth of the wetted surface below the point (x, y) of the waterplane: the highest crossing
// of the vertical line through it with a face (infinity where it meets none).
double depthBelow(const geometry::Mesh& wetted, double x, double y) {
  double best = std::numeric_limits<double>::infinity();
  const auto& vs = wetted.vertices();
  for (const geometry::Face& f : wetted.faces()) {
    for (int t = 0; t + 2 < f.size(); ++t) {
      const Vec3& a = vs[f.v[0]];
      const Vec3& b = vs[f.v[t + 1]];
      const Vec3& c = vs[f.v[t + 2]];
      // Barycentric coordinates of (x, y) in the triangle's projection on the waterplane.
      const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
      if (std::abs(det) < 1e-300)
        continue;
      const double u = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / det;
      const double v = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
      if (u < 0.0 || v < 0.0 || u + v > 1.0)
        continue;
      const double z = a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z());
      best = std::min(best, -z);
    }
  }
  return best;
}

// Lid on the interior waterplane, following the waterline: the waterplane (even-odd over the
// waterline edges, so several hulls and moonpools are covered as they are) is cut into slabs
// x0 < x < x1 at every waterline vertex and at most h apart; in a slab no vertex lies inside,
// so each stretch between a pair of waterline edges is a trapezoid, cut into quads at most h
// across (triangles where a side closes to a point), stopping kLidInset h short of the
// waterline (in y, and at the ends in x). The lid lies at z = -depthFraction
// h, raised where the body is thinner than that below the waterplane (an overhang just under
// the surface) to half the body's least depth under the lid, so that it never lies in the
// water. Normal up. Only y > 0 with `halfOnly`.
// How far the lid stops short of the waterline, in lid panels: lid panels next to the
// hull's waterline panels cost accuracy (hemisphere, 576 panels, K a = 3: B33 9 % above Hulme
// with a lid reaching the waterline, 2 % with it 0.6-1 panel short).
constexpr double kLidInset = 0.75;
// Lid panels 1.5 times the size of the hull's (the lesser of the mean panel and the mean
// waterline edge): hemisphere:1@2048, 1,058 hull panels a half, K a = 0.1-3: A33 within 0.01 %
// and B33 within 0.1 % of their values with lid panels of the hull's size (812 a half), with 328
// (HAMS uses 256 for 1,024); the bottom-mounted cylinder of the McCamy-Fuchs test at k a = 10 (near
// an irregular frequency): Fx 0.76 % from McCamy-Fuchs at 1, 0.87 % at 1.5, 0.92 % at 2.
constexpr double kLidPanelSize = 1.5;

std::vector<Panel> lidPanels(const geometry::Mesh& wetted, double h, double depthFraction,
                             bool halfOnly) {
  const double size = std::max(1.0, wetted.bounds().extent().norm());
  const double tol = 1e-9 * size;
  std::vector<std::pair<Vec3, Vec3>> edges;
  for (const geometry::Face& f : wetted.faces()) {
    for (int k = 0; k < f.size(); ++k) {
      const Vec3& a = wetted.vertices()[f.v[k]];
      const Vec3& b = wetted.vertices()[f.v[(k + 1) % f.size()]];
      if (std::abs(a.z()) < tol && std::abs(b.z()) < tol && (b - a).squaredNorm() > tol * tol)
        edges.emplace_back(a, b);
    }
  }
  std::vector<Panel> out;
  if (edges.empty())
    return out;
  // Panels as long as the waterline panels (on a mesh graded towards the surface these are
  // the ones that resolve the shortest waves), at most the mean panel size h.
  double edgeLength = 0.0;
  for (const auto& [a, b] : edges)
    edgeLength += (b - a).norm() / double(edges.size());
  h = kLidPanelSize * std::min(h, edgeLength);
  if (!(h > 0.0))
    return out;
  // Slab boundaries: the waterline vertices, and between two of them more than h apart equal
  // steps of at most h.
  std::vector<double> xs;
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  for (const auto& [a, b] : edges) {
    xs.push_back(a.x());
    xs.push_back(b.x());
    xmin = std::min({xmin, a.x(), b.x()});
    xmax = std::max({xmax, a.x(), b.x()});
  }
  std::sort(xs.begin(), xs.end());
  std::vector<double> cuts;
  for (double x : xs) {
    if (!cuts.empty() && x - cuts.back() <= 1e-6 * size)
      continue;
    if (!cuts.empty()) {
      const double x0 = cuts.back();
      const int steps = int(std::ceil((x - x0) / h - 1e-9));
      for (int i = 1; i < steps; ++i)
        cuts.push_back(x0 + (x - x0) * i / steps);
    }
    cuts.push_back(x);
  }
  // Quads of the lid at z = 0 first; their depth is set at the end.
  std::vector<std::array<Vec3, 4>> quads;
  std::vector<int> corners;
  for (std::size_t s = 0; s + 1 < cuts.size(); ++s) {
    const double x0 = cuts[s], x1 = cuts[s + 1], xm = 0.5 * (x0 + x1);
    struct Crossing {
      double y0, ym, y1;
    };
    std::vector<Crossing> cross;
    for (const auto& edge : edges) {
      const auto& a = edge.first;
      const auto& b = edge.second;
      if ((a.x() < xm) == (b.x() < xm))
        continue;
      auto at = [&](double x) { return a.y() + (x - a.x()) / (b.x() - a.x()) * (b.y() - a.y()); };
      cross.push_back({at(x0), at(xm), at(x1)});
    }
    std::sort(cross.begin(), cross.end(),
              [](const Crossing& p, const Crossing& q) { return p.ym < q.ym; });
    // One stretch of the slab between a lower and an upper bound; `insetLo` and `insetHi` say
    // which bounds are the waterline (the lid stops short of it) rather than y = 0.
    auto stretch = [&](Crossing lo, Crossing hi, bool insetLo, bool insetHi) {
      const double inset = kLidInset * h;
      if (insetLo) {
        lo.y0 += inset;
        lo.y1 += inset;
      }
      if (insetHi) {
        hi.y0 -= inset;
        hi.y1 -= inset;
      }
      const double w0 = std::max(hi.y0 - lo.y0, 0.0), w1 = std::max(hi.y1 - lo.y1, 0.0);
      if (w0 <= 0.0 && w1 <= 0.0)
        return;
      const int m = std::max(1, int(std::ceil(std::max(w0, w1) / h)));
      for (int j = 0; j < m; ++j) {
        const double a0 = lo.y0 + w0 * j / m, b0 = lo.y0 + w0 * (j + 1) / m;
        const double a1 = lo.y1 + w1 * j / m, b1 = lo.y1 + w1 * (j + 1) / m;
        std::array<Vec3, 4> q{Vec3(x0, a0, 0.0), Vec3(x1, a1, 0.0), Vec3(x1, b1, 0.0),
                              Vec3(x0, b0, 0.0)};
        // A side of zero length (a tip of the waterline) makes a triangle.
        int n = 4;
        if (w1 <= 1e-9 * size) {
          q = {q[0], q[1], q[3], q[3]};
          n = 3;
        } else if (w0 <= 1e-9 * size) {
          q = {q[0], q[1], q[2], q[2]};
          n = 3;
        }
        quads.push_back(q);
        corners.push_back(n);
      }
    };
    if (std::min(x0 - xmin, xmax - x1) < kLidInset * h)
      continue;
    const Crossing axis{0.0, 0.0, 0.0};
    for (std::size_t k = 0; k + 1 < cross.size(); k += 2) {
      const Crossing& lo = cross[k];
      const Crossing& hi = cross[k + 1];
      // A stretch across y = 0 is cut there, so that the whole lid of a symmetric waterplane is
      // the half lid and its mirror image (the symmetric and the whole-body solve agree).
      const bool across = lo.ym < 0.0 && hi.ym > 0.0;
      if (halfOnly) {
        if (hi.ym <= 0.0)
          continue;
        if (across)
          stretch(axis, hi, false, true);
        else
          stretch(lo, hi, true, true);
      } else if (across) {
        stretch(lo, axis, true, false);
        stretch(axis, hi, false, true);
      } else {
        stretch(lo, hi, true, true);
      }
    }
  }
  // One depth for the whole lid: a fraction of h, at most half the body's depth under it.
  double z = depthFraction * h;
  for (const auto& q : quads) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& v : q)
      c += 0.25 * v;
    z = std::min(z, 0.5 * depthBelow(wetted, c.x(), c.y()));
  }
  for (std::size_t i = 0; i < quads.size(); ++i) {
    std::array<Vec3, 4> v = quads[i];
    for (Vec3& p : v)
      p.z() = -z;
    Panel p = makePanel(v.data(), corners[i]);
    if (p.area > 1e-12 * h * h)
      out.push_back(p);
  }
  return out;
}

}  // namespace

// Normal-velocity (a) and potential (s) influence matrices; index 0 the symmetric system (or
// the only one), 1 the antisymmetric.
struct BemSolver::Influence {
  std::array<Eigen::MatrixXcd, 2> a;
  std::array<Eigen::MatrixXcd, 2> s;
};

geometry::Mesh wettedSurface(const geometry::Mesh& hull) {
  geometry::Mesh out;
  const double tol = 1e-9 * std::max(1.0, hull.bounds().extent().norm());
  std::vector<Vec3> vs = hull.vertices();
  // Vertices within a tenth of the mean edge of the faces that cross the waterline are moved
  // onto it (all faces share the move), so that the cut leaves no slivers.
  double edgeSum = 0.0;
  int edgeCount = 0;
  for (const geometry::Face& f : hull.faces()) {
    double zmin = 1e300, zmax = -1e300;
    for (int k = 0; k < f.size(); ++k) {
      zmin = std::min(zmin, vs[f.v[k]].z());
      zmax = std::max(zmax, vs[f.v[k]].z());
    }
    if (zmin < -tol && zmax > tol) {
      for (int k = 0; k < f.size(); ++k) {
        edgeSum += (vs[f.v[(k + 1) % f.size()]] - vs[f.v[k]]).norm();
        ++edgeCount;
      }
    }
  }
  const double snap = edgeCount > 0 ? 0.1 * edgeSum / edgeCount : 0.0;
  for (Vec3& v : vs)
    if (std::abs(v.z()) <= snap)
      v.z() = 0.0;
  auto addPolygon = [&](const std::vector<Vec3>& poly) {
    std::array<int, 4> idx{-1, -1, -1, -1};
    for (std::size_t k = 0; k < poly.size(); ++k)
      idx[k] = out.addVertex(poly[k]);
    if (poly.size() == 4)
      out.addQuad(idx[0], idx[1], idx[2], idx[3]);
    else
      out.addTriangle(idx[0], idx[1], idx[2]);
  };
  for (const geometry::Face& f : hull.faces()) {
    double zmax = -1e300, zmin = 1e300;
    for (int k = 0; k < f.size(); ++k) {
      zmax = std::max(zmax, vs[f.v[k]].z());
      zmin = std::min(zmin, vs[f.v[k]].z());
    }
    // Faces in the plane z = 0 close the waterplane and are not wetted.
    if (zmin > -tol)
      continue;
    // The part of the face below z = 0 (Sutherland-Hodgman against the half-space): a
    // triangle, a quad or a pentagon, the cut edge on z = 0.
    std::vector<Vec3> poly;
    for (int k = 0; k < f.size(); ++k) {
      const Vec3& a = vs[f.v[k]];
      const Vec3& b = vs[f.v[(k + 1) % f.size()]];
      const bool ina = a.z() <= 0.0, inb = b.z() <= 0.0;
      if (ina)
        poly.push_back(a);
      if (ina != inb) {
        const double t = a.z() / (a.z() - b.z());
        Vec3 p = a + t * (b - a);
        p.z() = 0.0;
        poly.push_back(p);
      }
    }
    // Drop repeated points (a vertex on the plane is also a cut point).
    std::vector<Vec3> clean;
    for (const Vec3& p : poly)
      if (clean.empty() || (p - clean.back()).norm() > tol)
        clean.push_back(p);
    while (clean.size() > 1 && (clean.front() - clean.back()).norm() <= tol)
      clean.pop_back();
    if (clean.size() < 3)
      continue;
    Vec3 area = Vec3::Zero();
    for (std::size_t k = 1; k + 1 < clean.size(); ++k)
      area += (clean[k] - clean[0]).cross(clean[k + 1] - clean[0]);
    if (area.norm() <= tol * tol)
      continue;
    if (clean.size() <= 4) {
      addPolygon(clean);
      continue;
    }
    // A pentagon P V1 V2 V3 Q with the cut edge Q -> P: two quads through V2 and the middle M
    // of the cut, a split defined by the geometry alone, so that mirror-image faces give
    // mirror-image panels (the symmetric solve stays available).
    std::size_t start = 0;
    for (std::size_t k = 0; k < clean.size(); ++k) {
      const Vec3& q = clean[(k + clean.size() - 1) % clean.size()];
      if (std::abs(clean[k].z()) <= tol && std::abs(q.z()) <= tol)
        start = k;
    }
    std::vector<Vec3> r;
    for (std::size_t k = 0; k < clean.size(); ++k)
      r.push_back(clean[(start + k) % clean.size()]);
    if (r.size() == 5) {
      const Vec3 m = 0.5 * (r[0] + r[4]);
      addPolygon({r[0], r[1], r[2], m});
      addPolygon({m, r[2], r[3], r[4]});
    } else {
      for (std::size_t k = 1; k + 1 < r.size(); ++k)
        addPolygon({r[0], r[k], r[k + 1]});
    }
  }
  return out;
}

BemSolver::BemSolver(const geometry::Mesh& wetted, const BemOptions& options) : m_options(options) {
  if (wetted.empty())
    throw InputError("bem: the wetted mesh has no panels", "", 0, "hull");
  if (!(options.depth > 0.0))
    throw InputError("bem: the water depth must be positive", "", 0, "depth");
  const double size = std::max(1.0, wetted.bounds().extent().norm());
  if (wetted.bounds().max.z() > 1e-9 * size)
    throw InputError("bem: the wetted mesh reaches above z = 0", "", 0, "hull");
  if (!waves::isDeepWater(options.depth) && wetted.bounds().min.z() < -options.depth - 1e-9 * size)
    throw InputError("bem: the wetted mesh reaches below the bottom z = -" +
                         std::to_string(options.depth) + " m",
                     "", 0, "depth");
  std::vector<Panel> all;
  std::vector<int> allFaces;  // the wetted face of each panel
  for (std::size_t i = 0; i < wetted.faceCount(); ++i) {
    const geometry::Face& f = wetted.faces()[i];
    std::array<Vec3, 4> v{};
    for (int k = 0; k < f.size(); ++k)
      v[k] = wetted.vertices()[f.v[k]];
    Panel p = makePanel(v.data(), f.size());
    // In finite depth a face lying on the bottom (a structure standing on the seabed) has no
    // water on it.
    bool onBottom = finiteDepth();
    for (int k = 0; k < f.size(); ++k)
      onBottom = onBottom && v[k].z() < -options.depth + 1e-9 * size;
    if (p.area > 0.0 && !onBottom) {
      all.push_back(p);
      allFaces.push_back(static_cast<int>(i));
    }
  }
  m_faceCount = static_cast<int>(wetted.faceCount());
  // Volume below the waterplane by the divergence theorem (int z n_z dS; the waterplane, at
  // z = 0, adds nothing) and the draft.
  for (const Panel& p : all)
    m_volume += p.centroid.z() * p.normal.z() * p.area;
  m_draft = -wetted.bounds().min.z();
  // Symmetry about y = 0: every panel off the plane has its mirror, none straddles it; mirror
  // centroids are matched within 1e-6 of the body's size (a mesh read in single precision
  // moves vertices by up to 1e-7 of it), nearest in x first.
  const double tol = 1e-6 * size;
  bool symmetric = options.useSymmetry;
  struct Mirror {
    Vec3 c;  // centroid reflected to y > 0
    int face;
    bool used;
  };
  std::vector<Mirror> negatives;
  std::vector<Panel> half;
  std::vector<int> halfFaces, mirrorFaces;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const Panel& p = all[i];
    if (std::abs(p.centroid.y()) <= tol)
      symmetric = false;
    if (p.centroid.y() < 0.0) {
      negatives.push_back(
          {Vec3(p.centroid.x(), -p.centroid.y(), p.centroid.z()), allFaces[i], false});
    } else {
      half.push_back(p);
      halfFaces.push_back(allFaces[i]);
    }
  }
  std::sort(negatives.begin(), negatives.end(),
            [](const Mirror& a, const Mirror& b) { return a.c.x() < b.c.x(); });
  if (symmetric && half.size() * 2 == all.size()) {
    for (const Panel& p : half) {
      auto it = std::lower_bound(negatives.begin(), negatives.end(), p.centroid.x() - tol,
                                 [](const Mirror& m, double x) { return m.c.x() < x; });
      Mirror* match = nullptr;
      for (; it != negatives.end() && it->c.x() <= p.centroid.x() + tol; ++it) {
        if (!it->used && (it->c - p.centroid).cwiseAbs().maxCoeff() <= tol) {
          match = &*it;
          break;
        }
      }
      if (!match) {
        symmetric = false;
        break;
      }
      match->used = true;
      mirrorFaces.push_back(match->face);
    }
  } else {
    symmetric = false;
  }
  if (options.requireSymmetry && !symmetric)
    throw InputError(
        "bem: the wetted mesh is not symmetric about y = 0 (every panel off the "
        "plane needs a mirror panel within " +
            std::to_string(tol) + " m, and none may straddle it)",
        "", 0, "symmetry");
  if (symmetric) {
    m_faceOf = std::move(halfFaces);
    m_mirrorFaceOf = std::move(mirrorFaces);
  } else {
    m_faceOf = std::move(allFaces);
  }
  m_symmetric = symmetric;
  double meanArea = 0.0;
  for (const Panel& p : all)
    meanArea += p.area / double(all.size());
  if (m_symmetric) {
    m_panels = std::move(half);
  } else {
    m_panels = std::move(all);
  }
  m_hullPanels = static_cast<int>(m_panels.size());
  if (options.lid) {
    // The potential formulation's lid lies in the free surface, where its double layer is K
    // times its single layer.
    const double lidDepth =
        options.formulation == BemFormulation::Potential ? 0.0 : options.lidDepth;
    const std::vector<Panel> lid = lidPanels(wetted, std::sqrt(meanArea), lidDepth, m_symmetric);
    m_panels.insert(m_panels.end(), lid.begin(), lid.end());
  }
  if (m_symmetric) {
    for (const Panel& p : m_panels)
      m_mirrors.push_back(mirrorPanel(p));
  }
}

bool BemSolver::finiteDepth() const {
  return !waves::isDeepWater(m_options.depth);
}

bool BemSolver::deepWaterGreenAt(double omega) const {
  if (!finiteDepth())
    return false;
  const double h = m_options.depth;
  const double k = waves::waveNumber(omega, h, m_options.g);
  const double clearance = h - m_draft;
  return k * h >= 8.0 && clearance > 0.0 && m_volume <= 0.005 * clearance * clearance * clearance;
}

BemSolver::Influence BemSolver::assemble(double waveNumber, int count, bool deepWater) const {
  const int n = count;
  const int systems = m_symmetric ? 2 : 1;
  Influence inf;
  for (int sIdx = 0; sIdx < systems; ++sIdx) {
    inf.a[sIdx].resize(n, n);
    inf.s[sIdx].resize(n, n);
  }
  const double c = 1.0 / (4.0 * kPi);
  const bool finite = finiteDepth() && !deepWater;
  if (finite && waveNumber == 0.0)
    throw Error("panel method: the omega -> 0 limit is not computed in finite depth");
  std::optional<FiniteDepthGreen> green;
  if (finite && std::isfinite(waveNumber))
    green.emplace(waveNumber, m_options.depth);
  const bool potential = m_options.formulation == BemFormulation::Potential;
  // One pair's entries, for the field point on panel i and the source panel p: the single
  // layer int G, and the kernel of the normal equation: the double layer int dG/dn_xi for the
  // potential formulation, n_i . int grad_x G for the source formulation.
  auto pair = [&](int i, const Panel& p, bool self, bool lid) {
    const Vec3& x = m_panels[std::size_t(i)].centroid;
    if (!potential) {
      PanelInfluence d;
      if (!finite)
        d = panelInfluence(x, p, waveNumber, self);
      else if (green)
        d = panelInfluenceFiniteDepth(x, p, *green, self);
      else
        d = panelInfluenceInfiniteFrequency(x, p, m_options.depth, self);
      const Vec3& ni = m_panels[std::size_t(i)].normal;
      return PanelLayers{d.s, Complex(ni.dot(d.gradRe), ni.dot(d.gradIm))};
    }
    PanelLayers l;
    if (!finite)
      l = panelLayers(x, p, waveNumber, self);
    else if (green)
      l = panelLayersFiniteDepth(x, p, *green, self);
    else
      l = panelLayersInfiniteFrequency(x, p, m_options.depth, self);
    // On the lid (z = 0, normal up) G satisfies the free-surface condition dG/dzeta = K G, so
    // its double layer is K times its single layer exactly (the derivative's 1/R and logarithm
    // would need their own integration on the lid's own panel).
    if (lid)
      l.dipole = waveNumber * l.single;
    return l;
  };
  // The diagonal on the hull: 1/2 the jump (fluid side). On the lid: the extended equation's
  // -phi' (potential formulation, bem.h), or the jump -1/2 of the sources' interior side.
  const double lidDiagonal = potential ? -1.0 : -0.5;
  // Columns in parallel: each source panel against every field point, so that the four
  // column-major matrices are written contiguously.
#pragma omp parallel for schedule(dynamic, 8)
  for (int j = 0; j < n; ++j) {
    const bool lidColumn = j >= m_hullPanels;
    for (int i = 0; i < n; ++i) {
      const PanelLayers d = pair(i, m_panels[std::size_t(j)], i == j, lidColumn);
      const double diag = i == j ? (i < m_hullPanels ? 0.5 : lidDiagonal) : 0.0;
      if (!m_symmetric) {
        inf.a[0](i, j) = diag - c * d.dipole;
        inf.s[0](i, j) = -c * d.single;
        continue;
      }
      const PanelLayers m = pair(i, m_mirrors[std::size_t(j)], false, lidColumn);
      inf.a[0](i, j) = diag - c * (d.dipole + m.dipole);
      inf.a[1](i, j) = diag - c * (d.dipole - m.dipole);
      inf.s[0](i, j) = -c * (d.single + m.single);
      inf.s[1](i, j) = -c * (d.single - m.single);
    }
  }
  return inf;
}

namespace {

// The modes of one system: all six, or those of its parity under y -> -y with symmetry.
std::vector<int> systemModes(bool symmetric, int sIdx) {
  std::vector<int> modes;
  for (int k = 0; k < 6; ++k) {
    if (!symmetric || kModeParity[k] == (sIdx == 0 ? 1 : -1))
      modes.push_back(k);
  }
  return modes;
}

// phi = S sigma for a few columns, by row blocks in parallel (a product this narrow is read
// bound and Eigen runs it on one thread).
Eigen::MatrixXcd potentials(const Eigen::MatrixXcd& s, const Eigen::MatrixXcd& sigma) {
  const int n = static_cast<int>(s.rows());
  Eigen::MatrixXcd p(n, sigma.cols());
  constexpr int kBlock = 256;
#pragma omp parallel for schedule(static)
  for (int r0 = 0; r0 < n; r0 += kBlock) {
    const int len = std::min(kBlock, n - r0);
    p.middleRows(r0, len).noalias() = s.middleRows(r0, len) * sigma;
  }
  return p;
}

// Radiation right-hand sides (generalised normals of the system's modes) on the hull panels.
template <class Panels>
Eigen::MatrixXcd radiationRhs(const Panels& panels, int rows, int hullPanels,
                              const std::vector<int>& modes, const Vec3& ref) {
  Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(rows, static_cast<int>(modes.size()));
  for (int i = 0; i < hullPanels; ++i) {
    const Vec6 gn = generalisedNormal(panels[i].centroid, panels[i].normal, ref);
    for (std::size_t m = 0; m < modes.size(); ++m)
      rhs(i, int(m)) = gn[modes[m]];
  }
  return rhs;
}

}  // namespace

Eigen::MatrixXcd BemSolver::solvePotentials(Eigen::MatrixXcd& a, const Eigen::MatrixXcd& s,
                                            Eigen::MatrixXcd normalVelocity,
                                            double& factorSeconds) const {
  if (m_options.formulation == BemFormulation::Potential)
    return luSolve(a, potentials(s, normalVelocity), factorSeconds);
  return potentials(s, luSolve(a, std::move(normalVelocity), factorSeconds));
}

Mat6 BemSolver::addedMassLimit(bool infinite) const {
  // The two limits have no irregular frequencies, so the lid's panels are left out: with
  // phi = 0 on z = 0 (omega -> infinity) a lid just below the surface nearly cancels its own
  // image and spoils the solve (S175 A55(inf) 31 % high with it).
  const int nb = m_hullPanels;
  Influence inf = assemble(infinite ? std::numeric_limits<double>::infinity() : 0.0, nb);
  Eigen::MatrixXcd phi(nb, 6);
  for (int sIdx = 0; sIdx < (m_symmetric ? 2 : 1); ++sIdx) {
    const auto u = static_cast<std::size_t>(sIdx);
    const std::vector<int> modes = systemModes(m_symmetric, sIdx);
    double factorSeconds = 0.0;
    const Eigen::MatrixXcd p = solvePotentials(
        inf.a[u], inf.s[u], radiationRhs(m_panels, nb, nb, modes, m_options.referencePoint),
        factorSeconds);
    for (std::size_t m = 0; m < modes.size(); ++m)
      phi.col(modes[m]) = p.col(int(m));
  }
  return -m_options.rho * radiationIntegral(phi).real();
}

Eigen::MatrixXd BemSolver::generalisedAddedMassInfinite(
    const std::function<Vec3(int, const Vec3&)>& displacement, int modes, bool even) const {
  // As addedMassLimit: the lid is left out of the limit.
  const int nb = m_hullPanels;
  Influence inf = assemble(std::numeric_limits<double>::infinity(), nb);
  Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(nb, modes);
  for (int i = 0; i < nb; ++i)
    for (int k = 0; k < modes; ++k)
      rhs(i, k) = m_panels[i].normal.dot(displacement(k, m_panels[i].centroid));
  const auto u = static_cast<std::size_t>(m_symmetric && !even ? 1 : 0);
  double factorSeconds = 0.0;
  const Eigen::MatrixXcd phi = solvePotentials(inf.a[u], inf.s[u], rhs, factorSeconds);
  // With symmetry the mirror half adds as much again (both factors of one parity).
  const double w = m_symmetric ? 2.0 : 1.0;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(modes, modes);
  for (int i = 0; i < nb; ++i)
    for (int k = 0; k < modes; ++k)
      for (int l = 0; l < modes; ++l)
        A(k, l) -= m_options.rho * w * (phi(i, l) * rhs(i, k)).real() * m_panels[i].area;
  return A;
}

Eigen::Matrix<Complex, 6, 6> BemSolver::radiationIntegral(const Eigen::MatrixXcd& phi) const {
  Eigen::Matrix<Complex, 6, 6> sum = Eigen::Matrix<Complex, 6, 6>::Zero();
  for (int i = 0; i < m_hullPanels; ++i) {
    const Panel& p = m_panels[i];
    const Vec6 gn = generalisedNormal(p.centroid, p.normal, m_options.referencePoint);
    for (int k = 0; k < 6; ++k) {
      for (int j = 0; j < 6; ++j) {
        const double w = m_symmetric ? 1.0 + kModeParity[k] * kModeParity[j] : 1.0;
        sum(k, j) += w * phi(i, j) * gn[k] * p.area;
      }
    }
  }
  return sum;
}

BemFrequency BemSolver::solve(double omega, const std::vector<double>& headings) const {
  if (!(omega > 0.0) || !std::isfinite(omega))
    throw InputError("bem: frequencies must be positive", "", 0, "omega");
  BemFrequency out;
  out.omega = omega;
  const double nu = omega * omega / m_options.g;
  const double k = waves::waveNumber(omega, m_options.depth, m_options.g);
  out.waveNumber = k;
  const double rho = m_options.rho;
  const Vec3& ref = m_options.referencePoint;
  out.deepWaterGreen = deepWaterGreenAt(omega);
  const auto start = std::chrono::steady_clock::now();
  Influence inf = assemble(nu, unknowns(), out.deepWaterGreen);
  out.timings.assembly = secondsSince(start);
  const int n = unknowns();
  const int nb = m_hullPanels;
  const int nh = static_cast<int>(headings.size());
  const int sides = m_symmetric ? 2 : 1;
  // Incident waves on the panels and their mirrors, and the diffraction right-hand sides
  // -dphi0/dn (split into symmetric and antisymmetric parts with symmetry).
  std::vector<std::vector<Incident>> inc(static_cast<std::size_t>(sides));
  Eigen::MatrixXcd rhs = Eigen::MatrixXcd::Zero(n, nh);
  Eigen::MatrixXcd rhsMirror = Eigen::MatrixXcd::Zero(n, nh);
  for (int s = 0; s < sides; ++s)
    inc[s].resize(std::size_t(n) * nh);
  for (int h = 0; h < nh; ++h) {
    for (int i = 0; i < nb; ++i) {
      for (int s = 0; s < sides; ++s) {
        const Panel& p = s == 0 ? m_panels[i] : m_mirrors[i];
        const Incident w =
            incident(p.centroid, k, omega, m_options.g, headings[h], m_options.depth);
        inc[s][std::size_t(h) * n + i] = w;
        const Complex dn = -normalDerivative(w.grad, p.normal);
        (s == 0 ? rhs : rhsMirror)(i, h) = dn;
      }
    }
  }
  // One factorisation per system for the radiation modes and the headings together.
  Eigen::MatrixXcd phi(n, 6), phi7(n, nh), phi7Mirror(n, nh);
  std::array<Eigen::MatrixXcd, 2> diffraction;
  for (int sIdx = 0; sIdx < sides; ++sIdx) {
    const auto u = static_cast<std::size_t>(sIdx);
    const std::vector<int> modes = systemModes(m_symmetric, sIdx);
    const int nm = static_cast<int>(modes.size());
    Eigen::MatrixXcd b(n, nm + nh);
    b.leftCols(nm) = radiationRhs(m_panels, n, nb, modes, ref);
    if (m_symmetric) {
      if (sIdx == 0) {
        b.rightCols(nh) = 0.5 * (rhs + rhsMirror);
      } else {
        b.rightCols(nh) = 0.5 * (rhs - rhsMirror);
      }
    } else {
      b.rightCols(nh) = rhs;
    }
    const Eigen::MatrixXcd p =
        solvePotentials(inf.a[u], inf.s[u], std::move(b), out.timings.factorisation);
    for (int m = 0; m < nm; ++m)
      phi.col(modes[std::size_t(m)]) = p.col(m);
    diffraction[u] = p.rightCols(nh);
  }
  if (m_symmetric) {
    phi7 = diffraction[0] + diffraction[1];
    phi7Mirror = diffraction[0] - diffraction[1];
  } else {
    phi7 = diffraction[0];
  }
  if (m_options.keepPanelPotentials) {
    out.radiationPotential = Eigen::MatrixXcd::Zero(m_faceCount, 6);
    out.diffractionPotential = Eigen::MatrixXcd::Zero(m_faceCount, nh);
    for (int i = 0; i < nb; ++i) {
      out.radiationPotential.row(m_faceOf[std::size_t(i)]) = phi.row(i);
      out.diffractionPotential.row(m_faceOf[std::size_t(i)]) = phi7.row(i);
      if (!m_symmetric)
        continue;
      for (int kk = 0; kk < 6; ++kk)
        out.radiationPotential(m_mirrorFaceOf[std::size_t(i)], kk) =
            double(kModeParity[kk]) * phi(i, kk);
      out.diffractionPotential.row(m_mirrorFaceOf[std::size_t(i)]) = phi7Mirror.row(i);
    }
  }
  // Added mass and damping from the radiation pressure (bem.h), on the hull panels.
  const Eigen::Matrix<Complex, 6, 6> radiation = radiationIntegral(phi);
  out.addedMass = -rho * radiation.real();
  out.damping = rho * omega * radiation.imag();
  // Excitation by pressure integration and by the Haskind relation.
  const Complex iwr(0.0, omega * rho);
  for (int h = 0; h < nh; ++h) {
    Vec6c fk = Vec6c::Zero(), sc = Vec6c::Zero(), hk = Vec6c::Zero();
    for (int s = 0; s < sides; ++s) {
      for (int i = 0; i < nb; ++i) {
        const Panel& p = s == 0 ? m_panels[i] : m_mirrors[i];
        const Incident& w = inc[s][std::size_t(h) * n + i];
        const Vec6 gn = generalisedNormal(p.centroid, p.normal, ref);
        const Complex p7 = s == 0 ? phi7(i, h) : phi7Mirror(i, h);
        const Complex dphi0 = normalDerivative(w.grad, p.normal);
        for (int kk = 0; kk < 6; ++kk) {
          const Complex phik = s == 0 ? phi(i, kk) : double(kModeParity[kk]) * phi(i, kk);
          fk[kk] += iwr * w.phi * gn[kk] * p.area;
          sc[kk] += iwr * p7 * gn[kk] * p.area;
          hk[kk] += iwr * (w.phi * gn[kk] - phik * dphi0) * p.area;
        }
      }
    }
    out.froudeKrylov.push_back(fk);
    out.scattering.push_back(sc);
    out.excitation.push_back(fk + sc);
    out.haskind.push_back(hk);
  }
  out.timings.solution = secondsSince(start) - out.timings.assembly - out.timings.factorisation;
  return out;
}

Complex incidentPressure(const Vec3& x, double k, double omega, double rho, double g, double beta,
                         double depth) {
  return Complex(0.0, -omega * rho) * incident(x, k, omega, g, beta, depth).phi;
}

BemResult solveBem(const geometry::Mesh& wetted, const std::vector<double>& omegas,
                   const std::vector<double>& headings, const BemOptions& options) {
  const BemSolver solver(wetted, options);
  BemResult r;
  r.headings = headings;
  r.panels = solver.panels();
  r.unknowns = solver.unknowns();
  r.symmetric = solver.symmetric();
  if (options.limits) {
    if (!solver.finiteDepth())
      r.addedMassZero = solver.addedMassLimit(false);
    r.addedMassInfinite = solver.addedMassLimit(true);
  }
  for (double w : omegas)
    r.frequencies.push_back(solver.solve(w, headings));
  return r;
}

}  // namespace seaway::hydro
