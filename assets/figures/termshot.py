#!/usr/bin/env python3
"""A terminal screen captured by tmux, drawn as a PNG.

    tmux capture-pane -e -p -t SESSION > screen.txt
    /usr/bin/python3 assets/figures/termshot.py screen.txt explorer.png

Reads the text with its SGR colour sequences (what `capture-pane -e`
writes: the eight colours and their bright forms, 256-colour and true
colour, bold, dim, reverse) and draws each cell in DejaVu Sans Mono on a
dark background, as a terminal with the Tango palette shows it. Braille
patterns and the lower half block are drawn as shapes, filling their cells
as a terminal does, rather than taken from the font. Needs Pillow
(python3-pil, which python3-matplotlib brings) and fonts-dejavu-core.
"""
import re
import sys
import unicodedata

from PIL import Image, ImageDraw, ImageFont

FONT = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono.ttf"
BOLD = "/usr/share/fonts/truetype/dejavu/DejaVuSansMono-Bold.ttf"
SIZE = 15
BG = (30, 30, 30)
FG = (211, 215, 207)
PALETTE = [(46, 52, 54), (204, 0, 0), (78, 154, 6), (196, 160, 0), (52, 101, 164),
           (117, 80, 123), (6, 152, 154), (211, 215, 207), (85, 87, 83), (239, 41, 41),
           (138, 226, 52), (252, 233, 79), (114, 159, 207), (173, 127, 168), (52, 226, 226),
           (238, 238, 236)]
SGR = re.compile(r"\x1b\[([0-9;]*)m")


def colour256(n):
    if n < 16:
        return PALETTE[n]
    if n < 232:
        n -= 16
        steps = [0, 95, 135, 175, 215, 255]
        return (steps[n // 36], steps[n // 6 % 6], steps[n % 6])
    v = 8 + 10 * (n - 232)
    return (v, v, v)


class Pen:
    def __init__(self):
        self.reset()

    def reset(self):
        self.fg = self.bg = None
        self.bold = self.dim = self.reverse = False

    def apply(self, params):
        codes = [int(p) if p else 0 for p in params.split(";")] if params else [0]
        i = 0
        while i < len(codes):
            c = codes[i]
            if c == 0:
                self.reset()
            elif c == 1:
                self.bold = True
            elif c == 2:
                self.dim = True
            elif c == 22:
                self.bold = self.dim = False
            elif c == 7:
                self.reverse = True
            elif c == 27:
                self.reverse = False
            elif 30 <= c <= 37:
                self.fg = PALETTE[c - 30]
            elif 90 <= c <= 97:
                self.fg = PALETTE[c - 90 + 8]
            elif c == 39:
                self.fg = None
            elif 40 <= c <= 47:
                self.bg = PALETTE[c - 40]
            elif 100 <= c <= 107:
                self.bg = PALETTE[c - 100 + 8]
            elif c == 49:
                self.bg = None
            elif c in (38, 48) and i + 1 < len(codes):
                if codes[i + 1] == 5 and i + 2 < len(codes):
                    col, i = colour256(codes[i + 2]), i + 2
                elif codes[i + 1] == 2 and i + 4 < len(codes):
                    col, i = tuple(codes[i + 2:i + 5]), i + 4
                else:
                    col = None
                if c == 38:
                    self.fg = col
                else:
                    self.bg = col
            i += 1

    def colours(self):
        fg, bg = self.fg or FG, self.bg or BG
        if self.bold and self.fg in PALETTE[:8]:
            fg = PALETTE[PALETTE.index(self.fg) + 8]
        if self.dim:
            fg = tuple((a + b) // 2 for a, b in zip(fg, bg))
        return (bg, fg) if self.reverse else (fg, bg)


def cells(text):
    """Rows of (character, fg, bg, bold)."""
    pen, rows = Pen(), []
    for line in text.rstrip("\n").split("\n"):
        row, pos = [], 0
        for m in SGR.finditer(line):
            for ch in line[pos:m.start()]:
                fg, bg = pen.colours()
                row.append((ch, fg, bg, pen.bold))
                if unicodedata.east_asian_width(ch) in ("W", "F"):
                    row.append(("", fg, bg, pen.bold))
            pen.apply(m.group(1))
            pos = m.end()
        for ch in line[pos:]:
            fg, bg = pen.colours()
            row.append((ch, fg, bg, pen.bold))
        rows.append(row)
    return rows


def braille(draw, ch, x, y, w, h, fg):
    bits = ord(ch) - 0x2800
    # dots 1-3 and 7 in the left column, 4-6 and 8 in the right
    where = [(0, 0), (0, 1), (0, 2), (1, 0), (1, 1), (1, 2), (0, 3), (1, 3)]
    r = max(1.0, w / 4.5)
    for bit, (cx, cy) in enumerate(where):
        if bits & (1 << bit):
            px = x + w * (0.3 + 0.4 * cx)
            py = y + h * (0.125 + 0.25 * cy)
            draw.ellipse([px - r, py - r, px + r, py + r], fill=fg)


def main():
    src, out = sys.argv[1], sys.argv[2]
    with open(src, encoding="utf-8") as f:
        rows = cells(f.read())
    font = ImageFont.truetype(FONT, SIZE)
    bold = ImageFont.truetype(BOLD, SIZE)
    w = round(font.getlength("M"))
    ascent, descent = font.getmetrics()
    h = ascent + descent + 2
    cols = max(len(r) for r in rows)
    pad = 12
    img = Image.new("RGB", (cols * w + 2 * pad, len(rows) * h + 2 * pad), BG)
    draw = ImageDraw.Draw(img)
    for j, row in enumerate(rows):
        for i, (ch, fg, bg, is_bold) in enumerate(row):
            x, y = pad + i * w, pad + j * h
            if bg != BG:
                draw.rectangle([x, y, x + w - 1, y + h - 1], fill=bg)
            if not ch or ch == " ":
                continue
            if 0x2800 <= ord(ch) <= 0x28FF:
                braille(draw, ch, x, y, w, h, fg)
            elif ch == "\u2584":  # lower half block
                draw.rectangle([x, y + h // 2, x + w - 1, y + h - 1], fill=fg)
            elif ch == "\u2580":  # upper half block
                draw.rectangle([x, y, x + w - 1, y + h // 2 - 1], fill=fg)
            elif ch == "\u2588":  # full block
                draw.rectangle([x, y, x + w - 1, y + h - 1], fill=fg)
            else:
                draw.text((x, y + 1), ch, font=bold if is_bold else font, fill=fg)
    img.save(out, optimize=True)


if __name__ == "__main__":
    main()
