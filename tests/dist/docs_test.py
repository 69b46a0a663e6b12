#!/usr/bin/env python3
"""Documentation that runs: every example of the documents and man pages.

    python3 tests/dist/docs_test.py RAILWAVE SOURCE_DIR [--python PY] \
        [--without FEATURE]... DOC.md... PAGE.1...

An example is a line in a fenced block (Markdown) or an .EX block (a man
page) that starts with `$ `: the command, as typed. A line ending in `\\`
goes on to the next; a here-document (`<<'EOF'`) goes on to its end. The
lines after it, up to the next `$ ` or the end of the block, are its output;
none shown, none checked. A block of `>>> ` lines is a Python session, run
with doctest. tests/TESTING.md states the convention for writers.

Each document's examples run in order in a scratch directory of their own,
in bash with pipefail, the built program first on PATH; what one exports
holds for the next. The scratch directory holds `assets` and `tests`, links
to the source tree's, so that an example names the tree's files as from its
top.
A command must exit 0 (a refusal is shown as `cmd || echo "exit status
$?"`) and print, standard output and error together, what the document
shows: exactly, line by line (trailing spaces aside), but for two
normalisations: a line `...` stands for any lines, none included, and
`...` within a line for any text; and the number before `fps` or
`frames/s`, which depends on the machine, may be any number. A command that
opens the explorer (`railwave tui`, or `railwave` alone) and shows no
output runs in tmux at 120x40: its screen must come up, and `q` must end it
with status 0. A command that ends in `# not run: REASON` is not run; the
reason is required. A block that needs what this build lacks (`--without
render`, `tui`, `gif`, `video`, `python`) is left out whole, and the count
is printed. Standard library only.
"""
import concurrent.futures
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
import unittest

RAILWAVE = SOURCE = PYTHON = None
DOCS = []
WITHOUT = set()

PROMPT = "$ "
NOT_RUN = re.compile(r"#\s*not run:\s*(.*)$")
HEREDOC = re.compile(r"<<-?\s*(['\"]?)([A-Za-z_]\w*)\1")
RATE = re.compile(r"\d+(?:\.\d+)? (fps|frames/s)")
# what a line looks like when it is a command someone forgot to mark
UNMARKED = re.compile(r"^(railwave|meson|ninja|bash|python3|cc|\./build|sudo|apt-get)( |$)")
TIMEOUT = 300


class Example:
    """One command: where it is, what it runs, what it should print."""

    def __init__(self, doc, line, command, output, block):
        self.doc, self.line, self.command, self.output, self.block = (doc, line, command,
                                                                      output, block)

    def where(self):
        return "%s:%d" % (os.path.relpath(self.doc, SOURCE), self.line)

    def not_run(self):
        m = NOT_RUN.search(self.command.split("\n")[-1])
        return m.group(1).strip() if m else None

    def needs(self):
        """The build features the command needs."""
        c = self.command
        needs = set()
        if re.search(r"\brailwave render\b|--png\b", c):
            needs.add("render")
        if re.search(r"\brailwave tui\b", c) or c.strip() == "railwave":
            needs.add("tui")
        if "--gif" in c:
            needs.add("gif")
        if "--mp4" in c:
            needs.add("video")
        if re.search(r"\bpython3\b", c):
            needs.add("python")
        return needs

    def opens_explorer(self):
        c = self.command.strip()
        return not self.output and (c == "railwave" or c.startswith("railwave tui"))


def unroff(s):
    s = re.sub(r"\\f[BIRP]", "", s)
    s = s.replace("\\-", "-").replace("\\(dq", '"').replace("\\&", "").replace("\\(ga", "`")
    s = s.replace("\\%", "")
    s = re.sub(r"\\\[u([0-9A-F]{4})\]", lambda m: chr(int(m.group(1), 16)), s)
    return s.replace("\\e", "\\")


def blocks_of(path):
    """(first line number, [lines]) of every fenced block of a Markdown
    document (indented ones, in a list, included: the fence's indentation
    taken off every line), or every .EX block of a man page."""
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    blocks, i = [], 0
    roff = path.endswith(".1")
    while i < len(lines):
        fence = re.match(r"( *)```", lines[i])
        if not (lines[i].strip() == ".EX" if roff else fence):
            i += 1
            continue
        indent = 0 if roff else len(fence.group(1))
        first, body = i + 2, []
        i += 1
        while i < len(lines) and not (lines[i].strip() == ".EE" if roff
                                      else lines[i].strip().startswith("```")):
            body.append(unroff(lines[i]) if roff else lines[i][indent:])
            i += 1
        i += 1
        blocks.append((first, body))
    return blocks


