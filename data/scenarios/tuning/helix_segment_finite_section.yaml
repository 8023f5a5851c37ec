# Tuning set (docs/tuning.md), training: a forward-flight segment, the first 6 s of a helix like
# helix_coordinated.yaml's, tracked with the coordinated rule on the finite-section plant (the
# controller's simple model is not the plant, so the gains trade tracking against robustness).
scenario: helix_segment_finite_section
planform: ../../../planforms/nexus.yaml
plant: finite_section
lookup: coordinated
trajectory:
  type: helix
  centre_m: [0, 0, -10]
  radius_m: 5.0
  rate_radps: 0.8
  climb_mps: 0.3
  duration_s: 6
simulation:
  dt_s: 0.001
  initial_offset_m: [0.3, -0.2, 0.1]
  transient_s: 3
