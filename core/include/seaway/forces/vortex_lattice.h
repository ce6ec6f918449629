#pragma once
// Steady and unsteady vortex-lattice method for fins, rudders and flapping foils (Katz &
// Plotkin, Low-Speed Aerodynamics, 2nd ed., 2001: ch. 12.3 for the steady ring-vortex
// lattice, sec. 13.12 for the unsteady one with a shed wake). Theory and sign conventions:
// doc/theory/vortex-lattice.md.
//
// Foil frame F: x forward (from the trailing edge towards the leading edge), y along the span
// (to port for a wing, root to tip for a fin), z = x cross y (the suction side for positive
// lift in a flow from ahead). The origin is the root leading edge. Lift is positive along +z
// for a positive angle of attack, i.e. a relative flow coming from ahead and from -z.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "seaway/forces/lifting_surface.h"
#include "seaway/frames.h"
#include "seaway/scene/scene.h"

namespace seaway::forces {

// Which line the sweep angle is measured on.
enum class SweepLine { kLeadingEdge, kQuarterChord };

// How the surface spans: a wing symmetric about the root (y from -span/2 to span/2), or a fin
// from its root (y = 0) to its tip (y = span).
enum class PlanformLayout { kSymmetricWing, kRootToTip };

// Panel spacing along the span or the chord.
enum class Spacing { kUniform, kCosine };

// How the shed wake moves: with the free stream (prescribed), or with the local flow including
// the velocities the vortices induce (free wake, Biot-Savart with a vortex core).
enum class WakeModel { kPrescribed, kFree };

// A trapezoidal planform with optional camber (NACA four-digit mean line) and dihedral.
struct Planform {
  double span = 1.0;       // m, tip to tip for a wing, root to tip for a fin
  double rootChord = 1.0;  // m
  double tipChord = 1.0;   // m
  double sweep = 0.0;      // rad, positive swept back
  SweepLine sweepLine = SweepLine::kLeadingEdge;
  double dihedral = 0.0;           // rad, positive raises the tips towards +z
  double maxCamber = 0.0;          // fraction of the local chord (NACA 4-digit m)
  double maxCamberPosition = 0.4;  // fraction of the chord (NACA 4-digit p)
  PlanformLayout layout = PlanformLayout::kSymmetricWing;

