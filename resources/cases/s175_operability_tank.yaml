# The S175 of s175_operability.yaml with a passive U-tube tank tuned to the ship's roll period
# (18 s) by its duct, 10 % of critical damping, linear (no wall or elbow losses): the
# stabilised variant of ../assessments/s175_operability_assessment.yaml. In the frequency
# domain the tank is an extra degree of freedom linearised from its time-domain model
# (build/linear_devices.h).
name: s175_operability_tank
ship:
  hull: {generate: "s175:15.4", panels: 800}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 0 kn
waves: {type: irregular, spectrum: jonswap, gamma: 3.3, hs: 1 m, tp: 10 s, heading: 90 deg,
        components: 300}
hydrodynamics:
  level: body-linear
  radiation: {bem: {omega_max: 2.0 rad/s, count: 40}}
damping: {roll: {linear: 0.03 critical}}
simulation: {duration: 1000 s, dt: 0.1 s, integrator: rk4, dofs: [sway, heave, roll, pitch],
             wave_ramp: 50 s}
output: {every: 0.5 s}
devices:
  - type: u-tube-tank
    name: tank
    position: [-10 m, 0 m, -7 m]
    centre_distance: 16 m
    reservoir_width: 2 m
    fill_height: 2 m
    tank_length: 3 m
    natural_period: 18 s
    damping_ratio: 0.1
    wall_friction: false
    elbow_loss: 0
