#pragma once
// Hull-girder loads in the time domain (the case's `loads: {time_series: true}`): at every
// recorded instant of a run, the axial force N, horizontal and vertical shear Q_y and Q_z,
// torsion T and vertical and horizontal bending M_y and M_z at the stations of the `loads`
// section (body axes, about the point (x_s, 0, z_na) on the neutral axis, the signs of
// hydro/section_loads.h), and the same past the bow: the residual of the ship's equation of
// motion through the loads (the closure check).
//
// The part of the ship aft of a cut is a rigid body moving with the ship. Its equation of
// motion in body axes gives the load that the part fore of the cut exerts on it, about P:
//   Q   = m_a (v' + w x v) + w' x S1 + w x (w x S1) - F_ext,
//   M_P = (S1 - m_a P) x (v' + w x v) + J w' + w x (J w) - P x (w' x S1 + w x (w x S1))
//         - M_ext,P,
// with (v, w) = nu and (v', w') = nu' of the body origin (the run's state and its derivative),
// m_a, S1 and J the mass, first moment and inertia about the origin of the mass aft of the cut
// (the `loads` mass distribution), and F_ext, M_ext the forces on the part aft: its weight
// (m_a g_B at S1 / m_a, g_B the gravity in body axes), and each of the hull's force models
// restricted to it, built of the same classes as the ship's models so that over the whole hull
// they sum to the ship's forces:
//  - the body-nonlinear Froude-Krylov and hydrostatic pressure on the instantaneous wetted hull
//    (NonlinearPressureForce) on each slab of the hull between stations (the hull's triangles
//    cut by the station planes), summed aft of the cut; the ship's own pressure model takes
//    the hull so cut (the slabs joined), so that the slabs sum to it exactly;
//  - the radiation (Cummins: A_inf nu' and the memory integral) with the coefficients of the
//    pressure on the wetted panels aft of the cut (hydro::partDatabases from the panel method
//    solved again with its panel potentials), their impulse responses by the whole's transform
//    (hydro::impulseResponseOfPart), so that the kernels and A_inf of the parts sum to the
//    ship's;
//  - the linear scattering with the same part coefficients, slab by slab (their differences),
//    each slab's interpolated in frequency and heading about its middle
//    (hydro::ScatteringPiece); the ship's scattering is replaced by the sum of the slabs';
//  - the viscous roll damping, spread along the ship as the mean wetted area (its place along
//    the hull is not modelled).
// The radiation's convolution is the ship's own, one 6 x 6 kernel per cut (a cut's memory
// costs as much as the ship's).
//
//  - the appendages (each lifting surface's force at its centre's x) and the devices (a U-tube
//    tank's, a moving mass's, a gyrostabiliser's force on the hull, its inertia included, at
//    its x): the models that say where their force acts (ForceModel::loadPlacement).
// The ship's other models (propulsion, green water, the body-linear level's restoring, a
// constant added mass or damping) are not placed along the ship yet: such a case is refused
// (InputError naming loads.time_series), as is forward speed.

#include <memory>
#include <string>
#include <vector>

#include "seaway/build/build.h"
#include "seaway/build/loads_section.h"
#include "seaway/geometry/girder_loads.h"
#include "seaway/hydro/section_loads.h"
#include "seaway/system/force_model.h"

namespace seaway::hydro {
class NonlinearPressureForce;
class RadiationMemoryForce;
class LinearScatteringForce;
}  // namespace seaway::hydro

namespace seaway::build {

class ModalResponse;

// The mass distribution of a case's `loads` section, checked against the ship: its total
// within 0.5 % of the ship's mass and its centre within 0.5 % of the length of the ship's
// centre of gravity along x, or InputError naming loads.mass_items. Items without a height sit
// at the ship's centre of gravity.
struct CaseMassDistribution {
  std::vector<geometry::MassItem> items;
  double mass = 0.0;            // of the items, kg
  Vec3 cog = Vec3::Zero();      // of the items, body frame
  Mat3 inertia = Mat3::Zero();  // of the items about their centre of gravity, kg m2
  double neutralAxis = 0.0;     // z in the body frame
  double shipMass = 0.0;        // the ship's, as the model builder takes it
  Vec3 shipCog = Vec3::Zero();
  double length = 0.0;  // of the hull's bounding box
};
CaseMassDistribution caseMassDistribution(const Case& c, const geometry::Mesh& hull);

// The head of a station's time-series columns, load_<x>m_ (x as %g).
std::string stationColumns(double x);

// Radii of gyration of an inertia tensor about the centre of gravity (m), sqrt(I_ii / m).
Vec3 radiiOfGyration(const Mat3& inertiaCog, double mass);

// Adds no force; keeps the parts' radiation histories (afterStep, checkpoints) and gives the
// loads at a recorded instant.
class HullGirderLoads : public system::ForceModel {
 public:
  // After every other model of `built` is added. InputError for a model it cannot place.
  HullGirderLoads(const Case& c, const BuiltModel& built);
  ~HullGirderLoads() override;
  std::string name() const override { return "hull-girder loads"; }
  system::FrequencyDomainRole frequencyDomainRole() const override {
    return system::FrequencyDomainRole::kRepresented;
  }
  void evaluate(const system::StageContext& /*ctx*/, system::StageOutput& /*out*/) const override {}
  // Its run state: the parts' radiation histories and, with loads.elastic, the modes.
  std::unique_ptr<system::ModelData> makeData() const override;
  void afterStep(const system::StageContext& ctx, double dt) const override;

