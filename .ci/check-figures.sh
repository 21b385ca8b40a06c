#!/usr/bin/env bash
# The figures check (ctest lint.figures): every figure that
# scripts/make-figures.sh makes is in docs/figures/, and each file it was made
# from is unchanged since (docs/figures/inputs.sha256): a changed scene file
# means the figure is older than its scene, and `make figures` makes it anew.
# Run from anywhere: .ci/check-figures.sh [source root].
set -uo pipefail
root="${1:-$(cd "$(dirname "$0")/.." && pwd)}"
cd "$root" || exit 2
list=docs/figures/inputs.sha256
[[ -f $list ]] || { echo "FAIL: $list is missing (make figures)"; exit 1; }
status=0
# Every figure the script writes (its "$FIG/NAME.png" outputs) is listed and present.
for name in $(grep -oE '\$FIG/[a-z0-9-]+\.png' scripts/make-figures.sh | sed 's|\$FIG/||' | sort -u); do
  [[ -f docs/figures/$name ]] || { echo "FAIL: docs/figures/$name is missing (make figures)"; status=1; }
  grep -q "^$name " "$list" || { echo "FAIL: docs/figures/$name: not in $list (make figures)"; status=1; }
done
while read -r name input sum; do
  [[ $name == \#* || -z $name ]] && continue
  if [[ ! -f $input ]]; then
    echo "FAIL: docs/figures/$name was made from $input, which is gone (make figures)"; status=1
  elif [[ $(sha256sum "$input" | cut -d' ' -f1) != "$sum" ]]; then
    echo "FAIL: docs/figures/$name is older than $input (changed since; make figures)"; status=1
  fi
done < "$list"
# Every picture the docs show is there.
for ref in $(grep -ohE '\]\((docs/)?figures/[a-z0-9-]+\.png\)' README.md docs/*.md | sed -E 's/.*figures\/([a-z0-9-]+\.png)\)/\1/' | sort -u); do
  [[ -f docs/figures/$ref ]] || { echo "FAIL: docs/figures/$ref is shown in the docs but missing"; status=1; }
done
(( status == 0 )) && echo "figures check: ok"
exit $status
