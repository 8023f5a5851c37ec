#!/usr/bin/env bash
# The main job: install what is missing, build in Release, and run the pipeline on the bundled Nexus
# planform: lifting-line fit and sweeps, trims, the open-loop fidelity map, and the thesis's three
# closed-loop simulations. Output goes to out/nexus/ (override with AEROBAT_OUT).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

bash "$AEROBAT_ROOT/tools/install-deps.sh"
configure_and_build build -DCMAKE_BUILD_TYPE=Release

out="${AEROBAT_OUT:-$AEROBAT_ROOT/out/nexus}"
mkdir -p "$out"
cli="$AEROBAT_ROOT/build/aerobat"
planform="$AEROBAT_ROOT/planforms/nexus.yaml"

"$cli" fit "$planform" -o "$out/coefficients.yaml"
"$cli" sweep "$planform" --alpha 0:90:1 -o "$out/sweep.csv"
"$cli" sweep "$planform" --alpha 0:90:10 --stations -o "$out/stations.csv"
"$cli" trim "$planform" --coefficients "$out/coefficients.yaml" --speed 0:12:0.5 -o "$out/trim.csv"
"$cli" forces "$planform" --coefficients "$out/coefficients.yaml" -o "$out/forces.csv"
for scenario in helix_coordinated hover_to_hover_beta four_point_hover_beta; do
  "$cli" simulate "$AEROBAT_ROOT/data/scenarios/$scenario.yaml" -o "$out/$scenario.csv"
done
# The coordinated rule cannot hold a hover (the thesis's fig. 5-6 finding): this run diverges, and
# 'simulate' says so with exit status 1, which is the expected result here.
status=0
"$cli" simulate "$AEROBAT_ROOT/data/scenarios/hover_to_hover_coordinated.yaml" -o "$out/hover_to_hover_coordinated.csv" || status=$?
if [ "$status" -ne 1 ]; then echo "main: hover_to_hover_coordinated: unexpected exit status $status" >&2; exit 1; fi
echo "main: results in $out"