def examples_of(path):
    """The commands and the Python sessions of a document:
    ([Example], [(line, text) of doctest blocks], [unmarked command lines])."""
    examples, sessions, unmarked = [], [], []
    for n, (first, body) in enumerate(blocks_of(path)):
        if any(line.startswith(">>> ") for line in body):
            sessions.append((first, "\n".join(body)))
            continue
        if not any(line.startswith(PROMPT) for line in body):
            unmarked += [(first + k, line) for k, line in enumerate(body)
                         if UNMARKED.match(line)]
            continue
        i = 0
        while not body[i].startswith(PROMPT):
            if UNMARKED.match(body[i]):
                unmarked.append((first + i, body[i]))
            i += 1
        while i < len(body):
            line_no = first + i
            command = [body[i][len(PROMPT):]]
            i += 1
            while command[-1].endswith("\\") and i < len(body):
                command.append(body[i])
                i += 1
            doc = HEREDOC.search(command[0])
            if doc:
                while i < len(body) and body[i] != doc.group(2):
                    command.append(body[i])
                    i += 1
                command.append(body[i] if i < len(body) else "")
                i += 1
            output = []
            while i < len(body) and not body[i].startswith(PROMPT):
                output.append(body[i])
                i += 1
            examples.append(Example(path, line_no, "\n".join(command), output, n))
    return examples, sessions, unmarked


def pattern_of(lines):
    """A regex for shown output: `...` alone for any lines, within a line
    for any text; the machine's frame rates for any number."""
    parts = []
    for line in lines:
        line = RATE.sub(r"N \1", line.rstrip())
        if line == "...":
            parts.append(r"(?:[^\n]*\n)*?")
        else:
            parts.append(r"[^\n]*?".join(re.escape(p) for p in line.split("...")) + r"\n")
    return re.compile("".join(parts))


def normalised(text):
    text = "\n".join(RATE.sub(r"N \1", line.rstrip()) for line in text.split("\n"))
    return text if text.endswith("\n") or not text else text + "\n"


def environment(scratch):
    """What the commands run with: the program first on PATH, then python3
    (the interpreter meson found, with numpy), the renderer module and the
    Python module of the build, the library as pkg-config and the loader
    find an installed one."""
    bindir = os.path.join(scratch, ".bin")
    os.makedirs(bindir, exist_ok=True)
    if PYTHON:
        os.symlink(PYTHON, os.path.join(bindir, "python3"))
    app = os.path.dirname(RAILWAVE)
    build = os.path.dirname(app)
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([app, bindir, env.get("PATH", "/usr/bin:/bin")])
    env["PYTHONPATH"] = os.path.join(app, "python")
    env["PKG_CONFIG_PATH"] = os.path.join(build, "meson-uninstalled")
    env["LD_LIBRARY_PATH"] = os.path.join(build, "core")
    env["LC_ALL"] = "C.UTF-8"
    env.pop("MAKEFLAGS", None)
    return env


RUNNER = 'source "$0"; set -o pipefail; eval "$1"; rc=$?; export -p >"$0"; exit $rc'


def run_command(ex, scratch, env, state):
    p = subprocess.run(["bash", "-c", RUNNER, state, ex.command], cwd=scratch, env=env,
                       stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, timeout=TIMEOUT)
    return p.returncode, p.stdout


def run_in_tmux(ex, scratch, env, state):
    """The explorer on a 120x40 terminal: its screen, then q."""
    tmux = shutil.which("tmux")
    if not tmux:
        return None, "tmux is not installed"
    sock = "railwave-docs-%d-%d" % (os.getpid(), ex.line)
    status = os.path.join(scratch, ".tui-status")
    script = 'source %s; %s; echo $? >%s' % (shlex.quote(state), ex.command,
                                             shlex.quote(status))
    t = [tmux, "-L", sock, "-f", "/dev/null"]
    subprocess.run(t + ["new-session", "-d", "-s", "docs", "-x", "120", "-y", "40", "-c",
                        scratch, "bash --norc -c " + shlex.quote(script)],
                   env=env, check=True, timeout=30)
    screen = ""
    try:
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            screen = subprocess.run(t + ["capture-pane", "-p", "-t", "docs"],
                                    capture_output=True, text=True, timeout=30).stdout
            if re.search(r"railwave: .*sim time", screen):
                break
            time.sleep(0.2)
        else:
            return 1, "the explorer's screen did not come up:\n" + screen
        subprocess.run(t + ["send-keys", "-t", "docs", "q"], check=True, timeout=30)
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and not os.path.exists(status):
            time.sleep(0.1)
    finally:
        subprocess.run(t + ["kill-server"], capture_output=True, timeout=30)
    if not os.path.exists(status):
        return 1, "q did not end the explorer:\n" + screen
    with open(status) as f:
        return int(f.read().strip() or 1), ""


