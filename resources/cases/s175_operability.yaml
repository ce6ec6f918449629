# The S175 container ship (GM about 1 m: roll period 18.0 s with sway free, from
# `seaway roll-decay simulate` and `fit`) with panel-method radiation, the bare ship of the
# operability assessment ../assessments/s175_operability_assessment.yaml
# (s175_operability_tank.yaml adds a passive U-tube tank). The wave block gives the spectrum's
# shape: the assessment sets the height, period and heading of each sea state.
name: s175_operability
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
