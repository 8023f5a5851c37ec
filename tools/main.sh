#!/usr/bin/env bash
# The main job: install what is missing, build in Release, and run the pipeline on the bundled Nexus
# planform. Output goes to out/nexus/ (override with AEROBAT_OUT).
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
echo "main: results in $out"
