#!/usr/bin/env python3
"""The files the commands write: whole or not at all, refused before the
work when they cannot be written, through links, devices and pipes.

    python3 tests/app/cli_output_files_test.py /path/to/railwave

Drives the real program: a file that cannot be written is exit status 2
before any work (run, sweep, modes, render, merge), a write that fails or
is interrupted leaves nothing behind, and what is written through a link,
a device or a pipe is the bytes of a run to a plain file. Standard library
only; the shared helpers are in cli_common.py.
"""
import os
import resource
import signal
import subprocess
import sys
import tempfile
import time

import cli_common as cli
from cli_common import ScratchTest, rows, rw, rw_bytes


class OutputFilesTest(ScratchTest):
    @classmethod
    def setUpClass(cls):
        super().setUpClass()
        cls.out = os.path.join(cls.s.path, "never.csv")

    def test_bad_input_writes_no_file(self):
        self.check_bad(["run", "--speed", "fast", "--out", self.out], "'fast'")
        self.assertFalse(os.path.exists(self.out))

    def test_output_files_that_cannot_be_written_are_refused_before_the_work(self):
        """Each file a command writes: a directory, a name ending in '/', a
        missing or non-directory parent: exit 2 at once, nothing made."""
        here = self.s.path
        plain = self.s.file("plain.txt", "x\n")
        cases = [(["run", "--distance", "5", "--out"], "--out"),
                 (["run", "--distance", "5", "--summary"], "--summary"),
                 (["run", "--distance", "5", "--png"], "--png"),
                 (["run", "--distance", "5", "--snapshot", "0.1"], "--snapshot"),
                 (["sweep", "--speeds", "60", "--out"], "--out"),
                 (["sweep", "--speeds", "60", "--stats"], "--stats"),
                 (["sweep", "--speeds", "60", "--png"], "--png"),
                 (["modes", "--out"], "--out"),
                 (["render", "--frames", "2", "--apng"], "--apng"),
                 (["merge", "x.csv", "--out"], "merge: --out")]
        for args, name in cases:
            self.check_bad(args + [here], name, "a directory (expected the name of a file)")
            self.check_bad(args + [here + "/new/"], name, "a directory")
            missing = os.path.join(here, "missing", "f")
            self.check_bad(args + [missing], name,
                           "its directory '%s' does not exist" % os.path.dirname(missing))
            self.check_bad(args + [plain + "/f"], name, "'%s' is not a directory" % plain)
        self.assertFalse(os.path.exists(os.path.join(here, "missing")))
        self.assertFalse(os.path.exists(os.path.join(here, "new")))

    def test_file_size_limit_fails_the_write_and_leaves_nothing(self):
        d = tempfile.mkdtemp(dir=self.s.path)

        def limit():  # ulimit -f 4
            resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))

        p = subprocess.run([cli.RAILWAVE, "run", "--distance", "100", "--out", "big.csv"],
                           capture_output=True, text=True, cwd=d, preexec_fn=limit, timeout=60)
        self.assertEqual(p.returncode, 1, p.stderr)
        self.assertEqual(p.stdout, "")
        lines = p.stderr.splitlines()
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertIn("'big.csv'", lines[0])
        self.assertIn(os.strerror(27), lines[0])  # EFBIG: File too large
        self.assertEqual(os.listdir(d), [])

    def test_interrupted_write_leaves_no_temporary_file(self):
        d = tempfile.mkdtemp(dir=self.s.path)
        # a few MB of rows, then Ctrl-C the moment the temporary file appears
        p = subprocess.Popen([cli.RAILWAVE, "run", "--duration", "60", "--interval", "1e-9",
                              "--out", "run.csv"], cwd=d, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
        seen = False
        end = time.monotonic() + 120
        while p.poll() is None and time.monotonic() < end:
            if any(n.startswith(".run.csv.part-") for n in os.listdir(d)):
                seen = True
                p.send_signal(signal.SIGINT)
                break
            time.sleep(0.0005)
        p.wait(timeout=60)
        self.assertEqual([n for n in os.listdir(d) if n != "run.csv"], [])
        if os.path.exists(os.path.join(d, "run.csv")):  # whole, if at all
            with open(os.path.join(d, "run.csv")) as f:
                last = f.read().splitlines()[-1]
            self.assertAlmostEqual(float(last.split(",")[0]), 60.0, places=6)
        if not seen:
            self.skipTest("the write finished before the temporary file was seen")

    def test_out_and_snapshot_write_through_links_devices_and_pipes(self):
        """Issue 11, item 2: run --out and --snapshot into /dev/stdout (a
        pipe), /dev/null, a FIFO and through a symlink: the bytes of a run to
        a plain file, and the link, device or FIFO left as it was."""
        import stat as st
        d = tempfile.mkdtemp(dir=self.s.path)
        base = ["run", "--distance", "5"]
        plain = os.path.join(d, "plain.csv")
        code, _, err = rw(*base, "--out", plain, "--snapshot", "0.05", plain + ".snap")
        self.assertEqual(code, 0, err)
        want, want_snap = rw_bytes(*base)[1], open(plain + ".snap", "rb").read()
        self.assertEqual(open(plain, "rb").read(), want)
        p = subprocess.run([cli.RAILWAVE, *base, "--out", "/dev/stdout"], capture_output=True,
                           timeout=60)
        self.assertEqual((p.returncode, p.stdout), (0, want), p.stderr)
        code, _, err = rw(*base, "--out", "/dev/null", "--snapshot", "0.05", "/dev/null")
        self.assertEqual(code, 0, err)
        self.assertTrue(st.S_ISCHR(os.stat("/dev/null").st_mode))
        target, link = os.path.join(d, "t.csv"), os.path.join(d, "l.csv")
        os.symlink("t.csv", link)
        code, _, err = rw(*base, "--snapshot", "0.05", link)
        self.assertEqual(code, 0, err)
        self.assertTrue(os.path.islink(link))
        self.assertEqual(open(target, "rb").read(), want_snap)
        fifo = os.path.join(d, "f.csv")
        os.mkfifo(fifo)
        p = subprocess.Popen([cli.RAILWAVE, *base, "--out", fifo], stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE)
        with open(fifo, "rb") as f:
            got = f.read()
        self.assertEqual(p.wait(timeout=60), 0, p.stderr.read())
        p.stderr.close()
        self.assertEqual(got, want)
        self.assertTrue(st.S_ISFIFO(os.stat(fifo).st_mode))
        self.assertEqual([n for n in os.listdir(d) if ".part" in n], [])

    def test_out_is_written_whole(self):
        out = os.path.join(self.s.path, "run.csv")
        snap = os.path.join(self.s.path, "snap.csv")
        code, so, err = rw("run", "--track", "transition", "--start", "80", "--distance", "40",
                           "--speed", "144", "--out", out, "--snapshot", "0.5", snap)
        self.assertEqual(code, 0, err)
        self.assertEqual(so, "")
        with open(out) as f:
            r = rows(f.read())
        self.assertEqual(r[0], ["t_s", "x_m", "w_mm"])
        # 40 m at 40 m/s = 1 s, a row every ms plus the start
        self.assertEqual(len(r) - 1, 1001)
        self.assertAlmostEqual(float(r[-1][0]), 1.0, places=6)
        self.assertAlmostEqual(float(r[-1][1]), 120.0, places=6)
        for row in r[1:]:
            self.assertEqual(len(row), 3)
        # softer embankment before x = 100 m than on the bridge after 110 m
        w_before = float(r[100][2])
        w_after = float(r[-1][2])
        self.assertGreater(w_before, 1.5 * w_after)
        with open(snap) as f:
            sr = rows(f.read())
        self.assertEqual(sr[0], ["x_m", "w_mm"])
        self.assertGreater(len(sr), 50)
        leftovers = [n for n in os.listdir(self.s.path) if n.startswith(".railwave")]
        self.assertEqual(leftovers, [])

    def test_out_into_missing_directory_fails_cleanly(self):
        # refused as bad input before the run, naming the missing directory
        out = os.path.join(self.s.path, "no", "such", "dir", "run.csv")
        code, so, err = rw("run", "--distance", "5", "--out", out)
        self.assertEqual(code, 2, err)
        self.assertEqual(so, "")
        self.assertEqual(len(err.splitlines()), 1)
        self.assertIn("its directory '%s' does not exist" % os.path.dirname(out), err)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    sys.exit(cli.main())
