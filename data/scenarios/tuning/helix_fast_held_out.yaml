# Tuning set (docs/tuning.md), held out: forward flight faster and tighter than the training helix,
# 6 m/s on a 6 m radius, descending, on the simple plant. 8 s.
scenario: helix_fast_held_out
planform: ../../../planforms/nexus.yaml
plant: simple
lookup: coordinated
trajectory:
  type: helix
  centre_m: [0, 0, -15]
  radius_m: 6.0
  rate_radps: -1.0
  climb_mps: -0.3
  duration_s: 8
simulation:
  dt_s: 0.001
  initial_offset_m: [0.2, 0.2, -0.2]
  transient_s: 3
