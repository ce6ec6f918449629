# Water trapped on deck: a low-freeboard box barge (60 x 12 m, draft 3 m, depth 4 m) with a
# 1.2 m bulwark and 0.08 m of water on deck (58 m3) at the start, in regular beam seas; body-nonlinear
# Froude-Krylov and restoring. The water's free surface takes away about 4 m of the 1.5 m GM
# while the deck is wet across (rho i_t / displacement), so the barge lists until the water has
# run to the low side. With the freeing ports (flaps: water out only) it drains in about a
# minute and rolls about upright; without them (`--set "green_water.freeing_ports=[]"`) it
# holds a list of about 4 deg (0.15 m of water capsizes it).
name: box_barge_trapped_water
ship:
  hull: {generate: "box:60,12,3,4", panels: 1500}
  kg: 4.0 m
  gyradius: [4.2 m, 17 m, 17 m]
  initial: {roll: 1 deg}
waves: {type: regular, height: 1.5 m, period: 11 s, heading: 90 deg}
hydrodynamics:
  level: body-nonlinear-fk
  added_mass: {diagonal: [1e5, 6e5, 2e6, 2e6, 5e8, 5e8]}
  damping: {diagonal: [0, 2e5, 4e5, 0, 5e7, 5e7]}
damping:
  roll: {linear: 0.05 critical}
green_water:
  grid: [60, 12]
  bulwark: 1.2 m
  initial_depth: 0.08 m
  freeing_ports:
    - {side: both, x: [-25 m, 25 m], area: 3 m2, non_return: true}
simulation: {duration: 200 s, dt: 0.05 s, integrator: rk4, dofs: [sway, heave, roll], wave_ramp: 20 s}
output: {every: 0.25 s}
