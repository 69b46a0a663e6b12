#!/usr/bin/env python3
"""What today's command lines print and write, recorded, to compare a change against.

    python3 tests/app/golden.py record BUILD OUT.json    # before a change
    python3 tests/app/golden.py compare BUILD OUT.json   # after it: every difference

BUILD is a build directory (its app/railwave and app/python). Each command
line below runs in a scratch directory of its own holding copies of a few
input files; what is recorded is its exit status, standard output, standard
error and every file it left in the directory (text whole, binary as a
SHA-256). A refactoring keeps all of them byte for byte; a change that an
issue asks for shows up here, to be read and then recorded anew. Not a test
of the suite (it asserts nothing about the physics): a tool for the
developer, some two minutes on two cores. Standard library only.
"""
import concurrent.futures
import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

TOP = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# input files each scratch directory holds
FILES = {
    "track.ini": "[track]\nname = mine\nrail = UIC60\nmodulus_MPa = 40\ndamping_kNs_per_m2 = 50\n"
                 "[segments]\n0 = 40\n30 = 80 : 60\n",
    "bad_track.ini": "[track]\nmodulus_MPa = -3\n",
    "dup.ini": "[track]\nrail = R65\nrail = UIC60\n",
    "veh.ini": "[vehicle]\nname = two\n[wheels]\nwheel_m_kN = 0:100\nwheel_m_kN = -2.5:110\n",
    "bad_veh.ini": "[vehicle]\nname = x\n[body]\nmass_t = 0\n",
    "scn.ini": "[scenario]\ntrack = soft\nspeed = 180\nvehicle = D\n",
    "bad_scn.ini": "[scenario]\nsp = 180\n",
    "prof.csv": "x_m,z_mm\n" + "".join("%g,%g\n" % (0.5 * i - 40, 0.3 * ((i * 7) % 5 - 2))
                                       for i in range(300)),
    "bad_prof.csv": "x_m,z_mm\n0,1\n5,2\n",
}

