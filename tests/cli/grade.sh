# lightlab grade (docs/grading.md): a generated Moodle-style class zip
# (tests/cli/make_class.py: accents, nested and renamed files, a zip inside
# a folder, an empty submission, two identical ones, an endless loop, a
# compile error, each hostile entry) gives the expected rows, scores and
# files; grades.csv read back with Python's csv module, junit.xml with an
# XML parser, results.json with jq; two runs give the same CSV and JSON;
# nothing is written outside DIR; the exit codes 0 / 1 / 2; and
# `lightlab check --gradescope --junit` for one folder.
source "$(dirname "$0")/cli_lib.bash"
W="$OUT/grade"
rm -rf "$W" /tmp/lightlab-grade-absolute.vert; mkdir -p "$W/box"
SOL="$ROOT/exercises/solutions/lights"
D="$ROOT/tests/data/exercise"
python3 "$HERE/make_class.py" test "$ROOT" "$W/box/class.zip" || fail "make_class.py"
# Each student's time limit: what the endless loop costs. Under the
# sanitizers (make test-asan) a correct check takes seconds, not a tenth.
# (Not `ldd | grep -q`: grep quits at the first match, ldd gets SIGPIPE,
# and pipefail makes the pipeline false.)
LIMIT=4
[[ $(ldd "$BIN" 2>/dev/null) == *libasan* ]] && LIMIT=30

# --- The class: exit 1 (some submissions cannot be graded), all rows there ---
"$BIN" grade "$W/box/class.zip" --out "$W/box/out" --jobs 2 --timeout "$LIMIT" >"$W/grade.txt" 2>"$W/grade.err"; rc=$?
[[ $rc -eq 1 ]] || fail "grade: exit $rc, expected 1 ($(cat "$W/grade.txt" "$W/grade.err"))"
for f in grades.csv moodle_worksheet.csv report.html junit.xml results.json; do
  [[ -s "$W/box/out/$f" ]] || fail "grade: no $f"
done
grep -q "^graded 10 of 15 submissions in " "$W/grade.txt" || fail "grade: summary line $(tail -n 1 "$W/grade.txt")"
# Nothing outside DIR: the hostile entries went nowhere.
[[ ! -e /tmp/lightlab-grade-absolute.vert ]] || fail "an absolute entry was written"
[[ -z $(find "$W" -name 'escaped.frag') ]] || fail "an entry with .. was written: $(find "$W" -name 'escaped.frag')"
[[ $(ls "$W/box") == $'class.zip\nout' ]] || fail "written beside DIR: $(ls "$W/box")"

# --- grades.csv read back as a spreadsheet would: every row, score and cell ---
python3 - "$W/box/out/grades.csv" "$ROOT/exercises/lights.json" <<'EOF' || fail "grades.csv: see above"
import csv, json, sys
rows = {r["name"]: r for r in csv.DictReader(open(sys.argv[1], encoding="utf-8", newline=""))}
steps = [s["id"] for s in json.load(open(sys.argv[2]))["steps"]]
bad = []
def expect(what, got, want):
    if got != want: bad.append(f"{what}: {got!r}, expected {want!r}")
expect("names", sorted(rows), sorted(["Kovács Éva", "Nagy Péter", "Szabó Anna", "Tóth Gábor", "Üres Ödön",
       "Fekete Zsófia", "Fehér Zoltán", "Végtelen Vilma", "Hibás Huba", "Rossz Róbert", "Kiss Júlia",
       "Kettős Kata", "Bomba Béla", "Sok Sándor", "Bináris Bence"]))
for name in ["Kovács Éva", "Nagy Péter", "Fekete Zsófia", "Fehér Zoltán", "Rossz Róbert"]:
    r = rows.get(name, {})
    expect(name + " score", (r.get("score"), r.get("max"), r.get("status")), ("10", "10", "graded"))
    expect(name + " cells", [r.get(s) for s in steps], ["pass"] * len(steps))
