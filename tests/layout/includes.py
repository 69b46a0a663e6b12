"""The #includes of core/, app/ and render/, resolved as the build resolves
them, for include_graph.py and may_depend.py. Standard library only.

A file's folder is its directory ("app/cli"). A "..." include is looked
for in the including file's directory, then, as <...>, on the search path
of its tree: the include_directories its meson.build gives the targets
that compile it, with meson's implicit one (the target's own directory),
each in the source tree and, for generated headers, in the build tree.
What is not found there is a system header, named by its library. A
generated header (configure_file) is in the build tree: its folder is
"DIR (build)", DIR the source folder it mirrors.

Inside core/src the public headers (core/include/railwave/) are not a floor
of their own: they declare what the folders of core/src define, and every
one of those folders includes them (railwave.h). So there, a call of a
function that a public header declares and another folder of core/src
defines counts as a dependency on that folder, as an include of its header
would ("through the public headers"): otherwise beam/ could call solve/
through railwave/steady.h and neither check would see it.
"""
import os
import re

# The trees scanned, and the search path of each (longest prefix first).
# From core/meson.build (core_public_inc, core_private_inc; the library's
# target is in core/), core/common/meson.build (include_directories('.')),
# app/meson.build (app_inc; core_dep, common_dep),
# app/python/railwave/meson.build (the extension's own directory, app_inc),
# render/meson.build (render_inc; core_dep, common_dep).
TREES = ["core/src", "core/include", "core/common", "app", "render"]
SEARCH = [
    ("core/src", ["core", "core/include", "core/src"]),
    ("core/include", ["core/include"]),
    ("core/common", ["core/common"]),
    ("app/python", ["app/python/railwave", "app", "render/api", "core/include",
                    "core/common"]),
    ("app", ["app", "render/api", "core/include", "core/common"]),
    ("render", ["render", "render/api", "core/include", "core/common"]),
]

# System headers by library, as the folder READMEs name them.
LIBC = set("""assert.h ctype.h errno.h float.h inttypes.h iso646.h limits.h locale.h
setjmp.h signal.h stdalign.h stdarg.h stdatomic.h stdbool.h stddef.h stdint.h stdio.h
stdlib.h stdnoreturn.h string.h threads.h time.h uchar.h wchar.h wctype.h
dirent.h err.h fcntl.h fnmatch.h getopt.h glob.h grp.h langinfo.h libgen.h poll.h pwd.h
regex.h sched.h spawn.h strings.h termios.h unistd.h""".split())
SYSTEM = {
    "libm": {"math.h", "complex.h", "fenv.h", "tgmath.h"},
    "pthreads": {"pthread.h", "semaphore.h"},
    "libdl": {"dlfcn.h"},
    "libinih": {"ini.h"},
    "ncursesw": {"curses.h", "ncurses.h", "ncursesw/curses.h", "term.h", "panel.h"},
    "OSMesa": {"GL/osmesa.h", "GL/gl.h", "GL/glext.h"},
    "libpng": {"png.h"},
    "zlib": {"zlib.h"},
    "FreeType": {"ft2build.h"},
    "giflib": {"gif_lib.h"},
    "libimagequant": {"libimagequant.h"},
    "Python's C API": {"Python.h"},
    "MPI": {"mpi.h"},
}
SYSTEM_PREFIXES = {"sys/": "libc", "libavcodec/": "libavcodec",
                   "libavformat/": "libavformat", "libavutil/": "libavutil",
                   "libswscale/": "libswscale", "numpy/": "numpy", "freetype/": "FreeType"}
# #include MACRO: FreeType's own way (ft2build.h defines FT_FREETYPE_H)
SYSTEM_MACROS = {"FT_": "FreeType"}

INCLUDE = re.compile(r'^\s*#\s*include\s*(?:"([^"]+)"|<([^>]+)>|([A-Za-z_]\w*))')


def root_of(path=None):
    """The source tree: --root, else two levels above this file."""
    return os.path.abspath(path or os.path.join(os.path.dirname(__file__), "..", ".."))


def sources(root):
    """Every .c and .h file of the trees, as root-relative paths."""
    out = []
    for tree in TREES:
        for d, dirs, files in os.walk(os.path.join(root, tree)):
            dirs[:] = sorted(x for x in dirs if not x.startswith("."))
            for f in sorted(files):
                if f.endswith((".c", ".h")):
                    out.append(os.path.relpath(os.path.join(d, f), root))
    return out


def generated(root):
    """The headers configure_file writes into the build tree: root-relative
    paths as they would be in the source tree."""
    out = set()
    for d, dirs, files in (w for top in ("core", "app", "render")
                           for w in os.walk(os.path.join(root, top))):
        if "meson.build" not in files:
            continue
        text = open(os.path.join(d, "meson.build"), encoding="utf-8").read()
        for call in re.finditer(r"configure_file\s*\((.*?)\)", text, re.S):
            m = re.search(r"output\s*:\s*'([^']+\.h)'", call.group(1))
            if m:
                out.add(os.path.relpath(os.path.join(d, m.group(1)), root))
    return out


def search_path(path):
    for prefix, dirs in SEARCH:
        if path == prefix or path.startswith(prefix + "/"):
            return dirs
    raise ValueError(f"{path}: in no tree of includes.SEARCH")


