/* railwave explorer: the resonance view, `railwave modes` as a picture
 * (the one analysis of both: analysis/resonance.h). The excitation
 * frequencies of the run against speed, the vehicle's modes on rigid track
 * and P2 as bands, the current speed as a cursor, the coincidences marked;
 * beside it Fig. 4 live over the same speeds. */
#include "tui/braille_chart.h"

#include "analysis/resonance.h"

#include "railwave/units.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* A log frequency axis, lo..hi Hz over rows cells: 1, 2, 5 x 10^n. */
#define RES_F_LO 0.5
#define RES_F_HI 500.0

static int map_log(double f, int px_h)
{
	return tui_map_y(log10(f), log10(RES_F_LO), log10(RES_F_HI), px_h, false);
}

static void log_axis(const tui_view *v, int y0, int rows)
{
	const int w = v->lay.axis_w, label = tui_attr(v->term, TUI_PAIR_LABEL);
	const int x0 = v->lay.plot_x - w;
	for (int r = 0; r < rows; r++)
		tui_put(v, y0 + r, x0, w, A_NORMAL, "%s", "");
	int last = -2;
	for (double dec = 0.1; dec < RES_F_HI * 1.001; dec *= 10.0)
		for (int k = 0; k < 3; k++) {
			double f = dec * (k == 0 ? 1.0 : k == 1 ? 2.0 : 5.0);
			if (f < RES_F_LO * 0.999 || f > RES_F_HI * 1.001)
				continue;
			int r = map_log(f, 4 * rows) / 4;
			if (r < 0 || r >= rows || r == last || (k > 0 && rows < 12))
				continue;
			last = r;
			tui_put(v, y0 + r, x0, w - 1, label, "%*g", w - 1, f);
			tui_put(v, y0 + r, x0 + w - 1, 1, label, "%s", v->g.tick);
		}
}

/* The periodic excitations of the explorer's run (analysis/resonance.h),
 * as wavelengths (m): the wheel harmonics k = 1..TUI_MODES_HARMONICS and a
 * live one above them, joint passing (when there are joints), sleeper
 * passing. */
typedef struct res_line {
	double wavelength;
	char name[16];
	bool live; /* what this run has: the harmonic set, the joints */
} res_line;

static int res_lines(const tui_model *m, res_line *out)
{
	resonance_excitation x[RESONANCE_MAX_EXCITATIONS];
	/* the wheel's radius comes with its masses: without them, no harmonics */
	const double radius = m->modes.ok ? m->modes.radius : 0.0;
	const int n = resonance_excitations(
	    radius, TUI_MODES_HARMONICS, m->irr.harmonic ? m->irr.order : 0,
	    m->joints ? m->track_def.joints.spacing : 0.0, m->track_def.sleeper_spacing, NULL, x);
	for (int i = 0; i < n; i++) {
		out[i].wavelength = x[i].wavelength;
		out[i].live = true;
		if (x[i].kind == RESONANCE_HARMONIC) {
			snprintf(out[i].name, sizeof out[i].name, "k%d", x[i].order);
			out[i].live = m->coupled && m->irr.harmonic && m->irr.order == x[i].order;
		} else {
			snprintf(out[i].name, sizeof out[i].name, "%s",
			         x[i].kind == RESONANCE_JOINTS ? "joints" : "sleepers");
		}
	}
	return n;
}

/* What an excitation can meet: the body and bogie modes, one per
 * frequency, and P2 (analysis/resonance.h). */
typedef struct res_target {
	double f, zeta; /* Hz; zeta 0: P2, no damping of its own here */
	char name[48];
	int count;
} res_target;

