// Impulse response functions (forward transform against a closed form, round trip on panel
// method coefficients, Ogilvie's A_inf), the radiation memory force, RAOs and the coefficient
// cache.

#include "seaway/hydro/irf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>

#include "seaway/geometry/generators.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/bem_cache.h"
#include "seaway/hydro/radiation_forces.h"
#include "seaway/hydro/rao.h"
#include "seaway/system/force_model.h"
#include "seaway_test.h"

namespace seaway::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// B(w) = w^2 exp(-w^2 / a^2) has K(t) = (2/pi) (sqrt(pi) a^3 / 4) (1 - a^2 t^2 / 2)
// exp(-a^2 t^2 / 4) (differentiate int exp(-w^2/a^2) cos(w t) dw twice in t).
TEST(ImpulseResponse, MatchesTheClosedFormTransform) {
  const double a = 1.2;
  std::vector<double> w;
  std::vector<Mat6> b;
  for (int i = 1; i <= 600; ++i) {
    w.push_back(6.0 * a * i / 600.0);
    b.push_back(Mat6::Identity() * w.back() * w.back() * std::exp(-w.back() * w.back() / (a * a)));
  }
  std::vector<double> t;
  for (int i = 0; i <= 100; ++i)
    t.push_back(0.1 * i);
  ImpulseResponseOptions o;
  o.tailFactor = 1.0;  // B is negligible past 6 a
  const std::vector<Mat6> k = retardationFunction(w, b, t, o);
  const double peak = (2.0 / kPi) * std::sqrt(kPi) * a * a * a / 4.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double x = a * t[i];
    const double exact = peak * (1.0 - x * x / 2.0) * std::exp(-x * x / 4.0);
    EXPECT_NEAR(k[i](2, 2), exact, 2e-4 * peak) << "t = " << t[i];
    EXPECT_NEAR(k[i](0, 1), 0.0, 1e-12);
  }
}

CoefficientDatabase hemisphereDatabase() {
  const geometry::Mesh wetted = wettedSurface(geometry::makeHemisphere(1.0, 300));
  BemOptions o;
  o.rho = 1000.0;
  o.lid = true;
  std::vector<double> w;
  for (int i = 1; i <= 30; ++i)
    w.push_back(0.2 * i);  // K a = w^2 / g up to 3.7
  return makeDatabase(solveBem(wetted, w, {0.0, kPi / 4.0, kPi / 2.0, 3.0 * kPi / 4.0, kPi}, o),
                      Mat6::Zero(), 1000.0, kGravity, 1.0);
}

const CoefficientDatabase& hemisphere() {
  static const CoefficientDatabase db = hemisphereDatabase();
  return db;
}

// K transformed back reproduces B and A over the solved band within 2 % of each term's peak
// (A with Ogilvie's A_inf), and Ogilvie's A_inf lies near the direct infinite-frequency solve.
TEST(ImpulseResponse, RoundTripReproducesTheCoefficients) {
  const CoefficientDatabase& db = hemisphere();
  const ImpulseResponse irf = impulseResponse(db);
  EXPECT_GT(irf.duration(), 5.0);
  for (int d : {0, 2, 4}) {
    double peakB = 0.0, peakA = 0.0;
    for (std::size_t i = 0; i < db.omegas.size(); ++i) {
      peakB = std::max(peakB, std::abs(db.damping[i](d, d)));
      peakA = std::max(peakA, std::abs(db.addedMass[i](d, d)));
    }
    for (std::size_t i = 0; i < db.omegas.size(); ++i) {
      const double w = db.omegas[i];
      EXPECT_NEAR(dampingFromKernel(irf, w)(d, d), db.damping[i](d, d), 0.02 * peakB)
          << "mode " << d << " omega " << w;
      EXPECT_NEAR(addedMassFromKernel(irf, w)(d, d), db.addedMass[i](d, d), 0.02 * peakA)
          << "mode " << d << " omega " << w;
    }
  }
  // Heave of the hemisphere: A33(inf) = rho (2 pi a^3 / 3) / 2 (Hulme 1982; 1000 pi / 3 here).
  ASSERT_TRUE(irf.addedMassInfiniteDirect.has_value());
  EXPECT_REL_NEAR((*irf.addedMassInfiniteDirect)(2, 2), 1000.0 * kPi / 3.0, 0.04);
  EXPECT_REL_NEAR(irf.addedMassInfiniteOgilvie(2, 2), 1000.0 * kPi / 3.0, 0.04);
  EXPECT_LT(irf.addedMassInfiniteSpread(2, 2), 0.02 * irf.addedMassInfiniteOgilvie(2, 2));
  // K of a passive body: K33(0) = (2/pi) int B33 > 0.
  EXPECT_GT(irf.kernel[0](2, 2), 0.0);
}

