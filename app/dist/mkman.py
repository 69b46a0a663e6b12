#!/usr/bin/env python3
"""Writes the man pages railwave.1 and railwave-SUB.1 from the program's own
help texts and the hand-written sources in man/.

    python3 mkman.py --program build/app/railwave --module-dir /usr/local/lib/railwave \
        --output-dir build/app/dist man/railwave.md man/railwave-profile.md ...

Runs `railwave --help` and `railwave SUB --help` for every subcommand the
top-level help lists, and writes one page per source, NAME.md to NAME.1:
railwave.1, the overview, and railwave-SUB.1 for each subcommand, as git
has git-commit(1). Every subcommand must have its page and every page its
subcommand, or the build stops. Anything the help parser does not recognise
stops the build too, with the offending line, rather than a page that
silently lost an option. Standard library only: meson runs it with its own
Python.

A source is a small Markdown, the hand-written part of its page:

    # railwave-sweep(1)          the title; railwave(1) gives its summary
                                 after a colon, the others take theirs from
                                 the top-level help's list of subcommands
    ## SECTION                   .SH SECTION
    ### Subsection               .SS
    text lines                   a paragraph; `code` is bold, *words*
                                 italic, railwave-run(1) a reference
    - item                       a bullet (continuation lines indented)
    term                         a tagged paragraph (.TP): the term, then
    : text                       its text (continuation lines indented)
    ```                          an example, as it is typed (.EX ... .EE)
    <!-- comment -->             a roff comment
    @SYNOPSIS@, @DESCRIPTION@, @OPTIONS@, @SUBCOMMANDS@
                                 on a line alone: filled from the help texts
    @MODULE_DIR@                 the renderer module's installed directory

@SYNOPSIS@ is the page's usage line (railwave(1): every usage line);
@DESCRIPTION@ the help's paragraphs before its first option; @OPTIONS@ the
rest of the help in its order: every option, the headers that group them
and the paragraphs between (railwave(1): its two options); @SUBCOMMANDS@,
railwave(1) only, each subcommand with its summary and its page.
"""
import argparse
import datetime
import os
import re
import subprocess
import sys

# A word of running text rather than a metavar: metavars are written in
# capitals (FILE, KM/H) or as alternatives and lists (exact|fe, A,C,D).
PROSE_WORD = re.compile(r"[a-z]+[,;.]?")
OPTION_IN_TEXT = re.compile(r"(?<![\w-])(--?[A-Za-z][\w-]*)")
# A minus sign: alone between spaces (x - x_lead) or before a number.
MINUS = re.compile(r"(?<![\w-])-(?=[ \d.])")
# A reference to a page of the set: railwave(1), railwave-run(1).
PAGE_REF = re.compile(r"\b(railwave(?:-[a-z]+)?)\((\d)\)")
ITALIC = re.compile(r"(?<![\w*\\])\*(\S(?:[^*]*?\S)?)\*(?![\w*])")


class HelpError(Exception):
    pass


def run_help(program, *args):
    """The help text of `program args --help`, which must exit 0."""
    text, missing = sub_help(program, *args)
    if missing is not None:
        raise HelpError("%s %s --help: %s" % (program, " ".join(args), missing))
    return text


def sub_help(program, *args):
    """(help text, None), or (None, why) when this build lacks the
    subcommand.

    A build without a feature (-Dtui=disabled) still lists the subcommand,
    and `railwave SUB --help` then fails as every use of it does: exit
    status 1 (a runtime failure), nothing on standard output and one line
    on standard error saying what the build lacks; the man page says the
    same. Any other failure stops the build."""
    p = subprocess.run([program, *args, "--help"], stdin=subprocess.DEVNULL,
                       capture_output=True, text=True, timeout=60)
    message = p.stderr.strip()
    if p.returncode == 0:
        return p.stdout, None
    if args and p.returncode == 1 and not p.stdout and message and "\n" not in message:
        prefix = "%s: %s: " % (os.path.basename(program), args[0])
        return None, message[len(prefix):] if message.startswith(prefix) else message
    raise HelpError("%s %s --help: exit status %d: %s" % (
        program, " ".join(args), p.returncode, message))


def indent_of(line):
    return len(line) - len(line.lstrip(" "))


