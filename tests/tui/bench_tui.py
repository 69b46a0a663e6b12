#!/usr/bin/env python3
"""Benchmark: the terminal explorer at 160x48 in tmux. Prints the frames per
second and the real-time factor it reports on its title bar and the CPU it
uses (utime + stime from /proc/PID/stat over a measured interval), running
and paused: under constant loads, and with locomotive D coupled (`m`) on
an FRA class 4 profile (`c` three times) at 100 km/h. Asserts nothing
about speed.

    python3 tests/tui/bench_tui.py /path/to/railwave [extra explorer options]
"""
import os
import re
import secrets
import shutil
import subprocess
import sys
import time

# one per run: kill-server at the end must not end another run's server
SOCKET = f"railwave-bench-{os.getpid()}-{secrets.token_hex(4)}"


def tmux(*args):
    return subprocess.run(["tmux", "-L", SOCKET, "-f", "/dev/null", *args],
                          capture_output=True, text=True, timeout=20).stdout


def cpu_seconds(pid):
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def measure(pid, seconds, name, rt=None):
    fps = []
    c0, t0 = cpu_seconds(pid), time.monotonic()
    while time.monotonic() - t0 < seconds:
        time.sleep(0.5)
        screen = tmux("capture-pane", "-p", "-t", name)
        m = re.search(r"(\d+) fps", screen)
        if m:
            fps.append(int(m.group(1)))
        m = re.search(r"real-time (\d+\.\d+)", screen)
        if m and rt is not None:
            rt.append(float(m.group(1)))
    c1, t1 = cpu_seconds(pid), time.monotonic()
    return fps, 100.0 * (c1 - c0) / (t1 - t0)


def wait_for(name, text, timeout=20.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if text in tmux("capture-pane", "-p", "-t", name):
            return True
        time.sleep(0.2)
    return False


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: bench_tui.py /path/to/railwave [options]")
    if not shutil.which("tmux"):
        print("bench_tui: tmux is not installed; nothing measured")
        return
    exe, extra = os.path.abspath(sys.argv[1]), sys.argv[2:]
    # (title, options, keys once it runs, what the screen says when they took)
    cases = [("default track, 100 km/h", [], [], None),
             ("soft track, 300 km/h (1.28 v_cr)", ["--track", "soft", "--speed", "300"], [],
              None),
             ("locomotive D coupled, FRA class 4 profile, 100 km/h", ["--vehicle", "D"],
              ["m", "c", "c", "c"], "FRA class 4"),
             ("the same, w(t) view", ["--vehicle", "D"], ["m", "c", "c", "c", "v"],
              "irregularity under it"),
             ("the same, resonance view", ["--vehicle", "D"], ["m", "c", "c", "c", "v", "v"],
              "nearest coincidences")]
    try:
        for title, args, keys, says in cases:
            name = f"bench{len(title)}"
            cmd = " ".join([exe, "tui", *args, *extra])
            tmux("new-session", "-d", "-s", name, "-x", "160", "-y", "48",
                 "-e", "LANG=C.UTF-8", "-e", "TERM=screen-256color", f"exec {cmd}")
            pid = int(tmux("display-message", "-p", "-t", name, "#{pane_pid}").strip())
            if keys:
                wait_for(name, "fps")
                tmux("send-keys", "-t", name, *keys)
                if not wait_for(name, says):
                    print(f"explorer 160x48, {title}: the keys did not take; nothing measured")
                    tmux("kill-session", "-t", name)
                    continue
            # the first seconds also compute the exact curve of the second view
            start, start_cpu = measure(pid, 2.0, name)
            rt = []
            fps, cpu = measure(pid, 5.0, name, rt)
            tmux("send-keys", "-t", name, "Space")
            time.sleep(0.5)
            _, idle = measure(pid, 3.0, name)
            shown = f"{min(fps)}-{max(fps)}" if fps else "?"
            rts = f"{min(rt):.2f}-{max(rt):.2f}" if rt else "?"
            print(f"explorer 160x48, {title}: {shown} frames/s (as shown), "
                  f"real-time factor {rts}, "
                  f"CPU {cpu:.1f} % of one core running ({start_cpu:.1f} % in the first "
                  f"2 s), {idle:.1f} % paused")
            tmux("kill-session", "-t", name)
        print("command: python3 tests/tui/bench_tui.py build/app/railwave")
    finally:
        tmux("kill-server")


if __name__ == "__main__":
    main()
