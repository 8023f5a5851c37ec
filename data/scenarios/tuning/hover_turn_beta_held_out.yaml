# Tuning set (docs/tuning.md), held out: a hover segment unlike the training one, a 3 m move north-east
# and down with beta turning 90 deg, on the finite-section plant. 8 s.
scenario: hover_turn_beta_held_out
planform: ../../../planforms/nexus.yaml
plant: finite_section
lookup: beta_coordinated
trajectory:
  type: waypoints
  waypoints:
    - p_m: [0, 0, -5]
      hold_s: 1.0
      transition_s: 3.0
    - p_m: [2, 2, -4]
      beta_deg: 90
      hold_s: 4.0
simulation:
  dt_s: 0.001
  initial_offset_m: [-0.1, 0.2, 0.1]
  transient_s: 3
