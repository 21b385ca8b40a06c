#!/usr/bin/env bash
# `make run`: the interactive window on the default scene when a display is
# there; without one, the default scene's comparison table as a PNG.
set -euo pipefail
bin=${1:-build/lightlab}
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]]; then
  exec "$bin"
fi
out=$(dirname "$bin")/out/default-grid.png
mkdir -p "$(dirname "$out")"
echo "make run: no display, rendering the default scene's comparison table instead" >&2
"$bin" grid --out "$out"
