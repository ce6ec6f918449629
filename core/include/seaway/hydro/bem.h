#pragma once
// Frequency-domain panel method (linear potential flow, zero speed, infinite or finite depth):
// radiation in the 6 rigid-body modes and diffraction of regular waves, with constant values on
// flat panels over the mean wetted surface, collocated at the panel centroids (the free-surface
// Green functions G of green.h and green_finite_depth.h).
//
// Potential formulation (the default; as WAMIT's low-order method and HAMS): Green's identity
// for the potential on the hull S_b, n out of the body (into the water),
//   2 pi phi(x) - int_Sb phi dG/dn_xi dS = - int_Sb G dphi/dn dS,
// for the potentials phi_i on the panels directly (the double layer by Newman 1986's exact
// solid angle for the Rankine parts, the source point's gradient of the wave part). With the
// lid, the extended boundary integral equation of Lee, Newman & Zhu (1996, "An extended
// boundary integral equation method for the removal of irregular frequency effects", Int. J.
// Numer. Meth. Fluids 23; Zhu 1994): an auxiliary potential phi' on panels of the interior
// waterplane S_i at z = 0 (normal up), and for x on S_b and on S_i
//   2 pi phi(x)  - int_Sb phi dG/dn - int_Si phi' dG/dn = - int_Sb G dphi/dn,
//   4 pi phi'(x) + int_Sb phi dG/dn + int_Si phi' dG/dn =   int_Sb G dphi/dn;
// on S_i dG/dn = K G (the free-surface condition), so the lid's double layer is K times its
// single layer exactly. Hemisphere (hemisphere:1@2048, 2,116 panels, the number HAMS uses):
// A33 within 0.15 % of Hulme (1982) at K a = 0.1-3 and B33 within 0.4 % at K a <= 2 (1.1 % at
// 3), A11(0) and A33(inf) within 0.05 % and 0.12 % of 0.5 rho V, converging at second order in
// the panel size (tests/verification/bem_convergence_test.cpp).
//
// Source formulation (Hess & Smith 1964; BemFormulation::Source):
//   phi(x) = -(1/4 pi) int sigma G dS,
//   sigma_i / 2 - (1/4 pi) sum_j sigma_j int_j dG/dn_i dS = dphi/dn_i,
// with a lid of sources just below the waterplane, zero normal velocity on its interior side.
// The potential taken from the single layer at the centroids converges at first order only:
// A11(0) of the hemisphere 3.8, 2.8, 2.0 % high at 484, 1,024, 2,116 panels.
//
// dphi/dn = n_k (generalised normal of mode k, rotations about the reference point) for
// radiation, -dphi0/dn for diffraction. The dense complex system is factored once per
// frequency by LAPACK (zgetrf) and solved for all right-hand sides (zgetrs). A mesh symmetric
// about y = 0 is solved on its y > 0 half, as a symmetric and an antisymmetric problem (half
// the unknowns each).
//
// Time dependence e^{+i omega t} (WAMIT). Incident wave of unit amplitude travelling at beta
// from the x axis (frames.h): eta = e^{i(omega t - k(x cos beta + y sin beta))},
// phi0 = (i g / omega) Z(z) e^{-ik(x cos beta + y sin beta)}, Z = e^{kz} in deep water and
// cosh k(z+h) / cosh kh in depth h (k tanh kh = omega^2/g).
// Radiation force in mode k from motion x_j e^{i omega t}: F_k = (omega^2 A_kj - i omega B_kj)
// x_j with A_kj = -rho Re int phi_j n_k dS, B_kj = rho omega Im int phi_j n_k dS (Newman 1977,
// "Marine Hydrodynamics", eqs. 6.155-6.157).
// Excitation per unit wave amplitude, directly X_k = i omega rho int (phi0 + phi7) n_k dS
// (Froude-Krylov + scattering), and by the Haskind relation
// X_k = i omega rho int (phi0 n_k - phi_k dphi0/dn) dS (Newman 1977, eq. 6.172).
#include <complex>
#include <functional>
#include <optional>
#include <vector>

#include "seaway/frames.h"
#include "seaway/geometry/mesh.h"
#include "seaway/hydro/green.h"
#include "seaway/hydro/harmonic_excitation.h"
#include "seaway/waves/dispersion.h"