R = "railwave"
CASES = [
    # top level
    [R], [R, "--help"], [R, "--version"], [R, "nosuch"], [R, "--nosuch"], [R, "-x"],
    *[[R, c, "--help"] for c in ("profile", "run", "sweep", "merge", "presets", "modes", "tui",
                                  "render")],
    [R, "presets"], [R, "presets", "--format", "json"], [R, "presets", "extra"],
    # profile
    [R, "profile"], [R, "profile", "--format", "json"],
    [R, "profile", "--vehicle", "D", "--season", "winter", "--speed", "120", "--format", "json"],
    [R, "profile", "--vehicle", "C", "--modulus", "56", "--step", "0.5"],
    [R, "profile", "--vehicle", "single", "--track", "soft", "--speed", "200", "--format", "json"],
    [R, "profile", "--loads", "0:115,-2.3:100", "--from", "-10", "--to", "5", "--step", "0.25"],
    [R, "profile", "--track", "track.ini", "--format", "json"],
    [R, "profile", "--rail", "UIC60", "--ei", "6.5", "--rail-mass", "60", "--w-foot", "400",
     "--w-head", "300", "--added-mass", "100", "--damping", "50", "--sleeper-spacing", "0.6",
     "--format", "json"],
    [R, "profile", "--method", "fe", "--format", "json", "--speed", "80"],
    [R, "profile", "--method", "fe", "--step", "0.5", "--vehicle", "D", "--element", "0.1"],
    [R, "profile", "--model", "vehicle", "--vehicle", "D", "--format", "json"],
    [R, "profile", "--model", "vehicle", "--vehicle", "quarter", "--method", "fe", "--step", "1"],
    [R, "profile", "--support", "tensionless", "--method", "fe", "--format", "json"],
    [R, "profile", "--support", "hardening", "--support-k0", "8", "--support-w0", "1",
     "--method", "fe", "--step", "1"],
    [R, "profile", "--axle-load", "250", "--vehicle", "A", "--format", "json"],
    [R, "profile", "--vehicle", "veh.ini", "--step", "1"],
    [R, "profile", "--speed", "abc"], [R, "profile", "--speed", "-5"],
    [R, "profile", "--speed", "1e400"], [R, "profile", "--speed", "nan"],
    [R, "profile", "--modulus", "0"], [R, "profile", "--season", "autumn"],
    [R, "profile", "--season", "summer", "--modulus", "90"],
    [R, "profile", "--vehicle", "Z"], [R, "profile", "--track", "nosuch.ini"],
    [R, "profile", "--track", "bad_track.ini"], [R, "profile", "--track", "dup.ini"],
    [R, "profile", "--vehicle", "bad_veh.ini"], [R, "profile", "--from", "5", "--to", "-5"],
    [R, "profile", "--damping", "0", "--track", "soft", "--speed", "300"],
    [R, "profile", "--method", "exact", "--support", "tensionless"],
    [R, "profile", "--wheel-flat", "1:40"], [R, "profile", "--format", "xml"],
    [R, "profile", "--joints", "25"], [R, "profile", "--track", "jointed"],
    [R, "profile", "stray"], [R, "profile", "--speed"],
    # run
    [R, "run", "--distance", "5"],
    [R, "run", "--distance", "10", "--vehicle", "D", "--season", "winter", "--out", "r.csv",
     "--snapshot", "0.2", "snap.csv", "--summary", "s.json"],
    [R, "run", "--duration", "0.2", "--interval", "0.01", "--joints", "25", "--start", "10"],
    [R, "run", "--distance", "20", "--random-stiffness", "40:120:2:7", "--interval", "0.02"],
    [R, "run", "--distance", "20", "--modulus-profile", "0:24,10:90", "--interval", "0.02"],
    [R, "run", "--distance", "8", "--model", "vehicle", "--vehicle", "D", "--wheel-flat", "1:40",
     "--season", "winter", "--summary", "s.json", "--interval", "0.005"],
    [R, "run", "--distance", "8", "--model", "vehicle", "--vehicle", "C", "--track-class", "FRA4",
     "--seed", "3", "--interval", "0.01"],
    [R, "run", "--distance", "8", "--model", "vehicle", "--vehicle", "A",
     "--wheel-harmonics", "1:0.5,3:0.2:45", "--contact", "linear", "--interval", "0.01"],
    [R, "run", "--distance", "8", "--model", "vehicle", "--vehicle", "quarter",
     "--rail-harmonic", "2:0.3", "--interval", "0.01", "--summary", "s.json"],
    [R, "run", "--distance", "10", "--model", "vehicle", "--vehicle", "D", "--joints", "25",
     "--joint-dip", "10", "--start", "5", "--interval", "0.01"],
    [R, "run", "--distance", "10", "--model", "vehicle", "--vehicle", "D",
     "--irregularity", "prof.csv", "--interval", "0.01"],
    [R, "run", "--distance", "5", "--support", "tensionless", "--interval", "0.01",
     "--summary", "s.json"],
    [R, "run", "--distance", "5", "--support-friction", "1", "--interval", "0.01"],
    [R, "run", "--distance", "5", "--model", "vehicle", "--support", "hardening",
     "--support-k0", "8", "--support-w0", "1", "--interval", "0.01"],
    [R, "run", "--distance", "5", "--png", "r.png", "--out", "r.csv"],
    [R, "run", "--distance", "5", "--model", "vehicle", "--vehicle", "D", "--wheel-flat", "1:40",
     "--png", "r.png", "--out", "r.csv"],
    [R, "run", "--distance", "5", "--duration", "1"], [R, "run", "--speed", "0"],
    [R, "run", "--snapshot", "5", "x.csv", "--distance", "1"], [R, "run", "--snapshot", "1"],
    [R, "run", "--wheel-flat", "1:40"], [R, "run", "--model", "vehicle", "--vehicle", "veh.ini"],
    [R, "run", "--model", "vehicle", "--wheel-flat", "9:40"],
    [R, "run", "--model", "vehicle", "--wheel-flat", "1:600"],
    [R, "run", "--model", "vehicle", "--joint-dip", "5"],
    [R, "run", "--model", "vehicle", "--irregularity", "bad_prof.csv"],
    [R, "run", "--model", "vehicle", "--irregularity", "prof.csv", "--distance", "500"],
    [R, "run", "--model", "vehicle", "--track-class", "FRA9"],
    [R, "run", "--model", "vehicle", "--wheel-harmonics", "51:1"],
    [R, "run", "--dt", "1e-20", "--distance", "100"], [R, "run", "--element", "5"],
    [R, "run", "--interval", "1e-9", "--distance", "1e5"],
    [R, "run", "--out", "nodir/r.csv", "--distance", "1"], [R, "run", "--out", ".", "--distance", "1"],
    [R, "run", "--damping", "0", "--track", "soft", "--speed", "300", "--distance", "5"],
    [R, "run", "--random-stiffness", "1:2:3"], [R, "run", "--modulus-profile", "0:24,x"],
    [R, "run", "--joints", "1"],
    # sweep
    [R, "sweep"], [R, "sweep", "--vehicles", "A,D", "--seasons", "winter", "--speeds", "80"],
    [R, "sweep", "--moduli", "30,60", "--speeds", "60:100:20", "--vehicles", "C", "--out", "w.csv"],
    [R, "sweep", "--method", "fe", "--vehicles", "D", "--speeds", "60:120:60", "--seasons", "summer"],
    [R, "sweep", "--model", "vehicle", "--vehicles", "D", "--speeds", "100", "--seasons", "winter",
     "--distance", "20", "--wheel-flat", "1:40"],
    [R, "sweep", "--model", "vehicle", "--vehicles", "C,D", "--speeds", "80:100:20",
     "--seasons", "summer", "--distance", "20", "--joints", "25", "--joint-dip", "5"],
    [R, "sweep", "--model", "vehicle", "--vehicles", "A", "--speeds", "100", "--distance", "20",
     "--track-class", "FRA4", "--realisations", "3", "--stats", "st.csv", "--seasons", "summer"],
    [R, "sweep", "--method", "fe", "--vehicles", "A", "--speeds", "100",
     "--realisations", "3", "--random-stiffness", "40:120:2:7", "--distance", "20", "--stats", "st.csv"],
    [R, "sweep", "--vehicles", "A,C", "--speeds", "60:120:30", "--shard", "0/2", "--out", "s0.csv"],
    [R, "sweep", "--vehicles", "A,C", "--speeds", "60:120:30", "--png", "sw.png", "--out", "w.csv"],
    [R, "sweep", "--vehicles", "A", "--speeds", "60:80:10", "--threads", "1", "--out", "w.csv",
     "--resume"],
    [R, "sweep", "--vehicles", "X"], [R, "sweep", "--speeds", "100:60:10"],
    [R, "sweep", "--speeds", "0:100000:1"], [R, "sweep", "--threads", "0"],
    [R, "sweep", "--shard", "2/2"], [R, "sweep", "--resume"], [R, "sweep", "--stats", "x.csv"],
    [R, "sweep", "--realisations", "0"], [R, "sweep", "--seasons", "spring"],
    [R, "sweep", "--moduli", "30", "--seasons", "summer"],
    [R, "sweep", "--method", "fe", "--damping", "0", "--track", "soft", "--speeds", "300"],
    [R, "sweep", "--model", "vehicle", "--wheel-flat", "1:40", "--vehicles", "veh.ini"],
    [R, "sweep", "--joint-dip", "5"],
    # merge
    ["sh", "-c", "railwave sweep --vehicles A,C --speeds 60:120:30 --shard 0/2 --out a.csv && "
     "railwave sweep --vehicles A,C --speeds 60:120:30 --shard 1/2 --out b.csv && "
     "railwave merge a.csv b.csv"],
    ["sh", "-c", "railwave sweep --method fe --vehicles A --speeds 100 --realisations 2 "
     "--random-stiffness 40:120:2:7 --distance 10 --shard 0/2 --out a.csv && "
     "railwave sweep --method fe --vehicles A --speeds 100 --realisations 2 "
     "--random-stiffness 40:120:2:7 --distance 10 --shard 1/2 --out b.csv && "
     "railwave merge a.csv b.csv --stats m.csv --out o.csv"],
    [R, "merge"], [R, "merge", "prof.csv"], [R, "merge", "nosuch.csv"],
    # modes
    [R, "modes"], [R, "modes", "--vehicle", "D", "--season", "winter", "--format", "json"],
    [R, "modes", "--vehicle", "C", "--format", "csv", "--harmonics", "3", "--speeds", "40:200"],
    [R, "modes", "--vehicle", "quarter", "--joints", "12.5", "--out", "m.txt"],
    [R, "modes", "--vehicle", "A", "--track", "soft", "--sleeper-spacing", "0.6"],
    [R, "modes", "--vehicle", "single"], [R, "modes", "--harmonics", "51"],
    [R, "modes", "--speeds", "100:50"], [R, "modes", "--vehicle", "veh.ini"],
    # the explorer's refusals (no terminal: before the screen opens)
    [R, "tui", "--speed", "-1"], [R, "tui", "--scenario", "bad_scn.ini"],
    [R, "tui", "--scenario", "nosuch.ini"], [R, "tui", "--record-size", "10x10"],
    [R, "tui", "--accel", "-1"], [R, "tui"],
    # render
    [R, "render", "--frames", "3", "--size", "160x90", "--out", "fr", "--supersample", "1"],
    [R, "render", "--frames", "2", "--size", "160x90", "--apng", "a.png", "--vehicle", "D",
     "--season", "winter", "--camera", "perspective", "--supersample", "1"],
    [R, "render", "--frames", "2", "--size", "160x90", "--out", "fr", "--model", "vehicle",
     "--vehicle", "D", "--wheel-flat", "1:40", "--camera", "follow", "--supersample", "1"],
    [R, "render", "--frames", "2", "--size", "160x90", "--gif", "a.gif", "--track", "soft",
     "--speed", "200", "--supersample", "1"],
    [R, "render", "--frames", "2", "--size", "160x90", "--apng", "a.png", "--joints", "25",
     "--slow-motion", "10", "--supersample", "1", "--exaggeration", "800"],
    [R, "render"], [R, "render", "--size", "10x10", "--out", "fr"],
    [R, "render", "--out", "fr", "--frames", "0"], [R, "render", "--camera", "top", "--out", "fr"],
    [R, "render", "--out", "a", "--apng", "a"],
    # scenario files
    [R, "render", "--scenario", "scn.ini", "--frames", "2", "--size", "160x90", "--out", "fr",
     "--supersample", "1"],
]

