# A 100 m x 20 m x 5 m box barge in regular beam seas, body-linear level (LAMP-1).
name: box_barge_beam_seas
ship:
  hull: {generate: "box:100,20,5,12", panels: 1500}
  kg: 6 m
  gyradius: [7 m, 28 m, 28 m]
waves: {type: regular, height: 2 m, period: 9 s, heading: 90 deg}
hydrodynamics:
  level: body-linear
  added_mass: {diagonal: [1e6, 5e6, 1.5e7, 3e7, 1e10, 1e10]}
  damping: {diagonal: [0, 1e6, 2e6, 0, 1e9, 1e9]}
damping:
  roll: {linear: 0.05 critical}
simulation: {duration: 300 s, dt: 0.05 s, dofs: [sway, heave, roll, pitch], wave_ramp: 30 s}
