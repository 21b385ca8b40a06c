#!/usr/bin/env python3
"""Run a command and measure its wall time and the peak resident memory of
it and all its children together (sampled from /proc every 50 ms): what
`lightlab grade` costs with its child processes (bench/run.sh).

  tree_peak.py OUT.json COMMAND...   writes {"seconds", "peak_mib", "exit"}
"""
import json
import os
import subprocess
import sys
import time


def tree_rss_kib(root):
    """The summed VmRSS of `root` and every process below it."""
    children = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            children.setdefault(ppid, []).append(int(pid))
        except (OSError, ValueError, IndexError):
            pass
    total, todo = 0, [root]
    while todo:
        pid = todo.pop()
        todo.extend(children.get(pid, []))
        try:
            with open(f"/proc/{pid}/status") as f:
                for line in f:
                    if line.startswith("VmRSS:"):
                        total += int(line.split()[1])
        except OSError:
            pass
    return total


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    start = time.monotonic()
    proc = subprocess.Popen(sys.argv[2:])
    peak = 0
    while proc.poll() is None:
        peak = max(peak, tree_rss_kib(proc.pid))
        time.sleep(0.05)
    seconds = time.monotonic() - start
    with open(sys.argv[1], "w") as f:
        json.dump({"seconds": round(seconds, 2), "peak_mib": round(peak / 1024, 1), "exit": proc.returncode}, f)
        f.write("\n")
    sys.exit(0)


if __name__ == "__main__":
    main()
