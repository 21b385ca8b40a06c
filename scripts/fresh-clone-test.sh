#!/usr/bin/env bash
# A new user's first run: clones the current commit into an empty temporary
# folder, with no ../shared beside it, and runs `make test` there (the
# package install, the build and the whole suite). The ray-traced reference
# images are then not checked, and one skipped test says so; everything
# else must pass. `make test` holds the same check in less time
# (tests/plain_clone/reference_tests_skip.sh).
#   scripts/fresh-clone-test.sh [JOBS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
commit=$(git -C "$root" rev-parse HEAD)
if [[ -n $(git -C "$root" status --porcelain --untracked-files=no) ]]; then
  echo "fresh-clone-test: uncommitted changes are not part of the test (it clones $commit)" >&2
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/lightlab-fresh-XXXXXX")
trap 'rm -rf "$work"' EXIT
git clone -q --no-hardlinks "$root" "$work/lightlab"
git -C "$work/lightlab" checkout -q --detach "$commit"
if [[ -e "$work/shared" ]]; then echo "fresh-clone-test: $work/shared exists" >&2; exit 1; fi
echo "fresh-clone-test: make test in $work/lightlab (commit ${commit:0:12}, no ../shared)" >&2
cd "$work/lightlab"
make test JOBS="${1:-$(nproc)}"
