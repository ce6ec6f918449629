# The S175 of s175_head_seas_bem.yaml in 25 m of water (9.5 m draft, k h 0.8-1.8 for these
# waves): the panel method uses the finite-depth Green function and the waves their
# finite-depth kinematics. `seaway rao` on both cases shows the effect of the bottom: at
# 0.6 rad/s the wave is 131 m long here against 171 m in deep water, and the heave RAO 0.18 m/m
# against 0.60 (pitch 0.52 against 0.87 deg/m).
name: s175_head_seas_shallow_water
ship:
  hull: {generate: "s175:15.4", panels: 800}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 0 kn
waves: {type: regular, height: 0.2 m, frequency: 0.6 rad/s, heading: 180 deg, depth: 25 m}
hydrodynamics:
  level: body-linear
  radiation: {bem: {omega_max: 2.0 rad/s, count: 40}}
simulation: {duration: 300 s, dt: 0.05 s, integrator: rk4, dofs: [heave, pitch], wave_ramp: 30 s}
output: {every: 0.1 s}
