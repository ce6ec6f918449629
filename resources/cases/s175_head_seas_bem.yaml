# S175 at zero speed in small regular head seas with frequency-dependent radiation from the
# panel method (impulse-response memory, A_inf, linear scattering) at the body-linear level:
# the time-domain check of the frequency-domain RAOs (`seaway rao` on this case gives them).
name: s175_head_seas_bem
ship:
  hull: {generate: "s175:15.4", panels: 800}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 0 kn
waves: {type: regular, height: 0.2 m, frequency: 0.6 rad/s, heading: 180 deg}
hydrodynamics:
  level: body-linear
  radiation: {bem: {omega_max: 2.0 rad/s, count: 40}}
simulation: {duration: 300 s, dt: 0.05 s, integrator: rk4, dofs: [heave, pitch], wave_ramp: 30 s}
output: {every: 0.1 s}
