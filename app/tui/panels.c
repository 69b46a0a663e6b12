/* railwave explorer: the panels under the charts (the inputs, the
 * metrics against the exact steady state, the coupled vehicle's wheels,
 * bodies and bogies, the model and track) and the status line that stands
 * for them on a short terminal. */
#include "tui/view.h"

#include "railwave/units.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* One "Label  value" line of a panel. */
static void panel_line(tui_view *v, int y, int x, int w, const char *label, const char *value)
{
	int lw = (int)strlen(label) > 11 ? 16 : 13;
	lw = lw < w ? lw : w;
	tui_put(v, y, x, lw, tui_attr(v->term, TUI_PAIR_LABEL), " %s", label);
	tui_put(v, y, x + lw, w - lw, A_NORMAL, "%s", value);
}

/* One line of the inputs panel; the lower its rank, the sooner it gives
 * way on a short terminal. */
typedef struct input_line {
	const char *label;
	char value[96];
	int rank;
} input_line;

/* The coupled vehicle's inputs: what each irregularity is set to, said
 * "(m)" under constant loads, which do not feel them. */
static int coupled_inputs(const tui_model *m, const tui_glyphs *g, input_line *in)
{
	const tui_irregular *r = &m->irr;
	const char *later = m->coupled ? "" : " (m)";
	int n = 0;
	in[n] = (input_line){"Harmonic", "", 5};
	if (r->harmonic)
		snprintf(in[n].value, sizeof in[n].value, "k %d, %.2f mm%s", r->order,
		         r->amplitude_mm, later);
	else
		snprintf(in[n].value, sizeof in[n].value, "off (k %d, %.2f mm)", r->order,
		         r->amplitude_mm);
	n++;
	in[n] = (input_line){"Wheel flat", "", 5};
	if (r->flat)
		snprintf(in[n].value, sizeof in[n].value, "%.0f mm, leading wheel%s", r->flat_mm,
		         later);
	else
		snprintf(in[n].value, sizeof in[n].value, "off (%.0f mm)", r->flat_mm);
	n++;
	in[n] = (input_line){"Joint dip", "", 5};
	if (r->dip_mrad > 0.0)
		snprintf(in[n].value, sizeof in[n].value, "%.0f mrad%s%s", r->dip_mrad,
		         m->joints ? "" : ", no joints (j)", later);
	else
		snprintf(in[n].value, sizeof in[n].value, "off");
	n++;
	in[n] = (input_line){"Track class", "", 5};
	if (r->fra)
		snprintf(in[n].value, sizeof in[n].value, "FRA class %d, seed %d%s", r->fra,
		         TUI_FRA_SEED, later);
	else
		snprintf(in[n].value, sizeof in[n].value, "smooth");
	n++;
	in[n] = (input_line){"Support", "", 5};
	const rw_support *s = &m->track_def.support;
	if (m->support == RW_SUPPORT_HARDENING)
		snprintf(in[n].value, sizeof in[n].value, "hardening, k0 %.1f%sk at %.0f mm",
		         rw_pa_to_mpa(s->k0), g->arrow, rw_m_to_mm(s->w0));
	else
		snprintf(in[n].value, sizeof in[n].value, "%s",
		         m->support == RW_SUPPORT_TENSIONLESS ? "tensionless" : "linear");
	n++;
	return n;
}