  // Planform area (projected on the dihedral planes), m2.
  double area() const;
  // span^2 / area.
  double aspectRatio() const;
  // area / span, m.
  double meanChord() const;
};

// The lattice and the solver options.
struct LatticeOptions {
  int spanwise = 8;   // N panels along the span
  int chordwise = 4;  // M panels along the chord
  Spacing spanSpacing = Spacing::kCosine;
  Spacing chordSpacing = Spacing::kUniform;
  WakeModel wake = WakeModel::kPrescribed;
  int maxWakeRows = 40;      // unsteady wake rows kept (the oldest is dropped beyond it)
  double coreRadius = 0.02;  // free-wake vortex core radius as a fraction of the mean chord
  double hingeChord =
      0.25;  // deflection hinge aft of the root leading edge, fraction of root chord
  double density = kRhoSeaWater;  // kg/m3
};

// The motion of the foil at the end of a step. The rigid-body part moves frame F in the earth
// (or any inertial) frame E; the local motions move the surface within F: deflection about the
// hinge axis (parallel to y_F through x = -hingeChord * rootChord, positive raises the leading
// edge), flap rotation about the root chord line x_F (positive raises the tip), heave along z_F
// and surge (fore-and-aft sweep motion) along x_F.
struct FoilKinematics {
  Vec3 position = Vec3::Zero();         // origin of F in E, m
  Mat3 orientation = Mat3::Identity();  // R_EF
  Vec3 velocity = Vec3::Zero();         // velocity of F's origin, in E, m/s
  Vec3 angularVelocity = Vec3::Zero();  // of F, in E, rad/s
  double deflection = 0.0;              // rad
  double deflectionRate = 0.0;          // rad/s
  double flap = 0.0;                    // rad
  double flapRate = 0.0;                // rad/s
  double heave = 0.0;                   // m
  double heaveRate = 0.0;               // m/s
  double surge = 0.0;                   // m
  double surgeRate = 0.0;               // m/s
};

// Velocity induced at p by a straight vortex segment a -> b of unit strength (K&P eq. 10.115,
// Biot-Savart), with the denominator |r1 x r2|^2 + rc2 |r0|^2 smoothing a core of radius
// sqrt(rc2); zero on the segment's line ends.
Vec3 vortexSegmentVelocity(const Vec3& p, const Vec3& a, const Vec3& b, double rc2);
// Velocity induced at p by a unit ring p0 -> p1 -> p2 -> p3 -> p0 (its four segments).
Vec3 vortexRingVelocity(const Vec3& p, const Vec3& p0, const Vec3& p1, const Vec3& p2,
                        const Vec3& p3, double rc2);

// The undeflected lattice of a planform in F (K&P sec. 12.3): ring vertices a quarter panel
// behind the panel edges, collocation points at the three-quarter panel points, unit normals
// and panel areas. Panel (chordwise i, spanwise j) has index i * spanwise + j; its ring runs
// ringVertex(i, j + 1) -> (i, j) -> (i + 1, j) -> (i + 1, j + 1), so a positive circulation
// gives lift along +z.
struct LatticeGeometry {
  int spanwise = 0;          // N
  int chordwise = 0;         // M
  double boundCore2 = 0.0;   // squared core radius at collocation points, m2
  std::vector<Vec3> rings;   // (M + 1) x (N + 1) ring vertices
  std::vector<Vec3> colloc;  // M x N collocation points
  std::vector<Vec3> normal;  // M x N unit normals
  std::vector<double> area;  // M x N panel areas, m2
  const Vec3& ringVertex(int i, int j) const {
    return rings[static_cast<std::size_t>(i * (spanwise + 1) + j)];
  }
};
// Throws InputError if the planform or the lattice is not usable (see VortexLatticeSurface).
LatticeGeometry latticeGeometry(const Planform& planform, const LatticeOptions& lattice);
// Normal velocity at collocation point k per unit circulation of bound ring l (row k, column
// l), with the bound core.
Eigen::MatrixXd boundInfluenceMatrix(const LatticeGeometry& geometry);

// Loads on the surface from the fluid.
struct Loads {
  Vec3 force = Vec3::Zero();   // N, in E
  Vec3 moment = Vec3::Zero();  // N m about F's origin, in E
  // Components relative to the flow seen at F's origin (free stream minus foil velocity):
  // drag along it, lift normal to it towards the surface's +z side, side force the rest.
  double lift = 0.0;             // N
  double drag = 0.0;             // N (induced drag: no friction)
  double sideForce = 0.0;        // N
  double cl = 0.0;               // lift / (q area)
  double cdi = 0.0;              // drag / (q area)
  double dynamicPressure = 0.0;  // q = rho |V|^2 / 2, Pa
};

// One lifting surface: a lattice of ring vortices and its wake, advanced step by step.
// Allocation happens in configure() and while the wake grows to maxWakeRows; step() is
// allocation-free after that.
class VortexLatticeSurface {
 public:
  VortexLatticeSurface() = default;
  // Throws InputError if the planform or the lattice is not usable (non-positive sizes,
  // fewer than one panel, |sweep| or |dihedral| >= 80 deg, camber outside [0, 0.2]).
  VortexLatticeSurface(const Planform& planform, const LatticeOptions& lattice);
  void configure(const Planform& planform, const LatticeOptions& lattice);

  // Steady solution for the foil at rest (pose as given) in a uniform free stream (in E),
  // with a flat wake of rings reaching wakeLengthSpans spans downstream along the free stream
  // (a horseshoe lattice, K&P sec. 12.3). Replaces the unsteady state.
  Loads solveSteady(const Vec3& freeStream, const FoilKinematics& pose = {},
                    double wakeLengthSpans = 200.0);

  // Clears the wake and the circulation (the next step is an impulsive start).
  void reset();
  // Advances by dt (s) to the given kinematics in the fluid velocity at the foil (in E,
  // currents and wave orbital velocity included; taken uniform over surface and wake).
  void step(double dt, const FoilKinematics& kinematics, const Vec3& freeStreamAtFoil);
  // Loads at the end of the last step or steady solve.
  const Loads& loads() const { return m_loads; }
  double time() const { return m_time; }

