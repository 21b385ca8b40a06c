# lightlab exercise new and lightlab check (docs/exercise.md): exit codes
# 0 / 1 / 2, the checklist, the JSON object, --out's PNGs, the skeleton,
# every kind of bad student file, and an endless loop stopped by the time limit.
source "$(dirname "$0")/cli_lib.bash"
D="$ROOT/tests/data/exercise"
SOL="$ROOT/exercises/solutions/lights"  # the exercise's own solution: as the sheet writes it
W="$OUT/exercise"
rm -rf "$W"; mkdir -p "$W"

# json_get FILE JQ-FILTER: print the value, compactly (jq -c).
json_get() { jq -c "$2" "$1"; }

# --- A correct folder: exit 0, every step ticked, the JSON says so ---
"$BIN" check "$SOL" >"$W/ok.txt" 2>"$W/ok.err"; rc=$?
[[ $rc -eq 0 ]] || fail "the solution: exit $rc, expected 0 ($(cat "$W/ok.txt" "$W/ok.err"))"
grep -q "9 of 9 steps pass" "$W/ok.txt" || fail "the solution: checklist $(cat "$W/ok.txt")"
[[ $(grep -c '^  \[ok\]' "$W/ok.txt") -eq 9 ]] || fail "the solution: nine ticks"
"$BIN" check "$D/correct_max" --json >"$W/ok.json"; rc=$?
[[ $rc -eq 0 ]] || fail "correct_max --json: exit $rc"
[[ $(json_get "$W/ok.json" '[.passed, .compile.ok, (.steps | length), all(.steps[]; .passed and .mistake == null and .pixel == null)]') == '[true,true,9,true]' ]] \
  || fail "correct_max --json: $(cat "$W/ok.json")"
"$BIN" check "$D/correct_vec3" --language hu >"$W/hu.txt" || fail "correct_vec3: exit $?"
grep -q "9 / 9 lépés kész" "$W/hu.txt" || fail "correct_vec3 --language hu: $(cat "$W/hu.txt")"

# --- One mistake: exit 1, its step failed with its id, --out writes that step's images ---
"$BIN" check "$D/mistake_normal_with_world" --json --out "$W/out" >"$W/nww.json"; rc=$?
[[ $rc -eq 1 ]] || fail "mistake_normal_with_world: exit $rc, expected 1"
[[ $(json_get "$W/nww.json" '[.steps[] | select(.passed | not) | .id]') == '["world_normal"]' ]] \
  || fail "mistake_normal_with_world: failed steps $(json_get "$W/nww.json" '[.steps[] | select(.passed | not) | .id]')"
[[ $(json_get "$W/nww.json" '[.steps[] | select(.passed | not) | [.mistake, .mistakes, (.pixel | length)]][0]') \
   == '["normal_with_world",["normal_with_world"],2]' ]] || fail "mistake_normal_with_world: $(cat "$W/nww.json")"
for kind in student reference difference; do
  f="$W/out/world_normal-ellipsoid-$kind.png"
  [[ $(png_size "$f") == 128x128 ]] || fail "--out: $f"
done
[[ $(ls "$W/out" | wc -l) -eq 3 ]] || fail "--out: only the failed step's images, got $(ls "$W/out")"
"$BIN" check "$D/mistake_reflect_sign" >"$W/rs.txt"; rc=$?
[[ $rc -eq 1 ]] || fail "mistake_reflect_sign: exit $rc"
grep -q "it looks like reflect_sign or eye_reversed (these give the same picture here)" "$W/rs.txt" \
  || fail "mistake_reflect_sign: $(cat "$W/rs.txt")"

# --- The skeleton from exercise new: every step fails (none is done yet) ---
"$BIN" exercise new "$W/student" >"$W/new.txt" || fail "exercise new: exit $?"
[[ -f "$W/student/lights.vert" && -f "$W/student/lights.frag" ]] || fail "exercise new: files"
expect_exit 2 'lights\.vert: exists already' "$BIN" exercise new "$W/student"
"$BIN" check "$W/student" --json >"$W/skeleton.json"; rc=$?
[[ $rc -eq 1 ]] || fail "skeleton: exit $rc, expected 1"
[[ $(json_get "$W/skeleton.json" '[.compile.ok, ([.steps[] | select(.passed | not)] | length)]') == '[true,9]' ]] \
  || fail "skeleton: $(cat "$W/skeleton.json")"

