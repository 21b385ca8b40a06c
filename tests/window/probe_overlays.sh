# The equation made visible, in the window: a click on a surface probes it
# (the CPU reference's colour beside the GPU's pixel, on stderr as in the
# panel), the probe's arrows appear in the view, F1 toggles the wireframe,
# and a click on the background says so.
source "$(dirname "$0")/window_lib.bash"
W=640; H=480
args=(--no-panel --no-vsync --window-size ${W}x$H)
cat > "$OUT/sphere.json" <<'JSON'
{"camera": {"eye": [0, 0, 6], "target": [0, 0, 0]},
 "lights": [{"type": "point", "position": [3, 3, 5]}],
 "objects": [{"shape": "sphere", "radius": 1.5, "slices": 48, "stacks": 24,
              "material": {"ambient": [0.2, 0.1, 0.1], "diffuse": [0.7, 0.3, 0.2], "specular": [0.5, 0.5, 0.5]}}]}
JSON

"$BIN" "${args[@]}" --scene "$OUT/sphere.json" --frames 3 --screenshot "$OUT/plain.png" 2>/dev/null || fail "plain run"

# --- click on the sphere: probe line, CPU and GPU within 2 levels ---
start_window "$OUT/probe.log" "${args[@]}" --scene "$OUT/sphere.json" --screenshot "$OUT/probed.png" || finish
xdotool mousemove --window "$WID" 350 210; wait_frames 2
xdotool click 1; wait_frames 4
wait_for_line "$OUT/probe.log" "^probe: " 10 || fail "a click on the sphere printed no probe line: $(cat "$OUT/probe.log")"
line=$(grep -m1 "^probe: " "$OUT/probe.log")
[[ $line =~ pixel\ \(350,\ 210\)\ object\ 0 ]] || fail "probe line names the wrong pixel or object: $line"
if [[ $line =~ CPU\ \(([0-9]+),\ ([0-9]+),\ ([0-9]+)\)\ GPU\ \(([0-9]+),\ ([0-9]+),\ ([0-9]+)\) ]]; then
  for i in 1 2 3; do
    d=$(( BASH_REMATCH[i] - BASH_REMATCH[i + 3] )); d=${d#-}
    (( d <= 2 )) || fail "probe: CPU and GPU differ by $d levels in channel $i: $line"
  done
  (( BASH_REMATCH[1] > 40 )) || fail "probe: the lit sphere reads dark: $line"
else
  fail "probe line without colours: $line"
fi
xdotool mousemove --window "$WID" 5 5; wait_frames 2
quit_window
n=$(differing "$OUT/plain.png" "$OUT/probed.png")
(( n > 30 )) || fail "the probe's arrows are not drawn ($n pixels changed)"

# --- background click ---
start_window "$OUT/bg.log" "${args[@]}" --scene "$OUT/sphere.json" || finish
xdotool mousemove --window "$WID" 20 20 click 1; wait_frames 4
wait_for_line "$OUT/bg.log" "^probe: view 0: background" 10 || fail "a background click is not reported as such"
quit_window

# --- F1: wireframe on, and off again ---
start_window "$OUT/f1.log" "${args[@]}" --scene "$OUT/sphere.json" --screenshot "$OUT/wire.png" && { keys F1; quit_window; }
start_window "$OUT/f1b.log" "${args[@]}" --scene "$OUT/sphere.json" --screenshot "$OUT/wire2.png" && { keys F1 F1; quit_window; }
(( $(differing "$OUT/plain.png" "$OUT/wire.png") > 500 )) || fail "F1 did not draw the wireframe"
(( $(differing "$OUT/plain.png" "$OUT/wire2.png") == 0 )) || fail "F1 twice did not remove the wireframe"
# --- the language: --language hu changes the panel's labels ---
"$BIN" --no-vsync --window-size 900x500 --frames 3 --screenshot "$OUT/en.png" 2>/dev/null || fail "--language en"
"$BIN" --no-vsync --window-size 900x500 --frames 3 --language hu --screenshot "$OUT/hu.png" 2>/dev/null || fail "--language hu"
convert "$OUT/en.png" -crop 400x500+0+0 +repage "$OUT/en-panel.png"; convert "$OUT/hu.png" -crop 400x500+0+0 +repage "$OUT/hu-panel.png"
(( $(differing "$OUT/en-panel.png" "$OUT/hu-panel.png") > 2000 )) || fail "--language hu did not change the panel"
finish
