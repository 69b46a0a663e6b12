/* railwave explorer: the table of views and the layout, text in cells, the
 * title and hint bars, the help overlay, and one frame of it all. */
#include "tui/view.h"

#include "tui/keys.h"

#include <assert.h>
#include <curses.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <wchar.h>

static const tui_glyphs glyphs_utf8 = {
    .hline = "─",
    .tick = "┤",
    .wheel = "●",
    .frame = "═",
    .body = "▄",
    .joint = "╫",
    .up = "▲",
    .down = "▼",
    .times = "×",
    .dot = "·",
    .kns = "kN·s/m²",
    .knm = "kN·m",
    .zeta = "ζ",
    .arrow = "→",
    .dash = "–",
    .bar = "│",
};
static const tui_glyphs glyphs_ascii = {
    .hline = "-",
    .tick = "+",
    .wheel = "o",
    .frame = "=",
    .body = "#",
    .joint = "J",
    .up = "^",
    .down = "v",
    .times = "x",
    .dot = ".",
    .kns = "kN s/m^2",
    .knm = "kN m",
    .zeta = "zeta",
    .arrow = "->",
    .dash = "-",
    .bar = "|",
};

void tui_view_init(tui_view *v, const tui_term *term)
{
	memset(v, 0, sizeof *v);
	v->term = term;
	v->g = term->utf8 ? glyphs_utf8 : glyphs_ascii;
	v->clear = true;
	tui_scale none = {0.0, 0.0, -1.0};
	v->w_scale = v->x_scale = v->hist_scale = v->time_scale = none;
	v->force_scale = v->irr_scale = v->fig_scale = none;
}

/* The field view: title, body and bogies, chart, track, k(x), axis. */
static void layout_field(tui_layout *l)
{
	l->train_y = 1;
	l->chart_y = 3;
	l->chart_h = l->panel_y - 3 - l->chart_y;
	if (l->chart_h > TUI_CANVAS_MAX_ROWS)
		l->chart_h = TUI_CANVAS_MAX_ROWS;
	l->track_y = l->chart_y + l->chart_h;
	l->k_y = l->track_y + 1;
	l->xaxis_y = l->k_y + 1;
}

/* The history view: two charts, each with a title row and an axis row. */
static void layout_history(tui_layout *l)
{
	const int area = l->panel_y - 1;
	l->h1_h = (area - 4) / 2;
	l->h1_y = 2;
	l->h2_h = area - 4 - l->h1_h;
	l->h2_y = l->h1_y + l->h1_h + 2;
	if (l->coupled && l->h2_h >= 8) { /* w and the force, and the irregularity below */
		int both = l->h2_h + 2;
		l->h2_h = (both - 4) * 2 / 3;
		l->h3_h = both - 4 - l->h2_h;
		l->h3_y = l->h2_y + l->h2_h + 2;
	}
}

/* The resonance view: its chart over 55 % of the width, full height, and
 * the two speed charts at the right. */
static void layout_resonance(tui_layout *l)
{
	const int area = l->panel_y - 1;
	l->res_x = l->axis_w;
	l->res_w = (l->cols - 2 * l->axis_w) * 55 / 100;
	l->res_y = 3;
	l->res_h = area - 3;
	l->fig_x = l->res_x + l->res_w + l->axis_w + 1;
	l->fig_w = l->cols - l->fig_x - 1;
	l->f1_y = 2;
	l->f1_h = (area - 4) / 2;
	l->f2_y = l->f1_y + l->f1_h + 2;
	l->f2_h = area - 4 - l->f1_h;
}

/* The views, in the order v shows them (ui->view is the index). */
typedef struct view_kind {
	const char *name;       /* in the title bar, from 130 columns */
	const char *short_name; /* below */
	bool needs_rows;        /* below 40 rows a status line stands for the panels */
	void (*layout)(tui_layout *l);
	void (*draw)(tui_view *v, const tui_model *m, double wall);
} view_kind;

static const view_kind views[] = {
    {"deflection field", "field", false, layout_field, tui_plot_field},
    {"Fig. 4 live and w(t)", "Fig. 4, w(t)", true, layout_history, tui_plot_history},
    {"resonance", "resonance", true, layout_resonance, tui_plot_resonance},
};
_Static_assert(sizeof views / sizeof views[0] == TUI_VIEWS, "a view for each of TUI_VIEWS");

