# A controller brought as an FMI 2.0 co-simulation FMU: the fins of the S175 stabiliser case
# (stabilisers_s175_fins.yaml; see there for the ship, waves and appendages) driven by a PD roll
# law exported as an FMU, delta = -(kp roll + kd roll_rate), sampled every 0.1 s, beside the
# built-in course autopilot on the rudder (doc/case-file.md, "Bringing a controller").
# The FMU here is the test suite's own (tests/fmu/roll_law_fmu.c), built with the tests:
#   cmake --build build --target seaway_test_fmus
# and found at build/tests/fmu/seaway_pd_roll.fmu from the repository root, which is where
# `file` points (relative to this file). For your own FMU, change `file` (or
# --set control.1.file=/path/to/your.fmu) and map its variables under inputs and outputs.
# tests/cli/cli_fmu_test.cpp runs this case.
name: stabilisers_s175_fmu_fins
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
  - type: fmu
    name: fin_pd
    file: ../../build/tests/fmu/seaway_pd_roll.fmu
    step: 0.1 s
    inputs: {roll: roll, roll_rate: roll_rate}   # FMU variable: Seaway signal
    outputs: {delta: fin.angle}                  # FMU variable: actuator command(s)
    parameters: {kp: 0.5, kd: 4}                 # set before initialization (SI)
simulation:
  duration: 500 s
  dt: 0.1 s
  integrator: rk4
  dofs: all
  wave_ramp: 60 s
output: {every: 0.5 s}
