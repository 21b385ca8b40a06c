# Ctrl+S writes the scene back to its file, atomically, as a valid scene that
# holds what was changed in the window (here: flat shading, ambient only,
# and the camera), and renders headless to the window's own image.
source "$(dirname "$0")/window_lib.bash"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$OUT/copy"; mkdir -p "$OUT/copy"
cp -r "$ROOT/scenes" "$ROOT/assets" "$OUT/copy/"
scene="$OUT/copy/scenes/default.json"
size=400x300

start_window "$OUT/save.log" --scene "$scene" --no-panel --no-vsync --window-size $size --screenshot "$OUT/window.png" || finish
keys 1 4 ctrl+s
wait_for_line "$OUT/save.log" "saved .*default\.json" 5 || fail "Ctrl+S reported no save: $(cat "$OUT/save.log")"
quit_window
[[ $QUIT_RC -eq 0 ]] || fail "exit $QUIT_RC"
[[ $(ls "$OUT/copy/scenes") == "$(ls "$ROOT/scenes")" ]] || fail "a temporary file was left beside the scene: $(ls "$OUT/copy/scenes")"

grep -q '"shading": *"flat"' "$scene" || fail "the saved scene is not flat-shaded"
grep -q '"terms": *"a"' "$scene" || fail "the saved scene's terms are not a"
"$BIN" render --scene "$scene" --out "$OUT/saved.png" --size $size --msaa 0 2>"$OUT/render.log" >/dev/null ||
  fail "the saved scene does not load: $(cat "$OUT/render.log")"
# Compared above the "saved ..." message at the bottom of the window.
convert "$OUT/window.png" -crop 400x200+0+0 +repage "$OUT/window-top.png"
convert "$OUT/saved.png" -crop 400x200+0+0 +repage "$OUT/saved-top.png"
n=$(differing "$OUT/window-top.png" "$OUT/saved-top.png" 1%)
(( n <= 400 * 200 / 200 )) || fail "the saved scene renders differently from the window ($n pixels)"

# Saving a second time from the loaded file gives the same text (a fixed point).
cp "$scene" "$OUT/first-save.json"
start_window "$OUT/save2.log" --scene "$scene" --no-panel --no-vsync --window-size $size || finish
keys ctrl+s
wait_for_line "$OUT/save2.log" "saved" 5 || fail "second Ctrl+S"
quit_window
cmp -s "$scene" "$OUT/first-save.json" || fail "saving a loaded scene again changed it: $(diff "$OUT/first-save.json" "$scene" | head -5)"
finish