def text_column(lines):
    """The column where option descriptions start: that of the continuation
    lines (the most common indentation deeper than the option lines')."""
    counts = {}
    for line in lines:
        n = indent_of(line)
        if line.strip() and n > 2:
            counts[n] = counts.get(n, 0) + 1
    return max(counts, key=counts.get) if counts else None


def split_option_line(line, column):
    """An option line into (spec words, description).

    The spec is the option names and their metavars, words one space apart;
    it ends at two spaces or at a word of running text (`--season
    summer|winter foundation modulus...` has one space only). A spec that
    fits before the description column must leave the description exactly
    at that column, which catches a metavar mistaken for text or the
    reverse."""
    words = line[2:].split(" ")
    spec = []
    for w in words:
        if w == "":
            break
        if w.startswith("-"):
            spec.append(w)
            continue
        if not spec or PROSE_WORD.fullmatch(w):
            break
        spec.append(w)
    spec_text = " ".join(spec)
    rest = line[2 + len(spec_text):]
    desc = rest.strip()
    end = 2 + len(spec_text)
    if desc and column is not None and end < column:
        start = end + indent_of(rest)
        if start != column:
            raise HelpError("cannot tell the option from its text in: %r" % line)
    if not spec[0].startswith("-"):
        raise HelpError("not an option line: %r" % line)
    return spec, desc


def parse_help(text):
    """Blocks of one help text, in order:
    ("usage", line), ("para", [lines]), ("header", text),
    ("option", [spec words], [text lines]), ("entry", name, [text lines])."""
    lines = text.rstrip("\n").split("\n")
    if not lines or not lines[0].startswith("Usage: "):
        raise HelpError("help does not start with 'Usage: ': %r" % lines[:1])
    blocks = [("usage", lines[0][len("Usage: "):].strip())]
    column = text_column(lines[1:])
    para = None
    item = None  # the option or entry that continuation lines extend
    for n, line in enumerate(lines[1:], start=1):
        ind = indent_of(line)
        if not line.strip():
            para = item = None
        elif ind == 0:
            item = None
            nxt = lines[n + 1] if n + 1 < len(lines) else ""
            if line.endswith(":") and indent_of(nxt) > 0 and nxt.strip():
                blocks.append(("header", line))
                para = None
            else:
                if para is None:
                    para = []
                    blocks.append(("para", para))
                para.append(line)
        elif ind == 2:
            para = None
            if line[2] == "-":
                spec, desc = split_option_line(line, column)
                item = ("option", spec, [desc] if desc else [])
            else:
                name, _, desc = line[2:].partition(" ")
                item = ("entry", name, [desc.strip()] if desc.strip() else [])
            blocks.append(item)
        elif item is not None:
            item[2].append(line.strip())
        else:
            raise HelpError("an indented line that belongs to nothing: %r" % line)
    return blocks


# roff output ---------------------------------------------------------------

def esc(s):
    """Text for roff: backslashes escaped, option names with \\- (a minus,
    which man(7) readers search for and copy), backquotes kept."""
    s = s.replace("\\", "\\e").replace("`", "\\(ga")
    s = OPTION_IN_TEXT.sub(lambda m: m.group(1).replace("-", "\\-"), s)
    return MINUS.sub(lambda m: "\\-", s)


def text_line(s):
    """One input line of running text; a leading . or ' would be a request."""
    s = esc(s)
    return "\\&" + s if s[:1] in (".", "'") else s


def quoted_arg(s):
    """A macro argument: quoted, with its own double quotes escaped."""
    return '"' + s.replace('"', "\\(dq") + '"'


def spec_macro(spec):
    """The .TP tag of an option: names in bold, metavars in italics, as one
    alternating-font macro (.B or .BI)."""
    runs = []  # [font, text] with the spaces between words inside the runs
    for i, w in enumerate(spec):
        font = "B" if w.startswith("-") else "I"
        word = (" " if i else "") + w
        if runs and runs[-1][0] == font:
            runs[-1][1] += word
        elif font == "I" and runs:
            # the space belongs to the bold run before, so the italic run is
            # the metavar alone
            runs[-1][1] += " "
            runs.append([font, w])
        else:
            runs.append([font, word])
    args = " ".join(quoted_arg(esc(t)) for _, t in runs)
    return (".B " if len(runs) == 1 else ".BI ") + args


