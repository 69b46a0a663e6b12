#!/usr/bin/env python3
"""What a user of the terminal explorer sees.

    python3 tests/tui/tui_test.py /path/to/railwave

Drives the real program in tmux (a private server, `tmux -L railwave-test-PID-RANDOM`)
at 80x24 and 160x48: sends keys, captures the pane and checks that the
screen changed as each key says; resizes it while it runs; sends 2,000
random keys; quits with q and kills it with SIGTERM, checking each time
that the terminal is given back (the alternate screen left, `stty -a`
identical before and after); records with r and checks the PNG files,
also when quitting in the middle of a recording. Screen conditions are
polled with timeouts, never waited for with fixed sleeps. Standard library
only; skips (with the reason) only when tmux is not installed.
"""
import os
import random
import re
import secrets
import struct
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

RAILWAVE = None  # set from argv in main
# private, and one per run: the pid alone is not enough on a machine where
# other runs leave servers behind under names of pids since reused
SOCKET = f"railwave-test-{os.getpid()}-{secrets.token_hex(4)}"
TMUX = shutil.which("tmux")
# A sanitizer build: Mesa's OSMesa keeps its framebuffers for the life of the
# process, which LeakSanitizer would report at exit (as in render_test.py)
LSAN = "suppressions=%s:print_suppressions=0" % os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "render", "lsan-osmesa.supp")


def tmux(*args, check=True):
    p = subprocess.run([TMUX, "-L", SOCKET, "-f", "/dev/null", *args], capture_output=True,
                       text=True, timeout=20)
    if check and p.returncode != 0:
        raise RuntimeError(f"tmux {' '.join(args)}: {p.stderr.strip()}")
    return p.stdout


