#!/usr/bin/env bash
# The peer comparison of issue 19 and docs/performance.md ("Start-up and the whole-process sweep against
# MachUpX"): the same 91-angle sweep of a flat rectangular AR 6 wing with the pi sin 2a section law at 80
# stations, as a whole process, aerobat against MachUpX, in pairs (one of each, alternating), and the
# median of each with their ratio. Not part of the build or the tests; MachUpX is not a dependency.
#
#   MACHUP_DIR=/tmp/machup bash bench/compare_machupx.sh [PAIRS] [STATIONS] [BUILD_DIR]
#
# MACHUP_DIR must hold machupX/ and airfoil_db/ from snapshots of usuaero/MachUpX and
# usuaero/AirfoilDatabase (`git archive HEAD machupX | tar x` and the same for airfoil_db) and stubs/stl.py
# containing `mesh = None`; numpy, scipy and matplotlib are Debian's python3-numpy, python3-scipy and
# python3-matplotlib. Defaults: 5 pairs, 80 stations (MachUpX: 40 horseshoes per semispan), build/.
# The peer builds its scene once and sets each angle's state, as a MachUpX user sweeps
# (tools/cross_check/machupx_sweep.py); MACHUPX_SCENE_PER_ANGLE=1 in the environment rebuilds it at
# every angle, as the script did before 2026-12-21's third pass (docs/performance.md), 2.5x slower.
set -euo pipefail
export LC_ALL=C  # EPOCHREALTIME's and printf's decimal point is the locale's; bc reads only '.'
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
pairs="${1:-5}"
stations="${2:-80}"
build="${3:-build}"
aerobat="$root/$build/aerobat"
[ -x "$aerobat" ] || { echo "compare_machupx: $aerobat not built (cmake --build $build --target aerobat_cli)" >&2; exit 2; }
[ -d "${MACHUP_DIR:-/tmp/machup}/machupX" ] || { echo "compare_machupx: no machupX/ in MACHUP_DIR=${MACHUP_DIR:-/tmp/machup}" >&2; exit 2; }
[ $((stations % 2)) -eq 0 ] || { echo "compare_machupx: STATIONS must be even (MachUpX takes half per semispan), got $stations" >&2; exit 2; }

scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
# Bash's own clock (no process of its own on either side of the command, as `date` would be).
seconds() { local t0 t1; t0=$EPOCHREALTIME; "$@" >/dev/null 2>"$scratch/stderr"; t1=$EPOCHREALTIME; echo "$t1 - $t0" | bc -l; }
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }

: >"$scratch/aerobat.txt"
: >"$scratch/machupx.txt"
for ((i = 1; i <= pairs; ++i)); do
  seconds "$aerobat" sweep "$root/planforms/rectangular_ar6.yaml" --section-law flat_plate --plate horizontal \
    -n "$stations" --alpha 0:90:1 -o "$scratch/aerobat.csv" >>"$scratch/aerobat.txt"
  seconds /usr/bin/python3 "$root/tools/cross_check/machupx_sweep.py" $((stations / 2)) 0 90 1 >>"$scratch/machupx.txt"
done
/usr/bin/python3 "$root/tools/cross_check/machupx_sweep.py" $((stations / 2)) 0 90 1 2>&1 >/dev/null | tail -n 1
a=$(median <"$scratch/aerobat.txt")
m=$(median <"$scratch/machupx.txt")
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
printf 'aerobat sweep, %d stations, 91 angles, whole process: median %.4f s of %d\n' "$stations" "$a" "$pairs"
printf 'MachUpX, %d per semispan, 91 angles, whole process:   median %.3f s of %d\n' $((stations / 2)) "$m" "$pairs"
printf 'ratio (MachUpX / aerobat): %.0fx\n' "$(echo "$m / $a" | bc -l)"
