# lint.fuzz_crash_owner: scripts/fuzz-crash-owner.sh on the saved crash logs
# (tests/fuzz/crash-logs/README.md): an abort inside libassimp, printed below
# libFuzzer's and glibc's own frames, is assimp's; a crash in our code is ours.
#   bash tests/fuzz/crash_owner_test.sh SOURCE_ROOT
set -uo pipefail
root=${1:?usage: crash_owner_test.sh SOURCE_ROOT}
logs="$root/tests/fuzz/crash-logs"
failed=0
expect() {  # LOG VERDICT [FRAME]: the verdict, its exit status, and the frame named
  local got rc want_rc=1
  [[ $2 == assimp ]] && want_rc=0
  got=$(bash "$root/scripts/fuzz-crash-owner.sh" "$logs/$1"); rc=$?
  if [[ $got != "$2"* || $got != *"${3:-}"* ]] || (( rc != want_rc )); then
    echo "FAIL: $1: expected $2 ${3:-}, got '$got' (exit $rc)" >&2
    failed=1
  fi
}
expect assimp-abort.log assimp
expect assimp-segv.log assimp
expect ours-abort.log ours: "in LLVMFuzzerTestOneInput"
expect ours-heap-overflow.log ours: "in lightlab::drop_bad_triangles"
exit $failed