// nu = cos(w t) in the given modes at the accepted steps dt, 2 dt, ... up to tEnd: the history
// of f's run state then.
RadiationMemoryForce::History driveHarmonically(const RadiationMemoryForce& f, double dt,
                                                double tEnd, double w,
                                                std::initializer_list<int> modes) {
  Eigen::VectorXd empty(0);
  const std::unique_ptr<system::ModelData> data = f.makeData();
  system::ShipKinematics k;
  const int n = static_cast<int>(std::lround(tEnd / dt));
  for (int i = 1; i <= n; ++i) {
    k.t = i * dt;
    k.nu = Vec6::Zero();
    for (int m : modes)
      k.nu[m] = std::cos(w * k.t);
    const system::StageContext ctx{k, empty, empty, empty, data.get()};
    f.afterStep(ctx, dt);
  }
  return static_cast<const RadiationMemoryForce::History&>(*data);
}

// In steady oscillation nu = cos(w t) the memory integral is B(w) cos(w t) + w (A_inf - A(w))
// sin(w t) (the relations above): the discrete convolution of the force model reproduces it.
TEST(RadiationMemoryForce, SteadyOscillationGivesTheFrequencyDomainForce) {
  const CoefficientDatabase& db = hemisphere();
  const ImpulseResponse irf = impulseResponse(db);
  const double dt = 0.01, w = 2.4, tEnd = 40.0;
  const RadiationMemoryForce f(irf, dt);
  const RadiationMemoryForce::History h = driveHarmonically(f, dt, tEnd, w, {kHeave});
  const Mat6 B = dampingFromKernel(irf, w);
  const Mat6 A = addedMassFromKernel(irf, w);
  for (double c : {0.0, 0.5, 1.0}) {
    const double t = tEnd + c * dt;
    Vec6 nu = Vec6::Zero();
    nu[kHeave] = std::cos(w * t);
    const Vec6 F = f.memoryForce(h, t, nu);
    const double expect = -(B(2, 2) * std::cos(w * t) +
                            w * (irf.addedMassInfinite(2, 2) - A(2, 2)) * std::sin(w * t));
    EXPECT_NEAR(F[kHeave], expect, 0.01 * B(2, 2)) << "stage " << c;
  }
}

// At forward speed U the heave velocity nu_3 = cos(w t) also drives a pitch moment
// U Re{[A33(w) + B33(w) / (i w)] e^{i w t}} = U (A33 cos + B33 / w sin), and the sway velocity
// a yaw moment -U (A22 cos + B22 / w sin): the frequency-domain form of the speed terms
// (rao.h). The hemisphere's normals all pass through its centre (the origin), so it has no
// moments of its own and the pitch and yaw moments are the speed terms alone.
TEST(RadiationMemoryForce, ForwardSpeedTermsGiveTheFrequencyDomainMoments) {
  const CoefficientDatabase& db = hemisphere();
  const ImpulseResponse irf = impulseResponse(db);
  const double dt = 0.01, w = 1.6, speed = 3.0, tEnd = 40.0;
  const RadiationMemoryForce f(irf, dt, speed), still(irf, dt);
  const RadiationMemoryForce::History h = driveHarmonically(f, dt, tEnd, w, {kHeave, kSway});
  const RadiationMemoryForce::History hStill =
      driveHarmonically(still, dt, tEnd, w, {kHeave, kSway});
  const double a33 = addedMassFromKernel(irf, w)(2, 2), b33 = dampingFromKernel(irf, w)(2, 2);
  const double a22 = addedMassFromKernel(irf, w)(1, 1), b22 = dampingFromKernel(irf, w)(1, 1);
  const double scale = speed * std::hypot(a33, b33 / w);
  const double scaleYaw = speed * std::hypot(a22, b22 / w);
  for (double c : {0.0, 0.5, 1.0}) {
    const double t = tEnd + c * dt;
    Vec6 nu = Vec6::Zero();
    nu[kHeave] = nu[kSway] = std::cos(w * t);
    const Vec6 F = f.memoryForce(h, t, nu);
    const double expect = speed * (a33 * std::cos(w * t) + b33 / w * std::sin(w * t));
    const double expectYaw = -speed * (a22 * std::cos(w * t) + b22 / w * std::sin(w * t));
    EXPECT_NEAR(F[kPitch], expect, 0.005 * scale) << "stage " << c;  // measured 0.05 %
    EXPECT_NEAR(F[kYaw], expectYaw, 0.005 * scaleYaw) << "stage " << c;
    // At zero speed nothing of it.
    const Vec6 F0 = still.memoryForce(hStill, t, nu);
    EXPECT_NEAR(F0[kPitch], 0.0, 1e-3 * scale);
    EXPECT_NEAR(F0[kYaw], 0.0, 1e-3 * scaleYaw);
  }
}

