#pragma once
// The linear radiation and diffraction pressure on each of the panel method's wetted panels in
// the time domain, as the force models' sums: integrated over the hull they are the radiation
// force of RadiationMemoryForce and the scattering force of LinearScatteringForce at every
// accepted step (tests/verification/panel_pressure_test.cpp), and the hull can be drawn with
// them (seaway render --pressure radiation|diffraction).
//
// Per panel f (constant over it, as the panel method takes it; mean wetted hull, the panel
// method's axes) and mode j the frequency-domain pressure per unit velocity is
// p_fj = -i omega rho phi_fj = b_fj + i omega a_fj, with a_fj = -rho Re phi_fj and
// b_fj = rho omega Im phi_fj, so that the body's coefficients are A_kj = sum_f n_kf a_fj and
// B_kj = sum_f n_kf b_fj (n_f = (n dA, (x - ref) x n dA), the force F_k = -sum_f n_kf p_f).
// In the time domain, as Cummins' equation for the body,
//   p_f(t) = sum_j [ a_inf,fj u'_j(t) + int_0^Tc k_fj(tau) u_j(t - tau) dtau ],
// u the perturbation velocity in the radiation frame (system::radiationFrame) and
// k_fj(t) = (2 / pi) int b_fj cos(omega t) domega: the body's transform (irf.h) applied to each
// panel (its sampling, truncation and, per mode, its tail power), a_inf,fj Ogilvie's from
// a_fj(omega) and k_fj as the body's. Every step is linear in a and b, so the panels sum to
// the body's kernel and A_inf to rounding. The convolution is the memory's own: the
// trapezoidal rule on the run's step over the truncation Tc, the kernel at the steps (the
// body's, linear between its samples) and the velocities the memory keeps (no state-space
// approximation: the integral check holds to rounding). Since each panel's kernel is the same
// linear map W_j (steps x frequencies) of its damping b_fj(omega_n), the convolution is taken
// as c_jn = sum_m W_j(m, n) u_j(t - m dt), then p_f = sum_jn b_fj(omega_n) c_jn: exactly the
// sum over the steps, at 6 N_omega (N + 1) + faces x 6 N_omega operations (N = Tc / dt)
// instead of faces x 6 (N + 1). It is evaluated at the drawn or recorded instants only.
//
// Diffraction: per wave component c (zero speed) the scattering pressure per unit amplitude
// interpolated in frequency and heading with the weights of the force model's interpolation
// (rao.h, excitationWeights), the wave's phase about the group's x taken out as
// LinearScatteringForce does for its pieces (x = 0: the whole hull's table), then
// p_f(t) = Re sum_c a_c e^{i eps_c} P_fc e^{i omega_c t}. A group is a set of face pieces
// with their generalised normals: the whole hull, or (with the time-domain loads) the slabs
// between stations, a face across a station in two of them.

#include <vector>

#include <Eigen/Dense>

#include "seaway/frames.h"
#include "seaway/geometry/mesh.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/irf.h"
#include "seaway/hydro/radiation_forces.h"

namespace seaway::waves {
class WaveField;
}

namespace seaway::hydro {

using Normals = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// The panel method's pressures per face of the wetted mesh it solved (its axes).
struct PanelPressureTable {
  std::vector<double> omegas;
  std::vector<double> headings;
  double rho = 0.0, g = 0.0, depth = 0.0;
  Normals normals;              // per face (n dA, (x - ref) x n dA); zero for faces without area
  std::vector<Vec3> centroids;  // the panel method's, per face
  std::vector<double> areas;
  // Per frequency, faces x 6: the pressure per unit velocity of each mode (Pa per m/s, per
  // rad/s), -i omega rho phi.
  std::vector<Eigen::MatrixXcd> radiation;
  // Per frequency, faces x headings: the scattering pressure per metre of wave amplitude.
  std::vector<Eigen::MatrixXcd> scattering;
  Eigen::Index faces() const { return normals.cols(); }
};

// From a result with the panel potentials (BemOptions::keepPanelPotentials) on `wetted`, with
// the options it was solved with (rho, the reference point, the depth).
PanelPressureTable panelPressureTable(const geometry::Mesh& wetted, const BemResult& result,
                                      const BemOptions& options);

// The generalised area normals (n dA, (x - ref) x n dA) of a mesh's faces as the panel method
// takes its panels (green.h makePanel).
Normals panelNormals(const geometry::Mesh& mesh, const Vec3& ref);

class RadiationPanelPressure {
 public:
  // whole: the impulse response of the body's coefficients (the one its RadiationMemoryForce
  // was built from, with Ogilvie's A_inf); dt the run's step. InputError where the table and
  // the response's frequencies differ, or where the body's A_inf is the direct one.
  RadiationPanelPressure(const PanelPressureTable& table, const ImpulseResponse& whole, double dt);
  // At an accepted step of `memory` with its run's history (time history.tLast), uDot the rate
  // of the radiation frame's perturbation velocity there: the pressure per face (Pa), its A_inf
  // part and its memory part apart.
  Eigen::VectorXd pressure(const RadiationMemoryForce& memory,
                           const RadiationMemoryForce::History& history, const Vec6& uDot) const;
  Eigen::VectorXd inertiaPressure(const Vec6& uDot) const;
  Eigen::VectorXd memoryPressure(const RadiationMemoryForce& memory,
                                 const RadiationMemoryForce::History& history) const;
  const Eigen::MatrixXd& addedMassInfinite() const { return m_ainf; }  // faces x 6
  // The kernel of face f at step m (m = 0..N), per mode.
  Eigen::Matrix<double, 1, 6> kernel(Eigen::Index face, std::size_t m) const;
  std::size_t steps() const { return m_steps; }

 private:
  Eigen::MatrixXd m_ainf;     // faces x 6
  Eigen::MatrixXd m_damping;  // faces x 6 N_omega: b_fj(omega_n) in column j N_omega + n
  std::vector<Eigen::MatrixXd> m_steps6;  // per mode: (N + 1) x N_omega, W_j with the weights
  std::vector<double> m_weight;           // the trapezoidal weight of each step
  double m_dt = 0.0;
  std::size_t m_steps = 0;
};

// A set of face pieces whose scattering is interpolated about one x (ScatteringPiece).
struct ScatteringGroup {
  double x = 0.0;
  Normals normals;  // per face of the table, zero where the group holds none of it
};

class ScatteringPanelPressure {
 public:
  // groups empty: the whole hull about x = 0 (LinearScatteringForce's database constructor);
  // else each group about its x (its pieces constructor). Zero speed. InputError where a wave
  // component needs a heading the table holds only as a mirror image.
  ScatteringPanelPressure(const PanelPressureTable& table, const waves::WaveField& waves,
                          double course, std::vector<ScatteringGroup> groups = {});
  // The pressure per face at t (Pa, without the run's ramp) per group.
  std::vector<Eigen::VectorXd> groupPressure(double t) const;
  // At t (without the run's ramp): the pressure per face over the groups, weighted with the
  // area each holds of a face, and -sum over the groups and faces of n p, the scattering force.
  struct Evaluation {
    Eigen::VectorXd pressure;
    Vec6 force = Vec6::Zero();
  };
  Evaluation at(double t) const;

 private:
  std::vector<ScatteringGroup> m_groups;
  std::vector<std::vector<Eigen::Index>> m_faces;  // per group: the faces it holds
  std::vector<Eigen::MatrixXcd> m_amplitude;       // per group: its faces x components
  Eigen::VectorXd m_omega;                         // per component
  Eigen::VectorXd m_area;                          // per face, over the groups
};

}  // namespace seaway::hydro
