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
grep -q "10 of 10 steps pass" "$W/ok.txt" || fail "the solution: checklist $(cat "$W/ok.txt")"
[[ $(grep -c '^  \[ok\]' "$W/ok.txt") -eq 10 ]] || fail "the solution: ten ticks"
"$BIN" check "$D/correct_max" --json >"$W/ok.json"; rc=$?
[[ $rc -eq 0 ]] || fail "correct_max --json: exit $rc"
[[ $(json_get "$W/ok.json" '[.passed, .compile.ok, (.steps | length), all(.steps[]; .passed and .mistake == null and .pixel == null)]') == '[true,true,10,true]' ]] \
  || fail "correct_max --json: $(cat "$W/ok.json")"
"$BIN" check "$D/correct_vec3" --language hu >"$W/hu.txt" || fail "correct_vec3: exit $?"
grep -q "10 / 10 lépés kész" "$W/hu.txt" || fail "correct_vec3 --language hu: $(cat "$W/hu.txt")"

# --- One mistake: exit 1, its step failed with its id, --out writes that step's images ---
"$BIN" check "$D/mistake_normal_with_world" --json --out "$W/out" >"$W/nww.json"; rc=$?
[[ $rc -eq 1 ]] || fail "mistake_normal_with_world: exit $rc, expected 1"
# A vertex mistake fails its vertex step only; the check of both shaders together waits for it.
[[ $(json_get "$W/nww.json" '[[.steps[] | select(.state == "failed") | .id], [.steps[] | select(.state == "waiting") | [.id, .waiting_for]]]') \
   == '[["world_normal"],[["together","world_normal"]]]' ]] \
  || fail "mistake_normal_with_world: failed and waiting steps $(json_get "$W/nww.json" '[.steps[] | [.id, .state]]')"
[[ $(json_get "$W/nww.json" '[.steps[] | select(.state == "failed") | [.mistake, .mistakes, (.pixel | length)]][0]') \
   == '["normal_with_world",["normal_with_world"],2]' ]] || fail "mistake_normal_with_world: $(cat "$W/nww.json")"
for kind in student reference difference; do
  f="$W/out/world_normal-ellipsoid-$kind.png"
  [[ $(png_size "$f") == 128x128 ]] || fail "--out: $f"
