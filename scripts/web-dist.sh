#!/usr/bin/env bash
# The folder a teacher copies to any static host (make web-dist,
# docs/web.md): the web build's page (index.html, index.js, index.wasm,
# index.data with the default scenes and the lab's exercise, page.js, the
# exercise's editor.js), the
# course's index page course.html and an example course/ folder (a scene
# with its model and textures, an exercise with its points and solution),
# then the same as one zip beside it. Both are made under a temporary name
# and renamed when whole.
#   scripts/web-dist.sh WEB_BUILD OUT_DIR
set -euo pipefail
web=${1:?web build folder} out=${2:?output folder}
root=$(cd "$(dirname "$0")/.." && pwd)
for f in index.html index.js index.wasm index.data page.js editor.js; do
  [[ -f $web/$f ]] || { echo "web-dist: $web/$f missing (make web)" >&2; exit 1; }
done
mkdir -p "$out"
out=$(cd "$out" && pwd)
tmp=$(mktemp -d "$out/.lightlab-web-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/lightlab-web"
cp "$web"/index.{html,js,wasm,data} "$web/page.js" "$web/editor.js" "$root/web/course.html" "$tmp/lightlab-web/"
cp -r "$root/web/course" "$tmp/lightlab-web/course"
(cd "$tmp" && python3 -m zipfile -c lightlab-web.zip lightlab-web)
rm -rf "$out/lightlab-web"
mv "$tmp/lightlab-web" "$out/lightlab-web"
mv "$tmp/lightlab-web.zip" "$out/lightlab-web.zip"
size=$(du -sb "$out/lightlab-web" | cut -f1)
echo "web-dist: $out/lightlab-web/ ($((size / 1024)) KiB) and $out/lightlab-web.zip" >&2
