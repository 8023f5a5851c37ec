#!/usr/bin/env bash
# The mutation check (docs/testing.md, "Mutation check"): applies each mutant of tools/mutations.tsv,
# one at a time, to a scratch copy of the repository, rebuilds the tests incrementally in one build
# directory, runs the suite without the golden master (ctest -E CommittedReport) and prints a markdown
# table of which tests kill which mutant. Never touches the tree it is run from.
#
#   bash tools/mutation-check.sh [--only ID[,ID...]] [--list] [--jobs N] [--timeout S] [--out FILE]
#                                [--mutations FILE] [--work DIR] [--first-failure] [--skip-baseline]
#
# Too slow for tools/test.sh (one suite run per mutant): run by hand after changing tests or code.
set -euo pipefail
# shellcheck source=common.sh source-path=SCRIPTDIR
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

usage() {
  cat <<'EOF'
usage: bash tools/mutation-check.sh [options]
  --only ID[,ID...]   run only these mutants (ids of the list)
  --list              print the list (id, file, description, equivalent) and exit
  --jobs N            parallel build and ctest jobs (default: AEROBAT_JOBS or nproc)
  --timeout S         ctest's per-test timeout in seconds (default 300)
  --out FILE          also write the markdown table to FILE
  --mutations FILE    the mutant list (default tools/mutations.tsv)
  --work DIR          keep the scratch copy and its build in DIR (reused by the next run: faster);
                      default: a temporary directory removed at the end
  --first-failure     stop each mutant's suite at its first failing test (faster; names one killer)
  --skip-baseline     do not run the unmutated suite first (its failures are then not subtracted)
EOF
}

only="" list_only=0 jobs="$AEROBAT_JOBS" timeout_s=300 out_file="" work_dir="" first_failure=0 baseline=1
mutations="$AEROBAT_ROOT/tools/mutations.tsv"
while [ $# -gt 0 ]; do
  case "$1" in
    --only) only="${2:?--only needs ids}"; shift 2 ;;
    --list) list_only=1; shift ;;
    --jobs) jobs="${2:?--jobs needs a number}"; shift 2 ;;
    --timeout) timeout_s="${2:?--timeout needs seconds}"; shift 2 ;;
    --out) out_file="${2:?--out needs a file}"; shift 2 ;;
    --mutations) mutations="${2:?--mutations needs a file}"; shift 2 ;;
    --work) work_dir="${2:?--work needs a directory}"; shift 2 ;;
    --first-failure) first_failure=1; shift ;;
    --skip-baseline) baseline=0; shift ;;
    -h|--help) usage; exit 0 ;;
    *) echo "mutation-check: unknown option '$1'" >&2; usage >&2; exit 2 ;;
  esac
done
[[ "$jobs" =~ ^[1-9][0-9]*$ ]] || { echo "mutation-check: --jobs must be a positive integer, got '$jobs'" >&2; exit 2; }
[[ "$timeout_s" =~ ^[1-9][0-9]*$ ]] || { echo "mutation-check: --timeout must be a positive integer, got '$timeout_s'" >&2; exit 2; }
[ -f "$mutations" ] || { echo "mutation-check: no mutant list at $mutations" >&2; exit 2; }

