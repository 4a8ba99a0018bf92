#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, a clang build in build-fuzz) and runs each for a given time.
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     TARGET: graph scene mesh_image (default: all three)
#
# Environment: FUZZ_PARALLEL=N runs N targets at once (default 1), FUZZ_SECONDS_<target> gives one
# target its own time (FUZZ_SECONDS_graph=1800), FUZZ_MAX_LEN (default 16384 bytes), FUZZ_BUILD_DIR
# (default build-fuzz), FUZZ_SKIP_BUILD=1.
#
# Each target is one libFuzzer process. The growing corpus lives in $FUZZ_BUILD_DIR/corpus/TARGET,
# seeded from fuzz/corpus/TARGET; crashes, timeouts and OOMs go to $FUZZ_BUILD_DIR/artifacts/TARGET
# and the log to $FUZZ_BUILD_DIR/logs/TARGET.log. A finding ends a libFuzzer run, which is then
# restarted for the time that is left. At the end each target prints one summary line: time,
# executions, coverage (edges, features, corpus) and findings. A finding, once fixed, becomes a
# regression input: copy it to fuzz/regressions/TARGET/ under a name that says what it found;
# tests/reliability replays that folder. See docs/reliability.md.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
[[ ${#targets[@]} -eq 0 ]] && targets=(graph scene mesh_image)
build=${FUZZ_BUILD_DIR:-build-fuzz}
parallel=${FUZZ_PARALLEL:-1}
max_len=${FUZZ_MAX_LEN:-16384}

if [[ "${FUZZ_SKIP_BUILD:-}" != "1" ]]; then
  if [[ ! -f "$build/build.ninja" ]]; then
    CC=clang CXX=clang++ cmake -B "$build" -G Ninja -DFENYX_FUZZ=ON -DFENYX_BUILD_TESTS=OFF -DFENYX_WERROR=ON
  fi
  cmake --build "$build" --target fuzzers
fi

# Plain libFuzzer mode (one process per target): fork mode re-runs its corpus at every job, which
# costs a slow target (glslang per input) most of its time. A finding ends a libFuzzer run, so the
# run is restarted with the time that is left until the target's time is used up.
run_one() {
  local t=$1 seconds=$2
  local corpus="$build/corpus/$t" artifacts="$build/artifacts/$t" log="$build/logs/$t.log"
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  : >"$log"
  local deadline=$((SECONDS + seconds)) left
  while left=$((deadline - SECONDS)); [[ $left -gt 5 ]]; do
    echo "== run with ${left}s left" >>"$log"
    ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$build/fuzz/fuzz_$t" "$corpus" "fuzz/corpus/$t" -dict="fuzz/dict/$t.dict" -max_len="$max_len" \
      -timeout=60 -rss_limit_mb=2560 -print_final_stats=1 -artifact_prefix="$artifacts/" \
      -max_total_time="$left" >>"$log" 2>&1 || true
  done
  summarize "$t" "$seconds"
}

# One line per target from its log: executions (summed over restarts), the last coverage figures.
summarize() {
  local t=$1 seconds=$2 log="$build/logs/$t.log"
  local execs last edges found
  execs=$(grep -aoE 'stat::number_of_executed_units: [0-9]+' "$log" | awk '{s += $2} END {print s + 0}')
  last=$(grep -aE '^#[0-9]+' "$log" | grep -aoE 'cov: [0-9]+ ft: [0-9]+ corp: [0-9]+/[0-9a-zA-Z]+' | tail -1 || true)
  edges=$(sed -n 's/.*(\([0-9]*\) inline 8-bit counters.*/\1/p' "$log" | head -1)
  found=$(find "$build/artifacts/$t" -type f | wc -l)
  echo "$t: ${seconds}s, $execs executions, ${last:-no stats} (of ${edges:-?} instrumented edges), findings: $found in $build/artifacts/$t"
}

pids=()
for t in "${targets[@]}"; do
  # FUZZ_SECONDS_<target> overrides the time for one target, e.g. FUZZ_SECONDS_graph=1800.
  var="FUZZ_SECONDS_$t"
  run_one "$t" "${!var:-$seconds}" &
  pids+=($!)
  while [[ $(jobs -rp | wc -l) -ge $parallel ]]; do wait -n || true; done
done
wait
