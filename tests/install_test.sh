#!/usr/bin/env bash
# The installed package, relocated (issue 18; docs/install.md). Installs BUILD_DIR (default build) to a
# temporary prefix, MOVES the prefix, then checks, from the moved prefix:
#  1. every installed header compiles on its own and pulls in no private dependency (Ceres, yaml-cpp,
#     NLopt, CLI11) nor any file of the source tree;
#  2. examples/downstream builds with find_package(aerobat) and runs;
#  3. with the source tree hidden (a private mount namespace with an empty tmpfs over it, when unshare
#     is allowed; otherwise the source tree stays visible and only step 4 guards it) and the current
#     directory outside it, `aerobat fit`, `simulate`, `view` and `report` run on the bundled data;
#  4. no output names a path inside the source tree.
# Usage: bash tests/install_test.sh [BUILD_DIR]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/../tools/common.sh"

build_dir="$(cd "${1:-$AEROBAT_ROOT/build}" && pwd)"
work="$(mktemp -d /tmp/aerobat-install-test.XXXXXX)"
trap 'rm -rf "$work"' EXIT

echo "install_test: cmake --install $build_dir, then move the prefix"
cmake --install "$build_dir" --prefix "$work/staged" >/dev/null
mv "$work/staged" "$work/moved"
prefix="$work/moved"
test -x "$prefix/bin/aerobat"
# One copy of each C++ runtime in the process: an executable linked without the shared libstdc++ or
# libgcc_s (cmake/StaticThirdParty.cmake) must not load it through one of its shared objects either.
needed="$(objdump -p "$prefix/bin/aerobat" | awk '$1 == "NEEDED" {print $2}')"
loaded="$(ldd "$prefix/bin/aerobat" | awk '{print $1}')"
for runtime in libstdc++.so.6 libgcc_s.so.1; do
  if ! grep -qx "$runtime" <<<"$needed" && grep -qx "$runtime" <<<"$loaded"; then
    echo "install_test: FAIL: bin/aerobat has its own $runtime but a shared object loads the shared one" >&2; exit 1
  fi
done
# And a GCC build configured to link it statically did (the option is on by default, off in the sanitizer build).
compiler="$(readlink -f "$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build_dir/CMakeCache.txt")")"
if grep -q '^AEROBAT_STATIC_THIRD_PARTY:BOOL=ON$' "$build_dir/CMakeCache.txt" &&
   ! grep -Eq '^(AEROBAT_SANITIZE|AEROBAT_FUZZ|BUILD_SHARED_LIBS):BOOL=ON$' "$build_dir/CMakeCache.txt" &&
   [[ "$(basename "$compiler")" == *g++* ]] && grep -qx 'libstdc++.so.6' <<<"$needed"; then
  echo "install_test: FAIL: bin/aerobat needs the shared libstdc++ although AEROBAT_STATIC_THIRD_PARTY is on" >&2; exit 1
fi
test -f "$prefix/lib/cmake/aerobat/aerobatConfig.cmake"
test -f "$prefix/lib/cmake/aerobat/aerobatConfigVersion.cmake"
test -f "$prefix/share/aerobat/viewer/node_modules/three/build/three.module.min.js"
if [ -e "$prefix/include/aerobat/io/yaml_reader.h" ]; then
  echo "install_test: FAIL: the private io/yaml_reader.h is installed" >&2; exit 1
fi

echo "install_test: each installed header alone"
eigen_flags="$(pkg-config --cflags eigen3)"
mkdir -p "$work/headers"
check_header() {  # $1 = header path relative to include/
  local h="$1" tu="$work/headers/$(echo "$1" | tr '/.' '__').cc"
  printf '#include <%s>\n#include <%s>\n' "$h" "$h" > "$tu"  # twice: the include guard works too
  # shellcheck disable=SC2086
  if ! c++ -std=c++17 -fsyntax-only -Wall -Wextra -I"$prefix/include" $eigen_flags -MD -MF "$tu.d" "$tu" 2> "$tu.log"; then
    echo "install_test: FAIL: $h does not compile on its own:" >&2; head -20 "$tu.log" >&2; return 1
  fi
  if grep -Eq '/(ceres|yaml-cpp|CLI|nlopt[^ ]*)/|nlopt\.h|glog/' "$tu.d"; then
    echo "install_test: FAIL: $h includes a private dependency:" >&2
    tr ' ' '\n' < "$tu.d" | grep -E '/(ceres|yaml-cpp|CLI)/|nlopt|glog/' | head -5 >&2; return 1
  fi
  if grep -q "$AEROBAT_ROOT/" "$tu.d"; then
    echo "install_test: FAIL: $h reaches into the source tree" >&2; return 1
  fi
}
export -f check_header
export work prefix eigen_flags AEROBAT_ROOT
headers="$(cd "$prefix/include" && find aerobat -name '*.h' | sort)"
echo "$headers" | xargs -P "$AEROBAT_JOBS" -I{} bash -c 'check_header "$@"' _ {}
echo "install_test: $(echo "$headers" | wc -l) headers compile alone without private dependencies"

echo "install_test: examples/downstream against the moved prefix"
cp -r "$AEROBAT_ROOT/examples/downstream" "$work/downstream-src"
cmake -S "$work/downstream-src" -B "$work/downstream-build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/downstream-build" -j "$AEROBAT_JOBS" >/dev/null

# The commands run from the moved prefix; written to a file so that the source tree can be hidden.
mkdir -p "$work/run"
cat > "$work/relocated.sh" <<SCRIPT
set -euo pipefail
if [ "\${1:-}" = hide ]; then mount -t tmpfs -o size=1m aerobat-hidden "$AEROBAT_ROOT"; fi
if [ -n "\$(ls -A "$AEROBAT_ROOT" 2>/dev/null)" ]; then echo "install_test: source tree visible (no unshare)"; fi
cd "$work/run"
unset AEROBAT_DATA_DIR AEROBAT_VIEWER_DIR
bin="$prefix/bin/aerobat"
share="$prefix/share/aerobat"
"$work/downstream-build/lift_curve" > lift_curve.txt
"\$bin" fit "\$share/planforms/nexus.yaml" -o nexus_coefficients.yaml > fit.txt
"\$bin" simulate "\$share/data/scenarios/hover_to_hover_beta.yaml" -o hover.csv > simulate.txt
"\$bin" view hover.csv --planform "\$share/planforms/nexus.yaml" -o hover.html > view.txt
# A planform outside planforms/: the report finds its known-answer planforms in the bundled data.
cp "\$share/planforms/rectangular_ar4.yaml" wing.yaml
"\$bin" report --planform wing.yaml --alpha-step-deg 10 -o report > report.txt
SCRIPT
# Hiding needs a private mount namespace and the right to mount in it (root, or a container that allows it).
mkdir -p "$work/probe"
if unshare -m --propagation private mount -t tmpfs -o size=1m probe "$work/probe" 2>/dev/null; then
  unshare -m --propagation private bash "$work/relocated.sh" hide
else
  bash "$work/relocated.sh"
fi
cat "$work/run/lift_curve.txt"
grep -q "^wrote report/index.md" "$work/run/report.txt"
test -s "$work/run/hover.html"
if grep -rl --exclude=relocated.sh "$AEROBAT_ROOT/" "$work/run"; then
  echo "install_test: FAIL: the outputs above name a path inside the source tree $AEROBAT_ROOT" >&2; exit 1
fi
echo "install_test: fit, simulate, view and report ran from the moved prefix; no output points into the source tree"
