// GZ on a static wave (geometry::gzCurveInWave, immersedVolume) against an independent
// calculation written here: the immersed volume and its centroid integrated column by column
// over a grid of vertical lines in the earth-aligned axes, each line cut by the hull's own
// shape (the analytic box or Wigley hull, not its panel mesh) and by the wave surface above
// it; the exact interval of a box by slabs, a Wigley line sampled finely. At the pose the panel
// method balances (draft and trim at each heel), the columns must give the displacement and
// GZ within 0.5 %.

#include "seaway/geometry/wave_hydrostatics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "seaway/frames.h"
#include "seaway/geometry/generators.h"
#include "seaway/geometry/hydrostatics.h"

namespace seaway::geometry {
namespace {

struct Moments {
  double v = 0.0, x = 0.0, y = 0.0, z = 0.0;
};

// Integrates, over a grid of nx by ny vertical lines covering |q_x| <= ex, |q_y| <= ey, the
// parts of each line inside the hull (`inside` returns the intervals of q_z, sorted) and below
// the wave surface.
Moments columns(
    const std::function<void(double, double, std::vector<std::pair<double, double>>&)>& inside,
    double ex, double ey, int nx, int ny, double zw, const StaticWave& w) {
  Moments m;
  const double hx = 2.0 * ex / nx, hy = 2.0 * ey / ny;
  std::vector<std::pair<double, double>> iv;
  for (int i = 0; i < nx; ++i) {
    const double qx = -ex + (i + 0.5) * hx;
    const double s = zw + w.elevation(qx);
    for (int j = 0; j < ny; ++j) {
      const double qy = -ey + (j + 0.5) * hy;
      iv.clear();
      inside(qx, qy, iv);
      for (const auto& [lo, hiHull] : iv) {
        const double hi = std::min(hiHull, s);
        if (hi <= lo)
          continue;
        const double dv = (hi - lo) * hx * hy;
        m.v += dv;
        m.x += qx * dv;
        m.y += qy * dv;
        m.z += 0.5 * (hi * hi - lo * lo) * hx * hy;
      }
    }
  }
  return m;
}

// A box |p_x| <= L/2, |p_y| <= B/2, zb <= p_z <= zt in the body frame, placed by R: the
// interval of a vertical earth line inside it, by slabs.
void boxLine(const Mat3& r, double l, double b, double zb, double zt, double qx, double qy,
             std::vector<std::pair<double, double>>& iv) {
  // p(t) = R^T (qx, qy, t) = p0 + t e, e = R^T e_z.
  const Vec3 p0 = r.transpose() * Vec3(qx, qy, 0.0);
  const Vec3 e = r.transpose() * Vec3::UnitZ();
  double lo = -1e9, hi = 1e9;
  const double mins[3] = {-0.5 * l, -0.5 * b, zb}, maxs[3] = {0.5 * l, 0.5 * b, zt};
  for (int k = 0; k < 3; ++k) {
    if (std::abs(e[k]) < 1e-15) {
      if (p0[k] < mins[k] || p0[k] > maxs[k])
        return;
      continue;
    }
    double t0 = (mins[k] - p0[k]) / e[k], t1 = (maxs[k] - p0[k]) / e[k];
    if (t0 > t1)
      std::swap(t0, t1);
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
  }
  if (hi > lo)
    iv.emplace_back(lo, hi);
}

// The Wigley hull y = B/2 (1 - (2x/L)^2)(1 - (z/T)^2) below z = 0, wall-sided above to zt:
// a vertical earth line sampled at n points from zlo to zhi, runs of inside points joined.
void wigleyLine(const Mat3& r, double l, double b, double t, double zt, double qx, double qy,
                double zlo, double zhi, int n, std::vector<std::pair<double, double>>& iv) {
  const double h = (zhi - zlo) / n;
  bool in = false;
  double start = 0.0;
  for (int k = 0; k < n; ++k) {
    const double qz = zlo + (k + 0.5) * h;
    const Vec3 p = r.transpose() * Vec3(qx, qy, qz);
    const double xi = 2.0 * p.x() / l;
    const double zp = std::min(p.z(), 0.0) / t;
    const bool inside = std::abs(xi) <= 1.0 && p.z() >= -t && p.z() <= zt &&
                        std::abs(p.y()) <= 0.5 * b * (1.0 - xi * xi) * (1.0 - zp * zp);
    if (inside && !in)
      start = qz - 0.5 * h;
    if (!inside && in)
      iv.emplace_back(start, qz - 0.5 * h);
    in = inside;
  }
  if (in)
    iv.emplace_back(start, zhi);
}

struct Ship {
  Mesh mesh;
  std::function<void(const Mat3&, double, double, std::vector<std::pair<double, double>>&)> line;
  double ex, ey;
  int nx, ny;
};

void checkAgainstColumns(const Ship& ship, double mass, const Vec3& cog, const StaticWave& wave,
                         const std::vector<double>& heels) {
  const std::vector<GzPoint> gz = gzCurveInWave(ship.mesh, mass, cog, heels, wave);
  double gzMax = 0.0;
  for (const GzPoint& p : gz) {
    ASSERT_TRUE(p.converged) << "heel " << rad2deg(p.heel);
    gzMax = std::max(gzMax, std::abs(p.gz));
  }
  const double zBase = baselineZ(ship.mesh);
  for (const GzPoint& p : gz) {
    const Mat3 r = rotationEB(p.heel, p.trim, 0.0);
    const double zw = (zBase + p.draft) * r(2, 2);
    const Moments m =
        columns([&](double qx, double qy,
                    std::vector<std::pair<double, double>>& iv) { ship.line(r, qx, qy, iv); },
                ship.ex, ship.ey, ship.nx, ship.ny, zw, wave);
    SCOPED_TRACE("heel " + std::to_string(rad2deg(p.heel)) + " deg");
    EXPECT_NEAR(m.v, mass / kRhoSeaWater, 0.005 * mass / kRhoSeaWater);
    const Vec3 g = r * cog;
    EXPECT_NEAR(g.y() - m.y / m.v, p.gz, 0.005 * gzMax);
    // Balanced in trim: the columns' centroid under G as well (0.5 % of the length).
    EXPECT_NEAR(m.x / m.v, g.x(), 0.005 * ship.ex);
  }
}

TEST(WaveGz, StillWaterIsTheHydrostaticsOfTheMesh) {
  const Mesh box = makeBox(100.0, 20.0, 6.0, 12.0, 3000);
  const FloatingPosition pos{6.3, deg2rad(12.0), deg2rad(0.4)};
  const ImmersedVolume iv = immersedVolume(box, pos, StaticWave{120.0, 0.0, 0.0});
  const Hydrostatics h = hydrostatics(box, pos);
  EXPECT_NEAR(iv.volume, h.volume, 1e-9 * h.volume);
  const Vec3 cb = rotationEB(pos.heel, pos.trim, 0.0) * h.centreOfBuoyancy;
  EXPECT_NEAR((iv.centroid - cb).norm(), 0.0, 1e-9 * 100.0);
}

TEST(WaveGz, BoxBargeOnACrestAndInATroughAgainstColumns) {
  // 100 x 20 x 12 m barge at 6 m draft, KG 7 m, on a wave of its length and steepness 1/20,
  // crest and trough amidships.
  const double l = 100.0, b = 20.0, t = 6.0, dDepth = 12.0;
  Ship ship;
  ship.mesh = makeBox(l, b, t, dDepth, 12000);
  ship.line = [&](const Mat3& r, double qx, double qy, std::vector<std::pair<double, double>>& iv) {
    boxLine(r, l, b, -t, dDepth - t, qx, qy, iv);
  };
  ship.ex = 0.55 * l;
  ship.ey = 0.65 * b;
  ship.nx = 600;
  ship.ny = 400;
  const double mass = kRhoSeaWater * l * b * t;
  const Vec3 cog(0.0, 0.0, 7.0 - t);
  const std::vector<double> heels = {deg2rad(5.0), deg2rad(15.0), deg2rad(30.0)};
  checkAgainstColumns(ship, mass, cog, StaticWave{l, l / 20.0, 0.0}, heels);
  checkAgainstColumns(ship, mass, cog, StaticWave{l, l / 20.0, 0.5 * l}, heels);
}

TEST(WaveGz, WigleyHullOnACrestAndInATroughAgainstColumns) {
  // Classic Wigley hull L 100 m, B 10 m, T 6.25 m, sides to 10 m; KG 4 m above the base.
  const double l = 100.0, b = 10.0, t = 6.25, dDepth = 10.0;
  Ship ship;
  ship.mesh = makeWigley(l, b, t, dDepth, {0.0, 0.0, 0.0}, 20000);
  ship.line = [&](const Mat3& r, double qx, double qy, std::vector<std::pair<double, double>>& iv) {
    wigleyLine(r, l, b, t, dDepth - t, qx, qy, -1.2 * t, 1.2 * (dDepth - t), 1500, iv);
  };
  ship.ex = 0.55 * l;
  ship.ey = 0.9 * b;
  ship.nx = 300;
  ship.ny = 160;
  const Hydrostatics upright = hydrostatics(ship.mesh, {t, 0.0, 0.0});
  const double mass = kRhoSeaWater * upright.volume;
  const Vec3 cog(0.0, 0.0, 4.0 - t);
  const std::vector<double> heels = {deg2rad(10.0), deg2rad(25.0)};
  checkAgainstColumns(ship, mass, cog, StaticWave{l, l / 25.0, 0.0}, heels);
  checkAgainstColumns(ship, mass, cog, StaticWave{l, l / 25.0, 0.5 * l}, heels);
}

}  // namespace
}  // namespace seaway::geometry
