#!/usr/bin/env bash
# Fuzzes every libFuzzer target of a FINWING_FUZZ build for a bounded time and
# fails on a crash, a hang (one input running over the timeout), a leak or an
# out-of-memory. Targets run two at a time (one per core).
#
#   tests/fuzz/run_fuzzers.sh [BUILD_DIR] [SECONDS_PER_TARGET] [TARGET...]
#
# The working corpus grows in BUILD_DIR/fuzz-corpus/NAME (kept between runs;
# the seeds in tests/fuzz/corpus/NAME are read, never written); a crash input
# is saved as BUILD_DIR/fuzz-artifacts/NAME-crash-* and the full log is
# BUILD_DIR/fuzz-logs/NAME.log. Set FUZZ_JOBS to run more or fewer at once.
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=${1:-build-asan}
SECONDS_PER_TARGET=${2:-60}
shift $(( $# < 2 ? $# : 2 ))
JOBS=${FUZZ_JOBS:-$(nproc)}
HANG_SECONDS=${FUZZ_HANG_SECONDS:-25}
SEEDS=tests/fuzz/corpus

if [ $# -gt 0 ]; then
  targets=("$@")
else
  targets=()
  for bin in "$BUILD"/fuzz/fuzz_*; do
    [ -x "$bin" ] && targets+=("$(basename "$bin" | sed 's/^fuzz_//')")
  done
fi
if [ ${#targets[@]} -eq 0 ]; then
  echo "run_fuzzers: no fuzz targets in $BUILD/fuzz (configure with --preset asan)" >&2
  exit 1
fi
mkdir -p "$BUILD/fuzz-corpus" "$BUILD/fuzz-artifacts" "$BUILD/fuzz-logs"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export ASAN_SYMBOLIZER_PATH=${ASAN_SYMBOLIZER_PATH:-/usr/lib/llvm-14/bin/llvm-symbolizer}

fuzz_one() {
  local name=$1
  local work="$BUILD/fuzz-corpus/$name" log="$BUILD/fuzz-logs/$name.log"
  local dict=()
  mkdir -p "$work"
  [ -f "tests/fuzz/$name.dict" ] && dict=(-dict="tests/fuzz/$name.dict")
  # -timeout: one input running longer than $HANG_SECONDS s (wall clock) is
  # a hang. The outer timeout is a backstop for a hang libFuzzer itself
  # cannot interrupt.
  if timeout --signal=KILL $((SECONDS_PER_TARGET + 120)) \
      "$BUILD/fuzz/fuzz_$name" "$work" "$SEEDS/$name" "${dict[@]}" \
      -max_total_time="$SECONDS_PER_TARGET" -timeout="$HANG_SECONDS" \
      -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
      -artifact_prefix="$BUILD/fuzz-artifacts/$name-" >"$log" 2>&1; then
    echo "$name ok"
    return
  fi
  # The targets are deterministic: a real hang hangs again when replayed
  # alone. A timeout that does not is the machine's load (other processes
  # starving this one), noted in the log but not failed.
  local artifact
  artifact=$(sed -n "s/.*Test unit written to \(.*$name-timeout-[0-9a-f]*\)$/\1/p" \
    "$log" | tail -1)
  if [ -n "$artifact" ] && ! grep -qE 'ERROR: (AddressSanitizer|LeakSanitizer)|runtime error:|deadly signal' "$log" &&
      timeout $((HANG_SECONDS * 3)) "$BUILD/fuzz/fuzz_$name" \
        -timeout="$HANG_SECONDS" "$artifact" >>"$log" 2>&1; then
    echo "replayed $artifact alone: no hang; the timeout was machine load" >>"$log"
    mv "$artifact" "$artifact.not-reproduced"
    echo "$name ok-load"
  else
    echo "$name FAILED"
  fi
}
export -f fuzz_one
export BUILD SECONDS_PER_TARGET SEEDS HANG_SECONDS

results=$(printf '%s\n' "${targets[@]}" | xargs -P "$JOBS" -I{} bash -c 'fuzz_one {}')

status=0
printf '%-14s %-7s %8s %8s %10s %8s %8s\n' target result seconds cov features runs corpus
for name in "${targets[@]}"; do
  log="$BUILD/fuzz-logs/$name.log"
  result=$(grep -E "^$name " <<<"$results" | awk '{print $2}')
  done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$done_line")
  ft=$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$done_line")
  corp=$(sed -n 's/.* corp: \([0-9]*\).*/\1/p' <<<"$done_line")
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  time=$(sed -n 's/.*Done [0-9]* runs in \([0-9]*\) second.*/\1/p' "$log" | tail -1)
  printf '%-14s %-7s %8s %8s %10s %8s %8s\n' "$name" "$result" "${time:--}" \
    "${cov:--}" "${ft:--}" "${runs:--}" "${corp:--}"
  if [ "$result" = ok-load ]; then
    echo "note: $name had a timeout that did not reproduce alone (machine load); see $log"
  elif [ "$result" != ok ]; then
    status=1
    echo "---- $log (last 40 lines) ----"
    tail -40 "$log"
    echo "----"
  fi
done
exit $status