done
[[ $(ls "$W/out" | wc -l) -eq 3 ]] || fail "--out: only the failed step's images, got $(ls "$W/out")"
# --- The checklist teaches: the hint under each cross, the line about the pictures ---
hint_of() { jq -r --arg id "$1" --arg l "$2" '.steps[] | select(.id == $id) | .hint[$l]' "$ROOT/exercises/lights.json"; }
title_of() { jq -r --arg id "$1" --arg l "$2" '.steps[] | select(.id == $id) | .title[$l]' "$ROOT/exercises/lights.json"; }
# after_cross FILE STEP N: the Nth line after the step's "[XX]" line
after_cross() { awk -v s="[XX] $2 " -v n="$3" 'index($0, s) && !at {at = NR} at && NR == at + n {print; exit}' "$1"; }
NR_DIR="$D/mistake_no_renormalize"
"$BIN" check "$NR_DIR" --json >"$W/nr.json"; rc=$?
[[ $rc -eq 1 ]] || fail "mistake_no_renormalize --json: exit $rc, expected 1"
mapfile -t nr_failed < <(jq -r '.steps[] | select(.state == "failed") | .id' "$W/nr.json")
[[ ${#nr_failed[@]} -ge 1 && " ${nr_failed[*]} " == *" specular "* ]] || fail "mistake_no_renormalize: failed ${nr_failed[*]}"
nr_total=$(jq '.steps | length' "$W/nr.json")
nr_passed=$(jq '[.steps[] | select(.passed)] | length' "$W/nr.json")
"$BIN" check "$NR_DIR" >"$W/nr.txt"; rc=$?
[[ $rc -eq 1 ]] || fail "mistake_no_renormalize: exit $rc, expected 1"
for id in "${nr_failed[@]}"; do
  [[ $(after_cross "$W/nr.txt" "$id" 1) == "         differs from the reference in scene "* ]] || fail "$id: no message under the cross: $(cat "$W/nr.txt")"
  [[ $(after_cross "$W/nr.txt" "$id" 2) == "         Hint: $(hint_of "$id" en)" ]] || fail "$id: no hint under the message: $(cat "$W/nr.txt")"
done
[[ $(tail -n 2 "$W/nr.txt" | head -n 1) == "$nr_passed of $nr_total steps pass, ${#nr_failed[@]} fail"* ]] \
  || fail "mistake_no_renormalize: summary $(tail -n 2 "$W/nr.txt")"
tail -n 1 "$W/nr.txt" | grep -q '^To see the failed steps as pictures, add --out FOLDER (STEP-SCENE-student.png: what your shaders drew; -reference.png: what they should draw; -difference.png: where they differ (black: equal' \
  || fail "mistake_no_renormalize: no line about --out: $(tail -n 1 "$W/nr.txt")"
# With --out the line says where; the pictures are there, three per failed step and scene.
"$BIN" check "$NR_DIR" --out "$W/nr-out" >"$W/nr-out.txt"
tail -n 1 "$W/nr-out.txt" | grep -qF "The failed steps' pictures are in $W/nr-out (STEP-SCENE-student.png" \
  || fail "--out: the line does not name the folder: $(tail -n 1 "$W/nr-out.txt")"
want=$(jq --argjson ids "$(jq -c '[.steps[] | select(.state == "failed") | .id]' "$W/nr.json")" \
  '[.steps[] | select(.id as $i | $ids | index($i)) | .scenes | length] | add * 3' "$ROOT/exercises/lights.json")
[[ $(ls "$W/nr-out" | wc -l) -eq $want ]] || fail "--out: $want pictures expected, got $(ls "$W/nr-out")"
# Hungarian: the checklist, the hint and the line, and the JSON's titles, hints and messages; ids stay.
"$BIN" check "$NR_DIR" --language hu --out "$W/nr-out-hu" >"$W/nr-hu.txt"
[[ $(after_cross "$W/nr-hu.txt" specular 1) == "         eltér a referenciától "* ]] || fail "hu: message $(cat "$W/nr-hu.txt")"
[[ $(after_cross "$W/nr-hu.txt" specular 2) == "         Tipp: $(hint_of specular hu)" ]] || fail "hu: hint $(cat "$W/nr-hu.txt")"
grep -q "^$nr_passed / $nr_total lépés kész, ${#nr_failed[@]} hibás" "$W/nr-hu.txt" || fail "hu: summary $(cat "$W/nr-hu.txt")"
tail -n 1 "$W/nr-hu.txt" | grep -qF "A hibás lépések képei itt vannak: $W/nr-out-hu (" || fail "hu: --out line $(tail -n 1 "$W/nr-hu.txt")"
"$BIN" check "$NR_DIR" --language hu --json >"$W/nr-hu.json"; rc=$?
[[ $rc -eq 1 ]] || fail "mistake_no_renormalize --language hu --json: exit $rc"
[[ $(json_get "$W/nr-hu.json" '.language') == '"hu"' ]] || fail "hu json: language $(json_get "$W/nr-hu.json" '.language')"
[[ $(json_get "$W/nr-hu.json" '[.steps[].id]') == "$(jq -c '[.steps[].id]' "$ROOT/exercises/lights.json")" ]] || fail "hu json: step ids"
[[ $(json_get "$W/nr-hu.json" '[.steps[] | [.title, .hint]]') == "$(jq -c '[.steps[] | [.title.hu, .hint.hu]]' "$ROOT/exercises/lights.json")" ]] \
  || fail "hu json: titles and hints $(json_get "$W/nr-hu.json" '[.steps[] | [.title, .hint]]')"
[[ $(json_get "$W/nr-hu.json" '[.steps[] | select(.state == "failed") | .message | startswith("eltér a referenciától")] | all') == true ]] \
  || fail "hu json: messages $(json_get "$W/nr-hu.json" '[.steps[].message]')"
[[ $(json_get "$W/nr-hu.json" '[.steps[] | [.id, .state, .scene, .mistakes, .pixel]]') == "$(json_get "$W/nr.json" '[.steps[] | [.id, .state, .scene, .mistakes, .pixel]]')" ]] \
  || fail "hu json: ids, states, scenes and mistakes differ from the English report's"
[[ $(json_get "$W/nr.json" '[.language, .steps[1].title]') == "[\"en\",\"$(title_of world_normal en)\"]" ]] || fail "en json: $(json_get "$W/nr.json" '[.language, .steps[1].title]')"
# Passed: no line about pictures; shaders that did not build have none either.
[[ $(tail -n 1 "$W/ok.txt") == "10 of 10 steps pass" ]] || fail "the solution: last line $(tail -n 1 "$W/ok.txt")"
"$BIN" check "$D/mistake_reflect_sign" >"$W/rs.txt"; rc=$?
[[ $rc -eq 1 ]] || fail "mistake_reflect_sign: exit $rc"
grep -q "it looks like reflect_sign or eye_reversed (these give the same picture here)" "$W/rs.txt" \
  || fail "mistake_reflect_sign: $(cat "$W/rs.txt")"

# --- The skeleton from exercise new: no tick; the two vertex steps and
# ambient fail (nothing of theirs is written), every later step waits ---
"$BIN" exercise new "$W/student" >"$W/new.txt" || fail "exercise new: exit $?"
[[ -f "$W/student/lights.vert" && -f "$W/student/lights.frag" ]] || fail "exercise new: files"
expect_exit 2 'lights\.vert: exists already' "$BIN" exercise new "$W/student"
"$BIN" check "$W/student" --json >"$W/skeleton.json"; rc=$?
[[ $rc -eq 1 ]] || fail "skeleton: exit $rc, expected 1"
[[ $(json_get "$W/skeleton.json" '[.compile.ok, [.steps[] | select(.state == "failed") | .id], ([.steps[] | select(.state == "waiting")] | length), ([.steps[] | select(.passed)] | length)]') \
   == '[true,["world_position","world_normal","ambient"],7,0]' ]] \
  || fail "skeleton: $(cat "$W/skeleton.json")"

# --- Shaders that do not build: exit 1, the log with file and line ---
"$BIN" check "$D/compile_error" --json >"$W/ce.json"; rc=$?
[[ $rc -eq 1 ]] || fail "compile_error: exit $rc"
[[ $(json_get "$W/ce.json" '[.compile.ok, .compile.log[0].file, (.compile.log[0].line >= 22 and .compile.log[0].line <= 24), all(.steps[]; (.passed | not) and .mistake == null)]') \
   == '[false,"lights.frag",true,true]' ]] || fail "compile_error: $(cat "$W/ce.json")"
"$BIN" check "$D/compile_error" --language hu --json >"$W/ce-hu.json"
[[ $(json_get "$W/ce-hu.json" '[.language, .steps[0].state, .steps[0].failure, .steps[0].message, .compile.log]') \
   == "[\"hu\",\"failed\",\"the shaders did not build\",\"a shaderek nem fordultak le\",$(json_get "$W/ce.json" '.compile.log')]" ]] \
  || fail "compile_error --language hu: $(cat "$W/ce-hu.json")"
"$BIN" check "$D/compile_error" >"$W/ce.txt"
grep -q -- '--out' "$W/ce.txt" && fail "compile_error: a line about pictures there are none of: $(cat "$W/ce.txt")"
bad_file() {  # FOLDER PATTERN: exit 1, the checklist's log line names the file and the problem
  local out; out=$("$BIN" check "$1" 2>&1); local rc=$?
  [[ $rc -eq 1 ]] || fail "$1: exit $rc, expected 1 ($out)"
  grep -Eq -- "$2" <<<"$out" || fail "$1: '$out' does not match /$2/"
}
bad_file "$D/empty" 'lights\.frag: the file is empty'
bad_file "$D/binary" 'lights\.frag(:[0-9]+)?: not a text file'
bad_file "$D/missing_main" 'lights\.frag: no main function'
bad_file "$D/wrong_type" 'lights\.frag:15: uniform Kd is declared vec3; the exercise.s interface has uniform vec4 Kd'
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
