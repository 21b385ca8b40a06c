# --timing: at exit the window prints one JSON line of its frame times
# (what bench/run.sh uses for the UI's overhead), with the panel shown or not.
source "$(dirname "$0")/window_lib.bash"
for panel in "" "--no-panel"; do
  line=$(timeout 120 "$BIN" --frames 45 --no-vsync --timing --window-size 320x240 $panel 2>"$OUT/timing.log" | tail -1)
  echo "$line"
  frames=$(jq -r .frames <<<"$line" 2>/dev/null)
  median=$(jq -r .median_ms <<<"$line" 2>/dev/null)
  shown=$(jq -r .panel <<<"$line" 2>/dev/null)
  [[ $frames =~ ^[0-9]+$ ]] && (( frames >= 10 )) || fail "no frame times ($line; $(cat "$OUT/timing.log"))"
  awk -v m="$median" 'BEGIN { exit !(m > 0) }' || fail "median $median"
  want=true; [[ -n $panel ]] && want=false
  [[ $shown == "$want" ]] || fail "panel reported $shown, expected $want"
  [[ $(jq -r .size <<<"$line") == 320x240 ]] || fail "size $(jq -r .size <<<"$line")"
done
finish
