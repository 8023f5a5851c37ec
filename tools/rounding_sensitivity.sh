#!/usr/bin/env bash
# Which closed-loop runs does a rounding-level change decide? (issue 19; docs/performance.md, "Runs the
# last bit decides"). Flies each scenario on each plant twice, as written and with its initial position
# moved by EPS metres along x (added to the scenario's simulation.initial_offset_m, or set), and prints
# the runs whose outcome line differs. EPS = 1e-12 m is a few thousand ulps of a 5 m position and far
# below anything physical: a run that moves under it is decided by the arithmetic's last bits, so a
# change of rounding order (a faster kernel, another compiler) may move it too.
#
#   bash tools/rounding_sensitivity.sh [AEROBAT] [EPS] [SCENARIO...]
#
# Defaults: build/aerobat, 1e-12, every data/scenarios/*.yaml. Prints one line per run that moved
# ("scenario plant | as written | moved"), then the count. Writes only to a temporary folder.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
aerobat="${1:-$root/build/aerobat}"
eps="${2:-1e-12}"
shift $(($# > 2 ? 2 : $#))
scenarios=("$@")
[ ${#scenarios[@]} -gt 0 ] || scenarios=("$root"/data/scenarios/*.yaml)
[ -x "$aerobat" ] || { echo "rounding_sensitivity: $aerobat is not an executable" >&2; exit 2; }
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT

# A copy of scenario $1 at $2 with the initial position moved by $3 m along x; relative paths made absolute.
perturbed_copy() {
  /usr/bin/python3 - "$1" "$2" "$3" <<'EOF'
import os, re, sys
src, dst, eps = sys.argv[1], sys.argv[2], float(sys.argv[3])
here = os.path.dirname(os.path.abspath(src))
text = open(src).read()
text = re.sub(r'^(planform:\s*)(\S+)', lambda m: m.group(1) + os.path.normpath(os.path.join(here, m.group(2))),
              text, flags=re.M)
m = re.search(r'^(\s+initial_offset_m:\s*\[)([^,\]]+)(.*)$', text, flags=re.M)
if m:
    text = text[:m.start()] + m.group(1) + repr(float(m.group(2)) + eps) + m.group(3) + text[m.end():]
elif eps != 0.0:
    m = re.search(r'^simulation:[ \t]*$', text, flags=re.M)
    if not m:
        sys.exit(f"rounding_sensitivity: {src} has no 'simulation:' block to put initial_offset_m in")
    text = text[:m.end()] + f"\n  initial_offset_m: [{eps!r}, 0, 0]" + text[m.end():]
open(dst, "w").write(text)
EOF
}

outcome() {  # $1 scenario file, $2 plant: the summary's outcome line, without the moment premise
  local text rc=0
  text="$("$aerobat" simulate "$1" --plant "$2" --no-log 2>&1)" || rc=$?
  # Exit status 1 with an outcome line is a lost or diverged run (docs/cli.md); anything else is an error.
  if ! grep -q '^outcome: ' <<<"$text" || [ "$rc" -gt 1 ]; then
    echo "rounding_sensitivity: aerobat simulate $(basename "$1") --plant $2 failed (exit $rc):" >&2
    echo "$text" | tail -n 3 >&2
    exit 1
  fi
  sed -n 's/^outcome: //p' <<<"$text" | sed 's/ (moment premise.*//'
}

moved=0
runs=0
for scenario in "${scenarios[@]}"; do
  name="$(basename "$scenario" .yaml)"
  perturbed_copy "$scenario" "$scratch/$name.0.yaml" 0
  perturbed_copy "$scenario" "$scratch/$name.eps.yaml" "$eps"
  for plant in simple finite_section finite_section_no_omega finite_section_no_wake; do
    runs=$((runs + 1))
    a="$(outcome "$scratch/$name.0.yaml" "$plant")"
    b="$(outcome "$scratch/$name.eps.yaml" "$plant")"
    if [ "$a" != "$b" ]; then
      moved=$((moved + 1))
      echo "$name $plant | $a | $b"
    fi
  done
done
echo "rounding_sensitivity: $moved of $runs runs moved under an initial offset of $eps m"
