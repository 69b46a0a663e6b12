#!/usr/bin/env python3
"""What a user of railwave render gets, checked from the files alone.

    python3 tests/render/render_test.py /path/to/railwave

Renders a few small frames and decodes them here (zlib and the PNG filters,
standard library only): the frame count and size; the rail drawn lower
under the deepest point than far ahead by exactly the exaggerated
deflection the core computes (railwave profile --method fe), within two
pixels; the deepest-point marker where the core's lag puts it; identical
runs give identical bytes; the animated PNG declares its frames, every
chunk's CRC and sequence number is right and each frame decodes on its
own (and through ffprobe when it is installed); and every failure (a
non-empty directory, an unwritable one, a file-size limit, bad options)
gives the documented exit status and one line, leaving no partial file.
"""
import base64
import json
import os
import re
import resource
import signal
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

RAILWAVE = None  # set from argv in main
SIZE = (320, 180)


def program_env():
    env = dict(os.environ)
    # Mesa's OSMesa keeps its framebuffers for the life of the process
    supp = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "render",
                        "lsan-osmesa.supp")
    env.setdefault("LSAN_OPTIONS", "suppressions=%s:print_suppressions=0" % supp)
    return env


def rw(*args, limit_bytes=None, timeout=120):
    """Runs railwave; returns (exit status, stdout, stderr) as text."""
    def limit():
        if limit_bytes is not None:
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit_bytes, limit_bytes))
    p = subprocess.run([RAILWAVE, *args], capture_output=True, text=True, timeout=timeout,
                       preexec_fn=limit, env=program_env())
    return p.returncode, p.stdout, p.stderr


# ------------------------------------------------------------------ PNG

PNG_SIG = b"\x89PNG\r\n\x1a\n"


def chunks(data):
    """The chunks of a PNG as (type, body, crc_ok)."""
    assert data[:8] == PNG_SIG, "not a PNG"
    pos, out = 8, []
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        out.append((kind, body, zlib.crc32(kind + body) & 0xFFFFFFFF == crc))
        pos += 12 + length
    return out


def decode(data):
    """8-bit RGB or RGBA, non-interlaced: (width, height, rows of bytes, channels)."""
    cs = chunks(data)
    assert all(ok for _, _, ok in cs), "bad CRC"
    ihdr = cs[0][1]
    w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", ihdr)
    assert depth == 8 and ctype in (2, 6) and interlace == 0, (depth, ctype, interlace)
    ch = 3 if ctype == 2 else 4
    raw = zlib.decompress(b"".join(b for k, b, _ in cs if k == b"IDAT"))
    stride = w * ch
    rows, prev, pos = [], bytearray(stride), 0
    for _ in range(h):
        ftype, line = raw[pos], bytearray(raw[pos + 1:pos + 1 + stride])
        pos += 1 + stride
        for i in range(stride):
            a = line[i - ch] if i >= ch else 0
            b = prev[i]
            c = prev[i - ch] if i >= ch else 0
            if ftype == 1:
                line[i] = (line[i] + a) & 255
            elif ftype == 2:
                line[i] = (line[i] + b) & 255
            elif ftype == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif ftype == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else b if pb <= pc else c
                line[i] = (line[i] + pred) & 255
            else:
                assert ftype == 0, ftype
        rows.append(bytes(line))
        prev = line
    assert pos == len(raw), "trailing image data"
    return w, h, rows, ch


def pixel(img, x, y):
    w, h, rows, ch = img
    o = x * ch
    return rows[y][o], rows[y][o + 1], rows[y][o + 2]


def rail_weight(rgb):
    """How much a pixel looks like the colour-mapped rail: the rail is the
    only strongly saturated thing near the track (sky, ballast, sleepers,
    wheels and markers are all near grey)."""
    hi, lo = max(rgb), min(rgb)
    if hi < 50:
        return 0.0
    sat = (hi - lo) / hi
    return max(0.0, (sat - 0.35) / 0.65)


def rail_centre(img, x, y0, y1):
    """Saturation-weighted centroid of the rail in column x between rows."""
    num = den = 0.0
    for y in range(max(0, y0), min(img[1], y1)):
        wgt = rail_weight(pixel(img, x, y))
        num += wgt * (y + 0.5)
        den += wgt
    return num / den if den > 0.5 else None


