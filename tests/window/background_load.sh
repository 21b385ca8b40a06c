# Loading a big model never freezes the window: while a scene with a
# 1.2M-triangle OBJ loads (Ctrl+O), frames keep coming (F12 screenshots are
# taken, and show the progress bar, before the load reports "loaded"), and
# the model is drawn afterwards; the same for the model added from the
# panel. Quitting while a model loads exits at once,
# with the importer process gone. No timings are asserted: the model only
# has to take longer to load than two key presses (seconds on any machine).
source "$(dirname "$0")/window_lib.bash"
W=800; H=450; PANEL=400
export LIGHTLAB_MESH_CACHE=off  # a real import every time, never the cache's quick answer
# A 800x750-quad height field, 1.2M triangles, no normals (so they are made too).
awk -v N=800 -v M=750 'BEGIN {
  for (j = 0; j <= M; j++) for (i = 0; i <= N; i++)
    printf "v %.5f %.5f %.5f\n", i / N - 0.5, 0.1 * sin(i * 0.05) * cos(j * 0.07), j / M - 0.5;
  for (j = 0; j < M; j++) for (i = 0; i < N; i++) {
    a = j * (N + 1) + i + 1; b = a + 1; c = a + N + 1; d = c + 1
    printf "f %d %d %d\nf %d %d %d\n", a, c, b, b, c, d } }' > "$OUT/big.obj"
cat > "$OUT/big.json" <<'JSON'
{"background": [0.1, 0.3, 0.1], "camera": {"eye": [0, 1.2, 1.2], "target": [0, 0, 0]},
 "lights": [{"type": "directional", "direction": [0, -1, -0.3]}],
 "objects": [{"mesh": "big.obj", "fit": true, "material": {"diffuse": [0.9, 0.6, 0.2]}}]}
JSON
cd "$OUT" || exit 1  # F12 writes its screenshots into the current folder
rm -f lightlab-*.png
line_of() { grep -nE -- "$2" "$1" | head -1 | cut -d: -f1; }

# --- frames keep coming while it loads ---
start_window "$OUT/bg.log" --no-vsync --window-size ${W}x$H --screenshot "$OUT/after.png" || finish
keys F12
wait_for_line "$OUT/bg.log" "^screenshot " 20 || fail "no screenshot before loading: $(cat "$OUT/bg.log")"
before=$(grep -m1 "^screenshot " "$OUT/bg.log" | cut -d' ' -f2-)
keys ctrl+o; sleep 1
xdotool key ctrl+a; xdotool type --delay 20 "$OUT/big.json"; keys Return
wait_for_line "$OUT/bg.log" "^loading .*big\.json" 20 || fail "the load did not start: $(cat "$OUT/bg.log")"
keys F12
for i in $(seq 300); do (( $(grep -c "^screenshot " "$OUT/bg.log") >= 2 )) && break; sleep 0.1; done
keys F12
for i in $(seq 300); do (( $(grep -c "^screenshot " "$OUT/bg.log") >= 3 )) && break; sleep 0.1; done
wait_for_line "$OUT/bg.log" "^loaded .*big\.json" 300 || fail "the big scene did not load: $(cat "$OUT/bg.log")"
shots=$(grep -n "^screenshot " "$OUT/bg.log" | sed -n 2,3p | cut -d: -f1 | tr '\n' ' ')
loaded=$(line_of "$OUT/bg.log" "^loaded .*big\.json")
read -r s2 s3 <<<"$shots"
[[ -n "$s2" && -n "$s3" ]] || fail "F12 during the load took no screenshots: $(cat "$OUT/bg.log")"
(( s2 < loaded && s3 < loaded )) || fail "the frame loop stood still while the model loaded (screenshots after 'loaded'): $(cat "$OUT/bg.log")"
during=$(grep "^screenshot " "$OUT/bg.log" | sed -n 2p | cut -d' ' -f2-)
# The progress bar: the top of the scene area differs from before the load.
convert "$before" -crop $((W - PANEL - 40))x70+$PANEL+30 +repage "$OUT/top-before.png"
convert "$during" -crop $((W - PANEL - 40))x70+$PANEL+30 +repage "$OUT/top-during.png"
(( $(differing "$OUT/top-before.png" "$OUT/top-during.png" 2%) > 500 )) || fail "no progress bar on screen while loading"
wait_frames 3
quit_window
[[ $QUIT_RC -eq 0 ]] || fail "exit $QUIT_RC after the load"
# The model is drawn: the centre of the scene area is not the big scene's green background.
px=$(convert "$OUT/after.png" -format '%[pixel:p{600,225}]' info:)
green='^s?rgb\(2[5-7],7[6-8],2[5-7]\)$'  # the background (0.1, 0.3, 0.1), give or take a rounding
[[ ! $px =~ $green ]] || fail "the model is not drawn after loading (centre $px)"
bg=$(convert "$OUT/after.png" -format '%[pixel:p{795,20}]' info:)
[[ $bg =~ $green ]] || fail "the big scene is not shown after loading (corner $bg)"

# --- a model added from the panel loads the same way, then joins the scene ---
# (the panel's model field and its button, at this window size and the
# default scene's panel layout)
start_window "$OUT/add.log" --no-vsync --window-size 1200x800 --screenshot "$OUT/added.png" || finish
xdotool mousemove --window "$WID" 110 777 click 1; wait_frames 2
xdotool type --delay 20 "$OUT/big.obj"; wait_frames 2
xdotool mousemove --window "$WID" 278 777 click 1; wait_frames 2
xdotool mousemove --window "$WID" 107 133 click 1  # the panel's Screenshot button (the keys go to the text field)
wait_for_line "$OUT/add.log" "^loaded .*big\.obj" 300 || fail "the added model did not load: $(cat "$OUT/add.log")"
shot=$(line_of "$OUT/add.log" "^screenshot "); loaded=$(line_of "$OUT/add.log" "^loaded ")
[[ -n "$shot" ]] && (( shot < loaded )) || fail "no frame while the added model loaded: $(cat "$OUT/add.log")"
xdotool mousemove --window "$WID" 1190 790; wait_frames 3
quit_window
[[ $QUIT_RC -eq 0 ]] || fail "exit $QUIT_RC after adding a model"
"$BIN" --no-vsync --window-size 1200x800 --frames 3 --screenshot "$OUT/default-1200.png" 2>/dev/null
convert "$OUT/added.png" -crop 300x120+700+400 +repage "$OUT/a.png"  # between the sphere and the teapot
convert "$OUT/default-1200.png" -crop 300x120+700+400 +repage "$OUT/b.png"
(( $(differing "$OUT/a.png" "$OUT/b.png" 2%) > 300 )) || fail "the added model is not drawn"

# --- quitting while it loads: no hang, the importer process is gone ---
start_window "$OUT/quit.log" --no-vsync --window-size ${W}x$H || finish
keys ctrl+o; sleep 1
xdotool key ctrl+a; xdotool type --delay 20 "$OUT/big.json"; keys Return
wait_for_line "$OUT/quit.log" "^loading .*big\.json" 20 || fail "the second load did not start: $(cat "$OUT/quit.log")"
sleep 0.5
children=$(pgrep -P "$WINDOW_PID" | tr '\n' ' ')
quit_window
[[ $QUIT_RC -eq 0 ]] || fail "quitting while loading: exit $QUIT_RC: $(cat "$OUT/quit.log")"
grep -q "^loaded " "$OUT/quit.log" && fail "the load finished before the quit (the model is too small for this machine?)"
for c in $children; do kill -0 "$c" 2>/dev/null && fail "the importer process $c outlived the window"; done
finish
