#!/usr/bin/env bash
# The installed package, from outside: installs fenyx from BUILD_DIR (default build; built first if
# it is not) into a temporary prefix, then, against that prefix alone,
#   1. builds and runs examples/engine (a copy outside the source tree, so no relative path can
#      reach back into it) with -Werror: two materials compiled at build time with EMBED, rendered
#      with fenyx::runtime, pixels checked;
#   2. the rebuild test: a second build does nothing; touching one graph reruns only that
#      material's step (and compiles no C++, as the generated code is unchanged), a material with
#      variants too; touching a texture, or a node definition file graphs import, reruns only the
#      materials that name it; editing a graph recompiles only its C++, and a new static value
#      adds its variants;
#   3. builds examples/api with pkg-config (fenyx.pc) alone and runs it.
# Usage: bash scripts/test-install.sh    (KEEP=1 keeps the temporary folder)
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
build_dir=${BUILD_DIR:-build}
werror=OFF
[[ "${CI:-}" == "true" || "${FENYX_WERROR:-}" == "ON" ]] && werror=ON

start=$(date +%s)
step() { echo "== test-install: $* ($(($(date +%s) - start)) s)"; }
fail() { echo "test-install: FAIL: $*" >&2; exit 1; }

if [[ ! -f "$build_dir/build.ninja" ]]; then
  step "configuring and building $build_dir"
  BUILD_DIR="$build_dir" bash scripts/build.sh
else
  step "bringing what is installed in $build_dir up to date"
  cmake --build "$build_dir" -j "$(nproc)" --target fenyx fenyx-embed fenyx_runtime
fi

tmp=$(mktemp -d /tmp/fenyx-install-test.XXXXXX)
if [[ "${KEEP:-}" != "1" ]]; then trap 'rm -rf "$tmp"' EXIT; else echo "keeping $tmp"; fi
prefix=$tmp/prefix

step "installing into $prefix"
cmake --install "$build_dir" --prefix "$prefix" > "$tmp/install.log"
for f in bin/fenyx bin/fenyx-embed include/fenyx/compiler.h include/fenyx/embedded.h include/fenyx/version.h \
         include/fenyx/runtime/vulkan/renderer.h include/fenyx/runtime/scene/meshes.h include/fenyx/runtime/image/png.h \
         include/fenyx/runtime/math/linalg.h lib/libfenyx_compiler.a lib/libfenyx_runtime.a \
         lib/cmake/fenyx/fenyxConfig.cmake lib/cmake/fenyx/fenyxConfigVersion.cmake lib/cmake/fenyx/FenyxMaterials.cmake \
         lib/pkgconfig/fenyx.pc share/fenyx/schemas/graph.schema.json share/fenyx/schemas/scene.schema.json \
         share/doc/fenyx/embedding.md; do
  [[ -e "$prefix/$f" ]] || fail "the install lacks $f"
done
# The package must not point back into the source or build tree.
if grep -rl -e "$repo" "$prefix/lib/cmake" "$prefix/lib/pkgconfig"; then fail "the package names paths in $repo"; fi
"$prefix/bin/fenyx" --version
version=$("$prefix/bin/fenyx" --version | awk '{print $2}')
grep -q "PACKAGE_VERSION \"$version\"" "$prefix/lib/cmake/fenyx/fenyxConfigVersion.cmake" \
  || fail "fenyxConfigVersion.cmake does not say $version"

step "configuring examples/engine against the prefix only"
cp -r examples/engine "$tmp/engine"
rm -rf "$tmp/engine/build"
eb=$tmp/engine-build
cmake -S "$tmp/engine" -B "$eb" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFENYX_WERROR="$werror" \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF \
  -DFENYX_EXAMPLE_CACHE="$tmp/material-cache" > "$tmp/configure.log" \
  || { cat "$tmp/configure.log"; fail "configure"; }
grep -q "fenyx_DIR:PATH=$prefix/lib/cmake/fenyx" "$eb/CMakeCache.txt" || fail "fenyx was not found in $prefix"

step "building examples/engine"
cmake --build "$eb" -j "$(nproc)"
step "running examples/engine"
ctest --test-dir "$eb" --output-on-failure
# fenyx_add_materials(... CACHE): the steps filled the shared compile cache (two materials, their
# GLSL and HLSL fragment stages and the vertex stages they share).
entries=$(find "$tmp/material-cache" -type f ! -name CACHEDIR.TAG | wc -l)
[[ "$entries" -ge 4 ]] || fail "fenyx_add_materials CACHE: $entries cache entries, expected at least 4"
echo "ok: fenyx_add_materials CACHE stored $entries entries"

