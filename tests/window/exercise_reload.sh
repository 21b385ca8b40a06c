# lightlab exercise DIR (docs/exercise.md): the window checks the student's
# folder in the background and refreshes the checklist after each save. A
# shader with one mistake fails its step; saving the fixed file turns that
# cross into a tick; a shader that never finishes is reported and the
# window goes on with the last good program. Screenshots: the split view
# (student | reference | difference) before and after the fix.
source "$(dirname "$0")/window_lib.bash"
D="$ROOT/tests/data/exercise"
SOL="$ROOT/exercises/solutions/lights"
S="$OUT/student"
rm -rf "$S"; mkdir -p "$S"
cp "$D/mistake_normal_with_world/lights.vert" "$D/mistake_normal_with_world/lights.frag" "$S/"
cd "$OUT"; rm -f lightlab-exercise-*.png

start_window "$OUT/run.log" exercise "$S" --window-size 1280x720 || finish
wait_for_line "$OUT/run.log" "exercise: 8 of 10 steps pass" 30 || fail "the first check: $(cat "$OUT/run.log")"
wait_for_line "$OUT/run.log" "exercise: shaders reloaded" 10 || fail "the student's program was not built: $(cat "$OUT/run.log")"
keys F12
wait_for_line "$OUT/run.log" "screenshot lightlab-exercise-1.png" 5 || fail "F12 wrote no screenshot"

# --- A click on the cross: the pixel where the step differs most (rows
# tried from the top of the checklist; a passing row does nothing) ---
for y in $(seq 90 8 200); do
  xdotool mousemove --window "$WID" 150 "$y" click 1
  wait_frames 2
  grep -q "differs most at pixel" "$OUT/run.log" && break
done
wait_for_line "$OUT/run.log" "exercise: world_normal differs most at pixel \([0-9]+, [0-9]+\): student \([0-9, ]+\), reference" 5 \
  || fail "a click on world_normal's cross shows no pixel: $(cat "$OUT/run.log")"
xdotool mousemove --window "$WID" 900 600  # the tooltip away
wait_frames 2
keys F12
wait_for_line "$OUT/run.log" "screenshot lightlab-exercise-2.png" 5 || fail "F12 wrote no screenshot of the selected step"

# --- Save the fixed vertex shader: world_normal's cross becomes a tick ---
cp "$SOL/lights.vert" "$S/lights.vert"
touch "$S/lights.vert"
wait_for_line "$OUT/run.log" "exercise: world_normal now passes" 30 || fail "the fix did not tick world_normal: $(cat "$OUT/run.log")"
wait_for_line "$OUT/run.log" "exercise: 10 of 10 steps pass" 5 || fail "not every step passes after the fix: $(cat "$OUT/run.log")"
wait_frames 3
keys F12
wait_for_line "$OUT/run.log" "screenshot lightlab-exercise-3.png" 5 || fail "F12 wrote no screenshot after the fix"
if [[ -f lightlab-exercise-1.png && -f lightlab-exercise-3.png ]]; then
  [[ $(png_size lightlab-exercise-1.png) == 1280x720 ]] || fail "screenshot size $(png_size lightlab-exercise-1.png)"
  # The checklist (the panel's top) changed: a cross became a tick.
  convert lightlab-exercise-1.png -crop 380x300+0+0 +repage "$OUT/panel-before.png"
  convert lightlab-exercise-3.png -crop 380x300+0+0 +repage "$OUT/panel-after.png"
  n=$(differing "$OUT/panel-before.png" "$OUT/panel-after.png")
  (( n > 50 )) || fail "the checklist looks the same after the fix ($n pixels differ)"
  # The three views are drawn: the student's and the reference's differ from the background.
  colours=$(convert lightlab-exercise-3.png -crop 900x400+380+0 +repage -format '%k' info:)
  (( colours > 200 )) || fail "the split view shows only $colours colours"
fi

# --- An endless loop: reported after the check's time limit; the window stays ---
reloads=$(grep -c "shaders reloaded" "$OUT/run.log")
cp "$D/endless_loop/lights.frag" "$S/lights.frag"
touch "$S/lights.frag"
wait_for_line "$OUT/run.log" "did not finish within 5 s .*the last good program stays" 30 \
  || fail "the endless loop is not reported: $(cat "$OUT/run.log")"
[[ $(grep -c "shaders reloaded" "$OUT/run.log") -eq $reloads ]] || fail "the endless loop's program was adopted"
keys F12
wait_for_line "$OUT/run.log" "screenshot lightlab-exercise-4.png" 5 || fail "the window froze after the endless loop"
quit_window
[[ $QUIT_RC -eq 0 ]] || fail "the window exited $QUIT_RC"

# --- --screenshot: the last frame written; into a folder that does not
# exist, one line naming the file and exit 2, as the main window's: the
# window still finishes (its --timing line printed), nothing thrown ---
G="$OUT/student-good"
rm -rf "$G"; mkdir -p "$G"; cp "$SOL/lights.vert" "$SOL/lights.frag" "$G/"
timeout 120 "$BIN" exercise "$G" --window-size 640x360 --frames 1 --screenshot "$OUT/exercise-last.png" 2>"$OUT/last.log" \
  || fail "exercise --screenshot: exit $? ($(cat "$OUT/last.log"))"
[[ $(png_size "$OUT/exercise-last.png") == 640x360 ]] || fail "exercise --screenshot wrote $(png_size "$OUT/exercise-last.png")"
timeout 120 "$BIN" exercise "$G" --window-size 640x360 --frames 1 --timing --screenshot "$OUT/nosuch-dir/x.png" \
  2>"$OUT/bad-shot.log" >"$OUT/bad-shot.json"
rc=$?
[[ $rc -eq 2 ]] || fail "exercise --screenshot into a missing folder exited $rc: $(cat "$OUT/bad-shot.log")"
[[ $(grep -c "nosuch-dir/x\.png: cannot write" "$OUT/bad-shot.log") -eq 1 ]] ||
  fail "exercise --screenshot into a missing folder: no one line naming the file: $(cat "$OUT/bad-shot.log")"
grep -q '^{"frames":' "$OUT/bad-shot.json" || fail "exercise --screenshot into a missing folder: the window did not finish (no --timing line)"
finish
