#!/usr/bin/env bash
# A user's plain clone has no ../shared. The only tests that read it are the
# ray-traced references (tests/gl/test_gl_reference_scenes.cpp): with the
# folder hidden they must say they skipped, and nothing may fail. This runs
# them so in every `make test`, CI's included, where ../shared is present.
# Usage: reference_tests_skip.sh LAUNCHER TEST_GL_BINARY (build/test-env.sh:
# the tests' own HOME and caches)
set -euo pipefail
launcher="$1"
test_gl="$2"
log="$(mktemp)"
trap 'rm -f "$log"' EXIT
status=0
LIGHTLAB_REFERENCE_DIR=/nonexistent/shared/reference \
  "$launcher" "$test_gl" --gtest_filter='RayTraced*' >"$log" 2>&1 || status=$?
cat "$log"
if [ "$status" -ne 0 ]; then
  echo "plain clone: the ray-traced reference tests exit $status without ../shared (they must skip)" >&2
  exit 1
fi
if ! grep -q '^\[  SKIPPED \] RayTracedReference.FolderIsPresent' "$log"; then
  echo "plain clone: RayTracedReference.FolderIsPresent did not say it skipped without ../shared" >&2
  exit 1
fi
if grep -q '^\[  FAILED  \]' "$log"; then
  echo "plain clone: a ray-traced reference test failed without ../shared" >&2
  exit 1
fi
echo "plain clone: without ../shared the ray-traced reference tests skip, none fails"
