# The paper's Figure 4 in spirit: the S175 (25 s roll period loading) in regular beam seas at
# its roll resonance, with a active moving mass of 1 % of the displacement on a transverse
# track on the main deck (stroke 8 m either side). The ship's mass and KG include the mass at
# the track centre.
name: s175_beam_seas_moving_mass_active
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
  - type: moving-mass
    name: mass
    mode: active
    mass_fraction: 1 %
    position: [0 m, 0 m, 6 m]
    direction: [0, 1, 0]
    stroke: 8 m
    target: {angle_gain: 60, rate_gain: 200}
    pid: {kp: 4.0e5, ki: 2.0e4, kd: 1.0e6}
    servo_time: 0.5 s
    max_force: 2 MN
