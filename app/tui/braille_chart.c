/* railwave explorer: the charts. The deflection field with the train above
 * it and the track below, and the second view's two histories (the third,
 * the resonance view, is resonance.c's). Everything
 * plotted comes from the model; here it is only mapped to cells. */
#include "tui/plot.h"
#include "tui/view.h"
#include "ticks.h"

#include "railwave/units.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* A tick step of 1, 2 or 5 x 10^n giving at most n ticks over span. */
static double nice_step(double span, int n) { return ticks_ceil125(span / (n < 1 ? 1 : n)); }

/* Grows at once to cover [lo, hi]; shrinks to it once the scale has been
 * more than twice too wide for 1.5 s. */
static void scale_fit(tui_scale *s, double lo, double hi, double wall)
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
static void y_axis(const tui_view *v, int y0, int rows, double lo, double hi, bool top_is_lo)
{
	const int w = v->lay.axis_w, label = tui_attr(v->term, TUI_PAIR_LABEL);
	const int x0 = v->lay.plot_x - w; /* a chart beside another has its own margin */
	for (int r = 0; r < rows; r++)
		tui_put(v, y0 + r, x0, w, A_NORMAL, "%s", "");
	double step = nice_step(hi - lo, rows / 2 > 1 ? rows / 2 : 1);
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
	double step = nice_step((hi - lo) * scale, l->plot_w / 9);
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

/* A marker glyph at plot column col with its text beside it, on whichever
 * side it fits; false when it fits on neither. */
static bool plot_marker(const tui_view *v, int y, int col, int attr, const char *glyph,
                        const char *text, int min_col)
{
	const tui_layout *l = &v->lay;
	char s[160];
	int n = tui_text_width(text) + 1 + tui_text_width(glyph);
	if (col >= min_col && col + n <= l->plot_w)
		snprintf(s, sizeof s, "%s %s", glyph, text);
	else if (col - n + 1 >= min_col)
		snprintf(s, sizeof s, "%s %s", text, glyph);
	else
		return false;
	tui_plot_label(v, y, col, attr, s);
	return true;
}

/* The train above the chart: the bodies, the bogie frames and the wheels
 * at their columns. Bogies come from the vehicle's formula; a vehicle
 * given by its wheels is grouped by gaps of more than 3.5 m. */
static void draw_train(const tui_view *v, const tui_model *m, double lo, double hi)
{
	const tui_layout *l = &v->lay;
	const rw_loads *veh = &m->veh;
	const vehicle_desc *d = &m->vehicles[m->vehicle];
	const int pw = 2 * l->plot_w, train = tui_attr(v->term, TUI_PAIR_TRAIN);
	const int label = tui_attr(v->term, TUI_PAIR_LABEL);
	tui_put(v, l->train_y, 0, l->cols, A_NORMAL, "%s", "");
	tui_put(v, l->train_y + 1, 0, l->cols, A_NORMAL, "%s", "");
	tui_put(v, l->train_y, 0, l->axis_w, label, "w, mm");
	tui_put(v, l->train_y + 1, 0, l->axis_w, label, "down +");
	int per_bogie = d->has_formula && d->formula.axles > 0 ? d->formula.axles : 0;
	int per_section = per_bogie ? per_bogie * d->formula.bogies : veh->wheel_count;
	for (int first = 0; first < veh->wheel_count;) {
		int last = first;
		if (per_bogie)
			last = first + per_bogie - 1;
		else
			while (last + 1 < veh->wheel_count &&
			       veh->wheels[last].offset - veh->wheels[last + 1].offset <= 3.5)
				last++;
		if (last >= veh->wheel_count)
			last = veh->wheel_count - 1;
		int c0 = tui_map_x(veh->wheels[first].offset, lo, hi, pw) / 2;
		int c1 = tui_map_x(veh->wheels[last].offset, lo, hi, pw) / 2;
		for (int c = c1; c <= c0; c++)
			if (c >= 0 && c < l->plot_w)
				tui_put(v, l->train_y + 1, l->plot_x + c, 1, train, "%s",
				        v->g.frame);
		first = last + 1;
	}
	for (int s0 = 0; s0 < veh->wheel_count; s0 += per_section) {
		int s1 = s0 + per_section - 1 < veh->wheel_count ? s0 + per_section - 1
		                                                 : veh->wheel_count - 1;
		int c0 = tui_map_x(veh->wheels[s0].offset + 1.5, lo, hi, pw) / 2;
		int c1 = tui_map_x(veh->wheels[s1].offset - 1.5, lo, hi, pw) / 2;
		for (int c = c1; c <= c0; c++)
			if (c >= 0 && c < l->plot_w)
				tui_put(v, l->train_y, l->plot_x + c, 1,
				        tui_attr(v->term, TUI_PAIR_REF), "%s", v->g.body);
	}
	for (int i = 0; i < veh->wheel_count; i++) {
		int c = tui_map_x(veh->wheels[i].offset, lo, hi, pw) / 2;
		if (c >= 0 && c < l->plot_w)
			tui_put(v, l->train_y + 1, l->plot_x + c, 1, train, "%s", v->g.wheel);
	}
	char travel[32];
	snprintf(travel, sizeof travel, "travel %s", v->g.arrow);
	tui_plot_label(v, l->train_y, l->plot_w - 1, label, travel);
}

/* Sleepers and joints scrolling past, and the modulus k(x) under them. */
static void draw_track(tui_view *v, const tui_model *m, double lo, double hi)
{
	const tui_layout *l = &v->lay;
	const int pw = 2 * l->plot_w;
	const double lead = rw_fe_position(m->fe);
	/* sleepers closer than 3 dots would beat against the dot grid: then
	 * every n-th one, which still shows the track moving */
	const double px_m = (hi - lo) / (pw - 1);
	const double s =
	    m->track_def.sleeper_spacing * ceil(3.0 * px_m / m->track_def.sleeper_spacing);
	tui_canvas *c = &v->canvas;
	tui_canvas_clear(c, l->plot_w, 1);
	for (double x = ceil((lead + lo) / s) * s; x <= lead + hi; x += s) {
		int px = tui_map_x(x - lead, lo, hi, pw);
		tui_canvas_dot(c, px, 2, TUI_LAYER_MAIN);
		tui_canvas_dot(c, px, 3, TUI_LAYER_MAIN);
	}
	tui_blit(v, l->track_y, true);
	const int label = tui_attr(v->term, TUI_PAIR_LABEL);
	tui_put(v, l->track_y, 0, l->axis_w, label, "track");
	const rw_joints *j = &m->track_def.joints;
	if (j->spacing > 0.0)
		for (double x = j->offset + ceil((lead + lo - j->offset) / j->spacing) * j->spacing;
		     x <= lead + hi; x += j->spacing) {
			int col = tui_map_x(x - lead, lo, hi, pw) / 2;
			if (col >= 0 && col < l->plot_w)
				tui_put(v, l->track_y, l->plot_x + col, 1,
				        tui_attr(v->term, TUI_PAIR_MARK), "%s", v->g.joint);
		}
	/* k(x): a one-row line between the smallest and largest visible k */
	double kmin = HUGE_VAL, kmax = -HUGE_VAL;
	for (int px = 0; px < pw; px++) {
		double x = lead + lo + (hi - lo) * px / (pw - 1);
		v->k_x[px] = rw_track_modulus_at(&m->track, x);
		kmin = fmin(kmin, v->k_x[px]);
		kmax = fmax(kmax, v->k_x[px]);
	}
	tui_canvas_clear(c, l->plot_w, 1);
	bool flat = kmax - kmin < 1e-3 * kmax;
	int prev = -1;
	for (int px = 0; px < pw; px++) {
		int py = flat ? 2 : tui_map_y(v->k_x[px], kmin, kmax, 4, false);
		if (prev >= 0)
			tui_canvas_line(c, px - 1, prev, px, py, TUI_LAYER_MAIN);
		prev = py;
	}
	tui_blit(v, l->k_y, true);
	tui_put(v, l->k_y, 0, l->axis_w, label, "k(x)");
	char ks[64];
	if (flat)
		snprintf(ks, sizeof ks, " k %.0f MPa, uniform ", rw_pa_to_mpa(kmax));
	else
		snprintf(ks, sizeof ks, " k %.0f%s%.0f MPa ", rw_pa_to_mpa(kmin), v->g.dash,
		         rw_pa_to_mpa(kmax));
	tui_plot_label(v, l->k_y, l->plot_w - 1, label, ks);
}

void tui_plot_field(tui_view *v, const tui_model *m, double wall)
{
	const tui_layout *l = &v->lay;
	const int pw = 2 * l->plot_w, ph = 4 * l->chart_h;
	const double lead = rw_fe_position(m->fe);
	/* the stretch of track shown: where the response of the local beam is
	 * above 1 % of a wheel's, around the vehicle, inside the FE window */
	double ahead = 5.0, behind = 5.0;
	if (m->steady_ok)
		rw_steady_decay(&m->steady, 1e-2, &ahead, &behind);
	double from, to;
	rw_fe_extent(m->fe, &from, &to);
	double nlo = fmax(from, -(rw_loads_length(&m->veh) + behind + 1.0));
	double nhi = fmin(to, ahead + 1.0);
	scale_fit(&v->x_scale, nlo, nhi, wall);
	const double lo = v->x_scale.lo, hi = v->x_scale.hi;

	/* sample the FE field and the exact steady state at every dot column */
	double wmax = 0.0, wmin = 0.0;
	for (int px = 0; px < pw; px++) {
		double xi = lo + (hi - lo) * px / (pw - 1);
		rw_point p;
		rw_fe_eval(m->fe, lead + xi, &p);
		v->fe_w[px] = p.w;
		v->ref_w[px] = (double)NAN;
		if (m->steady_ok) {
			rw_steady_eval(&m->steady, &m->veh, xi, &p);
			v->ref_w[px] = p.w;
		}
		wmax = fmax(wmax, v->fe_w[px]);
		wmin = fmin(wmin, v->fe_w[px]);
	}
	/* the scale, mm: room for the deepest point above the bottom row and
	 * for the wave ahead above the zero line */
	const double rows = l->chart_h;
	double need = rw_m_to_mm(wmax) / (1.25 * (rows - 1.0) / rows - 0.25);
	double bottom = ticks_ceil_fine(fmax(need, 0.01));
	double top = -fmax(0.25 * bottom, ticks_ceil_fine(-rw_m_to_mm(wmin) * 1.2));
	scale_fit(&v->w_scale, top, bottom, wall);
	const double wlo = rw_mm_to_m(v->w_scale.lo), whi = rw_mm_to_m(v->w_scale.hi);

	tui_canvas *c = &v->canvas;
	tui_canvas_clear(c, l->plot_w, l->chart_h);
	tui_canvas_dotted_row(c, tui_map_y(0.0, wlo, whi, ph, true), TUI_LAYER_GRID);
	/* a sparse guide down from each wheel, so the lag behind it shows */
	for (int j = 0; j < m->veh.wheel_count; j++) {
		int wx = tui_map_x(m->veh.wheels[j].offset, lo, hi, pw);
		for (int y = 3; y<ph; y += ph> 64 ? 8 : 4)
			tui_canvas_dot(c, wx, y, TUI_LAYER_GRID);
	}
	int prev = -1;
	for (int px = 0; px < pw; px += 2) { /* the reference: every other dot, faint */
		if (isnan(v->ref_w[px]))
			continue;
		int py = tui_map_y(v->ref_w[px], wlo, whi, ph, true);
		tui_canvas_dot(c, px, py, TUI_LAYER_REF);
	}
	for (int px = 0; px < pw; px++) {
		int py = tui_map_y(v->fe_w[px], wlo, whi, ph, true);
		if (prev > -1e5 && px > 0)
			tui_canvas_line(c, px - 1, prev, px, py, TUI_LAYER_MAIN);
		prev = py;
	}
	/* the deepest point: a stem down to its label in the bottom row */
	const rw_metrics *mt = &m->metrics;
	int dpx = -1, upx = -1;
	if (m->metrics_ok) {
		dpx = tui_map_x(mt->max_deflection_xi, lo, hi, pw);
		int dpy = tui_map_y(mt->max_deflection, wlo, whi, ph, true);
		for (int y = dpy + 2; y < ph - 4; y += 2)
			tui_canvas_dot(c, dpx, y, TUI_LAYER_MARK);
		if (mt->max_uplift > 1e-7) {
			upx = tui_map_x(mt->max_uplift_xi, lo, hi, pw);
			int upy = tui_map_y(-mt->max_uplift, wlo, whi, ph, true);
			for (int y = 4; y < upy - 1; y += 2)
				tui_canvas_dot(c, upx, y, TUI_LAYER_MARK);
		}
	}
	tui_blit(v, l->chart_y, false);
	y_axis(v, l->chart_y, l->chart_h, v->w_scale.lo, v->w_scale.hi, true);

	char s[128];
	const int mark = tui_attr(v->term, TUI_PAIR_MARK);
	const bool wide = l->plot_w >= 110;
	if (dpx >= 0) {
		snprintf(s, sizeof s, "max %.3f mm, %.1f mm %s wheel %d",
		         rw_m_to_mm(mt->max_deflection), rw_m_to_mm(fabs(mt->lag)),
		         mt->lag >= 0.0 ? "behind" : "ahead of", mt->lag_wheel + 1);
		const int y = l->chart_y + l->chart_h - 1;
		if (!plot_marker(v, y, dpx / 2, mark, v->g.up, s, 0)) {
			snprintf(s, sizeof s, "max %.3f mm", rw_m_to_mm(mt->max_deflection));
			plot_marker(v, y, dpx / 2, mark, v->g.up, s, 0);
		}
	}
	/* The legend and the uplift's label share the top row: the first of
	 * (long legend, long label), (short, long), (short, short) that fits
	 * side by side, else the legend alone. */
	char legend[2][128], uplift[2][64];
	snprintf(legend[0], sizeof legend[0],
	         "%s%s FE time-domain, now  %s%s exact steady state, "
	         "uniform beam with the k and c under the leading wheel",
	         v->g.hline, v->g.hline, v->g.dot, v->g.dot);
	snprintf(legend[1], sizeof legend[1], "%s%s FE now  %s%s exact steady, uniform beam",
	         v->g.hline, v->g.hline, v->g.dot, v->g.dot);
	snprintf(uplift[0], sizeof uplift[0], "uplift ahead %.3f mm at %+.2f m",
	         rw_m_to_mm(mt->max_uplift), mt->max_uplift_xi);
	snprintf(uplift[1], sizeof uplift[1], "uplift %.3f mm", rw_m_to_mm(mt->max_uplift));
	static const int tries[3][2] = {{0, 0}, {1, 0}, {1, 1}};
	int shown = wide ? 0 : 1, i = wide ? 0 : 2;
	if (upx >= 0)
		for (; i < 3; i++) {
			const char *lg = legend[tries[i][0]];
			/* a blank between the legend and the label */
			if (plot_marker(v, l->chart_y, upx / 2, mark, v->g.down,
			                uplift[tries[i][1]], tui_text_width(lg) + 1)) {
				shown = tries[i][0];
				break;
			}
		}
	if (upx >= 0 && i == 3)
		shown = 1;
	tui_put(v, l->chart_y, l->plot_x, tui_text_width(legend[shown]),
	        tui_attr(v->term, TUI_PAIR_LABEL), "%s", legend[shown]);
	draw_train(v, m, lo, hi);
	draw_track(v, m, lo, hi);
	tui_x_axis(v, l->xaxis_y, lo, hi, 1.0, "xi, m");
}

/* The title row of a history chart. */
void tui_chart_title(const tui_view *v, int y, const char *text)
{
	const tui_layout *l = &v->lay;
	tui_put(v, y, l->plot_x - l->axis_w, l->axis_w + l->plot_w + 1,
	        tui_attr(v->term, TUI_PAIR_LABEL) | TUI_BOLD, " %s", text);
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
	double vmax = 0.0, ymax = 0.0;
	for (int i = 0; i < TUI_SERIES; i++) {
		const tui_series *s = &m->series[i];
		if (!s->used || (force && !s->config.coupled))
			continue;
		vmax = fmax(vmax, s->vmax);
		for (int b = 0; b < TUI_SPEED_BINS; b++) {
			const float *val = force ? s->force : s->fe;
			if (!isnan(val[b]))
				ymax = fmax(ymax, (double)val[b]);
			if (!force && i == m->series_now && !isnan(s->exact[b]))
				ymax = fmax(ymax, (double)s->exact[b]);
		}
	}
	double p0 = 0.0; /* the static wheel load: the force's reference */
	for (int j = 0; force && j < m->veh.wheel_count; j++)
		p0 = fmax(p0, m->wstate[j].static_load);
	ymax = fmax(ymax, p0);
	if (!(vmax > 0.0))
		vmax = tui_model_vmax(m);
	if (vtop > 0.0) /* beside the resonance chart: its speeds */
		vmax = vtop;
	const double unit = force ? 1e-3 : 1e3;
	scale_fit(scale, 0.0, ticks_ceil_fine(fmax(ymax * unit * 1.1, 0.1)), wall);
	const double yhi = scale->hi / unit;
	tui_canvas *c = &v->canvas;
	tui_canvas_clear(c, l->plot_w, rows);
	int vcr_px = tui_map_x(tui_model_vcr(m), 0.0, vmax, pw);
	for (int y = 0; y < ph; y += 2)
		tui_canvas_dot(c, vcr_px, y, TUI_LAYER_GRID);
	if (force && p0 > 0.0)
		for (int px = 0; px < pw; px += 2)
			tui_canvas_dot(c, px, tui_map_y(p0, 0.0, yhi, ph, false), TUI_LAYER_REF);
	for (int i = 0; i < TUI_SERIES; i++) {
		const tui_series *s = &m->series[i];
		if (!s->used || (force && !s->config.coupled))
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
	tui_blit(v, y0, false);
	y_axis(v, y0, rows, 0.0, scale->hi, false);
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
		if (!s->used || (force && !s->config.coupled))
			continue;
		int a = tui_attr(v->term, i == m->series_now ? TUI_PAIR_FE : TUI_PAIR_ALT);
		char lab[sizeof s->label + 10]; /* the label, " (now)" and two blanks */
		snprintf(lab, sizeof lab, " %s%s ", s->label, i == m->series_now ? " (now)" : "");
		tui_plot_label(v, y0 + row++, l->plot_w - 1, a, lab);
	}
	tui_x_axis(v, y0 + rows, 0.0, vmax, rw_ms_to_kmh(1.0), "km/h");
}

/* The scale of the samples of the ring after t0 (user units: val x unit),
 * with some room around them, into s. */
static void time_fit(tui_scale *s, const tui_model *m, const float *val, double t0, double unit,
                     double ref_lo, double ref_hi, double min_pad, double wall)
{
	double lo = ref_lo, hi = ref_hi;
	for (int k = 0; k < m->time_count; k++) {
		int i = (m->time_head - 1 - k + TUI_TIME_SAMPLES) % TUI_TIME_SAMPLES;
		if ((double)m->samp_t[i] < t0)
			break;
		lo = fmin(lo, (double)val[i] * unit);
		hi = fmax(hi, (double)val[i] * unit);
	}
	if (lo > hi) /* nothing recorded yet */
		lo = hi = 0.0;
	double pad = fmax(0.1 * (hi - lo), fmax(0.02 * fmax(fabs(lo), fabs(hi)), min_pad));
	double step = nice_step(hi - lo + 2.0 * pad, 4);
	scale_fit(s, floor((lo - pad) / step) * step, ceil((hi + pad) / step) * step, wall);
}

/* The samples after t0 as a line on the canvas, val x unit against the
 * scale lo..hi (top_is_lo: w downward). */
static void time_line(tui_view *v, const tui_model *m, const float *val, double t0, double unit,
                      double lo, double hi, bool top_is_lo, int layer)
{
	tui_canvas *c = &v->canvas;
	const int pw = tui_canvas_px_w(c), ph = tui_canvas_px_h(c);
	const double tnow = rw_fe_time(m->fe);
	int prev_x = -1, prev_y = 0;
	for (int k = m->time_count - 1; k >= 0; k--) { /* oldest first */
		int i = (m->time_head - 1 - k + TUI_TIME_SAMPLES) % TUI_TIME_SAMPLES;
		if ((double)m->samp_t[i] < t0)
			continue;
		int px = tui_map_x((double)m->samp_t[i], t0, tnow, pw);
		int py = tui_map_y((double)val[i] * unit, lo, hi, ph, top_is_lo);
		if (prev_x >= 0)
			tui_canvas_line(c, prev_x, prev_y, px, py, layer);
		else
			tui_canvas_dot(c, px, py, layer);
		prev_x = px;
		prev_y = py;
	}
}

/* w under the chosen wheel against simulated time; for the coupled
 * vehicle with that wheel's contact force over it (its own scale, at the
 * right) and the irregularity under it (rail + wheel) in a chart below. */
static void plot_time(tui_view *v, const tui_model *m, double wall)
{
	const tui_layout *l = &v->lay;
	const int pw = 2 * l->plot_w, ph = 4 * l->h2_h;
	const double tnow = rw_fe_time(m->fe), t0 = tnow - TUI_TIME_SPAN;
	rw_point ref = {0};
	const double off = m->veh.wheels[m->wheel].offset;
	double rlo = HUGE_VAL, rhi = -HUGE_VAL;
	if (m->steady_ok) {
		rw_steady_eval(&m->steady, &m->veh, off, &ref);
		rlo = rhi = rw_m_to_mm(ref.w);
	}
	/* around the data, so a joint or a transient shows; the axis says where */
	time_fit(&v->time_scale, m, m->samp_w, t0, 1e3, rlo, rhi, 0.01, wall);
	const double ylo = rw_mm_to_m(v->time_scale.lo), yhi = rw_mm_to_m(v->time_scale.hi);
	tui_canvas *c = &v->canvas;
	tui_canvas_clear(c, l->plot_w, l->h2_h);
	if (ylo < 0.0 && yhi > 0.0)
		tui_canvas_dotted_row(c, tui_map_y(0.0, ylo, yhi, ph, true), TUI_LAYER_GRID);
	if (m->steady_ok)
		for (int px = 0; px < pw; px += 2)
			tui_canvas_dot(c, px, tui_map_y(ref.w, ylo, yhi, ph, true), TUI_LAYER_REF);
	const bool coupled = m->coupled && l->h3_h > 0;
	if (coupled) { /* the force first, so that w stays on top */
		double p0 = rw_n_to_kn(m->wstate[m->wheel].static_load);
		time_fit(&v->force_scale, m, m->samp_f, t0, 1e-3, p0, p0, 0.5, wall);
		time_line(v, m, m->samp_f, t0, 1e-3, v->force_scale.lo, v->force_scale.hi, false,
		          TUI_LAYER_ALT);
	}
	time_line(v, m, m->samp_w, t0, 1.0, ylo, yhi, true, TUI_LAYER_MAIN);
	tui_blit(v, l->h2_y, false);
	y_axis(v, l->h2_y, l->h2_h, v->time_scale.lo, v->time_scale.hi, true);
	char t[240];
	char where[48];
	if (m->wheel == 0)
		snprintf(where, sizeof where, "the leading wheel");
	else
		snprintf(where, sizeof where, "wheel %d, %.2f m behind the lead", m->wheel + 1,
		         -off);
	if (coupled) {
		const int alt = tui_attr(v->term, TUI_PAIR_ALT);
		char f[48];
		snprintf(f, sizeof f, " F %.1f kN ", v->force_scale.hi);
		tui_plot_label(v, l->h2_y, l->plot_w - 1, alt, f);
		snprintf(f, sizeof f, " F %.1f kN ", v->force_scale.lo);
		tui_plot_label(v, l->h2_y + l->h2_h - 1, l->plot_w - 1, alt, f);
		snprintf(t, sizeof t,
		         "w, mm, under %s (w: wheel)  %s%s w  %s%s its contact force, kN (scale "
		         "at the right, up)  %s%s exact steady",
		         where, v->g.hline, v->g.hline, v->g.hline, v->g.hline, v->g.dot, v->g.dot);
	} else {
		snprintf(t, sizeof t,
		         "w, mm, under %s, last %.0f s (w: wheel)  %s%s FE  %s%s exact steady",
		         where, TUI_TIME_SPAN, v->g.hline, v->g.hline, v->g.dot, v->g.dot);
	}
	tui_chart_title(v, l->h2_y - 1, t);
	tui_x_axis(v, l->h2_y + l->h2_h, -TUI_TIME_SPAN, 0.0, 1.0, "t, s");
	if (!coupled)
		return;
	/* the irregularity under the wheel: r(x) + eta(s), mm, up = pressing */
	time_fit(&v->irr_scale, m, m->samp_r, t0, 1e3, 0.0, 0.0, 0.01, wall);
	tui_canvas_clear(c, l->plot_w, l->h3_h);
	const int ph3 = 4 * l->h3_h;
	if (v->irr_scale.lo < 0.0 && v->irr_scale.hi > 0.0)
		tui_canvas_dotted_row(c,
		                      tui_map_y(0.0, v->irr_scale.lo, v->irr_scale.hi, ph3, false),
		                      TUI_LAYER_GRID);
	time_line(v, m, m->samp_r, t0, 1e3, v->irr_scale.lo, v->irr_scale.hi, false,
	          TUI_LAYER_MAIN);
	tui_blit(v, l->h3_y, false);
	y_axis(v, l->h3_y, l->h3_h, v->irr_scale.lo, v->irr_scale.hi, false);
	snprintf(t, sizeof t,
	         "irregularity under it, mm: rail r(x) + wheel eta(s), + presses wheel and rail "
	         "together");
	tui_chart_title(v, l->h3_y - 1, t);
	tui_x_axis(v, l->h3_y + l->h3_h, -TUI_TIME_SPAN, 0.0, 1.0, "t, s");
}

void tui_plot_history(tui_view *v, const tui_model *m, double wall)
{
	tui_put(v, 1, 0, v->lay.cols, A_NORMAL, "%s", "");
	tui_plot_speed(v, m, wall, v->lay.h1_y, v->lay.h1_h, false, &v->hist_scale, 0.0);
	plot_time(v, m, wall);
}