void tui_view_layout(tui_view *v, int cols, int rows, int view, bool coupled)
{
	assert(view >= 0 && view < TUI_VIEWS);
	tui_layout *l = &v->lay;
	memset(l, 0, sizeof *l);
	l->cols = cols;
	l->rows = rows;
	l->view = view;
	l->coupled = coupled;
	l->small = cols < TUI_MIN_COLS || rows < TUI_MIN_ROWS;
	v->clear = true;
	if (l->small)
		return;
	l->axis_w = 8;
	l->plot_x = l->axis_w;
	l->plot_w = cols - l->axis_w - 1;
	if (l->plot_w > TUI_CANVAS_MAX_COLS)
		l->plot_w = TUI_CANVAS_MAX_COLS;
	l->hint_y = rows - 1;
	/* a header and eight lines; on a tall terminal fourteen, for the
	 * coupled vehicle's inputs and its wheels, bodies and bogies */
	l->panel_h = rows >= TUI_TALL_ROWS ? TUI_TALL_PANEL : 9;
	l->panel_y = l->hint_y - l->panel_h;
	l->status_y = -1;
	if (views[view].needs_rows && rows < 40) {
		l->panel_h = 0;
		l->status_y = l->hint_y - 1;
		l->panel_y = l->status_y;
	}
	views[view].layout(l);
	/* panels: inputs, metrics and, when there is room, the model */
	if (cols >= 130) {
		l->in_w = 42;
		l->met_w = 52;
	} else {
		l->in_w = 36;
		l->met_w = cols - 36 < 52 ? cols - 36 : 52;
	}
	l->in_x = 0;
	l->met_x = l->in_w;
	l->info_x = l->met_x + l->met_w;
	l->info_w = cols - l->info_x;
	if (l->info_w < 30)
		l->info_w = 0;
}

int tui_text_width(const char *s)
{
	wchar_t w[512];
	size_t n = mbstowcs(w, s, sizeof w / sizeof w[0] - 1);
	if (n == (size_t)-1)
		return (int)strlen(s);
	int cols = wcswidth(w, n);
	return cols < 0 ? (int)n : cols;
}

void tui_put(const tui_view *v, int y, int x, int w, int attr, const char *fmt, ...)
{
	(void)v;
	if (w <= 0 || y < 0 || y >= LINES || x >= COLS)
		return;
	char buf[512];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	wchar_t wbuf[512];
	size_t n = mbstowcs(wbuf, buf, sizeof wbuf / sizeof wbuf[0] - 1);
	if (n == (size_t)-1)
		n = 0;
	int used = 0;
	size_t keep = 0;
	for (; keep < n; keep++) {
		int cw = wcwidth(wbuf[keep]);
		if (cw < 0)
			cw = 1;
		if (used + cw > w)
			break;
		used += cw;
	}
	for (; used < w && keep < sizeof wbuf / sizeof wbuf[0] - 1; used++)
		wbuf[keep++] = L' ';
	attrset(attr);
	mvaddnwstr(y, x, wbuf, (int)keep);
	attrset(A_NORMAL);
}