# --- Shaders that do not build: exit 1, the log with file and line ---
"$BIN" check "$D/compile_error" --json >"$W/ce.json"; rc=$?
[[ $rc -eq 1 ]] || fail "compile_error: exit $rc"
[[ $(json_get "$W/ce.json" '[.compile.ok, .compile.log[0].file, (.compile.log[0].line >= 22 and .compile.log[0].line <= 24), all(.steps[]; (.passed | not) and .mistake == null)]') \
   == '[false,"lights.frag",true,true]' ]] || fail "compile_error: $(cat "$W/ce.json")"
bad_file() {  # FOLDER PATTERN: exit 1, the checklist's log line names the file and the problem
  local out; out=$("$BIN" check "$1" 2>&1); local rc=$?
  [[ $rc -eq 1 ]] || fail "$1: exit $rc, expected 1 ($out)"
  grep -Eq -- "$2" <<<"$out" || fail "$1: '$out' does not match /$2/"
}
bad_file "$D/empty" 'lights\.frag: the file is empty'
bad_file "$D/binary" 'lights\.frag(:[0-9]+)?: not a text file'
bad_file "$D/missing_main" 'lights\.frag: no main function'
bad_file "$D/wrong_type" 'lights\.frag:10: uniform light_pos is declared vec3; the exercise.s interface has uniform vec4 light_pos'
bad_file "$D/include_passwd" 'lights\.frag:3: #include is not allowed'
bad_file "$D/syntax_error_vert" 'lights\.vert:18: .*error'

# --- Files as students save them: a BOM passes; no #version passes, with the warning in the JSON ---
"$BIN" check "$D/solution_bom" >"$W/bom.txt" || fail "solution_bom: exit $?: $(cat "$W/bom.txt")"
"$BIN" check "$D/no_version" --json >"$W/nv.json" || fail "no_version: exit $?: $(cat "$W/nv.json")"
[[ $(json_get "$W/nv.json" '[.passed, .warnings[0].file, .warnings[0].message]') \
   == '[true,"lights.frag","no #version line: compiled as #version 330 core"]' ]] || fail "no_version: $(cat "$W/nv.json")"
mkdir -p "$W/long"; cp "$SOL/lights.vert" "$W/long/"
{ cat "$SOL/lights.frag"; for i in $(seq 40000); do echo "// padding line $i"; done; } >"$W/long/lights.frag"
bad_file "$W/long" 'lights\.frag: [0-9]+ bytes: longer than a shader may be here'

# --- An endless loop: stopped by the time limit, exit 1 ---
start=$(date +%s)
"$BIN" check "$D/endless_loop" --timeout 2 --json >"$W/loop.json"; rc=$?
[[ $rc -eq 1 ]] || fail "endless_loop: exit $rc, expected 1"
(( $(date +%s) - start < 30 )) || fail "endless_loop: the time limit did not stop it"
[[ $(json_get "$W/loop.json" '[.finished, .passed, .steps[0].message]') \
   == '[false,false,"the shaders did not finish within 2 s (an endless loop?)"]' ]] || fail "endless_loop: $(cat "$W/loop.json")"

# --- Bad command lines and folders: exit 2, one line ---
expect_exit 2 'only_vertex: no lights\.frag' "$BIN" check "$D/only_vertex"
expect_exit 2 'nosuch: not a folder' "$BIN" check "$W/nosuch"
expect_exit 2 '' "$BIN" check
expect_exit 2 '' "$BIN" check "$SOL" --timeout 0
expect_exit 2 'not a folder' "$BIN" exercise new "$SOL/lights.vert"
# The window refuses the same folders before it opens (no display needed).
expect_exit 2 'exercise: a folder is needed' "$BIN" exercise
expect_exit 2 'nosuch: not a folder' "$BIN" exercise "$W/nosuch"
expect_exit 2 'only_vertex: no lights\.frag' "$BIN" exercise "$D/only_vertex"
finish
