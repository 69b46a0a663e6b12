#!/usr/bin/env python3
"""`meson install` into a DESTDIR, and the installed pieces used as a user would.

    python3 tests/install/install_test.py BUILD_DIR SOURCE_DIR

Installs the build into a temporary DESTDIR and checks that: a C program
compiled with `pkg-config --cflags --libs railwave` against the installed
headers and shared library runs and prints the same numbers as the
installed program's `railwave profile`; the static library is there too;
the installed program finds the installed renderer module (render one
frame); the installed Python module imports and agrees with the program;
the man pages, railwave(1) and one per subcommand, are in share/man/man1
and `man -l` renders each without a warning; the bash completion is in its
usual place.
"""
import csv
import glob
import io
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest

BUILD = SOURCE = None
LOADS = "0:115,-2.3:115,-4.6:115"


def run(cmd, env=None, cwd=None):
    p = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=cwd, timeout=300)
    if p.returncode != 0:
        raise AssertionError("%s: exit %d\n%s%s" % (" ".join(cmd), p.returncode, p.stdout,
                                                    p.stderr))
    return p.stdout


class Installed(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dest = tempfile.mkdtemp(prefix="railwave-install-")
        # without --no-rebuild: meson test builds only what tests need, and
        # the shared library and the man page may not be built yet
        run(["meson", "install", "-C", BUILD, "--destdir", cls.dest, "--quiet"])
        intro = json.loads(run(["meson", "introspect", BUILD, "--buildoptions"]))
        opt = {o["name"]: o["value"] for o in intro}
        cls.prefix = cls.dest + opt["prefix"]
        cls.libdir = os.path.join(cls.prefix, opt["libdir"])
        cls.bindir = os.path.join(cls.prefix, opt["bindir"])
        cls.program = os.path.join(cls.bindir, "railwave")
        cls.env = dict(os.environ, LD_LIBRARY_PATH=cls.libdir)
        cls.env.pop("RAILWAVE_RENDER_MODULE", None)

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dest, ignore_errors=True)

    def pkg_config(self, *args):
        env = dict(os.environ, PKG_CONFIG_SYSROOT_DIR=self.dest,
                   PKG_CONFIG_LIBDIR=os.path.join(self.libdir, "pkgconfig"))
        return run(["pkg-config", *args, "railwave"], env=env).split()

    def test_a_c_program_built_with_pkg_config_matches_the_program(self):
        with tempfile.TemporaryDirectory() as d:
            exe = os.path.join(d, "consumer")
            flags = self.pkg_config("--cflags", "--libs")
            self.assertIn("-lrailwave", flags)
            run(["cc", "-std=c11", "-Wall", "-Werror", "-o", exe,
                 os.path.join(SOURCE, "tests", "install", "consumer.c"), *flags])
            out = run([exe, "100", "56", LOADS, "-5", "0.5", "21"], env=self.env)
        csv_part, _, tail = out.partition("max_deflection_mm=")
        mine = list(csv.reader(io.StringIO(csv_part)))
        cli = list(csv.reader(io.StringIO(run(
            [self.program, "profile", "--loads", LOADS, "--modulus", "56", "--speed", "100",
             "--from", "-5", "--to", "5", "--step", "0.5"], env=self.env))))
        self.assertEqual(len(mine), 22)
        self.assertEqual(mine, [row[:2] for row in cli])
        metrics = dict(line.split("=", 1) for line in ("max_deflection_mm=" + tail).split("\n")
                       if "=" in line and " " not in line)
        doc = json.loads(run([self.program, "profile", "--loads", LOADS, "--modulus", "56",
                              "--speed", "100", "--format", "json"], env=self.env))
        for key in ("max_deflection_mm", "lag_m", "max_moment_kNm", "critical_speed_kmh"):
            self.assertEqual(float(metrics[key]), doc[key], key)
        self.assertIn("version=0.", out)

    def test_headers_static_library_and_pc_file(self):
        inc = os.path.join(self.prefix, "include", "railwave")
        for h in ("railwave.h", "status.h", "track.h", "loads.h", "field.h", "steady.h",
                  "fe.h", "units.h", "version.h"):
            self.assertTrue(os.path.isfile(os.path.join(inc, h)), h)
        self.assertTrue(os.path.isfile(os.path.join(self.libdir, "librailwave.a")))
        self.assertTrue(glob.glob(os.path.join(self.libdir, "librailwave.so.*")))
        # the private layers are not installed
        self.assertFalse(os.path.exists(os.path.join(inc, "band.h")))

    def test_the_installed_program_finds_the_installed_renderer(self):
        module = os.path.join(self.libdir, "railwave", "railwave-render.so")
        if not os.path.exists(module):
            self.skipTest("built without the renderer")
        with tempfile.TemporaryDirectory() as d:
            apng = os.path.join(d, "one.png")
            run([self.program, "render", "--frames", "1", "--size", "64x64", "--apng", apng],
                env=self.env)
            with open(apng, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_the_installed_python_module(self):
        found = glob.glob(os.path.join(self.prefix, "lib", "python3*", "*-packages",
                                       "railwave", "__init__.py"))
        if not found:
            self.skipTest("built without the Python module")
        site = os.path.dirname(os.path.dirname(found[0]))
        if self.prefix == self.dest + "/usr/local":
            # where Debian's python3 looks, so `import railwave` works as is
            path = json.loads(run(["/usr/bin/python3", "-c",
                                   "import json, sys; print(json.dumps(sys.path))"]))
            self.assertIn(site[len(self.dest):], path)
        env = dict(self.env, PYTHONPATH=site)
        out = run(["/usr/bin/python3", "-c",
                   "import railwave; r = railwave.profile(loads=%r, modulus=56, speed=100); "
                   "print('%%.6g' %% r['metrics']['max_deflection_mm'])" % LOADS], env=env)
        doc = json.loads(run([self.program, "profile", "--loads", LOADS, "--modulus", "56",
                              "--speed", "100", "--format", "json"], env=self.env))
        self.assertEqual(float(out), doc["max_deflection_mm"])

    def test_man_pages_installed_and_man_renders_them(self):
        # railwave(1) and one page per subcommand of the installed program
        top = run([self.program, "--help"], env=self.env).split("\n")
        start = top.index("Subcommands:") + 1
        subs = [line.split()[0] for line in top[start:top.index("", start)]]
        man1 = os.path.join(self.prefix, "share", "man", "man1")
        names = ["railwave"] + ["railwave-" + s for s in subs]
        self.assertEqual(sorted(os.listdir(man1)), sorted(n + ".1" for n in names))
        man = shutil.which("man")
        for name in names:
            with self.subTest(page=name):
                page = os.path.join(man1, name + ".1")
                if not man:
                    continue
                env = dict(os.environ, MANPAGER="cat", MANWIDTH="80", LC_ALL="C.UTF-8")
                p = subprocess.run([man, "--warnings", "-l", page], capture_output=True,
                                   text=True, env=env, timeout=60)
                self.assertEqual((p.returncode, p.stderr), (0, ""))
                lines = p.stdout.split("\n")
                self.assertEqual(lines[0].split()[0], name.upper() + "(1)")
                self.assertIn("NAME", lines)
                self.assertRegex(lines[lines.index("NAME") + 1], r"^\s+%s\s+- " % name)
        if not man:
            self.skipTest("man (man-db) is not installed: the pages are there, not rendered")

    def test_bash_completion_installed(self):
        comp = os.path.join(self.prefix, "share", "bash-completion", "completions", "railwave")
        self.assertTrue(os.path.isfile(comp), comp)


if __name__ == "__main__":
    BUILD, SOURCE = sys.argv.pop(1), sys.argv.pop(1)
    unittest.main(verbosity=1)
