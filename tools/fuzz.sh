#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz for a bounded time under ASan + UBSan (docs/testing.md).
#   bash tools/fuzz.sh [SECONDS_PER_TARGET] [BUILD_DIR]
# Builds the targets with clang++ in BUILD_DIR (default build-fuzz), starts each from its seed corpus
# tests/fuzz/corpus/<target>/ (read only: new inputs go to a scratch folder) and fails on the first
# crash, sanitizer report, broken contract, leak or timeout, leaving the input as BUILD_DIR/crash-*.
# The last line of each run is libFuzzer's: executions, coverage (cov:) and exec/s.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"

seconds="${1:-20}"
dir="${2:-build-fuzz}"
targets=(planform scenario coefficients flight_log runs_file cli_range section_table tuned_gains tune_journal)

cmake -S "$AEROBAT_ROOT" -B "$AEROBAT_ROOT/$dir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" \
  -DAEROBAT_FUZZ=ON -DAEROBAT_BUILD_TESTS=OFF -DAEROBAT_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$AEROBAT_ROOT/$dir" -j "$AEROBAT_JOBS" --target "${targets[@]/%/_fuzz}"

scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
status=0
for t in "${targets[@]}"; do
  mkdir -p "$scratch/$t"
  log="$scratch/$t.log"
  echo "== fuzz $t: $seconds s"
  if ! ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$AEROBAT_ROOT/$dir/tests/fuzz/${t}_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -print_final_stats=1 -artifact_prefix="$AEROBAT_ROOT/$dir/$t-" \
      "$scratch/$t" "$AEROBAT_ROOT/tests/fuzz/corpus/$t" >"$log" 2>&1; then
    tail -n 60 "$log"
    echo "fuzz $t: FAILED (input saved as $dir/$t-crash-* or -timeout-*)"
    status=1
    continue
  fi
  # The last progress line (#N DONE cov: ... exec/s: ...) and the final stats.
  grep -E '^#[0-9]+' "$log" | tail -n 1
  grep -E '^stat::number_of_executed_units|^stat::peak_rss_mb' "$log" || true
done
exit "$status"
