#include "seaway/hydro/section_loads.h"

#include <algorithm>
#include <cmath>

#include "seaway/error.h"
#include "seaway/geometry/clip.h"
#include "seaway/hydro/green.h"

namespace seaway::hydro {
namespace {

using Complex = std::complex<double>;
using Vec3c = Eigen::Vector3cd;

Vec3c complexOf(const Vec3& v) {
  return v.cast<Complex>();
}

// a x b as plain products: Eigen's cross() conjugates its result for complex vectors.
Vec3c cross(const Vec3c& a, const Vec3c& b) {
  return Vec3c(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
               a.x() * b.y() - a.y() * b.x());
}

// Moments of a triangle's area: the edge-midpoint rule is exact for the quadratic r r^T.
Moments triangleMoments(const Vec3& a, const Vec3& b, const Vec3& c, double area) {
  Moments m;
  m.total = area;
  m.first = area * (a + b + c) / 3.0;
  const Vec3 mids[3] = {0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)};
  for (const Vec3& p : mids)
    m.second += (area / 3.0) * p * p.transpose();
  return m;
}

}  // namespace

Moments& Moments::operator+=(const Moments& o) {
  total += o.total;
  first += o.first;
  second += o.second;
  return *this;
}

Moments Moments::rotated(const Mat3& R) const {
  Moments m;
  m.total = total;
  m.first = R * first;
  m.second = R * second * R.transpose();
  return m;
}

Mat3 Moments::inertia() const {
  return second.trace() * Mat3::Identity() - second;
}

Moments massAft(const geometry::MassItem& item, double x) {
  Moments out;
  if (x <= item.xAft)
    return out;
  double m0 = 0.0, m1 = 0.0, m2 = 0.0;
  const double len = item.xFore - item.xAft;
  if (!(len > 0.0)) {
    m0 = item.mass;
    m1 = item.mass * item.xAft;
    m2 = m1 * item.xAft;
  } else {
    // Density w(xi) = w0 (1 + k (xi - c)) on [a, u], k = 2 slope / len (girder_loads.h).
    const double a = item.xAft, u = std::min(x, item.xFore), c = 0.5 * (item.xAft + item.xFore);
    const double w0 = item.mass / len, k = 2.0 * item.slope / len;
    auto power = [&](int n) { return (std::pow(u, n) - std::pow(a, n)) / double(n); };
    m0 = w0 * (power(1) + k * (power(2) - c * power(1)));
    m1 = w0 * (power(2) + k * (power(3) - c * power(2)));
    m2 = w0 * (power(3) + k * (power(4) - c * power(3)));
  }
  const double y = item.y, z = item.z, section = 0.5 * item.rollRadius * item.rollRadius * m0;
  out.total = m0;
  out.first = Vec3(m1, y * m0, z * m0);
  out.second << m2, y * m1, z * m1, y * m1, y * y * m0 + section, y * z * m0, z * m1, y * z * m0,
      z * z * m0 + section;
  return out;
}

