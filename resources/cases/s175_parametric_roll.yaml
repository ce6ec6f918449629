# Parametric roll of the S175 containership in regular head seas (the paper's Figure 3 "no
# tank" study in spirit). KG raised to 10.01 m for a natural roll period of about 25 s; the
# wave frequency 0.50 rad/s (length 246 m, 1.4 Lpp) gives an encounter frequency of about
# twice the roll frequency at zero speed. 5 deg initial roll, as in the paper.
name: s175_parametric_roll
ship:
  hull: {generate: "s175:15.4", panels: 2000}
  kg: 10.01 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 0 kn
  initial: {roll: 5 deg}
waves: {type: regular, height: 8 m, frequency: 0.50 rad/s, heading: 180 deg}
hydrodynamics:
  level: body-nonlinear-fk
  added_mass: {diagonal: [1.2e6, 1.5e7, 2.5e7, 3.4e8, 3.5e10, 3.0e10]}
  damping: {diagonal: [0, 2.0e6, 2.0e7, 0, 2.5e10, 2.0e10]}
damping:
  roll: {linear: 0.015 critical, quadratic: 2.0e8}
simulation: {duration: 800 s, dt: 0.1 s, integrator: rk4, dofs: [heave, roll, pitch], wave_ramp: 50 s}
output: {every: 0.5 s}
