# A roll gyrostabiliser on the 45 ft boat of boat45_beam_seas_fins.yaml (same hull, mass,
# waves and damping; no fins): a flywheel of 9 kN m s spinning about the vertical (a marine
# unit of that size: 9.5 kg m2 at 9,000 rpm) in a gimbal precessing athwartships, after Perez &
# Steinmann (2009). The precession has a centring spring tuned to the boat's 5.0 s roll
# period and a damper B_p = 900 N m s/rad: at the roll resonance the precession is h / B_p,
# about 10 times the roll, and the roll sees the damping h^2 / B_p = 89 kN m s, about a third
# of its critical; stops at 70 deg. Theory and the linear check:
# core/include/seaway/devices/gyrostabiliser.h, tests/core/devices/gyrostabiliser_test.cpp.
# Compare with --set devices=[] (no gyro): with --stats-from 100, RMS roll 2.79 deg against
# 8.98 deg without it, the precession reaching 62 deg. An active law on the precession would write
# gyro.torque (control: torque on the device, a law in `control`).
name: boat45_beam_seas_gyro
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
devices:
  - type: gyrostabiliser
    name: gyro
    position: [-1 m, 0 m, 0.2 m]
    spin_inertia: 9.5        # kg m2
    spin_rate: 9000 rpm      # h = 8.95 kN m s
    gimbal_inertia: 180      # kg m2 about the precession axis
    stiffness: 284           # N m/rad: I_p (2 pi / 5.0 s)^2
    damping: 900             # N m s/rad
    max_precession: 70 deg
simulation:
  duration: 600 s
  dt: 0.02 s
  integrator: rk4
  dofs: [heave, roll, pitch]
  wave_ramp: 20 s
output: {every: 0.1 s}
