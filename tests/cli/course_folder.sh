# The example course folder a teacher starts from (web/course/, copied by
# make web-dist; docs/web.md): its exercise file is valid and its points
# are the course's own, its solution passes it, and its scene draws with
# the model and textures beside it. The page opens the same files over
# HTTP (tests/web/run.mjs, "course").
source "$(dirname "$0")/cli_lib.bash"
C="$ROOT/web/course/week8"
W="$OUT/course_folder"
rm -rf "$W"; mkdir -p "$W"

"$BIN" check "$C/solution" --exercise "$C/exercise.json" --gradescope "$W/gradescope.json" >"$W/check.txt" 2>&1; rc=$?
[[ $rc -eq 0 ]] || fail "the course's solution: exit $rc ($(cat "$W/check.txt"))"
grep -q "10 of 10 steps pass" "$W/check.txt" || fail "the course's solution: $(cat "$W/check.txt")"
# Its points: 1 + 1 + 1 + 2 + 2 + 1 + 1 + 2 + 2 + 3 (the lab's own file gives 1 each).
[[ $(jq -c '[.score, ([.tests[].max_score] | add)]' "$W/gradescope.json") == '[16,16]' ]] \
  || fail "the course's points: $(jq -c '[.score, [.tests[].max_score]]' "$W/gradescope.json")"
# The sheet's starting point fails it, as it fails the lab's.
"$BIN" exercise --exercise "$C/exercise.json" new "$W/student" >/dev/null 2>&1 || fail "exercise new --exercise the course's file"
"$BIN" check "$W/student" --exercise "$C/exercise.json" >"$W/skeleton.txt" 2>&1; rc=$?
[[ $rc -eq 1 ]] || fail "the skeleton against the course's exercise: exit $rc, expected 1"

# The scene: its OBJ finds its MTL, the MTL its texture, the floor its own.
"$BIN" render --scene "$C/scene.json" --size 160x120 --out "$W/scene.png" 2>"$W/render.err" || fail "render the course's scene: $(cat "$W/render.err")"
[[ $(png_size "$W/scene.png") == 160x120 ]] || fail "the course's scene: $(png_size "$W/scene.png")"
[[ ! -s $W/render.err ]] || fail "the course's scene warns: $(cat "$W/render.err")"
finish
