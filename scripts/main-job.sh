#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, and runs the default pipeline:
# synthetic demonstrations -> GMM -> GMR profile -> reproduction from every start of the paper's
# scene. Writes everything under out/ (or $1).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out}"
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
bin=build/release/experiments/imitate
mkdir -p "$out"
"$bin" demos --count 26 --seed 1 --out "$out/demos.csv"
"$bin" learn --demos "$out/demos.csv" --components 6 --samples 100 --out "$out/model.json"
"$bin" gmr --model "$out/model.json" --times 0:3:151 --out "$out/profile.csv"
for i in $(seq 1 23); do
  printf 'start %2d: ' "$i"
  "$bin" reproduce --model "$out/model.json" --start-index "$i" --out "$out/traj_$i.csv"
done
echo "main job: results in $out/"
