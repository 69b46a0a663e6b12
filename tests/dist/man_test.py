#!/usr/bin/env python3
"""The man page against the program's help texts.

    python3 tests/dist/man_test.py /path/to/railwave /path/to/railwave.1

Every long option that `railwave --help` and `railwave SUB --help` print is
an option entry (.TP) of the man page, under OPTIONS or under the
subcommand's subsection, and every option entry there is in that help: both
directions, subcommand by subcommand (a subcommand the build lacks, such as
tui without ncursesw, is said to be missing and has no options). Option names are written with \\-, so
that they render as the minus a user types. When groff is installed the
page renders without a warning, and the rendered text still names every
option under its subcommand. Standard library only; the help is read here
with its own small parser, not the generator's.
"""
import re
import shutil
import subprocess
import sys
import unittest

RAILWAVE = MAN = None  # set from argv in main

LONG = re.compile(r"--[a-z][a-z0-9-]*")


def help_text(*args):
    """`railwave ARGS --help`; None for a subcommand this build lacks (exit
    status 1, nothing on standard output, the reason on standard error)."""
    p = subprocess.run([RAILWAVE, *args, "--help"], capture_output=True, text=True,
                       stdin=subprocess.DEVNULL, timeout=60)
    if args and p.returncode == 1 and not p.stdout and "built without" in p.stderr:
        return None
    assert p.returncode == 0, (args, p.returncode, p.stderr)
    return p.stdout


def help_options(text):
    """The long options a help text lists: the option lines are the lines
    two spaces in that start with "-", and an option's names and metavars
    are the words up to the first two spaces (the description after it)."""
    found = set()
    for line in text.split("\n"):
        if re.match(r"  -", line):
            found.update(LONG.findall(line[2:].split("  ")[0]))
    return found


def subcommands(top):
    """The names under "Subcommands:" in the top-level help."""
    names, under = [], False
    for line in top.split("\n"):
        if not line.strip():
            under = False
        elif not line.startswith(" "):
            under = line == "Subcommands:"
        elif under:
            names.append(line.split()[0])
    return names


def unroff(s):
    """A roff line as the words it prints (fonts and escapes removed)."""
    s = re.sub(r"\\f[BIRP]", "", s)
    s = s.replace("\\-", "-").replace("\\(dq", '"').replace("\\&", "").replace("\\(ga", "`")
    s = s.replace("\\e", "\\")
    return s


def man_sections(page):
    """The page's sections and subsections as {heading: [roff lines]}:
    "SH OPTIONS", "SS railwave profile", ..."""
    out, current = {}, None
    for line in page.split("\n"):
        m = re.match(r'\.(SH|SS)\s+"?([^"]*)"?\s*$', line)
        if m:
            current = "%s %s" % (m.group(1), m.group(2))
            out[current] = []
        elif current:
            out[current].append(line)
    return out


def tagged_options(lines):
    """The long options of the .TP entries' tag lines, and the raw tags."""
    found, tags = set(), []
    for i, line in enumerate(lines[:-1]):
        if line.strip() == ".TP":
            tags.append(lines[i + 1])
            found.update(LONG.findall(unroff(lines[i + 1])))
    return found, tags


