#!/usr/bin/env bash
# Installs the Debian packages of scripts/packages.txt that are missing, or
# the ones named on the command line (`make corpus-check`'s test models).
# Called by `make run` and `make test`; a no-op (and silent) when all are there.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
if (($# > 0)); then
  wanted=("$@")
else
  mapfile -t wanted < <(grep -v '^\s*#' "$here/packages.txt" | sed 's/\s*#.*//' | grep -v '^\s*$')
fi
missing=()
for pkg in "${wanted[@]}"; do
  # dpkg-query prints "install ok installed" only for a fully installed package.
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$pkg")
done
((${#missing[@]} == 0)) && exit 0
echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps: done" >&2
