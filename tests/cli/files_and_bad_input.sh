# lightlab render with model and texture files from the corpus (tests/data),
# and every kind of bad input: exit 2 and one line naming the file and the
# problem, no output file. GL errors are fatal here (LIGHTLAB_GL_DEBUG).
source "$(dirname "$0")/cli_lib.bash"
D="$ROOT/tests/data"
R=(render --size 96x72 --msaa 0)

# --- Models of every format render, fitted into view ---
rm -f "$OUT/models.png"
"$BIN" "${R[@]}" --scene "$D/scenes/all_formats.json" --out "$OUT/models.png" >/dev/null 2>"$OUT/models.err" \
  || fail "all_formats.json renders ($(cat "$OUT/models.err"))"
[[ -s "$OUT/models.err" ]] && fail "all_formats.json: unexpected stderr: $(cat "$OUT/models.err")"
[[ $(png_size "$OUT/models.png") == 96x72 ]] || fail "models.png size"
# Something other than the background was drawn.
colours=$(convert "$OUT/models.png" -format '%k' info: 2>/dev/null)
(( colours > 20 )) || fail "all_formats.json: only $colours colours in the image"
"$BIN" "${R[@]}" --scene "$D/scenes/model_fit.json" --out "$OUT/fit.png" >/dev/null || fail "model_fit.json renders"

# --- A missing or broken texture: one warning naming it, a checker, exit 0 ---
for s in missing_texture broken_texture; do
  rm -f "$OUT/$s.png"
  err=$("$BIN" "${R[@]}" --scene "$D/scenes/$s.json" --out "$OUT/$s.png" 2>&1 >/dev/null); rc=$?
  [[ $rc -eq 0 ]] || fail "$s.json: exit $rc, expected 0 ($err)"
  [[ $(grep -c . <<<"$err") -eq 1 ]] || fail "$s.json: expected one warning line, got: $err"
  grep -Eq '^warning: .*(nosuch|truncated)\.png: .*checker' <<<"$err" || fail "$s.json: warning '$err'"
  # The checker is magenta and black: magenta-ish pixels are on the sphere.
  magenta=$(convert "$OUT/$s.png" -fx '(r>0.3 && b>0.3 && g<0.1*r) ? 1 : 0' -format '%[fx:mean*w*h]' info: 2>/dev/null)
  (( ${magenta%.*} > 50 )) || fail "$s.json: no visible checker ($magenta magenta pixels)"
done

# --- Bad model files: exit 2, one line naming the file ---
bad_model() {  # FILE PATTERN
  local f=$1 pattern=$2 scene="$OUT/bad-$(basename "$1").json"
  printf '{"objects": [{"mesh": "%s"}]}' "$f" > "$scene"
  rm -f "$OUT/x.png"
  expect_exit 2 "$(basename "$f" | sed 's/\./\\./g').*$pattern" "$BIN" "${R[@]}" --scene "$scene" --out "$OUT/x.png"
  [[ ! -e "$OUT/x.png" ]] || fail "$f: a refused model leaves no output"
}
bad_model "$D/broken/empty.obj" "empty file"
bad_model "$D/broken/garbage.obj" "cannot read model"
bad_model "$D/broken/truncated.glb" "cannot read model"
bad_model "$D/broken/truncated.ply" "cannot read model"
bad_model "$D/broken/bad_json.gltf" "cannot read model"
bad_model "$D/broken/points_only.obj" "no triangles"
bad_model "$D/broken/all_nan.obj" "no drawable triangles"
bad_model "$D/broken/out_of_range.obj" "out of range"
bad_model "$D/broken/huge_claim.ply" "more than the limit"
bad_model "$D/broken/huge_claim.stl" "more than the limit"
bad_model "$D/broken/huge_claim.off" "more than the limit"
bad_model "$D/broken/wrap_claim.stl" "more than the limit"
bad_model "$D/broken/prints_to_stderr.ogex" "cannot read model"  # assimp's own print silenced: still one line
bad_model "$D/models/nosuch.obj" "No such file"
bad_model "$D/models" "is a directory"

# --- The importer process: LightLab's hidden subcommand, not in --help ---
"$BIN" --help | grep -q import-model && fail "--help lists the hidden import-model"
"$BIN" import-model --model="$D/models/cube.obj" 3>"$OUT/import.bin" >"$OUT/import.out" 2>&1 \
  || fail "import-model exits 0 ($(cat "$OUT/import.out"))"
[[ $(head -c 1 "$OUT/import.bin") == R ]] || fail "import-model sends a result ('R') on descriptor 3"
[[ -s "$OUT/import.out" ]] && fail "import-model prints nothing: $(cat "$OUT/import.out")"

# A model with some bad triangles still renders, with a warning.
printf '{"objects": [{"mesh": "%s"}]}' "$D/broken/nan.obj" > "$OUT/nan.json"
err=$("$BIN" "${R[@]}" --scene "$OUT/nan.json" --out "$OUT/nan.png" 2>&1 >/dev/null); rc=$?
[[ $rc -eq 0 ]] || fail "nan.obj: exit $rc ($err)"
grep -q 'nan\.obj: 2 triangles with NaN or infinite coordinates dropped' <<<"$err" || fail "nan.obj warning: $err"

# --- Bad scene files and paths ---
expect_exit 2 "directory: .*tests/data" "$BIN" "${R[@]}" --scene "$D" --out "$OUT/x.png"
: > "$OUT/empty.json"
expect_exit 2 'empty\.json' "$BIN" "${R[@]}" --scene "$OUT/empty.json" --out "$OUT/x.png"
head -c 400 "$D/broken/garbage.obj" > "$OUT/garbage.json"
expect_exit 2 'garbage\.json' "$BIN" "${R[@]}" --scene "$OUT/garbage.json" --out "$OUT/x.png"
printf '{"objects": [{"mesh": "%s", "fit": "yes"}]}' "$D/models/cube.obj" > "$OUT/fit-type.json"
expect_exit 2 'fit-type\.json: objects\[0\]\.fit: expected true or false' \
  "$BIN" "${R[@]}" --scene "$OUT/fit-type.json" --out "$OUT/x.png"
printf '{"objects": [{"shape": "sphere", "radius": -1}]}' > "$OUT/range.json"
expect_exit 2 'range\.json: objects\[0\]\.radius' "$BIN" "${R[@]}" --scene "$OUT/range.json" --out "$OUT/x.png"
# Unknown keys: a warning naming them, the render goes on.
printf '{"objects": [{"shape": "sphere", "colour": 1}], "lihgts": []}' > "$OUT/unknown.json"
err=$("$BIN" "${R[@]}" --scene "$OUT/unknown.json" --out "$OUT/u.png" 2>&1 >/dev/null) || fail "unknown keys: exit $?"
grep -q 'objects\[0\]\.colour: unknown key' <<<"$err" || fail "unknown key colour not named: $err"
grep -q 'lihgts: unknown key' <<<"$err" || fail "unknown key lihgts not named: $err"
[[ ! -e "$OUT/x.png" ]] || fail "a failed render leaves no output file"

finish
