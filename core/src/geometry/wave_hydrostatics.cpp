#include "seaway/geometry/wave_hydrostatics.h"

#include <cmath>
#include <limits>

#include "seaway/error.h"
#include "seaway/frames.h"
#include "seaway/geometry/clip.h"

namespace seaway::geometry {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Placed {
  Mat3 r;
  double zw;  // still-water surface height in the earth-aligned axes
};

Placed place(const Mesh& mesh, const FloatingPosition& pos) {
  Placed p;
  p.r = rotationEB(pos.heel, pos.trim, 0.0);
  // As hydrostatics.cpp's pose: the surface crosses the body z axis at zBase + draft.
  p.zw = (baselineZ(mesh) + pos.draft) * p.r(2, 2);
  return p;
}

}  // namespace

double StaticWave::elevation(double qx) const {
  return 0.5 * height * std::cos(2.0 * kPi * (qx - crest) / length);
}

ImmersedVolume immersedVolume(const Mesh& mesh, const FloatingPosition& position,
                              const StaticWave& wave) {
  if (!(wave.length > 0.0) || !std::isfinite(wave.length) || !(wave.height >= 0.0) ||
      !std::isfinite(wave.height) || !std::isfinite(wave.crest))
    throw InputError("the wave needs a positive length, a height >= 0 and a finite crest");
  const Placed p = place(mesh, position);
  const auto& vs = mesh.vertices();
  double v = 0.0, vx = 0.0, vy = 0.0, vz = 0.0;
  auto triangle = [&](int ia, int ib, int ic) {
    const Vec3 a = p.r * vs[static_cast<std::size_t>(ia)];
    const Vec3 b = p.r * vs[static_cast<std::size_t>(ib)];
    const Vec3 c = p.r * vs[static_cast<std::size_t>(ic)];
    auto surface = [&](const Vec3& q) { return p.zw + wave.elevation(q.x()); };
    const double sa = surface(a), sb = surface(b), sc = surface(c);
    const Vec3 sv(sa, sb, sc);
    clipTriangle(a, b, c, a.z() - sa, b.z() - sb, c.z() - sc,
                 [&](const ClipVertex& x, const ClipVertex& y, const ClipVertex& z) {
                   const double nzA = 0.5 * (y.p - x.p).cross(z.p - x.p).z();  // n_z dS
                   // d = q_z - s and s, linear over the piece from the corners' values.
                   const double dx = x.p.z() - x.w.dot(sv), dy = y.p.z() - y.w.dot(sv),
                                dz = z.p.z() - z.w.dot(sv);
                   const double qx[3] = {x.p.x(), y.p.x(), z.p.x()};
                   const double qy[3] = {x.p.y(), y.p.y(), z.p.y()};
                   const double d[3] = {dx, dy, dz};
                   double sum[3] = {x.p.z() + x.w.dot(sv), y.p.z() + y.w.dot(sv),
                                    z.p.z() + z.w.dot(sv)};  // q_z + s
                   // Integral of a product of two linear fields u v over the piece:
                   // A (sum u_i v_i + sum u_i sum v_i) / 12.
                   auto product = [&](const double* u, const double* w) {
                     return (u[0] * w[0] + u[1] * w[1] + u[2] * w[2] +
                             (u[0] + u[1] + u[2]) * (w[0] + w[1] + w[2])) /
                            12.0;
                   };
                   v += nzA * (d[0] + d[1] + d[2]) / 3.0;
                   vx += nzA * product(d, qx);
                   vy += nzA * product(d, qy);
                   vz += nzA * 0.5 * product(d, sum);
                 });
  };
  for (const Face& f : mesh.faces()) {
    triangle(f.v[0], f.v[1], f.v[2]);
    if (f.isQuad())
      triangle(f.v[0], f.v[2], f.v[3]);
  }
  // The fields (0, 0, d), (0, 0, x d), (0, 0, y d), (0, 0, (q_z^2 - s^2) / 2) have divergence
  // 1, x, y, q_z and vanish on the wave surface, which closes the immersed body; the rest of
  // its boundary is the wetted hull with the hull's outward normal, so each volume integral is
  // the hull integral alone.
  ImmersedVolume out;
  out.volume = v;
  if (v > 0.0)
    out.centroid = Vec3(vx / v, vy / v, vz / v);
  return out;
}

std::vector<GzPoint> gzCurveInWave(const Mesh& mesh, double mass, const Vec3& cog,
                                   const std::vector<double>& heels, const StaticWave& wave,
                                   const FloatOptions& options) {
  if (!(mass > 0.0) || !std::isfinite(mass))
    throw InputError("mass must be positive");
  const double target = mass / options.rho;
  const double size = mesh.bounds().extent().norm();
  // Residuals: volume error (relative) and the longitudinal lever x_B - x_G over the size.
  auto residual = [&](double draft, double heel, double trim, ImmersedVolume& iv) {
    iv = immersedVolume(mesh, {draft, heel, trim}, wave);
    const Vec3 g = rotationEB(heel, trim, 0.0) * cog;
    return Eigen::Vector2d((iv.volume - target) / target,
                           iv.volume > 0.0 ? (iv.centroid.x() - g.x()) / size : 1.0);
  };
  std::vector<GzPoint> out;
  double draft = draftForDisplacement(mesh, mass, 0.0, 0.0, options);
  double trim = 0.0;
  for (double heel : heels) {
    GzPoint pt;
    pt.heel = heel;
    double d = draft, t = trim;
    ImmersedVolume iv;
    for (int it = 0; it < options.maxIterations; ++it) {
      const Eigen::Vector2d r = residual(d, heel, t, iv);
      if (r.cwiseAbs().maxCoeff() <= 1e2 * options.tolerance) {
        pt.converged = true;
        break;
      }
      const double hd = 1e-6 * size, ht = 1e-7;
      ImmersedVolume tmp;
      Eigen::Matrix2d j;
      j.col(0) = (residual(d + hd, heel, t, tmp) - r) / hd;
      j.col(1) = (residual(d, heel, t + ht, tmp) - r) / ht;
      Eigen::Vector2d step = j.fullPivLu().solve(-r);
      if (!step.allFinite())
        break;
      // Keep the steps moderate: a tenth of the size in draft, 0.1 rad in trim.
      const double scale =
          std::max({1.0, std::abs(step[0]) / (0.1 * size), std::abs(step[1]) / 0.1});
      d += step[0] / scale;
      t += step[1] / scale;
    }
    pt.draft = d;
    pt.trim = t;
    if (pt.converged) {
      const Vec3 g = rotationEB(heel, t, 0.0) * cog;
      pt.gz = g.y() - iv.centroid.y();
      draft = d;
      trim = t;
    } else {
      pt.gz = kNaN;
    }
    out.push_back(pt);
  }
  return out;
}

}  // namespace seaway::geometry
