# Tuning set (docs/tuning.md), training: recovery to a hover from a large initial error (1.0 m, 0.6 m/s
# and 27 deg off the reference) with the comparison's sensor noise (docs/campaigns.md, option "noise"),
# on the simple plant. It charges a tuning for gains that track the clean segments well but lose the
# aircraft from the errors and noise the Monte Carlo draws. 8 s.
scenario: hover_recovery_noise
planform: ../../../planforms/nexus.yaml
plant: simple
lookup: beta_coordinated
trajectory:
  type: waypoints
  waypoints:
    - p_m: [0, 0, -5]
      hold_s: 8.0
estimator:
  position_m: 0.01
  velocity_mps: 0.05
  attitude_deg: 0.5
  rate_radps: 0.02
  seed: 3
simulation:
  dt_s: 0.001
  initial_offset_m: [0.8, -0.5, 0.4]
  initial_velocity_mps: [0.5, 0.0, -0.3]
  initial_attitude_deg: [20, -15, 10]
  transient_s: 4
