# Nothing in the exercise window's panel is cut, at 1024x768 and 1400x860,
# in English and in Hungarian (docs/exercise.md): long checklist rows, the
# compile log and the hint wrap at the panel's edge (app/exercise_panel).
# A cut text leaves bright pixels (red or green above 0.7: white, the red
# log, the yellow warnings; ImGui's blue boxes and grey borders stay below)
# in the strip just inside the panel's right edge (x 372..379 of its 380
# points: right of where wrapped text ends, 8 points of padding), as
# tests/window/panel_labels.sh measures the main window's panel. Two
# folders: a mistake whose step has the longest title crossed (Hungarian:
# "Nincs spekuláris fény, ahol a fényforrás a felület mögött van (di <= 0)"),
# and one that does not compile (its log's lines in the panel).
XVFB_SCREEN=1600x1000x24
source "$(dirname "$0")/window_lib.bash"
D="$ROOT/tests/data/exercise"
for folder in mistake_specular_without_gate compile_error; do
  S="$OUT/$folder"
  rm -rf "$S"; mkdir -p "$S"; cp "$D/$folder/lights.vert" "$D/$folder/lights.frag" "$S/"
  for size in 1024x768 1400x860; do
    h=${size#*x}
    for lang in en hu; do
      shot="$OUT/$folder-$size-$lang.png"
      timeout 120 "$BIN" exercise "$S" --no-vsync --window-size "$size" --frames 10 --language "$lang" --screenshot "$shot" \
        2>"$OUT/$folder-$size-$lang.log" || fail "$folder $size --language $lang: exit $? ($(cat "$OUT/$folder-$size-$lang.log"))"
      [[ $(png_size "$shot") == "$size" ]] || { fail "$folder $size $lang: screenshot $(png_size "$shot")"; continue; }
      # The checklist is there (a report came): a cut row is measured, not an empty panel.
      grep -Eq "exercise: [0-9]+ of [0-9]+ steps pass" "$OUT/$folder-$size-$lang.log" ||
        fail "$folder $size $lang: no check reported: $(cat "$OUT/$folder-$size-$lang.log")"
      convert "$shot" -crop "8x${h}+372+0" +repage "$OUT/edge-$folder-$size-$lang.png"
      n=$(convert "$OUT/edge-$folder-$size-$lang.png" -fx '(r>0.7||g>0.7)?1:0' -format '%[fx:round(mean*w*h)]' info:)
      [[ $n =~ ^[0-9]+$ ]] || { fail "cannot measure $OUT/edge-$folder-$size-$lang.png"; continue; }
      (( n == 0 )) || fail "$folder $size --language $lang: $n text pixels at the panel's right edge (a text is cut): $shot"
    done
  done
done
finish