def usage_line(usage):
    """A usage line: program, subcommand and options in bold, placeholders
    in italics, brackets in roman."""
    out = []
    for w in usage.split():
        m = re.fullmatch(r"(\[?)([^\[\]]+)(\]?)", w)
        if not m:
            out.append(esc(w))
            continue
        pre, core, post = m.groups()
        font = "I" if core.isupper() else "B"
        out.append("%s\\f%s%s\\fR%s" % (pre, font, esc(core), post))
    return " ".join(out)


def render_blocks(blocks, skip_usage=True):
    """The roff of a help's paragraphs, headers, options and entries."""
    out = []
    for b in blocks:
        kind = b[0]
        if kind == "usage":
            if not skip_usage:
                out += [".PP", usage_line(b[1])]
        elif kind == "para":
            out.append(".PP")
            out += [text_line(line) for line in b[1]]
        elif kind == "header":
            out += [".PP", ".I " + quoted_arg(esc(b[1]))]
        elif kind == "option":
            out += [".TP", spec_macro(b[1])]
            out += [text_line(line) for line in b[2]]
        elif kind == "entry":
            out += [".TP", ".B " + quoted_arg(esc(b[1]))]
            out += [text_line(line) for line in b[2]]
    return out


def subcommands_of(top):
    """The subcommand entries of the top-level help, under its header, as
    (name, summary)."""
    subs, under = [], False
    for b in top:
        if b[0] == "header":
            under = b[1] == "Subcommands:"
        elif b[0] == "entry" and under:
            subs.append((b[1], " ".join(b[2])))
        elif b[0] != "entry":
            under = False
    if not subs:
        raise HelpError("the top-level help lists no subcommands")
    return subs


def man_date():
    """SOURCE_DATE_EPOCH when set (reproducible builds), else today."""
    epoch = os.environ.get("SOURCE_DATE_EPOCH")
    if epoch:
        d = datetime.datetime.fromtimestamp(int(epoch), datetime.timezone.utc)
    else:
        d = datetime.datetime.now(datetime.timezone.utc)
    return d.strftime("%Y-%m-%d")


# the hand-written part -------------------------------------------------------

def non_ascii(s):
    """Characters beyond ASCII as groff's \\[uXXXX], whatever the input
    encoding groff assumes."""
    return "".join(c if ord(c) < 128 else "\\[u%04X]" % ord(c) for c in s)


def code_text(s):
    """Text as typed: every minus a \\- (copied as the key a user types)."""
    return non_ascii(s.replace("\\", "\\e").replace("-", "\\-"))


def inline_lines(lines):
    """Lines of running text: `code` in bold (a span may go on to the next
    line), *words* in italics, page references as man(7) writes them, the
    rest as esc() escapes it."""
    out, code = [], False
    for s in lines:
        line = ""
        for i, p in enumerate(s.split("`")):
            if i:
                code = not code
                line += "\\fB" if code else "\\fR"
            if code:
                line += code_text(p)
            else:
                t = ITALIC.sub(lambda m: "\\fI" + m.group(1) + "\\fR", esc(p))
                t = PAGE_REF.sub(lambda m: "\\fB%s\\fR(%s)" % (code_text(m.group(1)),
                                                              m.group(2)), t)
                line += non_ascii(t)
        out.append("\\&" + line if line[:1] in (".", "'") else line)
    if code:
        raise HelpError("an unclosed ` in: %r" % " ".join(lines))
    return out


def inline(s):
    """One line of running text, as inline_lines."""
    return inline_lines([s])[0]


