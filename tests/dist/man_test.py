#!/usr/bin/env python3
"""The man pages against the program's help texts.

    python3 tests/dist/man_test.py /path/to/railwave PAGE.1...

The pages are railwave.1, the overview, and railwave-SUB.1 for every
subcommand the top-level help lists, one each and no other. Every long
option that `railwave --help` prints is an option entry (.TP) under OPTIONS
of railwave.1, every one that `railwave SUB --help` prints is one under
OPTIONS of railwave-SUB.1, and every option entry there is in that help:
both directions, page by page (a subcommand the build lacks, such as tui
without ncursesw, is said to be missing and has no options). Each page's
NAME is the summary the top-level help gives, its SYNOPSIS the help's usage
line and its DESCRIPTION starts as the help does; railwave.1 names every
subcommand's page, and every page a reference names exists. Option names are
written with \\-, so that they render as the minus a user types. When groff
is installed each page renders without a warning, and the rendered text
still names every option under OPTIONS. Standard library only; the help is
read here with its own small parser, not the generator's.
"""
import os
import re
import shutil
import subprocess
import sys
import unittest

RAILWAVE = None  # set from argv in main
PAGES = []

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
    """(name, summary) under "Subcommands:" in the top-level help."""
    subs, under = [], False
    for line in top.split("\n"):
        if not line.strip():
            under = False
        elif not line.startswith(" "):
            under = line == "Subcommands:"
        elif under:
            name, summary = line.split(None, 1)
            subs.append((name, summary.strip()))
    return subs


def unroff(s):
    """A roff line as the words it prints (fonts and escapes removed)."""
    s = re.sub(r"\\f[BIRP]", "", s)
    s = s.replace("\\-", "-").replace("\\(dq", '"').replace("\\&", "").replace("\\(ga", "`")
    s = s.replace("\\%", "").replace("\\(bu", "*")
    s = re.sub(r"\\\[u([0-9A-F]{4})\]", lambda m: chr(int(m.group(1), 16)), s)
    return s.replace("\\e", "\\")


def man_sections(page):
    """The page's sections and subsections as {heading: [roff lines]}:
    "SH OPTIONS", "SS The coupled vehicle", ..."""
    out, current = {}, None
    for line in page.split("\n"):
        m = re.match(r'\.(SH|SS)\s+"?([^"]*)"?\s*$', line)
        if m:
            current = "%s %s" % (m.group(1), unroff(m.group(2)))
            out[current] = []
        elif current:
            out[current].append(line)
    return out


def tagged_options(lines):
    """The long options of the .TP entries' tag lines."""
    found = set()
    for i, line in enumerate(lines[:-1]):
        if line.strip() == ".TP":
            found.update(LONG.findall(unroff(lines[i + 1])))
    return found


def text_of(lines):
    """The words of roff lines, requests left out, on one line."""
    words = " ".join(unroff(x) for x in lines if not x.startswith((".", "'")) or
                     x.startswith((".B ", ".I ", ".BR ", ".BI ")))
    words = re.sub(r'^\.[A-Z]+ ', "", words)
    return re.sub(r"\s+", " ", words.replace('"', ""))


def page_name(path):
    return os.path.basename(path)[:-len(".1")]


