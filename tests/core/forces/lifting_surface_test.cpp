// Lift curves (low-aspect-ratio theory against Helmbold, stall, tables) and the sign
// conventions of the quasi-steady surface loads.

#include "seaway/forces/lifting_surface.h"

#include <cmath>

#include "seaway/error.h"
#include "seaway_test.h"

namespace seaway::forces {
namespace {

// Whicker & Fehlner's slope with the default section efficiency (0.95) lies below Helmbold's
// for every aspect ratio and within 5 % of it for A = 1..6; the gap closes towards the
// slender-wing limit at small A, and the model-scale efficiency 0.9 lies further below.
TEST(LiftSlope, WhickerFehlnerAgainstHelmbold) {
  for (double a = 0.25; a <= 6.0 + 1e-9; a += 0.25) {
    const double wf = whickerFehlnerLiftSlope(a, 0.0);
    const double h = helmboldLiftSlope(a);
    EXPECT_LT(wf, h) << "A = " << a;
    if (a >= 1.0) {
      EXPECT_REL_NEAR(wf, h, 0.05);
    }
    EXPECT_LT(whickerFehlnerLiftSlope(a, 0.0, 0.9), wf) << "A = " << a;
    if (a > 0.25) {
      EXPECT_GT(1.0 - wf / h,
                1.0 - whickerFehlnerLiftSlope(a - 0.25, 0.0) / helmboldLiftSlope(a - 0.25))
          << "A = " << a;
    }
  }
  // The default lift curve of a surface uses that slope.
  const LiftCurve c = LiftCurve::lowAspectRatio(3.0, 0.0, deg2rad(25.0), 0.9, 0.01,
                                                LiftingSurfaceSpec{}.sectionEfficiency);
  EXPECT_REL_NEAR(c.liftSlope(), whickerFehlnerLiftSlope(3.0, 0.0), 1e-12);
  // Unit section efficiency and no sweep is Helmbold's formula itself (the limit check).
  for (double a : {0.5, 1.0, 3.0, 6.0})
    EXPECT_REL_NEAR(whickerFehlnerLiftSlope(a, 0.0, 1.0), helmboldLiftSlope(a), 1e-12);
  // Slender-wing limit pi A / 2 of Helmbold at small A; sweep lowers the slope.
  EXPECT_REL_NEAR(helmboldLiftSlope(0.01), kPi * 0.01 / 2.0, 1e-4);
  EXPECT_LT(whickerFehlnerLiftSlope(2.0, deg2rad(30.0)), whickerFehlnerLiftSlope(2.0, 0.0));
}

// The lift grows to the stall angle and then drops; drag keeps growing.
TEST(LiftCurve, StallDropsTheLift) {
  const LiftCurve c = LiftCurve::lowAspectRatio(2.0, 0.0, deg2rad(22.0), 0.9, 0.01, 0.9);
  const double atStall = c.at(deg2rad(22.0)).cl;
  EXPECT_GT(atStall, c.at(deg2rad(15.0)).cl);
  EXPECT_LT(c.at(deg2rad(30.0)).cl, 0.6 * atStall);
  EXPECT_GT(c.at(deg2rad(30.0)).cd, c.at(deg2rad(20.0)).cd);
  // Odd lift, even drag, and the linear slope near zero.
  EXPECT_NEAR(c.at(-0.1).cl, -c.at(0.1).cl, 1e-12);
  EXPECT_NEAR(c.at(-0.1).cd, c.at(0.1).cd, 1e-12);
  EXPECT_REL_NEAR(c.at(1e-4).cl / 1e-4, c.liftSlope(), 1e-3);
}

// A table from 0 deg is mirrored and interpolated linearly; a descending table is an error.
TEST(LiftCurve, TableInterpolatesAndMirrors) {
  LiftTable t{{0.0, deg2rad(10.0), deg2rad(20.0)}, {0.0, 0.8, 1.0}, {0.01, 0.05, 0.2}};
  const LiftCurve c = LiftCurve::fromTable(t);
  EXPECT_NEAR(c.at(deg2rad(5.0)).cl, 0.4, 1e-12);
  EXPECT_NEAR(c.at(deg2rad(-15.0)).cl, -0.9, 1e-12);
  EXPECT_NEAR(c.at(deg2rad(-15.0)).cd, 0.125, 1e-12);
  EXPECT_NEAR(c.at(deg2rad(40.0)).cl, 1.0, 1e-12);
  t.alpha = {0.0, 0.2, 0.1};
  EXPECT_THROW(LiftCurve::fromTable(t), InputError);
}

LiftingSurfaceSpec rudderSpec() {
  LiftingSurfaceSpec s;
  s.position = Vec3(-80.0, 0.0, -2.0);
  s.dihedral = deg2rad(90.0);
  s.span = 6.0;
  s.rootChord = 4.0;
  s.tipChord = 4.0;
  return s;
}

// A rudder (span down) at the stern with a positive angle pushes the stern to port: the bow
// turns to starboard (negative yaw moment); moving to port gives a force to starboard.
TEST(SurfaceLoad, RudderSigns) {
  const LiftingSurfaceSpec s = rudderSpec();
  const SurfaceGeometry g = surfaceGeometry(s, 1);
  EXPECT_NEAR(g.area, 24.0, 1e-12);
  EXPECT_NEAR(g.centre.z(), -5.0, 1e-12);
  const LiftCurve c = LiftCurve::lowAspectRatio(g.aspectRatio, 0.0, 0.4, 0.9, 0.01, 0.9);
  const Vec3 ahead(8.0, 0.0, 0.0);
  const SurfaceLoad l = surfaceLoad(g, c, deg2rad(10.0), ahead, Vec3::Zero(), 1025.0);
  EXPECT_NEAR(l.alpha, deg2rad(10.0), 1e-12);
  EXPECT_GT(l.tau[kSway], 0.0);
  EXPECT_LT(l.tau[kYaw], 0.0);
  EXPECT_LT(l.tau[kSurge], 0.0);
  // Lift magnitude q S C_L.
  EXPECT_REL_NEAR(l.lift, 0.5 * 1025.0 * 64.0 * 24.0 * c.at(deg2rad(10.0)).cl, 1e-12);
  const SurfaceLoad side = surfaceLoad(g, c, 0.0, Vec3(8.0, 1.0, 0.0), Vec3::Zero(), 1025.0);
  EXPECT_NEAR(side.alpha, -std::atan(1.0 / 8.0), 1e-12);
  EXPECT_LT(side.tau[kSway], 0.0);
  // Water moving with the surface cancels the inflow.
  const SurfaceLoad none = surfaceLoad(g, c, 0.2, ahead, ahead, 1025.0);
  EXPECT_NEAR(none.tau.norm(), 0.0, 1e-9);
}

// A mirrored fin pair with the same positive angle heels the ship to starboard on both sides,
// and a roll rate on fixed fins is damped.
TEST(SurfaceLoad, MirroredFinsRollTogether) {
  LiftingSurfaceSpec s;
  s.position = Vec3(0.0, -12.0, -6.0);
  s.span = 3.0;
  s.rootChord = 3.0;
  s.tipChord = 2.0;
  s.mirrored = true;
  const SurfaceGeometry stbd = surfaceGeometry(s, 1), port = surfaceGeometry(s, -1);
  EXPECT_LT(stbd.span.y(), 0.0);
  EXPECT_GT(port.span.y(), 0.0);
  EXPECT_NEAR(port.centre.y(), -stbd.centre.y(), 1e-12);
  const LiftCurve c = LiftCurve::lowAspectRatio(2.0, 0.0, 0.4, 0.9, 0.01, 0.9);
  const Vec3 ahead(8.0, 0.0, 0.0);
  for (const SurfaceGeometry* g : {&stbd, &port}) {
    EXPECT_GT(surfaceLoad(*g, c, 0.1, ahead, Vec3::Zero(), 1025.0).tau[kRoll], 0.0);
    // Rolling to starboard (p > 0): the surface velocity at the centre is p x r.
    const Vec3 v = ahead + Vec3(0.1, 0.0, 0.0).cross(g->centre);
    EXPECT_LT(surfaceLoad(*g, c, 0.0, v, Vec3::Zero(), 1025.0).tau[kRoll], 0.0);
  }
}

}  // namespace
}  // namespace seaway::forces
