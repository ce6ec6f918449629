#pragma once
// Roll damping estimated from the main particulars of a conventional cargo ship: the simplified
// prediction formula of Ikeda's method by Kawahara, Maekawa & Ikeda (2011) at zero speed, with
// the forward-speed corrections of Ikeda's original component method.
//
// Sources:
//   [K] Y. Kawahara, K. Maekawa, Y. Ikeda, "A simple prediction formula of roll damping of
//       conventional cargo ships on the basis of Ikeda's method and its limitation", in
//       Contemporary Ideas on Ship Stability and Capsizing in Waves, Springer 2011,
//       pp. 465-486 (zero-speed regressions for B_F, B_W, B_E, B_BK).
//   [H] Y. Himeno, "Prediction of ship roll damping - state of the art", Univ. of Michigan,
//       Dept. of Naval Architecture and Marine Engineering, report 239, 1981 (summary of
//       Ikeda's method: speed effect on friction, eddy and wave components; hull lift).
//   [I] ITTC Recommended Procedure 7.5-02-07-04.5, "Numerical estimation of roll damping",
//       2011 (the same components and speed corrections).
//
// Nondimensional damping [K, H]: B44_hat = B44 / (rho V B^2) * sqrt(B / (2 g)), so that
// B44 = B44_hat * rho V B^2 * sqrt(2 g / B). Every component is an equivalent linear damping
// coefficient at the given roll amplitude and frequency (the roll moment is -B44 p).
//
// Sign of OG. [K] measures OG from the still waterline O to the roll axis G, positive
// downward: og = d - KG for a ship rolling about its centre of gravity, so og < 0 when G lies
// above the waterline (the usual case for cargo ships). This is the sign that makes the
// regressions consistent: the friction radius r_f = d [(0.887 + 0.145 Cb)(1.7 + Cb B/d)
// - 2 OG/d] / pi grows as G rises, and the wave regression's variable 1 - OG/d is KG/d.
//
// Validity of the regression [K]: 0.5 <= Cb <= 0.85, 2.5 <= B/d <= 4.5, -1.5 <= OG/d <= 0.2,
// 0.9 <= Cm <= 0.99, 0.01 <= bBK/B <= 0.06, 0.05 <= lBK/Lpp <= 0.4, omega_hat =
// omega sqrt(B / (2 g)) <= 1.0. Outside these ranges the result is returned with a warning
// for each violated range; the wave component in particular extrapolates badly.

#include <optional>
#include <string>
#include <vector>

#include "seaway/frames.h"