class ManPages(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.pages = {}
        for path in PAGES:
            with open(path, encoding="utf-8") as f:
                cls.pages[page_name(path)] = f.read()
        cls.sections = {name: man_sections(p) for name, p in cls.pages.items()}
        cls.top = help_text()
        cls.subs = subcommands(cls.top)
        cls.helps = {sub: help_text(sub) for sub, _ in cls.subs}

    def sub_pages(self):
        return [("railwave-" + sub, sub) for sub, _ in self.subs]

    def test_a_page_for_every_subcommand_and_the_overview(self):
        self.assertEqual(len(self.subs), 8, self.subs)
        self.assertEqual(sorted(self.pages),
                         sorted(["railwave"] + [p for p, _ in self.sub_pages()]))

    def test_every_page_has_the_sections_of_a_man_page(self):
        for name, sections in self.sections.items():
            with self.subTest(page=name):
                heads = [h for h in sections if h.startswith("SH ")]
                self.assertEqual(heads[:4], ["SH NAME", "SH SYNOPSIS", "SH DESCRIPTION",
                                             "SH SUBCOMMANDS" if name == "railwave"
                                             else "SH OPTIONS"])
                for h in ("SH EXAMPLES", "SH SEE ALSO"):
                    self.assertIn(h, heads)
                self.assertRegex(self.pages[name], r'(?m)^\.TH "%s" 1 ' %
                                 re.escape(name.upper().replace("-", "\\-")))

    def test_name_is_the_summary_of_the_top_level_help(self):
        for (name, sub), (_, summary) in zip(self.sub_pages(), self.subs):
            with self.subTest(page=name):
                self.assertEqual(text_of(self.sections[name]["SH NAME"]),
                                 "%s - %s" % (name, summary))

    def test_overview_options_both_ways(self):
        in_man = tagged_options(self.sections["railwave"]["SH OPTIONS"])
        in_help = help_options(self.top)
        self.assertEqual(in_help, {"--help", "--version"})
        self.assertEqual(in_man, in_help)

    def test_overview_names_every_subcommand_page_with_its_summary(self):
        listed = text_of(self.sections["railwave"]["SH SUBCOMMANDS"])
        for sub, summary in self.subs:
            self.assertIn("railwave-%s (1) %s" % (sub, summary), listed)

    def test_every_subcommand_option_both_ways(self):
        for name, sub in self.sub_pages():
            with self.subTest(page=name):
                lines = self.sections[name]["SH OPTIONS"]
                in_man = tagged_options(lines)
                if self.helps[sub] is None:
                    self.assertIn("Not in this build: ", "\n".join(lines))
                    self.assertEqual(in_man, set())
                    continue
                in_help = help_options(self.helps[sub])
                self.assertEqual(sorted(in_help - in_man), [],
                                 "in railwave %s --help, not in %s" % (sub, name))
                self.assertEqual(sorted(in_man - in_help), [],
                                 "in %s under OPTIONS, not in its --help" % name)

    def test_no_option_entry_outside_options(self):
        # the hand-written sections tag keys, columns and files, not options
        # that a --help no longer has
        for name, sections in self.sections.items():
            for heading, lines in sections.items():
                if heading == "SH OPTIONS":
                    continue
                found = tagged_options(lines)
                with self.subTest(page=name, section=heading):
                    sub = name[len("railwave-"):]
                    allowed = help_options(self.helps.get(sub) or "") if name != "railwave" \
                        else set()
                    self.assertLessEqual(found, allowed)

    def test_the_options_a_test_must_not_lose(self):
        # two on one line, two values, no value, a group without metavars
        lost = {"profile": {"--from", "--to"}, "run": {"--snapshot"},
                "render": {"--force", "--joints", "--random-stiffness"}}
        for sub, options in lost.items():
            if self.helps[sub] is None:
                continue
            in_man = tagged_options(self.sections["railwave-" + sub]["SH OPTIONS"])
            self.assertLessEqual(options, in_man, sub)

    def test_synopsis_and_description_as_the_help_says(self):
        for name, sub in self.sub_pages():
            if self.helps[sub] is None:
                continue
            with self.subTest(page=name):
                text = self.helps[sub].split("\n")
                usage = text[0][len("Usage: "):]
                self.assertIn(usage, text_of(self.sections[name]["SH SYNOPSIS"]))
                description = text_of(self.sections[name]["SH DESCRIPTION"])
                self.assertTrue(description.startswith(re.sub(r"\s+", " ", text[1]).strip()),
                                description[:200])
        # the overview: the top-level help's paragraphs, the subcommands' list aside
        top = self.top.split("\n")
        description = text_of(self.sections["railwave"]["SH DESCRIPTION"])
        listed = top.index("Subcommands:")
        for para in (top[1:listed], top[top.index("", listed) + 1:]):
            text = " ".join(line for line in para if line and not line.startswith("  "))
            self.assertIn(re.sub(r"\s+", " ", text).strip(), description)
        synopsis = text_of(self.sections["railwave"]["SH SYNOPSIS"])
        for sub, _ in self.subs:
            if self.helps[sub] is not None:
                self.assertIn(self.helps[sub].split("\n")[0][len("Usage: "):], synopsis)

    def test_every_page_referenced_exists(self):
        for name, page in self.pages.items():
            for ref in re.findall(r"\\fB\\%(railwave[\\a-z-]*)\\fR\((\d)\)", page):
                with self.subTest(page=name, ref=ref):
                    self.assertEqual(ref[1], "1")
                    self.assertIn(unroff(ref[0]), self.pages)
            # SEE ALSO names pages, not the page itself
            see = text_of(self.sections[name]["SH SEE ALSO"])
            self.assertNotIn(name + "(1)", see)

    def test_no_placeholder_is_left(self):
        for name, page in self.pages.items():
            self.assertNotRegex(page, r"@[A-Z_]+@", name)

    def test_option_names_are_written_with_escaped_minus(self):
        for name, sections in self.sections.items():
            for heading, lines in sections.items():
                for line in lines:
                    if line.startswith('.\\"'):
                        continue
                    self.assertNotRegex(line, r"(?<![\\\w])--?[a-z]",
                                        "%s, %s: an unescaped - in %r" % (name, heading, line))

    def test_no_text_line_starts_a_request_by_accident(self):
        # a line of the help or of the sources that starts with . or ' must
        # have been escaped (\&)
        requests = {"TH", "SH", "SS", "TP", "PP", "IP", "B", "I", "BI", "BR", "RB", "RI", "EX",
                    "EE", "RS", "RE", "br", "nh", "ad"}
        for name, page in self.pages.items():
            for line in page.split("\n"):
                if line[:1] in (".", "'") and not line.startswith('.\\"'):
                    self.assertIn(re.match(r"[.'](\S*)", line).group(1), requests,
                                  "%s: %r" % (name, line))

    def test_groff_renders_each_page_without_warnings(self):
        groff = shutil.which("groff")
        if not groff:
            self.skipTest("groff is not installed")
        for path in PAGES:
            with self.subTest(page=page_name(path)):
                p = subprocess.run([groff, "-man", "-Tutf8", "-ww", "-z", path],
                                   capture_output=True, text=True, timeout=60)
                self.assertEqual(p.returncode, 0, p.stderr)
                self.assertEqual(p.stderr, "")

    def test_the_rendered_pages_name_every_option_under_options(self):
        groff = shutil.which("groff")
        if not groff:
            self.skipTest("groff is not installed")
        for path in PAGES:
            name = page_name(path)
            sub = name[len("railwave-"):] if name != "railwave" else None
            help_of = self.top if sub is None else self.helps[sub]
            with self.subTest(page=name):
                p = subprocess.run([groff, "-man", "-Tascii", "-P-cbou", "-rLL=200n", path],
                                   capture_output=True, text=True, timeout=60)
                self.assertEqual(p.returncode, 0, p.stderr)
                m = re.search(r"(?ms)^OPTIONS\n(.*?)^[A-Z]", p.stdout)
                self.assertTrue(m, "no OPTIONS in the rendered page")
                shown = set(LONG.findall(m.group(1)))
                self.assertLessEqual(help_options(help_of or ""), shown)


if __name__ == "__main__":
    RAILWAVE = sys.argv.pop(1)
    while len(sys.argv) > 1 and sys.argv[1].endswith(".1"):
        PAGES.append(sys.argv.pop(1))
    unittest.main(verbosity=2)
