#!/usr/bin/env bash
# `make bench`: LightLab against its floor (bench/baseline.cpp) on the same
# scenes, in one run, alternating, and the ratios the issue targets; then
# the many-lights series, the triangle series, start-up, model loading, the
# CPU benchmarks and the plot (docs/performance.png). docs/performance.md
# explains every number. Timings only: nothing here passes or fails.
#   bench/run.sh BUILD_DIR [ROUNDS]
set -euo pipefail
BUILD=${1:-build}
ROUNDS=${2:-3}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
OUT="$BUILD/bench"
mkdir -p "$OUT"
LL="$BUILD/lightlab"
BASE="$BUILD/lightlab_baseline"
SCENES="$ROOT/bench/scenes"
FRAMES=${FRAMES:-30}
export XDG_CACHE_HOME="$OUT/cache"  # the mesh cache of these runs, not the user's
export LIGHTLAB_IMPORTER="$(realpath "$LL")"  # load_bench and cpu_bench are not LightLab: its importer process
RESULTS="$OUT/results.txt"
PLOT="$OUT/plot-data.txt"
: >"$RESULTS"
: >"$PLOT"

say() { printf '%s\n' "$*" | tee -a "$RESULTS"; }
median() { sort -g | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.3f", a / b}'; }
fps_of() { jq -r .fps "$1"; }
# start_xvfb: a display of our own in $D, its PID in $XVFB.
start_xvfb() {
  : >"$OUT/display.txt"
  exec {dispfd}>"$OUT/display.txt"
  Xvfb -displayfd "$dispfd" -screen 0 1400x900x24 -nolisten tcp >/dev/null 2>&1 &
  XVFB=$!
  for _ in $(seq 100); do [[ -s "$OUT/display.txt" ]] && break; sleep 0.05; done
  D=":$(head -1 "$OUT/display.txt")"
}
stop_xvfb() { kill "$XVFB"; wait "$XVFB" 2>/dev/null || true; }
ms_of() { jq -r .median_ms "$1"; }

say "LightLab bench, $(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
say "GL: $("$LL" bench --frames 1 --size 16x16 | jq -r .gl_renderer)"

# --- 1. Single view, 1 light: LightLab / baseline, alternating ---
# Also the process's CPU time per frame (all threads): the work a frame
# costs, which other programs on a shared machine disturb less than wall time.
for scene in default-1light sphere-1m; do
  : >"$OUT/$scene.ll"; : >"$OUT/$scene.base"; : >"$OUT/$scene.llcpu"; : >"$OUT/$scene.basecpu"
  for ((r = 0; r < ROUNDS; ++r)); do
    n=$FRAMES; [[ $scene == default-1light ]] && n=$((FRAMES * 4))  # ~10 ms frames: more of them against the noise
    "$LL" bench --scene "$SCENES/$scene.json" --size 1280x720 --frames "$n" >"$OUT/j.json"
    fps_of "$OUT/j.json" >>"$OUT/$scene.ll"; jq -r .process_cpu_ms "$OUT/j.json" >>"$OUT/$scene.llcpu"
    "$BASE" --scene "$SCENES/$scene.json" --size 1280x720 --frames "$n" >"$OUT/j.json"
    fps_of "$OUT/j.json" >>"$OUT/$scene.base"; jq -r .process_cpu_ms "$OUT/j.json" >>"$OUT/$scene.basecpu"
  done
  ll=$(median <"$OUT/$scene.ll"); base=$(median <"$OUT/$scene.base")
  llc=$(median <"$OUT/$scene.llcpu"); basec=$(median <"$OUT/$scene.basecpu")
  say "single view 1 light, $scene, 1280x720: LightLab $ll fps, baseline $base fps, ratio $(ratio "$ll" "$base") (target >= 0.95); CPU per frame, all threads: LightLab $llc ms, baseline $basec ms (baseline/LightLab $(ratio "$basec" "$llc"))"
done

# --- 2. The 3x3 grid against one view of the same total size ---
: >"$OUT/grid"; : >"$OUT/single"
for ((r = 0; r < ROUNDS; ++r)); do
  "$LL" bench --size 1280x720 --frames "$FRAMES" --grid >"$OUT/j.json"; fps_of "$OUT/j.json" >>"$OUT/grid"
  "$LL" bench --size 1280x720 --frames "$FRAMES" >"$OUT/j.json"; fps_of "$OUT/j.json" >>"$OUT/single"
done
g=$(median <"$OUT/grid"); s=$(median <"$OUT/single")
say "grid 3x3 at 1280x720: $g fps, single view 1280x720: $s fps, ratio $(ratio "$g" "$s") (target >= 0.8)"

# --- 3. Many lights (culled) and the naive loop, 1280x720 ---
for n in 1 8 64 256 1024; do
  "$LL" bench --scene "$SCENES/many-lights.json" --lights "$n" --size 1280x720 --frames "$FRAMES" >"$OUT/j.json"
  say "lights $n, culling auto: $(fps_of "$OUT/j.json") fps ($(ms_of "$OUT/j.json") ms, culled $(jq -r .light_culling "$OUT/j.json"), allocations/frame $(jq -r .allocations_per_frame "$OUT/j.json"))"
  echo "lights clustered $n $(ms_of "$OUT/j.json")" >>"$PLOT"
  if ((n == 256)); then  # the camera turning every frame (a drag): the lists rebuilt and uploaded each frame
    "$LL" bench --scene "$SCENES/many-lights.json" --lights "$n" --size 1280x720 --frames "$FRAMES" --orbit 1 >"$OUT/j.json"
    say "lights $n, culling auto, camera turning 1 degree a frame: $(fps_of "$OUT/j.json") fps ($(ms_of "$OUT/j.json") ms, CPU $(jq -r .cpu_ms "$OUT/j.json") ms, allocations/frame $(jq -r .allocations_per_frame "$OUT/j.json"))"
  fi
  if ((n <= 256)); then
    "$LL" bench --scene "$SCENES/many-lights.json" --lights "$n" --size 1280x720 --frames 3 --culling off >"$OUT/j.json"
    say "lights $n, naive loop: $(fps_of "$OUT/j.json") fps"
    echo "lights naive-loop $n $(ms_of "$OUT/j.json")" >>"$PLOT"
  fi
done

# --- 4. Triangle count: spheres of growing tessellation, 1 light ---
for st in "32 16" "128 64" "362 181" "1024 512"; do
  set -- $st
  f="$OUT/sphere-$1.json"
  sed -e "s/\"slices\": 1024/\"slices\": $1/" -e "s/\"stacks\": 512/\"stacks\": $2/" "$SCENES/sphere-1m.json" >"$f"
  "$LL" bench --scene "$f" --size 1280x720 --frames "$FRAMES" >"$OUT/j.json"
  tri=$(jq -r .triangles "$OUT/j.json")
  echo "triangles lightlab $tri $(ms_of "$OUT/j.json")" >>"$PLOT"
  "$BASE" --scene "$f" --size 1280x720 --frames "$FRAMES" >"$OUT/b.json"
  echo "triangles baseline $tri $(ms_of "$OUT/b.json")" >>"$PLOT"
  say "sphere $tri triangles: LightLab $(ms_of "$OUT/j.json") ms, baseline $(ms_of "$OUT/b.json") ms"
done

# --- 5. Start-up: `lightlab render` to PNG against the baseline's first frame ---
: >"$OUT/start.ll"; : >"$OUT/start.ll0"; : >"$OUT/start.base"; : >"$OUT/rss.ll"; : >"$OUT/rss.base"
now_ms() { date +%s%N | awk '{printf "%.1f", $1 / 1e6}'; }
for ((r = 0; r < ROUNDS; ++r)); do
  t0=$(now_ms)
  /usr/bin/time -f %M -o "$OUT/rss" "$LL" render --out "$OUT/render.png" >/dev/null
  t1=$(now_ms); awk -v a="$t1" -v b="$t0" "BEGIN {print a - b}" >>"$OUT/start.ll"; cat "$OUT/rss" >>"$OUT/rss.ll"
  t0=$(now_ms)
  "$LL" render --out "$OUT/render0.png" --msaa 0 >/dev/null  # one sample per pixel, as the baseline
  t1=$(now_ms); awk -v a="$t1" -v b="$t0" "BEGIN {print a - b}" >>"$OUT/start.ll0"
  t0=$(now_ms)
  /usr/bin/time -f %M -o "$OUT/rss" "$BASE" --scene "$ROOT/scenes/default.json" --size 800x600 --frames 1 >/dev/null
  t1=$(now_ms); awk -v a="$t1" -v b="$t0" "BEGIN {print a - b}" >>"$OUT/start.base"; cat "$OUT/rss" >>"$OUT/rss.base"
done
a=$(median <"$OUT/start.ll"); b=$(median <"$OUT/start.base"); ra=$(median <"$OUT/rss.ll"); rb=$(median <"$OUT/rss.base")
a0=$(median <"$OUT/start.ll0")
say "render default 800x600 start to PNG: $a ms (--msaa 0: $a0 ms), baseline start to first frame: $b ms, ratio $(ratio "$a" "$b") (--msaa 0: $(ratio "$a0" "$b")) (target <= 2)"
say "peak memory: LightLab render $ra KiB, baseline $rb KiB, ratio $(ratio "$ra" "$rb") (target <= 1.3)"

# --- 5b. The exercise check (docs/exercise.md, "Cost"): a correct folder
# and one with a mistake, cold (Mesa's shader cache emptied before each
# run: a student's first check) and warm (the cache as the run before left it) ---
: >"$OUT/check.cold"; : >"$OUT/check.warm"; : >"$OUT/check.mistake"
check_ms() {  # check_ms CACHE_DIR FOLDER: one check's wall time
  local t0 t1
  t0=$(now_ms)
  MESA_SHADER_CACHE_DIR="$1" "$LL" check "$2" >/dev/null
  t1=$(now_ms); awk -v a="$t1" -v b="$t0" "BEGIN {print a - b}"
}
for ((r = 0; r < ROUNDS; ++r)); do
  rm -rf "$OUT/check-cache"
  check_ms "$OUT/check-cache" "$ROOT/exercises/solutions/lights" >>"$OUT/check.cold"
  check_ms "$OUT/check-cache" "$ROOT/exercises/solutions/lights" >>"$OUT/check.warm"
  check_ms "$OUT/check-cache" "$ROOT/tests/data/exercise/mistake_to_light_reversed" >>"$OUT/check.mistake"
done
"$LL" check "$ROOT/exercises/solutions/lights" >/dev/null || say "lightlab check of the exercise's solution failed"
say "lightlab check of a correct exercise folder: cold $(median <"$OUT/check.cold") ms (target < 3000), warm $(median <"$OUT/check.warm") ms (target < 1000); a folder with a mistake, warm: $(median <"$OUT/check.mistake") ms"

# --- 5c. Grading a class (docs/grading.md, "Cost"): a generated Moodle zip
# of 300 students (correct solutions, each known mistake, compile errors,
# an endless loop in every hundred: tests/cli/make_class.py) graded at
# --jobs 2; the whole run's wall time, per student, and the peak memory of
# LightLab and its children together (bench/tree_peak.py samples it) ---
CLASS_N=${CLASS_N:-300}
python3 "$ROOT/tests/cli/make_class.py" bench "$ROOT" "$OUT/class.zip" "$CLASS_N"
rm -rf "$OUT/class-out"
python3 "$ROOT/bench/tree_peak.py" "$OUT/grade.json" "$LL" grade "$OUT/class.zip" --out "$OUT/class-out" --jobs 2 \
  >"$OUT/grade.txt" 2>&1 || true
gs=$(jq -r .seconds "$OUT/grade.json")
say "lightlab grade of $CLASS_N students at --jobs 2: $(printf '%.1f' "$gs") s (target < 120), $(awk -v s="$gs" -v n="$CLASS_N" 'BEGIN {printf "%.0f", 1000 * s / n}') ms per student; peak memory $(jq -r .peak_mib "$OUT/grade.json") MiB, LightLab and its children together (target < 2048); $(tail -n 1 "$OUT/grade.txt")"

# --- 6. Loading a 1M-triangle OBJ: assimp, load_model, the cache ---
"$BUILD/load_bench" --obj "$OUT/sphere-1m.obj" --write-sphere 1024 512 >"$OUT/load.json"
say "OBJ $(jq -r .triangles "$OUT/load.json") triangles: assimp $(jq -r .assimp_ms "$OUT/load.json") ms, load_model $(jq -r .load_model_ms "$OUT/load.json") ms (ratio $(jq -r .load_over_assimp "$OUT/load.json"), target <= 1.5); cached: first $(jq -r .cached_first_ms "$OUT/load.json") ms, second $(jq -r .cached_second_ms "$OUT/load.json") ms ($(jq -r .first_over_second "$OUT/load.json")x, target >= 5)"

# --- 7. The window's UI: panel shown against hidden, and against headless ---
# Under Xvfb (a display of our own); frame times from `lightlab --timing`.
if command -v Xvfb >/dev/null; then
  start_xvfb
  : >"$OUT/ui.on"; : >"$OUT/ui.off"; : >"$OUT/ui.headless"
  for ((r = 0; r < ROUNDS; ++r)); do
    DISPLAY=$D "$LL" --scene "$SCENES/default-1light.json" --window-size 1280x720 --no-vsync --frames 150 --timing \
      2>/dev/null | tail -1 | jq -r .fps >>"$OUT/ui.on"
    DISPLAY=$D "$LL" --scene "$SCENES/default-1light.json" --window-size 1280x720 --no-vsync --frames 150 --timing \
      --no-panel 2>/dev/null | tail -1 | jq -r .fps >>"$OUT/ui.off"
    "$LL" bench --scene "$SCENES/default-1light.json" --size 1280x720 --frames 100 | jq -r .fps >>"$OUT/ui.headless"
  done
  # The exercise window's split view (student | reference | difference) with
  # the camera turning by itself: every frame draws the student's program,
  # the CPU reference and the heat map again (docs/exercise.md).
  : >"$OUT/exercise.fps"
  for ((r = 0; r < ROUNDS; ++r)); do
    (cd "$OUT" && DISPLAY=$D "$LL" exercise "$ROOT/exercises/solutions/lights" --window-size 1280x720 --no-vsync \
      --auto-orbit --frames 150 --timing 2>/dev/null) | tail -1 | jq -r .fps >>"$OUT/exercise.fps"
  done
  stop_xvfb
  on=$(median <"$OUT/ui.on"); off=$(median <"$OUT/ui.off"); hl=$(median <"$OUT/ui.headless")
  say "window 1280x720, default-1light: panel shown $on fps, hidden $off fps (UI overhead $(ratio "$off" "$on")x frame time, target <= 1.10); headless bench $hl fps (window with panel / headless $(ratio "$on" "$hl"))"
  say "exercise split view 1280x720, camera turning (every view drawn each frame): $(median <"$OUT/exercise.fps") fps (target >= 30)"
else
  say "window UI overhead: skipped (no Xvfb)"
fi

# --- 8. In the browser (docs/web.md): the web build's default scene at
# 1280x720 without the panel in headless Chromium, on SwiftShader (Chromium's
# own CPU WebGL2) and on Mesa's llvmpipe through ANGLE (--use-angle=gl-egl:
# the native program's rasterizer), beside the native window on llvmpipe
# under Xvfb (both present every frame) and the headless bench, and beside
# the peer a course would pick instead: three.js r170 drawing the same
# scene (bench/threejs/), in the same browser, alternating with our page,
# the same seconds each (the goal: at least its frame rate on both) ---
WEB=${WEB_BUILD:-$ROOT/build-web}
if [[ -f $WEB/index.wasm && -x /usr/bin/chromium && -d $ROOT/tests/web/node_modules/puppeteer-core ]] &&
   command -v Xvfb >/dev/null; then
  start_xvfb
  : >"$OUT/web.fps"; : >"$OUT/web-llvmpipe.fps"; : >"$OUT/native-window.fps"; : >"$OUT/native.fps"; : >"$OUT/web.first"
  : >"$OUT/three.fps"; : >"$OUT/three-llvmpipe.fps"
  three=0
  [[ -f $ROOT/tests/web/node_modules/three/build/three.module.js ]] && three=1
  llvm='--use-angle=gl-egl --ignore-gpu-blocklist'
  for ((r = 0; r < ROUNDS; ++r)); do
    (cd "$ROOT/tests/web" && NODE_PATH= node fps.mjs "$WEB" 10) >"$OUT/web.json"
    jq -r .fps "$OUT/web.json" >>"$OUT/web.fps"; jq -r .first_frame_ms "$OUT/web.json" >>"$OUT/web.first"
    if ((three)); then
      (cd "$ROOT/tests/web" && NODE_PATH= node fps.mjs "$WEB" 10 --threejs) >"$OUT/three.json"
      jq -r .fps "$OUT/three.json" >>"$OUT/three.fps"
    fi
    (cd "$ROOT/tests/web" && WEB_GL_ARGS=$llvm NODE_PATH= node fps.mjs "$WEB" 10) >"$OUT/web-llvmpipe.json"
    jq -r .fps "$OUT/web-llvmpipe.json" >>"$OUT/web-llvmpipe.fps"
    if ((three)); then
      (cd "$ROOT/tests/web" && WEB_GL_ARGS=$llvm NODE_PATH= node fps.mjs "$WEB" 10 --threejs) >"$OUT/three-llvmpipe.json"
      jq -r .fps "$OUT/three-llvmpipe.json" >>"$OUT/three-llvmpipe.fps"
    fi
    DISPLAY=$D "$LL" --window-size 1280x720 --no-panel --no-vsync --frames 150 --timing 2>/dev/null | tail -1 |
      jq -r .fps >>"$OUT/native-window.fps"
    "$LL" bench --size 1280x720 --frames 100 | jq -r .fps >>"$OUT/native.fps"
  done
  stop_xvfb
  one() { median | awk '{printf "%.1f", $1}'; }
  ws=$(one <"$OUT/web.fps"); wl=$(one <"$OUT/web-llvmpipe.fps"); nw=$(one <"$OUT/native-window.fps")
  say "web build, default scene 1280x720, no panel: $ws fps on SwiftShader, $wl fps on llvmpipe (ANGLE: $(jq -r .renderer "$OUT/web-llvmpipe.json")); native window $nw fps (llvmpipe, Xvfb), headless bench $(one <"$OUT/native.fps") fps; web/native window: $(ratio "$wl" "$nw") on the same llvmpipe, $(ratio "$ws" "$nw") on SwiftShader (goal >= 0.5)"
  say "web build: first frame $(median <"$OUT/web.first") ms after navigation (SwiftShader; goal <= 3000); download $(jq -r .bytes "$OUT/web.json") bytes, $(jq -r .bytes_gzip "$OUT/web.json") gzipped (goal < 8 MB)"
  if ((three)); then
    ts=$(one <"$OUT/three.fps"); tl=$(one <"$OUT/three-llvmpipe.fps")
    say "three.js r170, the same scene: $ts fps on SwiftShader, $tl fps on llvmpipe; LightLab's page / three.js: $(ratio "$ws" "$ts") on SwiftShader, $(ratio "$wl" "$tl") on llvmpipe (goal >= 1)"
  else
    say "three.js comparison: skipped (tests/web's npm packages without three: npm ci in tests/web)"
  fi
else
  say "web build: skipped (make web, then make test-web once for the browser and its npm packages; Xvfb)"
fi

# --- 9. The CPU side, and the plot ---
if [[ -x "$BUILD/cpu_bench" ]]; then "$BUILD/cpu_bench" --benchmark_min_time=0.2 | tee -a "$RESULTS"; fi
"$BUILD/bench_plot" "$PLOT" "$ROOT/docs/performance.png"
say "plot: docs/performance.png; results: $RESULTS"
