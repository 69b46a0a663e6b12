#!/usr/bin/env python3
"""End-to-end frames per second of railwave render (simulate, render with
OSMesa, read back, encode PNG, write), at 1920x1080 and 1280x720, under
constant loads and with the coupled vehicle (D with a 60 mm wheel flat in
slow motion x10: the solver's 1e-4 s step, the profiled tyres, springs,
force arrows and the F(t) inset).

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
    print("(the machine's cores may be shared: say so when quoting these)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
