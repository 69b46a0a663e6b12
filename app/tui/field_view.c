/* railwave explorer: the field view. The deflection field under the
 * vehicle with the exact steady state faint behind it, the train above and
 * the track and its modulus k(x) below. Everything plotted comes from the
 * model; here it is only mapped to cells. */
#include "tui/braille_chart.h"
#include "ticks.h"

#include "railwave/units.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>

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

/* The stretch of track shown, m from the leading wheel: where the response
 * of the local beam is above 1 % of a wheel's, around the vehicle, inside
 * the FE window; into v->x_scale. */
static void field_range(tui_view *v, const tui_model *m, double wall)
{
	double ahead = 5.0, behind = 5.0;
	if (m->steady_ok)
		rw_steady_decay(&m->steady, 1e-2, &ahead, &behind);
	double from, to;
	rw_fe_extent(m->fe, &from, &to);
	double nlo = fmax(from, -(rw_loads_length(&m->veh) + behind + 1.0));
	double nhi = fmin(to, ahead + 1.0);
	tui_scale_fit(&v->x_scale, nlo, nhi, wall);
}

/* The FE field and the exact steady state at every dot column over lo..hi,
 * and the deflection's scale (v->w_scale, mm) that fits them: room for the
 * deepest point above the bottom row and for the wave ahead above the zero
 * line. */
static void field_sample(tui_view *v, const tui_model *m, double lo, double hi, double wall)
{
	const int pw = 2 * v->lay.plot_w;
	const double lead = rw_fe_position(m->fe);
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
	const double rows = v->lay.chart_h;
	double need = rw_m_to_mm(wmax) / (1.25 * (rows - 1.0) / rows - 0.25);
	double bottom = ticks_ceil_fine(fmax(need, 0.01));
	double top = -fmax(0.25 * bottom, ticks_ceil_fine(-rw_m_to_mm(wmin) * 1.2));
	tui_scale_fit(&v->w_scale, top, bottom, wall);
}

/* The samples on the canvas, under the wheels' guides, with stems to the
 * deepest point and up to the highest uplift; *dpx and *upx: their dot
 * columns (-1: none). */
static void field_curves(tui_view *v, const tui_model *m, double lo, double hi, int *dpx, int *upx)
{
	const tui_layout *l = &v->lay;
	const int pw = 2 * l->plot_w, ph = 4 * l->chart_h;
	const double wlo = rw_mm_to_m(v->w_scale.lo), whi = rw_mm_to_m(v->w_scale.hi);
	tui_canvas *c = &v->canvas;
	tui_canvas_clear(c, l->plot_w, l->chart_h);
	tui_canvas_dotted_row(c, tui_map_y(0.0, wlo, whi, ph, true), TUI_LAYER_GRID);
	/* a sparse guide down from each wheel, so the lag behind it shows */
	for (int j = 0; j < m->veh.wheel_count; j++) {
		int wx = tui_map_x(m->veh.wheels[j].offset, lo, hi, pw);
		for (int y = 3; y < ph; y += (ph > 64 ? 8 : 4))
			tui_canvas_dot(c, wx, y, TUI_LAYER_GRID);
	}
	for (int px = 0; px < pw; px += 2) { /* the reference: every other dot, faint */
		if (isnan(v->ref_w[px]))
			continue;
		int py = tui_map_y(v->ref_w[px], wlo, whi, ph, true);
		tui_canvas_dot(c, px, py, TUI_LAYER_REF);
	}
	int prev = -1;
	for (int px = 0; px < pw; px++) {
		int py = tui_map_y(v->fe_w[px], wlo, whi, ph, true);
		if (prev > -1e5 && px > 0)
			tui_canvas_line(c, px - 1, prev, px, py, TUI_LAYER_MAIN);
		prev = py;
	}
	/* the deepest point: a stem down to its label in the bottom row */
	const rw_metrics *mt = &m->metrics;
	*dpx = *upx = -1;
	if (!m->metrics_ok)
		return;
	*dpx = tui_map_x(mt->max_deflection_xi, lo, hi, pw);
	int dpy = tui_map_y(mt->max_deflection, wlo, whi, ph, true);
	for (int y = dpy + 2; y < ph - 4; y += 2)
		tui_canvas_dot(c, *dpx, y, TUI_LAYER_MARK);
	if (mt->max_uplift > 1e-7) {
		*upx = tui_map_x(mt->max_uplift_xi, lo, hi, pw);
		int upy = tui_map_y(-mt->max_uplift, wlo, whi, ph, true);
		for (int y = 4; y < upy - 1; y += 2)
			tui_canvas_dot(c, *upx, y, TUI_LAYER_MARK);
	}
}

/* The deepest point's label in the bottom row; the legend and the uplift's
 * label in the top row (dpx, upx: their dot columns, -1: none). */
static void field_labels(tui_view *v, const tui_model *m, int dpx, int upx)
{
	const tui_layout *l = &v->lay;
	const rw_metrics *mt = &m->metrics;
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
}

void tui_plot_field(tui_view *v, const tui_model *m, double wall)
{
	const tui_layout *l = &v->lay;
	field_range(v, m, wall);
	const double lo = v->x_scale.lo, hi = v->x_scale.hi;
	field_sample(v, m, lo, hi, wall);
	int dpx, upx;
	field_curves(v, m, lo, hi, &dpx, &upx);
	tui_blit(v, l->chart_y, false);
	tui_y_axis(v, l->chart_y, l->chart_h, v->w_scale.lo, v->w_scale.hi, true);
	field_labels(v, m, dpx, upx);
	draw_train(v, m, lo, hi);
	draw_track(v, m, lo, hi);
	tui_x_axis(v, l->xaxis_y, lo, hi, 1.0, "xi, m");
}
