/* railwave explorer: the braille charts' shared pieces (tui/braille_chart.h):
 * values to dots, the scales' hysteresis, the canvas into cells, axes,
 * labels and titles; and the live Fig. 4, which two views show. */
#include "tui/braille_chart.h"
#include "ticks.h"

#include "railwave/units.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* A tick step of 1, 2 or 5 x 10^n giving at most n ticks over span. */
double tui_tick_step(double span, int n) { return ticks_ceil125(span / (n < 1 ? 1 : n)); }

/* Grows at once to cover [lo, hi]; shrinks to it once the scale has been
 * more than twice too wide for 1.5 s. */
void tui_scale_fit(tui_scale *s, double lo, double hi, double wall)
{
	if (s->hi <= s->lo || lo < s->lo || hi > s->hi) {
		s->lo = lo;
		s->hi = hi;
		s->too_big_since = -1.0;
		return;
	}
	if (hi - lo < 0.5 * (s->hi - s->lo)) {
		if (s->too_big_since < 0.0)
			s->too_big_since = wall;
		else if (wall - s->too_big_since > 1.5) {
			s->lo = lo;
			s->hi = hi;
			s->too_big_since = -1.0;
		}
	} else {
		s->too_big_since = -1.0;
	}
}

static int layer_attr(const tui_view *v, int layer)
{
	switch (layer) {
	case TUI_LAYER_MAIN:
		return tui_attr(v->term, TUI_PAIR_FE);
	case TUI_LAYER_MARK:
		return tui_attr(v->term, TUI_PAIR_MARK);
	case TUI_LAYER_ALT:
		return tui_attr(v->term, TUI_PAIR_ALT);
	case TUI_LAYER_REF:
	case TUI_LAYER_GRID:
		return tui_attr(v->term, TUI_PAIR_REF);
	default:
		return A_NORMAL;
	}
}

/* The canvas into its cells at (y0, plot_x); `track` colours every cell as
 * the track. */
void tui_blit(const tui_view *v, int y0, bool track)
{
	const tui_canvas *c = &v->canvas;
	const int track_attr = tui_attr(v->term, TUI_PAIR_TRACK);
	for (int r = 0; r < c->rows; r++)
		for (int k = 0; k < c->cols; k++) {
			wchar_t ch[2] = {tui_canvas_char(c, k, r, !v->term->utf8), 0};
			int a = track ? track_attr : layer_attr(v, c->layer[r][k]);
			cchar_t cc;
			attr_t at = (attr_t)a;
			setcchar(&cc, ch, at & ~A_COLOR, (short)PAIR_NUMBER(at), NULL);
			mvadd_wch(y0 + r, v->lay.plot_x + k, &cc);
		}
}

/* Value to pixel row: lo at the top when top_is_lo (w positive downward),
 * else at the bottom. */
int tui_map_y(double val, double lo, double hi, int px_h, bool top_is_lo)
{
	double f = (val - lo) / (hi - lo);
	if (!top_is_lo)
		f = 1.0 - f;
	double y = f * (px_h - 1);
	if (!(y > -1e6))
		y = -1e6;
	if (y > 1e6)
		y = 1e6;
	return (int)lround(y);
}

int tui_map_x(double val, double lo, double hi, int px_w)
{
	double x = (val - lo) / (hi - lo) * (px_w - 1);
	if (!(x > -1e6))
		x = -1e6;
	if (x > 1e6)
		x = 1e6;
	return (int)lround(x);
}

/* Tick labels in the margin: values lo..hi (user units) over rows cells. */
void tui_y_axis(const tui_view *v, int y0, int rows, double lo, double hi, bool top_is_lo)
{
	const int w = v->lay.axis_w, label = tui_attr(v->term, TUI_PAIR_LABEL);
	const int x0 = v->lay.plot_x - w; /* a chart beside another has its own margin */
	for (int r = 0; r < rows; r++)
		tui_put(v, y0 + r, x0, w, A_NORMAL, "%s", "");
	double step = tui_tick_step(hi - lo, rows / 2 > 1 ? rows / 2 : 1);
	int d = ticks_decimals(step, 4);
	bool used[TUI_CANVAS_MAX_ROWS] = {false};
	for (double t = ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step) {
		int r = tui_map_y(t, lo, hi, 4 * rows, top_is_lo) / 4;
		if (r < 0 || r >= rows || r >= TUI_CANVAS_MAX_ROWS || used[r])
			continue;
		used[r] = true;
		double shown = fabs(t) < 1e-9 * step ? 0.0 : t;
		tui_put(v, y0 + r, x0, w - 1, label, "%*.*f", w - 1, d, shown);
		tui_put(v, y0 + r, x0 + w - 1, 1, label, "%s", v->g.tick);
	}
}

