#pragma once
// Hydrostatics of a panel mesh at any draft, heel and trim: volume, centre of buoyancy,
// waterplane properties, metacentric heights, form coefficients, the linear restoring matrix,
// pressure integration, free-trim GZ curves and the free-floating equilibrium.
//
// Floating position (the definition every function here uses). The mesh is given in the body
// frame B (x forward, y to port, z up; see seaway/frames.h). The baseline is the plane
// z = zBaseline through the lowest vertex of the mesh. For a position (draft T, heel phi,
// trim theta) the hull is rotated by R = Ry(theta) Rx(phi) (z-y-x Euler angles with zero yaw:
// positive heel lowers the starboard side, positive trim lowers the bow), and the free
// surface is the plane through the body point (0, 0, zBaseline + T) normal to the earth
// vertical, which in body components is n = R^T e_z = (-sin theta, sin phi cos theta,
// cos phi cos theta). So T is the draft measured from the baseline along the body z axis at
// the body origin, and a hull meshed with its design waterline at z = 0 floats at its design
// waterline for T = -zBaseline, phi = theta = 0.
//
// The wetted surface is the part of the mesh below that plane (triangles clipped exactly; quads
// split along v0-v2). The body is closed by the waterplane implicitly (divergence theorem in
// earth-aligned axes, where the lid contributes nothing to the volume integrals and the
// waterplane integrals are minus the wetted integrals of n_z), so hulls open at the deck or
// transom are handled as long as the openings stay above the waterline. All integrals are exact
// for the panel geometry (polynomials integrated over triangles).

#include <limits>
#include <optional>
#include <vector>

#include "seaway/frames.h"
#include "seaway/geometry/mesh.h"

