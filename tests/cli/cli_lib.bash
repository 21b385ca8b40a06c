# Helpers for the command-line tests: each test script gets the binary and
# an output folder, and fails on the first broken expectation.
set -uo pipefail
BIN=$1
OUT=$2
mkdir -p "$OUT"
HERE=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
ROOT=$(cd "$HERE/../.." && pwd)
failures=0
# Tests never touch the user's home: ctest gives each one a home and caches
# in the build tree (LIGHTLAB_TEST_ENV in CMakeLists.txt).
if [[ -z "${LIGHTLAB_TEST_HOME:-}" || "$HOME" != "$LIGHTLAB_TEST_HOME" || "${XDG_CACHE_HOME:-}" != */test-cache ]]; then
  echo "FAIL: not in the test environment (HOME=$HOME): run through ctest, which sets LIGHTLAB_TEST_ENV" >&2
  exit 1
fi
# Every GL error fails the run it happens in (src/app/cli.cpp).
export LIGHTLAB_GL_DEBUG=fatal

fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

# expect_exit CODE STDERR_PATTERN CMD...: run, check the exit code and that
# stderr is exactly one line matching the (extended) regex.
expect_exit() {
  local code=$1 pattern=$2; shift 2
  local err rc
  err=$("$@" 2>&1 >/dev/null); rc=$?
  if [[ $rc -ne $code ]]; then fail "$* exited $rc, expected $code (stderr: $err)"; return; fi
  if [[ -n "$pattern" ]]; then
    local lines; lines=$(printf '%s\n' "$err" | grep -c . || true)
    if [[ $lines -ne 1 ]]; then fail "$*: expected one line on stderr, got $lines: $err"; return; fi
    if ! grep -Eq -- "$pattern" <<<"$err"; then fail "$*: stderr '$err' does not match /$pattern/"; fi
  fi
}

png_size() { identify -format '%wx%h' "$1" 2>/dev/null; }

finish() {
  if [[ $failures -gt 0 ]]; then echo "$failures failure(s)" >&2; exit 1; fi
  echo "all passed"
}
