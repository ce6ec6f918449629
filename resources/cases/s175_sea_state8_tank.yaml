# The paper's sea-state-8 study: the S175 parametric-roll loading (25 s roll period) at 10 kn in
# short-crested head seas, JONSWAP Hs 11.49 m, Tp 14 s, cos-2s spreading, with the 0.71 %
# U-tube tank of the Figure 3 study. `--set devices.0.mass_fraction=0` runs the ship without.
name: s175_sea_state8_tank
ship:
  hull: {generate: "s175:15.4", panels: 2000}
  kg: 10.01 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 10 kn
  initial: {roll: 5 deg}
waves:
  type: irregular
  spectrum: jonswap
  hs: 11.49 m
  tp: 14 s
  gamma: 3.3
  heading: 180 deg
  spreading: {type: cos2s, s: 2}
  components: 100
  seed: 1
hydrodynamics:
  level: body-nonlinear-fk
  added_mass: {diagonal: [1.2e6, 1.5e7, 2.5e7, 3.4e8, 3.5e10, 3.0e10]}
  damping: {diagonal: [0, 2.0e6, 2.0e7, 0, 2.5e10, 2.0e10]}
damping:
  roll: {linear: 0.015 critical, quadratic: 2.0e8}
devices:
  - type: u-tube-tank
    name: tank
    position: [-10 m, 0 m, -7 m]
    centre_distance: 21 m
    reservoir_width: 3 m
    fill_height: 2 m
    mass_fraction: 0.71 %
    natural_period: 25 s
    # Cross-duct throttling (orifice plates) at 25 % of critical on top of the computed wall
    # shear and the two elbows (K = 0.3 each): the absorber analogy (Lloyd 1989, ch. 13) splits
    # the roll response into two peaks when the fluid is too free and locks it when too
    # throttled; 0.25 flattens the response over the Figure 3 band for every tank size.
    damping_ratio: 0.25
    elbow_loss: 0.3
simulation: {duration: 1200 s, dt: 0.1 s, integrator: rk4, dofs: [heave, roll, pitch], wave_ramp: 50 s}
output: {every: 0.5 s}