namespace seaway::hydro {

// How the boundary integral equation is written (see above).
enum class BemFormulation {
  Potential,  // Green's identity for the potential on the panels (the default)
  Source,     // a source distribution, the potential from its single layer
};

struct BemOptions {
  double rho = kRhoSeaWater;  // kg/m3
  double g = kGravity;        // m/s2
  // Water depth (m): infinite, or finite with the body above the bottom z = -depth (faces lying
  // on the bottom, as under a structure standing on the seabed, are dry and left out). In finite
  // depth the omega -> 0 limit is not computed (a floating body's heave added mass grows
  // without bound there, logarithmically, as the flow spreads through a layer).
  double depth = waves::kInfiniteDepth;
  // Point about which the rotational modes and moments are taken (body frame).
  Vec3 referencePoint = Vec3::Zero();
  // Solve on the y > 0 half when the mesh is symmetric about y = 0 (mirror panel centroids
  // within 1e-6 of the body's size); with requireSymmetry a mesh that is not throws InputError.
  bool useSymmetry = true;
  bool requireSymmetry = false;
  // Irregular-frequency removal by a lid: extra panels covering the interior waterplane
  // (conforming to the waterline, stopping 0.75 of a panel short of it). Potential
  // formulation: in z = 0, the extended equation above. Source formulation: lowered by
  // lidDepth times their size (less where the body is thinner than that under the
  // waterplane), with zero normal velocity on their interior side (Kleinman 1982, Ohmatsu
  // 1975; as the lid of Babarit et al. 2022). On by default.
  bool lid = true;
  double lidDepth = 0.25;
  // Keep the potentials of every wetted panel in BemFrequency (for pressures on the hull).
  bool keepPanelPotentials = false;
  // solveBem: the added mass in the limits omega -> 0 (deep water) and omega -> infinity
  // (two more assemblies and solves); the time domain's radiation memory needs A(inf).
  bool limits = true;
  BemFormulation formulation = BemFormulation::Potential;
};

// Wall-clock seconds of one frequency's solve: the influence matrices, their LU factorisation
// (zgetrf, all systems) and the rest (right-hand sides, zgetrs, the pressure integrals).
struct BemTimings {
  double assembly = 0.0;
  double factorisation = 0.0;
  double solution = 0.0;
};

// Coefficients at one wave frequency.
struct BemFrequency {
  double omega = 0.0;           // rad/s
  double waveNumber = 0.0;      // k: omega^2 / g in deep water, k tanh kh = omega^2 / g in depth h
  bool deepWaterGreen = false;  // finite depth solved with the deep-water Green function
  Mat6 addedMass = Mat6::Zero();
  Mat6 damping = Mat6::Zero();
  // Per heading: excitation by pressure integration, its Froude-Krylov and scattering parts,
  // and by the Haskind relation (N or N m per m of wave amplitude).
  std::vector<Vec6c> excitation;
  std::vector<Vec6c> froudeKrylov;
  std::vector<Vec6c> scattering;
  std::vector<Vec6c> haskind;
  // With BemOptions::keepPanelPotentials, per face of the wetted mesh given to the solver (rows
  // of faces without area stay zero): the radiation potential of each mode per unit velocity
  // (m^2/s per m/s or per rad/s) and the diffraction (scattering) potential per heading per
  // unit wave amplitude (m^2/s per m); otherwise empty. The pressure is -i omega rho phi.
  Eigen::MatrixXcd radiationPotential;
  Eigen::MatrixXcd diffractionPotential;
  BemTimings timings;
};

struct BemResult {
  std::vector<double> headings;  // rad
  std::vector<BemFrequency> frequencies;
  // omega -> 0 (rigid free surface, dphi/dz = 0); infinite depth only.
  std::optional<Mat6> addedMassZero;
  std::optional<Mat6> addedMassInfinite;  // omega -> infinity (phi = 0 on z = 0)
  int panels = 0;                         // wetted panels of the whole body
  int unknowns = 0;                       // per solve (half the panels with symmetry)
  bool symmetric = false;
};

// The part of a hull mesh below z = 0: faces wholly below kept as they are, faces across it cut
// as polygons (a triangle, a quad, or a pentagon split into two quads through the middle of
// its cut edge, so that mirror-image faces stay mirror images), vertices within a tenth of a
// waterline edge of z = 0 moved onto it first (no slivers); faces lying in z = 0 (a waterplane
// lid) are dropped.
geometry::Mesh wettedSurface(const geometry::Mesh& hull);

// Solver on a fixed wetted mesh; each solve() assembles and factors at one frequency.
class BemSolver {
 public:
  // Throws InputError if the mesh is empty, reaches above z = 0 or below the bottom.
  BemSolver(const geometry::Mesh& wetted, const BemOptions& options);
  // Coefficients at omega (> 0) for the headings (rad).
  BemFrequency solve(double omega, const std::vector<double>& headings) const;
  // Added mass in the limits omega -> 0 (infinite = false; deep water only, Error otherwise)
  // and omega -> infinity.
  Mat6 addedMassLimit(bool infinite) const;
  // Added mass in the limit omega -> infinity (phi = 0 on z = 0) of generalised modes of the
  // hull: mode k's displacement per unit amplitude at a point, u_k(x) (its normal component on
  // the hull the boundary condition), A_kl = -rho int phi_l (n . u_k) dS over the hull. With a
  // symmetric solve all the modes must have one parity under y -> -y: even (u_x and u_z even in
  // y, u_y odd: a vertical bending mode, heave, pitch) or not (a horizontal one, sway, yaw).
  // For the rigid modes (u = e_j, u = e_j x (x - ref)) this is addedMassLimit(true).
  Eigen::MatrixXd generalisedAddedMassInfinite(
      const std::function<Vec3(int mode, const Vec3& x)>& displacement, int modes, bool even) const;
  bool finiteDepth() const;
  // In finite depth, whether omega is solved with the deep-water Green function instead: where
  // the two agree to well below the solver's accuracy, k h >= 8 (the wave part differs by
  // terms in e^{-2 k h}) and V / (h - T)^3 <= 0.005 for the body's volume V and draft T (the
  // bottom's image of the near field; measured on a hemisphere of radius a: A, B and X within
  // 2.2e-4 of the finite-depth solve for h = 10 a, k h 8-20, and 3.6e-3 for h = 5 a, which
  // stays finite depth). The incident wave stays the finite-depth one.
  bool deepWaterGreenAt(double omega) const;
  int unknowns() const { return static_cast<int>(m_panels.size()); }
  // Hull panels of the whole body (the lid not counted).
  int panels() const { return m_hullPanels * (m_symmetric ? 2 : 1); }
  bool symmetric() const { return m_symmetric; }
  // The lid's panels (on the y > 0 half when the solve is symmetric); empty without a lid.
  std::vector<Panel> lid() const { return {m_panels.begin() + m_hullPanels, m_panels.end()}; }

