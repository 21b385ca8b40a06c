# Shaders edited while the window runs: a broken file keeps the last good
# image and reports the error with file:line (on screen and on stderr);
# fixing it reloads. The shaders are a temporary copy (LIGHTLAB_DATA_DIR).
source "$(dirname "$0")/window_lib.bash"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
DATA="$OUT/data"
rm -rf "$DATA"; mkdir -p "$DATA"
cp -r "$ROOT/shaders" "$ROOT/scenes" "$ROOT/assets" "$DATA/"
export LIGHTLAB_DATA_DIR="$DATA"
args=(--no-panel --no-vsync --window-size 480x360)

"$BIN" "${args[@]}" --frames 3 --screenshot "$OUT/good.png" 2>"$OUT/good.log" || fail "first frame: $(cat "$OUT/good.log")"

# --- break phong.frag while it runs ---
cd "$OUT"; rm -f lightlab-*.png
start_window "$OUT/run.log" "${args[@]}" || finish
cp "$DATA/shaders/phong.frag" "$OUT/phong.frag.good"
line=$(( $(wc -l < "$DATA/shaders/phong.frag") + 1 ))
echo "this is not GLSL;" >> "$DATA/shaders/phong.frag"
wait_for_line "$OUT/run.log" "shader error" 10 || fail "a broken shader is not reported on stderr: $(cat "$OUT/run.log")"
grep -Eq "phong\.frag:$line" "$OUT/run.log" || fail "the error names phong.frag:$line: $(cat "$OUT/run.log")"
keys F12
wait_for_line "$OUT/run.log" "screenshot .*lightlab-.*\.png" 5 || fail "F12 wrote no screenshot"
shot=$(ls "$OUT"/lightlab-*.png 2>/dev/null | head -1)

# --- fix it: reloaded, and the window goes on ---
cp "$OUT/phong.frag.good" "$DATA/shaders/phong.frag"
touch "$DATA/shaders/phong.frag"
wait_for_line "$OUT/run.log" "shaders reloaded" 10 || fail "a fixed shader is not reloaded: $(cat "$OUT/run.log")"
keys 1 3  # still drawing: switch modes with the reloaded programs
quit_window
[[ $QUIT_RC -eq 0 ]] || fail "the window exited $QUIT_RC after a shader error"

# The broken-shader frame is the last good image: the scene area above the
# message box (bottom of the window) is identical to the first run's.
if [[ -n "$shot" ]]; then
  convert "$shot" -crop 480x150+0+0 +repage "$OUT/broken-top.png"
  convert "$OUT/good.png" -crop 480x150+0+0 +repage "$OUT/good-top.png"
  n=$(differing "$OUT/broken-top.png" "$OUT/good-top.png")
  (( n == 0 )) || fail "with a broken shader the image changed ($n pixels)"
  # ...and the message is on screen: the bottom differs from the good image.
  convert "$shot" -crop 480x120+0+240 +repage "$OUT/broken-bottom.png"
  convert "$OUT/good.png" -crop 480x120+0+240 +repage "$OUT/good-bottom.png"
  n=$(differing "$OUT/broken-bottom.png" "$OUT/good-bottom.png")
  (( n > 300 )) || fail "no error message on screen ($n pixels differ at the bottom)"
fi

# Ctrl+R with a broken file: the same error again, no crash.
start_window "$OUT/ctrl-r.log" "${args[@]}" --shading gouraud || finish
echo "still not GLSL;" >> "$DATA/shaders/gouraud.vert"
wait_for_line "$OUT/ctrl-r.log" "shader error" 10 || fail "the broken gouraud.vert is not reported"
sleep 1  # the watcher has seen it: from now on only Ctrl+R recompiles
n_before=$(grep -c "shader error" "$OUT/ctrl-r.log")
keys ctrl+r
n_after=$(grep -c "shader error" "$OUT/ctrl-r.log")
(( n_after == n_before + 1 )) || fail "Ctrl+R did not recompile once (errors before $n_before, after $n_after)"
grep -q "gouraud\.vert:" "$OUT/ctrl-r.log" || fail "the error names gouraud.vert"
quit_window
[[ $QUIT_RC -eq 0 ]] || fail "exit $QUIT_RC after Ctrl+R with a broken shader"
finish
