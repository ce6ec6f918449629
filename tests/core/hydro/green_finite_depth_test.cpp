// Tests of the finite-depth free-surface Green function (hydro/green_finite_depth.h): the
// integral form against John's series, the boundary conditions on the free surface and the
// bottom, the gradient against finite differences, and the deep-water limit.
#include "seaway/hydro/green_finite_depth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "seaway/error.h"
#include "seaway/hydro/bessel.h"

namespace seaway::hydro {
namespace {

// nu h from shallow to deep water: two simple poles (k0 h <= 10), one double pole, none.
const double kNuH[] = {0.05, 0.4, 1.5, 4.0, 9.0, 15.0, 60.0};

double scaleOf(const PointGreen& g) {
  return std::abs(g.value) + g.gradient.norm();
}

// Near-field integral form (R < 1.5 h) and the eigenfunction series agree where both hold.
TEST(FiniteDepthGreen, IntegralFormMatchesJohnsSeries) {
  const double h = 2.0;
  for (double nuh : kNuH) {
    const FiniteDepthGreen g(nuh / h, h);
    for (double rh : {0.6, 1.0, 1.45}) {
      for (auto [z, zeta] : {std::pair{-0.1, -0.3}, {-1.0, -1.9}, {-1.99, -0.02}, {0.0, -1.0}}) {
        const Vec3 x(rh * h * 0.6, rh * h * 0.8, z), xi(0.0, 0.0, zeta);
        const PointGreen a = g.full(x, xi);
        const PointGreen b = g.series(x, xi);
        const double tol = 2e-5 * scaleOf(b);
        SCOPED_TRACE(testing::Message()
                     << "nu h " << nuh << " R/h " << rh << " z " << z << " zeta " << zeta);
        EXPECT_NEAR(a.value.real(), b.value.real(), tol);
        EXPECT_NEAR(a.value.imag(), b.value.imag(), tol);
        for (int c = 0; c < 3; ++c) {
          EXPECT_NEAR(a.gradient[c].real(), b.gradient[c].real(), tol);
          EXPECT_NEAR(a.gradient[c].imag(), b.gradient[c].imag(), tol);
        }
      }
    }
  }
}

// dG/dz = nu G on z = 0 and dG/dz = 0 on z = -h, near and far.
TEST(FiniteDepthGreen, FreeSurfaceAndBottomConditions) {
  const double h = 3.0;
  for (double nuh : kNuH) {
    const FiniteDepthGreen g(nuh / h, h);
    for (double rh : {0.2, 0.9, 2.5, 6.0}) {
      const Vec3 xi(0.3, -0.2, -0.4 * h);
      const Vec3 top(0.3 + rh * h, -0.2, 0.0), bed(0.3, -0.2 + rh * h, -h);
      const PointGreen a = g.full(top, xi);
      const double tol = 1e-5 * scaleOf(a) * (1.0 + nuh);
      SCOPED_TRACE(testing::Message() << "nu h " << nuh << " R/h " << rh);
      EXPECT_NEAR(std::abs(a.gradient[2] - g.nu() * a.value), 0.0, tol);
      const PointGreen b = g.full(bed, xi);
      EXPECT_NEAR(std::abs(b.gradient[2]), 0.0, 1e-5 * scaleOf(b));
    }
  }
}

// The analytic gradient against central differences of the value.
TEST(FiniteDepthGreen, GradientMatchesFiniteDifferences) {
  const double h = 1.0;
  for (double nuh : {0.3, 2.0, 12.0}) {
    const FiniteDepthGreen g(nuh / h, h);
    for (double rh : {0.3, 1.2, 2.0}) {
      const Vec3 x(rh * h * 0.8, rh * h * 0.6, -0.35 * h), xi(0.0, 0.0, -0.6 * h);
      const PointGreen a = g.remainder(x, xi);
      const double d = 1e-5 * h;
      for (int c = 0; c < 3; ++c) {
        Vec3 xp = x, xm = x;
        xp[c] += d;
        xm[c] -= d;
        const Complex fd = (g.remainder(xp, xi).value - g.remainder(xm, xi).value) / (2.0 * d);
        SCOPED_TRACE(testing::Message() << "nu h " << nuh << " R/h " << rh << " c " << c);
        EXPECT_NEAR(std::abs(a.gradient[c] - fd), 0.0, 5e-5 * scaleOf(a));
      }
    }
  }
}

// The near field's two tables reproduce their parts (the Rankine term, the deep-water wave
// term and the bottom correction's quadrature, summed node by node where the tables sum by
// columns with recurrences) between the nodes: R at odd fractions of the step, where the k0
// pole's oscillation is least resolved, and s, d near the edges and inside. The scale has 1/h,
// the size of the Rankine parts that cancel in the terms at small nu h: the reference has the
// deep-water wave term's own interpolation in it (1.4e-8 at nu h = 0.05, R = 0.013, where the
// table's nodes agree with their parts to 1e-15).
TEST(FiniteDepthGreen, NearFieldTables) {
  const double h = 5.0;
  auto expectClose = [h](const FiniteDepthGreen::Correction& a,
                         const FiniteDepthGreen::Correction& b) {
    const double scale = std::abs(b.value) + h * (std::abs(b.dr) + std::abs(b.ds)) + 1.0 / h;
    EXPECT_NEAR(a.value, b.value, 1e-6 * scale);
    EXPECT_NEAR(a.dr, b.dr, 1e-6 * scale / h);
    EXPECT_NEAR(a.ds, b.ds, 1e-6 * scale / h);
  };
  for (double nuh : kNuH) {
    const FiniteDepthGreen g(nuh / h, h);
    for (double r : {0.013, 1.7, 3.031, 4.49, 7.9}) {
      for (double s : {-0.01, -3.3, -5.01, -7.13, -9.87, -9.99}) {
        SCOPED_TRACE(testing::Message() << "nu h " << nuh << " r " << r << " z + zeta " << s);
        expectClose(g.sumTerms(r, s), g.sumTermsDirect(r, s));
      }
      for (double d : {0.0, 0.004, 1.3, 2.52, 4.1, 4.99}) {
        SCOPED_TRACE(testing::Message() << "nu h " << nuh << " r " << r << " z - zeta " << d);
        expectClose(g.differenceTerms(r, d), g.differenceTermsDirect(r, d));
      }
    }
  }
}

// In deep water (h = 40 wavelengths) the function is the infinite-depth one, 1/r + 1/r1 + nu F.
TEST(FiniteDepthGreen, DeepWaterLimit) {
  const double nu = 1.0, h = 250.0;
  const FiniteDepthGreen g(nu, h);
  for (auto [r, z, zeta] : {std::tuple{0.5, -0.2, -0.7}, {3.0, -1.0, -0.1}, {8.0, -2.0, -2.5}}) {
    const Vec3 x(r, 0.0, z), xi(0.0, 0.0, zeta);
    const PointGreen a = g.full(x, xi);
    const WaveTerm t = waveTerm(nu * r, nu * (z + zeta));
    const Complex expected =
        1.0 / (x - xi).norm() + 1.0 / (x - Vec3(0.0, 0.0, -zeta)).norm() + nu * t.f;
    SCOPED_TRACE(testing::Message() << "R " << r << " z " << z << " zeta " << zeta);
    EXPECT_NEAR(a.value.real(), expected.real(), 2e-4 * std::abs(expected));
    // (the deep-water function is tabulated too, to about 2e-5)
    EXPECT_NEAR(a.value.imag(), expected.imag(), 1e-4 * std::abs(expected));
  }
}

// The fast Bessel functions against the standard library's.
TEST(FiniteDepthGreen, BesselFunctions) {
  for (double x = 0.01; x < 60.0; x += 0.0137) {
    EXPECT_NEAR(besselJ0(x), std::cyl_bessel_j(0.0, x), 1e-13);
    EXPECT_NEAR(besselJ1(x), std::cyl_bessel_j(1.0, x), 1e-13);
    EXPECT_NEAR(besselY0(x), std::cyl_neumann(0.0, x), 1e-12 * (1.0 + std::abs(std::log(x))));
    EXPECT_NEAR(besselY1(x), std::cyl_neumann(1.0, x), 1e-12 * (1.0 + 1.0 / x));
    EXPECT_NEAR(besselK0(x) / std::cyl_bessel_k(0.0, x), 1.0, 2.2e-7);
    EXPECT_NEAR(besselK1(x) / std::cyl_bessel_k(1.0, x), 1.0, 2.2e-7);
  }
}

TEST(FiniteDepthGreen, RejectsNonsense) {
  EXPECT_THROW(FiniteDepthGreen(0.0, 1.0), InputError);
  EXPECT_THROW(FiniteDepthGreen(1.0, -1.0), InputError);
  EXPECT_THROW(FiniteDepthGreen(1.0, std::numeric_limits<double>::infinity()), InputError);
}

}  // namespace
}  // namespace seaway::hydro