/* Tick labels along a row: lo..hi over the plot's width. */
void tui_x_axis(const tui_view *v, int y, double lo, double hi, double scale, const char *unit)
{
	const tui_layout *l = &v->lay;
	const int label = tui_attr(v->term, TUI_PAIR_LABEL);
	const int x0 = l->plot_x - l->axis_w;
	tui_put(v, y, x0, l->axis_w + l->plot_w + 1, A_NORMAL, "%s", "");
	tui_put(v, y, x0, l->axis_w, label, "%s", unit);
	double step = tui_tick_step((hi - lo) * scale, l->plot_w / 9);
	int d = ticks_decimals(step, 4), end = l->plot_x - 1;
	for (double t = ceil(lo * scale / step) * step; t <= hi * scale + 1e-9 * step; t += step) {
		char s[32];
		snprintf(s, sizeof s, "%.*f", d, fabs(t) < 1e-9 * step ? 0.0 : t);
		int n = (int)strlen(s);
		int c = l->plot_x + tui_map_x(t / scale, lo, hi, 2 * l->plot_w) / 2 - n / 2;
		if (c + n > l->plot_x + l->plot_w) /* the last label: inside the plot */
			c = l->plot_x + l->plot_w - n;
		if (c <= end)
			continue;
		tui_put(v, y, c, n, label, "%s", s);
		end = c + n;
	}
}

/* Text over the plot, clipped to it, starting at plot column `col` or, when
 * it would not fit, ending there. */
void tui_plot_label(const tui_view *v, int y, int col, int attr, const char *text)
{
	const tui_layout *l = &v->lay;
	int n = tui_text_width(text);
	int c = col + n <= l->plot_w ? col : col - n + 1;
	if (c < 0)
		c = 0;
	if (n > l->plot_w - c) /* clipped to the plot: a chart may stand beside it */
		n = l->plot_w - c;
	tui_put(v, y, l->plot_x + c, n, attr, "%s", text);
}

/* The title row of a history chart. */
void tui_chart_title(const tui_view *v, int y, const char *text)
{
	const tui_layout *l = &v->lay;
	tui_put(v, y, l->plot_x - l->axis_w, l->axis_w + l->plot_w + 1,
	        tui_attr(v->term, TUI_PAIR_LABEL) | TUI_BOLD, " %s", text);
}

/* The speed chart's curves: which of them (force: only the coupled ones). */
static bool speed_shown(const tui_series *s, bool force)
{
	return s->used && (!force || s->config.coupled);
}

/* The speed chart's top speed, m/s (vtop > 0: that one), and its largest
 * value: deflection, m, or force, N, which is at least the static wheel
 * load p0 (0 for deflection). */
static double speed_range(const tui_model *m, bool force, double vtop, double *ymax, double *p0)
{
	double vmax = 0.0;
	*ymax = 0.0;
	for (int i = 0; i < TUI_SERIES; i++) {
		const tui_series *s = &m->series[i];
		if (!speed_shown(s, force))
			continue;
		vmax = fmax(vmax, s->vmax);
		for (int b = 0; b < TUI_SPEED_BINS; b++) {
			const float *val = force ? s->force : s->fe;
			if (!isnan(val[b]))
				*ymax = fmax(*ymax, (double)val[b]);
			if (!force && i == m->series_now && !isnan(s->exact[b]))
				*ymax = fmax(*ymax, (double)s->exact[b]);
		}
	}
	*p0 = 0.0; /* the static wheel load: the force's reference */
	for (int j = 0; force && j < m->veh.wheel_count; j++)
		*p0 = fmax(*p0, m->wstate[j].static_load);
	*ymax = fmax(*ymax, *p0);
	if (!(vmax > 0.0))
		vmax = tui_model_vmax(m);
	if (vtop > 0.0) /* beside the resonance chart: its speeds */
		vmax = vtop;
	return vmax;
}

/* The curves on the canvas, rows high, over 0..vmax and 0..yhi: one for
 * each set of inputs, the current one's exact steady state faint
 * (deflection); the current speed and value as a cross. */
