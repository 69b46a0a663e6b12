/* railwave explorer: the history view. Fig. 4 live (max deflection
 * against speed) above, and w(t) under the chosen wheel below; for the
 * coupled vehicle with its contact force and the irregularity under it. */
#include "tui/braille_chart.h"

#include "railwave/units.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>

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
	double step = tui_tick_step(hi - lo + 2.0 * pad, 4);
	tui_scale_fit(s, floor((lo - pad) / step) * step, ceil((hi + pad) / step) * step, wall);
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

/* The titles of w(t) and, coupled, the force's scale at the right. */
static void time_texts(tui_view *v, const tui_model *m, bool coupled)
{
	const tui_layout *l = &v->lay;
	char t[240];
	char where[48];
	if (m->wheel == 0)
		snprintf(where, sizeof where, "the leading wheel");
	else
		snprintf(where, sizeof where, "wheel %d, %.2f m behind the lead", m->wheel + 1,
		         -m->veh.wheels[m->wheel].offset);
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
}

/* w under the chosen wheel against simulated time since t0; coupled (the
 * coupled vehicle with room for its third chart) with that wheel's contact
 * force over it, on its own scale at the right. */
static void plot_time(tui_view *v, const tui_model *m, double t0, bool coupled, double wall)
{
	const tui_layout *l = &v->lay;
	const int pw = 2 * l->plot_w, ph = 4 * l->h2_h;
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
	if (coupled) { /* the force first, so that w stays on top */
		double p0 = rw_n_to_kn(m->wstate[m->wheel].static_load);
		time_fit(&v->force_scale, m, m->samp_f, t0, 1e-3, p0, p0, 0.5, wall);
		time_line(v, m, m->samp_f, t0, 1e-3, v->force_scale.lo, v->force_scale.hi, false,
		          TUI_LAYER_ALT);
	}
	time_line(v, m, m->samp_w, t0, 1.0, ylo, yhi, true, TUI_LAYER_MAIN);
	tui_blit(v, l->h2_y, false);
	tui_y_axis(v, l->h2_y, l->h2_h, v->time_scale.lo, v->time_scale.hi, true);
	time_texts(v, m, coupled);
}

/* The coupled vehicle's third chart: the irregularity under the chosen
 * wheel since t0, r(x) + eta(s), mm, up = pressing. */
static void plot_irregularity(tui_view *v, const tui_model *m, double t0, double wall)
{
	const tui_layout *l = &v->lay;
	tui_canvas *c = &v->canvas;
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
	tui_y_axis(v, l->h3_y, l->h3_h, v->irr_scale.lo, v->irr_scale.hi, false);
	tui_chart_title(v, l->h3_y - 1,
	                "irregularity under it, mm: rail r(x) + wheel eta(s), + presses wheel and "
	                "rail together");
	tui_x_axis(v, l->h3_y + l->h3_h, -TUI_TIME_SPAN, 0.0, 1.0, "t, s");
}

void tui_plot_history(tui_view *v, const tui_model *m, double wall)
{
	tui_put(v, 1, 0, v->lay.cols, A_NORMAL, "%s", "");
	tui_plot_speed(v, m, wall, v->lay.h1_y, v->lay.h1_h, false, &v->hist_scale, 0.0);
	const double t0 = rw_fe_time(m->fe) - TUI_TIME_SPAN;
	const bool coupled = m->coupled && v->lay.h3_h > 0;
	plot_time(v, m, t0, coupled, wall);
	if (coupled)
		plot_irregularity(v, m, t0, wall);
}
