# Keys 1/2/3 (shading) and 4/5/6 (terms) change the window's image, and
# each image is the one the headless renderer makes with those settings.
source "$(dirname "$0")/window_lib.bash"
size=480x360
args=(--no-panel --no-vsync --window-size $size)

shot() {  # shot NAME KEY...: open, press the keys, quit, keep the last frame
  local name=$1; shift
  start_window "$OUT/$name.log" "${args[@]}" --screenshot "$OUT/$name.png" || return
  keys "$@"
  quit_window
  [[ $QUIT_RC -eq 0 ]] || fail "$name: exit $QUIT_RC ($(cat "$OUT/$name.log"))"
  [[ $(png_size "$OUT/$name.png") == "$size" ]] || fail "$name: screenshot size $(png_size "$OUT/$name.png")"
}
shot flat 1
shot gouraud 2
shot phong 1 3   # via flat and back: the key sets the mode, not a toggle
shot ambient 4
shot ads 4 6

# Flat and Phong differ; a and ads differ; Gouraud is neither.
for pair in "flat phong" "ambient ads" "gouraud phong" "gouraud flat"; do
  set -- $pair
  n=$(differing "$OUT/$1.png" "$OUT/$2.png" 1%)
  (( n > 500 )) || fail "$1 and $2 should differ (differing pixels: $n)"
done

# The window draws what `lightlab render` draws (one sample per pixel, both
# llvmpipe): every pixel within 2 levels (fuzz 1%) except for at most 0.5%,
# for the pixels that the window's different GL context rounds otherwise.
for m in flat:--shading=flat gouraud:--shading=gouraud phong:--shading=phong ambient:--terms=a; do
  name=${m%%:*}; flag=${m#*:}
  "$BIN" render --out "$OUT/$name-headless.png" --size $size --msaa 0 "$flag" >/dev/null || fail "render $flag"
  n=$(differing "$OUT/$name.png" "$OUT/$name-headless.png" 1%)
  (( n <= 480 * 360 / 200 )) || fail "$name: the window's image differs from the headless one in $n pixels"
done

# The same as a scripted flag: --shading flat --frames 3 gives the key's image.
"$BIN" "${args[@]}" --shading flat --frames 3 --screenshot "$OUT/flat-flag.png" 2>"$OUT/flat-flag.log" ||
  fail "--shading flat --frames 3: $(cat "$OUT/flat-flag.log")"
n=$(differing "$OUT/flat.png" "$OUT/flat-flag.png")
(( n == 0 )) || fail "key 1 and --shading flat differ in $n pixels"
finish
