# Loading another scene from the window (Ctrl+O, type a path, Enter): a bad
# file is reported on screen and on stderr while the current scene stays; a
# good one replaces it. And an animated light moves from frame to frame.
source "$(dirname "$0")/window_lib.bash"
W=800; H=450; PANEL=400
printf '{"objects": [{"shape": "cube", "scale": [1, 0, 1]}]}' > "$OUT/bad.json"
cat > "$OUT/other.json" <<'JSON'
{"background": [0.5, 0.1, 0.1], "objects": [{"shape": "torus"}]}
JSON
scene_part() { convert "$1" -crop $((W - PANEL))x170+$PANEL+40 +repage "$2"; }  # between the probe window's title and the messages

start_window "$OUT/load.log" --no-vsync --window-size ${W}x$H --screenshot "$OUT/after-bad.png" || finish
keys ctrl+o; sleep 1
xdotool key ctrl+a; xdotool type --delay 20 "$OUT/bad.json"; keys Return
wait_for_line "$OUT/load.log" "bad\.json: objects\[0\]\.scale\[1\]: expected a non-zero number" 10 ||
  fail "the bad scene's error is not reported: $(cat "$OUT/load.log")"
xdotool mousemove --window "$WID" $((W - 5)) $((H - 5))
quit_window
[[ $QUIT_RC -eq 0 ]] || fail "a bad scene ended the window (exit $QUIT_RC)"
"$BIN" --no-vsync --window-size ${W}x$H --frames 3 --screenshot "$OUT/default.png" 2>/dev/null
scene_part "$OUT/after-bad.png" "$OUT/a.png"; scene_part "$OUT/default.png" "$OUT/b.png"
n=$(differing "$OUT/a.png" "$OUT/b.png" 1%)
(( n <= 200 )) || fail "after a bad load the scene changed ($n pixels)"
# The message is on screen: the bottom of the scene area differs from a clean run.
convert "$OUT/after-bad.png" -crop $((W - PANEL))x100+$PANEL+$((H - 100)) +repage "$OUT/a.png"
convert "$OUT/default.png" -crop $((W - PANEL))x100+$PANEL+$((H - 100)) +repage "$OUT/b.png"
(( $(differing "$OUT/a.png" "$OUT/b.png") > 300 )) || fail "no error message on screen after a bad load"

start_window "$OUT/load2.log" --no-vsync --window-size ${W}x$H --screenshot "$OUT/after-good.png" || finish
keys ctrl+o; sleep 1
xdotool key ctrl+a; xdotool type --delay 20 "$OUT/other.json"; keys Return
wait_for_line "$OUT/load2.log" "loaded .*other\.json" 10 || fail "the good scene did not load: $(cat "$OUT/load2.log")"
quit_window
# The torus scene's dark red background fills the top right corner.
px=$(convert "$OUT/after-good.png" -format '%[pixel:p{790,5}]' info:)
[[ $px == "srgb(128,26,26)" || $px == "rgb(128,26,26)" ]] || fail "after loading other.json the corner is $px"

# --- an animated light moves between frames; without animation nothing does.
# --frame-time 25: ten frames are 0.25 s, a quarter turn at 360 degrees/s.
cat > "$OUT/anim.json" <<'JSON'
{"camera": {"eye": [0, 6, 4], "target": [0, 0, 0]},
 "lights": [{"type": "point", "position": [3, 0.5, 0], "attenuation": [1, 0, 0],
             "animation": {"centre": [0, 0.5, 0], "radius": 3, "degrees_per_second": 360}}],
 "objects": [{"shape": "sphere", "radius": 1.5, "material": {"specular": [0, 0, 0]}}]}
JSON
sed 's/"animation": {[^}]*}/"enabled": true/' "$OUT/anim.json" > "$OUT/still.json"
for s in anim still; do
  for f in 2 12; do
    "$BIN" --scene "$OUT/$s.json" --no-panel --no-vsync --window-size 300x300 --frames $f --frame-time 25 \
      --screenshot "$OUT/$s-$f.png" 2>"$OUT/$s.log" || fail "$s --frames $f: $(cat "$OUT/$s.log")"
  done
done
(( $(differing "$OUT/anim-2.png" "$OUT/anim-12.png" 1%) > 1000 )) || fail "the animated light did not move"
(( $(differing "$OUT/still-2.png" "$OUT/still-12.png") == 0 )) || fail "a scene without animation changed between frames"
finish
