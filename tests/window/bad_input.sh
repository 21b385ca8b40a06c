# Bad input to the window: a bad scene file exits 2 with one line naming the
# file and the problem, before any window opens; so do bad window options.
source "$(dirname "$0")/window_lib.bash"
printf '{"objects": [{"shape": "sphere", "material": {"shininess": "high"}}]}' > "$OUT/bad.json"
expect_exit 2 'bad\.json: objects\[0\]\.material\.shininess: expected a number' "$BIN" --scene "$OUT/bad.json"
printf '{"lights": [{"animation": {"radius": -1}}]}' > "$OUT/bad-anim.json"
expect_exit 2 'bad-anim\.json: lights\[0\]\.animation\.radius: expected a number > 0' "$BIN" --scene "$OUT/bad-anim.json"
printf '{"objects": [{"mesh": "missing.obj"}]}' > "$OUT/nomesh.json"
expect_exit 2 'missing\.obj' "$BIN" --scene "$OUT/nomesh.json" --frames 1
expect_exit 2 'nosuch' "$BIN" --scene "$OUT/nosuch.json"
expect_exit 2 'size' "$BIN" --window-size 0x10
expect_exit 2 'frames' "$BIN" --frames 0
expect_exit 2 'view' "$BIN" --view mosaic
expect_exit 2 'pitfall' "$BIN" --pitfall wrong_normals
expect_exit 2 'language' "$BIN" --language de
expect_exit 2 'frame-time' "$BIN" --frame-time 0
# No display at all: one line, not a crash.
expect_exit 1 'SDL' env -u DISPLAY SDL_VIDEODRIVER=x11 "$BIN" --frames 1
# --screenshot into a folder that does not exist: exit 2, one line.
expect_exit 2 'nosuch-dir' "$BIN" --no-panel --frames 1 --screenshot "$OUT/nosuch-dir/x.png"
finish
