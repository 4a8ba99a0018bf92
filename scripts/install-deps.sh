#!/usr/bin/env bash
# Installs every Debian 12 package fenyx needs to build, test and benchmark. Run as root.
set -euo pipefail
packages=(
  build-essential cmake git pkg-config ninja-build
  glslang-dev glslang-tools spirv-tools spirv-cross libspirv-cross-c-shared-dev
  nlohmann-json3-dev libcli11-dev libstb-dev libtinyobjloader-dev libtinygltf-dev
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri
  libgtest-dev libgmock-dev libbenchmark-dev
  clang clang-format libclang-rt-14-dev
  python3 python3-jsonschema
  assimp-testmodels
  libcurl4-openssl-dev nginx-light
  libgoogle-perftools-dev
  graphviz
)
# The browser tests (tests/web/driver.js, WebGL 2 on Chromium's SwiftShader): Debian's Chromium,
# and Node.js and npm from Debian where the machine has none (npm installs the drivers below).
packages+=(chromium)
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# tests/web: the driver's puppeteer-core; examples/web: three.js for the three.js example.
for web in "$(dirname "$0")/../tests/web" "$(dirname "$0")/../examples/web"; do
  if ! cmp -s "$web/package-lock.json" "$web/node_modules/.fenyx-installed-lock" 2>/dev/null; then
    npm ci --prefix "$web" --no-audit --no-fund --loglevel=error
    cp "$web/package-lock.json" "$web/node_modules/.fenyx-installed-lock"
  fi
done
