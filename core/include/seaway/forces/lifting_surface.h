#pragma once
// Quasi-steady lifting surfaces (rudders, fins, bilge keels): geometry on the hull, lift and
// drag coefficients against the effective angle, and the force and moment on the ship from the
// local inflow (PHYSICS.md section 5; the paper's section 2.5 "built-in semi-empirical
// formula" or "specified lift curve data").
//
// Conventions: the span direction s points from root to tip; the undeflected chord points aft
// (-x of B). A positive deflection delta turns the chord about -s (tip to root) by delta: the
// trailing edge of a rudder (span down) goes to starboard, which pushes the stern to port and
// turns the bow to starboard; fins on either side with positive delta both heel the ship to
// starboard (positive roll moment). The effective angle is alpha = delta + the inflow angle.

#include <string>
#include <vector>

#include "seaway/forces/appendages_spec.h"
#include "seaway/frames.h"

namespace seaway::forces {

// Helmbold's lift slope of a wing of aspect ratio A, 2 pi A / (2 + sqrt(A^2 + 4)) per rad.
double helmboldLiftSlope(double aspectRatio);

// Whicker & Fehlner (1958) lift slope of a low-aspect-ratio control surface with quarter-chord
// sweep Lambda and section efficiency kappa = a0 / 2 pi (a0 the section's 2-D lift slope):
//   dC_L/dalpha = 2 pi kappa A / (cos(Lambda) sqrt(A^2 / cos^4(Lambda) + 4) + 2 kappa),
// which is Helmbold's formula for kappa = 1 and no sweep. The default kappa 0.95 (a0 about
// 6.0 per rad) is that of NACA 00xx sections at full-scale Reynolds numbers; Whicker &
// Fehlner's own 0.9 reflects their model-scale tests.
double whickerFehlnerLiftSlope(double aspectRatio, double sweep, double sectionEfficiency = 0.95);

struct LiftDrag {
  double cl = 0.0;
  double cd = 0.0;
};

// Lift and drag coefficients against the effective angle alpha (rad, any sign, |alpha| up to
// pi / 2 meaningful).
class LiftCurve {
 public:
  // Low-aspect-ratio model (Whicker & Fehlner 1958): below the stall angle
  //   C_L = a alpha + C_Dc sin(alpha) |sin(alpha)| cos(alpha)   (cross-flow lift, Hoerner),
  //   C_D = C_D0 + (a alpha)^2 / (pi A kappa) + C_Dc |sin(alpha)|^3 (induced + cross-flow drag);
  // beyond it the flow separates and the surface acts as a flat plate of normal-force
  // coefficient C_N = (C_Dc + 0.3) sin(alpha) (Hoerner 1965, ch. 3: C_N(90 deg) about 1.2),
  //   C_L = C_N cos(alpha), C_D = C_D0 + C_N |sin(alpha)|,
  // reached by a linear blend over 4 deg past the stall angle, so the lift drops there.
  static LiftCurve lowAspectRatio(double aspectRatio, double sweep, double stallAngle,
                                  double crossFlowDrag, double zeroLiftDrag,
                                  double sectionEfficiency);
  // A user table (linear interpolation, ends held; a table starting at 0 is mirrored).
  // Throws InputError for a table that is not ascending or has unequal columns.
  static LiftCurve fromTable(const LiftTable& table);

  LiftDrag at(double alpha) const;
  double liftSlope() const { return m_slope; }  // attached-flow slope at 0 (low-AR model)
  double stallAngle() const { return m_stall; }

 private:
  LiftDrag lowAspectRatioAt(double alpha) const;
  LiftModelKind m_kind = LiftModelKind::kLowAspectRatio;
  double m_slope = 0.0, m_aspect = 1.0, m_stall = 0.4, m_cdc = 0.9, m_cd0 = 0.01, m_kappa = 0.95;
  std::vector<double> m_alpha, m_cl, m_cd;
};

// One lifting surface placed on the hull (a mirrored pair becomes two of these).
struct SurfaceGeometry {
  Vec3 root = Vec3::Zero();     // quarter-chord point of the root chord, B
  Vec3 span = -Vec3::UnitY();   // unit span direction, root to tip, B
  Vec3 chord = -Vec3::UnitX();  // unit undeflected chord direction (leading to trailing edge)
  Vec3 centre = Vec3::Zero();   // quarter-chord point of the mean chord at the area centroid
  double area = 0.0;            // m2
  double aspectRatio = 0.0;     // effective
};

// Geometry of the surface of a spec (side = +1: as given; -1: the mirror image in y).
SurfaceGeometry surfaceGeometry(const LiftingSurfaceSpec& spec, int side);

struct SurfaceLoad {
  Vec6 tau = Vec6::Zero();  // force and moment about the body origin, B
  double alpha = 0.0;       // effective angle, rad
  double lift = 0.0;        // N
  double drag = 0.0;        // N
  double speed = 0.0;       // inflow speed in the section plane, m/s
};

// Quasi-steady load on a surface deflected by delta, with the surface moving at vSurface_B
// (ship velocity at the centre, including rotation) through water moving at vWater_B (wave
// orbital velocity there): q = 1/2 rho |w|^2 with w = vWater - vSurface projected on the
// section plane, lift q S C_L along s x w, drag q S C_D along w, applied at the centre.
SurfaceLoad surfaceLoad(const SurfaceGeometry& g, const LiftCurve& curve, double delta,
                        const Vec3& vSurface_B, const Vec3& vWater_B, double rho);

}  // namespace seaway::forces
