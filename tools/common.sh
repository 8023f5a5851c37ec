# Shared by the repo's scripts: where things are and how to configure a build directory.
# shellcheck shell=bash
AEROBAT_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
AEROBAT_JOBS="${AEROBAT_JOBS:-$(nproc 2>/dev/null || echo 2)}"

# configure_and_build DIR [cmake args...]
configure_and_build() {
  local dir="$1"; shift
  cmake -S "$AEROBAT_ROOT" -B "$AEROBAT_ROOT/$dir" "$@" >/dev/null
  cmake --build "$AEROBAT_ROOT/$dir" -j "$AEROBAT_JOBS"
}