def source_blocks(text):
    """The blocks of a source: ("title", text), ("sh", heading), ("ss",
    heading), ("para", [lines]), ("item", [lines]), ("tag", term, [lines]),
    ("code", [lines]), ("comment", text), ("fill", name)."""
    lines = text.split("\n")
    blocks, i = [], 0
    while i < len(lines):
        line = lines[i].rstrip()
        nxt = lines[i + 1].rstrip() if i + 1 < len(lines) else ""
        i += 1
        if not line:
            continue
        if line.startswith("```"):
            code = []
            while i < len(lines) and not lines[i].startswith("```"):
                code.append(lines[i].rstrip().expandtabs())
                i += 1
            if i == len(lines):
                raise HelpError("an example not closed with ```")
            i += 1
            blocks.append(("code", code))
        elif line.startswith("<!--"):
            while not line.endswith("-->"):
                if i == len(lines):
                    raise HelpError("a comment not closed with -->")
                line += " " + lines[i].strip()
                i += 1
            blocks.append(("comment", line[4:-3].strip()))
        elif re.fullmatch(r"@[A-Z_]+@", line):
            blocks.append(("fill", line))
        elif line.startswith("### "):
            blocks.append(("ss", line[4:]))
        elif line.startswith("## "):
            blocks.append(("sh", line[3:]))
        elif line.startswith("# "):
            blocks.append(("title", line[2:]))
        elif line.startswith("- "):
            item = [line[2:]]
            while i < len(lines) and lines[i].startswith("  ") and lines[i].strip():
                item.append(lines[i].strip())
                i += 1
            blocks.append(("item", item))
        elif nxt.startswith(": "):
            body = [nxt[2:]]
            i += 1
            while i < len(lines) and lines[i].startswith("  ") and lines[i].strip():
                body.append(lines[i].strip())
                i += 1
            blocks.append(("tag", line, body))
        elif line.startswith(" "):
            raise HelpError("an indented line outside an item or a tag: %r" % line)
        else:
            para = [line]
            while (i < len(lines) and lines[i].strip()
                   and not lines[i].startswith(("```", "#", "- ", " ", "<!--"))
                   and not re.fullmatch(r"@[A-Z_]+@", lines[i].rstrip())
                   and not (i + 1 < len(lines) and lines[i + 1].startswith(": "))):
                para.append(lines[i].rstrip())
                i += 1
            blocks.append(("para", para))
    return blocks


def roff_of(blocks, fills):
    """The roff of a source's blocks after its title, the fills in place."""
    out, after_item = [], False
    for b in blocks:
        kind = b[0]
        if kind == "sh":
            out.append(".SH " + b[1].upper())
        elif kind == "ss":
            out.append(".SS " + quoted_arg(inline(b[1])))
        elif kind == "para":
            out.append(".PP")
            out += inline_lines(b[1])
        elif kind == "item":
            out.append(".IP \\(bu 2")
            out += inline_lines(b[1])
        elif kind == "tag":
            out += [".TP", inline(b[1])]
            out += inline_lines(b[2])
        elif kind == "code":
            out += [".PP", ".RS 4", ".EX"]
            out += ["\\&" + code_text(x) if x[:1] in (".", "'") else code_text(x) for x in b[1]]
            out += [".EE", ".RE"]
        elif kind == "comment":
            out.append('.\\" ' + b[1])
        elif kind == "fill":
            if b[1] not in fills:
                raise HelpError("unknown placeholder %s" % b[1])
            out += fills[b[1]]
        elif kind == "title":
            raise HelpError("a second title: %r" % b[1])
    return out


def page(source, fills, summary_of, version, date):
    """One man page from its source's text."""
    blocks = source_blocks(source)
    if not blocks or blocks[0][0] != "title":
        raise HelpError("a source must start with its title, # NAME(1)")
    m = re.fullmatch(r"([a-z-]+)\((\d)\)(?::\s*(.+))?", blocks[0][1])
    if not m:
        raise HelpError("a title is NAME(SECTION) or NAME(SECTION): summary, not %r"
                        % blocks[0][1])
    name, section, summary = m.group(1), m.group(2), m.group(3) or summary_of(m.group(1))
    out = ['.\\" %s(%s), written by app/dist/mkman.py from man/%s.md and the program\'s'
           % (name, section, name), '.\\" help texts: edit those, not this.',
           '.TH %s %s %s %s "User Commands"' % (quoted_arg(code_text(name.upper())), section,
                                               date, quoted_arg(esc(version))),
           # neither hyphenated nor justified: option names, file names and
           # references are words a reader types, as git's pages have them
           ".nh", ".ad l",
           ".SH NAME", "%s \\- %s" % (code_text(name), inline(summary))]
    out += roff_of(blocks[1:], fills)
    return name, "\n".join(out) + "\n"


