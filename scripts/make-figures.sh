#!/usr/bin/env bash
# `make figures`: every picture under docs/figures/ made anew by the program
# itself, so the pictures cannot drift from what it draws: `lightlab render`
# and `grid` headless, the window under a private Xvfb with --screenshot
# (and xdotool for the probe's click). Then docs/figures/inputs.sha256 records
# the scene files each figure was made from; tests/lint/figures.sh (ctest
# lint.figures) fails when a figure is missing or a scene file has changed
# since (the figure is older than its scene).
#   scripts/make-figures.sh BUILD_DIR
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
LL=$(realpath "$build/lightlab")
FIG="$root/docs/figures"
S="$FIG/scenes"
work=$(mktemp -d "${TMPDIR:-/tmp}/lightlab-figures-XXXXXX")
export XDG_CACHE_HOME="$work/cache" HOME="$work"  # no user cache or settings
XVFB_PID="" WINDOW_PID=""
cleanup() {
  [[ -n $WINDOW_PID ]] && kill "$WINDOW_PID" 2>/dev/null
  [[ -n $XVFB_PID ]] && kill "$XVFB_PID" 2>/dev/null
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
label() {  # label IN OUT TEXT: the picture with a caption strip under it
  convert "$1" -background '#202020' -fill white -font DejaVu-Sans -pointsize 18 label:"$3" -gravity center -append "$2"
}
say() { echo "figures: $*" >&2; }

# --- headless: render and grid ---
say "grid of the default scene"
"$LL" grid --out "$FIG/grid-default.png" --cell 320x240 >/dev/null
say "Gouraud loses the highlight of a 2-triangle plane, Phong keeps it"
"$LL" render --scene "$S/coarse-plane.json" --size 400x300 --shading gouraud --out "$work/g.png" >/dev/null
"$LL" render --scene "$S/coarse-plane.json" --size 400x300 --shading phong --out "$work/p.png" >/dev/null
label "$work/g.png" "$work/g2.png" "Gouraud (plane, subdivisions 1: 2 triangles)"
label "$work/p.png" "$work/p2.png" "Phong (the same 2 triangles)"
convert "$work/g2.png" "$work/p2.png" +append "$FIG/gouraud-vs-phong-coarse-plane.png"
say "di and si as false colour"
for v in di si; do "$LL" render --size 400x300 --debug-view "$v" --out "$work/$v.png" >/dev/null; done
label "$work/di.png" "$work/di2.png" "di = max(dot(l, n), 0)"
label "$work/si.png" "$work/si2.png" "si = max(dot(e, r), 0)^shininess"
convert "$work/di2.png" "$work/si2.png" +append "$FIG/false-colour-di-si.png"
say "a spot light with a shadow; the lightsaber"
"$LL" render --scene "$S/spot.json" --size 640x400 --out "$FIG/spot-shadow.png" >/dev/null
"$LL" render --scene "$root/scenes/lightsaber.json" --size 640x400 --out "$FIG/lightsaber.png" >/dev/null

# --- the window, under Xvfb ---
exec {dispfd}>"$work/display.txt"
Xvfb -displayfd "$dispfd" -screen 0 1400x900x24 -nolisten tcp >"$work/xvfb.log" 2>&1 &
XVFB_PID=$!
for _ in $(seq 100); do [[ -s "$work/display.txt" ]] && break; sleep 0.05; done
[[ -s "$work/display.txt" ]] || { say "Xvfb did not start: $(cat "$work/xvfb.log")"; exit 1; }
export DISPLAY=":$(head -1 "$work/display.txt")"
window() {  # window OUT ARGS...: a few frames, the last one as OUT
  local out=$1; shift
  "$LL" --no-vsync --frames 8 --screenshot "$out" "$@" 2>"$work/window.log" >/dev/null ||
    { say "the window failed ($*): $(cat "$work/window.log")"; exit 1; }
}
say "flat / Gouraud / Phong row on a sphere"
window "$FIG/row-sphere.png" --scene "$S/sphere.json" --view row --no-panel --window-size 1200x400
say "each classic mistake beside the correct picture (a scene where it shows)"
window "$FIG/pitfall-normal-with-world.png" --scene "$root/scenes/demos/normal-with-world.json" --view pitfall-split --no-panel \
  --window-size 1000x400 --pitfall normal_with_world
window "$FIG/pitfall-normal-w1.png" --scene "$root/scenes/demos/normal-with-world.json" --view pitfall-split --no-panel \
  --window-size 1000x400 --pitfall normal_with_world --pitfall normal_w1
window "$FIG/pitfall-no-renormalize.png" --scene "$root/scenes/demos/no-renormalize.json" --view pitfall-split --no-panel \
  --window-size 1000x400 --pitfall no_renormalize
window "$FIG/pitfall-specular-without-gate.png" --scene "$root/scenes/demos/specular-without-gate.json" --view pitfall-split --no-panel \
  --window-size 1000x400 --pitfall specular_without_gate
say "the window with the probe open and its arrows"
"$LL" --no-vsync --window-size 1280x800 --screenshot "$FIG/window-probe.png" 2>"$work/probe.log" >/dev/null &
WINDOW_PID=$!
wid=$(timeout 30 xdotool search --sync --onlyvisible --pid "$WINDOW_PID" | head -1)
sleep 1
xdotool mousemove --window "$wid" 690 380 click 1  # on the sphere, near its highlight
sleep 1.5
xdotool mousemove --window "$wid" 1270 790; sleep 0.5
xdotool key Escape
wait "$WINDOW_PID"; WINDOW_PID=""
grep -q "^probe: " "$work/probe.log" || { say "the click probed nothing: $(cat "$work/probe.log")"; exit 1; }
say "the exercise window: a cross clicked, its pixel, the difference view"
(cd "$work" && exec "$LL" exercise "$root/tests/data/exercise/mistake_normal_with_world" --no-vsync \
   --window-size 1280x600 --screenshot "$FIG/exercise-window.png" 2>"$work/exercise.log" >/dev/null) &
WINDOW_PID=$!
wid=$(timeout 30 xdotool search --sync --onlyvisible --pid "$WINDOW_PID" | head -1)
for _ in $(seq 300); do grep -q "shaders reloaded" "$work/exercise.log" && break; sleep 0.1; done
for y in $(seq 90 8 200); do  # the checklist's rows from the top: a passing row does nothing
  xdotool mousemove --window "$wid" 150 "$y" click 1; sleep 0.3
  grep -q "differs most at pixel" "$work/exercise.log" && break
done
xdotool mousemove --window "$wid" 1270 590; sleep 1
xdotool key Escape
wait "$WINDOW_PID"; WINDOW_PID=""
grep -q "differs most at pixel" "$work/exercise.log" || { say "no cross was clicked: $(cat "$work/exercise.log")"; exit 1; }

# --- what each figure was made from ---
inputs() {  # the files a figure depends on, relative to the root
  case $1 in
    grid-default.png|false-colour-di-si.png|window-probe.png) echo scenes/default.json ;;
    gouraud-vs-phong-coarse-plane.png) echo docs/figures/scenes/coarse-plane.json ;;
    spot-shadow.png) echo docs/figures/scenes/spot.json ;;
    lightsaber.png) echo scenes/lightsaber.json ;;
    row-sphere.png) echo docs/figures/scenes/sphere.json ;;
    pitfall-normal-with-world.png|pitfall-normal-w1.png) echo scenes/demos/normal-with-world.json ;;
    pitfall-no-renormalize.png) echo scenes/demos/no-renormalize.json ;;
    pitfall-specular-without-gate.png) echo scenes/demos/specular-without-gate.json ;;
    exercise-window.png) echo exercises/lights.json tests/data/exercise/mistake_normal_with_world/lights.vert ;;
  esac
}
cd "$root"
{
  echo "# figure: sha256 of each file it was made from (scripts/make-figures.sh; checked by tests/lint/figures.sh)"
  for f in docs/figures/*.png; do
    name=$(basename "$f")
    for i in $(inputs "$name"); do echo "$name $i $(sha256sum "$i" | cut -d' ' -f1)"; done
  done
} > "$FIG/inputs.sha256.tmp"
mv "$FIG/inputs.sha256.tmp" "$FIG/inputs.sha256"
say "done: $(ls docs/figures/*.png | wc -l) figures in docs/figures/"
