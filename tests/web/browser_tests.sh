#!/usr/bin/env bash
# The browser tests (tests/web/run.mjs) with their references: the native
# program's `render --msaa 0` of the default scene in each shading mode.
#   tests/web/browser_tests.sh LIGHTLAB WEB_DIR OUT_DIR
# Installs the test's npm packages (puppeteer-core, pngjs; no browser
# download: Debian's Chromium is used) when they are missing.
set -euo pipefail
lightlab=$1 web=$2 out=$3
here=$(cd "$(dirname "$0")" && pwd)
[[ -f $web/index.html && -f $web/index.wasm ]] || { echo "browser_tests: $web has no web build (make web)" >&2; exit 1; }
if [[ ! -d $here/node_modules/puppeteer-core || ! -d $here/node_modules/pngjs ]]; then
  (cd "$here" && npm ci --no-audit --no-fund --loglevel=error)
fi
rm -rf "$out"
mkdir -p "$out/ref"
for s in flat gouraud phong; do
  "$lightlab" render --msaa 0 --size 320x240 --shading "$s" --out "$out/ref/$s.png" >/dev/null
done
root=$(cd "$here/../.." && pwd)
# The course's folder as a teacher hosts it (make web-dist), and its scene
# drawn by the native program (run.mjs, "course").
"$root/scripts/web-dist.sh" "$web" "$out/dist" 2>/dev/null
[[ -f $out/dist/lightlab-web.zip ]] || { echo "browser_tests: web-dist wrote no zip" >&2; exit 1; }
export LIGHTLAB_WEB_DIST="$out/dist/lightlab-web"
"$lightlab" render --msaa 0 --size 320x240 --scene "$root/web/course/week8/scene.json" --out "$out/ref/course-scene.png" >/dev/null
# A small class graded by the native program: its report.html is opened
# in the same Chromium (run.mjs, "grade"): Alice right, Bob with a vertex
# mistake, Carol with nothing to check, and a name that is markup.
class="$out/class"
mkdir -p "$class/Alice" "$class/Bob" "$class/Carol" "$class/Eve <img src=x onerror=alert(1)>"
cp "$root/exercises/solutions/lights/lights."{vert,frag} "$class/Alice/"
cp "$root/tests/data/exercise/mistake_normal_with_world/lights."{vert,frag} "$class/Bob/"
cp "$root/tests/data/exercise/correct_vec3/lights."{vert,frag} "$class/Eve <img src=x onerror=alert(1)>/"
echo "not finished" >"$class/Carol/readme.txt"
rc=0
"$lightlab" grade "$class" --out "$out/graded" --jobs 2 >"$out/grade.txt" 2>&1 || rc=$?
[[ $rc -eq 1 ]] || { echo "browser_tests: lightlab grade of the small class: exit $rc, expected 1 (Carol)" >&2; cat "$out/grade.txt" >&2; exit 1; }
export LIGHTLAB_GRADE_REPORT="$out/graded/report.html"
export NODE_PATH=
node "$here/run.mjs" "$web" "$out/ref" "$out"
