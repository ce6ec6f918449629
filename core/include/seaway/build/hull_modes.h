#pragma once
// The natural modes of a case's hull girder (its `loads: elastic:` section): the free-free
// Timoshenko beam of the `loads` mass distribution and the stiffness table
// (geometry/hull_beam.h), dry and wet, in the vertical and the horizontal plane. The beam spans
// the mass distribution (from its aftmost item to its foremost); the hull beyond it moves with
// the beam's end.
//
// Wet: the beam's modes again in the basis of its dry ones (rigid included, with three more
// elastic ones than asked for), with the water's added mass and the waterplane's restoring
// (geometry::ritzModes):
//  - the added mass of the modes' displacement of the hull in the limit omega -> infinity
//    (phi = 0 on the free surface; a hull girder's natural frequencies lie far above the wave
//    frequencies): the panel method solved for each mode's normal velocity on the wetted hull
//    at the calm-water equilibrium (hydro::BemSolver::generalisedAddedMassInfinite), a point at
//    height z displaced by (-(z - z_na) theta, 0, w) in the vertical plane and (-y theta, v, 0)
//    in the horizontal;
//  - the restoring of the vertical deflection, rho g int w_k w_l dA over the waterplane, as
//    -rho g int w_k w_l n_z dS over the wetted hull (equal, by Gauss, for w along x only); the
//    horizontal plane has none.
// The coupling of the vertical and horizontal planes through torsion (a ship with a large deck
// opening) is not modelled.

#include <array>
#include <complex>
#include <string>
#include <vector>

#include "seaway/build/build.h"
#include "seaway/geometry/hull_beam.h"

namespace seaway::system {
class RunStateReader;
}

namespace seaway::build {

struct HullModes {
  // Index 0 the vertical plane, 1 the horizontal.
  std::array<geometry::BeamModel, 2> beam;
  std::array<geometry::BeamModes, 2> dry, wet;  // wet empty without `wet`
  // The water's added mass and restoring in the basis of the dry modes (the rigid ones, the
  // elastic ones asked for and three more), as the wet modes were found with them.
  std::array<Eigen::MatrixXd, 2> addedMass, restoring;
  bool wetModes = false;
  int panels = 0;        // of the wetted hull the added mass came from
  double damping = 0.0;  // the structure's damping ratio
  int elastic = 0;       // elastic modes per plane (after the two rigid ones)
  double neutralAxis = 0.0;
  // The modes the loads take: the wet ones when computed, otherwise the dry.
  const geometry::BeamModes& modes(int plane) const { return wetModes ? wet[plane] : dry[plane]; }
};

// The hull girder's elastic response in a run (loads.time_series with loads.elastic): modal
// superposition, one-way, of the modes the loads take (wet when computed). The rigid ship's
// loads at the stations drive each elastic mode k,
//   M_k q_k'' + 2 zeta omega_k M_k q_k' + K_k q_k = F_k,  F_k = int (M kappa_k + Q gamma_k) dx,
// the work of the rigid ship's section loads (in equilibrium: their distributed load less the
// rigid motion's inertia) in the mode's strains (geometry/hull_beam.h), by the trapezoidal rule
// over the beam's ends (where the loads vanish) and the stations: the stations must be dense
// enough for the mode's curvature (nine along the ship leave a few per cent). Between recorded
// instants F_k is taken linear in time and the oscillator is solved exactly (its error is that
// of the interpolation: a force at the mode's frequency sampled every h comes out
// sinc^2(omega h / 2) of its size, 1.3 % at omega h = 0.4). At the first instant each mode
// starts at its static deflection F_k / K_k at rest.
// The bending moment with the modes, by mode acceleration: the rigid ship's plus each mode's
// dynamic part, M(x) = M_rigid(x) + sum_k (q_k - F_k / K_k) EI(x) kappa_k(x): quasi-static
// loads give the rigid ship's, resonance the mode's amplified moment. The deflection does not
// act back on the ship's motions or pressures (one-way), and the modes' radiation damping is
// left to the structure's damping ratio.
class ModalResponse {
 public:
  ModalResponse(HullModes modes, std::vector<double> stations);
  // Per mode elastic_<plane>_<n>node_m (its deflection where largest) and
  // elastic_<plane>_<n>node_static_m (F_k / K_k, the quasi-static deflection), then per station
  // load_<x>m_My_total_kNm and load_<x>m_Mz_total_kNm.
  std::vector<std::string> columns() const;
  // The modes in a run (part of the hull-girder loads' run state): the last instant, whether
  // there was one, and per mode its coordinate, rate and force there.
  struct State {
    double t = 0.0;
    bool started = false;
    std::vector<double> q, qDot, force;
    void save(std::vector<double>& out) const;
    void load(system::RunStateReader& in);
  };
  State start() const;
  // The rigid ship's loads at the stations at time t, per station (N, Q_y, Q_z, T, M_y, M_z)
  // in N and N m (hydro/section_loads.h). Advances the modes of st from the last instant (an
  // instant at or before it: no advance) and appends the columns' values.
  void advance(State& st, double t, const std::vector<Vec6>& loads,
               std::vector<double>& values) const;
  // The frequency domain (e^{+i omega t}, the load RAOs'): the modes' response to the rigid
  // ship's loads at the stations oscillating at omega, q_k = F_k / (K_k - omega^2 M_k +
  // 2 i zeta omega_k omega M_k), and per station the vertical and horizontal bending with them.
  struct Harmonic {
    std::vector<std::complex<double>> modes;             // q_k, m
    std::vector<std::complex<double>> myTotal, mzTotal;  // N m, per station
  };
  Harmonic harmonic(double omega,
                    const std::vector<Eigen::Matrix<std::complex<double>, 6, 1>>& loads) const;
  // elastic_<plane>_<n>node for each mode.
  std::vector<std::string> modeNames() const;
  // The shortest period of the modes (s).
  double shortestPeriod() const;
  const HullModes& hullModes() const { return m_hull; }

 private:
  struct Mode {
    int plane = 0, index = 0;
    double omega = 0.0, mass = 0.0, stiffness = 0.0;
    std::vector<double> kappaAt, gammaAt;  // at the quadrature points
    std::vector<double> momentAt;          // EI kappa at the stations (N m per m)
  };
  HullModes m_hull;
  std::vector<double> m_stations;
  std::vector<int> m_order;     // the stations by x
  std::vector<double> m_quadX;  // the beam's aft end, the stations by x, its fore end
  std::vector<Mode> m_modes;
};

// One step h of x'' + 2 zeta omega x' + omega^2 x = f(t) with f linear from f0 to f1: exact.
void stepOscillator(double omega, double zeta, double h, double f0, double f1, double& x,
                    double& xDot);

// The case's modes with the model built for them (the case's loads.time_series left out: the
// modes need the ship, not a run's recording).
HullModes caseHullModes(const Case& c);

// `seaway modes --csv`: x_m at the nodes, then per plane and elastic mode its deflection
// <plane>_<n>node_w_m (m per m of modal amplitude) and bending moment <plane>_<n>node_M_kNm
// (kN m per m; body axes, the loads' signs), of the modes the loads take.
std::string hullModesCsv(const HullModes& modes);
// `seaway modes --json`: the beam (ends, elements, mass), whether wet, the panels, and per
// elastic mode its plane, nodes, dry and wet frequency (Hz) and generalised mass (t).
std::string hullModesJson(const HullModes& modes);

// InputError naming loads.elastic (or the mass distribution's keys) for a case without the
// section or with a beam that cannot be built.
HullModes caseHullModes(const Case& c, const BuiltModel& built);

}  // namespace seaway::build
