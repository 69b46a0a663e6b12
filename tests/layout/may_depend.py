#!/usr/bin/env python3
"""Every #include of core/, app/ and render/ is one its folder's README
allows on its "May depend on:" line.

    python3 tests/layout/may_depend.py [--root DIR]

A file is governed by the README.md of its folder or, if its folder has
none, of the nearest folder above it (app/tui/ by app/README.md). The
line is read up to its first full stop; its items are separated by commas,
semicolons and "and"; each must name at least one of:
  - a folder, in backticks with a trailing slash (`app/cli/`, `model/`),
    from the top of the tree or from the README's folder or one above it;
    its headers may be included (generated ones in the build tree too);
  - a header, in backticks (`render/api/render.h`, `app_config.h`);
  - the core's public headers ("the core's public headers", "the public
    headers"): core/include/railwave/;
  - a library: libm, pthreads, libdl, libinih, ncursesw, OSMesa, libpng,
    zlib, FreeType, giflib, libimagequant, libavcodec, libavformat,
    libavutil, libswscale, MPI, Python's C API, numpy (includes.py maps
    the system headers to them); libc (the C library and POSIX) every
    folder has, named or not.
An item may be limited to a subfolder with "(tui/ only)"; any other
parenthesis is a comment. A folder's own headers need no naming. Inside
core/src, calling a function of another folder through the public headers
counts as depending on that folder (includes.py).

Fails with each include that is not allowed (file, line, include), and
with each README line it cannot read. Standard library only.
"""
import argparse
import os
import re
import sys

import includes

TOPS = ["core", "app", "render"]
PUBLIC = "core/include/railwave"
LIBRARIES = {
    "libc": r"libc",
    "libm": r"libm",
    "pthreads": r"pthreads?|libpthread",
    "libdl": r"libdl",
    "libinih": r"libinih|inih",
    "ncursesw": r"ncursesw?",
    "OSMesa": r"OSMesa",
    "libpng": r"libpng",
    "zlib": r"zlib",
    "FreeType": r"FreeType",
    "giflib": r"giflib",
    "libimagequant": r"libimagequant",
    "libavcodec": r"libavcodec",
    "libavformat": r"libavformat",
    "libavutil": r"libavutil",
    "libswscale": r"libswscale",
    "MPI": r"(?:Open)?MPI",
    "Python's C API": r"Python's C API",
    "numpy": r"numpy(?:'s)?",
}


def sentence(text):
    """What follows "May depend on:" up to its first full stop (outside
    backticks and parentheses) or blank line; None without the line."""
    i = text.find("May depend on:")
    if i < 0:
        return None
    rest = text[i + len("May depend on:"):]
    rest = rest.split("\n\n", 1)[0]
    depth, tick = 0, False
    for j, ch in enumerate(rest):
        if ch == "`":
            tick = not tick
        elif not tick and ch == "(":
            depth += 1
        elif not tick and ch == ")":
            depth -= 1
        elif not tick and depth == 0 and ch == "." and (j + 1 == len(rest) or rest[j + 1].isspace()):
            return " ".join(rest[:j].split())
    return " ".join(rest.split())


def items(line):
    """The line split at commas, semicolons and "and" outside backticks and
    parentheses."""
    out, cur, depth, tick, i = [], "", 0, False, 0
    while i < len(line):
        ch = line[i]
        if ch == "`":
            tick = not tick
        elif not tick and ch == "(":
            depth += 1
        elif not tick and ch == ")":
            depth -= 1
        if not tick and depth == 0 and (ch in ",;" or line.startswith(" and ", i)):
            out.append(cur.strip())
            cur = ""
            i += 1 if ch in ",;" else 5
            continue
        cur += ch
        i += 1
    out.append(cur.strip())
    return [x for x in out if x]


