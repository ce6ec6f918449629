# The time domain's check of the S175's stabilisers in three conditions that matter (beam and
# quartering seas at speed), with the active fins the frequency domain cannot take: the
# nonlinear simulation of each variant, 4 seeds of 1,800 s after 100 s, the same criteria as
# s175_operability_assessment.yaml; the frequency domain's value beside each where it can.
#   seaway assess resources/assessments/s175_operability_time.yaml --time --jobs 2
cases:
  bare: ../cases/s175_operability.yaml
  tank: ../cases/s175_operability_tank.yaml
  fins: ../cases/s175_operability_fins.yaml
conditions:
  - {speed: 10 kn, heading: 90 deg, hs: 3 m, tz: 9 s}
  - {speed: 10 kn, heading: 60 deg, hs: 4 m, tz: 10 s}
  - {speed: 20 kn, heading: 120 deg, hs: 3 m, tz: 8 s}
seeds: 4
duration: 1800 s
transient: 100 s
points: {bridge: [-70 m, 0 m, 22 m]}
criteria:
  roll_deg: 4
  bridge_msi_pct: 10
  bridge_msdv: {limit: 30, hours: 4}
  bridge_mii_per_min: {limit: 1, tipping: 0.25}