namespace seaway::geometry {

// Where the hull floats relative to the free surface (see the definition above).
struct FloatingPosition {
  double draft = 0.0;  // m, from the baseline along body z at the body origin
  double heel = 0.0;   // rad, roll phi; positive: starboard down
  double trim = 0.0;   // rad, pitch theta; positive: bow down
};

struct HydrostaticsOptions {
  double rho = kRhoSeaWater;  // kg/m3
  double g = kGravity;        // m/s2
  // Height of the centre of gravity above the baseline (m). The centre of gravity is then
  // taken on the earth vertical through the centre of buoyancy (the ship floats freely).
  std::optional<double> kg;
  // Centre of gravity in the body frame (m); overrides kg.
  std::optional<Vec3> cog;
  // Length used in the form coefficients instead of the wetted length (m).
  std::optional<double> lpp;
  // Body x of the midship section used for Cm (m).
  double midshipX = 0.0;
};

// Hydrostatic properties at one floating position. Points are in the body frame (m from the
// body origin). Waterplane inertias are about axes through the centre of flotation parallel
// to the earth x (it: transverse, about the longitudinal axis) and earth y (il) axes; for zero
// heel and trim these are the body axes. Values that need a centre of gravity are NaN when
// neither kg nor cog was given.
struct Hydrostatics {
  FloatingPosition position;
  double zBaseline = 0.0;     // body z of the lowest vertex
  double volume = 0.0;        // m3
  double displacement = 0.0;  // kg, rho * volume
  Vec3 centreOfBuoyancy = Vec3::Zero();
  double lcb = 0.0, tcb = 0.0, vcb = 0.0;  // body x, y, z of the centre of buoyancy
  double kb = 0.0;                         // vcb - zBaseline
  double waterplaneArea = 0.0;             // m2
  Vec3 centreOfFlotation = Vec3::Zero();   // centroid of the waterplane (on the free surface)
  double lcf = 0.0, tcf = 0.0;             // body x, y of the centre of flotation
  double it = 0.0, il = 0.0, ixy = 0.0;    // m4, about the centre of flotation
  double bmt = 0.0, bml = 0.0;             // it / volume, il / volume
  double kmt = 0.0, kml = 0.0;             // kb + bmt, kb + bml
  Vec3 centreOfGravity = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  // Metacentric heights: vertical distance (earth) from G up to B, plus BM.
  double gmt = std::numeric_limits<double>::quiet_NaN();
  double gml = std::numeric_limits<double>::quiet_NaN();
  double wettedArea = 0.0;   // m2, of the mesh below the free surface
  double midshipArea = 0.0;  // m2, immersed area of the section at x = midshipX
  // Extents of the wetted surface in earth-aligned axes: length, beam, and depth below the
  // free surface (draft of the lowest wetted point); the form coefficients use them (length:
  // lpp when given).
  double wettedLength = 0.0, wettedBeam = 0.0, wettedDepth = 0.0;
  double cb = 0.0, cm = 0.0, cw = 0.0, cp = 0.0;
  // |horizontal part of the integral of n dS over the wetted surface| (m2): zero when the
  // wetted body is closed by the waterplane; large when an opening of the mesh is immersed.
  double closureError = 0.0;
  // Linear restoring matrix about the body origin, in earth-aligned axes (the body axes for
  // zero heel and trim), with m = rho * volume, as in WAMIT (User Manual v7, section 3.1):
  // C33 = rho g Awp, C34 = C43 = rho g int y dA, C35 = C53 = -rho g int x dA,
  // C44 = rho g (V zB + int y^2 dA) - m g zG, C55 = rho g (V zB + int x^2 dA) - m g zG,
  // C45 = C54 = -rho g int xy dA, C46 = -rho g V xB + m g xG, C56 = -rho g V yB + m g yG.
  // Heel and trim are right-handed rotations about x and y (starboard down, bow down), as
  // WAMIT's, so the signs carry over (derivation in hydrostatics.cpp). Without a centre of
  // gravity only the buoyancy part is included.
  Mat6 restoring = Mat6::Zero();
};

// Body z of the lowest vertex (the baseline). Throws InputError for an empty mesh.
double baselineZ(const Mesh& mesh);

// The draft at which the free surface is the body plane z = 0 (the design waterline of a mesh
// built with it at z = 0): -baselineZ(mesh).
double designDraft(const Mesh& mesh);

// Hydrostatics at a floating position. Throws InputError for an empty mesh, non-positive rho or
// g, or a position where the hull is not immersed.
Hydrostatics hydrostatics(const Mesh& mesh, const FloatingPosition& position,
                          const HydrostaticsOptions& options = {});

// Immersed area of the hull section at body x = x (m2), at a floating position. Faces exactly in
// the section plane are ignored; a vertex on the plane counts as lying on its forward side.
double sectionArea(const Mesh& mesh, const FloatingPosition& position, double x);

// Hydrostatic force and moment on the wetted surface, F = -int p n dS, M = -int p (r - ref) x n
// dS with p = rho g (depth below the free surface) (PHYSICS.md section 3), in body components;
// ref is a body point. Returns (Fx, Fy, Fz, Mx, My, Mz).
Vec6 hydrostaticForce(const Mesh& mesh, const FloatingPosition& position, const Vec3& ref,
                      double rho = kRhoSeaWater, double g = kGravity);

struct FloatOptions {
  double rho = kRhoSeaWater;
  double g = kGravity;
  int maxIterations = 60;
  // Convergence: |rho V - m| / m and the lever |M| / (m g) divided by the hull's size.
  double tolerance = 1e-10;
};

// The draft (from the baseline at the body origin) at which the hull, at this heel and trim,
// displaces `mass` (kg). Throws InputError for a non-positive mass or one the hull cannot
// float.
double draftForDisplacement(const Mesh& mesh, double mass, double heel = 0.0, double trim = 0.0,
                            const FloatOptions& options = {});

// One point of a GZ curve.
struct GzPoint {
  double heel = 0.0;  // rad
  double gz = 0.0;    // m; positive when the moment rights a positive heel; NaN if not converged
  double draft = 0.0;
  double trim = 0.0;  // the free trim found
  bool converged = false;
};

// GZ curve at constant displacement and free trim: for each heel, the draft and trim that give
// rho V = mass and no trimming moment, then GZ = y_G - y_B in earth-aligned axes (the righting
// lever about the earth longitudinal axis: the pressure's heeling moment on the wetted faces
// over the weight, which on a mesh with an opening under water is not the volume centre's).
// cog is in the body frame. Throws InputError for a
// non-positive mass or one the hull cannot float.
std::vector<GzPoint> gzCurve(const Mesh& mesh, double mass, const Vec3& cog,
                             const std::vector<double>& heels, const FloatOptions& options = {});

// Net vertical force (buoyancy minus weight, N) and net moments about the earth x and y axes
// through the body origin (N m: the hydrostatic pressure's on the wetted faces, rho g int d
// (q x n) dS, and the weight's) on a free-floating hull of given mass and centre of gravity,
// with their derivatives with respect to (draft, heel, trim) from the restoring matrix (the
// Jacobian of the equilibrium iterations).
struct FloatingResidual {
  Vec3 residual = Vec3::Zero();
  Mat3 jacobian = Mat3::Zero();
};
FloatingResidual floatingResidual(const Mesh& mesh, double mass, const Vec3& cog,
                                  const FloatingPosition& position,
                                  const FloatOptions& options = {});

// Free-floating equilibrium of a hull of given mass (kg) and centre of gravity (body frame).
struct Equilibrium {
  FloatingPosition position;
  bool converged = false;
  bool stable = false;           // the heave-roll-pitch restoring matrix is positive definite
  int iterations = 0;            // Newton iterations (the fallback's included)
  Vec3 residual = Vec3::Zero();  // net vertical force (N) and moments about earth x, y (N m)
};

// Solves draft, heel and trim so that buoyancy balances the weight and the pressure's moment
// the weight's (on a closed hull: B on the vertical through G; on an open one the balance the
// time domain's pressure force finds, so that a run starts at rest): Newton iterations on the
// 3x3 system with the analytic Jacobian from the hydrostatic stiffness, started from the
// upright position at the draft of the right volume. When Newton fails or lands on an unstable
// equilibrium (negative GM), a scan of the free-trim heeling moment over heel brackets the
// stable equilibrium nearest to upright (angle of loll, or the list from an off-centre G),
// which is then refined. Throws InputError for a non-positive mass or one the hull cannot
// float.
Equilibrium equilibrium(const Mesh& mesh, double mass, const Vec3& cog,
                        const FloatOptions& options = {});

// Shape of one transverse section of a wetted surface (a mesh below z = 0, upright): its cut
// by the plane x = const.
struct SectionShape {
  double x = 0.0;      // body x of the section (m)
  double area = 0.0;   // immersed area (m2), the cut closed by the waterline z = 0
  double beam = 0.0;   // breadth at the waterline (m): the cut's extent in y near z = 0
  double draft = 0.0;  // depth of the cut's lowest point below z = 0 (m)
};
// The section at x; zero area, beam and draft where x misses the wetted surface.
SectionShape sectionShape(const Mesh& wetted, double x);

}  // namespace seaway::geometry
