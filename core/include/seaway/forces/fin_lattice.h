#pragma once
// Linearised unsteady vortex-ring lattice of a fin or rudder with a frozen planar wake (Katz &
// Plotkin, Low-Speed Aerodynamics, 2nd ed., 2001, sec. 13.12), cheap enough to run with the
// ship motion. Theory, assumptions and figures: doc/theory/vortex-lattice.md, "Frozen-wake fin
// model".
//
// Frame F as in vortex_lattice.h: x forward (trailing edge towards leading edge), y along the
// span (root to tip for a fin), z = x cross y, origin at the root leading edge. F is fixed to
// the hull: the lattice never moves in F. The deflection delta (about -y through the hinge,
// positive raises the leading edge) only turns the normals of the boundary condition and adds
// its rotation rate to the surface velocity (small deflections). The wake rings lie in the fin
// plane behind the trailing edge at spacing U_ref dt: R rows that carry the trailing-edge
// circulation of the last R steps, then one closing ring 200 spans long that carries the
// circulation of the row that left the last one (the far wake). With the geometry fixed, the
// bound and wake influence matrices are computed once; a step is one shift of the wake
// circulations, two small matrix-vector products and one solve with the factored bound matrix.

#include <string>
#include <vector>

#include <Eigen/Dense>

#include "seaway/forces/appendages_spec.h"
#include "seaway/forces/lifting_surface.h"
#include "seaway/forces/vortex_lattice.h"
#include "seaway/frames.h"
#include "seaway/scene/scene.h"
#include "seaway/system/run_state.h"

namespace seaway::forces {

// The motion of the fin and the flow it sees at the end of a step, in F.
struct FinKinematics {
  // Velocity of the water relative to the fin at `reference` (fluid velocity minus the
  // velocity of that point of the hull), in F, m/s. A flow from ahead is along -x.
  Vec3 inflow = Vec3::Zero();
  Vec3 reference = Vec3::Zero();        // point of F where `inflow` is given, m
  Vec3 angularVelocity = Vec3::Zero();  // of F (the hull) in the earth frame, in F, rad/s
  double deflection = 0.0;              // rad
  double deflectionRate = 0.0;          // rad/s
};

// Loads on the fin, in F.
struct FinLoads {
  Vec3 force = Vec3::Zero();   // N
  Vec3 moment = Vec3::Zero();  // N m about F's origin
  // w: the inflow at the reference point in the section plane (normal to y).
  double lift = 0.0;         // N, along y cross w/|w| (as the quasi-steady model)
  double drag = 0.0;         // N, along w: induced plus zero-lift
  double inducedDrag = 0.0;  // N
  double speed = 0.0;        // |w|, m/s
  double cl = 0.0;           // lift / (q S), q = rho |w|^2 / 2
};

class FinLattice {
 public:
  // referenceSpeed U_ref (m/s) and dt (s) space the frozen wake (U_ref dt per row, the wake
  // rows from lattice.maxWakeRows); zeroLiftDrag is C_D0 on the planform area. Uses the
  // lattice's counts, spacings, hinge and density (its wake model and core radius do not
  // apply). Throws InputError for a planform or lattice VortexLatticeSurface rejects, or a
  // non-positive speed or step. rootWall: the root plane y = 0 is a wall (the hull): every
  // ring acts with its mirror image in it, as the half of a wing of twice the span with
  // symmetric loading; otherwise the root is a free edge.
  FinLattice(const Planform& planform, const LatticeOptions& lattice, double referenceSpeed,
             double dt, double zeroLiftDrag = 0.0, bool rootWall = false);

  // Checkpoints: the circulations (bound, previous, wake), the wake's normal wash, the time
  // and the loads, as numbers; read back into a lattice of the same planform and step.
  void saveState(std::vector<double>& out) const;
  void loadState(system::RunStateReader& in);

