/* railwave explorer: drawing. The layout is recomputed from the terminal's
 * size; every frame overwrites the cells in place (never erase()), so
 * ncurses sends only what changed and nothing flickers over ssh. The view
 * reads the model and keeps only presentation state: the axis scales with
 * their hysteresis, so the picture does not jump every frame.
 */
#ifndef RAILWAVE_APP_TUI_VIEW_H
#define RAILWAVE_APP_TUI_VIEW_H

#include "tui/braille_canvas.h"
#include "tui/model.h"
#include "tui/term.h"
#include "tui/ui.h"

#include <curses.h>
#include <stdbool.h>

#define TUI_MIN_COLS   80
#define TUI_MIN_ROWS   24
#define TUI_BOLD       ((int)A_BOLD) /* ncurses attributes are unsigned */
#define TUI_TALL_ROWS  44            /* from here the panels have fourteen lines */
#define TUI_TALL_PANEL 15

typedef struct tui_layout {
	int cols, rows;
	int view;           /* what it was made for: the view, */
	bool coupled;       /* and the model */
	bool small;         /* below TUI_MIN_COLS x TUI_MIN_ROWS */
	int axis_w;         /* left margin for the vertical axis */
	int plot_x, plot_w; /* columns of the plots */
	/* each view's own rows, set for it only (view.c's table of views) */
	/* field view */
	int train_y;          /* body row; the bogies and wheels below it */
	int chart_y, chart_h; /* the deflection field */
	int track_y, k_y, xaxis_y;
	/* history view: a title row above and an axis row below each; h3 (the
	 * irregularity under the wheel) only for the coupled model */
	int h1_y, h1_h, h2_y, h2_h, h3_y, h3_h;
	/* resonance view: the chart at the left, Fig. 4 (force over
	 * deflection) at the right */
	int res_x, res_w, res_y, res_h;
	int fig_x, fig_w, f1_y, f1_h, f2_y, f2_h;
	/* panels and bars */
	int panel_y, panel_h; /* panel_h 0: no panels (a chart view, short terminal) */
	int status_y;         /* a one-line status instead of the panels; -1: none */
	int in_x, in_w, met_x, met_w, info_x, info_w;
	int hint_y;
} tui_layout;

/* A scale that grows at once and shrinks only after it has been too big
 * for a while. */
typedef struct tui_scale {
	double lo, hi;
	double too_big_since; /* wall s; < 0: not too big */
} tui_scale;

/* Glyphs in UTF-8, or their ASCII stand-ins. */
typedef struct tui_glyphs {
	const char *hline, *tick, *wheel, *frame, *body, *joint, *up, *down;
	const char *times, *dot, *kns, *knm, *zeta, *arrow, *dash, *bar;
} tui_glyphs;

typedef struct tui_view {
	const tui_term *term;
	tui_glyphs g;
	tui_layout lay;
	bool clear; /* erase once before the next frame: the layout changed */
	tui_scale w_scale, x_scale, hist_scale, time_scale, force_scale, irr_scale, fig_scale;
	tui_canvas canvas;
	/* per-pixel samples of the field view, fixed size */
	double fe_w[2 * TUI_CANVAS_MAX_COLS];
	double ref_w[2 * TUI_CANVAS_MAX_COLS];
	double k_x[2 * TUI_CANVAS_MAX_COLS];
} tui_view;

void tui_view_init(tui_view *v, const tui_term *term);
/* Recomputes the layout from the terminal size, for one of the views
 * (0 .. TUI_VIEWS - 1, as ui->view) and the model. */
void tui_view_layout(tui_view *v, int cols, int rows, int view, bool coupled);
/* Draws one frame of the model and the user interface's state (ui->wall:
 * wall-clock s, for hysteresis) into the ncurses buffer; the caller
 * refreshes. */
void tui_view_draw(tui_view *v, const tui_model *m, const tui_ui *ui);

/* Shared by the view's files. */
void tui_put(const tui_view *v, int y, int x, int w, int attr, const char *fmt, ...)
    __attribute__((format(printf, 6, 7)));
int tui_text_width(const char *s);
/* The panels under the charts, or the status line instead (panels.c). */
void tui_draw_panels(tui_view *v, const tui_model *m, const tui_ui *ui);
/* The views, each its own file (field_view.c, history_view.c, resonance.c),
 * named in view.c's table of views. */
void tui_plot_field(tui_view *v, const tui_model *m, double wall);
void tui_plot_history(tui_view *v, const tui_model *m, double wall);
void tui_plot_resonance(tui_view *v, const tui_model *m, double wall);

#endif
