# The S175 container ship's hull girder as an elastic beam: the loads of s175_loads.yaml with a
# Timoshenko beam (`loads: elastic:`). `seaway modes` gives its natural modes, dry and wet (the
# panel method's added mass at omega -> infinity and the waterplane's restoring); `seaway run`
# records the modes driven by the loads at the stations (elastic_*_m) and the bending moment
# with them (load_<x>m_My_total_kNm, _Mz_total_kNm) in irregular head seas, where the
# body-nonlinear pressure's sum frequencies reach the 2-node mode. The stiffness is not the
# S175's (it has none published with its lines): that of a steel girder of this size, I = 33 m4
# vertically and 67 m4 horizontally (E = 210 GPa), shear areas 0.6 and 1.0 m2 (G = 81 GPa),
# each section's radius of gyration about the neutral axis 5 m; structural damping 1 %.
name: s175_elastic
ship:
  hull: {generate: "s175:15.4", panels: 800}
  kg: 9.55 m
  gyradius: [8.33 m, 42 m, 42 m]
  speed: 0 kn
waves: {type: irregular, spectrum: jonswap, hs: 4 m, tp: 9 s, heading: 180 deg, components: 100}
hydrodynamics:
  level: body-nonlinear-fk
  radiation: {bem: {omega_min: 0.2 rad/s, omega_max: 1.4 rad/s, count: 25}}
loads:
  time_series: true
  elastic:
    stiffness: [[0 m, 7.0e12, 4.9e10, 1.4e13, 8.1e10]]
    modes: 1
    damping: 0.01
    rotary_radius: 5 m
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
output: {every: 0.05 s}
