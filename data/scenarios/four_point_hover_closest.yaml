# Thesis sec. 8.2: the four-point hover of four_point_hover_beta.yaml with the optimisation-based
# `closest` look-up rule (docs/control.md, section 14): the feasible attitude nearest the nose-up hover
# attitude at the trajectory's heading beta. Not part of tools/pipeline.sh.
# Run: build/aerobat simulate data/scenarios/four_point_hover_closest.yaml
scenario: four_point_hover_closest
planform: ../../planforms/nexus.yaml
plant: simple
lookup: closest
trajectory:
  type: four_point_hover
  first_m: [0, 0, -5]
  side_m: 4.0
  transition_s: 5.0
simulation:
  dt_s: 0.001
  initial_offset_m: [0.2, 0.1, -0.1]
  transient_s: 5