# the presets in every season and model, and their modes
CASES += [[R, "profile", "--vehicle", v, "--season", s, "--format", "json"] + m
          for v in ("A", "C", "D", "single", "quarter") for s in ("summer", "winter")
          for m in ([], ["--model", "vehicle"])]
CASES += [[R, "modes", "--vehicle", v, "--season", s, "--format", f]
          for v in ("A", "C", "D", "quarter") for s in ("summer", "winter")
          for f in ("text", "json")]
CASES += [[R, "profile", "--track", t, "--step", "1"] for t in ("default", "soft")]
CASES += [[R, "run", "--track", t, "--distance", "10", "--interval", "0.01"]
          for t in ("jointed", "transition", "soft")]

PY = [
    "import railwave as r, json\n"
    "p = r.profile(vehicle='D', modulus=24, speed=100)\n"
    "print(json.dumps(p['metrics'], sort_keys=True)); print(list(p['w_mm'][:5]))\n"
    "q = r.run(distance=5, model='vehicle', vehicle='D', wheel_flat='1:40', interval=0.01)\n"
    "print(sorted(q.keys())); print([list(v[:3]) if hasattr(v, '__len__') else v"
    " for k, v in sorted(q.items()) if k != 'summary'])\n"
    "s = r.sweep(vehicles=['A', 'D'], speeds=(60, 120, 30))\n"
    "print(sorted(s.keys())); print([list(v) for k, v in sorted(s.items())])\n"
    "for bad in (dict(speed=-1), dict(vehicle='Z'), dict(speeed=3)):\n"
    "    try: r.profile(**bad)\n"
    "    except Exception as e: print(type(e).__name__, e)\n",
]


