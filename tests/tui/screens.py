#!/usr/bin/env python3
"""What the terminal explorer draws, screen by screen, recorded to compare a change against.

    python3 tests/tui/screens.py record BUILD OUT.json    # before a change
    python3 tests/tui/screens.py compare BUILD OUT.json   # after it: every difference

BUILD is a build directory (its app/railwave, the renderer module beside it
in render/). Each session runs `railwave tui` in a private tmux server at a
fixed size (80x24, 120x40, 160x48 and a few others), sends keys one at a
time and keeps the pane after each, with its colours and attributes
(`capture-pane -p -e`): the start, every key of the explorer once running
and once paused, the help's pages, the three views under constant loads
and with the coupled vehicle, the edges of the ranges, resizing, ASCII,
NO_COLOR, recording and quitting.

The explorer paces itself by the monotonic clock, so that its screens
repeat the program's own clock is replaced: a small preloaded library
(compiled here with cc) answers railwave's own clock_gettime(CLOCK_MONOTONIC)
calls with a time read from a file, which this script moves on by hand
(`tick`). Between two ticks no frame is due, so the run is the same every
time: a key shows once the loop has drawn it (while paused at once, while
running at the next tick), and each capture waits until the program sleeps
in poll() with nothing left unread on its terminal either way, and the
pane has not changed for a moment. A session that differs runs once more
and only what differs twice is told. Not a test of the suite (it asserts
nothing): a developer's tool, some 1,100 screens in a quarter of an hour,
most of it waiting for the pane to be still. A fifth argument runs only
the sessions whose name contains it (`keys-80x24`). Standard library
only; needs tmux and cc.
"""
import array
import difflib
import fcntl
import json
import os
import shlex
import shutil
import subprocess
import sys
import tempfile
import termios
import time

SHIM = r"""
#define _GNU_SOURCE
#include <dlfcn.h>
#include <link.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static uintptr_t exe_lo, exe_hi;

static int first_object(struct dl_phdr_info *info, size_t size, void *data)
{
	(void)size;
	(void)data;
	for (int i = 0; i < info->dlpi_phnum; i++) {
		const ElfW(Phdr) *p = &info->dlpi_phdr[i];
		if (p->p_type != PT_LOAD)
			continue;
		uintptr_t lo = info->dlpi_addr + p->p_vaddr, hi = lo + p->p_memsz;
		if (!exe_lo || lo < exe_lo)
			exe_lo = lo;
		if (hi > exe_hi)
			exe_hi = hi;
	}
	return 1; /* the main program only */
}

/* railwave's own monotonic clock (not ncurses', not the C library's) reads
 * whole nanoseconds from the file $RW_CLOCK */
int clock_gettime(clockid_t id, struct timespec *ts)
{
	static int (*real)(clockid_t, struct timespec *);
	if (!real)
		real = (int (*)(clockid_t, struct timespec *))dlsym(RTLD_NEXT, "clock_gettime");
	if (!exe_hi)
		dl_iterate_phdr(first_object, NULL);
	uintptr_t from = (uintptr_t)__builtin_return_address(0);
	const char *path = getenv("RW_CLOCK");
	if (id == CLOCK_MONOTONIC && path && from >= exe_lo && from < exe_hi) {
		FILE *f = fopen(path, "r");
		long long ns;
		int ok = f && fscanf(f, "%lld", &ns) == 1;
		if (f)
			fclose(f);
		if (ok) {
			ts->tv_sec = (time_t)(ns / 1000000000LL);
			ts->tv_nsec = (long)(ns % 1000000000LL);
			return 0;
		}
	}
	return real(id, ts);
}
"""

TMUX = shutil.which("tmux")
SOCKET = f"railwave-screens-{os.getpid()}"
FRAME_NS = 33334000  # a little more than the explorer's 1/30 s: one frame per tick

# Every key the explorer knows (tmux key names), and a few it does not.
KEYS = ["Right", "Left", ">", "<", "PageUp", "PageDown", "s", "S", "[", "]", "a", "A", "b",
        "B", "d", "D", "j", "J", "n", "N", "+", "=", "-", "_", "w", "W", "m", "e", "E", "k",
        "K", "u", "U", "f", "F", "l", "L", "i", "I", "c", "C", "t", "T", "M", "v", "V", "v",
        "x", "Z", "1", "Up", "Escape", "C-l"]