/* The title bar: what runs, and the simulation's clock. */
static void draw_title(tui_view *v, const tui_model *m, const tui_ui *ui)
{
	const tui_layout *l = &v->lay;
	const int bar = tui_attr(v->term, TUI_PAIR_BAR);
	char right[160];
	const tui_clock *c = &ui->clock;
	if (c->paused)
		snprintf(right, sizeof right, " sim time %.5f s %s PAUSED (. steps %.3f ms) ",
		         rw_fe_time(m->fe), v->g.bar, rw_fe_dt(m->fe) * 1e3);
	else
		snprintf(right, sizeof right, " sim time %.2f s %s real-time %.2f%s %s %2.0f fps ",
		         rw_fe_time(m->fe), v->g.bar, c->rt_factor, v->g.times, v->g.bar, ui->fps);
	int rw = tui_text_width(right);
	const bool wide = l->cols >= 130;
	char model[96];
	if (m->coupled)
		snprintf(model, sizeof model, "%s %s", wide ? "coupled vehicle" : "coupled",
		         m->vehicle_names[m->vehicle]);
	else
		snprintf(model, sizeof model, "constant loads");
	tui_put(v, 0, 0, l->cols - rw, bar | TUI_BOLD, " railwave: %s, %s%s",
	        wide ? views[ui->view].name : views[ui->view].short_name, model,
	        l->cols < 130 ? ""
	        : m->coupled  ? " (masses, springs, Hertz contact) on a Winkler-founded beam"
	                      : " on an Euler-Bernoulli beam on a viscoelastic Winkler "
	                        "foundation");
	tui_put(v, 0, l->cols - rw, rw, c->behind ? tui_attr(v->term, TUI_PAIR_WARN) : bar, "%s",
	        right);
}

/* A recording's progress at the left of the hint bar; returns the
 * columns it took (0 when there is none). */
static int draw_record(tui_view *v, const tui_model *m, const tui_ui *ui)
{
	tui_record_info r;
	tui_record_info_get(ui->record, &r);
	const tui_layout *l = &v->lay;
	const double wall = ui->wall;
	if (!r.busy) {
		if (!r.said[0] || wall >= r.said_until)
			return 0;
		if (tui_record_said_waits(r.said_warn, tui_ui_hint_fresh(ui, wall), ui->hint_warn))
			return 0; /* a key's answer first (the recorder keeps the end for later) */
		/* the end of the last recording: the whole bar, the keys wait */
		tui_put(v, l->hint_y, 0, l->cols,
		        tui_attr(v->term, r.said_warn ? TUI_PAIR_WARN : TUI_PAIR_BAR), " %s",
		        r.said);
		return l->cols;
	}
	char s[TUI_RECORD_ERROR_CAP + TUI_RECORD_PATH + 80];
	int n;
	if (r.stopping)
		n = snprintf(s, sizeof s, " REC stopping %s %s", v->g.arrow, r.dir);
	else
		n = snprintf(s, sizeof s, " REC %d/%d frames %s %s", r.written, r.frames,
		             v->g.arrow, r.dir);
	if (n >= 0 && (size_t)n < sizeof s && r.dropped > 0)
		n += snprintf(s + n, sizeof s - (size_t)n, " (%d dropped)", r.dropped);
	if (n >= 0 && (size_t)n < sizeof s && r.error)
		n += snprintf(s + n, sizeof s - (size_t)n, " error: %s", r.error);
	else if (n >= 0 && (size_t)n < sizeof s && !r.stopping)
		snprintf(s + n, sizeof s - (size_t)n, "%s",
		         ui->clock.paused ? " (paused)" : "  r stops");
	/* the keys or the hint keep a third of the bar, but an error may take it all */
	int w = tui_text_width(s) + 1, cap = r.error ? l->cols : 2 * l->cols / 3;
	w = w < cap ? w : cap;
	tui_put(v, l->hint_y, 0, w, tui_attr(v->term, TUI_PAIR_WARN), "%s", s);
	return w;
}

/* The hint bar: a recording's progress, then the latest message, a warning
 * that the machine is behind, or the keys. */
static void draw_hint(tui_view *v, const tui_model *m, const tui_ui *ui)
{
	const tui_layout *l = &v->lay;
	const int bar = tui_attr(v->term, TUI_PAIR_BAR);
	const int warn = tui_attr(v->term, TUI_PAIR_WARN);
	const int x = draw_record(v, m, ui), w = l->cols - x;
	if (w <= 0)
		return;
	if (tui_ui_hint_fresh(ui, ui->wall)) {
		tui_put(v, l->hint_y, x, w, ui->hint_warn ? warn : bar, " %s", ui->hint);
		return;
	}
	if (ui->clock.behind && !ui->clock.paused) {
		tui_put(v, l->hint_y, x, w, warn,
		        " machine cannot keep up: %.2f%s real time (asked %g%s); - lowers the rate",
		        ui->clock.rt_factor, v->g.times, ui->clock.rate, v->g.times);
		return;
	}
	char keys[512] = "";
	size_t len = 0;
	for (int i = 0; tui_hint_keys[i] && len + 40 < sizeof keys; i++) {
		int n = tui_text_width(tui_hint_keys[i]) + 2;
		if ((int)len + n > w)
			break; /* whole items only */
		len += (size_t)snprintf(keys + len, sizeof keys - len, " %s ", tui_hint_keys[i]);
	}
	tui_put(v, l->hint_y, x, w, bar, "%s", keys);
}

