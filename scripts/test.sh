#!/usr/bin/env bash
# The README's test command: installs what is missing, builds the release preset, runs the whole
# test suite, then installs the package and builds a consumer project against it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --workflow --preset release
cmake --install build/release --prefix build/install >/dev/null
cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH="$PWD/build/install" >/dev/null
cmake --build build/consumer -j2
./build/consumer/consumer
echo "consumer project: built and ran against the installed package"
