#!/usr/bin/env bash
# Every model file of a corpus through the real binary, as a user's scene
# would load it: rendered (exit 0) or refused with one line (exit 2), each
# in under LIMIT CPU seconds (default 10). Default corpus: assimp's own test
# models, real and deliberately broken ones (Debian's assimp-testmodels,
# /usr/share/assimp/models; `make corpus-check` installs it).
# Prints a line per file that fails, then a summary with the slowest files.
#   scripts/model-corpus-check.sh BIN [DIR] [LIMIT]
set -uo pipefail
bin=$(realpath "${1:?usage: model-corpus-check.sh BIN [DIR] [LIMIT]}")
dir=${2:-/usr/share/assimp/models}
limit=${3:-10}
[[ -d $dir ]] || { echo "model-corpus-check: $dir: no such folder" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/lightlab-corpus-XXXXXX")
trap 'rm -rf "$work"' EXIT
export XDG_CACHE_HOME="$work/cache"  # the mesh cache would make a second run prove nothing
times="$work/times.txt"; : > "$times"
failed=0 rendered=0 refused=0
# Model formats (assimp's importers); images, buffers, materials and notes are not models.
pattern='\.(3d|3ds|3mf|ac|ac3d|acc|amf|ase|ask|assbin|b3d|blend|bsp|bvh|cob|csm|dae|dxf|enff|fbx|glb|gltf|hmp|ifc|ifczip|iqm|irr|irrmesh|lwo|lws|lxo|m3d|md2|md3|md5anim|md5camera|md5mesh|mdc|mdl|mesh|mesh\.xml|mot|ms3d|ndo|nff|obj|off|ogex|pk3|ply|pmx|prj|q3o|q3s|raw|scn|sib|smd|step|stl|stp|ter|uc|vta|x|x3d|x3db|xgl|xml|zae|zgl)$'
while IFS= read -r -d '' f; do
  name=${f#"$dir"/}
  printf '{"objects": [{"mesh": %s, "fit": true}]}' "$(printf '%s' "$f" | jq -Rs .)" > "$work/scene.json"
  # CPU seconds (user + system, GL threads included), not the clock: a busy
  # machine stretches the clock, and on an idle one the clock is no longer.
  TIMEFORMAT='%U %S'
  { time timeout -k 5 $((limit * 6)) "$bin" render --scene "$work/scene.json" --out "$work/out.png" \
      --size 160x120 --msaa 0 > /dev/null 2> "$work/err.txt"; echo "rc $?" > "$work/rc.txt"; } 2> "$work/time.txt"
  rc=$(awk '{print $2}' "$work/rc.txt")
  secs=$(awk '{ printf "%.3f", $1 + $2 }' "$work/time.txt")
  printf '%s %s %s\n' "$secs" "$rc" "$name" >> "$times"
  lines=$(grep -cv '^warning:\|^loading ' "$work/err.txt")
  if [[ $rc == 0 ]]; then rendered=$((rendered + 1)); elif [[ $rc == 2 ]]; then refused=$((refused + 1)); fi
  if [[ $rc != 0 && $rc != 2 ]]; then
    echo "FAIL: $name: exit $rc: $(head -c 300 "$work/err.txt")"; failed=$((failed + 1))
  elif [[ $rc == 2 && $lines != 1 ]]; then
    echo "FAIL: $name: refused with $lines lines, not one: $(head -c 300 "$work/err.txt")"; failed=$((failed + 1))
  elif awk -v s="$secs" -v l="$limit" 'BEGIN { exit !(s >= l) }'; then
    echo "FAIL: $name: took $secs CPU s (limit $limit s), exit $rc"; failed=$((failed + 1))
  fi
done < <(find "$dir" -type f -print0 | grep -zEi "$pattern" | sort -z)
total=$(wc -l < "$times")
echo "model-corpus-check: $total files: $rendered rendered, $refused refused, $failed failed;" \
  "median $(sort -n "$times" | awk '{a[NR]=$1} END {printf "%.2f", a[int((NR+1)/2)]}') CPU s," \
  "slowest:"
sort -rn "$times" | head -5 | awk '{printf "  %.2f CPU s  exit %s  %s\n", $1, $2, $3}'
[[ $failed == 0 ]]