// int_t^Tc K of the piecewise-linear kernel: against a fine midpoint sum of K(t).
TEST(ImpulseResponse, KernelTailIntegral) {
  const ImpulseResponse irf = impulseResponse(hemisphere());
  const double tc = irf.duration();
  const std::vector<Mat6> tail = kernelTailIntegrals(irf, {0.0, 0.37 * irf.dt, 1.3, tc, tc + 1.0});
  auto midpoint = [&](double t0) {
    const int n = 200000;
    double s = 0.0;
    for (int i = 0; i < n; ++i)
      s += irf.at(t0 + (tc - t0) * (i + 0.5) / n)(2, 2) * (tc - t0) / n;
    return s;
  };
  const double scale = irf.kernel[0](2, 2) * tc;
  EXPECT_NEAR(tail[0](2, 2), midpoint(0.0), 1e-6 * scale);
  EXPECT_NEAR(tail[1](2, 2), midpoint(0.37 * irf.dt), 1e-6 * scale);
  EXPECT_NEAR(tail[2](2, 2), midpoint(1.3), 1e-6 * scale);
  EXPECT_EQ(tail[3], Mat6::Zero());
  EXPECT_EQ(tail[4], Mat6::Zero());
  // int_0^inf K = B(0) = 0: the truncated kernel's whole integral is small against its scale.
  EXPECT_LT(std::abs(tail[0](2, 2)), 0.01 * scale);
}

// One degree of freedom: xi = X / (C - w^2 (M + A) + i w B).
TEST(Rao, OneDegreeOfFreedomIsTheTransferFunction) {
  Mat6 M = Mat6::Identity() * 10.0, A = Mat6::Identity() * 5.0, B = Mat6::Identity() * 2.0;
  Mat6 C = Mat6::Identity() * 100.0;
  Vec6c X = Vec6c::Zero();
  X[kHeave] = {30.0, 10.0};
  std::array<bool, 6> free{false, false, true, false, false, false};
  const double w = 2.0;
  const Vec6c xi = solveMotions(M, A, B, C, X, w, free);
  const std::complex<double> expect = X[kHeave] / std::complex<double>(100.0 - 4.0 * 15.0, 4.0);
  EXPECT_NEAR(std::abs(xi[kHeave] - expect), 0.0, 1e-12);
  EXPECT_EQ(xi[kRoll], std::complex<double>(0.0));
}

// Salvesen-Tuck-Faltinsen speed terms: heave-pitch coupling gains U-dependent terms, the
// diagonal heave terms stay; zero speed changes nothing.
TEST(Rao, SpeedCorrections) {
  Mat6 A = Mat6::Identity() * 3.0, B = Mat6::Identity() * 2.0;
  const Mat6 A0 = A;
  applySpeedCorrections(A, B, 1.0, 0.0);
  EXPECT_EQ(A, A0);
  applySpeedCorrections(A, B, 2.0, 5.0);
  EXPECT_DOUBLE_EQ(A(2, 4), -5.0 / 4.0 * 2.0);
  EXPECT_DOUBLE_EQ(B(2, 4), 5.0 * 3.0);
  EXPECT_DOUBLE_EQ(A(4, 2), 5.0 / 4.0 * 2.0);
  EXPECT_DOUBLE_EQ(B(4, 2), -5.0 * 3.0);
  EXPECT_DOUBLE_EQ(A(4, 4), 3.0 + 25.0 / 4.0 * 3.0);
  EXPECT_DOUBLE_EQ(A(2, 2), 3.0);
  // Sway-yaw: A26 = A26' + U/w^2 B22', B26 = B26' - U A22', A66 = A66' + U^2/w^2 A22'.
  EXPECT_DOUBLE_EQ(A(1, 5), 5.0 / 4.0 * 2.0);
  EXPECT_DOUBLE_EQ(B(1, 5), -5.0 * 3.0);
  EXPECT_DOUBLE_EQ(A(5, 5), 3.0 + 25.0 / 4.0 * 3.0);
  EXPECT_DOUBLE_EQ(B(5, 5), 2.0 + 25.0 / 4.0 * 2.0);
  // A surge-heave coupling gives the surge-pitch pair by the same pattern.
  Mat6 A2 = Mat6::Zero(), B2 = Mat6::Zero();
  A2(0, 2) = A2(2, 0) = 1.5;
  B2(0, 2) = B2(2, 0) = 0.5;
  applySpeedCorrections(A2, B2, 2.0, 5.0);
  EXPECT_DOUBLE_EQ(A2(0, 4), -5.0 / 4.0 * 0.5);
  EXPECT_DOUBLE_EQ(B2(0, 4), 5.0 * 1.5);
  EXPECT_DOUBLE_EQ(A2(4, 0), 5.0 / 4.0 * 0.5);
  EXPECT_DOUBLE_EQ(B2(4, 0), -5.0 * 1.5);
  EXPECT_DOUBLE_EQ(A2(4, 4), 0.0);
}

