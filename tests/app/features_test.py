#!/usr/bin/env python3
"""A build without the renderer or the explorer, as its user meets it.

    python3 tests/app/features_test.py /path/to/railwave RENDER TUI [GIF VIDEO]

RENDER, TUI, GIF and VIDEO are 1 or 0, as the build was configured (GIF
and VIDEO, render --gif and --mp4, default to RENDER). A feature that was
left out is still a known subcommand or option: it fails with exit status 1
and one line that says what the build lacks, after bad input has been
refused as usual (exit 2); nothing is written; and the program does not
even link the libraries the feature would need.
"""
import os
import subprocess
import sys
import tempfile
import unittest

RAILWAVE = None
HAVE = {}


def rw(*args, cwd=None, env=None):
    p = subprocess.run([RAILWAVE, *args], capture_output=True, text=True, timeout=60, cwd=cwd,
                       env=env)
    return p.returncode, p.stdout, p.stderr


class Features(unittest.TestCase):
    def test_the_batch_commands_work(self):
        for args in (["presets"], ["profile", "--format", "json"], ["run", "--distance", "1"],
                     ["sweep", "--speeds", "60"]):
            rc, out, err = rw(*args)
            self.assertEqual(rc, 0, err)
            self.assertTrue(out)

    def test_linked_libraries(self):
        out = subprocess.run(["ldd", RAILWAVE], capture_output=True, text=True).stdout
        for lib in ("libOSMesa", "libLLVM", "libpng", "libfreetype", "libgif", "libimagequant",
                    "libavcodec", "libavformat", "libswscale"):
            self.assertNotIn(lib, out)  # the renderer is a module, whatever the build
        if not HAVE["tui"]:
            self.assertNotIn("libncursesw", out)

    def test_render_without_the_renderer(self):
        if HAVE["render"]:
            self.skipTest("built with the renderer")
        with tempfile.TemporaryDirectory() as d:
            rc, out, err = rw("render", "--frames", "2", "--out", "frames", "--apng", "a.png",
                              cwd=d)
            self.assertEqual(rc, 1)
            self.assertEqual(out, "")
            self.assertEqual(len(err.splitlines()), 1, err)
            self.assertIn("built without the renderer", err)
            self.assertEqual(os.listdir(d), [])
            rc, out, err = rw("sweep", "--speeds", "60", "--png", "p.png", cwd=d)
            self.assertEqual((rc, out), (1, ""))
            self.assertIn("--png: this railwave was built without the renderer", err)
            self.assertEqual(os.listdir(d), [])
        # bad input is still bad input
        rc, out, err = rw("render", "--size", "10x10", "--out", "x")
        self.assertEqual(rc, 2, err)

    def test_bad_input_comes_before_a_missing_renderer(self):
        # without the module (not built, or named where there is none), bad
        # input is still refused as bad input, and only good input learns
        # that the renderer is missing
        env = dict(os.environ, RAILWAVE_RENDER_MODULE="/nonexistent/railwave-render.so")
        with tempfile.TemporaryDirectory() as d:
            open(os.path.join(d, "keep.txt"), "w").close()
            rc, out, err = rw("render", "--frames", "1", "--out", d, env=env)
            self.assertEqual(rc, 2, err)
            self.assertIn("not empty", err)
            rc, out, err = rw("sweep", "--speeds", "60:x:10", "--png", "p.png", cwd=d, env=env)
            self.assertEqual(rc, 2, err)
            rc, out, err = rw("sweep", "--speeds", "60", "--png", "p.png", cwd=d, env=env)
            self.assertEqual((rc, out), (1, ""))
            self.assertEqual(len(err.splitlines()), 1, err)
            self.assertTrue("RAILWAVE_RENDER_MODULE" in err or "without the renderer" in err, err)
            rc, out, err = rw("render", "--frames", "1", "--apng", "a.png", cwd=d, env=env)
            self.assertEqual((rc, out), (1, ""))
            self.assertEqual(sorted(os.listdir(d)), ["keep.txt"])

    def test_a_foreign_module_is_refused(self):
        if not HAVE["render"]:
            self.skipTest("built without the renderer")
        # a shared object that is not the renderer: refused with one line
        libm = next((p for p in ("/lib/x86_64-linux-gnu/libm.so.6", "/usr/lib/libm.so.6",
                                 "/lib64/libm.so.6") if os.path.exists(p)), None)
        if not libm:
            self.skipTest("no libm.so.6 to offer as a foreign module")
        env = dict(os.environ, RAILWAVE_RENDER_MODULE=libm)
        target = os.path.join(tempfile.gettempdir(), "railwave-foreign-%d.png" % os.getpid())
        rc, out, err = rw("render", "--frames", "1", "--apng", target, env=env)
        self.assertFalse(os.path.exists(target))
        self.assertEqual((rc, out), (1, ""))
        self.assertEqual(len(err.splitlines()), 1, err)
        self.assertIn("is not a renderer module of this railwave", err)

    def test_gif_and_mp4_without_their_writers(self):
        # a build without the renderer says that; one with the renderer
        # but not the writer says that the writer is missing
        for opt, name, feature in (("--gif", "a.gif", "gif"), ("--mp4", "a.mp4", "video")):
            if HAVE[feature]:
                continue
            with tempfile.TemporaryDirectory() as d:
                rc, out, err = rw("render", "--frames", "2", "--size", "320x180", opt, name,
                                  cwd=d)
                self.assertEqual((rc, out), (1, ""), err)
                self.assertEqual(len(err.splitlines()), 1, err)
                if HAVE["render"]:
                    self.assertIn("%s: this railwave was built without %s output" %
                                  (opt, "GIF" if feature == "gif" else "video"), err)
                    self.assertIn("-D%s=enabled" % feature, err)
                else:
                    self.assertIn("built without the renderer", err)
                self.assertEqual(os.listdir(d), [])
                # bad input is still bad input, the format's own included
                rc, _, err = rw("render", "--size", "10x10", opt, name, cwd=d)
                self.assertEqual(rc, 2, err)
                bad = ["--fps", "60"] if feature == "gif" else ["--size", "321x180"]
                rc, _, err = rw("render", "--frames", "2", *bad, opt, name, cwd=d)
                self.assertEqual(rc, 2, err)
                self.assertEqual(os.listdir(d), [])

    def test_tui_without_the_explorer(self):
        if HAVE["tui"]:
            self.skipTest("built with the explorer")
        rc, out, err = rw("tui")
        self.assertEqual((rc, out), (1, ""))
        self.assertEqual(err, "railwave: tui: this railwave was built without the terminal "
                         "explorer (it needs ncursesw: meson setup -Dtui=enabled)\n")
        rc, out, err = rw("--help")
        self.assertEqual(rc, 0)
        self.assertIn("tui", out)


if __name__ == "__main__":
    RAILWAVE = os.path.abspath(sys.argv.pop(1))
    HAVE["render"], HAVE["tui"] = sys.argv.pop(1) == "1", sys.argv.pop(1) == "1"
    for feature in ("gif", "video"):
        HAVE[feature] = (sys.argv.pop(1) == "1" if len(sys.argv) > 1 and sys.argv[1] in "01"
                         else HAVE["render"])
    unittest.main(verbosity=1)
