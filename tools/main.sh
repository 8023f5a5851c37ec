#!/usr/bin/env bash
# The main job: install what is missing, build in Release, and run the whole pipeline on the bundled
# Nexus planform (tools/pipeline.sh): fit, sweeps, trims, the open-loop fidelity map, the thesis's
# simulations with their browser replays, the closed-loop comparison of model fidelity, a Monte Carlo
# campaign and the report. Intermediate results go to out/nexus/ (override with AEROBAT_OUT), the
# report to reports/nexus/ (override with AEROBAT_REPORT).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

bash "$AEROBAT_ROOT/tools/install-deps.sh"
configure_and_build build -DCMAKE_BUILD_TYPE=Release

out="${AEROBAT_OUT:-out/nexus}"
report="${AEROBAT_REPORT:-reports/nexus}"
bash "$AEROBAT_ROOT/tools/pipeline.sh" build/aerobat "$out" "$report"
echo "main: intermediate results in $out; the report is $report/index.md"
