#include "seaway/forces/ikeda.h"

#include <cmath>
#include <string>

#include "seaway/error.h"
#include "seaway/frames.h"
#include "seaway_test.h"

namespace seaway::forces {
namespace {

// The ship of the parameter study in Kawahara et al. (2011): L/B = 6, B/d = 4, Cb = 0.65,
// Cm = 0.98, phi_a = 10 deg, bBK/B = 0.025, lBK/Lpp = 0.2, here with OG/d = -0.2,
// omega_hat = 0.6 and Lpp = 300 m.
IkedaInput studyShip() {
  IkedaInput in;
  in.lpp = 300.0;
  in.beam = in.lpp / 6.0;
  in.draft = in.beam / 4.0;
  in.cb = 0.65;
  in.cm = 0.98;
  in.og = -0.2 * in.draft;
  in.rollAmplitude = deg2rad(10.0);
  in.bilgeKeelLength = 0.2 * in.lpp;
  in.bilgeKeelBreadth = 0.025 * in.beam;
  in.omega = 0.6 / std::sqrt(in.beam / (2.0 * 9.81));
  return in;
}

// An S175-like container ship (ITTC S175 particulars: Lpp 175 m, B 25.4 m, d 9.5 m,
// Cb 0.57, KG 9.52 m, GM 0.98 m, roll gyradius 8.33 m including added inertia) with
// illustrative bilge keels of 0.25 Lpp by 0.45 m, rolling 10 deg at its natural frequency.
struct S175 {
  IkedaInput in;
  double inertia = 0.0;
  double stiffness = 0.0;
};
S175 s175Like() {
  S175 s;
  s.in.lpp = 175.0;
  s.in.beam = 25.4;
  s.in.draft = 9.5;
  s.in.cb = 0.57;
  s.in.cm = 0.97;
  s.in.og = 9.5 - 9.52;  // d - KG: G 0.02 m above the waterline
  s.in.rollAmplitude = deg2rad(10.0);
  s.in.bilgeKeelLength = 0.25 * 175.0;
  s.in.bilgeKeelBreadth = 0.45;
  const double volume = s.in.cb * s.in.lpp * s.in.beam * s.in.draft;
  s.inertia = s.in.rho * volume * 8.33 * 8.33;
  s.stiffness = s.in.rho * s.in.g * volume * 0.98;
  s.in.omega = std::sqrt(s.stiffness / s.inertia);
  return s;
}

TEST(Ikeda, ComponentsArePositiveAndSumToTheTotal) {
  const IkedaResult r = ikedaRollDamping(studyShip());
  EXPECT_GT(r.friction, 0.0);
  EXPECT_GT(r.wave, 0.0);
  EXPECT_GT(r.eddy, 0.0);
  EXPECT_GT(r.bilgeKeel, 0.0);
  EXPECT_EQ(r.lift, 0.0);
  EXPECT_NEAR(r.total, r.friction + r.wave + r.eddy + r.bilgeKeel + r.lift, 1e-15);
  EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
}

// Cross-check with a public implementation of the same formula: rolldecay-estimators
// (M. Alexandersson, a Python port of the authors' Fortran program Roll_Damping.for, 2009),
// whose test simplified_ikeda_test.py gives B44_hat = 0.010156148773301035 for this ship.
TEST(Ikeda, TotalMatchesThePublishedPortOfTheAuthorsProgram) {
  const IkedaResult r = ikedaRollDamping(studyShip());
  EXPECT_REL_NEAR(r.total, 0.010156148773301035, 1e-8);
}

// Consistency check, computed here independently: Kato's friction as written in Kawahara et
// al. (2011), B_F = (4 / (3 pi)) rho S_f r_f^3 phi_a omega C_f with the laminar C_f, made
// nondimensional with rho V B^2 sqrt(2 g / B).
TEST(Ikeda, FrictionMatchesAHandComputation) {
  const S175 s = s175Like();
  const IkedaInput& in = s.in;
  const double pi = std::acos(-1.0);
  const double rF =
      (in.draft * (0.887 + 0.145 * in.cb) * (1.7 + in.cb * in.beam / in.draft) - 2.0 * in.og) / pi;
  const double sF = in.lpp * (1.75 * in.draft + in.cb * in.beam);
  const double reynoldsLike =
      3.22 * rF * rF * in.rollAmplitude * in.rollAmplitude * in.omega / (2.0 * pi * in.nu);
  const double cF = 1.328 * std::pow(reynoldsLike, -0.5);
  const double bF =
      4.0 * in.rho * sF * std::pow(rF, 3) * in.rollAmplitude * in.omega * cF / (3.0 * pi);
  const double volume = in.lpp * in.beam * in.draft * in.cb;
  const double hat = bF * std::sqrt(in.beam / (2.0 * in.g)) / (in.rho * volume * in.beam * in.beam);
  EXPECT_REL_NEAR(ikedaRollDamping(in).friction, hat, 1e-12);
}

TEST(Ikeda, DimensionalDampingUsesRhoVB2Sqrt2gOverB) {
  const S175 s = s175Like();
  const IkedaResult r = ikedaRollDamping(s.in);
  const double volume = s.in.lpp * s.in.beam * s.in.draft * s.in.cb;
  const double scale =
      s.in.rho * volume * s.in.beam * s.in.beam * std::sqrt(2.0 * s.in.g / s.in.beam);
  EXPECT_REL_NEAR(r.scale, scale, 1e-14);
  EXPECT_REL_NEAR(r.b44, r.total * scale, 1e-14);
  // A given volume replaces Cb Lpp B d in the dimensional value.
  IkedaInput other = s.in;
  other.volume = 1.01 * volume;
  EXPECT_REL_NEAR(ikedaRollDamping(other).scale, 1.01 * scale, 1e-14);
}

TEST(Ikeda, S175LikeShipIsDampedAFewPercentOfCritical) {
  S175 s = s175Like();
  const IkedaResult withKeels = ikedaRollDamping(s.in);
  const double zeta = criticalDampingRatio(withKeels.b44, s.inertia, s.stiffness);
  EXPECT_GT(zeta, 0.02);
  EXPECT_LT(zeta, 0.08);
  EXPECT_TRUE(withKeels.warnings.empty()) << withKeels.warnings.front();
  s.in.bilgeKeelLength = 0.0;
  s.in.bilgeKeelBreadth = 0.0;
  const double bare = criticalDampingRatio(ikedaRollDamping(s.in).b44, s.inertia, s.stiffness);
  EXPECT_GT(bare, 0.005);
  EXPECT_LT(bare, zeta);
}

TEST(Ikeda, BilgeKeelsAddDamping) {
  IkedaInput in = studyShip();
  const IkedaResult with = ikedaRollDamping(in);
  in.bilgeKeelLength = 0.0;
  in.bilgeKeelBreadth = 0.0;
  const IkedaResult without = ikedaRollDamping(in);
  EXPECT_EQ(without.bilgeKeel, 0.0);
  EXPECT_GT(with.total, without.total);
  EXPECT_DOUBLE_EQ(with.total - with.bilgeKeel, without.total);
  // Larger keels damp more.
  IkedaInput larger = studyShip();
  larger.bilgeKeelBreadth *= 1.5;
  EXPECT_GT(ikedaRollDamping(larger).bilgeKeel, with.bilgeKeel);
}

TEST(Ikeda, EddyGrowsLinearlyWithAmplitudeAndFrictionAndWaveDoNot) {
  IkedaInput in = studyShip();
  const IkedaResult small = ikedaRollDamping(in);
  in.rollAmplitude *= 2.0;
  const IkedaResult large = ikedaRollDamping(in);
  EXPECT_REL_NEAR(large.eddy, 2.0 * small.eddy, 1e-12);
  EXPECT_REL_NEAR(large.friction, small.friction, 1e-12);
  EXPECT_REL_NEAR(large.wave, small.wave, 1e-12);
  EXPECT_GT(large.bilgeKeel, small.bilgeKeel);
}

TEST(Ikeda, FrictionGrowsWithSpeedAsIkedasFactor) {
  IkedaInput in = studyShip();
  const double f0 = ikedaRollDamping(in).friction;
  in.speed = 6.0;
  const double f = ikedaRollDamping(in).friction;
  EXPECT_REL_NEAR(f / f0, 1.0 + 4.1 * in.speed / (in.omega * in.lpp), 1e-12);
}

TEST(Ikeda, LiftIsZeroAtRestAndProportionalToSpeed) {
  IkedaInput in = studyShip();
  EXPECT_EQ(ikedaRollDamping(in).lift, 0.0);
  in.speed = 3.0;
  const IkedaResult slow = ikedaRollDamping(in);
  in.speed = 6.0;
  const IkedaResult fast = ikedaRollDamping(in);
  EXPECT_GT(slow.lift, 0.0);
  EXPECT_REL_NEAR(fast.lift, 2.0 * slow.lift, 1e-12);
  // Himeno's formula by hand: (rho/2) L d U k_N l_o l_R [1 - 1.4 OG/l_R + 0.7 OG^2/(l_o l_R)],
  // kappa = 0.3 for Cm = 0.98.
  const double d = in.draft;
  const double kN = 2.0 * kPi * d / in.lpp + 0.3 * (4.1 * in.beam / in.lpp - 0.045);
  const double bracket = 1.0 - 1.4 * in.og / (0.5 * d) + 0.7 * in.og * in.og / (0.15 * d * d);
  const double bL = 0.5 * in.rho * in.lpp * d * in.speed * kN * 0.3 * d * 0.5 * d * bracket;
  EXPECT_REL_NEAR(fast.lift * fast.scale, bL, 1e-12);
}

TEST(Ikeda, EddyFallsWithSpeedAsIkedasFactor) {
  IkedaInput in = studyShip();
  const double e0 = ikedaRollDamping(in).eddy;
  in.speed = 5.0;
  const double k = 0.04 * in.omega * in.lpp / in.speed;
  EXPECT_REL_NEAR(ikedaRollDamping(in).eddy / e0, k * k / (1.0 + k * k), 1e-12);
}

TEST(Ikeda, WaveSpeedFactorStartsAtOneAndTendsToA2) {
  IkedaInput in = studyShip();
  const double w0 = ikedaRollDamping(in).wave;
  in.speed = 1e-3;
  EXPECT_REL_NEAR(ikedaRollDamping(in).wave, w0, 1e-3);
  // Far above Omega = U omega / g = 0.3 the factor is A2 = 0.5 + exp(-2 zeta_d) / zeta_d.
  in.speed = 2.0 * in.g / in.omega;
  const double zetaD = in.omega * in.omega * in.draft / in.g;
  EXPECT_REL_NEAR(ikedaRollDamping(in).wave / w0, 0.5 + std::exp(-2.0 * zetaD) / zetaD, 1e-6);
}

TEST(Ikeda, WarnsOutsideTheRegressionRange) {
  IkedaInput in = studyShip();
  in.cb = 0.9;
  const IkedaResult r = ikedaRollDamping(in);
  // The range warning, and at Cb 0.9 the regression's eddy term below zero (set to zero).
  ASSERT_GE(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("Cb"), std::string::npos);
  in = studyShip();
  in.og = -2.0 * in.draft;
  in.omega *= 2.0;
  EXPECT_EQ(ikedaRollDamping(in).warnings.size(), 2u);
  in = studyShip();
  in.bilgeKeelBreadth = 0.0;
  const IkedaResult halfKeel = ikedaRollDamping(in);
  EXPECT_EQ(halfKeel.bilgeKeel, 0.0);
  EXPECT_EQ(halfKeel.warnings.size(), 1u);
}

TEST(Ikeda, RejectsNonsenseParticulars) {
  IkedaInput in = studyShip();
  in.draft = -1.0;
  EXPECT_THROW(ikedaRollDamping(in), InputError);
  in = studyShip();
  in.omega = 0.0;
  EXPECT_THROW(ikedaRollDamping(in), InputError);
  in = studyShip();
  in.speed = -1.0;
  EXPECT_THROW(ikedaRollDamping(in), InputError);
  in = studyShip();
  in.og = std::nan("");
  EXPECT_THROW(ikedaRollDamping(in), InputError);
  EXPECT_THROW(criticalDampingRatio(1.0, 0.0, 1.0), InputError);
}

TEST(Ikeda, SplitsEquivalentDampingIntoLinearAndQuadratic) {
  // Round trip: B_eq = B1 + (8 / (3 pi)) omega phi_a B2 at two amplitudes.
  const double omega = 0.4;
  const double b1 = 2.0e6;
  const double b2 = 3.0e7;
  auto beq = [&](double a) { return b1 + 8.0 / (3.0 * kPi) * omega * a * b2; };
  const LinearQuadraticDamping d = splitEquivalentDamping(omega, 0.1, beq(0.1), 0.3, beq(0.3));
  EXPECT_REL_NEAR(d.b1, b1, 1e-12);
  EXPECT_REL_NEAR(d.b2, b2, 1e-12);
  EXPECT_THROW(splitEquivalentDamping(omega, 0.1, 1.0, 0.1, 2.0), InputError);
  EXPECT_THROW(splitEquivalentDamping(0.0, 0.1, 1.0, 0.2, 2.0), InputError);
}

TEST(Ikeda, BareHullSplitIsExactlyLinearPlusQuadratic) {
  // Without bilge keels only the eddy term depends on the amplitude, linearly, so the split by
  // components at one amplitude reproduces the estimate at any other.
  IkedaInput in = s175Like().in;
  in.bilgeKeelLength = 0.0;
  in.bilgeKeelBreadth = 0.0;
  const LinearQuadraticDamping d = componentSplit(ikedaRollDamping(in), in.omega, in.rollAmplitude);
  EXPECT_GT(d.b1, 0.0);
  EXPECT_GT(d.b2, 0.0);
  in.rollAmplitude = deg2rad(17.0);
  const double expected = d.b1 + 8.0 / (3.0 * kPi) * in.omega * in.rollAmplitude * d.b2;
  EXPECT_REL_NEAR(ikedaRollDamping(in).b44, expected, 1e-10);
}

// The two-amplitude secant of the convex bilge-keel regression gives a negative B1 above
// about 18 deg (the reason the model builder splits by component); the component split keeps
// B1 positive and reproduces the estimate at its own amplitude.
TEST(Ikeda, ComponentSplitKeepsTheLinearPartPositive) {
  IkedaInput in = s175Like().in;
  for (double deg : {5.0, 10.0, 20.0, 25.0}) {
    in.rollAmplitude = deg2rad(deg);
    const IkedaResult r = ikedaRollDamping(in);
    const LinearQuadraticDamping d = componentSplit(r, in.omega, in.rollAmplitude);
    EXPECT_GT(d.b1, 0.0) << deg;
    EXPECT_REL_NEAR(d.b1 + 8.0 / (3.0 * kPi) * in.omega * in.rollAmplitude * d.b2, r.b44, 1e-12);
    IkedaInput lo = in, hi = in;
    lo.rollAmplitude = 0.5 * in.rollAmplitude;
    hi.rollAmplitude = 1.5 * in.rollAmplitude;
    const LinearQuadraticDamping secant =
        splitEquivalentDamping(in.omega, lo.rollAmplitude, ikedaRollDamping(lo).b44,
                               hi.rollAmplitude, ikedaRollDamping(hi).b44);
    if (deg >= 20.0) {
      EXPECT_LT(secant.b1, 0.0) << deg;
    }
  }
  // Without the wave component (a panel method gives the potential damping).
  const IkedaResult r = ikedaRollDamping(in);
  EXPECT_NEAR(componentSplit(r, in.omega, in.rollAmplitude).b1 -
                  componentSplit(r, in.omega, in.rollAmplitude, false).b1,
              r.wave * r.scale, 1e-9 * r.b44);
}

// Ikeda's original method on the S175's midship section (B 25.4 m, d 9.5 m, sigma 0.97, G
// 0.05 m above the waterline): its eddy-making coefficient against the one the simplified
// formula's regression gives for the S175 (Kawahara et al. 2011 fitted it to the original
// method); measured 0.419 against 0.416.
TEST(Ikeda, OriginalMidshipEddyCoefficientMatchesTheRegression) {
  const IkedaSection mid{0.0, 25.4, 9.5, 0.97 * 25.4 * 9.5};
  const double og = -0.05;
  const double cr = eddyMakingCoefficient(mid, og);
  // The regression's C_R (eddyZeroSpeedHat's A_E exp(B_E1 + B_E2 Cm^B_E3)) from its
  // nondimensional eddy damping: B_E_hat = 4 omega_hat phi_a C_R / (3 pi Cb (B/d)^3).
  IkedaInput in = s175Like().in;
  in.og = og;
  const IkedaResult r = ikedaRollDamping(in);
  const double bd = in.beam / in.draft;
  const double crRegression =
      r.eddy * 3.0 * kPi * in.cb * bd * bd * bd / (4.0 * r.omegaHat * in.rollAmplitude);
  EXPECT_REL_NEAR(cr, crRegression, 0.02);
}

// The original method on a prismatic hull of that section: its bilge-keel component (normal
// force and hull pressure) against the regression's for the same keels (measured 4 % apart on
// the S175's own sections through the case), its eddy damping (4 / 3 pi) rho L d^4 omega phi_a
// C_R exactly, and friction with Kato's turbulent term above the laminar one.
TEST(Ikeda, OriginalMethodOnAPrismaticHull) {
  const S175 ship = s175Like();
  IkedaOriginalInput oi;
  oi.ship = ship.in;
  oi.ship.cb = 0.97;
  oi.ship.cm = 0.97;
  const IkedaSection mid{0.0, 25.4, 9.5, 0.97 * 25.4 * 9.5};
  for (int i = 0; i <= 20; ++i) {
    IkedaSection s = mid;
    s.x = -87.5 + 175.0 * i / 20.0;
    oi.sections.push_back(s);
  }
  const IkedaResult r = ikedaOriginal(oi);
  const double cr = eddyMakingCoefficient(mid, ship.in.og);
  const double eddy = 4.0 / (3.0 * kPi) * oi.ship.rho * 175.0 * std::pow(9.5, 4) * ship.in.omega *
                      ship.in.rollAmplitude * cr;
  EXPECT_REL_NEAR(r.eddy * r.scale, eddy, 1e-9);
  IkedaInput simple = ship.in;
  simple.cb = 0.97;
  const IkedaResult rs = ikedaRollDamping(simple);
  EXPECT_REL_NEAR(r.bilgeKeel, rs.bilgeKeel, 0.25);
  EXPECT_GT(r.friction, 0.0);
  EXPECT_NEAR(r.total, r.friction + r.wave + r.eddy + r.bilgeKeel + r.lift, 1e-12);
  // The panel method's wave damping replaces the regression's when given.
  oi.waveDamping = 1.0e6;
  EXPECT_REL_NEAR(ikedaOriginal(oi).wave * r.scale, 1.0e6, 1e-12);
  oi.sections.resize(2);
  EXPECT_THROW(ikedaOriginal(oi), InputError);
}

// Outside its range the eddy regression turns negative for a box (Cb = Cm = 1): the component
// is set to zero with a warning instead of making negative damping.
TEST(Ikeda, NegativeRegressionComponentsAreRefusedWithAWarning) {
  IkedaInput in = s175Like().in;
  in.cb = 1.0;
  in.cm = 1.0;
  in.beam = 20.0;
  in.draft = 5.0;
  in.og = 5.0 - 6.0;
  in.bilgeKeelLength = 0.0;
  in.bilgeKeelBreadth = 0.0;
  in.omega = 0.79;
  const IkedaResult r = ikedaRollDamping(in);
  EXPECT_GE(r.eddy, 0.0);
  EXPECT_GT(r.total, 0.0);
  bool warned = false;
  for (const std::string& w : r.warnings)
    warned = warned || w.find("negative") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace seaway::forces
