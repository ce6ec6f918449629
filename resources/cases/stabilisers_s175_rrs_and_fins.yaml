# Rudder roll stabilisation and active fins at once, with the course autopilot: three control
# laws on the signal bus (doc/case-file.md, `control`), the rudder's command the sum of the
# autopilot's and the roll law's, the fins' their own rate feedback. The ship, waves and
# appendages are those of stabilisers_s175_fins.yaml (the S175 at Fr = 0.2 in bow-oblique
# regular waves near roll resonance; see there). tests/core/control/control_system_test.cpp
# checks that both laws together take out more roll than either alone.
name: stabilisers_s175_rrs_and_fins
ship:
  hull: {generate: "s175:15.4", panels: 2000}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 8.3 m/s
# Bow-oblique (135 deg) regular waves; encounter frequency 0.35 rad/s, the natural roll
# frequency (18 s roll period).
waves: {type: regular, height: 4 m, frequency: 0.297 rad/s, heading: 135 deg}
hydrodynamics:
  level: body-nonlinear-fk
  # Constant added mass and damping about the body origin (SI). Sway 2e7 N s/m and yaw
  # 2e10 N m s are the stand-in manoeuvring damping.
  added_mass: {diagonal: [1.2e6, 1.5e7, 2.5e7, 3.4e8, 3.5e10, 3.0e10]}
  damping: {diagonal: [0, 2.0e7, 2.0e7, 0, 2.5e10, 2.0e10]}
damping:
  roll: {linear: 0.02 critical, quadratic: 2.0e9}
appendages:
  # Spade rudder at the stern, span down, root against the hull (effective aspect ratio 2x).
  - name: rudder
    role: rudder
    position: [-86 m, 0 m, -1.5 m]
    dihedral: 90 deg
    span: 7.5 m
    root_chord: 4.8 m
    tip_chord: 4.0 m
    aspect_ratio: 3.4
    servo: {time_constant: 0.3 s, rate: 6 deg/s, max_angle: 30 deg}
  # A pair of horizontal roll-stabilising fins at the bilge, amidships.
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
propulsion:
  resistance: {model: ittc57, form_factor: 0.2, residual: 0.0005}
  thrust: {model: open-water, diameter: 6.5 m, kt: [0.45, -0.35, -0.1], wake: 0.25,
           thrust_deduction: 0.18}
control:
  - {type: autopilot, heading: 0 deg, kp: 2.0, ki: 0.02, kd: 5 s, integral_limit: 5 deg}
  - {type: feedback, name: rrs, gains: {roll_rate: -5 s}, outputs: [rudder.angle]}
  - {type: feedback, name: fins, gains: {roll_rate: -4 s}, outputs: [fin.angle]}
simulation:
  duration: 500 s
  dt: 0.1 s
  integrator: rk4
  dofs: all
  wave_ramp: 60 s
output: {every: 0.5 s}
