# The S175 container ship at zero speed in head seas with a weight curve for its hull-girder
# loads: `seaway loads` gives the still-water shear force and bending moment at the stations,
# `seaway rao --loads FILE.csv` the load RAOs there (axial force, horizontal and vertical
# shear, torsion, vertical and horizontal bending per metre of wave amplitude) from the panel
# method's pressures with the motion RAOs. The weight curve (kg per metre, linear between the
# points) carries the ship's mass (the displacement at 9.5 m, 24,625 t), its centre
# (LCG = LCB = -2.52 m) and its pitch radius of gyration (0.24 L = 42 m, with the sections'
# roll radius 8.33 m), so the loads close past the bow. `seaway run` records the loads at the
# stations in its time series (loads.time_series; body-nonlinear: the pressure on the
# instantaneous hull) with their closure past the bow (load_bow_*).
name: s175_loads
ship:
  hull: {generate: "s175:15.4", panels: 800}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 0 kn
waves: {type: regular, height: 2 m, frequency: 0.6 rad/s, heading: 180 deg}
hydrodynamics:
  level: body-nonlinear-fk
  radiation: {bem: {omega_min: 0.2 rad/s, omega_max: 1.4 rad/s, count: 25}}
loads:
  time_series: true
  stations: [-70 m, -52.5 m, -35 m, -17.5 m, 0 m, 17.5 m, 35 m, 52.5 m, 70 m]
  neutral_axis: -2.6 m
  weight_curve:
    roll_radius: 8.33 m
    points:
      - [-87.5 m, 42090]
      - [-65.625 m, 112910]
      - [-43.75 m, 162630]
      - [-21.875 m, 191250]
      - [0 m, 198760]
      - [21.875 m, 185160]
      - [43.75 m, 150460]
      - [65.625 m, 94650]
      - [87.5 m, 17730]
simulation: {duration: 300 s, dt: 0.05 s, integrator: rk4, wave_ramp: 30 s}
output: {every: 0.1 s}