static int res_targets(const tui_model *m, res_target *out, int cap)
{
	resonance_group g[RW_MAX_VEHICLE_DOFS];
	const int ng = m->modes.ok ? resonance_groups(m->modes.mode, m->modes.count, g) : 0;
	int n = 0;
	for (int i = 0; i < ng && n < cap - 1; i++) {
		const rw_mode *md = &m->modes.mode[g[i].first];
		out[n].f = md->frequency;
		out[n].zeta = md->damping_ratio;
		out[n].count = g[i].last - g[i].first + 1;
		snprintf(out[n].name, sizeof out[0].name, "%s", md->name);
		/* identical parts: "body 1 pitch" stands for "bodies pitch" */
		char part[16];
		int num, len;
		if (out[n].count > 1 && sscanf(md->name, "%15[a-z] %d %n", part, &num, &len) == 2)
			snprintf(out[n].name, sizeof out[0].name, "%s %.40s",
			         strcmp(part, "body") == 0 ? "bodies" : "bogies", md->name + len);
		n++;
	}
	if (m->modes.ok && n < cap) {
		out[n].f = m->modes.p2;
		out[n].zeta = 0.0;
		out[n].count = 1;
		snprintf(out[n++].name, sizeof out[0].name, "P2");
	}
	return n;
}

/* The speed range of the chart, m/s: to 160 km/h, or past the set speed
 * in steps of 50 km/h so that it does not move with every key. */
static double res_vmax(const tui_model *m)
{
	/* (less a hair: 120 km/h is 33.33 m/s and back 120.0000001) */
	double kmh = fmax(160.0, 50.0 * ceil(1.25 * rw_ms_to_kmh(m->target) / 50.0 - 1e-6));
	return fmin(rw_kmh_to_ms(kmh), tui_model_vmax(m));
}

/* What the chart draws, worked out once a frame. */
typedef struct res_chart {
	res_line lines[RESONANCE_MAX_EXCITATIONS];
	int nl;
	res_target tg[RW_MAX_VEHICLE_DOFS + 1];
	int nt;
	double vmax, vnow; /* m/s: the speed axis' end, the current speed */
	int pw, ph;        /* the canvas, in dots */
	int best[3];       /* the nearest coincidences, e * (RW_MAX_VEHICLE_DOFS + 1) + i */
} res_chart;

/* The modes as bands of their half-power width f (1 -/+ zeta) and P2 as a
 * line. */
static void res_draw_targets(tui_canvas *c, const res_chart *r)
{
	for (int i = 0; i < r->nt; i++) {
		const res_target *t = &r->tg[i];
		int y = map_log(t->f, r->ph);
		if (t->zeta > 0.0) {
			int y1 = map_log(t->f * (1.0 + t->zeta), r->ph);
			int y2 = map_log(fmax(t->f * (1.0 - t->zeta), RES_F_LO), r->ph);
			for (int yy = y1; yy <= y2; yy += 2)
				for (int px = yy % 4 * 2; px < r->pw; px += 16)
					tui_canvas_dot(c, px, yy, TUI_LAYER_GRID);
		}
		tui_canvas_dotted_row(c, y, t->zeta > 0.0 ? TUI_LAYER_REF : TUI_LAYER_MARK);
	}
}

/* One line per excitation, f = v / wavelength. */
static void res_draw_lines(tui_canvas *c, const res_chart *r)
{
	for (int e = 0; e < r->nl; e++) {
		int prev = 0;
		for (int px = 0; px < r->pw; px++) {
			double sp = r->vmax * px / (r->pw - 1);
			double f = fmax(sp / r->lines[e].wavelength, RES_F_LO * 0.5);
			int py = map_log(f, r->ph);
			if (px > 0)
				tui_canvas_line(c, px - 1, prev, px, py,
				                r->lines[e].live ? TUI_LAYER_MAIN : TUI_LAYER_ALT);
			prev = py;
		}
	}
}

/* The coincidences: a small cross where a line meets a mode or P2, and the
 * three nearest the current speed kept. */