static void speed_curves(tui_view *v, const tui_model *m, int rows, bool force, double vmax,
                         double yhi)
{
	tui_canvas *c = &v->canvas;
	const int pw = 2 * v->lay.plot_w, ph = 4 * rows;
	for (int i = 0; i < TUI_SERIES; i++) {
		const tui_series *s = &m->series[i];
		if (!speed_shown(s, force))
			continue;
		const bool now = i == m->series_now;
		const float *val = force ? s->force : s->fe;
		int prev_b = -10, prev_y = 0;
		for (int b = 0; b < TUI_SPEED_BINS; b++) {
			double sp = (b + 0.5) / TUI_SPEED_BINS * s->vmax;
			if (sp > vmax)
				break;
			int px = tui_map_x(sp, 0.0, vmax, pw);
			if (!force && now && !isnan(s->exact[b]) && b % 2 == 0)
				tui_canvas_dot(c, px,
				               tui_map_y((double)s->exact[b], 0.0, yhi, ph, false),
				               TUI_LAYER_REF);
			if (isnan(val[b]))
				continue;
			int py = tui_map_y((double)val[b], 0.0, yhi, ph, false);
			int layer = now ? TUI_LAYER_MAIN : TUI_LAYER_ALT;
			if (b - prev_b <= 3)
				tui_canvas_line(c,
				                tui_map_x((prev_b + 0.5) / TUI_SPEED_BINS * s->vmax,
				                          0.0, vmax, pw),
				                prev_y, px, py, layer);
			else
				tui_canvas_dot(c, px, py, layer);
			prev_b = b;
			prev_y = py;
		}
	}
	double now_val = 0.0;
	for (int j = 0; force && j < m->veh.wheel_count; j++)
		now_val = fmax(now_val, m->force_max[j]);
	if (!force)
		now_val = m->metrics.max_deflection;
	if (m->metrics_ok && (!force || m->coupled)) {
		int px = tui_map_x(rw_fe_speed(m->fe), 0.0, vmax, pw);
		int py = tui_map_y(now_val, 0.0, yhi, ph, false);
		tui_canvas_line(c, px - 1, py, px + 1, py, TUI_LAYER_MARK);
		tui_canvas_line(c, px, py - 1, px, py + 1, TUI_LAYER_MARK);
	}
}

/* The speed chart's title above row y0 and its curves' labels at the right. */
static void speed_texts(const tui_view *v, const tui_model *m, int y0, int rows, bool force)
{
	const tui_layout *l = &v->lay;
	char t[200];
	const bool wide = l->plot_w >= 120;
	if (force)
		snprintf(t, sizeof t,
		         "Max wheel force, kN, vs speed (coupled vehicle, per speed bin)  %s%s "
		         "static load%s",
		         v->g.dot, v->g.dot, m->coupled ? "" : "  (m: the coupled vehicle)");
	else
		snprintf(t, sizeof t,
		         "Max deflection, mm, %s speed (%s)  %s%s FE  %s%s exact%s  %s v_cr %.0f "
		         "km/h",
		         wide ? "against" : "vs",
		         wide ? "the paper's Fig. 4, gathered live" : "Fig. 4, live", v->g.hline,
		         v->g.hline, v->g.dot, v->g.dot,
		         wide ? " steady state, uniform beam, constant loads" : "", v->g.bar,
		         rw_ms_to_kmh(tui_model_vcr(m)));
	tui_chart_title(v, y0 - 1, t);
	int row = 0;
	for (int i = 0; i < TUI_SERIES && row < rows; i++) {
		const tui_series *s = &m->series[i];
		if (!speed_shown(s, force))
			continue;
		int a = tui_attr(v->term, i == m->series_now ? TUI_PAIR_FE : TUI_PAIR_ALT);
		char lab[sizeof s->label + 10]; /* the label, " (now)" and two blanks */
		snprintf(lab, sizeof lab, " %s%s ", s->label, i == m->series_now ? " (now)" : "");
		tui_plot_label(v, y0 + row++, l->plot_w - 1, a, lab);
	}
}

/* Fig. 4 live in rows y..y+h-1: max deflection against speed, one curve
 * per set of inputs with the exact steady curve of the current one; or
 * (force) the largest contact force per speed bin of the coupled curves,
 * with the current static wheel load as the reference. */
void tui_plot_speed(tui_view *v, const tui_model *m, double wall, int y0, int rows, bool force,
                    tui_scale *scale, double vtop)
{
	const tui_layout *l = &v->lay;
	const int pw = 2 * l->plot_w, ph = 4 * rows;
	double ymax, p0;
	const double vmax = speed_range(m, force, vtop, &ymax, &p0);
	const double unit = force ? 1e-3 : 1e3;
	tui_scale_fit(scale, 0.0, ticks_ceil_fine(fmax(ymax * unit * 1.1, 0.1)), wall);
	const double yhi = scale->hi / unit;
	tui_canvas *c = &v->canvas;
	tui_canvas_clear(c, l->plot_w, rows);
	int vcr_px = tui_map_x(tui_model_vcr(m), 0.0, vmax, pw);
	for (int y = 0; y < ph; y += 2)
		tui_canvas_dot(c, vcr_px, y, TUI_LAYER_GRID);
	if (force && p0 > 0.0)
		for (int px = 0; px < pw; px += 2)
			tui_canvas_dot(c, px, tui_map_y(p0, 0.0, yhi, ph, false), TUI_LAYER_REF);
	speed_curves(v, m, rows, force, vmax, yhi);
	tui_blit(v, y0, false);
	tui_y_axis(v, y0, rows, 0.0, scale->hi, false);
	speed_texts(v, m, y0, rows, force);
	tui_x_axis(v, y0 + rows, 0.0, vmax, rw_ms_to_kmh(1.0), "km/h");
}
