# The paper's Figure 4 in spirit: the S175 (25 s roll period loading) in regular beam seas at
# its roll resonance, with a passive moving mass of 1 % of the displacement on a transverse
# track on the main deck (stroke 8 m either side). The ship's mass and KG include the mass at
# the track centre. `--set 'devices=[]'` runs the ship without it.
name: s175_beam_seas_moving_mass_passive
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
    mode: passive
    mass_fraction: 1 %
    position: [0 m, 0 m, 6 m]
    direction: [0, 1, 0]
    stroke: 8 m
    # Design for this tender ship (GMt 0.54 m, C44 = 1.30e8 N m/rad, roll at 0.2515 rad/s):
    # a spring mass on the deck lowers the static stiffness by (m g)^2 / k, so a spring tuned
    # to the roll period (k = m w0^2) would capsize it (the loss is 2.9 times C44). The spring
    # keeps that loss at 30 % of C44, k = (m g)^2 / (0.3 C44) = 1.49e5 N/m (period 8 s in the
    # ship frame), and the damper maximises the moment in quadrature with the roll at w0,
    # c w0 = k - m w0^2, c = 5.3e5 N s/m (1.4 of critical).
    tuning_period: 8 s
    damping_ratio: 1.4
