# Helpers for the window tests: a private Xvfb display, the window started
# in the background, keys sent with xdotool, screenshots compared with
# ImageMagick. Each test script gets the binary and an output folder.
source "$(dirname "${BASH_SOURCE[0]}")/../cli/cli_lib.bash"

BIN=$(realpath "$BIN")
OUT=$(realpath "$OUT")/$(basename "$0" .sh)  # CTest gives every window test the same folder
mkdir -p "$OUT"

for tool in Xvfb xdotool compare convert; do
  command -v "$tool" >/dev/null || { echo "FAIL: $tool is missing (scripts/packages.txt)" >&2; exit 1; }
done

# --- The display: Xvfb picks a free number itself (-displayfd) ---
XVFB_PID=""
WINDOW_PID=""
cleanup() {
  [[ -n "$WINDOW_PID" ]] && kill "$WINDOW_PID" 2>/dev/null
  [[ -n "$XVFB_PID" ]] && kill "$XVFB_PID" 2>/dev/null
  wait 2>/dev/null
}
trap cleanup EXIT
exec {dispfd}> "$OUT/display.txt"
# A test may ask for a larger screen (XVFB_SCREEN=WxHxD before sourcing) for a window larger than 1280x800.
Xvfb -displayfd "$dispfd" -screen 0 "${XVFB_SCREEN:-1280x800x24}" -nolisten tcp >"$OUT/xvfb.log" 2>&1 &
XVFB_PID=$!
for _ in $(seq 100); do [[ -s "$OUT/display.txt" ]] && break; sleep 0.05; done
[[ -s "$OUT/display.txt" ]] || { echo "FAIL: Xvfb did not start: $(cat "$OUT/xvfb.log")" >&2; exit 1; }
export DISPLAY=":$(head -1 "$OUT/display.txt")"
unset WAYLAND_DISPLAY

# start_window LOG ARGS...: run the window in the background (stderr to
# LOG), wait until it is mapped; sets WINDOW_PID and WID.
start_window() {
  local log=$1; shift
  "$BIN" "$@" 2>"$log" >/dev/null &
  WINDOW_PID=$!
  WID=$(timeout 30 xdotool search --sync --onlyvisible --pid "$WINDOW_PID" 2>/dev/null | head -1)
  if [[ -z "$WID" ]]; then fail "the window did not appear ($*): $(cat "$log")"; return 1; fi
  xdotool windowfocus --sync "$WID" 2>/dev/null || true
  wait_frames 3
}

# Let the loop run a few frames (llvmpipe at these sizes: well under 0.1 s each).
wait_frames() { sleep "$(awk -v n="$1" 'BEGIN { print n * 0.15 }')"; }

# keys KEY...: typed into the window (XTEST, to the focused window).
keys() {
  for k in "$@"; do
    xdotool key --clearmodifiers "$k"
    wait_frames 2
  done
}

# quit_window: Esc, then wait for the process (its exit code in QUIT_RC).
quit_window() {
  xdotool key Escape
  local i
  for i in $(seq 100); do kill -0 "$WINDOW_PID" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$WINDOW_PID" 2>/dev/null; then fail "Esc did not quit"; kill "$WINDOW_PID"; fi
  wait "$WINDOW_PID"; QUIT_RC=$?
  WINDOW_PID=""
}

# wait_for_line LOG REGEX [SECONDS]: until the window's stderr has a match.
wait_for_line() {
  local log=$1 re=$2 t=${3:-15} i
  for i in $(seq $((t * 10))); do grep -Eq -- "$re" "$log" && return 0; sleep 0.1; done
  return 1
}

# differing A B [FUZZ]: the number of pixels that differ by more than FUZZ.
differing() {
  local n; n=$(compare -metric AE -fuzz "${3:-0%}" "$1" "$2" null: 2>&1)
  n=${n%% *}
  if [[ $n =~ ^[0-9]+$ ]]; then echo "$n"; else echo "FAIL: cannot compare $1 and $2" >&2; echo 999999999; fi
}