class Rule:
    """One README's line: the folders, files and libraries it names, each
    with the subfolder it is limited to (None: the whole folder)."""

    def __init__(self, readme, line, root, gen):
        self.readme, self.line = readme, line
        self.folder = os.path.dirname(readme)
        self.folders, self.files, self.libraries, self.errors = [], [], [], []
        for item in items(line):
            self.read(item, root, gen)

    def find(self, name, root, gen, want_dir):
        starts = [""]
        d = self.folder
        while d:
            starts.append(d)
            d = os.path.dirname(d)
        for s in starts:
            rel = os.path.normpath(os.path.join(s, name))
            if want_dir and os.path.isdir(os.path.join(root, rel)):
                return rel
            if not want_dir and (os.path.isfile(os.path.join(root, rel)) or rel in gen):
                return rel
        return None

    def read(self, item, root, gen):
        scope = None
        m = re.search(r"\(\s*`?([\w./-]+/)`?\s+only\s*\)", item)
        if m:
            scope = os.path.normpath(os.path.join(self.folder, m.group(1)))
        named = False
        for tok in re.findall(r"`([^`]+)`", item):
            if tok.endswith("/") or tok.endswith(".h"):
                named = True
                found = self.find(tok.rstrip("/"), root, gen, tok.endswith("/"))
                if found is None:
                    self.errors.append(f"names `{tok}`, which is no "
                                       f"{'folder' if tok.endswith('/') else 'header'} here")
                elif tok.endswith("/"):
                    self.folders.append((found, scope))
                else:
                    self.files.append((found, scope))
        prose = re.sub(r"`[^`]*`", " ", re.sub(r"\([^()]*\)", " ", item))
        if re.search(r"\bpublic headers\b", prose):
            named = True
            self.folders.append((PUBLIC, scope))
        for lib, pattern in LIBRARIES.items():
            if re.search(r"(?<![\w-])(?:" + pattern + r")(?![\w-])", prose, re.I):
                named = True
                self.libraries.append((lib, scope))
        if not named:
            self.errors.append(f"cannot read \"{item}\": name a folder (`dir/`), a header "
                               "(`dir/name.h`) or a library")

    def allows(self, inc):
        """None if the include is allowed, else what it depends on."""
        path = inc.path

        def within(scope):
            return scope is None or path.startswith(scope + "/")
        if inc.library is not None:
            if inc.library == "libc" or any(lib == inc.library and within(s)
                                            for lib, s in self.libraries):
                return None
            return inc.library
        built = inc.folder.endswith(" (build)")
        folder = inc.folder[:-len(" (build)")] if built else inc.folder
        if folder == os.path.dirname(path):
            return None
        if any(f == folder and within(s) for f, s in self.folders):
            return None
        if any(f == inc.target and within(s) for f, s in self.files):
            return None
        return f"`{os.path.basename(inc.target)}` (generated in {folder}/)" if built \
            else folder + "/"


def governing(path, root):
    d = os.path.dirname(path)
    while d:
        if os.path.isfile(os.path.join(root, d, "README.md")):
            return os.path.join(d, "README.md")
        if d in TOPS:
            return None
        d = os.path.dirname(d)
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", help="the source tree (default: this file's)")
    args = ap.parse_args()
    root = includes.root_of(args.root)
    r = includes.Resolver(root)
    rules, problems, bad = {}, [], []
    governed = {}
    for path in includes.sources(root):
        readme = governing(path, root)
        governed.setdefault(readme, []).append(path)
    for readme in sorted(governed, key=lambda x: x or ""):
        files = governed[readme]
        if readme is None:
            problems.append(f"{files[0]} (and {len(files) - 1} more): no README.md above them")
            continue
        text = open(os.path.join(root, readme), encoding="utf-8").read()
        line = sentence(text)
        if line is None:
            dirs = sorted({os.path.dirname(f) + "/" for f in files})
            problems.append(f"{readme}: no \"May depend on:\" line, and it governs "
                            f"{', '.join(dirs)}")
            continue
        rules[readme] = rule = Rule(readme, line, root, r.gen)
        problems += [f"{readme}: {e}" for e in rule.errors]
    missing = {}
    checked = 0
    for readme, rule in sorted(rules.items()):
        for path in governed[readme]:
            for inc in r.includes(path):
                checked += 1
                if inc.error:
                    bad.append(f"{inc.where()}: {inc.error}")
                    continue
                what = rule.allows(inc)
                if what is not None:
                    bad.append(f"{inc.where()}: {what} is not on {readme}'s May depend on")
                    missing.setdefault(readme, {}).setdefault(what, 0)
                    missing[readme][what] += 1
    for p in problems:
        print(p)
    for b in bad:
        print(b)
    for readme, what in sorted(missing.items()):
        print(f"{readme} does not name: " +
              ", ".join(f"{w} ({n})" for w, n in sorted(what.items())))
    print(f"may_depend: {len(rules)} READMEs read, {checked} includes (and calls through the "
          f"public headers) checked, {len(bad)} not allowed, {len(problems)} README problem(s)")
    return 1 if bad or problems else 0


if __name__ == "__main__":
    sys.exit(main())
