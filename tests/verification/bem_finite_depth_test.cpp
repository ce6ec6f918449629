// The panel method in finite depth: the deep-water limit of the finite-depth solver and the
// effect of a near bottom (the McCamy-Fuchs check is in slow/bem_mccamy_fuchs_test.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "seaway/error.h"
#include "seaway/geometry/generators.h"
#include "seaway/hydro/bem.h"
#include "seaway_test.h"

namespace seaway::hydro {
namespace {

constexpr double kPi = std::numbers::pi;

// A hemisphere in water 6 radii deep at k h 9-18: the finite-depth Green function (the
// bottom is too near for the switch to the deep-water one) gives the deep-water added mass,
// damping and excitation, and its omega -> infinity limit (images in both planes) in 30 radii
// the deep-water one.
TEST(BemFiniteDepth, DeepWaterLimitOfTheFiniteDepthSolver) {
  const geometry::Mesh wetted = wettedSurface(geometry::makeHemisphere(1.0, 500));
  BemOptions deep;
  deep.rho = 1000.0;
  BemOptions finite = deep;
  finite.depth = 6.0;
  const BemSolver a(wetted, deep), b(wetted, finite);
  for (double kk : {1.5, 2.0, 3.0}) {
    const double w = std::sqrt(kk * deep.g);
    ASSERT_FALSE(b.deepWaterGreenAt(w));
    const BemFrequency fa = a.solve(w, {0.0, kPi / 3.0});
    const BemFrequency fb = b.solve(w, {0.0, kPi / 3.0});
    SCOPED_TRACE(testing::Message() << "K a " << kk);
    EXPECT_REL_NEAR(fb.addedMass(2, 2), fa.addedMass(2, 2), 0.005);
    EXPECT_REL_NEAR(fb.damping(2, 2), fa.damping(2, 2), 0.005);
    EXPECT_REL_NEAR(fb.addedMass(0, 0), fa.addedMass(0, 0), 0.005);
    EXPECT_REL_NEAR(fb.damping(0, 0), fa.damping(0, 0), 0.005);
    EXPECT_REL_NEAR(std::abs(fb.excitation[1][1]), std::abs(fa.excitation[1][1]), 0.005);
    EXPECT_REL_NEAR(std::abs(fb.excitation[1][2]), std::abs(fa.excitation[1][2]), 0.005);
  }
  finite.depth = 30.0;
  const BemSolver c(wetted, finite);
  const Mat6 ia = a.addedMassLimit(true), ib = c.addedMassLimit(true);
  EXPECT_REL_NEAR(ib(2, 2), ia(2, 2), 0.005);
  EXPECT_REL_NEAR(ib(0, 0), ia(0, 0), 0.005);
  EXPECT_THROW(c.addedMassLimit(false), Error);
}

// In shallow water the bottom raises the heave added mass of a hemisphere at omega -> infinity
// (the flow squeezed between body and bottom), faces on the bottom are dry, and a hull below
// the bottom is refused.
TEST(BemFiniteDepth, BottomProximity) {
  const geometry::Mesh wetted = wettedSurface(geometry::makeHemisphere(1.0, 500));
  BemOptions deep;
  deep.rho = 1000.0;
  BemOptions shallow = deep;
  shallow.depth = 1.25;
  const double deepA = BemSolver(wetted, deep).addedMassLimit(true)(2, 2);
  const double shallowA = BemSolver(wetted, shallow).addedMassLimit(true)(2, 2);
  std::printf("A33(inf): deep %.1f, depth 1.25 a %.1f kg\n", deepA, shallowA);
  EXPECT_GT(shallowA, 1.2 * deepA);
  // A cylinder standing on the bottom: its bottom disc is dry, so the closed mesh solves as
  // its side alone.
  BemOptions bed = deep;
  bed.depth = 2.0;
  const geometry::Mesh closed = wettedSurface(geometry::makeVerticalCylinder(0.5, 2.0, 0.5, 400));
  geometry::Mesh side;
  for (const geometry::Face& f : closed.faces()) {
    bool bottom = true;
    std::array<int, 4> ids{-1, -1, -1, -1};
    for (int k = 0; k < f.size(); ++k) {
      bottom = bottom && closed.vertices()[f.v[k]].z() < -2.0 + 1e-9;
      ids[k] = side.addVertex(closed.vertices()[f.v[k]]);
    }
    if (bottom)
      continue;
    if (f.isQuad()) {
      side.addQuad(ids[0], ids[1], ids[2], ids[3]);
    } else {
      side.addTriangle(ids[0], ids[1], ids[2]);
    }
  }
  ASSERT_LT(side.faceCount(), closed.faceCount());
  const double w = std::sqrt(1.5 * deep.g);
  const BemFrequency fc = BemSolver(closed, bed).solve(w, {0.0});
  const BemFrequency fs = BemSolver(side, bed).solve(w, {0.0});
  EXPECT_REL_NEAR(std::abs(fc.excitation[0][0]), std::abs(fs.excitation[0][0]), 1e-9);
  EXPECT_REL_NEAR(fc.addedMass(0, 0), fs.addedMass(0, 0), 1e-9);
  BemOptions tooShallow = deep;
  tooShallow.depth = 0.9;
  EXPECT_THROW(BemSolver(wetted, tooShallow), InputError);
}

// Where the finite-depth and the deep-water Green functions agree to well below the solver's
// accuracy (k h >= 8 and a bottom far below the body), finite depth takes the deep-water one:
// a hemisphere of radius 1 m in 10 m of water at k h = 12 solves as in deep water (the
// finite-depth Green function gave A, B and X within 5.5e-5 of it there, and within 2.2e-4
// for k h 8-20: measured before the switch), at the deep water's cost. At k h = 4, or with
// only 4 m of water under the body, the finite-depth Green function stays.
TEST(BemFiniteDepth, TakesTheDeepWaterGreenFunctionWhereItIsExact) {
  const geometry::Mesh wetted = wettedSurface(geometry::makeHemisphere(1.0, 300));
  BemOptions deep;
  deep.rho = 1000.0;
  BemOptions shallow = deep;
  shallow.depth = 10.0;
  const BemSolver fd(wetted, shallow), dw(wetted, deep);
  auto omegaAt = [&](double kh, double h) {
    const double k = kh / h;
    return std::sqrt(deep.g * k * std::tanh(kh));
  };
  EXPECT_TRUE(fd.deepWaterGreenAt(omegaAt(12.0, 10.0)));
  EXPECT_FALSE(fd.deepWaterGreenAt(omegaAt(4.0, 10.0)));
  BemOptions near = deep;
  near.depth = 5.0;
  EXPECT_FALSE(BemSolver(wetted, near).deepWaterGreenAt(omegaAt(12.0, 5.0)));
  EXPECT_FALSE(dw.deepWaterGreenAt(1.0));
  const double w = omegaAt(12.0, 10.0);
  const BemFrequency a = fd.solve(w, {0.0}), b = dw.solve(w, {0.0});
  EXPECT_TRUE(a.deepWaterGreen);
  EXPECT_REL_NEAR(a.addedMass(2, 2), b.addedMass(2, 2), 1e-12);
  EXPECT_REL_NEAR(a.damping(0, 0), b.damping(0, 0), 1e-12);
  // The incident wave is the finite-depth one: at k h = 12 it differs from e^{kz} by e^{-24}.
  EXPECT_REL_NEAR(std::abs(a.excitation[0][2]), std::abs(b.excitation[0][2]), 1e-8);
}

}  // namespace
}  // namespace seaway::hydro
