# The S175 of s175_operability.yaml with a pair of active roll fins at the bilge amidships
# (roll-rate feedback, fin_gain 4 s: the fin angle per roll rate) under the roll stabiliser:
# the variant the frequency domain cannot take (fins and control laws are refused there), so
# it is assessed in the time domain only (../assessments/s175_operability_time.yaml, seaway
# assess --time). Fins lift with the square of the speed: nothing at 0 kn.
name: s175_operability_fins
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
appendages:
  - name: fin
    role: fin
    position: [5 m, -12.7 m, -6 m]
    dihedral: 0 deg
    span: 3.5 m
    root_chord: 3.2 m
    tip_chord: 2.8 m
    aspect_ratio: 2.3
    mirrored: true
    lift: {model: low-aspect-ratio, stall_angle: 25 deg, cross_flow_drag: 0.9}
    servo: {time_constant: 0.2 s, rate: 15 deg/s, max_angle: 25 deg}
control:
  roll_stabiliser: {mode: active_fins, fin_gain: 4 s}