class Documents(unittest.TestCase):
    """Each document's examples, run as its reader would."""

    def run_document(self, path):
        examples, sessions, unmarked = examples_of(path)
        failures, counts = [], {"run": 0, "checked": 0, "tmux": 0, "python": 0}
        skipped, not_run = [], []
        for line, text in unmarked:
            failures.append("%s:%d: a command without the `$ ` prompt: %r"
                            % (os.path.relpath(path, SOURCE), line, text))
        scratch = tempfile.mkdtemp(prefix="railwave-docs-")
        try:
            for tree in ("assets", "tests"):
                os.symlink(os.path.join(SOURCE, tree), os.path.join(scratch, tree))
            env = environment(scratch)
            state = os.path.join(scratch, ".exports")
            open(state, "w").close()
            lacking = {}
            for ex in examples:
                lack = ex.needs() & WITHOUT
                if lack:
                    lacking.setdefault(ex.block, lack)
            for ex in examples:
                reason = ex.not_run()
                if reason is not None:
                    if not reason:
                        failures.append("%s: `# not run:` without its reason" % ex.where())
                    not_run.append((ex.where(), reason))
                    continue
                if ex.block in lacking:
                    skipped.append((ex.where(), "built without " + ", ".join(
                        sorted(lacking[ex.block]))))
                    continue
                if ex.opens_explorer():
                    rc, why = run_in_tmux(ex, scratch, env, state)
                    if rc is None:
                        skipped.append((ex.where(), why))
                        continue
                    counts["tmux"] += 1
                    if rc != 0:
                        failures.append("%s: %s\n  exit status %d %s" % (ex.where(), ex.command,
                                                                         rc, why))
                    continue
                counts["run"] += 1
                try:
                    rc, out = run_command(ex, scratch, env, state)
                except subprocess.TimeoutExpired:
                    failures.append("%s: %s\n  still running after %d s"
                                    % (ex.where(), ex.command, TIMEOUT))
                    continue
                if rc != 0:
                    failures.append("%s: %s\n  exit status %d:\n%s"
                                    % (ex.where(), ex.command, rc, out[-3000:]))
                    continue
                if ex.output:
                    counts["checked"] += 1
                    if not pattern_of(ex.output).fullmatch(normalised(out)):
                        failures.append("%s: %s\n  shown:\n%s\n  printed:\n%s"
                                        % (ex.where(), ex.command, "\n".join(ex.output),
                                           out[-3000:]))
            for line, text in sessions:
                if "python" in WITHOUT or not PYTHON:
                    skipped.append(("%s:%d" % (os.path.relpath(path, SOURCE), line),
                                    "built without the Python module"))
                    continue
                counts["python"] += text.count(">>> ")
                session = os.path.join(scratch, ".session-%d.txt" % line)
                with open(session, "w", encoding="utf-8") as f:
                    f.write(text + "\n")
                p = subprocess.run([PYTHON, "-m", "doctest", "-o", "ELLIPSIS", session],
                                   cwd=scratch, env=env, capture_output=True, text=True,
                                   timeout=TIMEOUT)
                if p.returncode != 0:
                    failures.append("%s:%d: the Python session:\n%s"
                                    % (os.path.relpath(path, SOURCE), line,
                                       (p.stdout + p.stderr)[-3000:]))
        finally:
            shutil.rmtree(scratch, ignore_errors=True)
        return counts, skipped, not_run, failures

    def test_every_example_runs_and_prints_what_its_document_shows(self):
        started = time.monotonic()
        total = {"run": 0, "checked": 0, "tmux": 0, "python": 0}
        failures, skipped, not_run = [], [], []
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
            for path, (counts, sk, nr, fl) in zip(DOCS, pool.map(self.run_document, DOCS)):
                print("%-32s %3d run, %3d checked, %d in tmux, %d Python lines, %d left out, "
                      "%d not run" % (os.path.relpath(path, SOURCE), counts["run"],
                                      counts["checked"], counts["tmux"], counts["python"],
                                      len(sk), len(nr)))
                for k in total:
                    total[k] += counts[k]
                failures += fl
                skipped += sk
                not_run += nr
        for where, why in not_run:
            print("  not run, %s: %s" % (where, why))
        for where, why in skipped:
            print("  left out, %s: %s" % (where, why))
        print("%d commands run (%d outputs checked), %d in tmux, %d Python lines; %.1f s"
              % (total["run"], total["checked"], total["tmux"], total["python"],
                 time.monotonic() - started))
        self.assertGreater(total["run"], 0)
        if failures:
            self.fail("%d of the examples:\n\n%s" % (len(failures), "\n\n".join(failures)))