def scan(root, path):
    """(line number, include text, kind, name) of a file's #includes, kind
    '"', '<' or 'macro'; comments skipped."""
    out = []
    in_comment = False
    with open(os.path.join(root, path), encoding="utf-8", errors="replace") as f:
        for n, line in enumerate(f, 1):
            code = ""
            i = 0
            while i < len(line):  # drop /* */ and // comments
                if in_comment:
                    j = line.find("*/", i)
                    if j < 0:
                        i = len(line)
                    else:
                        in_comment, i = False, j + 2
                elif line.startswith("/*", i):
                    in_comment, i = True, i + 2
                elif line.startswith("//", i):
                    break
                else:
                    code += line[i]
                    i += 1
            m = INCLUDE.match(code)
            if m:
                quoted, angled, macro = m.groups()
                kind = '"' if quoted else "<" if angled else "macro"
                out.append((n, code.strip(), kind, quoted or angled or macro))
    return out


def strip_c(text):
    """The text with comments, strings and character constants blanked
    (newlines kept, so line numbers hold)."""
    return re.sub(r'/\*.*?\*/|//[^\n]*|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'',
                  lambda m: re.sub(r"[^\n]", " ", m.group(0)), text, flags=re.S)


def public_functions(root):
    """{name: public header} of every RW_API function."""
    out = {}
    d = os.path.join(root, "core/include/railwave")
    for f in sorted(os.listdir(d)):
        if f.endswith(".h"):
            text = strip_c(open(os.path.join(d, f), encoding="utf-8").read())
            text = re.sub(r"^\s*#.*$", "", text, flags=re.M)  # RW_API's own #define
            for m in re.finditer(r"\bRW_API\b[^;{]*?\b(\w+)\s*\(", text):
                out[m.group(1)] = "railwave/" + f
    return out


def definitions(root, paths):
    """{name: file} of the functions defined, not static, in paths."""
    out = {}
    for path in paths:
        if not path.endswith(".c"):
            continue
        text = strip_c(open(os.path.join(root, path), encoding="utf-8").read())
        for m in re.finditer(r"^(?!static\b|typedef\b|extern\b)[A-Za-z_][\w \t*]*?\b(\w+)"
                             r"\s*\([^;{]*\)\s*\{", text, re.M):
            out.setdefault(m.group(1), path)
    return out


class Include:
    """One #include of a file, resolved: to a project file (target, its
    folder), or to a system library (library; None if unknown)."""

    def __init__(self, path, line, text, target=None, folder=None, library=None,
                 error=None):
        self.path, self.line, self.text = path, line, text
        self.target, self.folder, self.library, self.error = target, folder, library, error

    def where(self):
        return f"{self.path}:{self.line}: {self.text}"


def folder_of(path, gen):
    d = os.path.dirname(path)
    return d + " (build)" if path in gen else d


class Resolver:
    def __init__(self, root):
        self.root = root
        self.gen = generated(root)

    def exists(self, rel):
        rel = os.path.normpath(rel)
        return os.path.isfile(os.path.join(self.root, rel)) or rel in self.gen

    def resolve(self, path, line, text, kind, name):
        if kind == "macro":
            for prefix, lib in SYSTEM_MACROS.items():
                if name.startswith(prefix):
                    return Include(path, line, text, library=lib)
            return Include(path, line, text, error=f"#include of a macro, {name}, not known")
        candidates = [os.path.dirname(path)] if kind == '"' else []
        candidates += search_path(path)
        for d in candidates:
            rel = os.path.normpath(os.path.join(d, name))
            if self.exists(rel):
                return Include(path, line, text, target=rel, folder=folder_of(rel, self.gen))
        if kind == '"':
            return Include(path, line, text, error="not found in the file's directory nor on "
                           "its search path (" + ", ".join(candidates[1:]) + ")")
        if name in LIBC:
            return Include(path, line, text, library="libc")
        for lib, headers in SYSTEM.items():
            if name in headers:
                return Include(path, line, text, library=lib)
        for prefix, lib in SYSTEM_PREFIXES.items():
            if name.startswith(prefix):
                return Include(path, line, text, library=lib)
        return Include(path, line, text, error="a system header of no library known to "
                       "tests/layout/includes.py (add it to SYSTEM)")

    def includes(self, path):
        out = [self.resolve(path, *i) for i in scan(self.root, path)]
        if path.startswith("core/src/"):
            out += self.calls(path)
        return out

    def calls(self, path):
        """The functions of other folders of core/src that path calls
        through the public headers, each once, at its first use."""
        if not hasattr(self, "defined"):
            self.public = public_functions(self.root)
            core = [p for p in sources(self.root) if p.startswith("core/src/")]
            self.defined = {n: f for n, f in definitions(self.root, core).items()
                            if n in self.public}
        text = strip_c(open(os.path.join(self.root, path), encoding="utf-8").read())
        seen, out = set(), []
        here = os.path.dirname(path)
        for n, line in enumerate(text.splitlines(), 1):
            for m in re.finditer(r"\b\w+\b", line):
                name = m.group(0)
                where = self.defined.get(name)
                if where and name not in seen and os.path.dirname(where) != here:
                    seen.add(name)
                    out.append(Include(path, n, f"{name}() ({self.public[name]}; defined in "
                                       f"{where})", target=where,
                                       folder=os.path.dirname(where)))
        return out

    def all(self):
        """Every include of every file of the trees."""
        return [inc for path in sources(self.root) for inc in self.includes(path)]