class ManPage(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(MAN, encoding="utf-8") as f:
            cls.page = f.read()
        cls.sections = man_sections(cls.page)
        cls.top = help_text()
        cls.subs = subcommands(cls.top)
        cls.helps = {sub: help_text(sub) for sub in cls.subs}

    def test_every_subcommand_has_a_subsection(self):
        self.assertEqual(len(self.subs), 8, self.subs)
        subsections = [h[len("SS railwave "):] for h in self.sections
                       if h.startswith("SS railwave ")]
        self.assertEqual(subsections, self.subs)

    def test_top_level_options_both_ways(self):
        self.assertIn("SH OPTIONS", self.sections)
        in_man, _ = tagged_options(self.sections["SH OPTIONS"])
        in_help = help_options(self.top)
        self.assertEqual(in_help, {"--help", "--version"})
        self.assertEqual(in_man, in_help)

    def test_every_subcommand_option_both_ways(self):
        for sub in self.subs:
            with self.subTest(sub=sub):
                lines = self.sections["SS railwave " + sub]
                in_man, _ = tagged_options(lines)
                if self.helps[sub] is None:
                    self.assertIn("Not in this build: ", "\n".join(lines))
                    self.assertEqual(in_man, set())
                    continue
                in_help = help_options(self.helps[sub])
                self.assertEqual(sorted(in_help - in_man), [],
                                 "in railwave %s --help, not in the man page" % sub)
                self.assertEqual(sorted(in_man - in_help), [],
                                 "in the man page under %s, not in its --help" % sub)

    def test_the_options_a_test_must_not_lose(self):
        # two on one line, two values, no value, a group without metavars
        lost = {"profile": {"--from", "--to"}, "run": {"--snapshot"},
                "render": {"--force", "--joints", "--random-stiffness"}}
        for sub, options in lost.items():
            if self.helps[sub] is None:
                continue
            in_man, _ = tagged_options(self.sections["SS railwave " + sub])
            self.assertLessEqual(options, in_man, sub)

    def test_usage_and_description_under_each_subcommand(self):
        for sub in self.subs:
            if self.helps[sub] is None:
                continue
            text = self.helps[sub].split("\n")
            usage = text[0][len("Usage: "):]
            body = " ".join(unroff(line) for line in self.sections["SS railwave " + sub])
            body = re.sub(r"\s+", " ", body)
            self.assertIn(usage, body, sub)
            self.assertIn(re.sub(r"\s+", " ", text[1]).strip(), body, sub)

    def test_option_names_are_written_with_escaped_minus(self):
        for heading, lines in self.sections.items():
            for line in lines:
                if line.startswith('.\\"'):
                    continue
                self.assertNotRegex(line, r"(?<![\\\w])--?[a-z]",
                                    "%s: an unescaped - in %r" % (heading, line))

    def test_no_text_line_starts_a_request_by_accident(self):
        # a help line that starts with . or ' must have been escaped (\&)
        requests = {"TH", "SH", "SS", "TP", "PP", "B", "I", "BI", "BR", "RB", "RI", "EX", "EE",
                    "RS", "RE", "br"}
        for line in self.page.split("\n"):
            if line[:1] in (".", "'") and not line.startswith('.\\"'):
                self.assertIn(re.match(r"[.'](\S*)", line).group(1), requests, line)

    def test_groff_renders_it_without_warnings(self):
        groff = shutil.which("groff")
        if not groff:
            self.skipTest("groff is not installed")
        p = subprocess.run([groff, "-man", "-Tutf8", "-ww", "-z", MAN], capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertEqual(p.stderr, "")

    def test_the_rendered_page_names_every_option_under_its_subcommand(self):
        groff = shutil.which("groff")
        if not groff:
            self.skipTest("groff is not installed")
        p = subprocess.run([groff, "-man", "-Tascii", "-P-cbou", "-rLL=200n", MAN],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(p.returncode, 0, p.stderr)
        rendered, current = {}, None
        for line in p.stdout.split("\n"):
            m = re.fullmatch(r"   railwave (\S+)", line)
            if m:
                current = m.group(1)
                rendered[current] = ""
            elif re.match(r"[A-Z]", line):
                current = None
            elif current:
                rendered[current] += line + "\n"
        self.assertEqual(list(rendered), self.subs)
        for sub in self.subs:
            shown = set(LONG.findall(rendered[sub]))
            self.assertLessEqual(help_options(self.helps[sub] or ""), shown, sub)


if __name__ == "__main__":
    RAILWAVE, MAN = sys.argv.pop(1), sys.argv.pop(1)
    unittest.main(verbosity=2)