class Links(unittest.TestCase):
    """A reader who follows a document's links finds what they name."""

    def test_every_relative_link_and_image_leads_to_a_file_of_the_tree(self):
        broken = []
        for path in DOCS:
            if not path.endswith(".md"):
                continue
            with open(path, encoding="utf-8") as f:
                text = re.sub(r"(?ms)^ *```.*?^ *```", "", f.read())
            for target in re.findall(r"\]\(([^)\s]+)\)", text):
                if re.match(r"[a-z]+:", target) or target.startswith("#"):
                    continue
                where = os.path.normpath(os.path.join(os.path.dirname(path),
                                                      target.split("#")[0]))
                if not os.path.exists(where):
                    broken.append("%s: %s" % (os.path.relpath(path, SOURCE), target))
        self.assertEqual(broken, [])


class Convention(unittest.TestCase):
    """The parser itself, on examples of the convention."""

    def parse(self, text, suffix=".md"):
        with tempfile.NamedTemporaryFile("w", suffix=suffix, delete=False) as f:
            f.write(text)
        try:
            return examples_of(f.name)
        finally:
            os.unlink(f.name)

    def test_commands_outputs_continuations_and_heredocs(self):
        examples, _, unmarked = self.parse(
            "text\n```\n$ railwave a \\\n    --b\nout 1\n...\n$ cat >f <<'EOF'\n[x]\n$ y\n"
            "EOF\n$ echo z  # not run: why\n```\n")
        self.assertEqual([e.command for e in examples],
                         ["railwave a \\\n    --b", "cat >f <<'EOF'\n[x]\n$ y\nEOF",
                          "echo z  # not run: why"])
        self.assertEqual(examples[0].output, ["out 1", "..."])
        self.assertEqual(examples[1].output, [])
        self.assertEqual(examples[2].not_run(), "why")
        self.assertEqual(unmarked, [])

    def test_a_fenced_block_in_a_list_item(self):
        examples, _, _ = self.parse("- item\n\n  ```\n  $ railwave presets\n  Rails\n  ```\n")
        self.assertEqual([(e.command, e.output) for e in examples],
                         [("railwave presets", ["Rails"])])

    def test_a_command_without_its_prompt_is_found(self):
        _, _, unmarked = self.parse("```\nrailwave profile\n```\n")
        self.assertEqual(unmarked, [(2, "railwave profile")])

    def test_man_page_examples_are_read_from_ex_blocks(self):
        examples, _, _ = self.parse(".PP\n.EX\n$ railwave sweep \\-\\-png f.png\n\\&.x\n.EE\n",
                                    ".1")
        self.assertEqual(examples[0].command, "railwave sweep --png f.png")
        self.assertEqual(examples[0].output, [".x"])

    def test_the_normalisations_and_nothing_more(self):
        p = pattern_of(["a", "...", "render: 3/3 frames (100 %), 23.0 fps", "x ... y"])
        self.assertTrue(p.fullmatch(normalised("a\nb\nc\nrender: 3/3 frames (100 %), 4.5 fps\n"
                                               "x any y")))
        self.assertTrue(p.fullmatch(normalised("a\nrender: 3/3 frames (100 %), 4 fps\nx  y\n")))
        self.assertFalse(p.fullmatch(normalised("a\nrender: 3/3 frames (99 %), 4 fps\nx y\n")))
        self.assertFalse(p.fullmatch(normalised("a\nrender: 3/3 frames (100 %), 4 fps\nx y\nz")))
        self.assertFalse(pattern_of(["1,2"]).fullmatch(normalised("1,3")))

    def test_what_a_command_needs(self):
        ex = lambda c: Example("d", 1, c, [], 0)
        self.assertEqual(ex("railwave render --gif a.gif --mp4 b.mp4").needs(),
                         {"render", "gif", "video"})
        self.assertEqual(ex("railwave sweep --png f.png").needs(), {"render"})
        self.assertEqual(ex("railwave tui --track soft").needs(), {"tui"})
        self.assertEqual(ex("python3 assets/examples/fig4.py").needs(), {"python"})
        self.assertEqual(ex("railwave profile").needs(), set())
        self.assertTrue(ex("railwave tui --track soft").opens_explorer())
        self.assertFalse(Example("d", 1, "railwave tui --scenario x || echo", ["e"], 0)
                         .opens_explorer())


if __name__ == "__main__":
    args = sys.argv[1:]
    RAILWAVE, SOURCE = os.path.abspath(args.pop(0)), os.path.abspath(args.pop(0))
    while args and args[0].startswith("--"):
        opt = args.pop(0)
        if opt == "--python":
            PYTHON = args.pop(0)
        elif opt == "--without":
            WITHOUT.add(args.pop(0))
        else:
            sys.exit("docs_test.py: unknown option %s" % opt)
    DOCS = [os.path.abspath(a) for a in args]
    sys.argv[1:] = []
    unittest.main(verbosity=2)
