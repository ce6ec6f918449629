#pragma once
// A small LAMP-2 case of the S175 for the tests of the step's internals (allocation,
// checkpoints): body-nonlinear Froude-Krylov and restoring on 300 panels, irregular oblique
// seas, radiation memory from the panel method (10 frequencies), roll damping, a fin pair and
// an active U-tube tank under its pump law. The tests add their `control` and `simulation`.
#include <string>

namespace seaway::test {

inline const std::string kLamp2ControlledShip = R"(
ship:
  hull: {generate: "s175:15.4", panels: 300}
  kg: 10.01 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 5 kn
waves: {type: irregular, spectrum: jonswap, hs: 3 m, tp: 12 s, heading: 120 deg, components: 30, seed: 3}
hydrodynamics:
  level: body-nonlinear-fk
  radiation: {bem: {omega_max: 2.0 rad/s, count: 10}}
damping:
  roll: {linear: 0.02 critical, quadratic: 2.0e8}
appendages:
  - {name: fin, role: fin, position: [5 m, -12.7 m, -6 m], span: 3.5 m, root_chord: 3.2 m,
     mirrored: true, servo: {time_constant: 0.2 s, rate: 15 deg/s, max_angle: 25 deg}}
devices:
  - {type: u-tube-tank, name: tank, position: [-10 m, 0 m, -7 m], centre_distance: 21 m,
     reservoir_width: 3 m, fill_height: 2 m, mass_fraction: 0.71 %, natural_period: 25 s,
     damping_ratio: 0.25, pump: {angle_gain: -1.0e5, time: 1 s, max_pressure: 1.0e5}}
)";

}  // namespace seaway::test