# the pages -------------------------------------------------------------------

def synopsis_of(usages):
    lines = []
    for usage in usages:
        lines += [usage_line(usage), ".br"]
    return lines[:-1]


def generate(program, sources, module_dir):
    """{page name: roff} for every source, checked against the program's
    subcommands."""
    top = parse_help(run_help(program))
    subs = subcommands_of(top)
    summaries = {"railwave-" + s: text for s, text in subs}
    helps, missing = {}, {}
    for s, _ in subs:
        text, missing[s] = sub_help(program, s)
        if text is not None:
            helps[s] = parse_help(text)
    version = subprocess.run([program, "--version"], stdin=subprocess.DEVNULL,
                             capture_output=True, text=True, check=True,
                             timeout=60).stdout.strip()
    date = man_date()

    def summary_of(name):
        if name not in summaries:
            raise HelpError("%s: not a subcommand of %s --help" % (name, program))
        return summaries[name]

    def fills_of(name):
        if name == "railwave":
            listed = []
            for s, text in subs:
                listed += [".TP", ".BR %s (1)" % code_text("railwave-" + s), inline(text)]
            return {"@SYNOPSIS@": synopsis_of([top[0][1]] + [helps[s][0][1] for s, _ in subs
                                                            if s in helps]),
                    "@DESCRIPTION@": render_blocks([b for b in top if b[0] == "para"]),
                    "@SUBCOMMANDS@": listed,
                    "@OPTIONS@": render_blocks([b for b in top if b[0] == "option"])}
        s = name[len("railwave-"):]
        if s not in helps:
            lack = [".PP", text_line("Not in this build: " + missing[s] + ".")]
            return {"@SYNOPSIS@": [usage_line("railwave %s [OPTIONS]" % s)],
                    "@DESCRIPTION@": lack, "@OPTIONS@": lack}
        blocks = helps[s]
        first = next((n for n, b in enumerate(blocks) if b[0] in ("option", "header")),
                     len(blocks))
        return {"@SYNOPSIS@": synopsis_of([blocks[0][1]]),
                "@DESCRIPTION@": render_blocks(blocks[1:first]),
                "@OPTIONS@": render_blocks(blocks[first:])}

    pages = {}
    for path, text in sources:
        text = text.replace("@MODULE_DIR@", module_dir)
        title = re.match(r"# ([a-z-]+)\(", text)
        fills = fills_of(title.group(1)) if title else {}
        name, roff = page(text, fills, summary_of, version, date)
        left = [x for x in roff.split("\n") if re.search(r"@[A-Z_]+@", x)
                and not x.startswith('.\\"')]
        if left:
            raise HelpError("%s: a placeholder not on a line of its own: %r" % (path, left[0]))
        if os.path.basename(path) != name + ".md":
            raise HelpError("%s: its title names %s" % (path, name))
        for placeholder in fills:
            if not re.search(r"^%s$" % re.escape(placeholder), text, re.M):
                raise HelpError("%s: %s missing" % (path, placeholder))
        pages[name] = roff
    wanted = {"railwave"} | {"railwave-" + s for s, _ in subs}
    if set(pages) != wanted:
        raise HelpError("pages %s, subcommands %s: each subcommand needs its page"
                        % (sorted(pages), sorted(wanted)))
    return pages


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--program", required=True)
    ap.add_argument("--module-dir", required=True)
    ap.add_argument("--output-dir", required=True)
    ap.add_argument("sources", nargs="+", help="man/NAME.md, one per page")
    a = ap.parse_args()
    try:
        sources = []
        for path in a.sources:
            with open(path, encoding="utf-8") as f:
                sources.append((path, f.read()))
        pages = generate(a.program, sources, a.module_dir)
        for name, roff in pages.items():
            out = os.path.join(a.output_dir, name + ".1")
            with open(out + ".tmp", "w", encoding="utf-8") as f:
                f.write(roff)
            os.replace(out + ".tmp", out)
    except (HelpError, OSError, subprocess.SubprocessError) as e:
        sys.exit("mkman.py: %s" % e)


if __name__ == "__main__":
    main()