SectionCuts::SectionCuts(const geometry::Mesh& wetted, const Mat3& bodyAxes, const Vec3& origin,
                         const std::vector<double>& stations, double neutralAxisZ)
    : m_bodyAxes(bodyAxes), m_faces(static_cast<int>(wetted.faceCount())) {
  const std::size_t nc = stations.size() + 1;
  m_pieces.resize(nc);
  m_areaFraction.assign(nc, 0.0);
  for (double xs : stations) {
    if (!std::isfinite(xs))
      throw InputError("a load station is not a finite x");
    m_points.push_back(bodyAxes * Vec3(xs, 0.0, neutralAxisZ));
  }
  // Past the bow: the cut point stays on the neutral axis beyond the hull's fore end.
  const geometry::BoundingBox box = wetted.bounds();
  const Vec3 along = bodyAxes.col(0);
  double fore = -1e300;
  for (const Vec3& v : wetted.vertices())
    fore = std::max(fore, along.dot(v - origin));
  if (wetted.empty())
    fore = 0.0;
  m_points.push_back(bodyAxes * Vec3(fore + 0.01 * box.extent().norm(), 0.0, neutralAxisZ));
  const auto& vs = wetted.vertices();
  double total = 0.0;
  for (int f = 0; f < m_faces; ++f) {
    const geometry::Face& face = wetted.faces()[std::size_t(f)];
    const Vec3 a = vs[std::size_t(face.v[0])] - origin;
    for (int k = 1; k + 1 < face.size(); ++k) {
      const Vec3 b = vs[std::size_t(face.v[std::size_t(k)])] - origin;
      const Vec3 c = vs[std::size_t(face.v[std::size_t(k + 1)])] - origin;
      const Vec3 av = 0.5 * (b - a).cross(c - a);
      const double area = av.norm();
      if (!(area > 0.0))
        continue;
      total += area;
      const Vec3 n = av / area;
      for (std::size_t s = 0; s < nc; ++s) {
        Piece piece;
        piece.face = f;
        piece.areaVector = n;  // the unit normal until the area is known
        if (s + 1 == nc) {
          piece.area = triangleMoments(a, b, c, area);
        } else {
          const double xs = stations[s];
          geometry::clipTriangle(a, b, c, along.dot(a) - xs, along.dot(b) - xs, along.dot(c) - xs,
                                 [&](const geometry::ClipVertex& u, const geometry::ClipVertex& v,
                                     const geometry::ClipVertex& w) {
                                   const double pa = 0.5 * (v.p - u.p).cross(w.p - u.p).norm();
                                   piece.area += triangleMoments(u.p, v.p, w.p, pa);
                                 });
        }
        if (!(piece.area.total > 0.0))
          continue;
        piece.areaVector = n * piece.area.total;
        m_areaFraction[s] += piece.area.total;
        m_pieces[s].push_back(piece);
      }
    }
  }
  for (double& fr : m_areaFraction)
    fr = total > 0.0 ? fr / total : 0.0;
}

std::vector<Vec6c> linearSectionLoads(const SectionCuts& cuts,
                                      const std::vector<Moments>& massAftOfCut,
                                      const LinearLoadInput& in) {
  if (static_cast<int>(massAftOfCut.size()) != cuts.cuts())
    throw Error("linearSectionLoads: one mass moment per cut");
  if (in.facePressure.size() != cuts.faces())
    throw Error("linearSectionLoads: one pressure per face");
  const double w2 = in.omega * in.omega, rhoG = in.rho * in.g;
  const Vec3c xt = in.motion.head<3>(), theta = in.motion.tail<3>();
  const Vec3c a0 = -w2 * xt, alpha = -w2 * theta;
  const Vec3c dg = in.g * Vec3c(theta.y(), -theta.x(), 0.0);
  // The hydrostatic pressure's change at the body's points, alphaH + betaH . r.
  const Complex alphaH = -rhoG * in.motion[2];
  const Vec3c betaH = -rhoG * Vec3c(-theta.y(), theta.x(), 0.0);
  // The viscous roll moment on the hull, -i omega B44v xi_4.
  const Vec3c viscous(Complex(0.0, -in.omega * in.viscousRollDamping) * theta.x(), 0.0, 0.0);
  const Mat3 Rt = cuts.bodyAxes().transpose();
  std::vector<Vec6c> out;
  out.reserve(std::size_t(cuts.cuts()));
  for (int c = 0; c < cuts.cuts(); ++c) {
    const Vec3c P = complexOf(cuts.point(c));
    const Moments& m = massAftOfCut[std::size_t(c)];
    const Vec3c S1 = complexOf(m.first);
    const Vec3c arm = S1 - m.total * P;
    const Eigen::Matrix3cd J = m.inertia().cast<Complex>();
    Vec3c force = m.total * a0 + cross(alpha, S1) - m.total * dg;
    Vec3c moment = cross(arm, a0) + J * alpha - cross(P, cross(alpha, S1)) - cross(arm, dg);
    for (const SectionCuts::Piece& piece : cuts.pieces(c)) {
      const Complex pc = in.facePressure[piece.face] + alphaH;
      const double A = piece.area.total;
      const Vec3c n = complexOf(piece.areaVector / A);
      const Vec3c s1 = complexOf(piece.area.first);
      // betaH . s1 as a plain sum of products (Eigen's dot() conjugates its first argument).
      const Complex linear = betaH.x() * s1.x() + betaH.y() * s1.y() + betaH.z() * s1.z();
      force += (pc * A + linear) * n;
      const Vec3c v = pc * (s1 - A * P) + piece.area.second.cast<Complex>() * betaH - P * linear;
      moment += cross(v, n);
    }
    moment -= cuts.areaFraction(c) * viscous;
    Vec6c l;
    l.head<3>() = Rt.cast<Complex>() * force;
    l.tail<3>() = Rt.cast<Complex>() * moment;
    out.push_back(l);
  }
  return out;
}

