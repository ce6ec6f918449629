# Green water on the S175 containership's foredeck: steep regular head seas (wave length
# 1.0 Lpp, height 7 m, steepness 1/25) at 10 kn, body-nonlinear Froude-Krylov and restoring
# (LAMP-2). The deck (depth 15.4 m above the base line: 5.9 m of freeboard) from amidships to
# the bow on a 100 x 20 grid, with a 1 m bulwark and a breakwater 65 m forward of amidships.
# Outputs: the water on deck, what came in and went out, the deck load and the breakwater's.
name: s175_green_water_head_seas
ship:
  hull: {generate: "s175:15.4", panels: 2000}
  kg: 8.5 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 10 kn
waves: {type: regular, height: 7 m, length: 175 m, heading: 180 deg}
hydrodynamics:
  level: body-nonlinear-fk
  added_mass: {diagonal: [1.2e6, 1.5e7, 2.5e7, 3.4e8, 3.5e10, 3.0e10]}
  damping: {diagonal: [0, 2.0e6, 2.0e7, 0, 2.5e10, 2.0e10]}
damping:
  roll: {linear: 0.05 critical}
green_water:
  deck: {aft: 0 m, camber: 0.3 m}
  grid: [100, 20]
  bulwark: 1 m
  breakwater: 65 m
  freeing_ports:
    - {side: both, x: [5 m, 60 m], area: 4 m2, non_return: true}
simulation: {duration: 120 s, dt: 0.05 s, integrator: rk4, dofs: [heave, roll, pitch], wave_ramp: 20 s}
output: {every: 0.25 s}
