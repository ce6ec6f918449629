# How much a passive U-tube tank buys the S175 (../cases/s175_operability.yaml; with the tank
# ../cases/s175_operability_tank.yaml) in the frequency domain: 3 speeds x 7 headings x 9
# zero-crossing periods of a screening grid (screening_grid_scatter.csv: equal weights, not a
# climate).
# The limits are this example's, not a standard's set: RMS roll 4 deg; at the bridge O'Hanlon
# and McCauley's motion sickness incidence 10 % in two hours, ISO 2631-1's dose value 30 m/s^1.5
# over four hours, and one tipping interruption a minute for a tipping coefficient l/h of 0.25.
#   seaway assess resources/assessments/s175_operability_assessment.yaml --polar
cases: {bare: ../cases/s175_operability.yaml, tank: ../cases/s175_operability_tank.yaml}
scatter: screening_grid_scatter.csv
speeds: [0 kn, 10 kn, 20 kn]
headings: {from: 0 deg, to: 180 deg, count: 7}
points: {bridge: [-70 m, 0 m, 22 m]}
criteria:
  roll_deg: 4
  bridge_msi_pct: 10
  bridge_msdv: {limit: 30, hours: 4}
  bridge_mii_per_min: {limit: 1, tipping: 0.25}
