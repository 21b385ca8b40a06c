# lightlab render and grid: outputs, sizes, overrides and exit codes.
source "$(dirname "$0")/cli_lib.bash"

# --- render ---
rm -f "$OUT/r.png"
"$BIN" render --out "$OUT/r.png" --size 160x120 --msaa 0 >/dev/null || fail "render of the default scene"
[[ $(png_size "$OUT/r.png") == 160x120 ]] || fail "render size: $(png_size "$OUT/r.png")"
"$BIN" render --out "$OUT/r-default.png" >/dev/null || fail "render with default size"
[[ $(png_size "$OUT/r-default.png") == 800x600 ]] || fail "default size is 800x600"

# The flags override the scene: a flat-shaded image differs from the Phong one.
"$BIN" render --out "$OUT/flat.png" --size 160x120 --shading flat --msaa 0 >/dev/null
"$BIN" render --out "$OUT/ambient.png" --size 160x120 --terms a --msaa 0 >/dev/null
"$BIN" render --out "$OUT/blinn.png" --size 160x120 --specular-model blinn --msaa 0 >/dev/null
"$BIN" render --out "$OUT/blinn_normalized.png" --size 160x120 --specular-model blinn_normalized --msaa 0 >/dev/null
for f in flat ambient blinn blinn_normalized; do
  diff=$(compare -metric AE "$OUT/r.png" "$OUT/$f.png" null: 2>&1 || true)
  [[ "${diff%% *}" -gt 50 ]] || fail "--$f override changes the image (differing pixels: $diff)"
done

# --- grid ---
"$BIN" grid --out "$OUT/g.png" --cell 120x90 --msaa 0 >/dev/null || fail "grid of the default scene"
size=$(png_size "$OUT/g.png"); w=${size%x*}; h=${size#*x}
(( w > 3 * 120 && w < 3 * 120 + 200 && h > 3 * 90 && h < 3 * 90 + 80 )) || fail "grid size $size for 120x90 cells"

# --- help ---
"$BIN" --help | grep -q render || fail "--help lists render"
"$BIN" render --help | grep -q -- --specular-model || fail "render --help lists --specular-model"
"$BIN" grid --help | grep -q -- --cell || fail "grid --help lists --cell"

# --- bad options: exit 2, one line ---
expect_exit 2 "size" "$BIN" render --out "$OUT/x.png" --size 0x10
expect_exit 2 "size" "$BIN" render --out "$OUT/x.png" --size big
expect_exit 2 "shading" "$BIN" render --out "$OUT/x.png" --shading toon
expect_exit 2 "terms" "$BIN" render --out "$OUT/x.png" --terms s
expect_exit 2 "msaa" "$BIN" render --out "$OUT/x.png" --msaa 99
expect_exit 2 "out" "$BIN" render
expect_exit 2 "nosuch" "$BIN" render --out "$OUT/x.png" --scene /nosuch.json
expect_exit 2 "" "$BIN" frobnicate
[[ ! -e "$OUT/x.png" ]] || fail "a failed render leaves no output file"

# --- bad scene files: exit 2, one line naming the file and the problem ---
printf '{"objects": [{"shape": "sphere", "material": {"shininess": "high"}}]}' > "$OUT/bad.json"
expect_exit 2 'bad\.json: objects\[0\]\.material\.shininess: expected a number' \
  "$BIN" render --scene "$OUT/bad.json" --out "$OUT/x.png"
printf '{"lights": [ {"type": "point",, } ]}' > "$OUT/syntax.json"
expect_exit 2 'syntax\.json: line 1' "$BIN" render --scene "$OUT/syntax.json" --out "$OUT/x.png"
printf '{"objects": [{"mesh": "missing.obj"}]}' > "$OUT/nomesh.json"
expect_exit 2 'missing\.obj' "$BIN" render --scene "$OUT/nomesh.json" --out "$OUT/x.png"
expect_exit 2 'cannot write|does not exist' "$BIN" render --out /nosuch-dir/x.png
[[ ! -e "$OUT/x.png" ]] || fail "a failed render leaves no output file"

# An existing output survives a failed render untouched.
cp "$OUT/r.png" "$OUT/keep.png"; before=$(md5sum < "$OUT/keep.png")
"$BIN" render --scene "$OUT/bad.json" --out "$OUT/keep.png" 2>/dev/null
[[ $(md5sum < "$OUT/keep.png") == "$before" ]] || fail "failed render changed an existing output"

# The shadow map view of the default scene (its directional light casts shadows).
"$BIN" render --out "$OUT/s.png" --size 64x48 --shadow-map "$OUT/shadowmap.png" >/dev/null || fail "render --shadow-map"
[[ $(png_size "$OUT/shadowmap.png") == 512x512 ]] || fail "shadow map view is 512x512"
printf '{"objects": [{"shape": "sphere"}]}' > "$OUT/noshadow.json"
expect_exit 2 'no light casts shadows' "$BIN" render --scene "$OUT/noshadow.json" --out "$OUT/x.png" --shadow-map "$OUT/y.png"

finish