static void draw_inputs(tui_view *v, const tui_model *m, const tui_ui *ui)
{
	const tui_layout *l = &v->lay;
	const int x = l->in_x, w = l->in_w, y = l->panel_y;
	const tui_glyphs *g = &v->g;
	input_line in[16];
	int n = 0;
	tui_put(v, y, x, w, tui_attr(v->term, TUI_PAIR_BAR), " Inputs");
	in[n] = (input_line){"Vehicle", "", 9};
	snprintf(in[n++].value, sizeof in[0].value, "%s  (%d wheels, %.1f m)",
	         m->vehicle_names[m->vehicle], m->veh.wheel_count, rw_loads_length(&m->veh));
	in[n] = (input_line){"Model", "", m->coupled ? 8 : 1};
	snprintf(in[n++].value, sizeof in[0].value, "%s",
	         m->coupled ? "coupled vehicle, Hertz" : "constant loads");
	in[n] = (input_line){"Axle load", "", 4};
	snprintf(in[n++].value, sizeof in[0].value, "%.0f kN", rw_n_to_kn(m->axle_load));
	in[n] = (input_line){"Speed", "", 9};
	double now = rw_ms_to_kmh(rw_fe_speed(m->fe)), set = rw_ms_to_kmh(m->target);
	if (fabs(now - set) > 0.05)
		snprintf(in[n++].value, sizeof in[0].value, "%.0f km/h  now %.1f", set, now);
	else
		snprintf(in[n++].value, sizeof in[0].value, "%.0f km/h  reached", set);
	in[n] = (input_line){"Season", "", 4};
	snprintf(in[n++].value, sizeof in[0].value, "%s, k %.0f MPa", tui_season_name(m->season),
	         rw_pa_to_mpa(m->track_def.modulus));
	in[n] = (input_line){"Damping", "", 3};
	rw_beam nb = {m->track_def.rail.ei, m->track_def.rail.mass + m->track_def.added_mass,
	              m->track_def.modulus, m->track_def.damping};
	snprintf(in[n++].value, sizeof in[0].value, "%.0f %s  %s %.3f",
	         rw_ns_to_kns(m->track_def.damping), g->kns, g->zeta,
	         nb.damping / rw_beam_critical_damping(&nb));
	in[n] = (input_line){"Joints", "", 3};
	if (m->joints)
		snprintf(in[n++].value, sizeof in[0].value, "on, every %.1f m",
		         m->track_def.joints.spacing);
	else
		snprintf(in[n++].value, sizeof in[0].value, "off (welded)");
	in[n] = (input_line){"Random k", "", 3};
	if (m->random)
		snprintf(in[n++].value, sizeof in[0].value, "on, %.0f%s%.0f MPa",
		         rw_pa_to_mpa(m->track_def.random.lo), g->dash,
		         rw_pa_to_mpa(m->track_def.random.hi));
	else
		snprintf(in[n++].value, sizeof in[0].value, "off");
	/* the coupled inputs matter under constant loads only if there is room */
	int extra = coupled_inputs(m, g, in + n);
	for (int i = 0; i < extra; i++)
		in[n + i].rank = m->coupled ? 6 : 1;
	n += extra;
	in[n] = (input_line){"Simulation", "", 2};
	snprintf(in[n++].value, sizeof in[0].value, "%s, rate %g%s",
	         ui->clock.paused ? "PAUSED" : "running", ui->clock.rate, g->times);
	/* as many as fit, the highest ranks, in their order */
	const int rows = l->panel_h - 1;
	int cut = 0; /* lines of rank <= cut give way */
	for (;;) {
		int kept = 0;
		for (int i = 0; i < n; i++)
			kept += in[i].rank > cut;
		if (kept <= rows)
			break;
		cut++;
	}
	int row = 1;
	for (int i = 0; i < n && row <= rows; i++)
		if (in[i].rank > cut)
			panel_line(v, y + row++, x, w, in[i].label, in[i].value);
	for (; row <= rows; row++)
		tui_put(v, y + row, x, w, A_NORMAL, "%s", "");
}

/* One metric: the live FE value and the exact steady one. */
static void metric_line(tui_view *v, int y, const char *label, const char *unit, int prec,
                        double fe, bool fe_ok, double exact, bool exact_ok)
{
	const tui_layout *l = &v->lay;
	char s[96];
	char a[32] = "-", b[32] = "-";
	if (fe_ok)
		snprintf(a, sizeof a, "%.*f", prec, fe);
	if (exact_ok)
		snprintf(b, sizeof b, "%.*f", prec, exact);
	snprintf(s, sizeof s, "%9s %-5s %9s", a, unit, b);
	int lw = 17;
	tui_put(v, y, l->met_x, lw, tui_attr(v->term, TUI_PAIR_LABEL), " %s", label);
	tui_put(v, y, l->met_x + lw, l->met_w - lw, A_NORMAL, "%s", s);
}