  const Planform& planform() const { return m_planform; }
  const LatticeOptions& lattice() const { return m_lattice; }
  int spanwise() const { return m_n; }
  int chordwise() const { return m_m; }
  // Ring circulation of bound panel (chordwise i, spanwise j), m2/s (positive gives lift).
  double boundCirculation(int i, int j) const;
  // Wake rows now held (rings between vertex rows k and k+1, k = 0 next to the trailing edge).
  int wakeRows() const { return m_wakeRows; }
  // Wake vertex (row k in 0..wakeRows(), spanwise j in 0..N), in E.
  Vec3 wakeVertex(int k, int j) const;
  // Wake ring circulation (row k in 0..wakeRows()-1, strip j), m2/s.
  double wakeCirculation(int k, int j) const;
  // Bound ring vertex (row i in 0..M, i = M a quarter panel behind the trailing edge), in E.
  Vec3 boundVertex(int i, int j) const;
  // Velocity induced by the bound lattice and the wake at a point in E, m/s.
  Vec3 inducedVelocity(const Vec3& point) const;

 private:
  int index(int i, int j) const { return i * m_n + j; }
  Vec3& gridVertex(int row, int j) { return m_grid[static_cast<std::size_t>(row * (m_n + 1) + j)]; }
  const Vec3& gridVertex(int row, int j) const {
    return m_grid[static_cast<std::size_t>(row * (m_n + 1) + j)];
  }
  double ringGamma(int row, int j) const;
  void placeSurface(const FoilKinematics& kinematics);
  Vec3 inducedByRows(const Vec3& point, int rowBegin, int rowEnd, double rc2) const;
  void solveCirculation(const Vec3& freeStream, bool implicitWake);
  void computeLoads(const Vec3& freeStream, double dt, bool steady);
  void ensureWakeCapacity(int rows);

  Planform m_planform;
  LatticeOptions m_lattice;
  int m_n = 0;
  int m_m = 0;
  double m_core = 0.0;        // vortex core radius of the free-wake convection, m
  double m_boundCore2 = 0.0;  // squared core radius at collocation points and segments, m2
  // Undeflected lattice in F: ring vertices (M+1) x (N+1), collocation points and normals.
  std::vector<Vec3> m_ring0;
  std::vector<Vec3> m_colloc0;
  std::vector<Vec3> m_normal0;
  std::vector<double> m_area;
  // Normal-velocity influence of the bound rings on the collocation points (invariant under
  // the rigid motions the surface makes).
  Eigen::MatrixXd m_aBound;
  Eigen::MatrixXd m_aTotal;
  Eigen::PartialPivLU<Eigen::MatrixXd> m_lu;
  Eigen::PartialPivLU<Eigen::MatrixXd> m_luBound;
  Eigen::VectorXd m_rhs;
  Eigen::VectorXd m_gamma;
  Eigen::VectorXd m_gammaOld;
  // Current placement in E: collocation points, normals, their velocities, and the foil pose.
  std::vector<Vec3> m_colloc;
  std::vector<Vec3> m_normal;
  std::vector<Vec3> m_collocVelocity;
  std::vector<Vec3> m_segmentVelocity;  // body velocity at the bound vertices
  FoilKinematics m_pose;
  // Combined grid: bound ring rows 0..M, then wake rows M+1..M+wakeRows (row M is shared).
  std::vector<Vec3> m_grid;
  std::vector<double> m_wakeGamma;  // wakeRows x N
  std::vector<Vec3> m_wakeScratch;
  int m_wakeRows = 0;
  bool m_started = false;
  double m_time = 0.0;
  Loads m_loads;
};

// Steady coefficients of a planform at an angle of attack (foil at rest, free stream of 1 m/s
// from ahead at alpha in the x-z plane).
struct SteadyCoefficients {
  double cl = 0.0;
  double cdi = 0.0;
  double clAlphaPerRad = 0.0;  // from a 0.5 deg solution
};
SteadyCoefficients steadyCoefficients(const Planform& planform, const LatticeOptions& lattice,
                                      double alpha);

// A wake of `rows` x `spanwise` rings as a render-neutral mesh (role kWake): vertex(k, j) for
// k in 0..rows, j in 0..spanwise, one quad per ring with face scalar circulation(k, j) in m2/s
// ("circulation"); empty for no rows.
scene::SceneMesh wakeGridMesh(const std::string& name, int rows, int spanwise,
                              const std::function<Vec3(int, int)>& vertex,
                              const std::function<double(int, int)>& circulation);

// The wake as a render-neutral mesh (role kWake): vertices in E, one quad per wake ring, face
// scalar "circulation" in m2/s.
scene::SceneMesh wakeSceneMesh(const VortexLatticeSurface& surface, const std::string& name);

}  // namespace seaway::forces
