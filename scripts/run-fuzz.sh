#!/usr/bin/env bash
# Runs each libFuzzer target of BUILD for SECONDS (make fuzz; CI with a
# shorter time). A crash, leak, sanitizer report or escaped exception stops
# the target and fails the run; the input is kept in BUILD/fuzz-artifacts/.
# intercept_tls_get_addr=0 for the reason given in the Makefile (test-asan).
#
# fuzz_model_memory runs assimp in this process, so it meets assimp 5.2's own
# crashes and endless loops, which the program survives only because its
# importer runs in a process of its own (docs/files.md). It runs in
# libFuzzer's fork mode and goes on past them (its exit status is then that
# of the last job, so the run is judged by its log and its kept inputs, not
# by the status).
# Every input it kept is judged twice: a crash is run once more in-process,
# and the first stack frame outside the runtimes and libFuzzer must be in
# libassimp (scripts/fuzz-crash-owner.sh; else the bug is ours and the run
# fails); and every kept input (crash, timeout, out-of-memory) is run
# through fuzz_model_import, the program's real path (the importer process,
# watchdog, memory ceiling), which must survive it.
set -euo pipefail
build=${1:?build dir}; seconds=${2:-60}
root=$(cd "$(dirname "$0")/.." && pwd)
export ASAN_OPTIONS=detect_leaks=1:intercept_tls_get_addr=0 LSAN_OPTIONS=suppressions="$root/tests/lsan.supp"
status=0
for target in scene_file model_memory texture_decode model_import; do
  work="$build/fuzz-corpus/$target"; artifacts="$build/fuzz-artifacts/$target/"
  rm -rf "$artifacts"; mkdir -p "$work" "$artifacts"
  extra=()
  [[ $target == model_memory ]] && extra=(-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1)
  echo "fuzz: $target for ${seconds}s" >&2
  log="$build/fuzz-$target.log"
  ok=1
  "$build/fuzz_$target" -max_total_time="$seconds" -timeout=10 "${extra[@]}" \
      -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 -artifact_prefix="$artifacts" \
      "$work" "$root/tests/fuzz/corpus/$target" > "$log" 2>&1 || ok=0
  # Fork mode's normal end, whatever the last job's status was.
  [[ $target == model_memory ]] && grep -q "^INFO: exiting: [0-9]* time:" "$log" && ok=1
  if (( ! ok )); then
    echo "fuzz: $target FAILED (see $log, inputs in $artifacts)" >&2
    tail -40 "$log" >&2
    status=1
    continue
  fi
  grep -E "stat::number_of_executed_units|stat::average_exec_per_sec|cov:" "$log" | tail -3 >&2
  if [[ $target == model_memory ]]; then
    # model_memory's first byte: type (6 kinds) and fit; model_import's the
    # same types first among 10 kinds.
    for input in "$artifacts"*; do
      [[ -f $input ]] || continue
      if [[ $(basename "$input") == crash-* ]]; then
        # Run alone, an input may not crash at all: in fork mode a job runs
        # many inputs in one process, and assimp 5.2 keeps state between
        # imports (its heap, its loggers), so a crash can need the inputs
        # before it. Three tries; one that never crashes alone has no stack
        # to judge, and is judged by the importer process below, as every
        # kept input is.
        reproduced=0
        for _ in 1 2 3; do
          if ! "$build/fuzz_model_memory" "$input" > "$build/fuzz-crash.log" 2>&1; then reproduced=1; break; fi
        done
        if (( ! reproduced )); then
          echo "fuzz: model_memory: $(basename "$input") does not crash when run alone (three tries); its job's report:" >&2
          grep -E 'ERROR:|runtime error:' "$log" | sort -u | head -6 >&2 || true
        elif ! owner=$("$root/scripts/fuzz-crash-owner.sh" "$build/fuzz-crash.log"); then
          echo "fuzz: model_memory: $(basename "$input") crashes in our code, not assimp's ($owner):" >&2
          grep -E 'ERROR:|SUMMARY:|^ +#[0-9]+ ' "$build/fuzz-crash.log" | head -12 >&2
          status=1
          continue
        fi
      fi
      b=$(od -An -tu1 -N1 "$input" | tr -d ' ')
      [[ -n $b ]] || continue
      byte=$(( (b % 6) + 10 * ((b / 6) % 2) ))
      replay="$build/fuzz-replay.bin"
      { printf "\\x$(printf %02x "$byte")"; tail -c +2 "$input"; } > "$replay"
      if "$build/fuzz_model_import" -timeout=60 "$replay" > "$build/fuzz-replay.log" 2>&1; then
        echo "fuzz: model_memory: $(basename "$input"): assimp's, survived through the importer process" >&2
      else
        echo "fuzz: model_memory: $(basename "$input") is NOT survived through the importer process:" >&2
        tail -30 "$build/fuzz-replay.log" >&2
        status=1
      fi
    done
  fi
done
exit $status
