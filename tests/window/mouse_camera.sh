# The mouse moves the camera over the scene but not over the panel (the UI
# has the mouse then), and in the grid a drag in one cell moves all nine.
source "$(dirname "$0")/window_lib.bash"
W=900; H=500
PANEL=400  # the panel's width in points (src/app/window_app.cpp kPanelWidth)

# drag_shot NAME X Y [ARGS...]: open, left-drag 120 pixels right from (X, Y), quit.
drag_shot() {
  local name=$1 x=$2 y=$3; shift 3
  start_window "$OUT/$name.log" --no-vsync --window-size ${W}x$H --screenshot "$OUT/$name.png" "$@" || return
  if [[ $x -ge 0 ]]; then
    xdotool mousemove --window "$WID" "$x" "$y"; wait_frames 2
    xdotool mousedown 1; wait_frames 1
    for step in 1 2 3 4 5 6; do xdotool mousemove --window "$WID" $((x + step * 20)) "$y"; wait_frames 1; done
    xdotool mouseup 1; wait_frames 2
  fi
  xdotool mousemove --window "$WID" $((W - 5)) $((H - 5)); wait_frames 2  # no hover highlights left behind
  quit_window
}
scene_part() { convert "$1" -crop $((W - PANEL))x$((H - 40))+$PANEL+40 +repage "$2"; }  # below the probe window's title

drag_shot still -1 0
drag_shot over-scene 600 250
drag_shot over-panel 150 470  # the Objects section of the panel
scene_part "$OUT/still.png" "$OUT/still-scene.png"
scene_part "$OUT/over-scene.png" "$OUT/over-scene-scene.png"
scene_part "$OUT/over-panel.png" "$OUT/over-panel-scene.png"
n=$(differing "$OUT/still-scene.png" "$OUT/over-scene-scene.png" 1%)
(( n > 2000 )) || fail "a drag over the scene did not orbit ($n pixels changed)"
n=$(differing "$OUT/still-scene.png" "$OUT/over-panel-scene.png")
(( n == 0 )) || fail "a drag over the panel moved the camera ($n pixels changed)"

# --- F frames the scene (nothing selected), Home goes back to the start ---
start_window "$OUT/frame.log" --no-panel --no-vsync --window-size ${W}x$H --screenshot "$OUT/frame.png" && { keys f; quit_window; }
start_window "$OUT/home.log" --no-panel --no-vsync --window-size ${W}x$H --screenshot "$OUT/home.png" && { keys f Home; quit_window; }
drag_shot still-np -1 0 --no-panel
(( $(differing "$OUT/still-np.png" "$OUT/frame.png" 1%) > 5000 )) || fail "F did not frame the scene"
n=$(differing "$OUT/still-np.png" "$OUT/home.png" 1%)
(( n <= W * H / 500 )) || fail "Home after F did not return to the start ($n pixels differ)"

# --- fly camera: C keeps the view, W (held) moves forward ---
start_window "$OUT/fly-c.log" --no-panel --no-vsync --window-size ${W}x$H --screenshot "$OUT/fly-c.png" && { keys c; quit_window; }
n=$(differing "$OUT/still-np.png" "$OUT/fly-c.png" 1%)
(( n <= W * H / 500 )) || fail "C (orbit -> fly) changed the view ($n pixels)"
start_window "$OUT/fly-w.log" --no-panel --no-vsync --window-size ${W}x$H --screenshot "$OUT/fly-w.png" &&
  { keys c; xdotool keydown w; sleep 0.6; xdotool keyup w; wait_frames 2; quit_window; }
n=$(differing "$OUT/still-np.png" "$OUT/fly-w.png" 1%)
(( n > 5000 )) || fail "W in fly mode did not move the camera ($n pixels changed)"

# --- grid: drag in the bottom-right cell, every cell changes ---
drag_shot grid-still -1 0 --grid --no-panel
drag_shot grid-drag 700 420 --grid --no-panel
cw=$(( (W - 8) / 3 )); ch=$(( (H - 8) / 3 ))
for r in 0 1 2; do
  for c in 0 1 2; do
    geom="${cw}x$((ch - 28))+$((c * (cw + 4)))+$((r * (ch + 4) + 28))"
    convert "$OUT/grid-still.png" -crop "$geom" +repage "$OUT/a.png"
    convert "$OUT/grid-drag.png" -crop "$geom" +repage "$OUT/b.png"
    n=$(differing "$OUT/a.png" "$OUT/b.png" 1%)
    (( n > 300 )) || fail "grid cell ($r, $c) did not follow the drag ($n pixels changed)"
  done
done
finish
