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
export NODE_PATH=
node "$here/run.mjs" "$web" "$out/ref" "$out"