namespace seaway::forces {

// Ship and motion for one estimate. Lengths in m, angles in rad, SI throughout.
struct IkedaInput {
  double lpp = 0.0;    // length between perpendiculars
  double beam = 0.0;   // moulded breadth B
  double draft = 0.0;  // mean draft d
  double cb = 0.0;     // block coefficient V / (Lpp B d)
  double cm = 0.0;     // midship section coefficient A_M / (B d)
  // From the still waterline down to the roll axis, positive downward (d - KG); see above.
  double og = 0.0;
  double rollAmplitude = 0.0;     // phi_a, rad
  double omega = 0.0;             // roll frequency, rad/s
  double speed = 0.0;             // forward speed U, m/s
  double bilgeKeelLength = 0.0;   // length of one bilge keel (0: none)
  double bilgeKeelBreadth = 0.0;  // breadth (height) of the bilge keel (0: none)
  double rho = kRhoSeaWater;      // kg/m3
  double g = kGravity;            // m/s2
  double nu = 1.14e-6;            // kinematic viscosity, m2/s (sea water at 15 C)
  double volume = 0.0;            // displaced volume V, m3; 0: Cb Lpp B d
};

// Components of the estimate, nondimensional (see B44_hat above), and the dimensional total.
struct IkedaResult {
  double friction = 0.0;   // B_F_hat (Kato's laminar friction, speed corrected)
  double wave = 0.0;       // B_W_hat (wave making, speed corrected)
  double eddy = 0.0;       // B_E_hat (bare-hull eddy making, speed corrected)
  double bilgeKeel = 0.0;  // B_BK_hat (bilge keels, zero-speed value)
  double lift = 0.0;       // B_L_hat (hull lift, zero at zero speed)
  double total = 0.0;      // sum of the components
  double omegaHat = 0.0;   // omega sqrt(B / (2 g))
  // rho V B^2 sqrt(2 g / B), N m s: multiply a component by it to get N m s / rad.
  double scale = 0.0;
  double b44 = 0.0;                   // equivalent linear roll damping total * scale, N m s / rad
  std::vector<std::string> warnings;  // one line per violated validity range
};

// The estimate for one amplitude and frequency. Throws InputError when a particular is not
// positive (lpp, beam, draft, cb, cm, rollAmplitude, omega, rho, g, nu), when speed or a
// bilge-keel dimension is negative, or when a value is not finite.
IkedaResult ikedaRollDamping(const IkedaInput& in);

// Ikeda's original component method, section by section [H, I] (Ikeda, Himeno & Tanaka 1978,
// "A prediction method for ship roll damping", Report 405, Univ. of Osaka Prefecture, as
// summarised by Himeno 1981 and ITTC 7.5-02-07-04.5 section 2):
//  - friction: Kato's formula with the hull's wetted area S and Kato's turbulent skin friction
//    C_f = 1.328 Rn^-1/2 + 0.014 Rn^-0.114, Rn = 0.512 (r_f phi_a)^2 omega / nu,
//    r_f = [(0.887 + 0.145 Cb) S / L - 2 OG] / pi, times 1 + 4.1 U / (omega L);
//  - eddy: per section of the Lewis form fitted to its breadth, draft and area,
//    B_E0' = (4 / 3 pi) rho d^4 omega phi_a C_R with C_R from the maximum velocity on the
//    section (r_max, gamma, C_P) and its bilge radius; integrated over the length and
//    corrected for speed as the simplified method's;
//  - bilge keels, at the section of their mid-length: the normal force on the keel,
//    B_BN = (4 / 3 pi) rho r_b^3 l_BK b_BK omega phi_a f^2 C_D with
//    C_D = 22.5 b_BK / (pi r_b phi_a f) + 2.4 and f = 1 + 0.3 exp(-160 (1 - sigma)), and the
//    pressure it creates on the hull, B_BH = (4 / 3 pi) rho r_b^2 d^2 omega phi_a f^2 l_BK
//    (-A0 C_P- + B0 C_P+) (the 1/2 rho C u^2 convention for both, from the energy per cycle
//    of a force in u|u|);
//  - hull lift: as the simplified method's;
//  - wave: the panel method's potential roll damping at omega when given (it is the potential
//    damping Ikeda takes from strip theory), else the simplified method's regression.
struct IkedaSection {
  double x = 0.0;      // body x (m)
  double beam = 0.0;   // waterline breadth (m)
  double draft = 0.0;  // depth below the waterline (m)
  double area = 0.0;   // immersed area (m2)
};
struct IkedaOriginalInput {
  IkedaInput ship;                     // particulars, amplitude, frequency, speed, keels
  std::vector<IkedaSection> sections;  // wetted sections along the length, sorted by x
  double wettedArea = 0.0;             // m2 (0: Lpp (1.7 d + Cb B), Kato's estimate)
  double bilgeRadius = 0.0;            // m (0: Ikeda's estimate from each section's H0, sigma)
  double bilgeKeelX = 0.0;             // body x of the middle of the bilge keels (m)
  std::optional<double> waveDamping;   // N m s / rad, potential damping at omega
};
// Throws InputError as ikedaRollDamping, and for fewer than three sections.
IkedaResult ikedaOriginal(const IkedaOriginalInput& in);

// Ikeda's eddy-making coefficient C_R of one section at zero speed (the original method's
// B_E0' = (4 / 3 pi) rho d^4 omega phi_a C_R per unit length), for a roll axis og below the
// waterline (positive downward) and a bilge radius (0: Ikeda's estimate from H0, sigma).
double eddyMakingCoefficient(const IkedaSection& section, double og, double bilgeRadius = 0.0);

// Linear and quadratic roll damping coefficients of K = -(B1 p + B2 p|p|).
struct LinearQuadraticDamping {
  double b1 = 0.0;  // N m s / rad (or 1/s when the inputs are per unit inertia)
  double b2 = 0.0;  // N m s^2 / rad^2 (or 1/rad)
};

// Splits equivalent linear damping known at two amplitudes (same frequency omega) into B1 and
// B2 from B_eq = B1 + (8 / (3 pi)) omega phi_a B2 (energy equivalence [H], PHYSICS.md
// section 5). Throws InputError when omega <= 0 or the amplitudes are not positive and
// distinct.
LinearQuadraticDamping splitEquivalentDamping(double omega, double amplitude1, double bEq1,
                                              double amplitude2, double bEq2);

// An estimate split by its components into B1 and B2 (N m s / rad, N m s^2 / rad^2) [H]:
// friction, wave and lift damping do not grow with the amplitude and make B1; eddy and bilge
// keels grow with it and make B2 = (B_E + B_BK) / ((8 / 3 pi) omega phi_a) at the estimate's
// amplitude and frequency. `withWave` false leaves the wave component out (when a panel method
// gives the potential damping). Two estimates at two amplitudes split by
// splitEquivalentDamping would take the secant of the bilge-keel regression, which is convex
// in the amplitude: its intercept, B1, turns negative for reference amplitudes above about
// 18 deg (S175 with bilge keels), which is why this split goes by component.
LinearQuadraticDamping componentSplit(const IkedaResult& r, double omega, double amplitude,
                                      bool withWave = true);

// Fraction of critical damping b44 / (2 sqrt(I C)) for a roll inertia I (rigid body plus
// added, kg m2) and restoring C (rho g V GM, N m / rad). Throws InputError unless I, C > 0.
double criticalDampingRatio(double b44, double inertia, double stiffness);

}  // namespace seaway::forces
