// Frozen-wake fin lattice: steady slope against the full vortex lattice, indicial response
// against Wagner's function, low-frequency heave and pitch against quasi-steady, zero force at
// zero angle, signs against the quasi-steady surface model, and the wake's scene mesh.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "seaway/error.h"
#include "seaway/forces/fin_lattice.h"
#include "seaway/forces/lifting_surface.h"
#include "seaway/forces/lifting_surface_system.h"
#include "seaway/forces/vortex_lattice.h"
#include "seaway/system/force_model.h"
#include "seaway_test.h"

namespace seaway::test {
namespace {

using forces::FinKinematics;
using forces::FinLattice;
using forces::LatticeOptions;
using forces::Planform;

// A stabiliser-like fin: span 1.2 m, chords 0.8 / 0.6 m (A = 1.71), root to tip.
Planform stabiliserFin() {
  Planform p;
  p.span = 1.2;
  p.rootChord = 0.8;
  p.tipChord = 0.6;
  p.layout = forces::PlanformLayout::kRootToTip;
  return p;
}

LatticeOptions finLattice() {
  LatticeOptions l;
  l.spanwise = 8;
  l.chordwise = 4;
  l.maxWakeRows = 40;
  return l;
}

// Inflow of speed u from ahead at angle alpha (positive: from -z, lift along +z).
FinKinematics inflowAt(double u, double alpha) {
  FinKinematics k;
  k.inflow = u * Vec3(-std::cos(alpha), 0.0, std::sin(alpha));
  return k;
}

// R. T. Jones' approximation of Wagner's function, s = 2 U t / c.
double jonesWagner(double s) {
  return 1.0 - 0.165 * std::exp(-0.0455 * s) - 0.335 * std::exp(-0.3 * s);
}

TEST(FinLattice, RejectsBadInput) {
  EXPECT_THROW(FinLattice(stabiliserFin(), finLattice(), 0.0, 0.05), InputError);
  EXPECT_THROW(FinLattice(stabiliserFin(), finLattice(), 5.0, 0.0), InputError);
  EXPECT_THROW(FinLattice(stabiliserFin(), finLattice(), 5.0, 0.05, -0.1), InputError);
  Planform p = stabiliserFin();
  p.span = 0.0;
  EXPECT_THROW(FinLattice(p, finLattice(), 5.0, 0.05), InputError);
}

// The steady solution, and many steps at a constant angle, give the lift slope of the full
// lattice's horseshoe solution (VortexLatticeSurface::solveSteady) for the same planform.
TEST(FinLattice, SteadySlopeMatchesFullLattice) {
  struct Shape {
    Planform planform;
    LatticeOptions lattice;
  };
  Planform wing;
  wing.span = 4.0;
  wing.rootChord = 1.0;
  wing.tipChord = 0.6;
  wing.sweep = deg2rad(15.0);
  LatticeOptions wingLattice;
  wingLattice.spanwise = 12;
  for (const Shape& shape : {Shape{stabiliserFin(), finLattice()}, Shape{wing, wingLattice}}) {
    const double full =
        forces::steadyCoefficients(shape.planform, shape.lattice, 0.0).clAlphaPerRad;
    const double alpha = deg2rad(0.5);
    FinLattice fin(shape.planform, shape.lattice, 5.0, 0.02);
    fin.solveSteady(inflowAt(5.0, alpha));
    const double steady = fin.loads().cl / alpha;
    fin.reset();
    for (int n = 0; n < 400; ++n)
      fin.step(inflowAt(5.0, alpha));
    const double stepped = fin.loads().cl / alpha;
    std::printf(
        "A = %.3f: full lattice %.4f, frozen wake steady %.4f, stepped %.4f, Helmbold "
        "%.4f /rad\n",
        shape.planform.aspectRatio(), full, steady, stepped,
        forces::helmboldLiftSlope(shape.planform.aspectRatio()));
    EXPECT_REL_NEAR(steady, full, 0.02);
    EXPECT_REL_NEAR(stepped, full, 0.02);
    // Induced drag: K&P's estimate from the downwash at the collocation points lies above the
    // full lattice's Kutta-Joukowski drag (measured: +30 % at A = 1.7, +10 % at A = 5).
    const double a4 = deg2rad(4.0);
    fin.solveSteady(inflowAt(5.0, a4));
    const double cdi =
        fin.loads().inducedDrag / (0.5 * kRhoSeaWater * 25.0 * shape.planform.area());
    const double cdiFull = forces::steadyCoefficients(shape.planform, shape.lattice, a4).cdi;
    std::printf("  C_Di at 4 deg: frozen wake %.5f, full lattice %.5f\n", cdi, cdiFull);
    EXPECT_GT(cdi, cdiFull);
    EXPECT_REL_NEAR(cdi, cdiFull, 0.35);
  }
}

// With the root against a wall (the hull), the fin is the half of a wing of twice its span:
// on the same uniform lattice its steady lift slope is the full lattice's for that wing, and
// it lies well above the free-root fin's.
TEST(FinLattice, RootWallIsTheHalfOfAWingOfTwiceTheSpan) {
  Planform fin = stabiliserFin();
  fin.sweep = deg2rad(10.0);
  fin.sweepLine = forces::SweepLine::kQuarterChord;
  LatticeOptions l = finLattice();
  l.spanSpacing = forces::Spacing::kUniform;
  Planform wing = fin;
  wing.layout = forces::PlanformLayout::kSymmetricWing;
  wing.span = 2.0 * fin.span;
  LatticeOptions lw = l;
  lw.spanwise = 2 * l.spanwise;
  const double full = forces::steadyCoefficients(wing, lw, 0.0).clAlphaPerRad;
  const double alpha = deg2rad(0.5);
  FinLattice walled(fin, l, 5.0, 0.02, 0.0, true);
  walled.solveSteady(inflowAt(5.0, alpha));
  const double slopeWall = walled.loads().cl / alpha;
  FinLattice free(fin, l, 5.0, 0.02, 0.0, false);
  free.solveSteady(inflowAt(5.0, alpha));
  const double slopeFree = free.loads().cl / alpha;
  std::printf("root wall %.4f /rad, wing of twice the span %.4f, free root %.4f\n", slopeWall, full,
              slopeFree);
  EXPECT_REL_NEAR(slopeWall, full, 0.005);
  EXPECT_GT(slopeWall, 1.2 * slopeFree);
  // Stepping to the steady state gives the same.
  walled.reset();
  for (int n = 0; n < 400; ++n)
    walled.step(inflowAt(5.0, alpha));
  EXPECT_REL_NEAR(walled.loads().cl / alpha, full, 0.02);
}

// A step in angle on a wing of aspect ratio 1000 (a 2-D section): the lift rises like
// Wagner's function.
TEST(FinLattice, IndicialLiftFollowsWagner) {
  Planform p;
  p.span = 1000.0;
  p.rootChord = 1.0;
  p.tipChord = 1.0;
  LatticeOptions l;
  l.spanwise = 20;
  l.chordwise = 4;
  l.maxWakeRows = 200;  // 100 chords: s up to 200
  const double u = 1.0, ds = 0.5, dt = ds * p.rootChord / (2.0 * u);
  FinLattice fin(p, l, u, dt);
  const double alpha = deg2rad(1.0);
  fin.solveSteady(inflowAt(u, alpha));
  const double steady = fin.loads().cl;
  fin.reset();
  double worst = 0.0, worstAt = 0.0;
  for (int n = 1; n <= 80; ++n) {
    fin.step(inflowAt(u, alpha));
    const double s = n * ds;
    const double ratio = fin.loads().cl / steady;
    if (n == 2 || n == 4 || n == 10 || n == 20 || n == 40 || n == 80)
      std::printf("s = %5.1f: C_L / C_L,steady %.4f, Jones %.4f\n", s, ratio, jonesWagner(s));
    if (s >= 3.0 && std::abs(ratio - jonesWagner(s)) > worst) {
      worst = std::abs(ratio - jonesWagner(s));
      worstAt = s;
    }
    if (n == 2) {
      // s = 1: Jones 0.59. Two steps of ds = 0.5 resolve the start coarsely: the full lattice
      // (VortexLatticeSurface, prescribed wake) gives the same 0.68 here.
      EXPECT_GT(ratio, 0.5);
      EXPECT_LT(ratio, 0.75);
    }
    if (n == 40) {  // 10 chords of travel
      EXPECT_GT(ratio, 0.9);
    }
  }
  std::printf("largest |C_L / C_L,steady - Jones| for s = 3-40: %.4f at s = %.1f\n", worst,
              worstAt);
  // The full lattice's prescribed wake stays within 0.019 of Jones over s = 3-40 with this
  // lattice and step (doc/theory/vortex-lattice.md); the frozen wake is the same at 1 deg.
  EXPECT_LT(worst, 0.025);
}

// Lift amplitude of a sinusoidal motion, from the last of `periods` periods.
double liftAmplitude(FinLattice& fin, double omega, int periods,
                     const std::function<FinKinematics(double)>& kinematics) {
  const int perPeriod = static_cast<int>(std::lround(2.0 * kPi / omega / fin.dt()));
  double lo = 0.0, hi = 0.0;
  for (int n = 1; n <= periods * perPeriod; ++n) {
    fin.step(kinematics(n * fin.dt()));
    if (n > (periods - 1) * perPeriod) {
      lo = std::min(lo, fin.loads().lift);
      hi = std::max(hi, fin.loads().lift);
    }
  }
  return 0.5 * (hi - lo);
}

// Heave and pitch at a reduced frequency k = omega c / 2U of 0.02: the lift amplitude is near
// the quasi-steady one (steady slope times the effective angle amplitude).
TEST(FinLattice, LowFrequencyMotionIsNearQuasiSteady) {
  const Planform p = stabiliserFin();
  const double u = 5.0, dt = 0.02, rho = kRhoSeaWater;
  const double k = 0.02, c = p.meanChord(), omega = 2.0 * u * k / c;
  FinLattice fin(p, finLattice(), u, dt);
  fin.solveSteady(inflowAt(u, deg2rad(0.5)));
  const double slope = fin.loads().cl / deg2rad(0.5);
  const double qs = 0.5 * rho * u * u * p.area();
  // Heave z = h0 sin(omega t): the fin moving up sees the water coming from above.
  const double h0 = 0.2;
  fin.reset();
  const double heave = liftAmplitude(fin, omega, 3, [&](double t) {
    FinKinematics kin;
    kin.inflow = Vec3(-u, 0.0, -h0 * omega * std::cos(omega * t));
    return kin;
  });
  const double heaveQs = qs * slope * h0 * omega / u;
  // Pitch (deflection) delta = d0 sin(omega t) about the hinge at the quarter root chord.
  const double d0 = deg2rad(3.0);
  fin.reset();
  const double pitch = liftAmplitude(fin, omega, 3, [&](double t) {
    FinKinematics kin;
    kin.inflow = Vec3(-u, 0.0, 0.0);
    kin.deflection = d0 * std::sin(omega * t);
    kin.deflectionRate = d0 * omega * std::cos(omega * t);
    return kin;
  });
  const double pitchQs = qs * slope * d0;
  std::printf("k = %.3f: heave lift amplitude / quasi-steady %.4f, pitch %.4f\n", k,
              heave / heaveQs, pitch / pitchQs);
  EXPECT_REL_NEAR(heave, heaveQs, 0.05);
  EXPECT_REL_NEAR(pitch, pitchQs, 0.05);
  EXPECT_LT(heave, heaveQs * 1.01);  // the shed wake lowers the lift, never raises it here
}

TEST(FinLattice, ZeroAngleGivesZeroForce) {
  FinLattice fin(stabiliserFin(), finLattice(), 5.0, 0.05);
  for (int n = 0; n < 60; ++n)
    fin.step(inflowAt(5.0, 0.0));
  EXPECT_EQ(fin.loads().force.norm(), 0.0);
  EXPECT_EQ(fin.loads().moment.norm(), 0.0);
  // With a zero-lift drag: only that, along the flow.
  const double cd0 = 0.01;
  FinLattice dragging(stabiliserFin(), finLattice(), 5.0, 0.05, cd0);
  dragging.step(inflowAt(5.0, 0.0));
  const double q = 0.5 * kRhoSeaWater * 25.0;
  EXPECT_REL_NEAR(dragging.loads().force.x(), -q * stabiliserFin().area() * cd0, 1e-12);
  EXPECT_NEAR(dragging.loads().force.z(), 0.0, 1e-12);
  EXPECT_NEAR(dragging.loads().lift, 0.0, 1e-12);
}

// On a hull, the lattice's force (through finMount) points the way the quasi-steady model's
// does: for a deflection, an inflow angle and a roll rate, on both fins of a mirrored pair.
TEST(FinLattice, SignsMatchQuasiSteady) {
  LiftingSurfaceSpec s;
  s.position = Vec3(0.0, 8.0, 6.0);
  s.span = 1.2;
  s.rootChord = 0.8;
  s.tipChord = 0.6;
  s.sweep = deg2rad(10.0);
  s.mirrored = true;
  const Planform p = forces::finPlanform(s);
  const double u = 6.0;
  for (int side : {1, -1}) {
    const forces::SurfaceGeometry g = forces::surfaceGeometry(s, side);
    const forces::FinMount mount = forces::finMount(g, s.rootChord);
    EXPECT_NEAR((mount.rotation.transpose() * mount.rotation - Mat3::Identity()).norm(), 0.0,
                1e-12);
    EXPECT_NEAR(mount.rotation.determinant(), 1.0, 1e-12);
    const forces::LiftCurve curve = forces::LiftCurve::lowAspectRatio(
        g.aspectRatio, s.sweep, s.stallAngle, s.crossFlowDrag, 0.0, s.sectionEfficiency);
    struct Case {
      double delta;
      Vec3 vSurface;  // ship velocity at the centre, B
    };
    const Vec3 ahead(u, 0.0, 0.0);
    for (const Case& c : {Case{deg2rad(3.0), ahead}, Case{0.0, Vec3(u, 0.0, 0.3)},
                          Case{0.0, ahead + Vec3(0.05, 0.0, 0.0).cross(g.centre)}}) {
      const forces::SurfaceLoad qs =
          forces::surfaceLoad(g, curve, c.delta, c.vSurface, Vec3::Zero(), kRhoSeaWater);
      FinLattice fin(p, finLattice(), u, 0.05);
      FinKinematics kin;
      kin.inflow = mount.rotation.transpose() * (-c.vSurface);
      kin.reference = mount.rotation.transpose() * (g.centre - mount.origin);
      kin.deflection = c.delta;
      fin.solveSteady(kin);
      const Vec3 f = mount.rotation * fin.loads().force;
      const Vec3 m = mount.rotation * fin.loads().moment + mount.origin.cross(f);
      const Vec3 fQs = qs.tau.head<3>();
      EXPECT_GT(f.dot(fQs), 0.9 * f.norm() * fQs.norm()) << "side " << side;
      EXPECT_GT(fin.loads().lift * qs.lift, 0.0);
      EXPECT_GT(m.x() * qs.tau[kRoll], 0.0);
      // Magnitudes: the lattice (free root) against Whicker & Fehlner, within 35 %.
      EXPECT_REL_NEAR(fin.loads().lift, qs.lift, 0.35);
    }
  }
}

// In the appendage model: no lattice load before the first accepted step, then the held
// load of the last step, near the quasi-steady one and of the same sign; the same columns.
TEST(FinLattice, AppendageSystemHoldsTheLatticeLoadOfTheLastStep) {
  AppendagesSpec qsSpec;
  LiftingSurfaceSpec fin;
  fin.name = "fin";
  fin.role = SurfaceRole::kFin;
  fin.position = Vec3(0.0, 8.0, 6.0);
  fin.span = 1.2;
  fin.rootChord = 0.8;
  fin.tipChord = 0.6;
  fin.mirrored = true;
  fin.fixedAngle = deg2rad(4.0);
  qsSpec.surfaces = {fin};
  AppendagesSpec vlmSpec = qsSpec;
  vlmSpec.surfaces[0].model = LiftModelKind::kVortexLattice;
  vlmSpec.surfaces[0].latticeRootWall = false;  // as the quasi-steady fin's geometric A
  forces::AppendageSystem qs(qsSpec, kRhoSeaWater), vlm(vlmSpec, kRhoSeaWater);
  EXPECT_EQ(vlm.outputNames(), qs.outputNames());
  system::ShipKinematics ship;
  ship.nu << 6.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  ship.nuSteady = ship.nu;
  Eigen::VectorXd xi(0), xiDot(0), z(qs.stateCount());
  qs.initialState(xi, xiDot, z);
  // Each model with its own run state (the lattice surfaces' wakes; none for the quasi-steady).
  const auto ctx = [&](system::ModelData* data) {
    return system::StageContext{ship, xi, xiDot, z, data};
  };
  const auto force = [&](const forces::AppendageSystem& a, system::ModelData* data) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(6), zDot = Eigen::VectorXd::Zero(z.size());
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(6, 6);
    system::StageOutput out{f, m, zDot, 6};
    a.evaluate(ctx(data), out);
    return Vec6(f.head<6>());
  };
  EXPECT_EQ(qs.makeData(), nullptr);
  const auto vlmData = vlm.makeData();
  const Vec6 fQs = force(qs, nullptr);
  EXPECT_GT(fQs[kRoll], 0.0);
  EXPECT_EQ(force(vlm, vlmData.get()).norm(), 0.0);
  vlm.afterStep(ctx(vlmData.get()), 0.05);
  const Vec6 f1 = force(vlm, vlmData.get());
  EXPECT_REL_NEAR(f1[kRoll], fQs[kRoll], 0.35);
  EXPECT_NEAR(f1[kSway], 0.0, 1e-9 * std::abs(f1[kHeave]) + 1e-9);
  EXPECT_LT(f1[kSurge], 0.0);
  // Steps at the same state hold the steady load it started from.
  for (int n = 0; n < 20; ++n)
    vlm.afterStep(ctx(vlmData.get()), 0.05);
  EXPECT_REL_NEAR(force(vlm, vlmData.get())[kRoll], f1[kRoll], 1e-9);
  // The root against the hull (the default): like the quasi-steady fin given the effective
  // aspect ratio 2 span^2 / area of a root closed by the hull.
  AppendagesSpec qsWall = qsSpec, vlmWall = vlmSpec;
  qsWall.surfaces[0].aspectRatio = 2.0 * fin.span * fin.span / (0.5 * fin.span * 1.4);
  vlmWall.surfaces[0].latticeRootWall = true;
  forces::AppendageSystem qs2(qsWall, kRhoSeaWater), vlm2(vlmWall, kRhoSeaWater);
  const auto vlm2Data = vlm2.makeData();
  vlm2.afterStep(ctx(vlm2Data.get()), 0.05);
  EXPECT_GT(force(vlm2, vlm2Data.get())[kRoll], 1.2 * f1[kRoll]);
  EXPECT_REL_NEAR(force(vlm2, vlm2Data.get())[kRoll], force(qs2, nullptr)[kRoll], 0.35);
  std::vector<double> values;
  vlm.outputs(ctx(vlmData.get()), values);
  ASSERT_EQ(values.size(), vlm.outputNames().size());
  // fin_deg, fin_command_deg, then fin_a_alpha_deg, fin_a_lift_kN, fin_a_drag_kN, ...
  EXPECT_NEAR(values[2], 4.0, 1e-9);
  EXPECT_GT(values[3], 0.0);
  EXPECT_GT(values[4], 0.0);
}

TEST(FinLattice, WakeSceneMeshCarriesTheCirculation) {
  FinLattice fin(stabiliserFin(), finLattice(), 5.0, 0.05);
  for (int n = 0; n < 10; ++n)
    fin.step(inflowAt(5.0, deg2rad(2.0)));
  const Vec3 origin(10.0, 2.0, -3.0);
  const scene::SceneMesh mesh = forces::wakeSceneMesh(fin, origin, Mat3::Identity(), "fin wake");
  EXPECT_EQ(mesh.role, scene::MeshRole::kWake);
  EXPECT_EQ(mesh.faces.size(), static_cast<std::size_t>(40 * 8));
  EXPECT_EQ(mesh.vertices.size(), static_cast<std::size_t>(41 * 9));
  EXPECT_EQ(mesh.scalar.values[3], fin.wakeCirculation(0, 3));
  EXPECT_GT(fin.wakeCirculation(0, 3), 0.0);
  EXPECT_EQ(fin.wakeCirculation(20, 3), 0.0);  // not reached in 10 steps
  // Row k of vertices lies k U dt behind the trailing-edge row.
  EXPECT_NEAR((mesh.vertices[9 * 5] - mesh.vertices[0]).x(), -5 * 5.0 * 0.05, 1e-12);
  EXPECT_NEAR((mesh.vertices[0] - origin - fin.wakeVertex(0, 0)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace seaway::test
