#!/usr/bin/env bash
# The main job: install, build, compile an example material to HLSL/GLSL/SPIR-V + layout, and
# render an example scene to a PNG through the generated SPIR-V on lavapipe.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# Only what this job runs: the fenyx executable (test-all.sh builds the tests).
BUILD_TARGETS=fenyx bash scripts/build.sh
mkdir -p out
./build/fenyx compile graphs/seed_phong.json -o out
./build/fenyx render graphs/seed_spot.scene.json -o out/seed_spot.png
echo "wrote out/seed_phong.{vert,frag}.glsl, .vs/.ps.hlsl, 4 x .spv, .layout.json and out/seed_spot.png"
