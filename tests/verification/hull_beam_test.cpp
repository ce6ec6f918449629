// The hull girder's free-free Timoshenko beam (geometry/hull_beam.h) against what does not share
// its code:
// - the Euler-Bernoulli limit (shear stiffness a million times the bending's per L^2, no rotary
//   inertia): omega_n = (beta_n L)^2 sqrt(EI / (m L^4)), beta_n L the roots of
//   cos(x) cosh(x) = 1 (4.730041, 7.853205, 10.995608; e.g. Blevins, Formulas for Natural
//   Frequency and Mode Shape, table 8-1);
// - a uniform Timoshenko beam with shear and rotary inertia that matter (the 2-node frequency
//   4 % below Euler's): the free-free boundary-value problem of Timoshenko's equations solved by
//   shooting (fourth-order Runge-Kutta along the beam, the frequency where the end conditions'
//   determinant changes sign), no finite elements;
// - wet: a uniform added mass m_a and a uniform foundation k (the waterplane's restoring of a
//   wall-sided box) keep the uniform beam's modes, so omega^2 = (EI beta^4 + k) / (m + m_a);
//   ritzModes in the dry modes' basis must find it (the 2-node wet frequency within 1 %).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "seaway/error.h"
#include "seaway/geometry/hull_beam.h"

