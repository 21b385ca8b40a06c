#!/usr/bin/env bash
# The web build's toolchain and sources (docs/web.md), installed where missing:
#   - Debian's emscripten and Chromium (the browser tests), and the
#     header-only libraries the web build shares with the desktop one;
#   - the sources of SDL2 and Dear ImGui 1.86, from Debian's own source
#     packages (apt-get source; a deb-src entry is added for Debian's
#     archive if none is there), unpacked under DEST (default build-web/deps).
# Debian ships those two as compiled libraries only; the browser needs them
# compiled to WebAssembly, which web/CMakeLists.txt does from these sources.
#   scripts/web-deps.sh [DEST]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
dest=${1:-$here/../build-web/deps}
"$here/install-deps.sh" emscripten chromium libtinyobjloader-dev libtinygltf-dev dpkg-dev
mkdir -p "$dest"
dest=$(cd "$dest" && pwd)
have_sources() { [[ -f $dest/SDL2/include/SDL_config_emscripten.h && -f $dest/imgui/imgui.cpp ]]; }
have_sources && exit 0

sudo=""
[[ $(id -u) -ne 0 ]] && sudo=sudo
if ! apt-get source --print-uris -qq libsdl2 >/dev/null 2>&1; then
  # Debian's archive, as the machine's own binary entries name it.
  echo "web-deps: adding a deb-src entry for Debian's archive (/etc/apt/sources.list.d/lightlab-deb-src.sources)" >&2
  $sudo tee /etc/apt/sources.list.d/lightlab-deb-src.sources >/dev/null <<'SRC'
Types: deb-src
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
  $sudo apt-get update -qq
fi
work=$(mktemp -d "$dest/.fetch-XXXXXX")
trap 'rm -rf "$work"' EXIT
(cd "$work" && apt-get source -qq --download-only libsdl2 imgui >/dev/null 2>&1) ||
  { echo "web-deps: apt-get source libsdl2 imgui failed (is Debian's archive reachable?)" >&2; exit 1; }
tar -xf "$work"/libsdl2_*.orig.tar.* -C "$work"
tar -xf "$work"/imgui_*.orig.tar.* -C "$work"
rm -rf "$dest/SDL2" "$dest/imgui"
mv "$work"/SDL2-*/ "$dest/SDL2"
mv "$work"/imgui-*/ "$dest/imgui"
have_sources || { echo "web-deps: the unpacked sources lack SDL_config_emscripten.h or imgui.cpp" >&2; exit 1; }
echo "web-deps: SDL2 and ImGui sources in $dest" >&2
