#!/usr/bin/env bash
# docs/controls.md's "Keys" table is the window's key table
# (src/app/key_bindings.cpp) as `lightlab keys` prints it: every binding
# documented with what it does, and no documented key the window lacks.
source "$(dirname "$0")/cli_lib.bash"

"$BIN" keys >"$OUT/keys.md" 2>"$OUT/keys.err" || fail "lightlab keys exited $?: $(cat "$OUT/keys.err")"
rows=$(grep -c '^| `' "$OUT/keys.md")
(( rows >= 20 )) || fail "lightlab keys listed $rows bindings: $(cat "$OUT/keys.md")"
grep -q '^| `Ctrl+S` | save ' "$OUT/keys.md" || fail "lightlab keys has no Ctrl+S row: $(cat "$OUT/keys.md")"

# The table under "## Keys", up to the next heading.
awk '/^## / { on = ($0 == "## Keys"); next } on && /^\|/' "$ROOT/docs/controls.md" >"$OUT/keys-doc.md"
if ! diff -u "$OUT/keys-doc.md" "$OUT/keys.md" >"$OUT/keys.diff"; then
  fail "docs/controls.md's Keys table differs from the window's key table (lightlab keys; - docs, + table):
$(cat "$OUT/keys.diff")"
fi
finish