# --- The list: id <TAB> file <TAB> original <TAB> replacement <TAB> description [<TAB> equivalent] ----
ids=() files=() originals=() replacements=() descriptions=() equivalents=()
line_no=0
while IFS= read -r line || [ -n "$line" ]; do
  line_no=$((line_no + 1))
  [[ -z "$line" || "$line" == \#* ]] && continue
  IFS=$'\t' read -r -a f <<< "$line"
  if [ "${#f[@]}" -lt 5 ] || [ "${#f[@]}" -gt 6 ]; then
    echo "mutation-check: $mutations:$line_no: expected 5 or 6 tab-separated fields, got ${#f[@]}" >&2
    exit 2
  fi
  for existing in "${ids[@]}"; do
    [ "$existing" != "${f[0]}" ] || { echo "mutation-check: $mutations:$line_no: duplicate id ${f[0]}" >&2; exit 2; }
  done
  ids+=("${f[0]}") files+=("${f[1]}") originals+=("${f[2]}") replacements+=("${f[3]}") descriptions+=("${f[4]}")
  equivalents+=("${f[5]:-}")
done < "$mutations"

if [ "$list_only" -eq 1 ]; then
  for i in "${!ids[@]}"; do
    printf '%s\t%s\t%s%s\n' "${ids[$i]}" "${files[$i]}" "${descriptions[$i]}" \
      "${equivalents[$i]:+	(equivalent: ${equivalents[$i]})}"
  done
  exit 0
fi

selected=()
if [ -n "$only" ]; then
  IFS=',' read -r -a wanted <<< "$only"
  for w in "${wanted[@]}"; do
    found=""
    for i in "${!ids[@]}"; do [ "${ids[$i]}" = "$w" ] && found="$i"; done
    [ -n "$found" ] || { echo "mutation-check: no mutant '$w' in $mutations" >&2; exit 2; }
    selected+=("$found")
  done
else
  selected=("${!ids[@]}")
fi

# --- The scratch copy --------------------------------------------------------------------------------
keep_work=1
if [ -z "$work_dir" ]; then
  work_dir="$(mktemp -d "${TMPDIR:-/tmp}/aerobat-mutation.XXXXXX")"
  keep_work=0
fi
mkdir -p "$work_dir"
work_dir="$(cd "$work_dir" && pwd)"
case "$work_dir/" in
  "$AEROBAT_ROOT/"*) echo "mutation-check: --work must lie outside the repository ($AEROBAT_ROOT)" >&2; exit 2 ;;
esac
# The build folder inside the copy, as build/ in a checkout: with CCACHE_BASEDIR the compiler sees the
# same relative paths as in the user's own build, so ccache serves the unmutated objects from there.
src="$work_dir/src" build="$work_dir/src/build" logs="$work_dir/logs"
mkdir -p "$src" "$logs"

child=""          # the running build or ctest (its own process group), for the signal handler
mutated=""        # the file a mutant is applied to, until it is restored
backup="$work_dir/original.backup"

restore() {
  if [ -n "$mutated" ]; then
    cp "$backup" "$src/$mutated"  # a new mtime: the next build recompiles the original
    if ! cmp -s "$backup" "$src/$mutated"; then
      echo "mutation-check: could not restore $mutated" >&2
      exit 3
    fi
    mutated=""
  fi
}
cleanup() {
  local status=$?
  if [ -n "$child" ]; then kill -TERM -- "-$child" 2>/dev/null || true; wait "$child" 2>/dev/null || true; fi
  restore || true
  if [ "$keep_work" -eq 0 ]; then rm -rf "$work_dir"; else echo "mutation-check: scratch copy kept in $work_dir" >&2; fi
  exit "$status"
}
trap cleanup EXIT
trap 'echo "mutation-check: interrupted" >&2; exit 130' INT TERM HUP

# Runs a command in its own process group and waits for it, so that a signal to this script stops it.
run_child() {
  setsid "$@" &
  child=$!
  local status=0
  wait "$child" || status=$?
  child=""
  return "$status"
}

# Tracked and untracked-but-not-ignored files of the working tree, as they are now (mtimes kept, so that
# a reused build recompiles only what changed). The viewer's npm packages are git-ignored: linked in.
(cd "$AEROBAT_ROOT" && git ls-files -z --cached --others --exclude-standard |
  while IFS= read -r -d '' p; do [ -e "$p" ] && printf '%s\0' "$p"; done |
  tar --null -T - -cf -) | tar -x -C "$src"
# A reused --work copy may hold objects of a mutant whose run was interrupted before the restored build,
# and the copy above gives the restored file its old mtime back: touch every file of the list, so that
# make recompiles them (from ccache: the same text, a hit).
for f in "${files[@]}"; do if [ -f "$src/$f" ]; then touch "$src/$f"; fi; done
if [ -d "$AEROBAT_ROOT/tools/viewer/node_modules" ] && [ ! -e "$src/tools/viewer/node_modules" ]; then
  ln -s "$AEROBAT_ROOT/tools/viewer/node_modules" "$src/tools/viewer/node_modules"
fi

# The replay's page files: the copy's own tools/viewer (where io::find_data_directory also looks for a
# build-tree binary), named so that an AEROBAT_VIEWER_DIR in the caller's environment cannot point elsewhere.
export AEROBAT_VIEWER_DIR="$src/tools/viewer"
export CCACHE_BASEDIR="$work_dir"  # the relative paths, not this value, enter the hash
launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
run_child cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DAEROBAT_BUILD_BENCHMARKS=OFF "${launcher[@]}" \
  > "$logs/configure.log" 2>&1 || { cat "$logs/configure.log" >&2; exit 3; }

build_tests() { run_child cmake --build "$build" -j "$jobs" --target aerobat_tests aerobat_cli > "$1" 2>&1; }

# Runs the suite without the golden master; writes the names of the failed tests, one a line, to $2.
# (Not in a command substitution: a signal must reach this shell's trap while the suite runs.)
# An optional third argument restricts the run to the tests whose names match that regular expression.
run_suite() {
  local log="$1" failed="$2" stop=() only=()
  [ "$first_failure" -eq 1 ] && stop=(--stop-on-failure)
  [ -n "${3:-}" ] && only=(-R "$3")
  rm -f "$build/Testing/Temporary/LastTestsFailed.log"
  : > "$failed"
  run_child ctest --test-dir "$build" -E '^CommittedReport' "${only[@]}" -j "$jobs" --timeout "$timeout_s" "${stop[@]}" \
    > "$log" 2>&1 || true
  if [ -f "$build/Testing/Temporary/LastTestsFailed.log" ]; then
    sed 's/^[0-9]*://' "$build/Testing/Temporary/LastTestsFailed.log" > "$failed"
  elif ! grep -q "tests passed" "$log"; then
    echo "mutation-check: ctest gave no result (see $log)" >&2
    exit 3
  fi
}

# The test suites that exercise a stage, tried first with --first-failure (a speed-up only: a mutant they
# do not kill is run against the whole suite).
focus_of() {
  case "$1" in
    src/aero/*)
      echo 'LiftingLine|Newton|Thesis|Fit|Fourier|Regularised|NexusConstants|KnownAnswer|Coefficients|Elliptic|SinTwoAlpha|MultiSurface|CliTest' ;;
    src/dynamics/*|include/aerobat/dynamics/*|include/aerobat/control/force_model.h)
      echo 'StripMoment|ForceModel|Trim|Balance|RigidBody|Vehicle|Propeller|Dynamics|FiniteSection|SimpleModel|Slipstream|Backstepping|Lookup|OutputErrorModel' ;;
    src/control/*|include/aerobat/control/*|include/aerobat/math/*)
      echo 'So3|Taylor|Lookup|Backstepping|ClosedLoop|ForceModel|Trajectory' ;;
    src/identification/*) echo 'Identification|EquationError|OutputError|CliCommand|FlightLog' ;;
    src/simulation/*) echo 'ParallelFor|MonteCarlo|Compare|Campaign|Harness|CriticalRate|ClosedLoop' ;;
    *) echo '.' ;;
  esac
}

echo "mutation-check: scratch copy $src, build $build" >&2
start=$SECONDS
if ! build_tests "$logs/build-baseline.log"; then
  echo "mutation-check: the unmutated tree does not build (see $logs/build-baseline.log):" >&2
  grep -m5 'error' "$logs/build-baseline.log" >&2 || tail -20 "$logs/build-baseline.log" >&2
  exit 3
fi
baseline_failures=""
if [ "$baseline" -eq 1 ]; then
  echo "mutation-check: baseline suite (unmutated)..." >&2
  run_suite "$logs/ctest-baseline.log" "$logs/failed-baseline.txt"
  baseline_failures="$(cat "$logs/failed-baseline.txt")"
  if [ -n "$baseline_failures" ]; then
    echo "mutation-check: WARNING: tests failing without any mutant (not counted as killers):" >&2
    printf '  %s\n' "${baseline_failures//$'\n'/$'\n'  }" >&2
  fi
  echo "mutation-check: baseline took $((SECONDS - start)) s" >&2
fi

# --- The mutants ---------------------------------------------------------------------------------------
md_escape() { local s="${1//|/\\|}"; printf '%s' "${s//$'\n'/ }"; }
rows=()
killed=0 survived=0 compiler=0 stale=0 equivalent=0
for i in "${selected[@]}"; do
  id="${ids[$i]}" file="${files[$i]}" original="${originals[$i]}" replacement="${replacements[$i]}"
  equiv="${equivalents[$i]}"
  t0=$SECONDS
  result="" killers=""
  if [ ! -f "$src/$file" ]; then
    result="stale (no file $file)"
    stale=$((stale + 1))
  else
    content=""
    IFS= read -r -d '' content < "$src/$file" || true
    without="${content//"$original"/}"
    count=$(( (${#content} - ${#without}) / ${#original} ))
    if [ "$count" -ne 1 ]; then
      result="stale (original text found $count times)"
      stale=$((stale + 1))
    else
      cp -p "$src/$file" "$backup"
      mutated="$file"
      printf '%s' "${content/"$original"/"$replacement"}" > "$src/$file"
      echo "mutation-check: $id ($file): building..." >&2
      if ! build_tests "$logs/build-$id.log"; then
        result="killed by the compiler"
        killers="$(grep -m1 'error' "$logs/build-$id.log" | sed -e "s|$src/||" -e "s|^\.\./||" | cut -c1-160 || true)"
        compiler=$((compiler + 1))
      else
        failures=""
        if [ "$first_failure" -eq 1 ]; then
          # With --first-failure, the suites of the mutated stage first: a mutant they kill needs no full run.
          focus="$(focus_of "$file")"
          echo "mutation-check: $id: running the stage's suites ($focus)..." >&2
          run_suite "$logs/ctest-$id-focus.log" "$logs/failed-$id.txt" "$focus"
          failures="$(cat "$logs/failed-$id.txt")"
        fi
        if [ -z "$failures" ]; then
          echo "mutation-check: $id: running the suite..." >&2
          run_suite "$logs/ctest-$id.log" "$logs/failed-$id.txt"
          failures="$(cat "$logs/failed-$id.txt")"
        fi
        if [ -n "$baseline_failures" ] && [ -n "$failures" ]; then
          failures="$(grep -vxF -f <(printf '%s\n' "$baseline_failures") <<< "$failures" || true)"
        fi
        n_failed=$(grep -c . <<< "$failures" || true)
        if [ "$n_failed" -gt 0 ]; then
          if [ -n "$equiv" ]; then result="killed (listed as equivalent: revisit)"; else result="killed"; fi
          killed=$((killed + 1))
          killers="$(head -n 6 <<< "$failures" | paste -sd ',' | sed 's/,/, /g')"
          [ "$n_failed" -gt 6 ] && killers="$killers, ... ($n_failed in all)"
        elif [ -n "$equiv" ]; then
          result="equivalent: $equiv"
          equivalent=$((equivalent + 1))
        else
          result="**SURVIVED**"
          survived=$((survived + 1))
        fi
      fi
      restore
    fi
  fi
  seconds=$((SECONDS - t0))
  echo "mutation-check: $id: $result ${killers:+($killers)} [${seconds} s]" >&2
  rows+=("| $id | \`$file\` | $(md_escape "${descriptions[$i]}") | $(md_escape "$result") | $(md_escape "$killers") | $seconds |")
done

# The tree restored: one more build, so that a kept --work directory holds the unmutated objects.
if [ "${#selected[@]}" -gt 0 ] && [ "$keep_work" -eq 1 ]; then build_tests "$logs/build-restored.log" || true; fi

{
  echo "| mutant | file | mutation | result | tests that failed | s |"
  echo "|---|---|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
  echo
  echo "${#selected[@]} mutants: $killed killed by a test, $compiler by the compiler, $survived survived," \
       "$equivalent equivalent, $stale stale; $((SECONDS - start)) s in all (ctest -E CommittedReport," \
       "-j $jobs, timeout $timeout_s s per test$([ "$first_failure" -eq 1 ] && echo ', stopped at the first failure'))."
  if [ -n "$baseline_failures" ]; then
    echo "Failing without any mutant (not counted): $(paste -sd ',' <<< "$baseline_failures" | sed 's/,/, /g')."
  fi
} > "$logs/table.md"
cat "$logs/table.md"
[ -z "$out_file" ] || cp "$logs/table.md" "$out_file"