// The diffraction force at speed: the pressure factor i w_e instead of i w0, and F5 gains
// -U/(i w0) X3, F6 gains +U/(i w0) X2; nothing changes at zero speed.
TEST(Rao, ScatteringSpeedTerm) {
  Vec6c xs = Vec6c::Zero();
  xs[kSway] = {2.0, 1.0};
  xs[kHeave] = {3.0, -4.0};
  xs[kPitch] = {0.5, 0.0};
  const double w0 = 0.6, we = 0.8, U = 6.0;
  const Vec6c x = scatteringAtSpeed(xs, w0, we, U);
  const std::complex<double> iw(0.0, w0);
  const double r = we / w0;
  EXPECT_NEAR(std::abs(x[kPitch] - (r * xs[kPitch] - U / iw * xs[kHeave])), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(x[kYaw] - (U / iw * xs[kSway])), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(x[kHeave] - r * xs[kHeave]), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(x[kSway] - r * xs[kSway]), 0.0, 1e-12);
  EXPECT_EQ(scatteringAtSpeed(xs, w0, w0, 0.0), xs);
  // Overtaking waves (negative encounter frequency): the pressure factor changes sign, the
  // speed term does not, and nothing is singular at w_e = 0.
  const Vec6c xn = scatteringAtSpeed(xs, w0, -we, U);
  EXPECT_NEAR(std::abs(xn[kPitch] - (-r * xs[kPitch] - U / iw * xs[kHeave])), 0.0, 1e-12);
  const Vec6c x0 = scatteringAtSpeed(xs, w0, 0.0, U);
  EXPECT_NEAR(std::abs(x0[kPitch] + U / iw * xs[kHeave]), 0.0, 1e-12);
}

// Heading interpolation: the hemisphere's heave excitation does not depend on the heading;
// a heading missing from the table is taken from its mirror image (sway changes sign).
TEST(Rao, ExcitationInterpolationAndMirroring) {
  const CoefficientDatabase& db = hemisphere();
  const double w = db.omegas[10];
  const Vec6c x0 = interpolateExcitation(db, w, 0.0);
  const Vec6c x45 = interpolateExcitation(db, w, kPi / 8.0);
  EXPECT_NEAR(std::abs(x45[kHeave] - x0[kHeave]), 0.0, 0.02 * std::abs(x0[kHeave]));
  const Vec6c xp = interpolateExcitation(db, w, kPi / 2.0);
  const Vec6c xm = interpolateExcitation(db, w, -kPi / 2.0);
  EXPECT_NEAR(std::abs(xm[kSway] + xp[kSway]), 0.0, 1e-9 * std::abs(xp[kSway]));
  EXPECT_GT(std::abs(xp[kSway]), 0.0);
  // Between two frequencies: linear.
  const double wm = 0.5 * (db.omegas[3] + db.omegas[4]);
  const Mat6 Am = interpolateAddedMass(db, wm);
  EXPECT_NEAR(Am(2, 2), 0.5 * (db.addedMass[3](2, 2) + db.addedMass[4](2, 2)), 1e-9);
}

// The cache returns what was solved, keyed by mesh and frequencies.
using test::ScratchFolderTest;
TEST_F(ScratchFolderTest, BemCacheRoundTrip) {
  setenv("SEAWAY_CACHE_DIR", m_dir.c_str(), 1);
  const geometry::Mesh wetted = wettedSurface(geometry::makeHemisphere(1.0, 120));
  BemOptions o;
  const std::vector<double> w{0.8, 1.6, 2.4};
  const CachedCoefficients a = cachedBem(wetted, w, {0.0, kPi}, o);
  EXPECT_FALSE(a.fromCache);
  ASSERT_FALSE(a.cacheFile.empty());
  EXPECT_TRUE(std::filesystem::exists(a.cacheFile));
  const CachedCoefficients b = cachedBem(wetted, w, {0.0, kPi}, o);
  EXPECT_TRUE(b.fromCache);
  EXPECT_EQ(a.cacheFile, b.cacheFile);
  for (std::size_t i = 0; i < w.size(); ++i) {
    EXPECT_EQ(a.database.addedMass[i], b.database.addedMass[i]);
    EXPECT_EQ(a.database.damping[i], b.database.damping[i]);
    EXPECT_EQ(a.database.scattering[i][1], b.database.scattering[i][1]);
  }
  EXPECT_EQ(*a.database.addedMassInfinite, *b.database.addedMassInfinite);
  EXPECT_NE(bemCacheKey(wetted, {0.8, 1.6}, {0.0, kPi}, o), bemCacheKey(wetted, w, {0.0, kPi}, o));
  unsetenv("SEAWAY_CACHE_DIR");
}

}  // namespace
}  // namespace seaway::hydro
