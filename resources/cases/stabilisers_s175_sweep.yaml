# The five roll stabiliser variants of stabilisers_s175_fins.yaml (the paper's Figures 5-7 in
# spirit): `seaway sweep resources/cases/stabilisers_s175_sweep.yaml` writes one row per mode
# with roll, heading error and appendage angles after the transient, and each metric's
# reduction against the run without fins.
case: stabilisers_s175_fins.yaml
grid:
  control.roll_stabiliser.mode: [no_fins, fixed_fins, active_fins, force_fins, rudder]
baseline: {control.roll_stabiliser.mode: no_fins}
stats_from: 300 s
metrics: [max_abs_roll_deg, rms_roll_deg, heading_error_deg.max_abs, heading_error_deg.rms,
          rudder_deg.max_abs]
