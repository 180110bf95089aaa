#!/usr/bin/env bash
# The README's main job: installs what is missing, builds, and runs the default experiment (the
# paper's protocol: 23 starts x 12 runs x every method, cap 10,000 trials) into out/paper (or $1),
# then writes the report (report.md, summary.csv/json, figures/). Resumes an interrupted run.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out/paper}"
bash scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release
resume=()
[ -s "$out/results.jsonl" ] && resume=(--resume)
build/release/experiments/imitate experiment --out "$out" "${resume[@]}"
echo "main job: report in $out/report.md"
