# Nothing in the panel is cut at its default width, in either language: a
# label too long for its row goes to the next one (same_line_if_fits in
# ui/scene_panel.cpp). A cut label leaves text, near-white pixels, in the
# strip just inside the panel's right edge (x 370..385 of its 400 points,
# left of the scrollbar); every other widget there is a dark or blue box.
# A cut label leaves dozens of such pixels; none may be there.
source "$(dirname "$0")/window_lib.bash"
for lang in en hu; do
  "$BIN" --no-vsync --window-size 1280x800 --frames 10 --language "$lang" --screenshot "$OUT/panel-$lang.png" \
    2>"$OUT/panel-$lang.log" || fail "--language $lang: $(cat "$OUT/panel-$lang.log")"
  convert "$OUT/panel-$lang.png" -crop 16x800+370+0 +repage "$OUT/edge-$lang.png"
  n=$(convert "$OUT/edge-$lang.png" -fx '(r>0.78&&g>0.78&&b>0.78)?1:0' -format '%[fx:round(mean*w*h)]' info:)
  [[ $n =~ ^[0-9]+$ ]] || fail "cannot measure $OUT/edge-$lang.png"
  (( n == 0 )) || fail "--language $lang: $n text pixels at the panel's right edge (a label is cut): $OUT/panel-$lang.png"
done
finish
