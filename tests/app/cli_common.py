"""What the command-line tests (tests/app/cli_*_test.py) share.

Each test file is run as

    python3 tests/app/cli_SUBJECT_test.py /path/to/railwave [unittest options]

and ends with `sys.exit(cli.main())`, which takes the program from argv.
Standard library only.
"""
import csv
import io
import os
import subprocess
import sys
import tempfile
import unittest

RAILWAVE = None  # set from argv in main

JSON_KEYS = ["max_deflection_mm", "max_uplift_mm", "lag_m", "critical_speed_kmh",
             "max_moment_kNm", "max_foot_stress_MPa"]


def rw(*args, cwd=None, timeout=60):
    """Runs railwave; returns (exit status, stdout, stderr) as text."""
    p = subprocess.run([RAILWAVE, *args], capture_output=True, text=True, cwd=cwd,
                       timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def rw_bytes(*args):
    p = subprocess.run([RAILWAVE, *args], capture_output=True, timeout=60)
    return p.returncode, p.stdout


def rows(text):
    return list(csv.reader(io.StringIO(text)))


class Scratch:
    """A temporary directory with a few user files in it."""

    def __init__(self):
        self.dir = tempfile.TemporaryDirectory(prefix="railwave-cli-")
        self.path = self.dir.name

    def file(self, name, text):
        p = os.path.join(self.path, name)
        with open(p, "w") as f:
            f.write(text)
        return p

    def close(self):
        self.dir.cleanup()


class CliTest(unittest.TestCase):
    """check_bad: the one form of every refusal."""

    def check_bad(self, args, *needles):
        """Exit 2, one line on stderr naming each needle, empty stdout."""
        code, out, err = rw(*args)
        self.assertEqual(code, 2, f"exit status of {args}: stderr {err!r}")
        self.assertEqual(out, "", f"stdout of {args} must be empty")
        lines = err.splitlines()
        self.assertEqual(len(lines), 1, f"stderr of {args} must be one line: {err!r}")
        self.assertTrue(lines[0].startswith("railwave: "), lines[0])
        for n in needles:
            self.assertIn(n, lines[0], f"message of {args} must name {n!r}")
        return lines[0]


class ScratchTest(CliTest):
    """A scratch directory for the class (self.s) and check_bad."""

    @classmethod
    def setUpClass(cls):
        cls.s = Scratch()

    @classmethod
    def tearDownClass(cls):
        cls.s.close()


def main():
    global RAILWAVE
    if len(sys.argv) < 2:
        print("usage: %s /path/to/railwave [unittest options]" % os.path.basename(sys.argv[0]),
              file=sys.stderr)
        return 2
    RAILWAVE = os.path.abspath(sys.argv[1])
    prog = unittest.main(argv=[sys.argv[0], *sys.argv[2:]], exit=False, verbosity=1)
    return 0 if prog.result.wasSuccessful() else 1