static void draw_metrics(tui_view *v, const tui_model *m)
{
	const tui_layout *l = &v->lay;
	const int y = l->panel_y;
	const rw_metrics *f = &m->metrics, *e = &m->steady_metrics;
	const bool fo = m->metrics_ok, eo = m->steady_ok;
	tui_put(v, y, l->met_x, l->met_w, tui_attr(v->term, TUI_PAIR_BAR), "%-17s%9s %-5s %9s",
	        " Metrics", "FE now", "", "exact");
	metric_line(v, y + 1, "Max deflection", "mm", 3, rw_m_to_mm(f->max_deflection), fo,
	            rw_m_to_mm(e->max_deflection), eo);
	metric_line(v, y + 2, "Uplift ahead", "mm", 3, rw_m_to_mm(f->max_uplift), fo,
	            rw_m_to_mm(e->max_uplift), eo);
	metric_line(v, y + 3, "Lag, + behind", "mm", 1, rw_m_to_mm(f->lag), fo, rw_m_to_mm(e->lag),
	            eo);
	metric_line(v, y + 4, "Track involved", "m", 2, f->involved_length, fo, e->involved_length,
	            eo);
	metric_line(v, y + 5, "Max moment", v->g.knm, 1, rw_nm_to_knm(f->max_moment), fo,
	            rw_nm_to_knm(e->max_moment), eo);
	metric_line(v, y + 6, "Foot stress", "MPa", 1, rw_pa_to_mpa(f->max_foot_stress), fo,
	            rw_pa_to_mpa(e->max_foot_stress), eo);
	metric_line(v, y + 7, "Critical speed", "km/h", 0, rw_ms_to_kmh(f->critical_speed), fo,
	            rw_ms_to_kmh(e->critical_speed), eo);
	metric_line(v, y + 8, "v / v_cr", "", 3, f->speed_ratio, fo, e->speed_ratio, eo);
	if (l->panel_h < TUI_TALL_PANEL)
		return;
	/* a tall panel: the coupled vehicle's extremes below */
	for (int r = 9; r < l->panel_h; r++)
		tui_put(v, y + r, l->met_x, l->met_w, A_NORMAL, "%s", "");
	if (!m->coupled)
		return;
	double fmax = 0.0, fnow = 0.0;
	int off = 0, off_since = 0;
	for (int j = 0; j < m->veh.wheel_count; j++) {
		fmax = fmax > m->force_max[j] ? fmax : m->force_max[j];
		fnow = fnow > m->wstate[j].force ? fnow : m->wstate[j].force;
		off += !(m->wstate[j].force > 0.0);
		off_since += m->lost_since[j];
	}
	tui_put(v, y + 9, l->met_x, l->met_w, tui_attr(v->term, TUI_PAIR_BAR), "%-17s%9s %-5s %9s",
	        " Coupled vehicle", "now", "", "max");
	metric_line(v, y + 10, "Dynamic factor", "", 3, m->dyn_now, true, m->dyn_max, true);
	metric_line(v, y + 11, "Max wheel force", "kN", 1, rw_n_to_kn(fnow), true, rw_n_to_kn(fmax),
	            true);
	metric_line(v, y + 12, "Wheels lifted", "", 0, off, true, off_since, true);
	tui_put(v, y + 13, l->met_x, l->met_w, tui_attr(v->term, TUI_PAIR_LABEL),
	        " max since the last change; DF: F / static");
}

/* The bar of a wheel's contact force, cells wide, over 0 to TUI_BAR_SPAN
 * static loads, the static load marked. */
#define TUI_BAR_SPAN 2.5
static void force_bar(const tui_view *v, int y, int x, int cells, const rw_wheel_state *w,
                      bool lost_since)
{
	const bool utf8 = v->term->utf8;
	const double p0 = w->static_load > 0.0 ? w->static_load : 1.0;
	const double f = w->force / (TUI_BAR_SPAN * p0) * cells;
	const int mark = (int)lround(cells / TUI_BAR_SPAN);
	/* a wheel that left the rail since the last change: its bar in the
	 * warning colour, so a short lift-off stays visible */
	const int fill = tui_attr(v->term, lost_since ? TUI_PAIR_WARN : TUI_PAIR_FE);
	const int ref = tui_attr(v->term, TUI_PAIR_REF), at = tui_attr(v->term, TUI_PAIR_MARK);
	for (int c = 0; c < cells; c++) {
		if (f >= c + 1)
			tui_put(v, y, x + c, 1, fill, "%s", utf8 ? "█" : "#");
		else if (c == mark)
			tui_put(v, y, x + c, 1, at, "%s", utf8 ? "│" : "|");
		else if (f > c + 0.5)
			tui_put(v, y, x + c, 1, fill, "%s", utf8 ? "▌" : "#");
		else
			tui_put(v, y, x + c, 1, ref, "%s", utf8 ? "·" : ".");
	}
	if (f > cells) /* beyond the bar's span */
		tui_put(v, y, x + cells - 1, 1, at, "%s", utf8 ? "▶" : ">");
}

