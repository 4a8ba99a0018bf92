#!/usr/bin/env bash
# Renders every example scene of graphs/ through the GLSL path into docs/images/ (the pictures in
# the README), and writes the gallery of graphs/ (`fenyx gallery`) to out/gallery/ (open
# out/gallery/index.html). Run after a build: bash scripts/render-examples.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
fenyx=${1:-build}/fenyx
mkdir -p docs/images
for scene in graphs/*.scene.json; do
  name=$(basename "$scene" .scene.json)
  "$fenyx" render "$scene" -o "docs/images/$name.png" --via glsl
  echo "docs/images/$name.png"
done
# A glTF model imported (fenyx import) and rendered, when Debian's assimp-testmodels is installed.
# The instance and variant examples name files one folder up (bases, imports, textures): the
# graphs folder is allowed.
for scene in graphs/instances/*.scene.json graphs/variants/*.scene.json; do
  name=$(basename "$scene" .scene.json)
  "$fenyx" render "$scene" --allow-path graphs -o "docs/images/$name.png" --via glsl
  echo "docs/images/$name.png"
done
model=/usr/share/assimp/models/glTF2/BoxTextured-glTF-Binary/BoxTextured.glb
if [ -f "$model" ]; then
  imported=$(mktemp -d)
  "$fenyx" import "$model" -o "$imported" >/dev/null
  "$fenyx" render "$imported/BoxTextured.scene.json" -o docs/images/imported_box.png --via glsl
  rm -rf "$imported"
  echo "docs/images/imported_box.png"
fi
# The gallery of every graph (needs Graphviz's dot); its pages work from file://.
graphs=()
for graph in graphs/*.json; do
  case "$graph" in *.scene.json) ;; *) graphs+=("$graph") ;; esac
done
"$fenyx" gallery "${graphs[@]}" -o out/gallery >/dev/null
echo "out/gallery/index.html"