# --- The rebuild test.
ninja_out() { ninja -C "$eb" "$@" 2>&1; }
expect_no_work() {
  local out
  out=$(ninja_out -n -d explain)
  grep -q "ninja: no work to do." <<<"$out" || { echo "$out"; fail "$1: a build with nothing changed still has work"; }
  echo "ok: $1: nothing to rebuild"
}
# Runs a build and checks which materials' steps ran: $1 what changed, $2 the materials expected
# to rebuild, $3 the others (space-separated), $4 c++ / no-c++: whether their C++ recompiles.
expect_only() {
  local what=$1 expected=$2 others=$3 cxx=$4 out m
  out=$(ninja_out)
  echo "$out" | sed 's/^/    /'
  for m in $expected; do
    grep -q "fenyx: compiling material $m " <<<"$out" || fail "$what: material $m was not recompiled"
    if [[ "$cxx" == "c++" ]]; then
      grep -q "Building CXX object .*$m.cpp.o" <<<"$out" || fail "$what: $m.cpp was not recompiled"
    fi
  done
  for m in $others; do
    if grep -q "fenyx: compiling material $m " <<<"$out"; then fail "$what: material $m was recompiled too"; fi
    if grep -q "Building CXX object .*$m.cpp.o" <<<"$out"; then fail "$what: $m.cpp was recompiled"; fi
  done
  if [[ "$cxx" == "no-c++" ]] && grep -q "Building CXX" <<<"$out"; then fail "$what: C++ was recompiled"; fi
  echo "ok: $what: only $expected rebuilt"
}

step "rebuild test"
expect_no_work "second build"
sleep 1
touch "$tmp/engine/materials/decal.json"
echo "   ninja -n -d explain after touching decal.json:"
ninja_out -n -d explain | grep -v "^ninja: Entering" | sed 's/^/    /' | head -20
expect_only "touching decal.json" decal "lit badge" no-c++
expect_no_work "after touching decal.json"
sleep 1
# A material with variants (badge.json): one step for all four, rerun alone.
touch "$tmp/engine/materials/badge.json"
expect_only "touching badge.json, a material with variants" badge "lit decal" no-c++
expect_no_work "after touching badge.json"
sleep 1
touch "$tmp/engine/materials/textures/quadrants.png"
expect_only "touching the texture decal.json and badge.json name" "decal badge" lit no-c++
expect_no_work "after touching the texture"
sleep 1
# A node definition file (docs/formats.md, "Node definitions and imports"): the depfile `fenyx
# compile --depfile` writes lists it, so touching it reruns the materials that import it (decal,
# and badge, whose depfile lists every variant's imports) and not lit, which imports nothing.
touch "$tmp/engine/materials/lib/tinted_texture.json"
expect_only "touching the node definition decal.json and badge.json import" "decal badge" lit no-c++
expect_no_work "after touching the node definition"
sleep 1
# A new static value: badge gets a third tone, so its step writes two more variants and badge.h
# gains their namespaces (badge.cpp recompiles); decal and lit stay as they are.
sed -i 's/"values": \["cool", "warm"\]/"values": ["cool", "warm", "neutral"]/; s/"warm": \[1, 0.75, 0.5, 1\] }/"warm": [1, 0.75, 0.5, 1], "neutral": [1, 1, 1, 1] }/' \
  "$tmp/engine/materials/badge.json"
grep -q '"neutral": \[1, 1, 1, 1\]' "$tmp/engine/materials/badge.json" || fail "could not edit badge.json"
expect_only "adding a value to badge.json's tone" badge "lit decal" c++
[[ -f "$eb/fenyx/engine_example/badge.textured-true.tone-neutral.glsl.frag.spv" ]] || fail "the new variant's files are missing"
grep -q "textured=true,tone=neutral" "$eb/fenyx/engine_example/badge.variants.json" || fail "badge.variants.json lacks the new variant"
expect_no_work "after editing badge.json"
sleep 1
# And back: the four variants engine_example checks.
cp examples/engine/materials/badge.json "$tmp/engine/materials/badge.json"
expect_only "restoring badge.json" badge "lit decal" c++
! grep -q "tone=neutral" "$eb/fenyx/engine_example/badge.variants.json" || fail "badge.variants.json still lists the removed variants"
sleep 1
# A new parameter: FenyxMaterial grows a member, so lit.h and lit.cpp change (and main.cpp, which
# includes lit.h, recompiles); decal's step and decal.cpp stay as they are.
sed -i 's/"specularPower": { "op": "parameter", "type": "float", "default": 32 },/&\n    "gloss": { "op": "parameter", "type": "float", "default": 1 },/' \
  "$tmp/engine/materials/lit.json"
grep -q '"gloss"' "$tmp/engine/materials/lit.json" || fail "could not edit lit.json"
expect_only "adding a parameter to lit.json" lit "decal badge" c++
expect_no_work "after editing lit.json"
step "running examples/engine after the rebuilds"
ctest --test-dir "$eb" --output-on-failure

# --- pkg-config alone.
step "building examples/api with pkg-config"
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
pkg-config --exists fenyx || fail "pkg-config does not find fenyx"
[[ "$(pkg-config --modversion fenyx)" == "$version" ]] || fail "fenyx.pc's version is not $version"
werror_flag=()
[[ "$werror" == "ON" ]] && werror_flag=(-Werror)
pc_flags=$(pkg-config --cflags --libs fenyx)
echo "   pkg-config --cflags --libs fenyx: $pc_flags"
# shellcheck disable=SC2086
c++ -std=c++17 -Wall -Wextra "${werror_flag[@]}" examples/api/compile_graph.cpp -o "$tmp/compile_graph" $pc_flags
"$tmp/compile_graph" examples/engine/materials/lit.json
if "$tmp/compile_graph" tests/schema/invalid/graph-wrong-width.json 2> "$tmp/bad.txt"; then
  fail "compile_graph accepted a malformed graph"
fi
grep -q "error: expected float4, got float3" "$tmp/bad.txt" || { cat "$tmp/bad.txt"; fail "compile_graph's diagnostic"; }

step "done"
echo "test-install: all checks passed"
