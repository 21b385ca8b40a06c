# While the panel repeats the last frame's, the window presents only the
# views (GLX_MESA_copy_sub_buffer, platform/sdl_window.hpp): what the screen
# shows must still be the whole frame, the panel's changes included.
source "$(dirname "$0")/window_lib.bash"
size=640x400
args=(--no-vsync --window-size $size)

# --timing counts the frames that kept the panel on screen; the last frame
# (a screenshot's) and the first are sent whole.
line=$(timeout 120 "$BIN" "${args[@]}" --frames 60 --timing 2>/dev/null | tail -1)
kept=$(jq -r .ui_kept <<<"$line")
(( kept > 30 )) || fail "a still panel should be kept on screen most frames: $line"
line=$(LIGHTLAB_FULL_PRESENT=1 timeout 120 "$BIN" "${args[@]}" --frames 40 --timing 2>/dev/null | tail -1)
[[ $(jq -r .ui_kept <<<"$line") == 0 ]] || fail "LIGHTLAB_FULL_PRESENT=1 still presented regions: $line"

# The screen against the frame the window itself saves at the end.
start_window "$OUT/run.log" "${args[@]}" --screenshot "$OUT/last.png" || finish
wait_frames 8
import -window "$WID" "$OUT/screen-before.png"
keys 2   # Gouraud: a radio button in the panel and the view change
wait_frames 8
import -window "$WID" "$OUT/screen-after.png"
quit_window
[[ $QUIT_RC -eq 0 ]] || fail "exit $QUIT_RC ($(cat "$OUT/run.log"))"
crop() { convert "$1" -crop 400x400+0+0 +repage "$2"; }
crop "$OUT/screen-before.png" "$OUT/panel-before.png"
crop "$OUT/screen-after.png" "$OUT/panel-after.png"
crop "$OUT/last.png" "$OUT/panel-last.png"
"$BIN" --no-panel "${args[@]}" --frames 3 --screenshot "$OUT/nopanel.png" 2>/dev/null || fail "--no-panel run"
crop "$OUT/nopanel.png" "$OUT/panel-none.png"
(( $(differing "$OUT/panel-none.png" "$OUT/panel-after.png") > 5000 )) || fail "the panel is not on screen"
(( $(differing "$OUT/panel-before.png" "$OUT/panel-after.png") > 30 )) || fail "the panel's change did not reach the screen"
# On screen after the key is the last frame, but for the frame time's
# figures (a few hundred pixels of text).
n=$(differing "$OUT/screen-after.png" "$OUT/last.png" 1%)
(( n < 1500 )) || fail "the screen differs from the window's last frame in $n pixels"
finish
