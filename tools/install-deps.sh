#!/usr/bin/env bash
# Installs, from Debian 12's own packages, everything aerobat needs to build, test and report.
# Safe to re-run: packages already present are left alone, and apt is only touched when one is missing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libceres-dev libgoogle-glog-dev libgflags-dev
  libnlopt-dev libnlopt-cxx-dev libsuitesparse-dev
  libyaml-cpp-dev libcli11-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  gnuplot-nox  # the report's figures (aerobat report)
  chromium     # headless browser test of the flight replay (aerobat view)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
