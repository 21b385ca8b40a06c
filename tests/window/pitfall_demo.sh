# Every classic mistake is visible where it is shown: in the pitfall split
# on the default scene (nothing scaled non-uniformly), normals by world
# change nothing, and the window says so with a demonstration button; the
# button opens scenes/demos/normal-with-world.json with the mistake on, where
# the two halves differ plainly; "Back to your scene" brings the user's scene
# back (with the camera as it was).
source "$(dirname "$0")/window_lib.bash"
W=1000; H=500
args=(--no-panel --no-vsync --window-size ${W}x$H --view pitfall-split --pitfall normal_with_world)
button_of() {  # the "(x, y)" of the last matching line
  grep -E "$2" "$1" | tail -1 | sed -E 's/.*button at \(([0-9]+), ([0-9]+)\)$/\1 \2/'
}
halves_differ() {  # PNG: pixels differing by > 8% between the two halves (4-pixel gap), below the labels, above the notice
  local half=$(( (W - 4) / 2 ))
  convert "$1" -crop $((half - 20))x$((H - 200))+10+40 +repage "$OUT/left.png"
  convert "$1" -crop $((half - 20))x$((H - 200))+$((half + 4 + 10))+40 +repage "$OUT/right.png"
  differing "$OUT/left.png" "$OUT/right.png" 8%
}
cd "$OUT" || exit 1
rm -f lightlab-*.png
start_window "$OUT/demo.log" "${args[@]}" || finish
wait_for_line "$OUT/demo.log" "^pitfall-split: normal_with_world does not show on this scene .*demonstration button at" 20 ||
  fail "the split does not say the default scene cannot show normals by world: $(cat "$OUT/demo.log")"
keys F12
wait_for_line "$OUT/demo.log" "^screenshot " 10 || fail "no screenshot"
same=$(grep -m1 "^screenshot " "$OUT/demo.log" | cut -d' ' -f2-)
(( $(halves_differ "$same") < 200 )) || fail "the default scene's halves differ although the window says they do not"
read -r bx by <<<"$(button_of "$OUT/demo.log" "demonstration button at")"
xdotool mousemove --window "$WID" "$bx" "$by" click 1; wait_frames 4
wait_for_line "$OUT/demo.log" "^loaded .*scenes/demos/normal-with-world\.json" 10 ||
  fail "the demonstration button loaded nothing: $(cat "$OUT/demo.log")"
wait_for_line "$OUT/demo.log" "^pitfall-split: showing the demonstration .*back button at" 10 ||
  fail "no way back is offered: $(cat "$OUT/demo.log")"
xdotool mousemove --window "$WID" 5 5; wait_frames 3
keys F12
for _ in $(seq 100); do (( $(grep -c "^screenshot " "$OUT/demo.log") >= 2 )) && break; sleep 0.1; done
shown=$(grep "^screenshot " "$OUT/demo.log" | sed -n 2p | cut -d' ' -f2-)
[[ -n $shown ]] || fail "no screenshot of the demonstration"
(( $(halves_differ "$shown") > 2000 )) || fail "the demonstration's halves do not differ plainly"
read -r bx by <<<"$(button_of "$OUT/demo.log" "back button at")"
xdotool mousemove --window "$WID" "$bx" "$by" click 1; wait_frames 4
wait_for_line "$OUT/demo.log" "^back to .*scenes/default\.json" 10 || fail "Back did not bring the scene back: $(cat "$OUT/demo.log")"
quit_window
[[ $QUIT_RC -eq 0 ]] || fail "exit $QUIT_RC"
finish
