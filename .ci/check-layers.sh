#!/usr/bin/env bash
# The layer check (docs/architecture.md): fails when an include in src/
# crosses a layer the wrong way, or a library links a folder it should not.
#
#   lighting <- scene <- reference <- ui <- app
#                scene <- gpu <-------------- app
#   platform (knows no scene)   <------------ app
#
# A folder may include its own headers and those of the folders listed for
# it below; the GL, EGL, SDL, Dear ImGui and assimp headers only where
# listed. It also checks that each lightlab_<folder> library in
# CMakeLists.txt builds sources of its own folder only.
# Run from anywhere: .ci/check-layers.sh [source root]; ctest runs it as lint.layers.
# Exceptions, one "file header" per line, in .ci/layer-exceptions.txt.
set -uo pipefail
root="${1:-$(cd "$(dirname "$0")/.." && pwd)}"
cd "$root" || exit 2

# folder: the project folders it may include (besides itself)
declare -A may_include=(
  [lighting]=""
  [scene]="lighting"
  [reference]="lighting scene"
  [exercise]="lighting scene reference"
  [grade]="lighting scene reference exercise"
  [gpu]="lighting scene reference exercise"
  [platform]=""
  [ui]="lighting scene reference"
  [app]="lighting scene reference exercise grade gpu platform ui"
)
# system headers (a prefix of the <...> path) and the folders that may include them
declare -A system_header=(
  [epoxy/]="gpu platform"
  [GL/]="gpu platform"
  [EGL/]="gpu platform"
  [SDL]="platform"
  [imgui]="ui app"
  [backends/imgui_impl_sdl]="app"
  [backends/imgui_impl_opengl]="gpu"
  [assimp/]="scene"
)

exceptions=""
[[ -f .ci/layer-exceptions.txt ]] && exceptions=$(grep -v '^\s*#' .ci/layer-exceptions.txt | grep -v '^\s*$')
excepted() { grep -qxF "$1 $2" <<<"$exceptions"; }

failures=0
fail() { echo "$1"; failures=$((failures + 1)); }

while IFS= read -r file; do
  folder=${file#src/}
  folder=${folder%%/*}
  [[ -v may_include[$folder] ]] || { fail "$file: src/$folder/ is no layer this check knows (add it to .ci/check-layers.sh)"; continue; }
  allowed=" $folder ${may_include[$folder]} "
  while IFS=: read -r line text; do
    if [[ $text =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\"([a-z_]+)/ ]]; then
      target=${BASH_REMATCH[1]}
      [[ -v may_include[$target] ]] || continue  # not a layer (a sibling header)
      [[ $allowed == *" $target "* ]] && continue
      excepted "$file" "$target/" && continue
      fail "$file:$line: $folder/ includes $target/ (allowed: ${may_include[$folder]:-nothing else})"
    elif [[ $text =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\<([^\>]+)\> ]]; then
      header=${BASH_REMATCH[1]}
      best=""
      for prefix in "${!system_header[@]}"; do  # the longest matching prefix decides
        [[ $header == "$prefix"* && ${#prefix} -gt ${#best} ]] && best=$prefix
      done
      [[ -z $best ]] && continue
      [[ " ${system_header[$best]} " == *" $folder "* ]] && continue
      excepted "$file" "<$header>" && continue
      fail "$file:$line: $folder/ includes <$header> (only in: ${system_header[$best]})"
    fi
  done < <(grep -n '^[[:space:]]*#[[:space:]]*include' "$file")
done < <(find src -name '*.cpp' -o -name '*.hpp' | sort)

# Each library lightlab_<name>[_<variant>] lists sources of src/<name>/ only.
while read -r target source; do
  folder=${source#src/}
  folder=${folder%%/*}
  name=${target#lightlab_}
  [[ $name == "$folder" || $name == "${folder}_"* ]] || fail "CMakeLists.txt: $target builds $source (src/$folder/ belongs to lightlab_$folder)"
done < <(awk '{ sub(/#.*/, "") }
              /^add_library\(lightlab_/ { t = $1; sub(/add_library\(/, "", t); inlib = 1; next }
              inlib && /\)/ { inlib = 0 }
              inlib { for (i = 1; i <= NF; i++) if ($i ~ /^src\//) print t, $i }' CMakeLists.txt)

# Exceptions that no longer match anything are left for a person to remove.
while read -r file header; do
  [[ -z $file ]] && continue
  grep -qF "${header#<}" "$file" 2>/dev/null || echo "note: .ci/layer-exceptions.txt: $file $header is no longer needed"
done <<<"$exceptions"

if ((failures > 0)); then
  echo "layer check: $failures wrong-way include(s) or misplaced source(s)"
  exit 1
fi
echo "layer check: ok"