namespace seaway {
namespace {

using geometry::BeamModel;
using geometry::BeamModes;
using geometry::BeamPlane;
using geometry::BeamStiffness;
using geometry::MassItem;

constexpr double kL = 100.0, kMass = 1.0e5;  // kg, uniform over [0, L]: 1,000 kg/m
constexpr std::array<double, 3> kBetaL = {4.73004074, 7.85320462, 10.9956078};

BeamModel uniformBeam(double ei, double ga, double rotaryRadius, int elements,
                      BeamPlane plane = BeamPlane::kVertical) {
  const std::vector<MassItem> items = {{"hull", kMass, 0.0, kL, 0.0, 0.0, 0.0, 0.0}};
  const std::vector<BeamStiffness> table = {{50.0, ei, ga, ei, ga}};
  return geometry::hullBeam(items, table, plane, 0.0, kL, elements, rotaryRadius);
}

TEST(HullBeam, EulerLimitOfAUniformFreeFreeBeam) {
  const double ei = 1.0e10, m = kMass / kL;
  for (BeamPlane plane : {BeamPlane::kVertical, BeamPlane::kHorizontal}) {
    const BeamModel b = uniformBeam(ei, 1.0e6 * ei / (kL * kL), 0.0, 200, plane);
    const BeamModes modes = geometry::freeFreeModes(b, 3);
    ASSERT_EQ(modes.modes(), 5);
    EXPECT_EQ(modes.omega[0], 0.0);
    EXPECT_EQ(modes.omega[1], 0.0);
    for (int n = 0; n < 3; ++n) {
      const double exact = kBetaL[n] * kBetaL[n] * std::sqrt(ei / (m * std::pow(kL, 4)));
      EXPECT_NEAR(modes.omega[2 + n] / exact, 1.0, 1e-3) << "mode " << n + 2 << "-node";
      // omega^2 = K / M of the mode.
      EXPECT_NEAR(modes.stiffness[2 + n] / modes.mass[2 + n] / (exact * exact), 1.0, 2e-3);
    }
    // The 2-node mode: ends up, max |w| = 1 at an end, nodes near 0.224 L and 0.776 L.
    const BeamModes& md = modes;
    EXPECT_NEAR(geometry::modeAt(md, 2, 0.0).w, 1.0, 1e-3);
    EXPECT_NEAR(geometry::modeAt(md, 2, kL).w, 1.0, 1e-3);
    EXPECT_NEAR(geometry::modeAt(md, 2, 0.2242 * kL).w, 0.0, 5e-3);
    EXPECT_LT(geometry::modeAt(md, 2, 0.5 * kL).w, -0.5);
    // Free ends: the mode's bending strain vanishes there (to the element's size).
    const double kMid = std::abs(geometry::modeAt(md, 2, 0.5 * kL).kappa);
    EXPECT_LT(std::abs(md.kappa(0, 2)), 0.02 * kMid);
    EXPECT_LT(std::abs(md.kappa(199, 2)), 0.02 * kMid);
    // Sagging curvature at the middle of the 2-node mode (w'' > 0 there): kappa = -theta' < 0
    // in the vertical plane (hogging positive), +theta' in the horizontal.
    EXPECT_LT((plane == BeamPlane::kVertical ? 1.0 : -1.0) * geometry::modeAt(md, 2, 50.0).kappa,
              0.0);
    // Orthogonal in the beam's mass to the rigid modes.
    Eigen::MatrixXd K, M;
    geometry::beamMatrices(b, K, M);
    const Eigen::MatrixXd mm = md.shape.transpose() * M * md.shape;
    for (int j = 2; j < 5; ++j) {
      EXPECT_LT(std::abs(mm(0, j)), 1e-6 * std::sqrt(mm(0, 0) * mm(j, j)));
      EXPECT_LT(std::abs(mm(1, j)), 1e-6 * std::sqrt(mm(1, 1) * mm(j, j)));
    }
    // The rigid modes strain nothing.
    EXPECT_LT((K * md.shape.col(0)).norm(), 1e-6 * K.norm());
    EXPECT_LT((K * md.shape.col(1)).norm(), 1e-6 * K.norm());
  }
}

// Timoshenko's equations for a harmonic free vibration, state (w, theta, M, Q) with
// M = EI theta', Q = kGA (w' - theta):
//   w' = theta + Q / kGA, theta' = M / EI, M' = -Q - omega^2 J theta, Q' = -omega^2 m w.
// Free ends: M = Q = 0. The two solutions from (w, theta) = (1, 0) and (0, 1) at x = 0; the
// determinant of their (M, Q) at x = L vanishes at a natural frequency.
double shootingDeterminant(double omega, double ei, double ga, double m, double j) {
  using S = std::array<double, 4>;
  auto f = [&](const S& y) {
    return S{y[1] + y[3] / ga, y[2] / ei, -y[3] - omega * omega * j * y[1],
             -omega * omega * m * y[0]};
  };
  std::array<S, 2> end{};
  for (int c = 0; c < 2; ++c) {
    S y = c == 0 ? S{1, 0, 0, 0} : S{0, 1, 0, 0};
    const int n = 4000;
    const double h = kL / n;
    for (int i = 0; i < n; ++i) {
      auto add = [](const S& a, const S& b, double s) {
        return S{a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2], a[3] + s * b[3]};
      };
      const S k1 = f(y), k2 = f(add(y, k1, h / 2)), k3 = f(add(y, k2, h / 2)),
              k4 = f(add(y, k3, h));
      for (int q = 0; q < 4; ++q)
        y[q] += h / 6.0 * (k1[q] + 2.0 * k2[q] + 2.0 * k3[q] + k4[q]);
    }
    end[c] = y;
  }
  // Scaled so that the sign change, not the size, matters.
  return (end[0][2] * end[1][3] - end[1][2] * end[0][3]) / (ei * ga);
}

double shootingFrequency(double lo, double hi, double ei, double ga, double m, double j) {
  double flo = shootingDeterminant(lo, ei, ga, m, j);
  // Scan for the first sign change, then bisect.
  const int scan = 400;
  double a = lo, fa = flo;
  for (int i = 1; i <= scan; ++i) {
    double b = lo + (hi - lo) * i / scan;
    const double fb = shootingDeterminant(b, ei, ga, m, j);
    if ((fa < 0) != (fb < 0)) {
      for (int it = 0; it < 60; ++it) {
        const double c = 0.5 * (a + b), fc = shootingDeterminant(c, ei, ga, m, j);
        if ((fa < 0) != (fc < 0))
          b = c;
        else {
          a = c;
          fa = fc;
        }
      }
      return 0.5 * (a + b);
    }
    a = b;
    fa = fb;
  }
  return std::nan("");
}

TEST(HullBeam, TimoshenkoBeamAgainstShootingOnItsEquations) {
  // Shear stiffness and rotary inertia of a ship-like girder: EI / (kGA L^2) = 0.005, the
  // section's radius of gyration about the neutral axis 4 m.
  const double ei = 2.0e11, ga = 4.0e9, r = 4.0, m = kMass / kL;
  const BeamModes modes = geometry::freeFreeModes(uniformBeam(ei, ga, r, 240), 2);
  const double euler2 = kBetaL[0] * kBetaL[0] * std::sqrt(ei / (m * std::pow(kL, 4)));
  const double w2 = shootingFrequency(0.5 * euler2, 1.2 * euler2, ei, ga, m, m * r * r);
  ASSERT_TRUE(std::isfinite(w2));
  EXPECT_LT(w2 / euler2, 0.97);  // shear and rotary inertia matter here
  EXPECT_NEAR(modes.omega[2] / w2, 1.0, 2e-3);
  const double w3 = shootingFrequency(1.01 * w2, 3.0 * euler2, ei, ga, m, m * r * r);
  ASSERT_TRUE(std::isfinite(w3));
  EXPECT_NEAR(modes.omega[3] / w3, 1.0, 3e-3);
}

TEST(HullBeam, WetUniformBeamWithAddedMassAndRestoring) {
  // m_a = 0.8 m (about a floating section's at omega -> infinity), k = rho g B with B = 16 m.
  const double ei = 1.0e10, m = kMass / kL, ma = 0.8 * m, k = 1025.0 * 9.81 * 16.0;
  const BeamModel b = uniformBeam(ei, 1.0e6 * ei / (kL * kL), 0.0, 200);
  const BeamModes dry = geometry::freeFreeModes(b, 5);
  Eigen::MatrixXd K, M;
  geometry::beamMatrices(b, K, M);
  // Without rotary inertia the beam's mass matrix is m int w_k w_l dx.
  const Eigen::MatrixXd wW = dry.shape.transpose() * M * dry.shape / m;
  const BeamModes wet = geometry::ritzModes(b, dry, ma * wW, k * wW);
  ASSERT_EQ(wet.modes(), 7);
  // The rigid ones: heave and pitch on the foundation, sqrt(k / (m + m_a)).
  EXPECT_NEAR(wet.omega[0] / std::sqrt(k / (m + ma)), 1.0, 1e-6);
  EXPECT_NEAR(wet.omega[1] / std::sqrt(k / (m + ma)), 1.0, 1e-6);
  for (int n = 0; n < 2; ++n) {
    const double beta = kBetaL[n] / kL;
    const double exact = std::sqrt((ei * std::pow(beta, 4) + k) / (m + ma));
    EXPECT_NEAR(wet.omega[2 + n] / exact, 1.0, 1e-3) << n + 2 << "-node wet";
    EXPECT_NEAR(wet.mass[2 + n] / dry.mass[2 + n], (m + ma) / m, 1e-3);
  }
}

TEST(HullBeam, RefusesWhatCannotBeABeam) {
  const std::vector<MassItem> items = {{"hull", kMass, 0.0, kL, 0.0, 0.0, 0.0, 0.0}};
  EXPECT_THROW(geometry::hullBeam(items, {{0.0, 0.0, 1.0, 1.0, 1.0}}, BeamPlane::kVertical, 0.0, kL,
                                  50, 0.0),
               Error);
  EXPECT_THROW(geometry::hullBeam(items, {{0.0, 1.0, 1.0, 1.0, 1.0}, {0.0, 1.0, 1.0, 1.0, 1.0}},
                                  BeamPlane::kVertical, 0.0, kL, 50, 0.0),
               Error);
  // Mass past the beam's end.
  EXPECT_THROW(geometry::hullBeam(items, {{0.0, 1.0, 1.0, 1.0, 1.0}}, BeamPlane::kVertical, 0.0,
                                  0.5 * kL, 50, 0.0),
               Error);
  // A beam with a stretch that weighs nothing.
  const std::vector<MassItem> gap = {{"aft", 0.5 * kMass, 0.0, 30.0, 0.0, 0.0, 0.0, 0.0},
                                     {"fore", 0.5 * kMass, 70.0, kL, 0.0, 0.0, 0.0, 0.0}};
  const BeamModel b = geometry::hullBeam(gap, {{0.0, 1.0e10, 1.0e10, 1.0e10, 1.0e10}},
                                         BeamPlane::kVertical, 0.0, kL, 50, 0.0);
  EXPECT_THROW(geometry::freeFreeModes(b, 1), Error);
  EXPECT_THROW(geometry::freeFreeModes(uniformBeam(1e10, 1e10, 0.0, 4), 4), Error);
}

}  // namespace
}  // namespace seaway
