#pragma once
// Hydrostatic and Froude-Krylov forces at the paper's two practical levels:
//  - body-nonlinear ("LAMP-2"): the incident-wave and hydrostatic pressure integrated each
//    stage over the instantaneous hull below the incident wave surface;
//  - body-linear ("LAMP-1"): a linear restoring matrix about the equilibrium plus the linear
//    Froude-Krylov excitation of the mean wetted surface.
// Forces act on the ship in B, about the body origin. PHYSICS.md section 3.

#include <array>
#include <complex>
#include <vector>

#include "seaway/geometry/mesh.h"
#include "seaway/hydro/harmonic_excitation.h"
#include "seaway/system/force_model.h"

namespace seaway::hydro {

// Pressure p = -rho g z + p_incident integrated over the wetted part of the hull, with the
// hull clipped against the incident wave surface each stage (PHYSICS.md 3: F = -int p n dS,
// M = -int p (r x n) dS). Pressure and the wetted indicator z - eta are evaluated at the hull
// vertices and interpolated linearly over each clipped triangle, which integrates exactly.
class NonlinearPressureForce : public system::ForceModel {
 public:
  NonlinearPressureForce(const geometry::Mesh& hullBody, double rho, double g);
  std::string name() const override { return "pressure (body-nonlinear Froude-Krylov)"; }
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return system::FrequencyDomainRole::kRepresented;
  }
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override;

  // Force and moment (about the body origin, in B) at a pose and time; calm water if waves is
  // null. The wetted volume and waterplane are by-products.
  Vec6 force(double t, const Vec3& p_EB_E, const Mat3& R_EB, const waves::WaveField* waves,
             double ramp = 1.0) const;
  // Total pressure at each hull vertex (0 where dry) for the last evaluated pose, for scenes;
  // in the order of the mesh's vertices.
  Eigen::VectorXd vertexPressure() const;
  // Hull vertices in E for the last evaluated pose, in the order of the mesh's vertices.
  Eigen::Matrix3Xd vertexPositions() const;
  double wettedArea() const { return m_wettedArea; }

 private:
  double m_rho, m_g;
  // The hull's vertices in B sorted by height (so that runs of them lie above the wave
  // together and their pressure is not evaluated), the mesh index of each, and the
  // triangles in the sorted indices.
  Eigen::Matrix3Xd m_vB;
  std::vector<int> m_meshIndex;
  std::vector<std::array<int, 3>> m_triangles;
  // Per triangle, in B: its area vector A = (r1 - r0) x (r2 - r0) / 2, its area, and the
  // moment weights w_i = (r0 + r1 + r2 + r_i) x A / 12, so that a wholly wetted triangle with
  // corner pressures p_i adds F = -(p0 + p1 + p2) A / 3 and M = -sum_i p_i w_i (the linear
  // pressure's exact integral, addTriangle's formula with the geometry taken out).
  struct WetTriangle {
    Vec3 area;
    std::array<Vec3, 3> momentWeight;
    double areaSize = 0.0;
  };
  std::vector<WetTriangle> m_wet;
  // Scratch, sized once (mutable: force() fills it at every call and nothing in it carries to
  // the next; the readouts above show what the last call left). Vertices whose pressure the
  // wave evaluation skipped (in blocks above the wave), and those of them that a wetted
  // triangle needs, gathered for a second evaluation.
  mutable std::vector<unsigned char> m_skipped;
  mutable std::vector<int> m_needed;
  mutable Eigen::Matrix3Xd m_neededE;
  mutable Eigen::VectorXd m_neededEta, m_neededP;
  mutable Eigen::Matrix3Xd m_vE;
  mutable Eigen::VectorXd m_eta, m_pdyn, m_pressure, m_height;
  // Per chunk of kChunk triangles: force (0-2), moment (3-5) and wetted area (6), summed in
  // chunk order so the result is the same on any number of threads.
  static constexpr std::size_t kChunk = 256;
  mutable std::vector<std::array<double, 7>> m_chunkSums;
  // Per chunk: its triangles that wait for skipped corners (capacity kChunk each, reserved).
  mutable std::vector<std::vector<int>> m_waiting;
  mutable double m_wettedArea = 0.0;
};