/* The coupled vehicle: every wheel's contact force as a bar (the static
 * load marked, a wheel off the rail flagged), the dynamic factor, and the
 * bodies' and bogies' bounce and pitch, in the panel at x, w. */
static void draw_wheels(tui_view *v, const tui_model *m, int x, int w)
{
	const tui_layout *l = &v->lay;
	const int y = l->panel_y, rows = l->panel_h - 1;
	const int warn = tui_attr(v->term, TUI_PAIR_WARN);
	tui_put(v, y, x, w, tui_attr(v->term, TUI_PAIR_BAR),
	        " Wheel forces, kN (%s static)  DF %.2f now, %.2f max", v->g.bar, m->dyn_now,
	        m->dyn_max);
	const int n = m->veh.wheel_count;
	int row = 1;
	const int cells = w - 4 - 18;
	for (int j = 0; j < n && row <= rows; j++, row++) {
		if (row == rows && j < n - 1) {
			tui_put(v, y + row, x, w, A_NORMAL, "  ... %d more wheels", n - j);
			row++;
			break;
		}
		const rw_wheel_state *ws = &m->wstate[j];
		const bool lost = !(ws->force > 0.0);
		tui_put(v, y + row, x, 4, tui_attr(v->term, TUI_PAIR_LABEL), " %2d", j + 1);
		if (cells >= 4)
			force_bar(v, y + row, x + 4, cells, ws, m->lost_since[j]);
		tui_put(v, y + row, x + 4 + (cells >= 4 ? cells : 0), 18,
		        lost ? warn : (int)A_NORMAL, " %6.1f%s", rw_n_to_kn(ws->force),
		        lost ? " OFF RAIL" : "");
	}
	/* the bodies and bogies, one line each, while rows are left */
	for (int i = 0; i < m->dof_count && row <= rows; i++) {
		const rw_dof d = m->dof[i];
		if (d.kind != RW_DOF_BODY_BOUNCE && d.kind != RW_DOF_BOGIE_BOUNCE)
			continue;
		const bool body = d.kind == RW_DOF_BODY_BOUNCE;
		const rw_dof_kind pk = body ? RW_DOF_BODY_PITCH : RW_DOF_BOGIE_PITCH;
		char pitch[48] = "";
		for (int k = 0; k < m->dof_count; k++)
			if (m->dof[k].kind == pk && m->dof[k].index == d.index)
				snprintf(pitch, sizeof pitch, "  pitch %+7.3f mrad",
				         m->dof_z[k] * 1e3);
		tui_put(v, y + row, x, 12, tui_attr(v->term, TUI_PAIR_LABEL), " %s %d",
		        body ? "Body" : "Bogie", d.index + 1);
		tui_put(v, y + row, x + 12, w - 12, A_NORMAL, "bounce %7.2f mm%s",
		        rw_m_to_mm(m->dof_z[i]), pitch);
		row++;
	}
	for (; row <= rows; row++)
		tui_put(v, y + row, x, w, A_NORMAL, "%s", "");
}

