# The comparison views in the window: G and --grid show nine cells (measured
# as nine rectangles of scene separated by gap-grey lines), each the image
# the headless renderer makes for its row and column; the 1x3 row; the
# pitfall split (correct left, pitfalls right).
source "$(dirname "$0")/window_lib.bash"
W=640; H=480
args=(--no-panel --no-vsync --window-size ${W}x$H)
GAP='rgb(32,32,32)'

# runs_along IMG AXIS: how many runs of scene content lie between lines that
# are gap grey from end to end (AXIS x: columns, y: rows).
runs_along() {
  local scale; [[ $2 == x ]] && scale="${W}x1!" || scale="1x${H}!"
  convert "$1" -fill white +opaque "$GAP" -fill black -opaque "$GAP" -colorspace gray -scale "$scale" \
    -depth 8 txt:- | awk 'NR > 1 { v = ($0 ~ /gray\(0\)|#000000/) ? 0 : 1;
                                    if (v && !prev) runs++; prev = v } END { print runs + 0 }'
}

# --- --grid: nine cells ---
"$BIN" "${args[@]}" --grid --frames 3 --screenshot "$OUT/grid.png" 2>"$OUT/grid.log" || fail "--grid: $(cat "$OUT/grid.log")"
cols=$(runs_along "$OUT/grid.png" x); rows=$(runs_along "$OUT/grid.png" y)
[[ "$cols x $rows" == "3 x 3" ]] || fail "grid: expected 3 x 3 cells, measured $cols x $rows"

# Each cell is the headless image of its shading (row) and terms (column),
# below the label strip at the top of the cell.
cw=$(( (W - 8) / 3 )); ch=$(( (H - 8) / 3 )); label=28
r=0
for shading in flat gouraud phong; do
  c=0
  for terms in a ad ads; do
    "$BIN" render --out "$OUT/cell-$shading-$terms.png" --size ${cw}x$ch --msaa 0 --shading $shading --terms $terms >/dev/null
    geom="${cw}x$((ch - label))+$((c * (cw + 4)))+$((r * (ch + 4) + label))"
    convert "$OUT/grid.png" -crop "$geom" +repage "$OUT/win-$shading-$terms.png"
    convert "$OUT/cell-$shading-$terms.png" -crop "${cw}x$((ch - label))+0+$label" +repage "$OUT/ref-$shading-$terms.png"
    n=$(differing "$OUT/win-$shading-$terms.png" "$OUT/ref-$shading-$terms.png" 1%)
    (( n <= cw * ch / 200 )) || fail "grid cell $shading/$terms differs from the headless render in $n pixels"
    c=$((c + 1))
  done
  r=$((r + 1))
done
# And the cells are not all alike: flat/ads and phong/ads differ, a and ads differ.
(( $(differing "$OUT/win-flat-ads.png" "$OUT/win-phong-ads.png" 1%) > 200 )) || fail "grid: flat and phong cells alike"
(( $(differing "$OUT/win-phong-a.png" "$OUT/win-phong-ads.png" 1%) > 200 )) || fail "grid: a and ads cells alike"

# --- G toggles the same grid, and back ---
start_window "$OUT/g.log" "${args[@]}" --screenshot "$OUT/g.png" && { keys g; quit_window; }
n=$(differing "$OUT/g.png" "$OUT/grid.png"); (( n == 0 )) || fail "G and --grid differ in $n pixels"
start_window "$OUT/gg.log" "${args[@]}" --screenshot "$OUT/gg.png" && { keys g g; quit_window; }
[[ $(runs_along "$OUT/gg.png" x) == 1 ]] || fail "G twice: back to one view"

# --- the 1x3 row ---
"$BIN" "${args[@]}" --view row --frames 3 --screenshot "$OUT/row.png" 2>/dev/null || fail "--view row"
cols=$(runs_along "$OUT/row.png" x); rows=$(runs_along "$OUT/row.png" y)
[[ "$cols x $rows" == "3 x 1" ]] || fail "row: expected 3 x 1 cells, measured $cols x $rows"

# --- pitfall split: the left half is right, the right half shows the pitfall ---
"$BIN" "${args[@]}" --view pitfall-split --pitfall normal_with_world --pitfall normal_w1 --frames 3 --screenshot "$OUT/split.png" 2>/dev/null ||
  fail "--view pitfall-split"
hw=$(( (W - 4) / 2 ))
[[ $(runs_along "$OUT/split.png" x) == 2 ]] || fail "split: expected two views"
"$BIN" render --out "$OUT/half.png" --size ${hw}x$H --msaa 0 >/dev/null
convert "$OUT/split.png" -crop "${hw}x$((H - label))+0+$label" +repage "$OUT/split-left.png"
convert "$OUT/split.png" -crop "${hw}x$((H - label))+$((hw + 4))+$label" +repage "$OUT/split-right.png"
convert "$OUT/half.png" -crop "${hw}x$((H - label))+0+$label" +repage "$OUT/half-crop.png"
n=$(differing "$OUT/split-left.png" "$OUT/half-crop.png" 1%)
(( n <= hw * H / 200 )) || fail "split: the left (correct) half differs from the headless render in $n pixels"
n=$(differing "$OUT/split-right.png" "$OUT/half-crop.png" 1%)
(( n > 1000 )) || fail "split: the pitfall half looks like the correct one ($n differing pixels)"
finish
