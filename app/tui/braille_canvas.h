/* railwave explorer: a braille canvas, 2 x 4 dots per character cell.
 *
 * Curves are drawn as dots into fixed-size storage (nothing is allocated
 * per frame); each cell remembers the highest layer that touched it, which
 * the view turns into a colour. The same dots become ASCII characters when
 * the terminal cannot show braille.
 */
#ifndef RAILWAVE_APP_TUI_BRAILLE_CANVAS_H
#define RAILWAVE_APP_TUI_BRAILLE_CANVAS_H

#include <stdbool.h>
#include <stdint.h>
#include <wchar.h>

#define TUI_CANVAS_MAX_COLS 400
#define TUI_CANVAS_MAX_ROWS 120

/* Layers, lowest first: a cell takes the colour of the highest. */
enum tui_layer {
	TUI_LAYER_NONE,
	TUI_LAYER_GRID,
	TUI_LAYER_REF,
	TUI_LAYER_ALT,
	TUI_LAYER_MAIN,
	TUI_LAYER_MARK
};

typedef struct tui_canvas {
	int cols, rows; /* cells */
	uint8_t dots[TUI_CANVAS_MAX_ROWS][TUI_CANVAS_MAX_COLS];
	uint8_t layer[TUI_CANVAS_MAX_ROWS][TUI_CANVAS_MAX_COLS];
} tui_canvas;

/* Empties the canvas and sets its size in cells (clamped to the maximum). */
void tui_canvas_clear(tui_canvas *c, int cols, int rows);
static inline int tui_canvas_px_w(const tui_canvas *c) { return 2 * c->cols; }
static inline int tui_canvas_px_h(const tui_canvas *c) { return 4 * c->rows; }
/* One dot; outside the canvas it is ignored. */
void tui_canvas_dot(tui_canvas *c, int x, int y, int layer);
/* A straight line of dots between two points (inclusive). */
void tui_canvas_line(tui_canvas *c, int x0, int y0, int x1, int y1, int layer);
/* Every other dot along a row: a grid or zero line. */
void tui_canvas_dotted_row(tui_canvas *c, int y, int layer);
/* The character for a cell: braille (U+2800 + dots), or ASCII when ascii. */
wchar_t tui_canvas_char(const tui_canvas *c, int col, int row, bool ascii);

#endif
