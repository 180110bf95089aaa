#!/usr/bin/env bash
# Installs the Debian 12 packages imitate needs, only those that are missing. Idempotent.
# Works as root, or through sudo otherwise.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libnlopt-cxx-dev coinor-libipopt-dev libfcl-dev libccd-dev libompl-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libtbb-dev
  libopenmpi-dev openmpi-bin gnuplot-nox libpagmo-dev
  clang-format
  # the asan preset (ASan + UBSan build and the libFuzzer harnesses, scripts/fuzz.sh): clang 14
  # with its sanitizer runtimes (only recommended by clang-14, so named here) and libFuzzer
  clang-14 libclang-rt-14-dev libfuzzer-14-dev
  liburdfdom-dev libtinyxml2-dev
  # the Python module (python/) and its tests
  pybind11-dev python3-dev python3-numpy python3-pytest
  # scipy: examples/python and scripts/compare_reference_optimizers.py (with python3-cmaes)
  python3-scipy python3-cmaes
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

if [ "$(id -u)" -eq 0 ]; then
  SUDO=()
elif command -v sudo >/dev/null 2>&1; then
  SUDO=(sudo)
else
  echo "install-deps: not root and no sudo; install these by hand: ${missing[*]}" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
"${SUDO[@]}" apt-get update -qq
DEBIAN_FRONTEND=noninteractive "${SUDO[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