/* The wide-terminal panel: how the numbers were made. */
static void draw_info(tui_view *v, const tui_model *m)
{
	const tui_layout *l = &v->lay;
	if (l->info_w <= 0)
		return;
	const int x = l->info_x, w = l->info_w, y = l->panel_y;
	if (m->coupled) {
		draw_wheels(v, m, x, w);
		return;
	}
	char s[160];
	for (int r = 9; r < l->panel_h; r++)
		tui_put(v, y + r, x, w, A_NORMAL, "%s", "");
	rw_fe_view fv;
	rw_fe_view_get(m->fe, &fv);
	tui_put(v, y, x, w, tui_attr(v->term, TUI_PAIR_BAR), " Model and track");
	snprintf(s, sizeof s, "%s, %s rail", m->start.scn.track_name, m->track_def.rail.name);
	panel_line(v, y + 1, x, w, "Track", s);
	snprintf(s, sizeof s, "%.0f kg/m (rail %.1f + %.0f)",
	         m->track_def.rail.mass + m->track_def.added_mass, m->track_def.rail.mass,
	         m->track_def.added_mass);
	panel_line(v, y + 2, x, w, "Moving mass", s);
	snprintf(s, sizeof s, "%.3f m (under the lead wheel)", rw_beam_char_length(&m->local));
	panel_line(v, y + 3, x, w, "Char. length L", s);
	snprintf(s, sizeof s, "%.0f MPa under the lead wheel", rw_pa_to_mpa(m->local.modulus));
	panel_line(v, y + 4, x, w, "Local k", s);
	snprintf(s, sizeof s, "%d nodes, h %.3f m, dt %.3f ms", fv.nodes, rw_fe_element(m->fe),
	         rw_fe_dt(m->fe) * 1e3);
	panel_line(v, y + 5, x, w, "FE window", s);
	snprintf(s, sizeof s, "%.1f kN (FE now)", rw_n_to_kn(m->metrics.max_seat_load));
	panel_line(v, y + 6, x, w, "Rail seat load", s);
	snprintf(s, sizeof s, "%.1f MPa (FE now)", rw_pa_to_mpa(m->metrics.max_head_stress));
	panel_line(v, y + 7, x, w, "Head stress", s);
	snprintf(s, sizeof s, "%.1f m/s%s to a new set speed (--accel)", m->accel,
	         v->term->utf8 ? "²" : "^2");
	panel_line(v, y + 8, x, w, "Speed ramp", s);
}

/* The one line of inputs and readings that stands for the panels under a
 * chart view on a short terminal. */
static void draw_status(tui_view *v, const tui_model *m)
{
	const tui_layout *l = &v->lay;
	double now = rw_ms_to_kmh(rw_fe_speed(m->fe)), set = rw_ms_to_kmh(m->target);
	char sp[48];
	if (fabs(now - set) > 0.05)
		snprintf(sp, sizeof sp, "%.0f km/h (now %.1f)", set, now);
	else
		snprintf(sp, sizeof sp, "%.0f km/h", set);
	tui_put(v, l->status_y, 0, l->cols, tui_attr(v->term, TUI_PAIR_LABEL),
	        " Speed %s %s Max deflection %.3f mm %s v/v_cr %.3f %s %s %.0f kN %s %s %.0f MPa",
	        sp, v->g.bar, rw_m_to_mm(m->metrics.max_deflection), v->g.bar,
	        m->metrics.speed_ratio, v->g.bar, m->vehicle_names[m->vehicle],
	        rw_n_to_kn(m->axle_load), v->g.bar, tui_season_name(m->season),
	        rw_pa_to_mpa(m->track_def.modulus));
	if (m->coupled) /* the dynamic factor first: the model's own reading */
		tui_put(v, l->status_y, 0, l->cols, tui_attr(v->term, TUI_PAIR_LABEL),
		        " Speed %s %s DF %.2f now, %.2f max %s Max deflection %.3f mm %s coupled "
		        "%s %.0f kN %s %s %.0f MPa",
		        sp, v->g.bar, m->dyn_now, m->dyn_max, v->g.bar,
		        rw_m_to_mm(m->metrics.max_deflection), v->g.bar,
		        m->vehicle_names[m->vehicle], rw_n_to_kn(m->axle_load), v->g.bar,
		        tui_season_name(m->season), rw_pa_to_mpa(m->track_def.modulus));
}

void tui_draw_panels(tui_view *v, const tui_model *m, const tui_ui *ui)
{
	if (v->lay.panel_h <= 0) {
		draw_status(v, m);
		return;
	}
	draw_inputs(v, m, ui);
	if (m->coupled && v->lay.info_w <= 0) /* no third panel: the wheels first */
		draw_wheels(v, m, v->lay.met_x, v->lay.cols - v->lay.met_x);
	else
		draw_metrics(v, m);
	draw_info(v, m);
}