/* The help overlay, one page of it when it does not fit (? and space turn
 * the pages, tui_key). */
static void draw_help(tui_view *v, const tui_help_overlay *help)
{
	const tui_layout *l = &v->lay;
	const int n = help->count;
	int w = 0, page = help->page;
	for (int i = 0; i < n; i++) {
		int tw = tui_text_width(help->line[i]);
		w = tw > w ? tw : w;
	}
	w += 4;
	if (w > l->cols)
		w = l->cols;
	const int per = tui_help_page_lines(l->rows), pages = tui_help_pages(help, l->rows);
	if (page >= pages) /* the terminal grew */
		page = pages - 1;
	const int first = page * per, shown = n - first < per ? n - first : per;
	int h = shown + 2;
	int y0 = (l->rows - h) / 2, x0 = (l->cols - w) / 2;
	const int bar = tui_attr(v->term, TUI_PAIR_BAR);
	if (pages > 1)
		tui_put(v, y0, x0, w, bar | TUI_BOLD,
		        " Help, page %d of %d (? or space: next page; any other key closes)",
		        page + 1, pages);
	else
		tui_put(v, y0, x0, w, bar | TUI_BOLD, " %s", "Help (? or any key closes)");
	for (int i = 0; i < shown; i++)
		tui_put(v, y0 + 1 + i, x0, w, A_NORMAL, "  %s", help->line[first + i]);
	tui_put(v, y0 + h - 1, x0, w, bar, " %s", "");
}

static void draw_small(tui_view *v)
{
	const tui_layout *l = &v->lay;
	char need[64], now[64];
	snprintf(need, sizeof need, "need %d%s%d", TUI_MIN_COLS, v->g.times, TUI_MIN_ROWS);
	snprintf(now, sizeof now, "now %d%s%d", l->cols, v->g.times, l->rows);
	char line[4][96];
	int n;
	snprintf(line[0], sizeof line[0], "terminal too small (%s)", need);
	snprintf(line[1], sizeof line[1], "%s; q quits", now);
	if (tui_text_width(line[0]) <= l->cols && tui_text_width(line[1]) <= l->cols) {
		n = 2;
	} else { /* a line each, as many as there are rows, each cut to the width */
		snprintf(line[0], sizeof line[0], "%s",
		         l->cols >= 18 ? "terminal too small" : "too small");
		snprintf(line[1], sizeof line[1], "%s", need);
		snprintf(line[2], sizeof line[2], "%s", now);
		snprintf(line[3], sizeof line[3], "q quits");
		n = 4;
	}
	if (n > l->rows)
		n = l->rows;
	int y = (l->rows - n) / 2;
	for (int i = 0; i < n; i++) {
		int w = tui_text_width(line[i]);
		if (w > l->cols)
			w = l->cols; /* tui_put cuts the text there: no wrap onto the next row */
		tui_put(v, y + i, (l->cols - w) / 2, w, i == 0 ? A_BOLD : A_NORMAL, "%s", line[i]);
	}
}

void tui_view_draw(tui_view *v, const tui_model *m, const tui_ui *ui)
{
	const double wall = ui->wall;
	if (v->lay.view != ui->view || v->lay.coupled != m->coupled)
		tui_view_layout(v, v->lay.cols, v->lay.rows, ui->view, m->coupled);
	if (v->clear) {
		erase();
		v->clear = false;
	}
	if (v->lay.small) {
		draw_small(v);
		return;
	}
	draw_title(v, m, ui);
	views[ui->view].draw(v, m, wall);
	tui_draw_panels(v, m, ui);
	draw_hint(v, m, ui);
	if (ui->help.shown)
		draw_help(v, &ui->help);
}
