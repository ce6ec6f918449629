#pragma once
// Linear (frequency-domain) hull-girder loads from the panel method's pressures: the force and
// moment that the part of the ship fore of a cut exerts on the part aft of it, at stations
// x = x_s of the body frame, per metre of wave amplitude (e^{+i omega t}, bem.h).
//
// The part aft of the cut moves with the body. In axes attached to it (aligned, at rest, with
// the panel method's: earth-aligned at the calm-water equilibrium, origin at the body origin)
// its equation of motion, linearised about equilibrium, gives the load L = (Q, M_P) carried
// across the cut at the point P = (x_s, 0, z_na) on the neutral axis:
//
//   Q   = m_a a0 + alpha x S1                                 (inertia of the mass aft)
//         - m_a dg - F_p,
//   M_P = (S1 - m_a P) x a0 + J alpha - P x (alpha x S1)
//         - (S1 - m_a P) x dg - M_p,P - f_a M_v,
//
// with the motion xi = (xi_t, theta) of the body origin, a0 = -omega^2 xi_t, alpha = -omega^2
// theta; m_a, S1 = sum m r and J = sum m (|r|^2 I - r r^T) the mass, first moment and inertia
// about the origin of the mass aft of the cut; dg = g (theta_y, -theta_x, 0) the change of
// gravity seen from the moving axes; F_p and M_p,P the force and moment (about P) of the
// pressure on the wetted panels aft of the cut (each panel cut by the plane, the Froude-Krylov,
// diffraction and radiation pressures constant over it as the panel method takes them, the
// change of the hydrostatic pressure -rho g (xi_3 + theta_x y - theta_y x) at the panel's
// moving points linear over it and integrated exactly); M_v the viscous roll moment
// -i omega B44v xi_4, distributed along the ship as the wetted area (f_a the area fraction
// aft of the cut: the roll damping's place along the hull is not modelled). The static loads
// (still water, geometry/girder_loads.h) are not in L.
//
// Past the bow the part aft is the whole ship and L is the residual of its equation of motion:
// zero, to the panel method's integration, when the mass distribution's mass matrix and the
// hull's hydrostatic restoring are the ones the motions were solved with (the closure check).
// Components in body axes (the moving axes rotated back by the equilibrium heel and trim):
// L = (N, Q_y, Q_z, T, M_y, M_z): axial force, horizontal and vertical shear, torsion,
// vertical and horizontal bending; Q_z and M_y with the signs of girder_loads.h (shear positive
// when the part aft is the heavier, hogging positive).

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "seaway/frames.h"
#include "seaway/geometry/girder_loads.h"
#include "seaway/geometry/mesh.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/harmonic_excitation.h"
#include "seaway/hydro/wamit.h"

namespace seaway::hydro {

// Zeroth, first and second moments of a mass or an area about the origin: sum w, sum w r and
// sum w r r^T.
struct Moments {
  double total = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  Moments& operator+=(const Moments& o);
  // The same in axes rotated by R (r' = R r).
  Moments rotated(const Mat3& R) const;
  // Inertia tensor about the origin, sum w (|r|^2 I - r r^T).
  Mat3 inertia() const;
};

// The moments of the part of a mass item aft of x (body frame; x = infinity: all of it): its
// density along the span as geometry::MassItem, at (y, z) across; its rollRadius spreads each
// section over a cross-section of that radius of gyration about the item's own axis (sum over
// the section of y'^2 and z'^2 each rollRadius^2 / 2), which gives the item that much roll
// inertia and half of it in pitch and yaw.
Moments massAft(const geometry::MassItem& item, double x);

// The wetted panels of a mesh cut at the stations. The mesh is in the panel method's axes
// (z = 0 the free surface); bodyAxes rotates body axes into them and origin is the body origin
// in them (the reference point of the panel method). The cuts are the planes x = x_s of the
// body frame.
class SectionCuts {
 public:
  // A piece of a wetted face aft of a cut: its face, its area vector n dA, and the moments of
  // its area about the origin (coordinates relative to the origin).
  struct Piece {
    int face = 0;
    Vec3 areaVector = Vec3::Zero();
    Moments area;
  };
  SectionCuts(const geometry::Mesh& wetted, const Mat3& bodyAxes, const Vec3& origin,
              const std::vector<double>& stations, double neutralAxisZ);
  // The stations, then one past the bow (the whole hull).
  int cuts() const { return static_cast<int>(m_pieces.size()); }
  const std::vector<Piece>& pieces(int cut) const { return m_pieces[std::size_t(cut)]; }
  // The cut's point on the neutral axis, relative to the origin in the panel method's axes.
  const Vec3& point(int cut) const { return m_points[std::size_t(cut)]; }
  double areaFraction(int cut) const { return m_areaFraction[std::size_t(cut)]; }
  const Mat3& bodyAxes() const { return m_bodyAxes; }
  int faces() const { return m_faces; }

 private:
  std::vector<std::vector<Piece>> m_pieces;
  std::vector<Vec3> m_points;
  std::vector<double> m_areaFraction;
  Mat3 m_bodyAxes = Mat3::Identity();
  int m_faces = 0;
};

// One frequency and heading: the motion, and the Froude-Krylov, diffraction and radiation
// pressure on each wetted face (Pa per m of wave amplitude), with the viscous roll damping.
struct LinearLoadInput {
  double omega = 0.0;
  Vec6c motion = Vec6c::Zero();
  Eigen::VectorXcd facePressure;    // per face of the cut mesh
  double viscousRollDamping = 0.0;  // B44v, N m s / rad
  double rho = 0.0;
  double g = 0.0;
};

// L per cut (SectionCuts::cuts(), the last one past the bow), body axes: (N, Q_y, Q_z, T, M_y,
// M_z) in N and N m per m of wave amplitude. massAftOfCut: the moments of the mass aft of each
// cut (massAft summed over the items, rotated into the panel method's axes).
std::vector<Vec6c> linearSectionLoads(const SectionCuts& cuts,
                                      const std::vector<Moments>& massAftOfCut,
                                      const LinearLoadInput& in);

// The panel method's centroid of each face (makePanel), where it takes the incident wave.
std::vector<Vec3> panelCentroids(const geometry::Mesh& mesh);

// The coefficients of the pressure on the part of the wetted hull aft of each cut, as the
// panel method's for the whole hull (about the origin, in the panel method's axes): added mass
// and damping, the scattering and the excitation (Froude-Krylov at the panel centroids plus
// scattering) per heading, on the result's frequencies and headings. From a result with the
// panel potentials (BemOptions::keepPanelPotentials) on the cut mesh; the last cut's is the
// whole hull's (the panel method's to its integration of the cut pieces).
std::vector<CoefficientDatabase> partDatabases(const SectionCuts& cuts,
                                               const geometry::Mesh& wetted,
                                               const BemResult& result, double rho, double g,
                                               double depth);

}  // namespace seaway::hydro
