# S175 containership (ITTC), free roll decay from 10 deg in calm water. Hull from the
# offsets (resources/hulls/s175_offsets.csv, cybergalactic/MSS ShipX geometry), design
# draft 9.5 m, KG 9.55 m (VERES loading: GMt 0.996 m).
name: s175_roll_decay
ship:
  hull: {generate: "s175:15.4", panels: 2000}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
  initial: {roll: 10 deg}
hydrodynamics:
  level: body-nonlinear-fk
  # Constant added mass and damping estimates about the body origin (SI); the panel method
  # replaces them with frequency-dependent coefficients.
  added_mass: {diagonal: [1.2e6, 1.5e7, 2.5e7, 3.4e8, 3.5e10, 3.0e10]}
  damping: {diagonal: [0, 2.0e6, 2.0e7, 0, 2.5e10, 2.0e10]}
damping:
  roll: {linear: 0.02 critical, quadratic: 2.0e9}
simulation: {duration: 200 s, dt: 0.05 s, integrator: rk4, dofs: [heave, roll, pitch]}
output: {every: 0.1 s}
