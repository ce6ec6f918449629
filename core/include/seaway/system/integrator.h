#pragma once
// The integrators the simulator offers (the case's simulation.integrator): classic RK4 and the
// 4th-order Adams-Bashforth-Moulton predictor-corrector.

#include <complex>

namespace seaway {

enum class IntegratorKind { kRk4, kAbm4 };

// How far along the negative real axis the integrator is stable for y' = lambda y: the largest
// x with every |lambda| dt < x stable (the roots of its amplification polynomial within the
// unit circle). RK4: |1 + z + z^2/2 + z^3/6 + z^4/24| <= 1 up to z = -2.7853; the PECE
// Adams-Bashforth-Moulton of the simulator (AB4 predictor, AM 3-step corrector): up to
// z = -1.2848. Test Integrators.RealAxisReachIsWhereTheAmplificationLeavesTheUnitCircle.
inline double realAxisReach(IntegratorKind kind) {
  return kind == IntegratorKind::kRk4 ? 2.7853 : 1.2848;
}

// The factor by which one step of the integrator multiplies a solution of y' = lambda y, at
// z = lambda dt anywhere in the complex plane: RK4's |1 + z + z^2/2 + z^3/6 + z^4/24|; for the
// PECE Adams-Bashforth-Moulton the largest root modulus of its recurrence's characteristic
// polynomial, zeta^4 = c0 zeta^3 + c1 zeta^2 + c2 zeta + c3 with a = z / 24, c0 = 1 + 28 a +
// 495 a^2, c1 = -5 a - 531 a^2, c2 = a + 333 a^2, c3 = -81 a^2. Above 1 the step grows what
// the equation lets decay: the scheme is unstable there (the PECE scheme just off the imaginary
// axis near the origin, by 1.6e-7 a step at z = 0.1 i). Test
// Integrators.AmplificationIsTheGrowthOfTheSteppedTestEquation.
double amplification(IntegratorKind kind, std::complex<double> z);

}  // namespace seaway
