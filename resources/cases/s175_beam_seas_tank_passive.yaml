# The 0.71 % U-tube tank of the Figure 3 study, passive, on the S175 (25 s roll period loading)
# in regular beam seas at its roll resonance: the beam-sea comparison of the passive and
# the active (pumped) tank.
name: s175_beam_seas_tank_passive
ship:
  hull: {generate: "s175:15.4", panels: 2000}
  kg: 10.01 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 0 kn
waves: {type: regular, height: 1 m, frequency: 0.2513 rad/s, heading: 90 deg}
hydrodynamics:
  level: body-nonlinear-fk
  added_mass: {diagonal: [1.2e6, 1.5e7, 2.5e7, 3.4e8, 3.5e10, 3.0e10]}
  damping: {diagonal: [0, 2.0e6, 2.0e7, 0, 2.5e10, 2.0e10]}
damping:
  roll: {linear: 0.015 critical, quadratic: 2.0e8}
simulation: {duration: 600 s, dt: 0.1 s, integrator: rk4, dofs: [heave, roll, pitch], wave_ramp: 50 s}
output: {every: 0.5 s}
devices:
  - type: u-tube-tank
    name: tank
    position: [-10 m, 0 m, -7 m]
    centre_distance: 21 m
    reservoir_width: 3 m
    fill_height: 2 m
    mass_fraction: 0.71 %
    natural_period: 25 s
    damping_ratio: 0.25
    elbow_loss: 0.3
