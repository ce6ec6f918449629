#pragma once
// The hull girder as a free-free Timoshenko beam (the case's `loads: elastic:` section,
// doc/loads.md): its natural modes in the vertical and horizontal planes, dry (the structure's
// mass) and wet (with the water's added mass and the waterplane's restoring, build/hull_modes.h).
//
// Finite elements along x: two nodes each, deflection w and section rotation theta at a node,
// linear interpolation of both, the shear strain gamma = w' - theta taken at the element's
// middle (one-point integration: no shear locking, second-order convergence), consistent mass
// for the translation (m) and the rotary inertia (m r^2). The bending stiffness EI and shear
// stiffness kGA of an element are the table's at its middle (linear between rows). The first
// two modes are the rigid ones, set exactly (w = 1; w = x - x_ref, theta = 1); the elastic ones
// come from the generalised eigenproblem K phi = omega^2 M phi (Eigen's
// GeneralizedSelfAdjointEigenSolver).
//
// Signs, as the hull-girder loads' (hydro/section_loads.h): vertical deflection w up (z),
// horizontal v to port (y); a mode's bending moment and shear are those that the part fore of a
// section exerts on the part aft, M = EI kappa and Q = kGA gamma with kappa = -theta' in the
// vertical plane (hogging positive, M_y) and kappa = +theta' in the horizontal (M_z). Then the
// work of loads (M, Q) along the ship in a mode is int (M kappa + Q gamma) dx: the generalised
// force of a load distribution in equilibrium (the rigid ship's loads) on the mode.

#include <vector>

#include <Eigen/Dense>

#include "seaway/geometry/girder_loads.h"

namespace seaway::geometry {

enum class BeamPlane { kVertical, kHorizontal };

// A row of the stiffness table: at x, the bending stiffness (N m2) and shear stiffness kGA (N)
// for bending in the vertical plane (about the horizontal neutral axis) and in the horizontal.
struct BeamStiffness {
  double x = 0.0;
  double eiVertical = 0.0, gaVertical = 0.0;
  double eiHorizontal = 0.0, gaHorizontal = 0.0;
};

// The beam of one plane, per element (nodes.size() - 1 of them).
struct BeamModel {
  BeamPlane plane = BeamPlane::kVertical;
  std::vector<double> nodes;   // x, m, increasing
  std::vector<double> mass;    // kg, of each element
  std::vector<double> rotary;  // kg m2, rotary inertia of each element about the neutral axis
  std::vector<double> ei, ga;  // N m2, N
  double referenceX = 0.0;     // of the rigid rotation
  int elements() const { return static_cast<int>(mass.size()); }
};

// The beam of a mass distribution and a stiffness table between xAft and xFore, `elements`
// equal elements; each element's mass the items' mass within it (point masses included), its
// rotary inertia that mass times rotaryRadius^2. referenceX is the mass centre. Error for a
// stiffness that is not positive, a table out of order or an empty beam.
BeamModel hullBeam(const std::vector<MassItem>& items, const std::vector<BeamStiffness>& table,
                   BeamPlane plane, double xAft, double xFore, int elements, double rotaryRadius);

// Mass and stiffness matrices, 2 (elements + 1) square: dof 2i the deflection of node i, 2i + 1
// its rotation.
void beamMatrices(const BeamModel& beam, Eigen::MatrixXd& K, Eigen::MatrixXd& M);

// Modes of the beam (the first two the rigid ones, then the elastic ones by frequency).
struct BeamModes {
  std::vector<double> x;      // the nodes
  Eigen::VectorXd omega;      // rad/s (0 for the rigid ones)
  Eigen::MatrixXd shape;      // 2 nodes x modes (w, theta per node), max |w| = 1, w > 0 aft
  Eigen::VectorXd mass;       // generalised mass of each mode, phi^T M phi (kg)
  Eigen::VectorXd stiffness;  // generalised stiffness, phi^T K phi (N/m)
  int modes() const { return static_cast<int>(omega.size()); }
  // Per element: the mode's bending strain kappa and shear strain gamma (see the signs above).
  Eigen::MatrixXd kappa, gamma;  // elements x modes
};

// The rigid modes and the first `elastic` elastic modes (Error if the beam has fewer).
BeamModes freeFreeModes(const BeamModel& beam, int elastic);

// Modes of the beam with extra mass and stiffness in the basis of `basis` (its modes, rigid ones
// included): (Phi^T K Phi + C) c = omega^2 (Phi^T M Phi + A) c, the modes Phi c. The two modes
// with the least share of the beam's strain energy in their stiffness are taken as the rigid
// ones (first, their omega the frequency of the extra stiffness), the others follow by
// frequency. mass and stiffness include A and C.
BeamModes ritzModes(const BeamModel& beam, const BeamModes& basis, const Eigen::MatrixXd& A,
                    const Eigen::MatrixXd& C);

// The interpolation of a mode along the beam at x (clamped to the beam): deflection, rotation;
// kappa and gamma linear between element middles.
struct BeamModeAt {
  double w = 0.0, theta = 0.0, kappa = 0.0, gamma = 0.0;
};
BeamModeAt modeAt(const BeamModes& modes, int mode, double x);

}  // namespace seaway::geometry
