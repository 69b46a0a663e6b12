#!/usr/bin/env python3
"""End-to-end frames per second of railwave render (simulate, render with
OSMesa, read back, encode PNG, write), at 1920x1080 and 1280x720, under
constant loads and with the coupled vehicle (D with a 60 mm wheel flat in
slow motion x10: the solver's 1e-4 s step, the profiled tyres, springs,
force arrows and the F(t) inset);
and at 1920x1080 what each output costs when it is the only one (PNG frames,
APNG, GIF, MP4) and all four at once.

    python3 tests/render/bench_render.py /path/to/railwave [FRAMES]

Prints the figures; asserts nothing about speed. The time is the whole
command's wall clock, start-up (context, font, solver) included, divided
into the frames it wrote; the encoder runs on its own thread.
"""
import os
import shutil
import subprocess
import sys
import tempfile
import time


def bench(railwave, size, frames, extra=()):
    out = tempfile.mkdtemp(prefix="railwave-bench-")
    try:
        t0 = time.monotonic()
        p = subprocess.run([railwave, "render", "--out", out, "--force", "--size", size,
                            "--frames", str(frames), *extra],
                           capture_output=True, text=True)
        dt = time.monotonic() - t0
        if p.returncode != 0:
            raise SystemExit(p.stderr)
        n = len([f for f in os.listdir(out) if f.endswith(".png")])
        mb = sum(os.path.getsize(os.path.join(out, f)) for f in os.listdir(out)) / 1e6
        return n / dt, mb / n
    finally:
        shutil.rmtree(out, ignore_errors=True)


def bench_outputs(railwave, frames, outputs):
    """(frames per second, CPU ms per frame, MB per frame of each output) of
    one run at 1080p writing `outputs` (a subset of out, apng, gif, mp4).
    The CPU time (user and system, every thread) is what the outputs cost
    whatever else the machine runs; the wall clock is not."""
    tmp = tempfile.mkdtemp(prefix="railwave-bench-")
    try:
        paths = {"out": os.path.join(tmp, "frames"), "apng": os.path.join(tmp, "a.png"),
                 "gif": os.path.join(tmp, "a.gif"), "mp4": os.path.join(tmp, "a.mp4")}
        args = [a for o in outputs for a in ("--" + o, paths[o])]
        t0 = time.monotonic()
        with open(os.path.join(tmp, "stderr"), "w+") as err:
            p = subprocess.Popen([railwave, "render", "--size", "1920x1080", "--frames",
                                  str(frames), *args], stdout=subprocess.DEVNULL, stderr=err)
            _, status, usage = os.wait4(p.pid, 0)
            p.returncode = os.waitstatus_to_exitcode(status)
            dt = time.monotonic() - t0
            if p.returncode != 0:
                err.seek(0)
                raise SystemExit(err.read())
        cpu_ms = 1e3 * (usage.ru_utime + usage.ru_stime) / frames
        sizes = []
        for o in outputs:
            if o == "out":
                size = sum(os.path.getsize(os.path.join(paths[o], f))
                           for f in os.listdir(paths[o]) if f.endswith(".png"))
            else:
                size = os.path.getsize(paths[o])
            sizes.append("%s %.3f" % (o, size / 1e6 / frames))
        return frames / dt, cpu_ms, ", ".join(sizes)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def main():
    railwave = sys.argv[1]
    frames = int(sys.argv[2]) if len(sys.argv) > 2 else 90
    print("railwave render, %d frames each, %d CPUs" % (frames, os.cpu_count()))
    for size in ("1920x1080", "1280x720"):
        for label, extra in (("2x supersampled (default)", ()),
                             ("no supersampling", ("--supersample", "1"))):
            fps, mb = bench(railwave, size, frames, extra)
            print("  %-9s %-26s %6.1f frames/s  (%.2f MB per frame)" % (size, label, fps, mb))
    coupled = ("--model", "vehicle", "--vehicle", "D", "--wheel-flat", "1:60",
               "--slow-motion", "10")
    for size in ("1920x1080", "1280x720"):
        fps, mb = bench(railwave, size, frames, coupled)
        print("  %-9s %-26s %6.1f frames/s  (%.2f MB per frame)"
              % (size, "coupled D, flat, slow x10", fps, mb))
    print("railwave render 1920x1080, one output or all, %d frames each" % frames)
    for outputs in (("out",), ("apng",), ("gif",), ("mp4",), ("out", "apng", "gif", "mp4")):
        fps, cpu_ms, sizes = bench_outputs(railwave, frames, outputs)
        print("  %-20s %6.1f frames/s  %6.0f CPU ms per frame  (MB per frame: %s)" %
              ("+".join(outputs), fps, cpu_ms, sizes))
    print("(the machine's cores may be shared: say so when quoting these)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
