#!/usr/bin/env python3
"""railwave render --gif and --mp4, checked from the files alone.

    python3 tests/render/formats_test.py /path/to/railwave GIF VIDEO

GIF and VIDEO are 1 or 0, as the build was configured (a build without one
is checked in tests/app/features_test.py). The GIF is read here block by
block (standard library): its screen and every frame are the asked size,
there are as many frames as asked, their delays add up to frames / fps in
the GIF's hundredths of a second and it loops; the MP4 is read by ffprobe:
H.264, yuv420p, the asked size, frame count, frame rate and duration. Both
are decoded (ffmpeg) and compared with the PNG frames of the same run: the
local colour (the mean of 8 x 8 pixel blocks, where dithering and the
halved chroma average out) stays within 5 levels of 255 in 99 % of the
blocks, so the colour scale reads as rendered (a wrong colour matrix, or a
palette that bands the scale, does not). Both play in headless Chromium
(its own decoders: ImageDecoder for the GIF, a <video> element for the
MP4). Every output combination works in one run, a pipe gets a playable
(fragmented) MP4, and the failures (an odd size, a GIF faster than 50 fps,
one file for two outputs, a file-size limit, Ctrl-C) give the documented
exit status and one line, and leave no partial file.
"""
import base64
import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import render_test as rt  # noqa: E402  (the PNG decoder and the runner)

SIZE = (320, 180)
HAVE = {}
FFPROBE = shutil.which("ffprobe") and shutil.which("ffmpeg")


def gif_read(data):
    """The GIF's structure: (screen size, [frame rectangles], [delays in
    1/100 s], loop count or None, whether the trailer ends the file)."""
    assert data[:6] == b"GIF89a", data[:6]
    w, h, flags = struct.unpack("<HHB", data[6:11])
    pos = 13
    if flags & 0x80:
        pos += 3 * (2 << (flags & 7))

    def sub_blocks(pos):
        out = []
        while data[pos]:
            n = data[pos]
            out.append(data[pos + 1:pos + 1 + n])
            pos += 1 + n
        return out, pos + 1

    frames, delays, loop = [], [], None
    while True:
        kind = data[pos]
        pos += 1
        if kind == 0x3B:
            return (w, h), frames, delays, loop, pos == len(data)
        if kind == 0x21:
            label = data[pos]
            subs, pos = sub_blocks(pos + 1)
            if label == 0xF9:
                delays.append(struct.unpack("<H", subs[0][1:3])[0])
            elif label == 0xFF and subs[0] == b"NETSCAPE2.0":
                loop = struct.unpack("<H", subs[1][1:3])[0]
        elif kind == 0x2C:
            x, y, fw, fh, fl = struct.unpack("<HHHHB", data[pos:pos + 9])
            pos += 9
            if fl & 0x80:
                pos += 3 * (2 << (fl & 7))
            _, pos = sub_blocks(pos + 1)  # after the LZW code size
            frames.append((x, y, fw, fh))
        else:
            raise AssertionError("unknown GIF block 0x%02x at %d" % (kind, pos - 1))


def decoded_frames(path, w, h):
    """Every frame ffmpeg decodes from path, as RGB rows (no frame dropped or
    repeated for timing: passthrough)."""
    raw = subprocess.run(["ffmpeg", "-v", "error", "-i", path, "-fps_mode", "passthrough",
                          "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                         capture_output=True, check=True, timeout=120).stdout
    n = w * h * 3
    assert len(raw) % n == 0, len(raw)
    return [[raw[i + y * w * 3:i + (y + 1) * w * 3] for y in range(h)]
            for i in range(0, len(raw), n)]


def block_means(rows, w, h, k=8):
    out = []
    for by in range(0, h - k + 1, k):
        for bx in range(0, w - k + 1, k):
            for c in range(3):
                out.append(sum(rows[y][x * 3 + c] for y in range(by, by + k)
                               for x in range(bx, bx + k)) / (k * k))
    return out


def env():
    """The environment rt.rw gives railwave: Mesa's OSMesa keeps its
    framebuffers for the life of the process (LeakSanitizer's suppressions)."""
    supp = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "render",
                        "lsan-osmesa.supp")
    e = dict(os.environ)
    e.setdefault("LSAN_OPTIONS", "suppressions=%s:print_suppressions=0" % supp)
    return e


def probe(path):
    p = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                        "-show_entries",
                        "stream=codec_name,pix_fmt,width,height,nb_read_frames,r_frame_rate,"
                        "duration", "-of", "default=nw=1", path],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    return dict(l.split("=", 1) for l in p.stdout.split())


class FormatsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="railwave-formats-")

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def path(self, name):
        return os.path.join(self.tmp, name)

    def render(self, *args, ok=True, size=SIZE, **kw):
        rc, out, err = rt.rw("render", "--size", "%dx%d" % size, *args, **kw)
        if ok:
            self.assertEqual(rc, 0, err)
        return rc, out, err

    def one_line_error(self, rc, err, status):
        self.assertEqual(rc, status, err)
        lines = [l for l in err.splitlines() if l.strip() and not l.startswith("render: ")]
        self.assertEqual(len(lines), 1, err)
        self.assertTrue(lines[0].startswith("railwave: "), err)
        return lines[0]

    def no_partial_files(self):
        self.assertEqual([n for n in os.listdir(self.tmp) if ".part" in n], [])

    def assert_colours_as_rendered(self, frames, pngdir, indices):
        w, h = SIZE
        for i in indices:
            png = rt.decode(rt.read(os.path.join(pngdir, "frame_%05d.png" % i)))
            want = block_means(png[2], w, h)
            got = block_means(frames[i], w, h)
            d = sorted(abs(a - b) for a, b in zip(want, got))
            self.assertLess(d[int(0.99 * len(d))], 5.0, "frame %d" % i)
            self.assertLess(sum(d) / len(d), 1.5, "frame %d" % i)

    # ------------------------------------------------------------- GIF

    def test_gif_has_the_frames_size_delays_and_loop(self):
        if not HAVE["gif"]:
            self.skipTest("built without GIF output")
        for fps, frames in ((30, 7), (12.5, 5), (50, 4)):
            gif = self.path("anim_%g.gif" % fps)
            self.render("--frames", str(frames), "--fps", str(fps), "--gif", gif)
            screen, rects, delays, loop, whole = gif_read(rt.read(gif))
            self.assertEqual(screen, SIZE)
            self.assertEqual(rects, [(0, 0) + SIZE] * frames)
            self.assertTrue(whole)
            self.assertEqual(loop, 0)  # forever
            # every delay is 1/fps rounded one way or the other, and the
            # whole lasts frames/fps to the GIF's 0.01 s
            self.assertEqual(len(delays), frames)
            self.assertTrue(set(delays) <= {int(100 / fps), -int(-100 // fps)}, delays)
            self.assertEqual(sum(delays), round(100 * frames / fps))
            if FFPROBE:
                info = probe(gif)
                self.assertEqual(info["codec_name"], "gif")
                self.assertEqual(int(info["nb_read_frames"]), frames)
                self.assertEqual((int(info["width"]), int(info["height"])), SIZE)
        self.no_partial_files()

    @unittest.skipUnless(FFPROBE, "ffmpeg is not installed")
    def test_gif_and_mp4_keep_the_colours_of_the_png_frames(self):
        if not (HAVE["gif"] and HAVE["video"]):
            self.skipTest("built without GIF or video output")
        out, gif, mp4, apng = (self.path(n) for n in ("all", "all.gif", "all.mp4", "all.png"))
        # every output at once, in one run
        self.render("--frames", "6", "--camera", "follow", "--out", out, "--apng", apng,
                    "--gif", gif, "--mp4", mp4)
        self.assertEqual(len(rt.apng_frames(rt.read(apng))[1]), 6)
        self.assertEqual(len([n for n in os.listdir(out) if n.endswith(".png")]), 6)
        for path in (gif, mp4):
            frames = decoded_frames(path, *SIZE)
            self.assertEqual(len(frames), 6, path)
            self.assert_colours_as_rendered(frames, out, (0, 5))
            # the wave moves: the frames differ
            self.assertNotEqual(frames[0], frames[5], path)

    # ------------------------------------------------------------- MP4

    @unittest.skipUnless(FFPROBE, "ffprobe is not installed")
    def test_mp4_has_the_frames_duration_rate_and_size(self):
        if not HAVE["video"]:
            self.skipTest("built without video output")
        for fps, frames, size in ((30, 9, SIZE), (12.5, 5, (322, 182))):
            mp4 = self.path("anim_%g.mp4" % fps)
            self.render("--frames", str(frames), "--fps", str(fps), "--mp4", mp4, size=size)
            info = probe(mp4)
            self.assertEqual(info["codec_name"], "h264")
            self.assertEqual(info["pix_fmt"], "yuv420p")
            self.assertEqual((int(info["width"]), int(info["height"])), size)
            self.assertEqual(int(info["nb_read_frames"]), frames)
            num, den = (int(x) for x in info["r_frame_rate"].split("/"))
            self.assertAlmostEqual(num / den, fps, places=9)
            self.assertAlmostEqual(float(info["duration"]), frames / fps, delta=1e-3)
        self.no_partial_files()

    @unittest.skipUnless(FFPROBE, "ffprobe is not installed")
    def test_mp4_and_gif_to_a_pipe_or_an_appended_file(self):
        if not HAVE["video"]:
            self.skipTest("built without video output")
        dump = self.path("piped.mp4")
        with open(dump, "wb") as f:
            p = subprocess.run([rt.RAILWAVE, "render", "--size", "%dx%d" % SIZE, "--frames",
                                "4", "--mp4", "/dev/stdout"], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, timeout=120, env=env())
            f.write(p.stdout)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stdout[4:8], b"ftyp")
        self.assertTrue(b"moof" in p.stdout, "a pipe: fragments, written without seeking back")
        self.assertEqual(int(probe(dump)["nb_read_frames"]), 4)
        # after bytes of its own on the same descriptor, appended to a file:
        # the video still starts where railwave began writing, and plays
        with open(dump, "wb") as f:
            f.write(b"head")
        with open(dump, "ab") as f:
            p = subprocess.run([rt.RAILWAVE, "render", "--size", "%dx%d" % SIZE, "--frames",
                                "3", "--mp4", "/dev/stdout"], stdout=f,
                               stderr=subprocess.PIPE, timeout=120, env=env())
        self.assertEqual(p.returncode, 0, p.stderr)
        data = rt.read(dump)
        self.assertEqual(data[:4], b"head")
        self.assertTrue(b"moof" in data, "appending: no seeking back, fragments")
        with open(dump, "wb") as f:
            f.write(data[4:])
        self.assertEqual(int(probe(dump)["nb_read_frames"]), 3)
        # the same descriptor positioned, not appending: seeks count from there
        with open(dump, "wb") as f:
            f.write(b"head")
        with open(dump, "r+b") as f:
            f.seek(4)
            p = subprocess.run([rt.RAILWAVE, "render", "--size", "%dx%d" % SIZE, "--frames",
                                "3", "--mp4", "/dev/stdout"], stdout=f,
                               stderr=subprocess.PIPE, timeout=120, env=env())
        self.assertEqual(p.returncode, 0, p.stderr)
        data = rt.read(dump)
        self.assertEqual(data[:4], b"head")
        self.assertFalse(b"moof" in data, "positioned: one whole MP4, not fragments")
        with open(dump, "wb") as f:
            f.write(data[4:])
        self.assertEqual(int(probe(dump)["nb_read_frames"]), 3)
        if HAVE["gif"]:  # a GIF is written front to back: a pipe takes it as it is
            p = subprocess.run([rt.RAILWAVE, "render", "--size", "%dx%d" % SIZE, "--frames",
                                "3", "--gif", "/dev/stdout"], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, timeout=120, env=env())
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(len(gif_read(p.stdout)[1]), 3)

    # ------------------------------------------------------- failures

    def test_what_the_formats_cannot_take_is_refused_before_anything_is_made(self):
        out, gif, mp4 = self.path("refused"), self.path("refused.gif"), self.path("refused.mp4")
        cases = [
            (["--mp4", mp4, "--size", "321x180"], "even width and height"),
            (["--mp4", mp4, "--size", "320x181"], "--size 320x180"),
            (["--gif", gif, "--fps", "60"], "--fps 50 or less"),
            (["--gif", gif, "--apng", gif], "the same file as --apng"),
            (["--gif", mp4, "--mp4", mp4], "the same file as --gif"),
            (["--gif", ""], "empty file name"),
            (["--mp4", ""], "empty file name"),
        ]
        for args, said in cases:
            rc, _, err = rt.rw("render", "--frames", "2", "--out", out, *args)
            line = self.one_line_error(rc, err, 2)
            self.assertIn(said, line)
            self.assertFalse(os.path.exists(out), args)
            self.assertFalse(os.path.exists(gif) or os.path.exists(mp4), args)
        rc, _, err = rt.rw("render", "--frames", "2")
        self.assertIn("--gif FILE", self.one_line_error(rc, err, 2))

    def test_file_size_limit_leaves_no_gif_or_mp4(self):
        wanted = [f for f, have in (("gif", HAVE["gif"]), ("mp4", HAVE["video"])) if have]
        if not wanted:
            self.skipTest("built without GIF and video output")
        for kind in wanted:
            target = self.path("efbig." + kind)
            rc, _, err = self.render("--frames", "30", "--" + kind, target, ok=False,
                                     limit_bytes=8000)
            line = self.one_line_error(rc, err, 1)
            self.assertIn("File too large", line)
            self.assertIn(target, line)
            self.assertFalse(os.path.exists(target))
            self.no_partial_files()

    def test_interrupted_run_leaves_no_gif_or_mp4(self):
        if not (HAVE["gif"] and HAVE["video"]):
            self.skipTest("built without GIF or video output")
        gif, mp4 = self.path("int.gif"), self.path("int.mp4")
        p = subprocess.Popen([rt.RAILWAVE, "render", "--size", "%dx%d" % SIZE, "--frames",
                              "3000", "--gif", gif, "--mp4", mp4], stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, text=True, env=env())
        first = p.stderr.readline()  # the first progress line: frames are being written
        self.assertTrue(first.startswith("render: "), first)
        self.assertTrue([n for n in os.listdir(self.tmp) if ".part" in n])
        p.send_signal(signal.SIGINT)
        err = first + p.stderr.read()
        p.stderr.close()
        self.assertEqual(p.wait(timeout=120), 1, err)
        self.one_line_error(1, err, 1)
        self.assertIn("interrupted", err)
        self.assertFalse(os.path.exists(gif) or os.path.exists(mp4))
        self.no_partial_files()

    def test_the_video_writer_is_loaded_only_for_a_video(self):
        """The renderer's module alone, without railwave-video.so beside it:
        PNG frames and a GIF need no libavcodec; a video says what is
        missing (exit 1, one line) and leaves no file."""
        if not HAVE["video"]:
            self.skipTest("built without video output")
        build = os.path.dirname(os.path.dirname(rt.RAILWAVE))
        alone = os.path.join(self.tmp, "alone")
        os.makedirs(alone, exist_ok=True)
        module = os.path.join(alone, "railwave-render.so")
        shutil.copy(os.path.join(build, "render", "railwave-render.so"), module)
        out = subprocess.run(["ldd", module], capture_output=True, text=True).stdout
        self.assertNotIn("libavcodec", out)
        e = dict(env(), RAILWAVE_RENDER_MODULE=module)
        gif, mp4 = self.path("alone.gif"), self.path("alone.mp4")
        args = [rt.RAILWAVE, "render", "--size", "%dx%d" % SIZE, "--frames", "2"]
        if HAVE["gif"]:
            p = subprocess.run(args + ["--gif", gif], capture_output=True, text=True, env=e,
                               timeout=120)
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(len(gif_read(rt.read(gif))[1]), 2)
        p = subprocess.run(args + ["--mp4", mp4], capture_output=True, text=True, env=e,
                           timeout=120)
        line = self.one_line_error(p.returncode, p.stderr, 1)
        self.assertIn("cannot load the video writer", line)
        self.assertIn("railwave-video.so", line)
        self.assertFalse(os.path.exists(mp4))
        self.no_partial_files()

    # --------------------------------------------------------- browser

    @unittest.skipUnless(shutil.which("chromium"), "chromium is not installed")
    def test_gif_and_mp4_play_in_a_browser(self):
        """Chromium's own decoders: the GIF through ImageDecoder (animated,
        every frame, looping, 1/fps a frame); the MP4 in a <video> element
        (its size and length, and each frame, sought to, drawn to a canvas).
        The frames it decodes must differ as the wave moves."""
        if not (HAVE["gif"] and HAVE["video"]):
            self.skipTest("built without GIF or video output")
        gif, mp4 = self.path("browser.gif"), self.path("browser.mp4")
        self.render("--frames", "4", "--fps", "10", "--gif", gif, "--mp4", mp4)
        page = self.path("browser_formats.html")
        with open(page, "w") as f:
            f.write(BROWSER_PAGE.replace("@GIF@", base64.b64encode(rt.read(gif)).decode())
                    .replace("@MP4@", base64.b64encode(rt.read(mp4)).decode()))
        out = "pending"
        for budget in (20000, 60000, 120000, 240000):
            profile = tempfile.mkdtemp(dir=self.tmp)
            p = subprocess.run(["chromium", "--headless", "--no-sandbox", "--disable-gpu",
                                "--disable-quic", "--no-first-run",
                                "--disable-background-networking",
                                "--disable-component-update", "--disable-sync",
                                "--autoplay-policy=no-user-gesture-required",
                                "--user-data-dir=" + profile,
                                "--virtual-time-budget=%d" % budget, "--dump-dom",
                                "file://" + page],
                               capture_output=True, text=True, timeout=180)
            out = p.stdout.split('<pre id="out">', 1)[-1].split("<", 1)[0]
            if "pending" not in out:
                break
        mp4_line, gif_line = (out.splitlines() + ["", ""])[:2]
        self.assertTrue(gif_line.startswith("gif animated=true frames=4 repetition=Infinity"),
                        out)
        sums = [x.split(":") for x in gif_line.split()[4:]]
        self.assertEqual([d for _, _, d in sums], ["100000"] * 4, out)  # microseconds
        self.assertEqual(len({c for _, c, _ in sums}), 4, out)
        self.assertTrue(mp4_line.startswith("mp4 %dx%d duration=0.4 " % SIZE), out)
        sums = mp4_line.split()[3:]
        self.assertEqual(len(sums), 4, out)
        self.assertEqual(len(set(sums)), 4, out)


BROWSER_PAGE = """<html><body><pre id="out">pending</pre><script>
const bytes = b64 => Uint8Array.from(atob(b64), c => c.charCodeAt(0));
function checksum(source, w, h) {
  const c = new OffscreenCanvas(w, h);
  const g = c.getContext('2d');
  g.drawImage(source, 0, 0);
  const px = g.getImageData(0, 0, w, h).data;
  let s = 0;
  for (let k = 0; k < px.length; k += 7) s = (s * 31 + px[k]) >>> 0;
  return s;
}
async function gif() {
  const dec = new ImageDecoder({data: bytes("@GIF@"), type: 'image/gif'});
  await dec.tracks.ready;
  await dec.completed;
  const tr = dec.tracks.selectedTrack;
  const sums = [];
  for (let i = 0; i < tr.frameCount; i++) {
    const r = await dec.decode({frameIndex: i});
    sums.push(i + ':' + checksum(r.image, r.image.displayWidth, r.image.displayHeight) + ':' +
              r.image.duration);
  }
  return 'gif animated=' + tr.animated + ' frames=' + tr.frameCount +
         ' repetition=' + tr.repetitionCount + ' ' + sums.join(' ');
}
async function mp4() {
  const v = document.createElement('video');
  v.muted = true;
  v.preload = 'auto';
  document.body.appendChild(v);
  v.src = URL.createObjectURL(new Blob([bytes("@MP4@")], {type: 'video/mp4'}));
  await new Promise((ok, fail) => {
    v.onloadeddata = ok;
    v.onerror = () => fail(new Error('video error ' + (v.error && v.error.message)));
  });
  const sums = [];
  for (let i = 0; i < 4; i++) {
    await new Promise(ok => { v.onseeked = ok; v.currentTime = (i + 0.5) / 10; });
    sums.push(checksum(v, v.videoWidth, v.videoHeight));
  }
  return 'mp4 ' + v.videoWidth + 'x' + v.videoHeight + ' duration=' + v.duration + ' ' +
         sums.join(' ');
}
// Headless Chromium's virtual time runs ahead whenever the page is idle,
// and a video or image decodes on other threads in real time: on a busy
// machine the budget ran out before they had (the test failed "pending").
// A tick that keeps the page busy for a moment of real time each virtual
// millisecond holds virtual time back to about real time until the end.
const tick = setInterval(() => { let x = 0; for (let i = 0; i < 2e5; i++) x += i; }, 1);
(async () => {
  const out = document.getElementById('out');
  const lines = [];
  // the video first: after an ImageDecoder has run, headless Chromium's
  // virtual time no longer lets a <video> load
  for (const f of [mp4, gif]) {
    try { lines.push(await f()); } catch (e) { lines.push('error ' + e); }
  }
  clearInterval(tick);
  out.textContent = lines.join('\\n');
})();
</script></body></html>
"""


def main():
    if len(sys.argv) < 4:
        print("usage: formats_test.py /path/to/railwave GIF VIDEO", file=sys.stderr)
        return 2
    rt.RAILWAVE = os.path.abspath(sys.argv[1])
    HAVE["gif"], HAVE["video"] = sys.argv[2] == "1", sys.argv[3] == "1"
    prog = [sys.argv[0]] + sys.argv[4:]
    return 0 if unittest.main(argv=prog, exit=False).result.wasSuccessful() else 1


if __name__ == "__main__":
    sys.exit(main())
