#!/usr/bin/env bash
# The Nexus pipeline, in the order data flows: fit -> sweeps -> trims and the open-loop fidelity map ->
# the thesis's simulations and their replays -> the closed-loop comparison -> Monte Carlo -> the open
# questions (look-up rules; back-stepping against LQR, tuned alike) -> report.
# Used by tools/main.sh (out/nexus, reports/nexus) and by the report regression test (a scratch folder).
#
#   bash tools/pipeline.sh CLI OUT_DIR REPORT_DIR
#
# Relative paths are taken from the repository root (the script runs there), so that the report's provenance block
# shows commands a reader can paste.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

if [ $# -ne 3 ]; then echo "usage: pipeline.sh CLI OUT_DIR REPORT_DIR" >&2; exit 2; fi
cli="$1"
out="$2"
report="$3"
cd "$AEROBAT_ROOT"
mkdir -p "$out" "$out/montecarlo" "$out/replays"
planform=planforms/nexus.yaml
scenarios=data/scenarios

step() { echo "== $*"; }

step "fit and sweeps"
"$cli" fit "$planform" -o "$out/coefficients.yaml"
"$cli" sweep "$planform" --alpha 0:90:1 -o "$out/sweep.csv"
"$cli" sweep "$planform" --alpha 0:90:10 --stations -o "$out/stations.csv"

step "balance: both Nexus files and the 10 % MAC study variant"
for variant in nexus nexus_thesis_mass nexus_sm10; do
  "$cli" balance "planforms/$variant.yaml" --coefficients "$out/coefficients.yaml" -o "$out/balance_$variant.yaml" >/dev/null
done

step "trims and the open-loop fidelity map"
"$cli" trim "$planform" --coefficients "$out/coefficients.yaml" --speed 0:12:0.5 -o "$out/trim.csv"
"$cli" forces "$planform" --coefficients "$out/coefficients.yaml" -o "$out/forces.csv"

step "the thesis's simulations and their replays"
# Figs. 5-4, 5-5/5-6 (the coordinated hover to hover as the thesis ran it: on the reference, R_v the
# identity at low speed) and 6-2, on the simple plant.
for scenario in helix_coordinated hover_to_hover_coordinated_thesis hover_to_hover_beta four_point_hover_beta; do
  "$cli" simulate "$scenarios/$scenario.yaml" -o "$out/$scenario.csv"
done
# The labelled variant started 5 cm off the reference, with the velocity frame down to 1e-6 m/s: it is
# not completed, and 'simulate' says so with exit status 1, which is the expected result here.
status=0
"$cli" simulate "$scenarios/hover_to_hover_coordinated.yaml" -o "$out/hover_to_hover_coordinated.csv" || status=$?
if [ "$status" -ne 1 ]; then echo "pipeline: hover_to_hover_coordinated: unexpected exit status $status" >&2; exit 1; fi
for scenario in helix_coordinated hover_to_hover_coordinated_thesis hover_to_hover_beta four_point_hover_beta \
  hover_to_hover_coordinated; do
  "$cli" view "$out/$scenario.csv" --planform "$planform" -o "$out/replays/$scenario.html"
done

# The thesis's scenarios (each with its own look-up rule, the coordinated hover to hover both as the
# thesis ran it and with the 5 cm offset) and three with a low attitude weight (k_psi = 0.05).
thesis_scenarios=("$scenarios/helix_coordinated.yaml" "$scenarios/hover_to_hover_coordinated_thesis.yaml"
  "$scenarios/hover_to_hover_beta.yaml" "$scenarios/four_point_hover_beta.yaml")
all_scenarios=("${thesis_scenarios[@]}" "$scenarios/hover_to_hover_coordinated.yaml"
  "$scenarios/helix_coordinated_low_kpsi.yaml" "$scenarios/hover_to_hover_beta_low_kpsi.yaml"
  "$scenarios/four_point_hover_beta_low_kpsi.yaml")

step "closed-loop comparison: 8 scenarios x 4 plants x 2 moment premises x 3 options"
"$cli" compare "${all_scenarios[@]}" --moment net,airframe_unmodelled --option nominal,saturation,noise \
  -o "$out/compare"

step "fidelity campaigns: the critical rate factor, outcome maps, gain scans"
mkdir -p "$out/fidelity"
# eps* on both Nexus files, under the thesis's net-moment premise.
for variant in nexus nexus_thesis_mass; do
  "$cli" critical-rate "${all_scenarios[@]}" --planform "planforms/$variant.yaml" \
    -o "$out/fidelity/critical_$variant" >/dev/null
done
# The conclusion's range: inertia from the printed tensor up to 10 x, CG from the thesis's (66.7 % MAC
# static margin) to 5 % MAC, on the full finite-section plant, both premises.
"$cli" compare "${thesis_scenarios[@]}" --planform planforms/nexus_thesis_mass.yaml --plant finite_section \
  --moment net,airframe_unmodelled --option nominal --inertia-scale 1,2,3,5,7,10 \
  --static-margin 0.05,0.1,0.2,0.3,0.4,0.5,0.667 --no-logs -o "$out/fidelity/map" >/dev/null
# Gain margins, one parameter at a time, on the simple and the full finite-section plant (nexus.yaml).
for scan in "angular-acceleration-gain 0.25,0.5,1,2,4" "k-psi-scale 0.316,0.562,1,1.78,3.16" \
  "c-psi-scale 0.316,0.562,1,1.78,3.16"; do
  set -- $scan
  "$cli" compare "${thesis_scenarios[@]}" --plant simple,finite_section --moment net --option nominal \
    "--$1" "$2" --no-logs -o "$out/fidelity/gains_$1" >/dev/null
done

step "Monte Carlo: two campaigns of 200 runs of 20 s of the four-point hover"
# Robustness: moderate initial errors with plant-parameter errors and sensor noise (the defaults).
"$cli" montecarlo "$scenarios/four_point_hover_beta.yaml" -n 200 --seed 1 --duration-s 20 \
  -o "$out/montecarlo/robustness.csv"
# Domain of attraction: large initial errors only, on the nominal plant with a perfect estimator.
"$cli" montecarlo "$scenarios/four_point_hover_beta.yaml" -n 200 --seed 2 --duration-s 20 \
  --position-error-m 3 --velocity-error-mps 3 --attitude-error-deg 90 \
  --k-error-percent 0 --mass-error-percent 0 --inertia-error-percent 0 --no-noise \
  -o "$out/montecarlo/domain_of_attraction.csv"

step "section laws in closed loop: the thesis scenarios with the measured flat plate (docs/section-laws.md)"
bash tools/section_law_study.sh "$cli" "$out/section_laws" >/dev/null

step "the thesis's open questions (sec. 8.2): four look-up rules; back-stepping and LQR, tuned alike"
answers="$out/answers"
mkdir -p "$answers/tuning" "$answers/controllers" "$answers/montecarlo"
# The four rules on the thesis's scenarios, on the simple and the finite-section plant.
"$cli" compare "${thesis_scenarios[@]}" --lookup coordinated,beta_coordinated,closest,blended \
  --plant simple,finite_section --moment net --option nominal --no-logs -o "$answers/lookups" >/dev/null
# One tuning per law on the same training set and cost (docs/tuning.md), from a fresh journal (a journal
# left by another build would replay its costs); then both on the held-out segments and the thesis's
# scenarios, every plant, nominal and with sensor noise, and one Monte Carlo campaign each (seeded alike).
tuning=(data/scenarios/tuning/hover_step_beta.yaml data/scenarios/tuning/helix_segment_finite_section.yaml
  data/scenarios/tuning/hover_recovery_noise.yaml)
held_out=(data/scenarios/tuning/hover_turn_beta_held_out.yaml data/scenarios/tuning/helix_fast_held_out.yaml
  "${thesis_scenarios[@]}")
for law in backstepping lqr; do
  rm -f "$answers/tuning/$law.yaml.journal"
  "$cli" tune "${tuning[@]}" --controller "$law" --budget 120 -o "$answers/tuning/$law.yaml" >/dev/null
  "$cli" compare "${held_out[@]}" --gains "$answers/tuning/$law.yaml" --moment net --option nominal,noise \
    --no-logs -o "$answers/controllers/$law" >/dev/null
  "$cli" montecarlo "$scenarios/four_point_hover_beta.yaml" --gains "$answers/tuning/$law.yaml" -n 100 --seed 4 \
    --duration-s 20 --position-error-m 2 --velocity-error-mps 2 --attitude-error-deg 60 \
    -o "$answers/montecarlo/$law.csv" >/dev/null
done

step "report"
"$cli" report --planform "$planform" --coefficients "$out/coefficients.yaml" --forces "$out/forces.csv" \
  --compare "$out/compare" --montecarlo "$out/montecarlo" --fidelity "$out/fidelity" \
  --section-laws "$out/section_laws" --answers "$answers" --balance planforms/nexus.yaml \
  --balance planforms/nexus_thesis_mass.yaml --balance planforms/nexus_sm10.yaml --name nexus -o "$report"
