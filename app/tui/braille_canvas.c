/* railwave explorer: the braille canvas. */
#include "tui/braille_canvas.h"

#include <stdlib.h>

/* Bit of dot (dx, dy) in a braille cell, Unicode's numbering. */
static const uint8_t braille_bit[4][2] = {{0x01, 0x08}, {0x02, 0x10}, {0x04, 0x20}, {0x40, 0x80}};

void tui_canvas_clear(tui_canvas *c, int cols, int rows)
{
	c->cols = cols < 0 ? 0 : cols > TUI_CANVAS_MAX_COLS ? TUI_CANVAS_MAX_COLS : cols;
	c->rows = rows < 0 ? 0 : rows > TUI_CANVAS_MAX_ROWS ? TUI_CANVAS_MAX_ROWS : rows;
	for (int r = 0; r < c->rows; r++)
		for (int k = 0; k < c->cols; k++) {
			c->dots[r][k] = 0;
			c->layer[r][k] = TUI_LAYER_NONE;
		}
}

void tui_canvas_dot(tui_canvas *c, int x, int y, int layer)
{
	if (x < 0 || y < 0 || x >= 2 * c->cols || y >= 4 * c->rows)
		return;
	int r = y / 4, k = x / 2;
	c->dots[r][k] |= braille_bit[y % 4][x % 2];
	if (layer > c->layer[r][k])
		c->layer[r][k] = (uint8_t)layer;
}

void tui_canvas_line(tui_canvas *c, int x0, int y0, int x1, int y1, int layer)
{
	int dx = abs(x1 - x0), dy = -abs(y1 - y0);
	int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
	int err = dx + dy;
	for (int guard = 0; guard < 4 * (TUI_CANVAS_MAX_COLS + TUI_CANVAS_MAX_ROWS); guard++) {
		tui_canvas_dot(c, x0, y0, layer);
		if (x0 == x1 && y0 == y1)
			return;
		int e2 = 2 * err;
		if (e2 >= dy) {
			err += dy;
			x0 += sx;
		}
		if (e2 <= dx) {
			err += dx;
			y0 += sy;
		}
	}
}

void tui_canvas_dotted_row(tui_canvas *c, int y, int layer)
{
	for (int x = 0; x < 2 * c->cols; x += 2)
		tui_canvas_dot(c, x, y, layer);
}

/* ASCII: one character per cell from where its dots are. */
static wchar_t ascii_char(uint8_t dots)
{
	int rows = 0, first = -1, last = -1;
	for (int y = 0; y < 4; y++)
		if (dots & (braille_bit[y][0] | braille_bit[y][1])) {
			rows++;
			if (first < 0)
				first = y;
			last = y;
		}
	if (rows == 0)
		return L' ';
	if (last - first >= 2)
		return L'|';
	static const wchar_t by_row[4] = {L'\'', L'-', L'-', L'_'};
	return by_row[(first + last + 1) / 2];
}

wchar_t tui_canvas_char(const tui_canvas *c, int col, int row, bool ascii)
{
	uint8_t d = c->dots[row][col];
	if (ascii)
		return ascii_char(d);
	return d ? (wchar_t)(0x2800 + d) : L' ';
}
