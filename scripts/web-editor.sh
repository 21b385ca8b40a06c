#!/usr/bin/env bash
# The exercise page's editor (web/editor/editor.js: CodeMirror 6) bundled
# into OUT/editor.js (window.LightLabEditor) by esbuild, both from npm at
# the versions web/editor/package-lock.json pins (npm ci when missing).
# Written under a temporary name and renamed when whole.
#   scripts/web-editor.sh OUT_DIR
set -euo pipefail
out=${1:?output folder}
editor=$(cd "$(dirname "$0")/../web/editor" && pwd)
if [[ ! -x $editor/node_modules/.bin/esbuild || $editor/package-lock.json -nt $editor/node_modules/.package-lock.json ]]; then
  (cd "$editor" && npm ci --no-audit --no-fund --loglevel=error)
fi
mkdir -p "$out"
tmp="$out/.editor.js.tmp-$$"
trap 'rm -f "$tmp"' EXIT
NODE_PATH= "$editor/node_modules/.bin/esbuild" "$editor/editor.js" --bundle --minify --format=iife \
  --global-name=LightLabEditor --target=es2019 --legal-comments=none --log-level=warning --outfile="$tmp"
mv "$tmp" "$out/editor.js"