r = rows.get("Kovács Éva", {})
expect("Kovács Éva id", r.get("id"), "100001")
r = rows.get("Szabó Anna", {})
expect("Szabó Anna cells", [r.get("world_normal"), r.get("together"), r.get("score")], ["fail", "waiting", "8"])
if "world_normal:normal_with_world" not in r.get("mistakes", ""): bad.append("Szabó Anna mistakes: " + r.get("mistakes", ""))
r = rows.get("Tóth Gábor", {})
expect("Tóth Gábor specular", r.get("specular"), "fail")
if "no_specular" not in r.get("mistakes", ""): bad.append("Tóth Gábor mistakes: " + r.get("mistakes", ""))
r = rows.get("Kiss Júlia", {})
expect("Kiss Júlia id", r.get("id"), "100011")
if "reflect_sign" not in r.get("mistakes", ""): bad.append("Kiss Júlia mistakes: " + r.get("mistakes", ""))
for name in ["Végtelen Vilma", "Hibás Huba"]:
    r = rows.get(name, {})
    expect(name, (r.get("status"), r.get("score"), {r.get(s) for s in steps}), ("graded", "0", {"error"}))
for name, words in [("Üres Ödön", "vertex"), ("Kettős Kata", "several"), ("Bomba Béla", ""), ("Sok Sándor", ""),
                    ("Bináris Bence", "")]:
    r = rows.get(name, {})
    expect(name + " status", (r.get("status"), r.get("score")), ("not graded", "0"))
    if not r.get("problem") or words not in r.get("problem", ""): bad.append(f"{name} problem: {r.get('problem')!r}")
print("\n".join(bad)); sys.exit(1 if bad else 0)
EOF

# --- moodle_worksheet.csv: Moodle's grading worksheet, a row per participant number ---
python3 - "$W/box/out/moodle_worksheet.csv" <<'EOF' || fail "moodle_worksheet.csv: see above"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1], encoding="utf-8", newline="")))
bad = []
need = ["Identifier", "Full name", "Grade", "Maximum Grade", "Last modified (grade)", "Feedback comments"]
if not rows or list(rows[0].keys()) != need: bad.append(f"columns {list(rows[0].keys()) if rows else None}")
by_id = {r["Identifier"]: r for r in rows}
if len(rows) != 15: bad.append(f"{len(rows)} rows, expected 15 (every student has a participant number)")
k = by_id.get("Participant 100001", {})
if (k.get("Full name"), k.get("Grade"), k.get("Maximum Grade")) != ("Kovács Éva", "10", "10"): bad.append(f"Kovács Éva: {k}")
a = by_id.get("Participant 100003", {})
if a.get("Grade") != "8" or "normal_with_world" not in a.get("Feedback comments", ""): bad.append(f"Szabó Anna: {a}")
print("\n".join(bad)); sys.exit(1 if bad else 0)
EOF

# --- results.json: the schema, the identical pair, the refusals said ---
J="$W/box/out/results.json"
[[ $(jq -c '[.version, .exercise.id, .exercise.max_score, (.students | length), (.lightlab_version | length > 0), (.gl_renderer | length > 0)]' "$J") \
   == '[1,"lights",10,15,true,true]' ]] || fail "results.json header: $(jq -c 'del(.students)' "$J" | head -c 600)"
jq -e '.identical | map(sort) | any(. == ["Fehér Zoltán_100007_assignsubmission_file_", "Fekete Zsófia_100006_assignsubmission_file_"] or
       (map(sub("/$"; "")) == ["Fehér Zoltán_100007_assignsubmission_file_", "Fekete Zsófia_100006_assignsubmission_file_"]))' "$J" >/dev/null \
  || fail "results.json identical: $(jq -c .identical "$J")"