def tmux(*args, check=True):
    p = subprocess.run([TMUX, "-L", SOCKET, *args], capture_output=True, text=True,
                       timeout=30)
    if check and p.returncode != 0:
        raise RuntimeError(f"tmux {' '.join(args)}: {p.stderr.strip()}")
    return p.stdout


class Session:
    """One railwave tui in a detached tmux session of a given size, on the
    hand-moved clock."""

    def __init__(self, work, exe, shim, name, cols, rows, args=(), env=None):
        self.name = name
        self.dir = os.path.join(work, name)
        os.makedirs(self.dir)
        self.clock = os.path.join(self.dir, "clock")
        self.now = 1000 * 10**9
        self.set_clock()
        e = {"LD_PRELOAD": shim, "RW_CLOCK": self.clock, "LANG": "C.UTF-8",
             "TERM": "screen-256color", **(env or {})}
        envs = " ".join(f"{k}={shlex.quote(v)}" for k, v in e.items())
        cmd = " ".join(shlex.quote(a) for a in [exe, "tui", *args])
        script = (f"cd {shlex.quote(self.dir)}; env {envs} {cmd}; echo exit status $?; "
                  "sleep 600")
        tmux("new-session", "-d", "-s", name, "-x", str(cols), "-y", str(rows), "sh", "-c",
             script)
        self.screens = {}
        self.step = 0
        self.settle()

    def set_clock(self):
        tmp = self.clock + ".tmp"
        with open(tmp, "w") as f:
            f.write(f"{self.now}\n")
        os.replace(tmp, self.clock)

    def pid(self):
        shell = tmux("display-message", "-p", "-t", self.name, "#{pane_pid}").strip()
        try:
            with open(f"/proc/{shell}/task/{shell}/children") as f:
                kids = f.read().split()
        except OSError:
            return None
        return int(kids[0]) if kids else None

    def asleep(self):
        """True when railwave's main thread sleeps (in poll: nothing left to
        do until a key or a tick), or has exited."""
        pid = self.pid()
        if pid is None:
            return True
        try:
            with open(f"/proc/{pid}/comm") as f:
                if f.read().strip() != "railwave":
                    return True  # gone: the shell's sleep after it
            with open(f"/proc/{pid}/task/{pid}/stat") as f:
                state = f.read().rsplit(")", 1)[1].split()[0]
            with open(f"/proc/{pid}/task/{pid}/wchan") as f:
                wchan = f.read()
        except OSError:
            return True
        if state != "S" or not ("poll" in wchan or wchan in ("0", "")):
            return False
        return self.tty_empty(pid)

    @staticmethod
    def tty_empty(pid):
        """True when the program's terminal holds no key it has not read and
        no output tmux has not read."""
        try:
            fd = os.open(f"/proc/{pid}/fd/0", os.O_RDWR | os.O_NOCTTY | os.O_NONBLOCK)
        except OSError:
            return True
        try:
            keys, output = array.array("i", [0]), array.array("i", [0])
            fcntl.ioctl(fd, termios.FIONREAD, keys, True)
            fcntl.ioctl(fd, termios.TIOCOUTQ, output, True)
            return keys[0] == 0 and output[0] == 0
        except OSError:
            return True
        finally:
            os.close(fd)

    def text(self):
        return tmux("capture-pane", "-p", "-e", "-t", self.name)

    def settle(self, timeout=60.0):
        """The pane once the program sleeps and the pane has not changed for
        0.25 s."""
        end = time.monotonic() + timeout
        last, since = None, time.monotonic()
        time.sleep(0.05)
        while time.monotonic() < end:
            t = self.text()
            if t != last or not self.asleep():
                last, since = t, time.monotonic()
            elif time.monotonic() - since >= 0.25:
                return t
            time.sleep(0.05)
        raise RuntimeError(f"{self.name}: the screen did not settle:\n{last}")

    def snap(self, label):
        self.step += 1
        self.screens[f"{self.name} {self.step:03d} {label}"] = self.settle()

    def key(self, k, label=None):
        if len(k) == 1:
            tmux("send-keys", "-t", self.name, "-l", k)
        else:
            tmux("send-keys", "-t", self.name, k)
        self.snap(label or f"key {k}")

    def tick(self, seconds=None, label=None):
        """Moves the clock on: by default one frame's worth."""
        self.now += FRAME_NS if seconds is None else int(seconds * 1e9)
        self.set_clock()
        self.snap(label or f"tick {seconds if seconds else 'frame'}")

    def resize(self, cols, rows):
        tmux("resize-window", "-t", self.name, "-x", str(cols), "-y", str(rows))
        self.snap(f"resize {cols}x{rows}")

    def close(self):
        tmux("kill-session", "-t", self.name, check=False)