// Linear restoring about the equilibrium pose: tau = tau0 - C (eta - eta0) for heave, roll
// and pitch (gravity included in C), the static imbalance tau0 when the ship is not at rest.
class LinearRestoringForce : public system::ForceModel {
 public:
  LinearRestoringForce(const Mat6& restoring, const Vec6& eta0, const Vec6& tau0);
  std::string name() const override { return "restoring (body-linear)"; }
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return system::FrequencyDomainRole::kRepresented;
  }
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override;
  double energy(const system::StageContext& ctx) const override;
  const Mat6& restoring() const { return m_C; }

 private:
  Vec6 delta(const system::ShipKinematics& ship) const;
  Mat6 m_C;
  Vec6 m_eta0, m_tau0;
};

// Linear Froude-Krylov force and moment of a unit-amplitude wave (wave number k, direction mu,
// depth h; e^{+i omega t}) on a triangulated mean wetted surface, by the centroid rule: the
// incident pressure rho g Z(z) e^{-ik(x cos mu + y sin mu)} taken at R r + p0 (the face
// centroid r placed in the wave's frame), the force -p a and the moment -p (r - ref) x a in the
// mesh's own axes.
Vec6c froudeKrylovUnit(const geometry::Mesh& triangulated, const Mat3& R, const Vec3& p0, double k,
                       double depth, double mu, double rho, double g, const Vec3& ref);

// Linear Froude-Krylov excitation on the mean wetted surface: the complex force of each wave
// component is integrated once over the mean surface in the steadily moving frame, and the
// time signal is the sum of the components at their encounter frequencies.
class LinearFroudeKrylovForce : public system::ForceModel {
 public:
  // meanWetted: the hull clipped at the mean waterline, in B, for the equilibrium pose eta0
  // (heave, roll, pitch offsets; the course gives the yaw), integrated face by face by the
  // centroid rule as given: split into triangles, or the panel method's own panels when its
  // scattering is added (so that the two sum to its excitation, as the frequency domain has it).
  LinearFroudeKrylovForce(const geometry::Mesh& meanWetted, const Vec6& eta0,
                          const waves::WaveField& waves, double rho, double g, double speed,
                          double course);
  std::string name() const override { return "Froude-Krylov (body-linear)"; }
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return system::FrequencyDomainRole::kRepresented;
  }
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override;
  Vec6 force(double t) const;

 private:
  std::vector<HarmonicComponent> m_components;
};

// Gravity on the ship's mass, exact at any attitude: weight along -z of E at the centre of
// gravity.
class GravityForce : public system::ForceModel {
 public:
  GravityForce(double mass, const Vec3& cog, double g) : m_mass(mass), m_cog(cog), m_g(g) {}
  std::string name() const override { return "gravity"; }
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return system::FrequencyDomainRole::kRepresented;
  }
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override;
  double energy(const system::StageContext& ctx) const override;

 private:
  double m_mass;
  Vec3 m_cog;
  double m_g;
};

// Constant added mass and linear damping on the perturbation velocities (the radiation model
// until frequency-dependent coefficients are given).
class ConstantRadiationForce : public system::ForceModel {
 public:
  ConstantRadiationForce(const Mat6& addedMass, const Mat6& damping)
      : m_A(addedMass), m_B(damping) {}
  std::string name() const override { return "radiation (constant coefficients)"; }
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return system::FrequencyDomainRole::kRepresented;
  }
  void evaluate(const system::StageContext& ctx, system::StageOutput& out) const override;

 private:
  Mat6 m_A, m_B;
};

// The wetted part of a hull below the plane z = 0 of the frame given by (p_EB_E, R_EB): the
// mean wetted surface for the body-linear level, in B.
geometry::Mesh clipBelowWaterplane(const geometry::Mesh& hullBody, const Vec3& p_EB_E,
                                   const Mat3& R_EB);

}  // namespace seaway::hydro
