#!/usr/bin/env bash
# The README's test command: installs what is missing, builds the release preset, runs the whole
# test suite (C++ and Python), then installs the package, builds a consumer project against it
# and imports the installed Python module.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --workflow --preset release
cmake --install build/release --prefix build/install >/dev/null
cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH="$PWD/build/install" >/dev/null
cmake --build build/consumer -j2
./build/consumer/consumer
echo "consumer project: built and ran against the installed package"
python=$(sed -n 's/^Python3_EXECUTABLE:[A-Z]*=//p' build/release/CMakeCache.txt)
site=$(sed -n 's/^IMITATE_PYTHON_INSTALL_DIR:[A-Z]*=//p' build/release/CMakeCache.txt)
if [ -n "$python" ] && [ -n "$site" ]; then
  root=$PWD
  (cd / && PYTHONPATH="$root/build/install/$site" "$python" - "$root/build/install/$site" <<'PY'
import os, sys
import imitate
where = os.path.realpath(imitate.__file__)
assert where.startswith(os.path.realpath(sys.argv[1])), "imported %s, not the installed copy" % where
p = imitate.Problem(scene=imitate.Scene.builtin("panda"), start=1)
r = p.evaluate(p.initial_parameters)
print("installed python module", imitate.__version__, "from", where, "- panda reward", r.reward)
PY
  )
fi