def run_case(build, argv):
    d = tempfile.mkdtemp(prefix="golden-")
    try:
        for name, text in FILES.items():
            with open(os.path.join(d, name), "w") as f:
                f.write(text)
        env = dict(os.environ, PATH=os.path.join(build, "app") + ":" + os.environ["PATH"],
                   LC_ALL="C.UTF-8", TERM="dumb",
                   PYTHONPATH=os.path.join(build, "app", "python"))
        env.pop("CI", None)
        exe = os.path.join(build, "app", "railwave")
        if argv[0] == "python":
            argv = ["/usr/bin/python3", "-c", argv[1]]
        elif argv[0] == "sh":
            argv = ["sh", "-c", argv[2].replace("railwave ", exe + " ")]
        else:
            argv = [exe] + argv[1:]  # by path: the renderer module is found beside it
        p = subprocess.run(argv, cwd=d, env=env, capture_output=True, stdin=subprocess.DEVNULL,
                           timeout=600)
        files = {}
        for root, _, names in os.walk(d):
            for n in sorted(names):
                path = os.path.join(root, n)
                rel = os.path.relpath(path, d)
                if rel in FILES:
                    continue
                data = open(path, "rb").read()
                try:
                    text = data.decode()
                    files[rel] = text if len(text) < 200000 and "\0" not in text else \
                        "sha256:" + hashlib.sha256(data).hexdigest()
                except UnicodeDecodeError:
                    files[rel] = "sha256:" + hashlib.sha256(data).hexdigest()
        out = p.stdout.decode(errors="replace")
        if len(out) > 200000:
            out = "sha256:" + hashlib.sha256(p.stdout).hexdigest()
        # a render's progress lines come as fast as it goes: left out
        err = re.sub(r"(?m)^render: [0-9]+/[0-9]+ frames \([0-9]+ %\), [0-9.]+ fps\n", "",
                     p.stderr.decode(errors="replace"))
        return {"rc": p.returncode, "stdout": out, "stderr": err,
                "files": files}
    finally:
        shutil.rmtree(d, ignore_errors=True)


