#pragma once
// Hull-girder load RAOs of a case's ship (`seaway rao --loads`): the axial force, horizontal
// and vertical shear, torsion, vertical and horizontal bending at the stations of the case's
// `loads` section, per metre of wave amplitude, from the panel method's pressures on the
// wetted hull (hydro/section_loads.h) with the motions of `seaway rao`, and the inertia and
// weight of the section's mass distribution. Zero speed (the panel method's pressures are the
// zero-speed ones); the case's passive devices and a constant added mass or damping (forces
// without a place along the ship) are refused.

#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "seaway/analysis/case_raos.h"
#include "seaway/build/hull_girder_loads.h"
#include "seaway/case/case.h"
#include "seaway/geometry/girder_loads.h"
#include "seaway/hydro/section_loads.h"

namespace seaway::analysis {

using hydro::Vec6c;

struct LoadRaoPoint {
  double omega = 0.0;    // rad/s
  double heading = 0.0;  // rad
  // Per station, body axes: (N, Q_y, Q_z, T, M_y, M_z) in N and N m per m of wave amplitude
  // (hydro/section_loads.h).
  std::vector<Vec6c> stations;
  Vec6c end = Vec6c::Zero();  // past the bow: the residual of the ship's equation of motion
  // With loads.elastic (build::ModalResponse::harmonic): each mode's deflection (m per m) and
  // per station the vertical and horizontal bending with the modes (N m per m).
  std::vector<std::complex<double>> modes;
  std::vector<std::complex<double>> myTotal, mzTotal;
};

struct CaseLoadRaos {
  CaseRaos motions;
  std::vector<double> stations;  // x, m
  double neutralAxis = 0.0;
  std::vector<LoadRaoPoint> points;  // as motions.points
  // The closure: per load component the largest |end| over the points against the largest
  // load of that component over the points and stations (at least a thousandth of the largest
  // of its kind, force or moment), for the components of the free degrees of freedom (a
  // locked one's restraint is carried past the bow).
  Vec6 closure = Vec6::Zero();
  double worstClosure = 0.0;
  // The mass distribution's radii of gyration about its centre (m) against the case's: loads
  // from a distribution that is not the ship's do not close.
  Vec3 radii = Vec3::Zero(), shipRadii = Vec3::Zero();
  int panels = 0;
  double solveSeconds = 0.0;
  std::vector<std::string> modeNames;  // with loads.elastic, elastic_<plane>_<n>node
};

// headings and waveAmplitude as caseRaos. Solves the panel method again on the case's wetted
// mesh at its frequencies with the panel potentials kept (not cached). InputError for a case
// without a `loads` section, without hydrodynamics.radiation: bem, at forward speed, or with
// passive devices or a constant added mass or damping.
CaseLoadRaos caseLoadRaos(const Case& c, const std::vector<double>& headings = {},
                          std::optional<double> waveAmplitude = std::nullopt);

// The table `seaway rao --loads` writes: omega_rad_s, heading_deg, x_m, then the amplitude and
// phase (deg) of each load per metre of wave amplitude: axial_force_kN, horizontal_shear_kN,
// vertical_shear_kN, torsion_kNm, vertical_bending_kNm, horizontal_bending_kNm (each as
// <name>_per_m and <name>_phase_deg); with loads.elastic then vertical_bending_total_kNm and
// horizontal_bending_total_kNm (the modes' dynamic part included) and each mode's deflection
// elastic_<plane>_<n>node_m, the same for every station of a point.
std::string loadRaoCsv(const CaseLoadRaos& loads);

}  // namespace seaway::analysis
