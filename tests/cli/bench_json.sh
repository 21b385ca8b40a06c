#!/usr/bin/env bash
# `lightlab bench`: one valid JSON object on stdout with the documented keys
# (docs/performance.md), no heap allocation per frame in the steady state,
# the many-lights path culled, and bad input as one line with exit 2.
# Timings are never asserted: only that they are there and positive.
source "$(dirname "$0")/cli_lib.bash"

KEYS='["scene","size","grid","shading","msaa","frames","median_ms","p95_ms","cpu_ms","fps","triangles","lights","light_culling","peak_rss_kb","allocations_per_frame","gl_renderer"]'

# check_json FILE JQ_CONDITION DESCRIPTION
check_json() {
  if ! jq -e . "$1" >/dev/null 2>&1; then fail "$3: not valid JSON: $(cat "$1")"; return; fi
  if [[ $(jq -s length "$1") -ne 1 ]]; then fail "$3: expected one JSON object, got $(jq -s length "$1")"; return; fi
  if ! jq -e --argjson keys "$KEYS" '. as $o | all($keys[]; . as $k | $o | has($k))' "$1" >/dev/null; then
    fail "$3: missing keys in $(cat "$1")"; return
  fi
  if ! jq -e "$2" "$1" >/dev/null; then fail "$3: $2 does not hold for $(cat "$1")"; fi
}

"$BIN" bench --frames 3 --size 160x90 >"$OUT/bench.json" 2>"$OUT/bench.err" || fail "bench exited $?: $(cat "$OUT/bench.err")"
check_json "$OUT/bench.json" '.frames == 3 and .size == "160x90" and .triangles > 0 and .lights == 2
  and .median_ms > 0 and .p95_ms >= .median_ms and .fps > 0 and .cpu_ms >= 0 and .peak_rss_kb > 0
  and .allocations_per_frame == 0 and .light_culling == false and .grid == false and .orbit_degrees == 0' "default scene"

"$BIN" bench --frames 3 --size 160x90 --lights 64 >"$OUT/lights.json" 2>&1 || fail "bench --lights exited $?"
check_json "$OUT/lights.json" '.lights == 64 and .light_culling == true and .allocations_per_frame == 0' "--lights 64"

"$BIN" bench --frames 3 --size 160x90 --lights 64 --culling off >"$OUT/naive.json" 2>&1 || fail "--culling off exited $?"
check_json "$OUT/naive.json" '.light_culling == false' "--culling off"

"$BIN" bench --frames 3 --size 192x108 --grid --shading gouraud >"$OUT/grid.json" 2>&1 || fail "bench --grid exited $?"
check_json "$OUT/grid.json" '.grid == true and .allocations_per_frame == 0' "--grid"

# --orbit moves the camera every frame: the light lists are rebuilt each
# frame, still with no heap allocation.
"$BIN" bench --frames 3 --size 160x90 --lights 64 --orbit 2 >"$OUT/orbit.json" 2>&1 || fail "bench --orbit exited $?"
check_json "$OUT/orbit.json" '.orbit_degrees == 2 and .light_culling == true and .allocations_per_frame == 0' "--orbit 2"

expect_exit 2 'lights' "$BIN" bench --lights 0
expect_exit 2 'orbit' "$BIN" bench --orbit 400
expect_exit 2 'frames' "$BIN" bench --frames 0
expect_exit 2 'size' "$BIN" bench --size 10
printf '{"lights": [{"range": -1}]}' >"$OUT/bad-range.json"
expect_exit 2 'bad-range.json: lights\[0\]\.range: expected a number > 0' "$BIN" bench --scene "$OUT/bad-range.json" --frames 1
finish