  // Clears the circulations (the next step is an impulsive start).
  void reset();
  // Sets the steady solution for the kinematics (every wake ring carries the trailing-edge
  // circulation, the Kutta condition) and its loads, without the unsteady term.
  void solveSteady(const FinKinematics& kinematics);
  // Advances one step of dt (K&P sec. 13.12): shift the wake one row, shed the previous
  // trailing-edge circulation into row 0, solve, compute the loads. Allocation-free.
  void step(const FinKinematics& kinematics);

  const FinLoads& loads() const { return m_loads; }
  double time() const { return m_time; }
  double dt() const { return m_dt; }
  double referenceSpeed() const { return m_uRef; }
  const Planform& planform() const { return m_planform; }
  int spanwise() const { return m_n; }
  int chordwise() const { return m_m; }
  // Rows of short wake rings (the closing ring is row wakeRows()).
  int wakeRows() const { return m_rows; }
  // Ring circulation of bound panel (chordwise i, spanwise j), m2/s.
  double boundCirculation(int i, int j) const { return m_gamma[i * m_n + j]; }
  // Wake ring circulation (row k in 0..wakeRows(), the last the closing ring, strip j), m2/s.
  double wakeCirculation(int k, int j) const { return m_wakeGamma[k * m_n + j]; }
  // Wake vertex (row k in 0..wakeRows() + 1, spanwise j in 0..N), in F.
  Vec3 wakeVertex(int k, int j) const;

 private:
  Vec3 relativeVelocity(const FinKinematics& kin, const Vec3& point) const;
  void buildRhs(const FinKinematics& kin);
  void computeLoads(const FinKinematics& kin, bool steady);

  Planform m_planform;
  LatticeOptions m_lattice;
  LatticeGeometry m_geom;
  int m_n = 0, m_m = 0, m_np = 0, m_rows = 0;
  bool m_rootWall = false;
  double m_dt = 0.0, m_uRef = 0.0, m_spacing = 0.0, m_closingLength = 0.0, m_cd0 = 0.0;
  Vec3 m_hinge = Vec3::Zero();
  Vec3 m_centroid = Vec3::Zero();  // area centroid, where the zero-lift drag acts
  // Per panel: width of its leading bound segment along y, the midpoint of that segment
  // (where the Kutta-Joukowski part acts) and the panel centre (the unsteady part).
  std::vector<double> m_width;
  std::vector<Vec3> m_boundMid, m_centre;
  Eigen::PartialPivLU<Eigen::MatrixXd> m_lu;        // bound rings
  Eigen::PartialPivLU<Eigen::MatrixXd> m_luSteady;  // bound rings plus the steady wake
  Eigen::MatrixXd m_wake;       // np x (R + 1) N: normal velocity per unit wake ring
  Eigen::MatrixXd m_chordwise;  // np x np: chordwise and trailing-edge bound segments (drag)
  Eigen::VectorXd m_gamma, m_gammaOld, m_wakeGamma, m_rhs, m_wakeNormal, m_downwash;
  std::vector<Vec3> m_normalNow;  // normals turned by the deflection
  double m_time = 0.0;
  FinLoads m_loads;
};

// Where a surface of the hull puts F: R_BF (columns x_F = -chord, y_F = span, z_F) and F's
// origin, the root leading edge, in B.
struct FinMount {
  Mat3 rotation = Mat3::Identity();
  Vec3 origin = Vec3::Zero();
};
FinMount finMount(const SurfaceGeometry& geometry, double rootChord);
// The root-to-tip planform of a surface (span, chords, quarter-chord sweep).
Planform finPlanform(const LiftingSurfaceSpec& spec);

// The frozen wake as a render-neutral mesh (role kWake): vertices in E for F placed at
// origin_E with orientation R_EF, one quad per short wake row and strip (the closing ring is
// left out), face scalar "circulation" in m2/s.
scene::SceneMesh wakeSceneMesh(const FinLattice& fin, const Vec3& origin_E, const Mat3& R_EF,
                               const std::string& name);

}  // namespace seaway::forces
