#!/usr/bin/env bash
# Rebuilds the committed seed corpus of the fuzz targets from tests/data and
# scenes/: for fuzz_model_import each file is prefixed with the byte that
# selects its type (the index in kTypes of fuzz_model_import.cpp).
set -euo pipefail
cd "$(dirname "$0")"
D=../data
types=(obj gltf glb ply stl off png jpg tga bmp)
rm -rf corpus && mkdir -p corpus/scene_file corpus/model_import
cp ../../scenes/*.json "$D"/scenes/*.json corpus/scene_file/
for f in "$D"/models/* "$D"/broken/* "$D"/textures/*; do
  ext=${f##*.}; [[ $ext == mtl || $ext == bin || $ext == py ]] && continue
  for i in "${!types[@]}"; do
    if [[ ${types[$i]} == "$ext" ]]; then
      { printf "\\x$(printf %02x "$i")"; cat "$f"; } > "corpus/model_import/$(basename "$f")"
    fi
  done
done
ls corpus/* | wc -l