static void res_draw_hits(tui_canvas *c, res_chart *r)
{
	double best_d[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
	for (int b = 0; b < 3; b++)
		r->best[b] = -1;
	for (int e = 0; e < r->nl; e++)
		for (int i = 0; i < r->nt; i++) {
			double sp = r->tg[i].f * r->lines[e].wavelength;
			if (!(sp > 0.0 && sp <= r->vmax))
				continue;
			int px = tui_map_x(sp, 0.0, r->vmax, r->pw),
			    py = map_log(r->tg[i].f, r->ph);
			tui_canvas_line(c, px - 1, py - 1, px + 1, py + 1, TUI_LAYER_MARK);
			tui_canvas_line(c, px - 1, py + 1, px + 1, py - 1, TUI_LAYER_MARK);
			double d = fabs(sp - r->vnow);
			for (int b = 0; b < 3; b++)
				if (d < best_d[b]) {
					for (int k = 2; k > b; k--) {
						best_d[k] = best_d[k - 1];
						r->best[k] = r->best[k - 1];
					}
					best_d[b] = d;
					r->best[b] = e * (RW_MAX_VEHICLE_DOFS + 1) + i;
					break;
				}
		}
}

/* The cursor's label above the chart, its glyph in the cursor's column
 * (cur, in dots). */
static void res_label_cursor(tui_view *v, const res_chart *r, int cur)
{
	const tui_layout *l = &v->lay;
	const int mark = tui_attr(v->term, TUI_PAIR_MARK);
	tui_put(v, l->res_y - 1, l->plot_x - l->axis_w, l->axis_w + l->plot_w + 1, A_NORMAL, "%s",
	        "");
	char s[160];
	snprintf(s, sizeof s, "%.0f km/h", rw_ms_to_kmh(r->vnow));
	const int col = cur / 2, n = tui_text_width(s);
	if (col >= 0 && col < l->plot_w) {
		tui_put(v, l->res_y - 1, l->plot_x + col, 1, mark, "%s", v->g.down);
		if (col + 2 + n <= l->plot_w)
			tui_put(v, l->res_y - 1, l->plot_x + col + 2, n, mark, "%s", s);
		else if (col - 1 - n >= 0)
			tui_put(v, l->res_y - 1, l->plot_x + col - 1 - n, n, mark, "%s", s);
	}
}

/* The modes' names at the left (one a row), the lines' at their top end. */
static void res_label_names(tui_view *v, const res_chart *r)
{
	const tui_layout *l = &v->lay;
	const int mark = tui_attr(v->term, TUI_PAIR_MARK);
	const int label = tui_attr(v->term, TUI_PAIR_LABEL);
	char s[160];
	int used_row = -1;
	for (int i = r->nt - 1; i >= 0; i--) { /* P2 first */
		const res_target *t = &r->tg[i];
		int row = map_log(t->f, r->ph) / 4;
		if (row < 0 || row >= l->res_h || row == used_row)
			continue;
		used_row = row;
		if (t->count > 1)
			snprintf(s, sizeof s, " %s (x%d) %.1f Hz ", t->name, t->count, t->f);
		else
			snprintf(s, sizeof s, " %s %.1f Hz ", t->name, t->f);
		tui_plot_label(v, l->res_y + row, 0, t->zeta > 0.0 ? label : mark, s);
	}
	for (int e = 0; e < r->nl; e++) {
		const res_line *x = &r->lines[e];
		if (e >= 3 && e < TUI_MODES_HARMONICS - 1 && !x->live)
			continue; /* k1-k3, k10 and the live ones: enough to read the fan */
		double ftop = r->vmax / x->wavelength; /* at the right edge */
		int row, colx;
		if (ftop > RES_F_HI) { /* leaves through the top */
			row = 0;
			colx = tui_map_x(RES_F_HI * x->wavelength, 0.0, r->vmax, r->pw) / 2;
		} else {
			row = map_log(ftop, r->ph) / 4;
			colx = l->plot_w - 1;
		}
		tui_plot_label(v, l->res_y + row, colx,
		               tui_attr(v->term, x->live ? TUI_PAIR_FE : TUI_PAIR_ALT), x->name);
	}
}

/* The nearest coincidences in the bottom row, why there are no modes, the
 * title and the speed axis. */
static void res_label_rest(tui_view *v, const tui_model *m, const res_chart *r)
{
	const tui_layout *l = &v->lay;
	const int mark = tui_attr(v->term, TUI_PAIR_MARK);
	char s[160];
	int len = snprintf(s, sizeof s, " nearest coincidences:");
	for (int b = 0; b < 3 && r->best[b] >= 0 && len > 0 && (size_t)len < sizeof s; b++) {
		int e = r->best[b] / (RW_MAX_VEHICLE_DOFS + 1),
		    i = r->best[b] % (RW_MAX_VEHICLE_DOFS + 1);
		len += snprintf(s + len, sizeof s - (size_t)len, "%s %s %s %s at %.0f km/h",
		                b ? "," : "", r->lines[e].name, v->g.times, r->tg[i].name,
		                rw_ms_to_kmh(r->tg[i].f * r->lines[e].wavelength));
	}
	if (r->best[0] < 0)
		snprintf(s, sizeof s, " no coincidence below %.0f km/h", rw_ms_to_kmh(r->vmax));
	tui_plot_label(v, l->res_y + l->res_h - 1, 0, mark, s);
	if (!m->modes.ok) {
		snprintf(s, sizeof s, " no modes: %.120s ", m->modes.why);
		tui_plot_label(v, l->res_y + l->res_h / 2, 0, tui_attr(v->term, TUI_PAIR_WARN), s);
	}
	snprintf(s, sizeof s,
	         "Resonance: excitation frequency, Hz, vs speed  %s%s k v/2%sR, joints, sleepers  "
	         "%s%s modes (rigid track), P2",
	         v->g.hline, v->g.hline, v->term->utf8 ? "π" : "pi", v->g.dot, v->g.dot);
	tui_chart_title(v, l->res_y - 2, s);
	tui_x_axis(v, l->res_y + l->res_h, 0.0, r->vmax, rw_ms_to_kmh(1.0), "km/h");
}

/* The `modes` table as a picture: excitation frequency against speed (one
 * line per excitation, f = v / wavelength), the modes as bands and P2 as
 * a line, the current speed as a cursor, the coincidences marked and the
 * nearest ones listed. */
static void plot_modes(tui_view *v, const tui_model *m)
{
	const tui_layout *l = &v->lay;
	res_chart r;
	r.pw = 2 * l->plot_w;
	r.ph = 4 * l->res_h;
	r.vmax = res_vmax(m);
	r.vnow = rw_fe_speed(m->fe);
	r.nl = res_lines(m, r.lines);
	r.nt = res_targets(m, r.tg, RW_MAX_VEHICLE_DOFS + 1);
	tui_canvas *c = &v->canvas;
	tui_canvas_clear(c, l->plot_w, l->res_h);
	res_draw_targets(c, &r);
	res_draw_lines(c, &r);
	res_draw_hits(c, &r);
	/* the cursor: the current speed */
	const int cur = tui_map_x(r.vnow, 0.0, r.vmax, r.pw);
	for (int y = 0; y < r.ph; y += 2)
		tui_canvas_dot(c, cur, y, TUI_LAYER_MARK);
	tui_blit(v, l->res_y, false);
	log_axis(v, l->res_y, l->res_h);
	res_label_cursor(v, &r, cur);
	res_label_names(v, &r);
	res_label_rest(v, m, &r);
}

void tui_plot_resonance(tui_view *v, const tui_model *m, double wall)
{
	tui_layout *l = &v->lay;
	const int px = l->plot_x, pw = l->plot_w;
	l->plot_x = l->res_x;
	l->plot_w = l->res_w;
	plot_modes(v, m);
	if (l->fig_w >= 20) {
		l->plot_x = l->fig_x;
		l->plot_w = l->fig_w;
		tui_plot_speed(v, m, wall, l->f1_y, l->f1_h, true, &v->fig_scale, res_vmax(m));
		tui_plot_speed(v, m, wall, l->f2_y, l->f2_h, false, &v->hist_scale, res_vmax(m));
	}
	l->plot_x = px;
	l->plot_w = pw;
}
