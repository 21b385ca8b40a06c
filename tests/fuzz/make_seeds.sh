#!/usr/bin/env bash
# Rebuilds the committed seed corpus of the fuzz targets from tests/data and
# scenes/. fuzz_model_import and fuzz_model_memory take the file prefixed
# with the byte that selects its type (the index in their kTypes);
# fuzz_texture_decode takes image files as they are.
set -euo pipefail
cd "$(dirname "$0")"
D=../data
import_types=(obj gltf glb ply stl off png jpg tga bmp)
memory_types=(obj gltf glb ply stl off)
rm -rf corpus && mkdir -p corpus/scene_file corpus/model_import corpus/model_memory corpus/texture_decode
cp ../../scenes/*.json "$D"/scenes/*.json "$D"/reference-scenes/*.json corpus/scene_file/
# prefixed DIR FILE TYPES...: FILE with its type's index as the first byte.
prefixed() {
  local dir=$1 f=$2; shift 2
  local types=("$@") ext=${f##*.} i
  for i in "${!types[@]}"; do
    if [[ ${types[$i]} == "$ext" ]]; then
      { printf "\\x$(printf %02x "$i")"; cat "$f"; } > "corpus/$dir/$(basename "$f")"
    fi
  done
}
for f in "$D"/models/* "$D"/broken/* "$D"/textures/*; do
  ext=${f##*.}; [[ $ext == mtl || $ext == bin || $ext == py ]] && continue
  prefixed model_import "$f" "${import_types[@]}"
  prefixed model_memory "$f" "${memory_types[@]}"
  case $ext in png|jpg|tga|bmp) cp "$f" corpus/texture_decode/ ;; esac
done
ls corpus/* | wc -l