 private:
  // Influence matrices of one frequency (K = omega^2/g; 0 and infinity are the limits) among
  // the first `count` solved panels (all of them, or the hull without the lid).
  struct Influence;
  Influence assemble(double waveNumber, int count, bool deepWater = false) const;
  // sum over the hull panels (both halves with symmetry) of phi_j n_k dS, phi (rows: solved
  // panels) per unit velocity of each mode: A = -rho Re, B = rho omega Im.
  Eigen::Matrix<std::complex<double>, 6, 6> radiationIntegral(const Eigen::MatrixXcd& phi) const;
  // The potentials on the solved panels for the normal velocities on the hull (rows of the lid
  // zero): a and s from assemble (a is factored in place).
  Eigen::MatrixXcd solvePotentials(Eigen::MatrixXcd& a, const Eigen::MatrixXcd& s,
                                   Eigen::MatrixXcd normalVelocity, double& factorSeconds) const;
  BemOptions m_options;
  bool m_symmetric = false;
  std::vector<Panel> m_panels;      // the solved panels (the y > 0 half with symmetry)
  int m_hullPanels = 0;             // m_panels[0, m_hullPanels) are the hull, the rest the lid
  std::vector<Panel> m_mirrors;     // their images in y = 0 (empty without symmetry)
  std::vector<int> m_faceOf;        // wetted face of each solved hull panel
  std::vector<int> m_mirrorFaceOf;  // and of its mirror (with symmetry)
  int m_faceCount = 0;
  double m_volume = 0.0;  // displaced volume of the wetted mesh (m3)
  double m_draft = 0.0;   // depth of its lowest point (m)
};

// The incident wave's pressure per metre of amplitude at x (Pa/m), -i omega rho phi0 =
// rho g Z(z) e^{-ik(x cos beta + y sin beta)} (above), as the solver takes it at the panel
// centroids for the Froude-Krylov force; k the wave number of omega in the depth.
Complex incidentPressure(const Vec3& x, double k, double omega, double rho, double g, double beta,
                         double depth);

// Radiation and diffraction at every omega (rad/s) and heading (rad), with the two limits.
BemResult solveBem(const geometry::Mesh& wetted, const std::vector<double>& omegas,
                   const std::vector<double>& headings, const BemOptions& options = {});

}  // namespace seaway::hydro