std::vector<Vec3> panelCentroids(const geometry::Mesh& mesh) {
  std::vector<Vec3> out;
  out.reserve(mesh.faceCount());
  for (const geometry::Face& f : mesh.faces()) {
    Vec3 v[4];
    for (int k = 0; k < f.size(); ++k)
      v[k] = mesh.vertices()[std::size_t(f.v[std::size_t(k)])];
    out.push_back(makePanel(v, f.size()).centroid);
  }
  return out;
}

std::vector<CoefficientDatabase> partDatabases(const SectionCuts& cuts,
                                               const geometry::Mesh& wetted,
                                               const BemResult& result, double rho, double g,
                                               double depth) {
  if (static_cast<int>(wetted.faceCount()) != cuts.faces())
    throw Error("partDatabases: the mesh is not the cut one");
  const std::size_t nh = result.headings.size();
  std::vector<CoefficientDatabase> out(std::size_t(cuts.cuts()));
  const std::vector<Vec3> centroids = panelCentroids(wetted);
  for (int c = 0; c < cuts.cuts(); ++c) {
    CoefficientDatabase& db = out[std::size_t(c)];
    db.rho = rho;
    db.g = g;
    db.headings = result.headings;
    db.depth = depth;
    // The pieces' generalised normals about the origin: (n dA, r x n dA) integrated.
    std::vector<std::pair<int, Vec6>> normals;
    for (const SectionCuts::Piece& piece : cuts.pieces(c)) {
      Vec6 gn;
      gn.head<3>() = piece.areaVector;
      gn.tail<3>() = piece.area.first.cross(piece.areaVector / piece.area.total);
      normals.emplace_back(piece.face, gn);
    }
    for (const BemFrequency& f : result.frequencies) {
      if (f.radiationPotential.rows() != cuts.faces())
        throw Error("partDatabases: the panel method kept no panel potentials");
      const double w = f.omega;
      Eigen::Matrix<Complex, 6, 6> radiation = Eigen::Matrix<Complex, 6, 6>::Zero();
      std::vector<Vec6c> scattering(nh, Vec6c::Zero()), excitation(nh, Vec6c::Zero());
      for (const auto& [face, gn] : normals) {
        for (int k = 0; k < 6; ++k)
          for (int j = 0; j < 6; ++j)
            radiation(k, j) += f.radiationPotential(face, j) * gn[k];
        for (std::size_t h = 0; h < nh; ++h) {
          const Complex pd = Complex(0.0, -w * rho) * f.diffractionPotential(face, Eigen::Index(h));
          const Complex p0 = incidentPressure(centroids[std::size_t(face)], f.waveNumber, w, rho, g,
                                              result.headings[h], depth);
          for (int k = 0; k < 6; ++k) {
            scattering[h][k] -= pd * gn[k];
            excitation[h][k] -= (pd + p0) * gn[k];
          }
        }
      }
      db.omegas.push_back(w);
      db.addedMass.push_back(-rho * radiation.real());
      db.damping.push_back(rho * w * radiation.imag());
      db.scattering.push_back(std::move(scattering));
      db.excitation.push_back(std::move(excitation));
    }
  }
  return out;
}

}  // namespace seaway::hydro
