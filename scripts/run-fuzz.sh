#!/usr/bin/env bash
# Runs each libFuzzer target of BUILD for SECONDS (make fuzz; CI with a
# shorter time). A crash, leak, sanitizer report or escaped exception stops
# the target and fails the run; the input is kept in BUILD/fuzz-artifacts/.
# intercept_tls_get_addr=0 for the reason given in the Makefile (test-asan).
set -euo pipefail
build=${1:?build dir}; seconds=${2:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
status=0
for target in scene_file model_import; do
  work="$build/fuzz-corpus/$target"; artifacts="$build/fuzz-artifacts/$target/"
  mkdir -p "$work" "$artifacts"
  echo "fuzz: $target for ${seconds}s" >&2
  if ! ASAN_OPTIONS=detect_leaks=1:intercept_tls_get_addr=0 LSAN_OPTIONS=suppressions="$root/tests/lsan.supp" "$build/fuzz_$target" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 -artifact_prefix="$artifacts" \
      "$work" "$root/tests/fuzz/corpus/$target" > "$build/fuzz-$target.log" 2>&1; then
    echo "fuzz: $target FAILED (see $build/fuzz-$target.log, inputs in $artifacts)" >&2
    tail -40 "$build/fuzz-$target.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "$build/fuzz-$target.log" | tail -2 >&2
  fi
done
exit $status
