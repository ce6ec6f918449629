#pragma once
// The 45 ft Wigley boat of resources/cases/boat45_beam_seas_*.yaml (300 panels) in regular
// beam seas of 0.3 m and 4 s, body-nonlinear Froude-Krylov with the samples' constant added
// mass and damping: the ship, waves and hydrodynamics sections of a test case (9 lines).

#include <string>

namespace seaway::test {

inline const std::string kBoat45BeamSeas = R"(ship:
  hull: {generate: "wigley:45 ft,4.2 m,1.1 m,0.2,0,1,2.4 m", panels: 300}
  kg: 1.25 m
  gyradius: [1.7 m, 3.4 m, 3.4 m]
waves: {type: regular, height: 0.3 m, period: 4 s, heading: 90 deg}
hydrodynamics:
  level: body-nonlinear-fk
  added_mass: {diagonal: [1.8e3, 2.9e4, 3.6e4, 2.1e4, 4.2e5, 3.4e5]}
  damping: {diagonal: [0, 5.0e3, 6.8e4, 0, 7.9e5, 1.0e5]}
)";

}  // namespace seaway::test
