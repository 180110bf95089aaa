#!/usr/bin/env bash
# Runs every libFuzzer harness of fuzz/ for SECONDS each (default 60), two at a time (the
# machine has 2 cores), under the ASan + UBSan build of the asan preset (BUILD_DIR, default
# build/asan, already built with IMITATE_BUILD_FUZZERS=ON). Each fuzzer starts from its committed
# seeds (fuzz/corpus/<target>/) plus the regressions (fuzz/regressions/<target>/), into a scratch
# corpus under BUILD_DIR/fuzz-work (the committed corpus is not touched). Prints each fuzzer's
# executions, exec/s and final coverage; on a crash, a sanitizer report, a leak, a timeout or an
# out-of-memory it copies the input into fuzz/regressions/<target>/ (so the normal test suite
# replays it from then on) and exits non-zero. Each fuzzer's random seed is FUZZ_SEED (default 1)
# times 100 plus its place in the list, printed with its result, so a run can be repeated with
# the same mutations (up to where its time ran out); FUZZ_SEED=0 leaves libFuzzer to seed from
# the clock.
#
#   scripts/fuzz.sh [SECONDS] [BUILD_DIR] [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
seconds=${1:-60}
build=${2:-build/asan}
shift $(($# > 2 ? 2 : $#))
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(demonstrations_csv scene_yaml experiment_spec suite_family solution_library model_json
           problem_json evaluate_line)
fi
jobs=${FUZZ_JOBS:-2}
base_seed=${FUZZ_SEED:-1}
if ! [[ "$base_seed" =~ ^[0-9]+$ ]] || [ "$base_seed" -gt 10000000 ]; then
  echo "fuzz.sh: FUZZ_SEED must be a whole number up to 10000000 (0: seeded from the clock)," \
       "not '$base_seed'" >&2
  exit 2
fi
# The seed of the k-th target (0-based): 0 (libFuzzer's own, from the clock) when FUZZ_SEED is 0.
seed_of() { [ "$base_seed" -eq 0 ] && echo 0 || echo $((base_seed * 100 + $1 + 1)); }

for t in "${targets[@]}"; do
  if [ ! -x "$build/fuzz/fuzz_$t" ]; then
    echo "fuzz.sh: $build/fuzz/fuzz_$t is missing: build the asan preset first" \
         "(cmake --workflow --preset asan, or cmake --build $build --target fuzzers)" >&2
    exit 2
  fi
done

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$root/tests/lsan.supp}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

work=$build/fuzz-work
rm -rf "$work"
mkdir -p "$work"

run_one() {
  local t=$1 seed=$2 dir=$work/$t
  mkdir -p "$dir/corpus" "$dir/artifacts"
  cp fuzz/corpus/"$t"/* "$dir/corpus/"
  # -timeout: one input taking longer is a hang; -rss_limit_mb/-malloc_limit_mb: a size read
  # from the input must not make the parser allocate gigabytes.
  local rc=0
  "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=1024 -print_final_stats=1 -seed="$seed" -artifact_prefix="$dir/artifacts/" \
    "$dir/corpus" "fuzz/regressions/$t" > "$dir/log" 2>&1 || rc=$?
  echo "$rc" > "$dir/rc"
}

running=0
k=0
for t in "${targets[@]}"; do
  mkdir -p "fuzz/regressions/$t"
  run_one "$t" "$(seed_of "$k")" &
  k=$((k + 1))
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
done
wait

failed=0
printf '%-20s %12s %10s %8s %11s %s\n' target executions exec/s cov seed result
for t in "${targets[@]}"; do
  dir=$work/$t
  rc=$(cat "$dir/rc")
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$dir/log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$dir/log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$dir/log" | tail -1 | cut -d' ' -f2)
  seed=$(sed -n 's/^INFO: Seed: *//p' "$dir/log" | head -1)  # (the clock's, with FUZZ_SEED=0)
  result=ok
  shopt -s nullglob
  artifacts=("$dir"/artifacts/*)
  shopt -u nullglob
  if [ "$rc" -ne 0 ] || [ ${#artifacts[@]} -gt 0 ]; then
    result="FAILED (exit $rc)"
    failed=1
    for a in "${artifacts[@]}"; do
      cp "$a" "fuzz/regressions/$t/"
      result="$result; input kept as fuzz/regressions/$t/$(basename "$a")"
    done
  fi
  printf '%-20s %12s %10s %8s %11s %s\n' "$t" "${execs:-?}" "${rate:-?}" "${cov:-?}" "${seed:-?}" \
    "$result"
done
if [ "$failed" -ne 0 ]; then
  for t in "${targets[@]}"; do
    if [ "$(cat "$work/$t/rc")" -ne 0 ]; then
      echo "== fuzz_$t log (tail):"
      grep -v '^#[0-9]' "$work/$t/log" | tail -40
    fi
  done
  echo "fuzz.sh: a fuzzer failed; its input is in fuzz/regressions/ (replayed by the test suite" \
       "once committed); FUZZ_SEED=$base_seed repeats this run's mutations" >&2
  exit 1
fi
echo "fuzz.sh: ${#targets[@]} fuzzers, ${seconds} s each, FUZZ_SEED=$base_seed, nothing found"
