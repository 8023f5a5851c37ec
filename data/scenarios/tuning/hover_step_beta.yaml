# Tuning set (docs/tuning.md), training: a short hover segment of hover_to_hover_beta.yaml. A 2 m
# sideways step between two hovers, rest to rest in 2 s, with the beta-coordinated rule, started off
# the reference so the transient is part of the cost. 6 s on the simple plant.
scenario: hover_step_beta
planform: ../../../planforms/nexus.yaml
plant: simple
lookup: beta_coordinated
trajectory:
  type: waypoints
  waypoints:
    - p_m: [0, 0, -5]
      hold_s: 1.5
      transition_s: 2.0
    - p_m: [2, 0, -5]
      hold_s: 2.5
simulation:
  dt_s: 0.001
  initial_offset_m: [0.2, 0.1, -0.1]
  transient_s: 2
