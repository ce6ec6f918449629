// The wet modes of the hull girder (build/hull_modes.h):
// - the panel method's added mass of generalised modes at omega -> infinity
//   (hydro::BemSolver::generalisedAddedMassInfinite) against its rigid-body added mass
//   (addedMassLimit, the six modes' own right-hand sides and force integral) for the rigid
//   modes' displacement fields, and its reciprocity A_kl = A_lk (Green's theorem; the solve
//   and the integral do not enforce it) for bending modes;
// - a uniform box barge's wet 2-node mode: the generalised added mass against strip theory's
//   (the 2D added mass of the section at omega -> infinity, a rectangle's in DNV-RP-C205
//   table A-1, integrated with the mode's w^2) times the three-dimensional reduction of
//   Kumai's formula J_2 = 1.02 - 2.1 B / L (Kumai 1958, empirical for ships: a plausibility
//   check, within 10 %); the waterplane restoring against rho g B int w^2 dx; the wet frequency
//   below the dry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "seaway/build/build.h"
#include "seaway/build/hull_modes.h"
#include "seaway/case/case.h"
#include "seaway/geometry/generators.h"
#include "seaway/hydro/bem.h"
#include "seaway_test.h"

namespace seaway {
namespace {

TEST(HullModes, GeneralisedAddedMassOfRigidModesIsTheRigidBodys) {
  const geometry::Mesh wetted = hydro::wettedSurface(geometry::makeBox(60.0, 10.0, 4.0, 8.0, 900));
  hydro::BemOptions o;
  o.referencePoint = Vec3(1.0, 0.0, 0.5);
  const hydro::BemSolver solver(wetted, o);
  const Mat6 A = solver.addedMassLimit(true);
  const Vec3 ref = o.referencePoint;
  // Even: heave, pitch; odd: sway, roll, yaw.
  auto even = [&](int k, const Vec3& x) {
    const Vec3 r = x - ref;
    return k == 0 ? Vec3(0, 0, 1) : Vec3(Vec3::UnitY().cross(r));
  };
  auto odd = [&](int k, const Vec3& x) {
    const Vec3 r = x - ref;
    return k == 0   ? Vec3(0, 1, 0)
           : k == 1 ? Vec3(Vec3::UnitX().cross(r))
                    : Vec3(Vec3::UnitZ().cross(r));
  };
  const Eigen::MatrixXd Ae = solver.generalisedAddedMassInfinite(even, 2, true);
  const Eigen::MatrixXd Ao = solver.generalisedAddedMassInfinite(odd, 3, false);
  const int ie[2] = {kHeave, kPitch}, io[3] = {kSway, kRoll, kYaw};
  for (int k = 0; k < 2; ++k)
    for (int l = 0; l < 2; ++l)
      EXPECT_NEAR(Ae(k, l), A(ie[k], ie[l]), 1e-9 * std::abs(A(ie[k], ie[k])));
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l)
      EXPECT_NEAR(Ao(k, l), A(io[k], io[l]), 1e-9 * std::abs(A(io[k], io[k])));
}

class HullModesCase : public test::ScratchFolderTest {};

// A uniform box barge, 100 x 10 m, draft 5 m: its mass (5,125 t) spread evenly.
constexpr const char* kBarge = R"(name: barge_modes
ship:
  hull: {generate: "box:100,10,5,10", panels: 2400}
  kg: 3 m
  gyradius: [3.5 m, 28.87 m, 28.87 m]
loads:
  stations: [0 m]
  neutral_axis: 0 m
  mass_items:
    - {name: hull, mass: 5125 t, x: [-50 m, 50 m], z: 0 m}
  elastic:
    stiffness: [[0 m, 2.0e11, 1.0e11, 6.0e11, 1.0e11]]
    modes: 2
    elements: 100
)";

TEST_F(HullModesCase, UniformBargeWetTwoNodeModeAgainstStripTheory) {
  const Case c = loadCase(write("barge.yaml", kBarge));
  const build::BuiltModel built = build::buildModel(c);
  const build::HullModes hm = build::caseHullModes(c, built);
  ASSERT_TRUE(hm.wetModes);
  const double L = 100.0, B = 10.0, rho = 1025.0, g = 9.81;
  const geometry::BeamModes& dry = hm.dry[0];
  const geometry::BeamModes& wet = hm.wet[0];
  ASSERT_EQ(wet.modes(), 4);
  // int w^2 dx of the dry 2-node mode (the beam's mass matrix has no rotary inertia here).
  const double m = 5.125e6 / L, w2 = dry.mass[2] / m;
  // Strip theory: the floating rectangle B x T at omega -> infinity is half the double body
  // B x 2T in infinite fluid moving across its B side: C_A rho pi (B/2)^2 with C_A = 1.51 for
  // a square (DNV-RP-C205 table A-1, a / b = 1).
  const double a2d = 0.5 * 1.51 * rho * std::numbers::pi * (B / 2) * (B / 2);
  const double kumai = 1.02 - 2.1 * B / L;
  const Eigen::MatrixXd& A = hm.addedMass[0];
  const Eigen::MatrixXd& C = hm.restoring[0];
  ASSERT_EQ(A.rows(), 7);  // rigid 2, elastic 2 + 3
  const double j2 = A(2, 2) / (a2d * w2);
  std::printf(
      "2-node: dry %.4f rad/s, wet %.4f rad/s; generalised added mass %.4g kg against "
      "strip theory's %.4g: J = %.3f (Kumai %.3f)\n",
      dry.omega[2], wet.omega[2], A(2, 2), a2d * w2, j2, kumai);
  EXPECT_NEAR(j2 / kumai, 1.0, 0.10);
  // Heave's added mass is the rigid body's (the even solve of the same panels), more than the
  // 2-node mode's per int w^2 dx (three-dimensional flow reduces a short wave more).
  EXPECT_GT(A(0, 0) / L, A(2, 2) / w2);
  // Reciprocity of the bending modes' added mass.
  for (int k = 0; k < 7; ++k)
    for (int l = 0; l < k; ++l)
      EXPECT_NEAR(A(k, l), A(l, k), 1e-3 * std::sqrt(std::abs(A(k, k) * A(l, l))));
  // The wall-sided box's waterplane: rho g B int w_k w_l dx (the beam's mass matrix / m).
  Eigen::MatrixXd K, M;
  geometry::beamMatrices(hm.beam[0], K, M);
  const Eigen::MatrixXd wW = dry.shape.transpose() * M * dry.shape / m;
  for (int k = 0; k < 4; ++k)
    for (int l = 0; l < 4; ++l)
      EXPECT_NEAR(C(k, l), rho * g * B * wW(k, l),
                  2e-3 * rho * g * B * std::sqrt(wW(k, k) * wW(l, l)));
  EXPECT_LT(wet.omega[2], dry.omega[2]);
  // The horizontal plane: no restoring, its own added mass.
  EXPECT_LT(hm.wet[1].omega[2], hm.dry[1].omega[2]);
  EXPECT_GT(hm.wet[1].omega[2], hm.wet[0].omega[2]);
}

TEST_F(HullModesCase, RefusesACaseWithoutTheSection) {
  std::string text = kBarge;
  text = text.substr(0, text.find("  elastic:"));
  const Case c = loadCase(write("plain.yaml", text));
  const build::BuiltModel built = build::buildModel(c);
  try {
    build::caseHullModes(c, built);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "loads.elastic");
  }
}

}  // namespace
}  // namespace seaway
