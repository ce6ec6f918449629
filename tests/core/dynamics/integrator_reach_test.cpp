// The integrators' reach along the negative real axis and their amplification anywhere in the
// complex plane (system/integrator.h), which the control system holds a law's own poles within: the
// test equation y' = lambda y stepped by the schemes as the simulator writes them (RK4's stages;
// AB4 predicting, the 3-step Adams-Moulton correcting, PECE) stays bounded just inside the reach
// and grows just outside it.

#include "seaway/system/integrator.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>

namespace seaway {
namespace {

// One step of y' = lambda y with lambda dt = z as the scheme takes it (RK4's four stages; AB4
// predicting, the 3-step Adams-Moulton correcting, PECE), not through the amplification
// formulas under test; y[0] the newest value, y[1..3] the ones before (dt = 1, f = z y).
using Complex = std::complex<double>;
Complex step(IntegratorKind kind, Complex z, const std::array<Complex, 4>& y) {
  if (kind == IntegratorKind::kRk4) {
    const Complex k1 = z * y[0], k2 = z * (y[0] + 0.5 * k1), k3 = z * (y[0] + 0.5 * k2),
                  k4 = z * (y[0] + k3);
    return y[0] + (k1 + 2.0 * k2 + 2.0 * k3 + k4) / 6.0;
  }
  const Complex predicted =
      y[0] + z / 24.0 * (55.0 * y[0] - 59.0 * y[1] + 37.0 * y[2] - 9.0 * y[3]);
  return y[0] + z / 24.0 * (9.0 * predicted + 19.0 * y[0] - 5.0 * y[1] + y[2]);
}

// The start: y = 1 now and, for ABM4, e^{z k} before (as a start with RK4 would nearly give).
std::array<Complex, 4> start(Complex z) {
  return {1.0, std::exp(-z), std::exp(-2.0 * z), std::exp(-3.0 * z)};
}

// |y| after n steps from the start.
double afterSteps(IntegratorKind kind, double z, int n) {
  std::array<Complex, 4> y = start(z);
  for (int k = 0; k < n; ++k)
    y = {step(kind, z, y), y[0], y[1], y[2]};
  return std::abs(y[0]);
}

// The growth a step settles to: the geometric mean of |y_k / y_k-1| over steps 2,001 to 4,000
// (the PECE recurrence's other roots died out by then), the values rescaled every step.
double settledGrowth(IntegratorKind kind, Complex z) {
  std::array<Complex, 4> y = start(z);
  double logSum = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const Complex next = step(kind, z, y);
    if (k >= 2000)
      logSum += std::log(std::abs(next) / std::abs(y[0]));
    const double scale = std::abs(next);
    y = {next / scale, y[0] / scale, y[1] / scale, y[2] / scale};
  }
  return std::exp(logSum / 2000.0);
}

TEST(Integrators, RealAxisReachIsWhereTheAmplificationLeavesTheUnitCircle) {
  for (IntegratorKind kind : {IntegratorKind::kRk4, IntegratorKind::kAbm4}) {
    const double reach = realAxisReach(kind);
    // Inside: bounded (it decays); outside: it grows without bound.
    EXPECT_LT(afterSteps(kind, -0.995 * reach, 20000), 1.0) << reach;
    EXPECT_GT(afterSteps(kind, -1.005 * reach, 20000), 1e3) << reach;
    for (double f : {0.1, 0.5, 0.9})
      EXPECT_LT(afterSteps(kind, -f * reach, 2000), 1.0) << reach << " " << f;
  }
  EXPECT_GT(realAxisReach(IntegratorKind::kRk4), realAxisReach(IntegratorKind::kAbm4));
}

TEST(Integrators, AmplificationIsTheGrowthOfTheSteppedTestEquation) {
  // Anywhere in the plane: the growth a step of the stepped recurrence settles to (at points
  // where the dominant root stands alone; on the real axis at -1 two roots of the PECE
  // recurrence share the largest modulus and the ratio of steps oscillates).
  for (IntegratorKind kind : {IntegratorKind::kRk4, IntegratorKind::kAbm4}) {
    for (Complex z :
         {Complex(-0.5, 0.0), Complex(-1.0, 0.05), Complex(0.0, 0.5), Complex(0.0, 0.9),
          Complex(-0.02, 0.89), Complex(-0.3, 1.0), Complex(-1.0, 0.6), Complex(0.05, 0.2)}) {
      EXPECT_NEAR(amplification(kind, z), settledGrowth(kind, z), 1e-9) << int(kind) << " " << z;
    }
    // Where the real-axis reach is, the amplification crosses 1.
    const double reach = realAxisReach(kind);
    EXPECT_LT(amplification(kind, -0.999 * reach), 1.0);
    EXPECT_GT(amplification(kind, -1.001 * reach), 1.0);
    EXPECT_NEAR(amplification(kind, 0.0), 1.0, 1e-15);
  }
  // RK4 holds the imaginary axis up to 2 sqrt(2); the PECE scheme grows just off it, slowly
  // near the origin (1.6e-7 a step at 0.1 i), fast at i (0.117 a step).
  EXPECT_LE(amplification(IntegratorKind::kRk4, Complex(0.0, 2.8)), 1.0);
  EXPECT_GT(amplification(IntegratorKind::kRk4, Complex(0.0, 2.9)), 1.0);
  EXPECT_NEAR(amplification(IntegratorKind::kAbm4, Complex(0.0, 0.1)) - 1.0, 1.587e-7, 1e-9);
  EXPECT_NEAR(amplification(IntegratorKind::kAbm4, Complex(0.0, 1.0)) - 1.0, 0.11717, 1e-5);
}

}  // namespace
}  // namespace seaway