def run_keys(s):
    """Every key once running (a frame after each) and once paused."""
    s.snap("start")
    s.tick(6.0, "tick 6 s: the hint gone, the keys shown")
    for _ in range(3):
        s.tick()
    for k in KEYS:
        s.key(k, f"running: key {k}")
        s.tick(label=f"running: a frame after {k}")
    s.tick(6.0)
    s.key(" ", "space: paused")
    for k in KEYS:
        s.key(k, f"paused: key {k}")
    s.key(".", "paused: one step")
    s.key(".", "paused: another step")
    s.key("0", "paused: 0 resets and runs")
    s.key(".", "running: . refused")
    s.tick()
    s.key("0", "running: 0 resets")
    s.tick()


def run_help(s):
    """The help's pages, opened by each of its keys, turned and closed."""
    s.tick(6.0)
    for keys in (["?", "?", "?", "?"], ["h", " ", " ", "x"], ["F1", "Escape"],
                 ["?", "Left"], ["?", "v"]):
        for k in keys:
            s.key(k, f"help: key {k}")
        s.tick()
    s.key(" ", "paused")
    for k in ("?", " ", " ", "?", "?", "h", "?", "b"):
        s.key(k, f"help paused: key {k}")
    s.key("?")
    s.key("q", "q in the help quits")


def run_views(s, coupled):
    """The three views after a second of running, under constant loads or the
    coupled vehicle (on a flat and a harmonic)."""
    if coupled:
        for k in ("m", "f", "e", "j", "i", "i", "c"):
            s.key(k)
            s.tick()
    for _ in range(30):
        s.now += FRAME_NS
        s.set_clock()
        s.settle()
    for k in ("v", "w", "w", "W", "v", "v", "v", "V", "V"):
        s.key(k, f"view: key {k}")
        for _ in range(10):
            s.now += FRAME_NS
            s.set_clock()
            s.settle()
        s.tick(label=f"view: 11 frames after {k}")


def run_edges(s):
    """Each input run against both ends of its range."""
    s.key(" ", "paused")
    for k, n in (("A", 70), ("a", 70), ("PageUp", 30), ("PageDown", 30), ("]", 30),
                 ("[", 30), ("+", 8), ("-", 14), ("s", 2), ("]", 80), ("[", 80)):
        for _ in range(n):
            tmux("send-keys", "-t", s.name, *(["-l", k] if len(k) == 1 else [k]))
        s.snap(f"edge: {n} x {k}")
    s.key("m")
    for k, n in (("K", 55), ("k", 55), ("U", 20), ("u", 20), ("L", 55), ("l", 55),
                 ("I", 60), ("i", 60), ("C", 8), ("c", 8)):
        for _ in range(n):
            tmux("send-keys", "-t", s.name, "-l", k)
        s.snap(f"edge: {n} x {k}")
        s.key(k, f"edge: one {k} more")
    for k in ("e", "f", "j", "I", "I", "t", "t", "t", "b", "b", "b", "b", "b", "b", "0"):
        s.key(k)


def run_resize(s):
    s.tick(6.0)
    for w, h in ((80, 24), (60, 20), (20, 5), (8, 2), (160, 48), (100, 30)):
        s.resize(w, h)
        s.tick()
    s.key("v")
    s.resize(120, 40)
    s.key("v")
    s.resize(160, 48)
    s.key("?")
    s.resize(80, 24)
    s.key("?")
    s.key("q", "q quits")


def run_small(s):
    s.key("?")
    s.key("x")
    s.key("q", "q quits when too small")


def run_record(s):
    s.tick(6.0)
    s.key(" ", "paused")
    s.key("r", "r: records")
    for _ in range(3):
        s.key(".")
    s.key(" ", "running")
    for _ in range(5):
        s.tick()
    s.key("r", "r: stops")
    s.tick()
    s.tick(6.0)
    s.key("R", "R: records")
    s.key("0", "0: resets, the recording stopped")
    s.tick()
    s.key("r")
    s.key("Q", "Q quits in a recording")


def run_soft(s):
    s.snap("start on the soft track")
    s.tick(6.0)
    for k in ("PageUp", "PageUp", "PageUp", "PageUp"):
        s.key(k)
        for _ in range(3):
            s.tick()
    for k in ("v", "v", "m", "v"):
        s.key(k)
        s.tick()


