# The paper's section 3.5 sample in spirit: a 45 ft (13.7 m) boat with two small roll fins
# (2.5 ft span x 1.25 ft chord) at 5 kn in beam seas of sea state 3, with no fins, a
# conventional fin law (delta = -K p) or the self-learning neural-network controller
# (control.roll_stabiliser.mode: no_fins, active_fins, learning). The hull is Journee's
# Wigley III form (a1 0.2, a3 1; no public offsets of the paper's boat are at hand) at the
# boat's main dimensions; KG 1.25 m gives GMt 0.55 m and a roll period of 5.0 s. Sea state 3:
# JONSWAP Hs 0.88 m, Tp 7 s.
# Added mass and damping are constant estimates (no panel method run): sway 0.8, heave 1.0,
# roll 0.2, pitch 1.0, yaw 0.8 of the rigid-body values; heave and pitch damped at about
# 0.2 of critical.
name: boat45_beam_seas_fins
ship:
  hull: {generate: "wigley:45 ft,4.2 m,1.1 m,0.2,0,1,2.4 m", panels: 600}
  kg: 1.25 m
  gyradius: [1.7 m, 3.4 m, 3.4 m]
  speed: 5 kn
waves:
  type: irregular
  spectrum: jonswap
  hs: 0.88 m
  tp: 7 s
  gamma: 3.3
  heading: 90 deg
  components: 80
  seed: 3
hydrodynamics:
  level: body-nonlinear-fk
  added_mass: {diagonal: [1.8e3, 2.9e4, 3.6e4, 2.1e4, 4.2e5, 3.4e5]}
  damping: {diagonal: [0, 5.0e3, 6.8e4, 0, 7.9e5, 1.0e5]}
damping:
  roll: {linear: 0.03 critical, quadratic: 5.0e3}
appendages:
  # A pair of fins at the turn of the bilge amidships, spans 30 deg below the horizontal
  # (hull as the root: effective aspect ratio 2 span / chord).
  - name: fin
    role: fin
    position: [0 m, -1.55 m, -0.75 m]
    dihedral: 30 deg
    span: 2.5 ft
    root_chord: 1.25 ft
    aspect_ratio: 4
    mirrored: true
    lift: {model: low-aspect-ratio, stall_angle: 25 deg, cross_flow_drag: 0.9}
    servo: {time_constant: 0.1 s, rate: 30 deg/s, max_angle: 25 deg}
control:
  roll_stabiliser:
    mode: learning
    # Conventional law for mode: active_fins.
    fin_gain: 3 s
    network:
      hidden: [6]
      learning_rate: 0.05
      angle_weight: 0.2
      angle_scale: 5 deg
      rate_scale: 5 deg/s
simulation:
  duration: 600 s
  dt: 0.02 s
  integrator: rk4
  dofs: [heave, roll, pitch]
  wave_ramp: 20 s
output: {every: 0.1 s}