def apng_frames(data):
    """(acTL frame count, [standalone PNG bytes per frame], sequence numbers)."""
    cs = chunks(data)
    assert all(ok for _, _, ok in cs), "bad CRC in the APNG"
    ihdr = cs[0][1]
    actl = [b for k, b, _ in cs if k == b"acTL"]
    assert len(actl) == 1
    declared = struct.unpack(">II", actl[0])[0]
    frames, seqs, current = [], [], None
    for kind, body, _ in cs:
        if kind == b"fcTL":
            seqs.append(struct.unpack(">I", body[:4])[0])
            if current is not None:
                frames.append(current)
            current = []
        elif kind == b"IDAT" and current is not None:
            current.append(body)
        elif kind == b"fdAT":
            seqs.append(struct.unpack(">I", body[:4])[0])
            current.append(body[4:])
    if current is not None:
        frames.append(current)

    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body +
                struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    pngs = [PNG_SIG + chunk(b"IHDR", ihdr) + b"".join(chunk(b"IDAT", d) for d in f) +
            chunk(b"IEND", b"") for f in frames]
    return declared, pngs, seqs


# ---------------------------------------------------------------- tests

def read(path, mode="rb"):
    with open(path, mode) as f:
        return f.read()


def profile(*args):
    rc, out, err = rw("profile", "--method", "fe", "--format", "json", *args)
    assert rc == 0, err
    return json.loads(out)


class RenderTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="railwave-render-")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def path(self, name):
        return os.path.join(self.tmp, name)

    def render(self, name, *args, ok=True, **kw):
        out = self.path(name)
        rc, so, se = rw("render", "--out", out, "--size", "%dx%d" % SIZE, *args, **kw)
        if ok:
            self.assertEqual(rc, 0, se)
        return out, rc, se

    def one_line_error(self, rc, err, status):
        """Exactly one error line (progress lines, "render: ...", may precede it)."""
        self.assertEqual(rc, status, err)
        lines = [l for l in err.splitlines() if l.strip() and not l.startswith("render: ")]
        self.assertEqual(len(lines), 1, err)
        self.assertTrue(lines[0].startswith("railwave: "), err)

    def test_frames_have_the_size_count_and_sidecar(self):
        out, _, _ = self.render("count", "--frames", "4", "--fps", "20")
        names = sorted(n for n in os.listdir(out) if n.endswith(".png"))
        self.assertEqual(names, ["frame_%05d.png" % i for i in range(4)])
        for n in names:
            w, h, _, _ = decode(read(os.path.join(out, n)))
            self.assertEqual((w, h), SIZE)
        side = json.loads(read(os.path.join(out, "frames.json"), "r"))
        self.assertEqual(side["frames"], 4)
        self.assertEqual([f["t_s"] for f in side["frame_list"]], [0, 0.05, 0.1, 0.15])
        self.assertGreater(side["exaggeration"], 1)
        self.assertFalse([n for n in os.listdir(out) if ".part" in n])

    def test_the_module_is_found_beside_a_program_started_through_path(self):
        """Started by its bare name, found on PATH, from another directory,
        the program still finds the renderer beside itself (the name it was
        started by is no path: /proc/self/exe says where it is)."""
        e = dict(program_env(), PATH=os.path.dirname(os.path.abspath(RAILWAVE)) + os.pathsep +
                 os.environ.get("PATH", ""))
        e.pop("RAILWAVE_RENDER_MODULE", None)
        p = subprocess.run(["railwave", "render", "--out", "viapath", "--size", "%dx%d" % SIZE,
                            "--frames", "1"], cwd=self.tmp, env=e, capture_output=True,
                           text=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertTrue(os.path.exists(self.path(os.path.join("viapath", "frame_00000.png"))))

    def test_rail_is_lower_under_the_deepest_point_by_the_exaggerated_deflection(self):
        x = 700.0
        out, _, _ = self.render("depth", "--frames", "3", "--exaggeration", "%g" % x)
        side = json.loads(read(os.path.join(out, "frames.json"), "r"))
        f = side["frame_list"][-1]
        ppm = side["px_per_m"]
        self.assertEqual(side["exaggeration"], x)
        core = profile()
        w_m = core["max_deflection_mm"] * 1e-3
        expected = w_m * x * ppm
        img = decode(read(os.path.join(out, f["file"])))
        rest = side["rail_rest_y_px"]
        col_deep = int(f["lead_x_px"] + core["max_deflection_xi_m"] * ppm)
        col_far = int(f["lead_x_px"] + 7.0 * ppm)  # 7 m ahead: w below 0.01 mm
        band = (int(rest) - 6, int(rest + expected) + 8)
        deep = rail_centre(img, col_deep, *band)
        far = rail_centre(img, col_far, *band)
        self.assertIsNotNone(deep, "no rail found under the deepest point")
        self.assertIsNotNone(far, "no rail found ahead")
        self.assertAlmostEqual(deep - far, expected, delta=2.0,
                               msg="rail %.2f px lower, expected %.2f" % (deep - far, expected))
        self.assertGreater(expected, 15.0)  # a real test of the geometry, not of noise

    def test_lag_marker_stands_where_the_core_puts_the_deepest_point(self):
        # a single wheel near the critical speed of soft ground: the deepest
        # point trails the wheel by almost half a metre
        args = ("--track", "soft", "--vehicle", "single", "--speed", "220")
        out, _, _ = self.render("lag", "--fps", "4", "--frames", "5", *args)
        side = json.loads(read(os.path.join(out, "frames.json"), "r"))
        f = side["frame_list"][-1]
        ppm = side["px_per_m"]
        core = profile(*args)
        self.assertGreater(core["lag_m"], 0.3)
        self.assertAlmostEqual(f["lag_m"], core["lag_m"], delta=0.02)
        want = f["lead_x_px"] - core["lag_m"] * ppm
        self.assertAlmostEqual(f["lag_marker_x_px"], want, delta=0.25)
        # the white marker in the image: below the rail foot at the deepest point
        img = decode(read(os.path.join(out, f["file"])))
        foot = int(f["deepest_px"][1] + 0.18 * ppm)
        xs = []
        for y in range(foot + 1, foot + 8):
            for xx in range(int(want) - 12, int(want) + 13):
                if min(pixel(img, xx, y)) >= 235:
                    xs.append(xx + 0.5)
        self.assertTrue(xs, "no marker below the rail")
        seen = sum(xs) / len(xs)
        self.assertAlmostEqual(seen, want, delta=1.5)
        self.assertGreater(f["lead_x_px"] - seen, 3.0)  # visibly behind the wheel

    def test_identical_runs_give_identical_bytes(self):
        a, _, _ = self.render("same_a", "--frames", "3", "--apng", self.path("same_a.png"))
        b, _, _ = self.render("same_b", "--frames", "3", "--apng", self.path("same_b.png"))
        for n in sorted(os.listdir(a)):
            self.assertEqual(read(os.path.join(a, n)),
                             read(os.path.join(b, n)), n)
        self.assertEqual(read(self.path("same_a.png")),
                         read(self.path("same_b.png")))

    def test_apng_declares_its_frames_and_each_decodes(self):
        apng = self.path("anim.png")
        out, _, _ = self.render("anim", "--frames", "5", "--camera", "follow", "--apng", apng)
        data = read(apng)
        declared, pngs, seqs = apng_frames(data)
        self.assertEqual(declared, 5)
        self.assertEqual(len(pngs), 5)
        self.assertEqual(seqs, list(range(len(seqs))))
        for i, p in enumerate(pngs):
            w, h, rows, _ = decode(p)
            self.assertEqual((w, h), SIZE)
            frame = decode(read(os.path.join(out, "frame_%05d.png" % i)))
            self.assertEqual(rows, frame[2], "APNG frame %d differs from its PNG" % i)
        if shutil.which("ffprobe"):
            p = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams",
                                "v:0", "-show_entries", "stream=nb_read_frames,codec_name",
                                "-of", "default=nw=1", apng],
                               capture_output=True, text=True, timeout=60)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("codec_name=apng", p.stdout)
            self.assertIn("nb_read_frames=5", p.stdout)

    @unittest.skipUnless(shutil.which("chromium"), "chromium is not installed")
    def test_apng_plays_as_an_animation_in_a_browser(self):
        """Chromium's own image decoder (WebCodecs ImageDecoder) must see an
        animated image of every frame, looping, at 1/fps a frame, and the
        frames it decodes must differ as the wave moves."""
        apng = self.path("browser.png")
        self.render("browser", "--frames", "4", "--fps", "10", "--apng", apng)
        payload = base64.b64encode(read(apng)).decode()
        page = self.path("browser.html")
        with open(page, "w") as f:
            f.write(BROWSER_PAGE.replace("@DATA@", payload))
        # The page's decoding is asynchronous: a busy machine may dump the page
        # before it finished ("pending"); ask again, with a longer budget.
        out = "pending"
        for budget in (20000, 60000, 120000, 240000):
            profile = tempfile.mkdtemp(dir=self.tmp)
            p = subprocess.run(["chromium", "--headless", "--no-sandbox", "--disable-gpu",
                                "--disable-quic", "--no-first-run",
                                "--disable-background-networking",
                                "--disable-component-update", "--disable-sync",
                                "--user-data-dir=" + profile,
                                "--virtual-time-budget=%d" % budget, "--dump-dom",
                                "file://" + page],
                               capture_output=True, text=True, timeout=120)
            out = p.stdout.split('<pre id="out">', 1)[-1].split("<", 1)[0]
            if out != "pending":
                break
        self.assertTrue(out.startswith("animated=true frames=4 repetition=Infinity"), out)
        sums = [x.split(":") for x in out.split()[3:]]
        self.assertEqual([d for _, _, d in sums], ["100000"] * 4, out)  # microseconds
        self.assertEqual(len({c for _, c, _ in sums}), 4, out)

    def test_non_empty_directory_is_refused_without_force(self):
        out = self.path("full")
        os.makedirs(out)
        with open(os.path.join(out, "keep.txt"), "w") as f:
            f.write("x")
        rc, _, err = rw("render", "--out", out, "--frames", "2", "--size", "320x180")
        self.one_line_error(rc, err, 2)
        self.assertIn("--force", err)
        self.assertEqual(os.listdir(out), ["keep.txt"])
        rc, _, err = rw("render", "--out", out, "--frames", "2", "--size", "320x180", "--force")
        self.assertEqual(rc, 0, err)
        self.assertIn("frame_00001.png", os.listdir(out))
        self.assertIn("keep.txt", os.listdir(out))

    def test_unwritable_directory_fails_with_exit_1(self):
        if os.geteuid() == 0:
            out = "/proc/railwave-render-test"  # even root cannot create it
        else:
            out = self.path("readonly")
            os.makedirs(out)
            os.chmod(out, 0o555)
        rc, _, err = rw("render", "--out", out, "--frames", "2", "--size", "320x180", "--force")
        self.one_line_error(rc, err, 1)
        self.assertIn(out, err)

    def test_file_size_limit_fails_cleanly(self):
        # each frame is larger than the limit: the first write fails (EFBIG)
        out = self.path("efbig")
        rc, _, err = rw("render", "--out", out, "--frames", "3", "--size", "320x180",
                        limit_bytes=4096)
        self.one_line_error(rc, err, 1)
        self.assertIn("File too large", err)
        self.assertEqual([n for n in os.listdir(out) if n.startswith(("frame_", "."))], [])
        # frames fit but the animation outgrows the limit: it is removed,
        # the whole frames stay and decode
        out = self.path("efbig_apng")
        apng = self.path("efbig.png")
        one = os.path.getsize(os.path.join(self.render("probe", "--frames", "1")[0],
                                           "frame_00000.png"))
        rc, _, err = rw("render", "--out", out, "--frames", "6", "--size", "320x180",
                        "--apng", apng, limit_bytes=int(2.5 * one))
        self.one_line_error(rc, err, 1)
        self.assertFalse(os.path.exists(apng))
        self.assertFalse([n for n in os.listdir(self.tmp) if ".part" in n])
        self.assertFalse([n for n in os.listdir(out) if ".part" in n])
        for n in os.listdir(out):
            if n.endswith(".png"):
                decode(read(os.path.join(out, n)))

    def test_sweep_png_is_a_plot_and_the_csv_still_goes_to_stdout(self):
        png = self.path("sweep.png")
        rc, out, err = rw("sweep", "--speeds", "60:120:30", "--png", png)
        self.assertEqual(rc, 0, err)
        self.assertEqual(len(out.splitlines()), 1 + 3 * 2 * 3)  # header, vehicles x seasons x speeds
        w, h, rows, _ = decode(read(png))
        self.assertEqual((w, h), (1600, 1000))
        colours = {rows[y][x * 3:x * 3 + 3] for y in range(0, h, 7) for x in range(0, w, 7)}
        self.assertGreater(len(colours), 20)  # lines, text and legend, not a blank image
        rc, out, err = rw("sweep", "--speeds", "60", "--png", "/proc/plot.png")
        self.one_line_error(rc, err, 1)
        self.assertEqual(out, "")

    def test_bad_options_give_exit_2_and_one_line(self):
        out = self.path("bad")
        for args in (["--size", "0x100"], ["--size", "100"], ["--size", "99999x100"],
                     ["--size", "320x-5"], ["--size", " 320x180"], ["--size", "+320x180"],
                     ["--size", "320x 180"], ["--size", "320x+180"], ["--fps", "0"],
                     ["--fps", "abc"],
                     ["--frames", "0"], ["--frames", "2.5"], ["--frames", "1e9"],
                     ["--camera", "top"], ["--exaggeration", "-1"],
                     ["--duration", "1", "--frames", "3"]):
            rc, _, err = rw("render", "--out", out, *args)
            self.one_line_error(rc, err, 2)
            self.assertFalse(os.path.exists(out), args)
        rc, _, err = rw("render", "--frames", "2")
        self.one_line_error(rc, err, 2)

    def test_too_long_a_run_is_refused_before_the_directory_is_made(self):
        # 2 s at --dt 1e-12: 2e12 steps, beyond the 1e9 a run may take; the
        # steps between two frames do not fit an int either
        out = self.path("too_long")
        rc, _, err = rw("render", "--out", out, "--dt", "1e-12", "--size", "320x180",
                        timeout=60)
        self.one_line_error(rc, err, 2)
        self.assertIn("--dt 1e-12", err)
        self.assertIn("1e+09", err)
        self.assertFalse(os.path.exists(out))
        # a coarse step: refused with the limit, and no directory either
        rc, _, err = rw("render", "--out", out, "--dt", "0.5", "--size", "320x180")
        self.one_line_error(rc, err, 2)
        self.assertIn("at most", err)
        self.assertFalse(os.path.exists(out))

    def interrupt(self, sig, *outputs, ignore=False):
        """Starts a render of 3000 frames into outputs, sends sig once the first
        frame is on disk; returns (exit status, stderr)."""
        def pre():
            if ignore:  # as nohup does for SIGHUP
                signal.signal(sig, signal.SIG_IGN)
        frames = "40" if ignore else "3000"
        p = subprocess.Popen([RAILWAVE, "render", "--size", "%dx%d" % SIZE, "--frames", frames,
                              *outputs], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                             text=True, env=program_env(), preexec_fn=pre)
        first = p.stderr.readline()  # the first progress line: a frame is written
        self.assertTrue(first.startswith("render: "), first)
        p.send_signal(sig)
        err = first + p.stderr.read()
        p.stderr.close()
        return p.wait(timeout=120), err

    def test_every_stop_signal_leaves_whole_frames_and_says_how_many(self):
        """Ctrl-C, kill, a hang-up and Ctrl-\\ alike: exit 1, the message counts
        the frames really in the directory (numbered from 0, each a whole PNG),
        no animation file of fewer frames than it declares, no temporary file."""
        for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGQUIT):
            out, apng = self.path("sig%d" % sig), self.path("sig%d.png" % sig)
            rc, err = self.interrupt(sig, "--out", out, "--apng", apng)
            self.one_line_error(rc, err, 1)
            names = sorted(os.listdir(out))
            m = re.search(r"interrupted: (\d+) of 3000 frames are in '([^']*)', each whole "
                          r"\(no frames.json\); nothing was written to '([^']*)'", err)
            self.assertTrue(m, err)
            self.assertEqual((m.group(2), m.group(3)), (out, apng))
            n = int(m.group(1))
            self.assertGreater(n, 0)
            self.assertEqual(names, ["frame_%05d.png" % i for i in range(n)], err)
            for name in names:
                data = read(os.path.join(out, name))
                self.assertTrue(data.startswith(PNG_SIG) and data.endswith(
                    b"IEND\xaeB`\x82"), name)
            self.assertFalse(os.path.exists(apng))
            self.assertEqual([n for n in os.listdir(self.tmp) if ".part" in n], [])
        # an animation alone: nothing on disk, and the message says so
        apng = self.path("alone.png")
        rc, err = self.interrupt(signal.SIGQUIT, "--apng", apng)
        self.one_line_error(rc, err, 1)
        self.assertRegex(err, r"interrupted after \d+ of 3000 frames: nothing was written "
                              r"to '%s'" % re.escape(apng))
        self.assertFalse(os.path.exists(apng))

    def test_a_hang_up_ignored_at_start_stays_ignored(self):
        # nohup railwave render ...: the closed terminal must not stop it
        out = self.path("nohup")
        rc, err = self.interrupt(signal.SIGHUP, "--out", out, ignore=True)
        self.assertEqual(rc, 0, err)
        self.assertEqual(len([n for n in os.listdir(out) if n.endswith(".png")]), 40)

    def test_outputs_write_through_links_devices_and_pipes(self):
        """Issue 11, items 2 and 3: --apng and sweep --png through a symlink
        write what it points to (the link stays a link); into /dev/null the
        device stays a device; into a FIFO a reader gets the whole file; a
        symlink planted on a predictable temporary name is never followed."""
        import stat as st
        d = tempfile.mkdtemp(dir=self.tmp)
        outputs = {"apng": ["render", "--size", "%dx%d" % SIZE, "--frames", "2", "--apng"],
                   "png": ["sweep", "--speeds", "60", "--vehicles", "A", "--seasons", "summer",
                           "--png"]}
        for kind, args in outputs.items():
            target, link = os.path.join(d, kind + ".target"), os.path.join(d, kind + ".link")
            os.symlink(os.path.basename(target), link)
            # the old writer's name, planted: a victim it would have overwritten
            victim = os.path.join(d, kind + ".victim")
            with open(victim, "w") as f:
                f.write("keep me\n")
            os.symlink(victim, os.path.join(d, "." + kind + ".link.part"))
            rc, _, err = rw(*args, link)
            self.assertEqual(rc, 0, err)
            self.assertTrue(os.path.islink(link))
            self.assertTrue(read(target).startswith(PNG_SIG), kind)
            self.assertEqual(read(victim), b"keep me\n")
            rc, _, err = rw(*args, "/dev/null")
            self.assertEqual(rc, 0, err)
            self.assertTrue(st.S_ISCHR(os.stat("/dev/null").st_mode))
            fifo = os.path.join(d, kind + ".fifo")
            os.mkfifo(fifo)
            p = subprocess.Popen([RAILWAVE, *args, fifo], stdout=subprocess.DEVNULL,
                                 stderr=subprocess.PIPE, env=program_env())
            got = read(fifo)  # opens the reading end: the writer goes on
            err = p.communicate(timeout=120)[1]
            self.assertEqual(p.returncode, 0, err)
            self.assertTrue(st.S_ISFIFO(os.stat(fifo).st_mode))
            self.assertTrue(got.startswith(PNG_SIG) and got.endswith(b"IEND\xaeB`\x82"), kind)
            self.assertEqual(got, read(target), kind)  # the same bytes as into a file
        leftovers = [n for n in os.listdir(d) if ".part" in n and not os.path.islink(
            os.path.join(d, n))]
        self.assertEqual(leftovers, [])

    def test_two_renders_to_one_file_leave_one_whole_animation(self):
        """Each writes its own temporary file and renames it whole: the file
        is the one or the other, never the one with the other's bytes."""
        apng = self.path("both.png")
        procs = [subprocess.Popen([RAILWAVE, "render", "--size", "%dx%d" % SIZE, "--frames",
                                   str(n), "--apng", apng], stdout=subprocess.DEVNULL,
                                  stderr=subprocess.PIPE, env=program_env()) for n in (12, 13)]
        for p in procs:
            err = p.communicate(timeout=300)[1]
            self.assertEqual(p.returncode, 0, err)
        declared, pngs, _ = apng_frames(read(apng))
        self.assertIn(declared, (12, 13))
        self.assertEqual(len(pngs), declared)
        for f in pngs:
            decode(f)
        self.assertEqual([n for n in os.listdir(self.tmp) if ".part" in n], [])

    def test_frame_sizes_beyond_the_pixel_bound_are_refused_before_the_work(self):
        out = self.path("huge")
        rc, _, err = rw("render", "--out", out, "--size", "8192x8192")
        self.one_line_error(rc, err, 2)
        self.assertIn("--size 8192x8192 with --supersample 2: 268 million pixels", err)
        self.assertIn("at most 134 million", err)
        self.assertFalse(os.path.exists(out))
        # 8K UHD supersampled is 132.7 million: within (refused here only
        # for its --dt, so nothing is drawn)
        rc, _, err = rw("render", "--out", out, "--size", "7680x4320", "--dt", "1e-12")
        self.one_line_error(rc, err, 2)
        self.assertIn("--dt 1e-12", err)

    def test_font_failures_are_one_line_and_leave_nothing(self):
        # a font that is not there: bad input, exit 2, before anything is made
        out = self.path("nofont")
        missing = self.path("missing.ttf")
        rc, _, err = rw("render", "--out", out, "--frames", "2", "--size", "320x180",
                        "--font", missing)
        self.one_line_error(rc, err, 2)
        self.assertIn(missing, err)
        self.assertFalse(os.path.exists(out))
        # a file FreeType cannot read as a font: bad input too, exit 2, with
        # the reason, and the frames directory is not made
        bad = self.path("notafont.ttf")
        with open(bad, "w") as f:
            f.write("this is not a TrueType font\n")
        rc, _, err = rw("render", "--out", out, "--frames", "2", "--size", "320x180",
                        "--font", bad)
        self.one_line_error(rc, err, 2)
        self.assertIn("cannot load the font '%s': not a font file FreeType knows" % bad, err)
        self.assertFalse(os.path.exists(out))
        # a directory, a device, a FIFO (whose open would block) and an
        # empty file: refused while the options are read
        empty = self.path("empty.ttf")
        open(empty, "w").close()
        fifo = self.path("font.fifo")
        os.mkfifo(fifo)
        for font, why in ((self.tmp, "a directory"), ("/dev/zero", "not a regular file"),
                          (fifo, "not a regular file"), (empty, "an empty file")):
            rc, _, err = rw("render", "--out", out, "--frames", "2", "--size", "320x180",
                            "--font", font, timeout=20)
            self.one_line_error(rc, err, 2)
            self.assertIn("--font '%s': %s (expected a TrueType or OpenType font file)"
                          % (font, why), err)
            self.assertFalse(os.path.exists(out))
        # another real font works
        serif = "/usr/share/fonts/truetype/dejavu/DejaVuSerif.ttf"
        if os.path.exists(serif):
            rc, _, err = rw("render", "--out", out, "--frames", "2", "--size", "320x180",
                            "--font", serif)
            self.assertEqual(rc, 0, err)
            self.assertIn("frame_00001.png", os.listdir(out))

    # ---------------------------------------------------- the coupled vehicle

    def frames_json(self, out):
        with open(os.path.join(out, "frames.json")) as f:
            return json.load(f)

    @staticmethod
    def body_top(img, x):
        """The first row from the top of the car body's green in column x
        (the sky above it is blue, the contact wire dark, the roof edge-on)."""
        for y in range(img[1]):
            r, g, b = pixel(img, x, y)
            if g > r + 12 and g > b + 4 and g < 170:
                return y
        return None

    def test_a_flat_moves_the_bodies_and_constant_loads_do_not(self):
        """With a wheel flat the bodies' pixels move between frames (their
        motion magnified: a flat shakes a body by micrometres); under
        constant loads on smooth track every frame has them where the first
        has them."""
        still, _, _ = self.render("still", "--vehicle", "D", "--frames", "5", "--fps", "10",
                                  "--size", "640x360")
        flat, _, _ = self.render("flat", "--model", "vehicle", "--vehicle", "D",
                                 "--wheel-flat", "1:100", "--duration", "1", "--fps", "10",
                                 "--vehicle-exaggeration", "50000", "--size", "640x360")
        for out, moves in ((still, False), (flat, True)):
            meta = self.frames_json(out)
            rows = meta["frame_list"]
            x = int(round(rows[0]["body_px"][0][0]))
            tops = []
            for row in rows:
                img = decode(read(os.path.join(out, row["file"])))
                tops.append(self.body_top(img, x))
            self.assertNotIn(None, tops, out)
            spread = max(tops) - min(tops)
            ys = [row["body_px"][0][1] for row in rows]
            if moves:
                self.assertGreaterEqual(spread, 3, tops)
                self.assertGreater(max(ys) - min(ys), 3.0, ys)
                self.assertIn("flat on wheel 1", meta["irregularities"])
                self.assertIn("coupled vehicle", meta["model"])
            else:
                # the wheels rest on the rail, whose start from its static
                # line to the moving one is a hundredth of a pixel here
                self.assertEqual(spread, 0, tops)
                self.assertLess(max(ys) - min(ys), 0.05, ys)
                self.assertNotIn("contact_force_kN", rows[0])

    def test_settled_contact_forces_are_the_static_loads_of_the_masses(self):
        """On smooth track, once the start's transient has died away, the
        contact forces of frames.json carry D's weight as its statics give it
        from the masses in its file: a body on four axles, a bogie frame on
        two, each wheelset on its own, half of each on this rail (D is
        statically determinate, so the rail's compliance does not share the
        load differently). Tolerance 1e-5 of the load: the mean over the last
        4 s of 8 of a run started at rest, whose least damped modes (the
        bodies' pitch and bounce, 1.2-1.5 Hz at 8-10 % of critical, railwave
        modes) have by then decayed below 1 N of their start's tens."""
        ini = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "assets",
                           "vehicles", "D.ini")
        masses, section = {}, None
        with open(ini) as f:
            for line in f:
                line = line.split(";", 1)[0].strip()
                if line.startswith("["):
                    section = line.strip("[]")
                elif "=" in line and section in ("body", "bogie", "wheelset"):
                    k, v = (t.strip() for t in line.split("=", 1))
                    if k == "mass_t":
                        masses[section] = float(v) * 1e3
        g = 9.80665
        static_kn = g * (masses["body"] / 4 + masses["bogie"] / 2 + masses["wheelset"]) / 2e3
        out, _, _ = self.render("settled", "--model", "vehicle", "--vehicle", "D",
                                "--duration", "8", "--fps", "2", "--size", "160x90",
                                "--supersample", "1")
        meta = self.frames_json(out)
        rows = [r for r in meta["frame_list"] if r["t_s"] >= 4.0 - 1e-9]
        self.assertEqual(len(rows), 9)
        self.assertEqual(len(meta["static_load_kN"]), 8)
        for j in range(8):
            mean = sum(r["contact_force_kN"][j] for r in rows) / len(rows)
            self.assertAlmostEqual(mean, static_kn, delta=1e-5 * static_kn, msg=(j, mean))
            self.assertAlmostEqual(meta["static_load_kN"][j], static_kn,
                                   delta=1e-5 * static_kn)
        # and the body motions are there, downward from the unloaded springs
        self.assertEqual(len(rows[0]["body_z_mm"]), 2)
        self.assertEqual(len(rows[0]["bogie_pitch_mrad"]), 4)
        self.assertTrue(all(100.0 < z < 150.0 for z in rows[-1]["body_z_mm"]))

    def test_slow_motion_spaces_the_frames_by_one_over_fps_times_factor(self):
        out, _, _ = self.render("slow", "--model", "vehicle", "--vehicle", "D",
                                "--wheel-flat", "1:60", "--slow-motion", "25",
                                "--frames", "4", "--fps", "20", "--supersample", "1")
        meta = self.frames_json(out)
        self.assertEqual(meta["slow_motion"], 25)
        self.assertAlmostEqual(meta["frame_interval_s"], 1.0 / 500.0, delta=1e-12)
        for i, row in enumerate(meta["frame_list"]):
            # to the solver's step, which the frames' times are rounded to
            self.assertAlmostEqual(row["t_s"], i / 500.0, delta=1e-4)

    def test_coupled_options_are_refused_in_one_line(self):
        for args in (["--slow-motion", "0.5"],
                     ["--slow-motion", "0"],
                     ["--wheel-flat", "1:60"],
                     ["--track-class", "FRA4"],
                     ["--contact", "linear"],
                     ["--vehicle-exaggeration", "100"],
                     ["--model", "vehicle", "--vehicle", "single"],
                     ["--model", "vehicle", "--vehicle", "D", "--wheel-flat", "9:60"]):
            out = self.path("refused")
            rc, _, err = rw("render", "--out", out, "--frames", "2", *args)
            self.one_line_error(rc, err, 2)
            self.assertFalse(os.path.exists(out), args)