SESSIONS = []
for cols, rows in ((80, 24), (120, 40), (160, 48)):
    size = f"{cols}x{rows}"
    SESSIONS += [(f"keys-{size}", cols, rows, (), None, run_keys),
                 (f"help-{size}", cols, rows, (), None, run_help),
                 (f"views-{size}", cols, rows, (), None, lambda s: run_views(s, False)),
                 (f"coupled-{size}", cols, rows, (), None, lambda s: run_views(s, True))]
SESSIONS += [
    ("edges-120x40", 120, 40, (), None, run_edges),
    ("edges-80x24", 80, 24, (), None, run_edges),
    ("resize", 120, 40, (), None, run_resize),
    ("small-79x24", 79, 24, (), None, run_small),
    ("ascii-120x40", 120, 40, (), {"LANG": "C"}, run_keys),
    ("nocolor-80x24", 80, 24, (), {"NO_COLOR": "1"}, run_help),
    ("record-120x40", 120, 40, ("--record-size", "64x64", "--record-seconds", "0.3"), None,
     run_record),
    ("soft-160x48", 160, 48, ("--track", "soft", "--vehicle", "D"), None, run_soft),
]


def record_all(build, wanted):
    """The screens of the sessions wanted(name) says to run."""
    exe = os.path.join(build, "app", "railwave")
    screens = {}
    with tempfile.TemporaryDirectory(prefix="railwave-screens-") as work:
        shim = os.path.join(work, "clock.so")
        src = os.path.join(work, "clock.c")
        with open(src, "w") as f:
            f.write(SHIM)
        subprocess.run(["cc", "-shared", "-fPIC", "-O2", "-o", shim, src, "-ldl"], check=True)
        with open(os.path.join(work, "tmux.conf"), "w") as f:
            f.write("set -g status off\nset -g remain-on-exit off\n")
        tmux("-f", os.path.join(work, "tmux.conf"), "start-server", ";", "new-session", "-d",
             "-s", "keep", "sleep 3600")
        try:
            for name, cols, rows, args, env, run in SESSIONS:
                if not wanted(name):
                    continue
                print(name, file=sys.stderr, flush=True)
                s = Session(work, exe, shim, name, cols, rows, args, env)
                try:
                    run(s)
                finally:
                    s.close()
                screens.update(s.screens)
        finally:
            tmux("kill-server", check=False)
    return screens


def differing(want, got):
    """The names of the screens that differ between two recordings."""
    return sorted(k for k in set(want) | set(got) if want.get(k) != got.get(k))


def main():
    if len(sys.argv) not in (4, 5) or sys.argv[1] not in ("record", "compare"):
        sys.exit(__doc__.split("\n\n")[1])
    if not TMUX:
        sys.exit("screens.py: needs tmux")
    build, path = os.path.abspath(sys.argv[2]), sys.argv[3]
    only = sys.argv[4] if len(sys.argv) == 5 else None
    screens = record_all(build, lambda name: not only or only in name)
    if sys.argv[1] == "record":
        with open(path, "w") as f:
            json.dump(screens, f, indent=0, ensure_ascii=False)
        print(f"{len(screens)} screens recorded in {path}")
        return
    with open(path) as f:
        want = json.load(f)
    if only:
        want = {k: v for k, v in want.items() if only in k.split()[0]}
    # a session that differs runs once more, and only what differs twice
    # is told: a pane read a moment too early is not a change
    again = {k.split()[0] for k in differing(want, screens)}
    if again:
        print(f"differing on the first run, once more: {' '.join(sorted(again))}",
              file=sys.stderr, flush=True)
        rerun = record_all(build, lambda name: name in again)
        screens = {k: v for k, v in screens.items() if k.split()[0] not in again}
        screens.update(rerun)
    diffs = differing(want, screens)
    for k in diffs:
        a, b = want.get(k), screens.get(k)
        print(f"--- {k}")
        if a is None or b is None:
            print("    only in the " + ("recording" if b is None else "new run"))
            continue
        sys.stdout.writelines(difflib.unified_diff(a.splitlines(True), b.splitlines(True),
                                                   "recorded", "now", n=1))
    print(f"{len(diffs)} differences in {len(screens)} screens")
    sys.exit(1 if diffs else 0)


if __name__ == "__main__":
    main()