class Pane:
    """One railwave run in a detached tmux session of a given size. A small
    shell script around it records the terminal modes before and after and
    the exit status, so they can be checked once it has gone."""

    count = 0

    def __init__(self, cols, rows, args=(), env=None, sub=("tui",), cwd=None):
        Pane.count += 1
        self.name = f"rw{os.getpid()}_{Pane.count}"
        self.dir = tempfile.TemporaryDirectory(prefix="railwave-tui-")
        d = self.dir.name
        self.before, self.after, self.status = (os.path.join(d, n)
                                                for n in ("before", "after", "status"))
        env = {"LSAN_OPTIONS": os.environ.get("LSAN_OPTIONS", LSAN), **(env or {})}
        envs = " ".join(f"{k}={shlex.quote(v)}" for k, v in env.items())
        cmd = " ".join(shlex.quote(a) for a in [RAILWAVE, *sub, *args])
        cd = f"cd {shlex.quote(cwd)}; " if cwd else ""
        script = (f"ulimit -c 0; {cd}stty -a > {self.before}; env {envs} {cmd}; "
                  f"echo $? > {self.status}; "
                  f"stty -a > {self.after}; echo railwave-exited; sleep 60")
        tmux("new-session", "-d", "-s", self.name, "-x", str(cols), "-y", str(rows),
             "-e", "LANG=C.UTF-8", "-e", "TERM=screen-256color", "sh", "-c", script)
        tmux("set-option", "-t", self.name, "remain-on-exit", "off")

    def close(self):
        tmux("kill-session", "-t", self.name, check=False)
        self.dir.cleanup()

    def text(self):
        return tmux("capture-pane", "-p", "-t", self.name)

    def keys(self, *keys):
        tmux("send-keys", "-t", self.name, *keys)

    def resize(self, cols, rows):
        tmux("resize-window", "-t", self.name, "-x", str(cols), "-y", str(rows))

    def alternate_on(self):
        return tmux("display-message", "-p", "-t", self.name, "#{alternate_on}").strip() == "1"

    def program_pid(self):
        """railwave's pid: the child of the pane's shell."""
        shell = tmux("display-message", "-p", "-t", self.name, "#{pane_pid}").strip()
        try:
            with open(f"/proc/{shell}/task/{shell}/children") as f:
                kids = f.read().split()
        except OSError:
            return None
        return int(kids[0]) if kids else None

    def wait(self, cond, what, timeout=8.0):
        """Polls the screen until cond(text) is truthy; returns its value."""
        end = time.monotonic() + timeout
        text = ""
        while time.monotonic() < end:
            text = self.text()
            v = cond(text)
            if v:
                return v
            time.sleep(0.05)
        raise AssertionError(f"timed out waiting for {what}; the screen was:\n{text}")

    def wait_exit(self, timeout=8.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if os.path.exists(self.after) and os.path.getsize(self.after) > 0:
                with open(self.status) as f:
                    return int(f.read().strip())
            time.sleep(0.05)
        raise AssertionError("railwave did not exit; the screen was:\n" + self.text())

    def modes(self):
        with open(self.before) as a, open(self.after) as b:
            return a.read(), b.read()


def number(pattern):
    """A screen probe: the first group of pattern as a float, or None."""
    def probe(text):
        m = re.search(pattern, text)
        return float(m.group(1)) if m else None
    return probe


SET_SPEED = r"Speed +(\d+) km/h"
AXLE_LOAD = r"Axle load +(\d+) kN"
WHEEL_1 = r" 1 [█▌│·▶]+ +(\d+\.\d)"  # the leading wheel's bar and its force, kN
DF_MAX = r"Dynamic factor +\d+\.\d+ +(\d+\.\d+)"
MAX_DEFLECTION = r"Max deflection +(\d+\.\d+) mm"
VEHICLE = r"Vehicle +(\S+)"
REC = r"REC (\d+)/(\d+) frames"
PNG_SIG = b"\x89PNG\r\n\x1a\n"
PNG_END = b"\x00\x00\x00\x00IEND\xaeB`\x82"


def png_size(path):
    """(width, height) of a whole PNG file: the signature, an IHDR first and
    the IEND chunk last; None when the file is not that."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 45 or data[:8] != PNG_SIG or data[12:16] != b"IHDR":
        return None
    if not data.endswith(PNG_END):
        return None
    return struct.unpack(">II", data[16:24])


def frame_files(test, d):
    """Checks that d holds frame_00000.png, frame_00001.png ... numbered from
    0 without gaps, each a whole PNG of 320x180, and nothing else (no
    temporary file); returns how many."""
    names = sorted(os.listdir(d))
    test.assertEqual(names, [f"frame_{i:05d}.png" for i in range(len(names))],
                     f"other files than whole frames in {d}")
    for n in names:
        test.assertEqual(png_size(os.path.join(d, n)), (320, 180), n)
    return len(names)


def title(text):
    return text.splitlines()[0] if text else ""


def cursor(text):
    """The resonance view's speed cursor: (its column, the speed it says),
    from the row above the chart; None when it is not drawn."""
    for line in text.splitlines()[1:4]:
        m = re.search(r"▼ (\d+) km/h", line)
        if m:
            return line.index("▼"), int(m.group(1))
    return None


@unittest.skipIf(TMUX is None, "tmux is not installed (the CI installs it: .ci/run)")
class Explorer(unittest.TestCase):
    def start(self, cols, rows, *args, **kw):
        p = Pane(cols, rows, args, **kw)
        self.addCleanup(p.close)
        p.wait(lambda t: "Max deflection" in t or "too smal" in t, "the explorer's screen")
        return p

    def settled(self, p, pattern, tol=0.002, timeout=10.0):
        """The value of pattern once it stops changing between frames."""
        end = time.monotonic() + timeout
        last = None
        while time.monotonic() < end:
            v = number(pattern)(p.text())
            if v is not None and last is not None and abs(v - last) <= tol * abs(last):
                return v
            last = v
            time.sleep(0.3)
        self.fail(f"{pattern} did not settle:\n{p.text()}")

    def check_keys(self, cols, rows):
        p = self.start(cols, rows)
        v0 = p.wait(number(SET_SPEED), "the set speed")
        p.keys("Right")
        p.wait(lambda t: number(SET_SPEED)(t) == v0 + 5, f"Speed {v0 + 5:.0f} km/h")
        p.keys("Left")
        p.wait(lambda t: number(SET_SPEED)(t) == v0, f"Speed back at {v0:.0f} km/h")

        name = re.search(VEHICLE, p.text()).group(1)
        p.keys("b")
        p.wait(lambda t: (m := re.search(VEHICLE, t)) and m.group(1) != name,
               "another vehicle after b")

        summer = self.settled(p, MAX_DEFLECTION)
        p.keys("s")
        p.wait(lambda t: "winter" in t, "the winter season after s")
        winter = self.settled(p, MAX_DEFLECTION)
        self.assertLess(winter, 0.8 * summer, "a frozen foundation must deflect less")

        p.keys("?")
        p.wait(lambda t: "railwave explorer: keys" in t, "the help overlay")
        p.keys("Escape")
        p.wait(lambda t: "railwave explorer: keys" not in t, "the help closed")

        self.assertTrue(p.alternate_on())
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)
        before, after = p.modes()
        self.assertEqual(before, after, "stty -a differs after q")
        p.wait(lambda t: "railwave-exited" in t and "Max deflection" not in t,
               "the shell's screen back after q")
        self.assertFalse(p.alternate_on(), "the alternate screen is still on")

    def test_keys_change_the_screen_at_80x24(self):
        self.check_keys(80, 24)

    def test_keys_change_the_screen_at_160x48(self):
        self.check_keys(160, 48)

    def test_edges_say_why_and_pause_steps(self):
        p = self.start(80, 24)  # the default track: summer, 24 MPa, 100 km/h
        p.keys("[")
        p.wait(lambda t: "modulus stops at 24 MPa" in t, "the hint at the modulus' edge")
        p.keys(*["PageDown"] * 6)
        p.wait(lambda t: number(SET_SPEED)(t) == 0, "Speed 0 km/h")
        p.keys("PageDown")
        p.wait(lambda t: "speed stops at 0 km/h" in t, "the hint at zero speed")
        p.keys("Space")
        t0 = p.wait(number(r"sim time (\d+\.\d+) s . PAUSED"), "the paused clock")
        p.keys(".")
        p.wait(lambda t: (v := number(r"sim time (\d+\.\d+) s . PAUSED")(t)) and v > t0,
               "one time step after .")
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)

    def test_resize_during_a_run(self):
        p = self.start(160, 48)
        p.wait(lambda t: "Model and track" in t, "the wide layout's third panel")
        p.resize(80, 24)
        p.wait(lambda t: "Model and track" not in t and "Max deflection" in t
               and len(t.splitlines()[0]) <= 80, "the 80x24 layout")
        p.resize(70, 20)
        p.wait(lambda t: "terminal too small (need 80" in t, "the too-small message")
        p.resize(100, 30)
        p.wait(lambda t: "Max deflection" in t and "too small" not in t, "the layout back")
        p.keys("v")
        p.wait(lambda t: "against speed" in t or "vs speed" in t, "the second view")
        p.resize(160, 48)
        p.wait(lambda t: "Fig. 4" in t and "Max deflection" in t, "the second view, wide")
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)

    def test_too_small_a_terminal_says_so_in_whole_lines(self):
        """Down to 20x5 and 8x2: each line of the message whole on its own row
        (cut at the edge, never wrapped onto the next)."""
        for cols, rows, want in ((79, 24, ["terminal too small (need 80\u00d724)",
                                           "now 79\u00d724; q quits"]),
                                 (20, 5, ["terminal too small", "need 80\u00d724",
                                          "now 20\u00d75", "q quits"]),
                                 (8, 2, ["too smal", "need 80\u00d7"])):
            p = self.start(cols, rows)
            p.wait(lambda t: [l.strip() for l in t.splitlines() if l.strip()] == want,
                   "the message in %dx%d as %r" % (cols, rows, want))
            p.keys("q")
            self.assertEqual(p.wait_exit(), 0)

    def test_the_legend_and_the_uplift_label_never_overlap(self):
        # at 120 columns the long legend left no room: the short one is used
        for cols in (90, 120, 130, 200):
            p = self.start(cols, 40)
            p.wait(lambda t: "uplift" in t, "the uplift label at %d columns" % cols)
            row = next(l for l in p.text().splitlines() if "FE" in l and "exact steady" in l)
            legend = re.search(r"exact steady(?: state, uniform beam with the k and c under "
                               r"the leading wheel|, uniform beam)", row)
            up = row.index("uplift")
            self.assertTrue(legend and legend.end() < up and row[legend.end()] == " ",
                            "%d columns: %r" % (cols, row))
            if cols >= 200:
                self.assertIn("under the leading wheel", row)
            p.keys("q")
            self.assertEqual(p.wait_exit(), 0)

    def test_sigquit_restores_the_terminal(self):
        self.check_signal(signal.SIGQUIT)

    def test_two_thousand_random_keys(self):
        # r among them: recordings, small and short, into a directory of their own
        here = tempfile.TemporaryDirectory(prefix="railwave-tui-rec-")
        self.addCleanup(here.cleanup)
        p = self.start(80, 24, "--record-size", "64x64", "--record-seconds", "0.3",
                       cwd=here.name)
        rng = random.Random(20261212)
        printable = [c for c in "abcdefghijklmnoprstuvwxyzABCDEFGHIJKLMNOPRSTUVWXYZ"
                     "0123456789 .,<>[]+-=_?/!@#%^&*()'\"`~|{}" if c not in "qQ"]
        named = ["Left", "Right", "Up", "Down", "PageUp", "PageDown", "Home", "End", "F1",
                 "F5", "BSpace", "Enter", "Tab", "Escape", "IC", "DC"]
        pool = printable + named
        sent = 0
        while sent < 2000:
            batch = [rng.choice(pool) for _ in range(100)]
            p.keys(*batch)
            sent += len(batch)
        pid = p.program_pid()
        self.assertIsNotNone(pid, "railwave is no longer running")
        os.kill(pid, 0)
        # still responsive: reset, close any help, then a key must act
        p.keys("Escape")
        p.keys("0")
        p.wait(lambda t: "reset to the starting scenario" in t, "the reset's hint")
        self.check_clock_runs(p)
        p.keys("?")
        p.wait(lambda t: "railwave explorer: keys" in t, "the help after the random keys")
        p.keys("q")
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)
        for d in os.listdir(here.name):
            self.assertRegex(d, r"^railwave-rec-\d{3}$")
            names = os.listdir(os.path.join(here.name, d))
            self.assertTrue(names, f"{d}: an empty recording directory left")
            for n in names:
                self.assertRegex(n, r"^frame_\d{5}\.png$")
                self.assertEqual(png_size(os.path.join(here.name, d, n)), (64, 64), n)

    def recording(self, seconds):
        """An explorer that records `seconds` at 320x180 into a new directory;
        the simulation runs at an eighth of real time, so that the renderer
        keeps up (no frame dropped) even on a loaded machine and under the
        sanitizers: the sanitizer build renders these frames at about 15
        per second alone and dropped 5 of 31 at a quarter of real time (7.75
        frames a second) beside another test in CI; an eighth asks for 3.9."""
        tmp = tempfile.TemporaryDirectory(prefix="railwave-tui-rec-")
        self.addCleanup(tmp.cleanup)
        rec = os.path.join(tmp.name, "rec")
        p = self.start(80, 24, "--record-seconds", str(seconds), "--record-dir", rec,
                       "--record-size", "320x180")
        p.keys("-", "-", "-")
        p.wait(lambda t: "rate 0.125" in t, "the simulation at an eighth of real time")
        p.keys("r")
        return p, rec

    def test_r_records_one_second_as_31_whole_frames(self):
        p, rec = self.recording(1)
        p.wait(lambda t: re.search(REC, t), "the recording's progress")
        end = p.wait(lambda t: re.search(r"record(ed \d+ (of \d+ )?frames|ing failed).*", t),
                     "the end of the recording", timeout=40)  # 8 s at an eighth
        self.assertTrue(end.group(0).startswith("recorded 31 frames to"), end.group(0))
        self.assertEqual(frame_files(self, rec), 31)  # floor(1 s x 30 fps) + 1
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)

    def test_q_while_recording_leaves_only_whole_frames(self):
        p, rec = self.recording(5)
        p.wait(lambda t: (m := re.search(REC, t)) and int(m.group(1)) >= 3,
               "a few frames written", timeout=10)
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)
        p.wait(lambda t: "recording cut short by quitting" in t, "what was kept")
        n = frame_files(self, rec)
        self.assertTrue(3 <= n < 151, n)

    def check_signal(self, sig):
        p = self.start(80, 24)
        pid = p.program_pid()
        self.assertIsNotNone(pid)
        os.kill(pid, sig)
        status = p.wait_exit()
        self.assertEqual(status, 128 + sig)
        before, after = p.modes()
        self.assertEqual(before, after, f"stty -a differs after {sig.name}")
        p.wait(lambda t: "railwave-exited" in t, f"the shell's screen back after {sig.name}")
        self.assertFalse(p.alternate_on())

    def test_sigterm_restores_the_terminal(self):
        self.check_signal(signal.SIGTERM)

    def test_sighup_restores_the_terminal(self):
        self.check_signal(signal.SIGHUP)

    def test_crash_signal_restores_the_terminal(self):
        # the handler writes the reset sequences itself and re-raises
        self.check_signal(signal.SIGSEGV)

    def test_crash_signal_leaves_keypad_and_cursor_modes(self):
        # keypad(TRUE) turns on the application keypad and cursor keys; the
        # crash handler must turn them off as endwin would
        p = self.start(80, 24)
        flags = "#{keypad_flag}#{keypad_cursor_flag}"
        self.assertEqual(tmux("display-message", "-p", "-t", p.name, flags).strip(), "11")
        os.kill(p.program_pid(), signal.SIGSEGV)
        self.assertEqual(p.wait_exit(), 128 + signal.SIGSEGV)
        self.assertEqual(tmux("display-message", "-p", "-t", p.name, flags).strip(), "00")

    def check_clock_runs(self, p, seconds=1.0):
        """The simulated time keeps advancing with the wall clock (1x rate)."""
        clock = number(r"sim time (\d+\.\d+) s")
        t0 = p.wait(clock, "the simulated time")
        p.wait(lambda t: (c := clock(t)) is not None and c >= t0 + 0.5 * seconds,
               f"the simulated time to pass {t0 + 0.5 * seconds:.2f} s", timeout=3 * seconds + 5)

    def test_the_clock_keeps_running_above_the_critical_speed(self):
        # frames there take longest (long window, costly exact reference)
        p = self.start(160, 48, "--track", "soft", "--speed", "300")
        self.check_clock_runs(p, 2.0)
        p.keys("v")
        self.check_clock_runs(p, 1.0)
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)

    def test_a_tiny_time_step_runs_and_quits(self):
        # --dt 1e-40 owes 1e37 steps a frame: the conversion to a long was
        # undefined (the sanitizer build stopped on it), and a batch of 2^31
        # steps between two looks at the clock would not let q through
        p = self.start(100, 30, "--dt", "1e-40")
        time.sleep(2.0)
        self.assertIn("sim time", p.text())
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)

    def test_no_subcommand_on_a_terminal_opens_it(self):
        p = self.start(80, 24, sub=())
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)

    def test_ascii_when_the_locale_is_not_utf8(self):
        p = self.start(80, 24, env={"LC_ALL": "C"})
        text = p.wait(lambda t: "Max deflection" in t and t, "the screen")
        self.assertFalse(any(ord(c) > 127 for c in text), "non-ASCII on a C locale:\n" + text)
        # the coupled vehicle's panels and every view, with an irregularity
        p.resize(160, 48)
        p.keys("b", "b", "m", "f")
        for what in ("Wheel forces", "irregularity under it", "nearest coincidences"):
            text = p.wait(lambda t: what in t and "coupled vehicle" in title(t) and t, what)
            self.assertFalse(any(ord(c) > 127 for c in text),
                             "non-ASCII on a C locale:\n" + text)
            p.keys("v")
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)

    def test_no_color(self):
        p = self.start(80, 24, env={"NO_COLOR": "1"})
        p.wait(lambda t: "Max deflection" in t, "the screen")
        coloured = tmux("capture-pane", "-p", "-e", "-t", p.name)
        self.assertIsNone(re.search(r"\x1b\[[0-9;]*(3[0-7]|4[0-7]|38;|48;)", coloured),
                          "colour escapes with NO_COLOR set")
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)


@unittest.skipIf(TMUX is None, "tmux is not installed (the CI installs it: .ci/run)")
class CoupledVehicle(unittest.TestCase):
    """The coupled vehicle (m) and its irregularities, live."""

    start = Explorer.start
    check_clock_runs = Explorer.check_clock_runs

    def coupled(self, *args):
        p = self.start(160, 48, "--vehicle", "D", *args)
        p.keys("m")
        p.wait(lambda t: "coupled vehicle D" in title(t) and re.search(WHEEL_1, t),
               "the coupled vehicle's title and wheel forces after m")
        return p

    def forces(self, p, seconds, after=2.0):
        """The leading wheel's printed force, read off the screen over
        `seconds` of simulated time from `after` seconds on: each change
        starts the vehicle again in static equilibrium, at speed, and the
        transient that sets off (P2 and the bogies' modes, damped within a
        tenth of a second, the bodies' within about one) is not what is
        looked at."""
        clock = number(r"sim time (\d+\.\d+) s")
        t0 = p.wait(clock, "the simulated time") + after
        out = []
        end = time.monotonic() + 3 * (seconds + after) + 10
        while time.monotonic() < end:
            text = p.text()
            f, c = number(WHEEL_1)(text), clock(text)
            if f is not None and c is not None and c >= t0:
                out.append(f)
            if c is not None and c >= t0 + seconds:
                return out
            time.sleep(0.1)
        self.fail(f"the simulated time did not pass {t0 + seconds:.2f} s:\n{p.text()}")

    def test_m_switches_to_the_coupled_vehicle_and_back(self):
        p = self.start(160, 48, "--vehicle", "D")
        p.wait(lambda t: "constant loads" in title(t), "the title naming constant loads")
        self.assertNotIn("Wheel forces", p.text())
        p.keys("m")
        p.wait(lambda t: "coupled vehicle D" in title(t) and "Wheel forces" in t
               and "constant loads" not in title(t) and "Bogie 4" in t,
               "the coupled vehicle named in the title, its wheels, bodies and bogies")
        self.check_clock_runs(p)
        p.keys("m")
        p.wait(lambda t: "constant loads" in title(t) and "Wheel forces" not in t,
               "constant loads back after m again")
        self.check_clock_runs(p)
        # a small terminal: the wheels take the metrics' place
        p.resize(80, 24)
        p.keys("m")
        p.wait(lambda t: "coupled D" in title(t) and "Wheel forces" in t
               and re.search(WHEEL_1, t), "the wheel forces at 80x24")
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)

    def test_a_vehicle_without_masses_is_refused_and_loads_run_on(self):
        p = self.start(160, 48, "--vehicle", "single")
        p.keys("m")
        p.wait(lambda t: "cannot be coupled" in t, "the refusal's note")
        self.assertIn("constant loads", title(p.text()))
        self.assertNotIn("Wheel forces", p.text())
        self.check_clock_runs(p)
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)

    def test_a_wheel_flat_makes_the_leading_wheel_force_vary(self):
        p = self.coupled()
        p0 = p.wait(number(AXLE_LOAD), "the axle load") / 2.0
        smooth = self.forces(p, 3.0)
        self.assertGreaterEqual(len(smooth), 10, "too few readings")
        # smooth uniform track: the static load, to the 0.1 kN the bar prints
        # (the contact converges to 1e-9 of it, the masses give D's axle
        # load to 4e-5)
        for f in smooth:
            self.assertLessEqual(abs(f - p0), 0.1, f"{f} kN on smooth track: {smooth}")
        df_smooth = number(DF_MAX)(p.text())
        p.keys("f")
        p.wait(lambda t: re.search(r"Wheel flat +\d+ mm, leading wheel", t), "the flat's input")
        flat = self.forces(p, 3.0)
        self.assertGreaterEqual(len(flat), 10, "too few readings")
        # the flat's blows, seven a second at 100 km/h, and the ringing after
        # each: the readings spread over ten times the smooth track's bound
        self.assertGreaterEqual(max(flat) - min(flat), 1.0,
                                f"the flat's force does not vary: {flat}")
        self.assertGreater(number(DF_MAX)(p.text()), df_smooth, "no larger dynamic factor")
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)

    def test_the_irregularity_keys_show_their_values(self):
        p = self.coupled()
        steps = [("e", r"Harmonic +k 1, 0\.50 mm"), ("K", r"Harmonic +k 2, 0\.50 mm"),
                 ("U", r"Harmonic +k 2, 1\.00 mm"), ("f", r"Wheel flat +60 mm, leading"),
                 ("L", r"Wheel flat +70 mm, leading"), ("I", r"a joint dip needs joints"),
                 ("j", r"Joints +on, every"), ("I", r"Joint dip +1 mrad"),
                 ("c", r"Track class +FRA class 6"), ("C", r"Track class +smooth"),
                 ("t", r"Support +tensionless"), ("t", r"Support +hardening, k0"),
                 ("t", r"Support +linear")]
        for key, says in steps:
            p.keys(key)
            p.wait(lambda t: re.search(says, t), f"{says!r} after {key}")
        self.assertIn("coupled vehicle D", title(p.text()))
        self.check_clock_runs(p)
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)

    def test_the_resonance_view_draws_the_speed_cursor_and_moves_it(self):
        p = self.coupled("--accel", "20")
        p.keys("v", "v")
        p.wait(lambda t: "Resonance" in t and cursor(t) and "P2" in t
               and "nearest coincidences" in t and "Max wheel force" in t,
               "the resonance view with its cursor, P2, coincidences and Fig. 4")
        col, kmh = cursor(p.text())
        p.keys("PageUp")  # the chart's speeds stay 0-160 km/h: only the cursor moves
        p.wait(lambda t: (c := cursor(t)) and c[1] == kmh + 20 and c[0] > col,
               f"the cursor at {kmh + 20} km/h, right of column {col}")
        p.keys("PageDown", "PageDown")
        p.wait(lambda t: (c := cursor(t)) and c[1] == kmh - 20 and c[0] < col,
               f"the cursor at {kmh - 20} km/h, left of column {col}")
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)

    def test_it_says_when_the_machine_cannot_keep_up(self):
        # a flat needs steps of 0.1 ms; asked for 64 times real time, no
        # machine keeps up with D's twenty degrees of freedom on the rail
        p = self.coupled()
        p.keys("f")
        p.wait(lambda t: re.search(r"Wheel flat +\d+ mm, leading wheel", t), "the flat's input")
        p.keys(*["+"] * 6)
        p.wait(lambda t: "rate 64" in t, "the simulation rate at 64")
        p.wait(lambda t: "machine cannot keep up" in t, "the warning that it falls behind",
               timeout=15)
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)

    def test_help_lists_the_new_keys(self):
        keys = ["m          model", "e          wheel harmonic", "k / K", "u / U",
                "f          wheel flat", "l / L", "i / I      joint dip",
                "c / C      FRA class", "t          support"]
        p = self.start(160, 48)
        p.keys("?")
        text = p.wait(lambda t: "railwave explorer: keys" in t and t, "the help")
        for k in keys:
            self.assertIn(k, text)
        p.keys("Escape")
        p.wait(lambda t: "railwave explorer: keys" not in t, "the help closed")
        # on a small terminal, in pages: ? turns them
        p.resize(80, 24)
        p.keys("?")
        p.wait(lambda t: "page 1 of 2" in t and "m          model" in t, "the help's page 1")
        p.keys("?")
        p.wait(lambda t: "page 2 of 2" in t and "t          support" in t, "the help's page 2")
        p.keys("?")
        p.wait(lambda t: "Help" not in t, "the help closed after its last page")
        p.keys("q")
        self.assertEqual(p.wait_exit(), 0)


class Refusals(unittest.TestCase):
    """Bad input is refused before any screen opens, as by the batch commands."""

    def run_rw(self, *args):
        p = subprocess.run([RAILWAVE, *args], capture_output=True, text=True, timeout=30,
                           stdin=subprocess.DEVNULL)
        return p.returncode, p.stdout, p.stderr

    def test_bad_option_same_message_as_profile(self):
        for bad in (["--speed", "abc"], ["--vehicle", "nosuch"], ["--season", "spring"]):
            code, out, err = self.run_rw("tui", *bad)
            pcode, _, perr = self.run_rw("profile", *bad)
            self.assertEqual(code, 2, err)
            self.assertEqual(err, perr, "tui and profile disagree")
            self.assertEqual(out, "")

    def test_bad_scenario_file(self):
        with tempfile.NamedTemporaryFile("w", suffix=".ini", delete=False) as f:
            f.write("[scenario]\ntrack = soft\nspeed = fast\n")
        self.addCleanup(os.unlink, f.name)
        code, out, err = self.run_rw("tui", "--scenario", f.name)
        self.assertEqual(code, 2)
        self.assertIn(f"--scenario '{f.name}': line 3: speed 'fast'", err)
        self.assertEqual(len(err.splitlines()), 1, err)

    def scenario(self, text):
        with tempfile.NamedTemporaryFile("w", suffix=".ini", delete=False) as f:
            f.write(text)
        self.addCleanup(os.unlink, f.name)
        return f.name

    def check_scenario_refused(self, text, *needles):
        path = self.scenario(text)
        code, out, err = self.run_rw("tui", "--scenario", path)
        self.assertEqual(code, 2, err)
        self.assertEqual(out, "")
        self.assertEqual(len(err.splitlines()), 1, err)
        for n in (f"--scenario '{path}'",) + needles:
            self.assertIn(n, err)

    def test_scenario_keys_are_whole_option_names(self):
        # getopt_long took "sp" for --speed and "tr" for --track
        self.check_scenario_refused("[scenario]\ntrack = soft\nsp = 150\n", "line 3:", "'sp'",
                                    "whole name")
        self.check_scenario_refused("[scenario]\ntr = soft\n", "line 2:", "'tr'")
        # and options that take no value are no keys
        self.check_scenario_refused("[scenario]\nhelp = 1\n", "line 2:", "'help'")

    def test_scenario_errors_name_the_line(self):
        self.check_scenario_refused("[scenario]\ntrack = soft\nspeed = 1e9\n",
                                    "line 3: speed '1e9'", "10000")
        self.check_scenario_refused("; a comment\n[scenario]\n\nvehicle = \n", "line 4: vehicle ''")
        self.check_scenario_refused("[scenario]\nspeed = 100\nspeed = 120\n", "line 3:",
                                    "speed given twice", "first on line 2")
        # a value refused only once resolved: a preset that does not exist
        self.check_scenario_refused("[scenario]\ntrack = soft\nvehicle = nosuch\n",
                                    "line 3: vehicle 'nosuch'", "unknown vehicle preset")
        # options that only refuse each other are named as options
        path = self.scenario("[scenario]\nvehicle = C\nloads = 0:100\n")
        code, _, err = self.run_rw("tui", "--scenario", path)
        self.assertEqual(code, 2, err)
        self.assertIn("--loads", err)

    def test_bad_record_options(self):
        full = tempfile.TemporaryDirectory(prefix="railwave-tui-full-")
        self.addCleanup(full.cleanup)
        open(os.path.join(full.name, "frame_00000.png"), "wb").close()
        for bad, says in ((["--record-size", "320"], "WIDTHxHEIGHT"),
                          (["--record-size", "320x18"], "height"),
                          (["--record-size", "320.5x180"], "whole number"),
                          (["--record-seconds", "0"], "greater than 0"),
                          (["--record-seconds", "abc"], "not a number"),
                          (["--record-dir", ""], "empty"),
                          (["--record-dir", full.name], "not empty")):
            code, out, err = self.run_rw("tui", *bad)
            self.assertEqual(code, 2, err)
            self.assertIn(says, err)
            self.assertEqual(len(err.splitlines()), 1, err)
            self.assertEqual(out, "")

    def test_not_a_terminal(self):
        code, out, err = self.run_rw("tui")
        self.assertEqual(code, 2)
        self.assertIn("terminal", err)
        code, out, err = self.run_rw()  # no subcommand, not a terminal: usage as before
        self.assertEqual(code, 0)
        self.assertIn("Usage: railwave", out)


def main():
    global RAILWAVE
    if len(sys.argv) < 2:
        sys.exit("usage: tui_test.py /path/to/railwave")
    RAILWAVE = os.path.abspath(sys.argv.pop(1))
    try:
        if TMUX:
            # a session that outlives every test's own, so the private server
            # does not exit (and race the next test's start) between tests
            tmux("new-session", "-d", "-s", "keeper", "sleep 600")
        unittest.main(verbosity=2)
    finally:
        if TMUX:
            tmux("kill-server", check=False)


if __name__ == "__main__":
    main()