BROWSER_PAGE = """<html><body><pre id="out">pending</pre><script>
(async () => {
  const out = document.getElementById('out');
  try {
    const bytes = Uint8Array.from(atob("@DATA@"), c => c.charCodeAt(0));
    const dec = new ImageDecoder({data: bytes, type: 'image/png'});
    await dec.tracks.ready;
    await dec.completed;
    const tr = dec.tracks.selectedTrack;
    const sums = [];
    for (let i = 0; i < tr.frameCount; i++) {
      const r = await dec.decode({frameIndex: i});
      const c = new OffscreenCanvas(r.image.displayWidth, r.image.displayHeight);
      const g = c.getContext('2d');
      g.drawImage(r.image, 0, 0);
      const px = g.getImageData(0, 0, c.width, c.height).data;
      let s = 0;
      for (let k = 0; k < px.length; k += 7) s = (s * 31 + px[k]) >>> 0;
      sums.push(i + ':' + s + ':' + r.image.duration);
    }
    out.textContent = 'animated=' + tr.animated + ' frames=' + tr.frameCount +
                      ' repetition=' + tr.repetitionCount + ' ' + sums.join(' ');
  } catch (e) { out.textContent = 'error ' + e; }
})();
</script></body></html>
"""


def main():
    global RAILWAVE
    if len(sys.argv) < 2:
        print("usage: render_test.py /path/to/railwave", file=sys.stderr)
        return 2
    RAILWAVE = os.path.abspath(sys.argv[1])
    prog = [sys.argv[0]] + sys.argv[2:]
    return 0 if unittest.main(argv=prog, exit=False).result.wasSuccessful() else 1


if __name__ == "__main__":
    sys.exit(main())
