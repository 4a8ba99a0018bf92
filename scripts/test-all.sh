#!/usr/bin/env bash
# Every test: install, build with warnings as errors, run the whole suite under ctest, then the
# same suite again in an AddressSanitizer + UndefinedBehaviorSanitizer build with leak detection.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
export FENYX_WERROR=ON
jobs=$(nproc)

echo "== clang-format"
bash scripts/check-format.sh

echo "== build and test (RelWithDebInfo, -Werror)"
BUILD_DIR=build bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "$jobs"

echo "== install to a temporary prefix; build and run examples/engine against the package alone"
BUILD_DIR=build bash scripts/test-install.sh

if [[ "${FENYX_SKIP_SANITIZERS:-}" != "1" ]]; then
  echo "== build and test (ASan + UBSan)"
  BUILD_DIR=build-asan BUILD_TYPE=Debug bash scripts/build.sh -DFENYX_SANITIZE=ON
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j "$jobs"
fi