  // Time-series columns: per station load_<x>m_{N_kN, Qy_kN, Qz_kN, T_kNm, My_kNm, Mz_kNm},
  // then the same for load_bow (past the bow); with loads.elastic then the modes' columns
  // (ModalResponse::columns).
  std::vector<std::string> columns() const;
  // The loads at a recorded instant: beginInstant, then place for every model of the ship with
  // its stage context and its first device DOF (ModelSlot::deviceOffset), accelerations the
  // derivative of the augmented velocities (6 + device DOF) there; then loads appends the loads
  // (kN, kN m), nuDot the body accelerations (the head of accelerations), data this model's
  // run state (the modes advance to the instant). The instant's parts are scratch: one
  // instant at a time.
  void beginInstant() const;
  void place(const system::ForceModel& model, const system::StageContext& ctx, int deviceOffset,
             Eigen::Ref<const Eigen::VectorXd> accelerations) const;
  void loads(system::ModelData* data, const system::ShipKinematics& ship, const Vec6& nuDot,
             std::vector<double>& values) const;
  const std::vector<double>& stations() const { return m_stations; }
  // The hull cut at the stations (the slabs joined; empty without the body-nonlinear
  // pressure): addHullGirderLoads gives the ship's pressure model this mesh, so that the
  // slabs' pressures sum to the ship's exactly.
  const geometry::Mesh& slabbedHull() const { return m_slabbedHull; }
  // Whether the parts' coefficients came from the panel-method cache (hydro::cachedPartDatabases).
  bool partsFromCache() const { return m_partsFromCache; }
  // The ship's scattering as the sum of the slabs', each interpolated about its middle
  // (hydro::ScatteringPiece): addHullGirderLoads puts it in place of the ship's, so that the
  // parts sum to it exactly. Null without scattering or once taken.
  std::unique_ptr<hydro::LinearScatteringForce> takeShipScattering();

 private:
  // The parts' radiation histories (per cut) and the modes' state (hull_girder_loads.cpp).
  struct RunState;
  Vec6 partForce(const system::ForceModel& model, system::ModelData* data,
                 const system::ShipKinematics& ship, const Vec6& nuDot) const;

  std::vector<double> m_stations;
  std::vector<Vec3> m_points;             // P per cut (the last past the bow), body axes
  std::vector<hydro::Moments> m_massAft;  // per cut, body axes about the origin
  std::vector<double> m_areaFraction;     // of the mean wetted area, per cut
  double m_g = 0.0;
  std::vector<std::unique_ptr<hydro::NonlinearPressureForce>> m_slabs;  // stations + 1
  geometry::Mesh m_slabbedHull;
  bool m_partsFromCache = false;
  std::vector<std::unique_ptr<hydro::RadiationMemoryForce>> m_radiation;    // per cut
  std::vector<std::unique_ptr<hydro::LinearScatteringForce>> m_scattering;  // per cut
  std::unique_ptr<hydro::LinearScatteringForce> m_shipScattering;
  system::ForceModel* m_rollDamping = nullptr;  // the ship's, not owned
  // The ship's appendages and devices, whose forces act where they say (not owned), and their
  // parts at the instant.
  std::vector<const system::ForceModel*> m_placedModels;
  // Scratch (one instant's parts, sized once).
  mutable std::vector<system::PlacedForce> m_placed;
  mutable Eigen::VectorXd m_fAll, m_zAll;
  mutable Eigen::MatrixXd m_MAll;
  mutable Eigen::VectorXd m_f, m_zDot;
  Eigen::VectorXd m_empty;
  mutable Eigen::MatrixXd m_M;
  mutable std::vector<Vec6> m_slabForce;
  // With loads.elastic: the hull girder's modes driven by the loads (build/hull_modes.h), and
  // the loads at the stations of the instant (N, N m).
  std::unique_ptr<ModalResponse> m_elastic;
  mutable std::vector<Vec6> m_stationLoads;
};

// Adds HullGirderLoads to the model when the case asks for loads in its time series.
void addHullGirderLoads(const Case& c, BuiltModel& built);

}  // namespace seaway::build