def record_all(build):
    cases = [" ".join(c) if c[0] != "sh" else c[2] for c in CASES] + ["python:" + s for s in PY]
    argvs = list(CASES) + [["python", s] for s in PY]
    with concurrent.futures.ThreadPoolExecutor(max_workers=os.cpu_count() or 2) as ex:
        results = list(ex.map(lambda a: run_case(build, a), argvs))
    return dict(zip(cases, results))


def main():
    if len(sys.argv) != 4 or sys.argv[1] not in ("record", "compare"):
        sys.exit(__doc__)
    build, path = os.path.abspath(sys.argv[2]), sys.argv[3]
    now = record_all(build)
    if sys.argv[1] == "record":
        with open(path, "w") as f:
            json.dump(now, f, indent=1, sort_keys=True)
        print("%d command lines recorded into %s" % (len(now), path))
        return
    before = json.load(open(path))
    bad = 0
    for key in before:
        if key not in now:
            print("MISSING case (removed from the list?):", key)
            continue
        a, b = before[key], now[key]
        for field in ("rc", "stdout", "stderr", "files"):
            if a[field] != b[field]:
                bad += 1
                print("DIFFERS %s: %s" % (field, key))
                if field == "files":
                    for n in sorted(set(a["files"]) | set(b["files"])):
                        if a["files"].get(n) != b["files"].get(n):
                            print("   file", n)
                elif field != "rc":
                    import difflib
                    for line in list(difflib.unified_diff(a[field].splitlines(),
                                                          b[field].splitlines(),
                                                          lineterm="", n=1))[:20]:
                        print("   ", line)
                else:
                    print("    %r -> %r" % (a[field], b[field]))
    print("%d command lines, %d differences" % (len(before), bad))
    sys.exit(1 if bad else 0)


if __name__ == "__main__":
    main()