notes_of() { jq -r --arg n "$1" '.students[] | select(.name == $n) | .notes | join(" | ")' "$J"; }
# The entry with ".." may be said as Rossz Róbert's or as the class's (on stderr and in the JSON's notes).
rossz="$(notes_of "Rossz Róbert") $(jq -r '.notes // [] | join(" | ")' "$J") $(cat "$W/grade.err")"
for word in '\.\.' 'link' 'KiB|256|large|big' ; do
  grep -Eqi -- "$word" <<<"$rossz" || fail "Rossz Róbert's notes do not mention /$word/: $rossz"
done
grep -Eqi 'bomb.zip' <<<"$(notes_of "Bomba Béla")" || fail "Bomba Béla's notes: $(notes_of "Bomba Béla")"
grep -Eqi 'many.zip' <<<"$(notes_of "Sok Sándor")" || fail "Sok Sándor's notes: $(notes_of "Sok Sándor")"
grep -Eqi 'not a text file' <<<"$(notes_of "Bináris Bence") $(jq -r '.students[] | select(.name == "Bináris Bence") | .problem' "$J")" \
  || fail "Bináris Bence: binary not said"
jq -e '.students[] | select(.name == "Kovács Éva") | .files | length == 2 and all(.sha256 | test("^[0-9a-f]{64}$"))' "$J" >/dev/null \
  || fail "results.json files: $(jq -c '.students[] | select(.name == "Kovács Éva") | .files' "$J")"
# The failed steps' pictures: under DIR/pictures/ and in the report.
[[ $(find "$W/box/out/pictures" -name 'world_normal-*-difference.png' | wc -l) -ge 1 ]] || fail "no pictures of Szabó Anna's world_normal"
grep -q 'data:image/png;base64,' "$W/box/out/report.html" || fail "report.html: no embedded pictures"

# --- junit.xml: one testsuite per student, one testcase per step, counts that add up ---
python3 - "$W/box/out/junit.xml" <<'EOF' || fail "junit.xml: see above"
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
suites = root.findall("testsuite")
bad = []
if len(suites) != 15: bad.append(f"{len(suites)} testsuites, expected 15")
for s in suites:
    cases = s.findall("testcase")
    for attr, tag in [("tests", None), ("failures", "failure"), ("errors", "error"), ("skipped", "skipped")]:
        n = len(cases) if tag is None else sum(1 for c in cases if c.find(tag) is not None)
        if int(s.get(attr, "-1")) != n: bad.append(f"{s.get('name')}: {attr}={s.get(attr)}, counted {n}")
for attr in ["tests", "failures", "errors"]:
    total = sum(int(s.get(attr)) for s in suites)
    if int(root.get(attr, "-1")) != total: bad.append(f"testsuites {attr}={root.get(attr)}, sum {total}")
names = {s.get("name") for s in suites}
loop = [s for s in suites if s.get("name", "").startswith("Végtelen Vilma")]
if not loop or int(loop[0].get("errors")) != 10: bad.append("the endless loop: not 10 errors")
print("\n".join(bad)); sys.exit(1 if bad else 0)
EOF

# --- Reproducible: a second run gives the same CSV and JSON (but for "timing") ---
cp "$W/box/out/grades.csv" "$W/first.csv"; jq -S 'del(.timing)' "$J" >"$W/first.json"
"$BIN" grade "$W/box/class.zip" --out "$W/box/out" --jobs 1 --timeout "$LIMIT" >/dev/null 2>&1; rc=$?
[[ $rc -eq 1 ]] || fail "second grade: exit $rc"
cmp -s "$W/first.csv" "$W/box/out/grades.csv" || fail "grades.csv differs between runs: $(diff "$W/first.csv" "$W/box/out/grades.csv" | head -5)"
jq -S 'del(.timing)' "$J" | cmp -s "$W/first.json" - || fail "results.json differs between runs: $(jq -S 'del(.timing)' "$J" | diff "$W/first.json" - | head -5)"

