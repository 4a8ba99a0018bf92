#!/usr/bin/env bash
# Configures and builds fenyx into BUILD_DIR (default: build). Extra arguments go to CMake.
# BUILD_TARGETS (space-separated) builds only those targets, e.g. BUILD_TARGETS=fenyx.
# In CI (CI=true) warnings are errors.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
werror=OFF
[[ "${CI:-}" == "true" || "${FENYX_WERROR:-}" == "ON" ]] && werror=ON
cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-RelWithDebInfo}" -DFENYX_WERROR="$werror" "$@"
targets=()
for t in ${BUILD_TARGETS:-}; do targets+=(--target "$t"); done
cmake --build "$build_dir" -j "$(nproc)" "${targets[@]}"
