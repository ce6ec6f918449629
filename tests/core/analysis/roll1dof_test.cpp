// analysis::simulateRoll1Dof (seaway roll1dof) against the stability boundary of the damped
// Mathieu equation x'' + 2 zeta w0 x' + w0^2 (1 + h cos(we t)) x = 0, computed here by Floquet
// theory: the monodromy matrix over one period of the parametric excitation as a product of
// 2x2 matrix exponentials of the equation frozen at the midpoints of 4,000 sub-intervals
// (exponential midpoint rule, second order, a method independent of the RK4 under test), the
// boundary h_c where the largest Floquet multiplier has modulus 1, found by bisection.
// Roll must decay (or, undamped, stay bounded) at 0.98 h_c and grow at 1.02 h_c.

#include "seaway/analysis/roll1dof.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <unsupported/Eigen/MatrixFunctions>

#include "seaway/error.h"
#include "seaway/frames.h"
#include "seaway_test.h"

namespace seaway::analysis {
namespace {

// Largest Floquet multiplier modulus of the damped Mathieu equation (w0 = 1).
double floquetRadius(double zeta, double we, double h) {
  const int n = 4000;
  const double period = 2.0 * kPi / we;
  const double dt = period / n;
  Eigen::Matrix2d m = Eigen::Matrix2d::Identity();
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * dt;
    Eigen::Matrix2d a;
    a << 0.0, 1.0, -(1.0 + h * std::cos(we * t)), -2.0 * zeta;
    m = Eigen::Matrix2d((a * dt).exp()) * m;
  }
  return m.eigenvalues().cwiseAbs().maxCoeff();
}

// The smallest h in (0, 2) with a multiplier outside the unit circle, to 1e-6 relative.
double boundary(double zeta, double we) {
  double lo = 0.0, hi = 2.0;
  EXPECT_GT(floquetRadius(zeta, we, hi), 1.0);
  for (int it = 0; it < 60 && hi - lo > 1e-7 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (floquetRadius(zeta, we, mid) > 1.0 + 1e-12 ? hi : lo) = mid;
  }
  return hi;
}

Roll1DofResult mathieu(double zeta, double we, double h, double duration) {
  Roll1DofSpec s;
  s.naturalPeriod = 2.0 * kPi;  // w0 = 1
  s.gm0 = 1.0;
  s.gmAmplitude = h;
  s.modulationPeriod = 2.0 * kPi / we;
  s.zeta = zeta;
  s.roll0 = deg2rad(2.0);
  s.duration = duration;
  s.dt = s.modulationPeriod / 100.0;
  s.capsizeAngle = 1e9;  // the linear equation has no capsize: let the growth show
  return simulateRoll1Dof(s);
}

TEST(Roll1Dof, FlipsWithinTwoPercentOfTheFloquetBoundaryOfTheDampedMathieuEquation) {
  struct Point {
    double zeta, we;
  };
  // Tuned (we = 2 w0) and detuned, damping ratios 0 to 0.1; undamped only detuned (at exact
  // tuning its boundary is h = 0).
  const Point points[] = {{0.0, 1.9},   {0.0, 2.1}, {0.02, 2.0}, {0.05, 2.0},
                          {0.05, 1.85}, {0.1, 2.0}, {0.1, 2.15}};
  for (const Point& p : points) {
    const double hc = boundary(p.zeta, p.we);
    // First-order theory at exact tuning: h_c = 4 zeta.
    if (p.we == 2.0) {
      EXPECT_NEAR(hc, 4.0 * p.zeta, 0.03 * 4.0 * p.zeta) << "zeta " << p.zeta;
    }
    // Run long enough for the envelope to change by e^3 at the Floquet rates of 0.98 and
    // 1.02 h_c (at most 20,000 excitation periods).
    const double period = 2.0 * kPi / p.we;
    const double sUp = std::log(floquetRadius(p.zeta, p.we, 1.02 * hc)) / period;
    const double sDown = std::log(floquetRadius(p.zeta, p.we, 0.98 * hc)) / period;
    ASSERT_GT(sUp, 0.0);
    const double duration = std::min(
        2.0e4 * period, std::max(400.0 * period, 6.0 / std::min(sUp, std::abs(sDown) + sUp)));
    const Roll1DofResult up = mathieu(p.zeta, p.we, 1.02 * hc, duration);
    const Roll1DofResult down = mathieu(p.zeta, p.we, 0.98 * hc, duration);
    SCOPED_TRACE("zeta " + std::to_string(p.zeta) + " we " + std::to_string(p.we) + " h_c " +
                 std::to_string(hc));
    EXPECT_GT(up.growthRate, 0.0);
    EXPECT_NEAR(up.growthRate, sUp, 0.2 * sUp);
    if (p.zeta > 0.0) {
      EXPECT_LT(down.growthRate, 0.0);
      EXPECT_NEAR(down.growthRate, sDown, 0.2 * std::abs(sDown));
    } else {
      // Undamped and stable: bounded beats (the multipliers on the unit circle).
      EXPECT_LT(down.maxAbsRoll, 50.0 * deg2rad(2.0));
      EXPECT_GT(up.maxAbsRoll, 50.0 * deg2rad(2.0));
    }
  }
}

TEST(Roll1Dof, LinearFreeDecayMatchesTheClosedForm) {
  Roll1DofSpec s;
  s.naturalPeriod = 12.0;
  s.gm0 = 1.5;
  s.zeta = 0.04;
  s.roll0 = deg2rad(8.0);
  s.duration = 120.0;
  s.dt = 0.01;
  const Roll1DofResult r = simulateRoll1Dof(s);
  const double w0 = 2.0 * kPi / 12.0, wd = w0 * std::sqrt(1.0 - 0.04 * 0.04);
  for (std::size_t i = 0; i < r.time.size(); i += 997) {
    const double t = r.time[i];
    const double exact =
        s.roll0 * std::exp(-0.04 * w0 * t) * (std::cos(wd * t) + 0.04 * w0 / wd * std::sin(wd * t));
    EXPECT_NEAR(r.roll[i], exact, 1e-8) << t;
  }
  EXPECT_NEAR(r.growthRate, -0.04 * w0, 1e-3 * 0.04 * w0);
}

TEST(Roll1Dof, AGzTableLimitsTheParametricRollAndItsEndIsTheCapsize) {
  // A GZ curve with vanishing stability at 70 deg: the parametric roll that grows without bound
  // on the linear arm settles on this one at a large steady angle; a stronger variation
  // capsizes past the table's end.
  const std::string path = test::binaryPath("roll1dof_gz.csv");
  {
    std::ofstream f(path);
    f << "# a GZ curve, GM 1 m\nheel_deg,gz_m\n0,0\n10,0.17\n20,0.33\n30,0.45\n40,0.5\n50,"
         "0.45\n60,0.3\n70,0.05\n75,-0.1\n";
  }
  Roll1DofSpec s;
  s.naturalPeriod = 10.0;
  s.gm0 = 1.0;
  s.gmAmplitude = 0.3;
  s.modulationPeriod = 5.0;
  s.zeta = 0.05;
  s.roll0 = deg2rad(5.0);
  s.duration = 1500.0;
  s.dt = 0.05;
  const Roll1DofResult linear = simulateRoll1Dof(s);
  EXPECT_TRUE(linear.capsized);  // h = 0.3 > 4 zeta on the linear arm
  s.restoring = Roll1DofRestoring::kTable;
  s.gzTable = readGzTable(path);
  ASSERT_EQ(s.gzTable.size(), 9u);
  const Roll1DofResult table = simulateRoll1Dof(s);
  EXPECT_FALSE(table.capsized);
  EXPECT_GT(rad2deg(table.maxAbsRoll), 15.0);
  EXPECT_LT(std::abs(table.growthRate) * table.fitSpan, 0.01);
  s.gmAmplitude = 0.9;
  const Roll1DofResult strong = simulateRoll1Dof(s);
  EXPECT_TRUE(strong.capsized);
  EXPECT_GE(rad2deg(strong.roll.back()) * (strong.roll.back() > 0 ? 1 : -1), 75.0 - 1e-9);
}

TEST(Roll1Dof, BadValuesAndTablesAreInputErrors) {
  Roll1DofSpec s;
  s.naturalPeriod = 10.0;
  s.gm0 = 1.0;
  s.duration = 100.0;
  s.dt = 0.1;
  EXPECT_NO_THROW(simulateRoll1Dof(s));
  auto key = [&](Roll1DofSpec bad) {
    try {
      simulateRoll1Dof(bad);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("(none)");
  };
  Roll1DofSpec b = s;
  b.gm0 = -1.0;
  EXPECT_EQ(key(b), "gm");
  b = s;
  b.dt = 1.0;  // above T0 / 20
  EXPECT_EQ(key(b), "dt");
  b = s;
  b.gmAmplitude = 0.2;  // no period
  EXPECT_EQ(key(b), "gm-period");
  b = s;
  b.duration = 1e9;
  EXPECT_EQ(key(b), "duration");
  b = s;
  b.zeta = std::nan("");
  EXPECT_EQ(key(b), "damping");
  const std::string path = test::binaryPath("roll1dof_bad_gz.csv");
  for (const char* text : {"heel_deg,gz_m\n0,0\n20,0.3\n10,0.2\n", "0,0\n10,abc\n", "0,0\n",
                           "0,0\n10,0.1\n200,0\n", "0,0\n10,5000\n"}) {
    std::ofstream(path) << text;
    try {
      readGzTable(path);
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), path);
    }
  }
}

}  // namespace
}  // namespace seaway::analysis
