# Resizing keeps the aspect: a sphere stays round in a wide and in a tall
# window (the projection follows the drawable's size), and the screenshot
# has the new size.
source "$(dirname "$0")/window_lib.bash"
cat > "$OUT/sphere.json" <<'JSON'
{"camera": {"eye": [0, 0, 6], "target": [0, 0, 0]}, "background": [0, 0, 0],
 "lights": [{"type": "directional", "direction": [0, 0, -1]}],
 "objects": [{"shape": "sphere", "radius": 1, "slices": 64, "stacks": 32,
              "material": {"ambient": [1, 1, 1], "diffuse": [1, 1, 1], "specular": [0, 0, 0]}}],
 "ambient": [0.3, 0.3, 0.3]}
JSON
# trimmed SHOT: width and height of the non-black part.
trimmed() { convert "$1" -bordercolor black -border 1 -fuzz 2% -trim -format '%w %h' info:; }

for size in "800 300" "300 700"; do
  set -- $size
  start_window "$OUT/resize.log" --scene "$OUT/sphere.json" --no-panel --no-vsync --window-size 400x400 \
    --screenshot "$OUT/resized-$1x$2.png" || continue
  xdotool windowsize --sync "$WID" "$1" "$2" 2>/dev/null || xdotool windowsize "$WID" "$1" "$2"
  wait_frames 4
  quit_window
  got=$(png_size "$OUT/resized-$1x$2.png")
  [[ $got == "$1x$2" ]] || fail "after resizing to $1x$2 the frame is $got"
  read -r w h < <(trimmed "$OUT/resized-$1x$2.png")
  # Round within 2 pixels (antialiasing-free edges round to whole pixels).
  (( w > 20 && h > 20 && w - h <= 2 && h - w <= 2 )) || fail "at $1x$2 the sphere is ${w}x$h, not round"
done
finish
