#pragma once
// The 60 m box barge (12 m beam, 4 m draft, 600 panels) free in 6 DOF in a JONSWAP sea of
// Hs 2 m from 150 deg, body-nonlinear Froude-Krylov with the panel method's radiation memory
// and scattering on ten frequencies: the ship, waves, hydrodynamics and damping sections of a
// test case (the time-domain loads' and the panels' pressure tests), and its loads section. kxx = 5
// m, the loads' item's roll radius; kyy = kzz = sqrt(60^2 / 12 + 5^2 / 2) = 17.6777 m.

#include <string>

namespace seaway::test {

inline const std::string kBarge60IrregularSea = R"(ship:
  hull: {generate: "box:60,12,4,8", panels: 600}
  kg: 4 m
  gyradius: [5 m, 17.6777 m, 17.6777 m]
waves: {type: irregular, spectrum: jonswap, hs: 2 m, tp: 7 s, heading: 150 deg, components: 60}
hydrodynamics:
  level: body-nonlinear-fk
  radiation: {bem: {omegas: [0.3, 0.45, 0.6, 0.75, 0.9, 1.05, 1.2, 1.4, 1.7, 2.0], heading_step: 30 deg}}
damping:
  roll: {linear: 0.05 critical}
)";

// Its loads in the time series at five stations, the mass one item along its length.
inline const std::string kBarge60Loads = R"(
loads:
  time_series: true
  stations: [-20 m, -10 m, 0 m, 10 m, 20 m]
  neutral_axis: 0 m
  mass_items:
    - {name: ship, mass: 2952 t, x: [-30 m, 30 m], roll_radius: 5 m}
)";

}  // namespace seaway::test
