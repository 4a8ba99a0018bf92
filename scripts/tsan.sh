#!/usr/bin/env bash
# ThreadSanitizer build of the batch tests (docs/reliability.md): builds the project, the fenyx CLI
# and reliability_tests with -fsanitize=thread in a separate build directory, then runs the batch
# tests, which compile in parallel both in process and through `fenyx compile -j N` (a TSan-built
# CLI exits with status 66 on a race, which fails the test). Not part of CI: a clean build takes
# longer than CI's budget for it; run it before changing the batch compiler or its caches.
#
#   scripts/tsan.sh [extra gtest filter]       (default filter: Batch.*)
#
# Environment: TSAN_BUILD_DIR (default build-tsan).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${TSAN_BUILD_DIR:-build-tsan}
filter=${1:-Batch.*}
if [[ ! -f "$build/build.ninja" ]]; then
  flags="-fsanitize=thread -fno-omit-frame-pointer"
  # TSan brings its own allocator: no tcmalloc.
  cmake -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFENYX_WERROR=ON -DFENYX_TCMALLOC=OFF \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DCMAKE_EXE_LINKER_FLAGS=-fsanitize=thread -DCMAKE_SHARED_LINKER_FLAGS=-fsanitize=thread \
    -DCMAKE_MODULE_LINKER_FLAGS=-fsanitize=thread
fi
cmake --build "$build" --target reliability_tests fenyx
export TSAN_OPTIONS="halt_on_error=1 exitcode=66 second_deadlock_stack=1 ${TSAN_OPTIONS:-}"
# TSan needs a narrower address-space randomization than some kernels use; setarch -R disables it
# for this run only.
run=("$build/tests/reliability/reliability_tests" "--gtest_filter=$filter")
if command -v setarch >/dev/null; then run=(setarch "$(uname -m)" -R "${run[@]}"); fi
"${run[@]}"
