// The body-nonlinear pressure integration (hydro::NonlinearPressureForce) against a plain
// integration written here: the incident pressure from the scalar WaveField::pressure (libm
// cosine and exponential, one point at a time, no skipping of dry vertices) at every corner
// of every triangle, each triangle clipped at the wave and integrated on its own. This checks
// what the fast path adds: vertices sorted by height, blocks of dry vertices whose pressure
// is skipped and the skipped ones that wetted triangles need evaluated afterwards, chunked
// sums and threads.

#include <cmath>
#include <vector>

#include "seaway/geometry/clip.h"
#include "seaway/geometry/generators.h"
#include "seaway/hydro/pressure_forces.h"
#include "seaway/parallel.h"
#include "seaway/waves/irregular_sea.h"
#include "seaway/waves/spectrum.h"
#include "seaway/waves/wave_field.h"
#include "seaway_test.h"

namespace seaway::hydro {
namespace {

constexpr double kRho = kRhoSeaWater;
constexpr double kG = kGravity;

// Steep short-crested sea (Hs 6 m, Tp 8 s, cos-2s s = 2): its waterline crosses many panels.
waves::WaveField steepSea(unsigned seed) {
  const waves::JonswapSpectrum s(6.0, 2.0 * kPi / 8.0, 3.3);
  waves::IrregularSeaParams p;
  p.componentCount = 60;
  p.meanDirection = 0.4;
  p.spreading = waves::Spreading(waves::SpreadingType::kCos2s, 2.0);
  p.seed = seed;
  return waves::makeIrregularSea(s, p);
}

Vec6 plainIntegration(const geometry::Mesh& hull, double t, const Vec3& pos, const Mat3& R,
                      const waves::WaveField& w, double ramp, double& wetted) {
  const geometry::Mesh tri = hull.triangulated();
  Vec3 f = Vec3::Zero(), m = Vec3::Zero();
  wetted = 0.0;
  for (const geometry::Face& face : tri.faces()) {
    Vec3 r[3];
    double h[3], p[3];
    for (int c = 0; c < 3; ++c) {
      const Vec3 e = R * tri.vertices()[static_cast<std::size_t>(face.v[c])] + pos;
      r[c] = e - pos;
      h[c] = e.z() - ramp * w.elevation(t, e.x(), e.y());
      p[c] = -kRho * kG * e.z() + ramp * w.pressure(t, e);
    }
    geometry::clipTriangle(
        r[0], r[1], r[2], h[0], h[1], h[2],
        [&](const geometry::ClipVertex& a, const geometry::ClipVertex& b,
            const geometry::ClipVertex& c) {
          const double pa = a.w[0] * p[0] + a.w[1] * p[1] + a.w[2] * p[2];
          const double pb = b.w[0] * p[0] + b.w[1] * p[1] + b.w[2] * p[2];
          const double pc = c.w[0] * p[0] + c.w[1] * p[1] + c.w[2] * p[2];
          const Vec3 area = 0.5 * (b.p - a.p).cross(c.p - a.p);
          f -= (pa + pb + pc) / 3.0 * area;
          // int p r dA for linear p and r: A/12 (sum p (r_a + r_b + r_c) + sum p_i r_i).
          const Vec3 pr =
              ((pa + pb + pc) * (a.p + b.p + c.p) + pa * a.p + pb * b.p + pc * c.p) / 12.0;
          m -= pr.cross(area);
          wetted += area.norm();
        });
  }
  Vec6 tau;
  tau << R.transpose() * f, R.transpose() * m;
  return tau;
}

struct Pose {
  double t, heave, roll, pitch, yaw, ramp;
};

TEST(NonlinearPressure, MatchesAPlainIntegrationOfTheScalarWaveInSteepSeas) {
  // S175 with sides to 15.4 m (many dry vertices), rolled and pitched in a steep sea, at
  // several times, with the wave ramp at 1 and partly on.
  const geometry::Mesh hull = geometry::makeS175(600, 15.4);
  const waves::WaveField sea = steepSea(5);
  ASSERT_GT(4.0 * std::sqrt(sea.variance()), 5.5);
  NonlinearPressureForce fast(hull, kRho, kG);
  const Pose poses[] = {{3.0, 0.0, 0.0, 0.0, 0.0, 1.0},
                        {17.5, -0.8, 0.25, 0.04, 0.3, 1.0},
                        {41.2, 1.1, -0.35, -0.05, -2.0, 1.0},
                        {8.8, 0.4, 0.1, 0.02, 1.2, 0.45}};
  for (const Pose& q : poses) {
    const Mat3 R = rotationEB(q.roll, q.pitch, q.yaw);
    const Vec3 pos(12.0, -4.0, q.heave);
    double wettedRef = 0.0;
    const Vec6 ref = plainIntegration(hull, q.t, pos, R, sea, q.ramp, wettedRef);
    const Vec6 got = fast.force(q.t, pos, R, &sea, q.ramp);
    const double scale = ref.head<3>().norm();
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(got[d], ref[d], 1e-9 * scale) << "t " << q.t << " dof " << d;
    for (int d = 3; d < 6; ++d)
      EXPECT_NEAR(got[d], ref[d], 1e-9 * scale * 175.0) << "t " << q.t << " dof " << d;
    EXPECT_NEAR(fast.wettedArea(), wettedRef, 1e-9 * wettedRef);
    // The scene's per-vertex pressure (in mesh order) is the total pressure where wet.
    const Eigen::VectorXd pv = fast.vertexPressure();
    const Eigen::Matrix3Xd xv = fast.vertexPositions();
    ASSERT_EQ(pv.size(), static_cast<Eigen::Index>(hull.vertexCount()));
    for (std::size_t i = 0; i < hull.vertexCount(); i += 37) {
      const Vec3 e = R * hull.vertices()[i] + pos;
      EXPECT_NEAR((xv.col(static_cast<Eigen::Index>(i)) - e).norm(), 0.0, 1e-9);
      const double h = e.z() - q.ramp * sea.elevation(q.t, e.x(), e.y());
      if (h < -1e-6) {
        EXPECT_NEAR(pv[static_cast<Eigen::Index>(i)],
                    -kRho * kG * e.z() + q.ramp * sea.pressure(q.t, e), 1e-6);
      } else if (h > 1e-6) {
        EXPECT_EQ(pv[static_cast<Eigen::Index>(i)], 0.0);
      }
    }
  }
}

TEST(NonlinearPressure, SameBitsOnOneAndTwoThreads) {
  const geometry::Mesh hull = geometry::makeS175(1200, 15.4);
  const waves::WaveField sea = steepSea(9);
  const Mat3 R = rotationEB(0.2, -0.03, 0.7);
  const Vec3 pos(-30.0, 8.0, 0.6);
  setStageThreads(1);
  NonlinearPressureForce one(hull, kRho, kG);
  const Vec6 a = one.force(21.0, pos, R, &sea);
  setStageThreads(2);
  NonlinearPressureForce two(hull, kRho, kG);
  const Vec6 b = two.force(21.0, pos, R, &sea);
  setStageThreads(1);
  for (int d = 0; d < 6; ++d)
    EXPECT_EQ(a[d], b[d]) << "dof " << d;
  EXPECT_EQ(one.wettedArea(), two.wettedArea());
}

TEST(WaveFieldSkip, SkipsOnlyWholeBlocksAboveTheWaveAndLeavesTheRestUnchanged) {
  const waves::WaveField sea = steepSea(2);
  // Points on a vertical line pattern from 10 m below to 10 m above still water, sorted.
  const int n = 700;
  Eigen::Matrix3Xd pts(3, n);
  for (int i = 0; i < n; ++i)
    pts.col(i) = Vec3(3.0 * std::sin(0.37 * i), 2.0 * std::cos(0.11 * i), -10.0 + 20.0 * i / n);
  Eigen::VectorXd eta(n), p(n), etaSkip(n), pSkip(n);
  std::vector<unsigned char> skipped(static_cast<std::size_t>(n), 9);
  waves::WaveWorkspace ws;
  sea.evaluate(4.0, pts, eta, p, ws);
  sea.evaluate(4.0, pts, etaSkip, pSkip, ws, waves::WaveField::PressureSkip{skipped.data(), 0.8});
  int nSkipped = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(eta[i], etaSkip[i]);
    ASSERT_LE(skipped[static_cast<std::size_t>(i)], 1);
    if (skipped[static_cast<std::size_t>(i)] == 0) {
      EXPECT_EQ(p[i], pSkip[i]) << i;
    } else {
      ++nSkipped;
      EXPECT_GT(pts(2, i) - 0.8 * eta[i], 0.0) << i;
      EXPECT_EQ(pSkip[i], 0.0);
    }
  }
  // The upper third or so is above every crest of this sea; the lower half never is.
  EXPECT_GT(nSkipped, n / 4);
  EXPECT_LT(nSkipped, n / 2 + 20);
}

TEST(WaveFieldSkip, TheAmplitudeBoundLeavesOnlyBlocksProvenAboveTheWaveUnfinished) {
  // Points from 10 m below to 14 m above still water in a sea whose amplitudes sum to more
  // than 7 m: the blocks a partial sum proves dry keep no elevation (skipped 3); every other
  // point has the bits of the evaluation without the bound, and the unfinished ones evaluated
  // again have the full evaluation's bits.
  const waves::WaveField sea = steepSea(3);
  double amplitudeSum = 0.0;
  for (const waves::WaveComponent& c : sea.components())
    amplitudeSum += c.amplitude;
  ASSERT_GT(amplitudeSum, 7.0);
  const int n = 900;
  Eigen::Matrix3Xd pts(3, n);
  for (int i = 0; i < n; ++i)
    pts.col(i) = Vec3(40.0 * std::sin(0.37 * i), 9.0 * std::cos(0.11 * i), -10.0 + 24.0 * i / n);
  for (const double scale : {1.0, 0.6}) {
    Eigen::VectorXd eta(n), p(n), etaB(n), pB(n);
    std::vector<unsigned char> skipped(static_cast<std::size_t>(n), 9);
    waves::WaveWorkspace ws;
    sea.evaluate(7.0, pts, eta, p, ws);
    sea.evaluate(7.0, pts, etaB, pB, ws,
                 waves::WaveField::PressureSkip{skipped.data(), scale, true});
    std::vector<int> unfinished;
    int dry = 0;
    for (int i = 0; i < n; ++i) {
      const unsigned char s = skipped[static_cast<std::size_t>(i)];
      ASSERT_TRUE(s == 0 || s == 1 || s == 3) << i;
      if (s == 3) {
        unfinished.push_back(i);
        EXPECT_TRUE(std::isnan(etaB[i]));
        EXPECT_EQ(pB[i], 0.0);
        // Proven dry: above the wave by the whole elevation.
        EXPECT_GT(pts(2, i) - scale * eta[i], 0.0) << i;
        continue;
      }
      EXPECT_EQ(etaB[i], eta[i]) << i;
      if (s == 0) {
        EXPECT_EQ(pB[i], p[i]) << i;
      } else {
        ++dry;
        EXPECT_GT(pts(2, i) - scale * eta[i], 0.0) << i;
      }
    }
    // The bound proves a good share dry, yet not all the dry points (near the crests it
    // cannot), and nothing below the lowest trough.
    EXPECT_GT(unfinished.size(), static_cast<std::size_t>(n / 8)) << scale;
    EXPECT_GT(dry, 0) << scale;
    for (const int i : unfinished)
      EXPECT_GT(pts(2, i), -scale * amplitudeSum);
    const auto m = static_cast<Eigen::Index>(unfinished.size());
    Eigen::Matrix3Xd again(3, m);
    for (Eigen::Index i = 0; i < m; ++i)
      again.col(i) = pts.col(unfinished[static_cast<std::size_t>(i)]);
    Eigen::VectorXd etaA(m), pA(m);
    sea.evaluate(7.0, again, etaA, pA, ws);
    for (Eigen::Index i = 0; i < m; ++i) {
      EXPECT_EQ(etaA[i], eta[unfinished[static_cast<std::size_t>(i)]]);
      EXPECT_EQ(pA[i], p[unfinished[static_cast<std::size_t>(i)]]);
    }
  }
}

}  // namespace
}  // namespace seaway::hydro
