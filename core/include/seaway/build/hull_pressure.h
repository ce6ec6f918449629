#pragma once
// The radiation and diffraction pressure on the hull's panels at a run's accepted steps, for a
// case (hydro/panel_pressure.h): the panel method solved again with its panel potentials on
// the ship's own problem (caseBemProblem; cached, hydro::cachedPanelPressureTable), the ship's
// radiation memory read for its velocity history, and the diffraction interpolated as the ship's
// scattering model does it (about the origin, or slab by slab about each slab's middle with the
// time-domain loads). With the integrals of the two fields and the force models' own forces at the
// same instant, which they equal (the check of tests/verification/panel_pressure_test.cpp).
//
// The fields are the linear ones, on the panel method's mean wetted hull: drawn on the hull's
// vertices below the mean waterline (each vertex the area-weighted mean of the panels that
// meet there), zero above it.

#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "seaway/build/run.h"
#include "seaway/geometry/mesh.h"
#include "seaway/hydro/panel_pressure.h"

namespace seaway::hydro {
class RadiationMemoryForce;
class LinearScatteringForce;
}  // namespace seaway::hydro

namespace seaway::build {

class HullPressureParts {
 public:
  // InputError naming the key where the case has no panel-method radiation
  // (hydrodynamics.radiation: bem) or forward speed (ship.speed). The panel method is solved
  // again unless `table` (another HullPressureParts' of the same case) is given.
  explicit HullPressureParts(Run& run,
                             std::shared_ptr<const hydro::PanelPressureTable> table = nullptr);
  ~HullPressureParts();

  struct Instant {
    double t = 0.0;
    Eigen::VectorXd radiation;    // Pa per face of wetted()
    Eigen::VectorXd diffraction;  // Pa per face, with the run's ramp (zero without scattering)
    // In the panel method's axes: -sum n p of each field, and the force models' own forces
    // at the instant (the radiation in its frame: -A_inf u' + memory, u' = Q nu' + Q' nu).
    Vec6 radiationIntegral = Vec6::Zero(), scatteringIntegral = Vec6::Zero();
    Vec6 radiationForce = Vec6::Zero(), scatteringForce = Vec6::Zero();
  };
  // At the run's current state, which must be an accepted step (or the start).
  Instant at(Run& run) const;

  const geometry::Mesh& wetted() const { return m_wetted; }  // the panel method's axes
  bool hasDiffraction() const { return m_scatteringModel != nullptr; }
  double solveSeconds() const { return m_solveSeconds; }  // 0 from the cache or a given table
  bool fromCache() const { return m_fromCache; }
  const std::shared_ptr<const hydro::PanelPressureTable>& table() const { return m_table; }
  // The wetted panel nearest a point in the panel method's axes, -1 above the mean waterline.
  Eigen::Index panelAt(const Vec3& x) const;
  // The body axes into the panel method's and the body origin there (caseBemProblem).
  const Mat3& bodyAxes() const { return m_bodyAxes; }
  const Vec3& origin() const { return m_origin; }
  // A field per face as values at the vertices of the ship's hull mesh (zero above the mean
  // waterline).
  std::vector<double> atHullVertices(const Eigen::VectorXd& perFace) const;

 private:
  geometry::Mesh m_wetted;
  std::shared_ptr<const hydro::PanelPressureTable> m_table;
  Mat3 m_bodyAxes = Mat3::Identity();
  Vec3 m_origin = Vec3::Zero();
  double m_tolerance = 0.0;  // of positions, 1e-6 of the hull's size
  std::unique_ptr<hydro::RadiationPanelPressure> m_radiation;
  std::unique_ptr<hydro::ScatteringPanelPressure> m_scattering;
  const hydro::RadiationMemoryForce* m_memory = nullptr;  // the ship's
  std::size_t m_memorySlot = 0;  // its place in the model (its history in the run's State)
  const hydro::LinearScatteringForce* m_scatteringModel = nullptr;  // the ship's
  Eigen::Matrix<double, 6, Eigen::Dynamic> m_normals;
  std::vector<std::vector<std::pair<Eigen::Index, double>>> m_vertexFaces;  // weights
  double m_solveSeconds = 0.0;
  bool m_fromCache = false;
};

// The hull's total pressure at a run's current state as a field of the body point, for the
// structural export (geometry/fe_export.h) at an instant of a run: the hydrostatic and
// Froude-Krylov pressure -rho g z_E + p_incident where the point is below the (ramped)
// incident wave surface, as the body-nonlinear level takes it, plus (with parts) the panels'
// radiation and diffraction pressure of the panel nearest the point's place on the mean hull
// (the body at its calm-water pose; zero above the mean waterline). Its resultant on the hull:
// the body-nonlinear pressure model's integral over the instantaneous wetted hull and the
// panels' integrals, turned into body axes by the equilibrium heel and trim (about the body
// origin). The force models apply the linear parts in frames that turn with the roll
// (radiation) or the pose (scattering): the resultant here differs from their applied forces
// to second order in the motions.
struct InstantPressure {
  double t = 0.0;
  std::function<double(const Vec3&)> field;          // Pa at a body point, compressive positive
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();  // the resultant -int p n dA, body axes
  Vec6 nonlinear = Vec6::Zero(), radiation = Vec6::Zero(), diffraction = Vec6::Zero();
};
// InputError naming hydrodynamics.level for the body-linear level. The field reads `parts`
// (HullPressureParts::panelAt): it is valid while they are.
InstantPressure instantPressure(Run& run, const HullPressureParts* parts);

}  // namespace seaway::build