# --- A folder of folders: every submission graded, exit 0; a symlink out is refused, never read ---
C="$W/folders"; mkdir -p "$C/Alice" "$C/Bob/deep" "$W/secret"
cp "$SOL"/lights.vert "$SOL"/lights.frag "$C/Alice/"
cp "$D/mistake_no_ambient/lights.vert" "$C/Bob/deep/"
printf 'void main() { TOP_SECRET_2026 }\n' >"$W/secret/lights.frag"
ln -s "$W/secret/lights.frag" "$C/Bob/deep/lights.frag"
cp "$D/mistake_no_ambient/lights.frag" "$C/Bob/lights.frag"
"$BIN" grade "$C" --out "$W/folders-out" --jobs 2 >"$W/folders.txt" 2>&1; rc=$?
[[ $rc -eq 0 ]] || fail "grade of a folder: exit $rc, expected 0 ($(cat "$W/folders.txt"))"
grep -q '^Alice: 10/10$' "$W/folders.txt" || fail "Alice: $(cat "$W/folders.txt")"
jq -e '.students[] | select(.name == "Bob") | .graded and (.notes | join(" ") | test("link"; "i"))' "$W/folders-out/results.json" >/dev/null \
  || fail "Bob's symlink: $(jq -c '.students[] | select(.name == "Bob") | [.graded, .notes, .problem]' "$W/folders-out/results.json")"
grep -rq TOP_SECRET_2026 "$W/folders-out" && fail "the symlinked file was read into the outputs"

# --- Bad input: exit 2, one line ---
expect_exit 2 'nothing-here.*no such' "$BIN" grade "$W/nothing-here.zip" --out "$W/o2"
printf 'not a zip' >"$W/box2.zip"
expect_exit 2 'box2.zip' "$BIN" grade "$W/box2.zip" --out "$W/o3"
mkdir -p "$W/teacher"; echo keep >"$W/teacher/notes.txt"
expect_exit 2 'teacher.*not empty' "$BIN" grade "$C" --out "$W/teacher"
[[ $(cat "$W/teacher/notes.txt") == keep ]] || fail "a teacher's file was touched"
expect_exit 2 'inside' "$BIN" grade "$C" --out "$C/Alice/out"
expect_exit 2 '' "$BIN" grade "$C" --out "$W/o4" --jobs 0
expect_exit 2 '' "$BIN" grade "$C"

# --- One folder for an autograder: Gradescope's results.json and JUnit ---
"$BIN" check "$D/mistake_no_specular" --gradescope "$W/gs.json" --junit "$W/one.xml" >/dev/null; rc=$?
[[ $rc -eq 1 ]] || fail "check --gradescope: exit $rc, expected 1"
jq -e '(.score == ([.tests[].score] | add)) and (.tests | length == 10) and all(.tests[]; .status == "passed" or .status == "failed")
       and ([.tests[].max_score] | add == 10) and (.score < 10)' "$W/gs.json" >/dev/null || fail "gradescope json: $(cat "$W/gs.json")"
python3 -c "import sys, xml.etree.ElementTree as ET; r = ET.parse(sys.argv[1]).getroot(); s = r if r.tag == 'testsuite' else r.find('testsuite'); sys.exit(0 if len(s.findall('testcase')) == 10 else 1)" "$W/one.xml" \
  || fail "check --junit: $(head -c 400 "$W/one.xml")"
"$BIN" check "$SOL" --gradescope "$W/gs-ok.json" >/dev/null || fail "check --gradescope of the solution: exit $?"
[[ $(jq '.score' "$W/gs-ok.json") == 10 ]] || fail "the solution's Gradescope score: $(jq .score "$W/gs-ok.json")"
mkdir -p "$W/half"; cp "$SOL/lights.vert" "$W/half/"
"$BIN" check "$W/half" --gradescope "$W/gs-half.json" >/dev/null 2>&1; rc=$?
[[ $rc -eq 2 ]] || fail "check of a folder without lights.frag: exit $rc, expected 2"
[[ $(jq '[.score, (.tests | length)]' -c "$W/gs-half.json") == '[0,1]' ]] || fail "Gradescope of a missing file: $(cat "$W/gs-half.json")"
finish
