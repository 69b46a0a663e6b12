/* railwave sweep: --png, drawn by the renderer module. */
#include "cli/render_loader.h"
#include "commands/report.h"
#include "commands/sweep_internal.h"
#include "railwave/units.h"
#include "render.h"
#include "railwave/alloc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The subtitle of the sweep plot: the model and what all cases share. */
static void sweep_plot_subtitle(const sweep_grid *g, char *sub, size_t cap)
{
	const rw_track_def *t = &g->base->track;
	if (!report_track_plain(t)) {
		/* a Timoshenko rail, a shear layer, the layers: the model's sentence
		 * names them; the layers' damping is their own */
		char model[REPORT_MODEL_TEXT_CAP], over[64] = "";
		if (g->base->model == MODEL_VEHICLE)
			snprintf(over, sizeof over, "; extremes over %g m after the lead-in",
			         g->distance);
		snprintf(sub, cap, "%s; rail %s, added mass %g kg/m%s",
		         report_model_text(g->base, model, sizeof model), t->rail.name,
		         t->added_mass, over);
	} else if (g->base->model == MODEL_VEHICLE) {
		snprintf(sub, cap,
		         "coupled vehicle (masses and springs), %s contact, %s support; rail %s, "
		         "damping %g kN\xc2\xb7s/m\xc2\xb2; extremes over %g m after the lead-in",
		         g->base->coupling.contact == RW_CONTACT_HERTZ ? "Hertz" : "linearised",
		         model_law_name(t->support.law), t->rail.name, rw_ns_to_kns(t->damping),
		         g->distance);
	} else if (t->support.law != RW_SUPPORT_LINEAR || t->support.friction > 0.0) {
		snprintf(sub, cap,
		         "constant moving loads, beam on a %s foundation%s; rail %s, damping %g "
		         "kN\xc2\xb7s/m\xc2\xb2, added mass %g kg/m",
		         model_law_name(t->support.law),
		         t->support.friction > 0.0 ? " with dry friction" : "", t->rail.name,
		         rw_ns_to_kns(t->damping), t->added_mass);
	} else {
		snprintf(
		    sub, cap,
		    "constant moving loads, beam on a viscoelastic Winkler foundation; rail %s, "
		    "damping %g kN\xc2\xb7s/m\xc2\xb2, added mass %g kg/m",
		    t->rail.name, rw_ns_to_kns(t->damping), t->added_mass);
	}
}

/* The value of case c that panel p of the plot shows, in its unit; NAN for
 * a case that failed. */
static double sweep_plot_value(const sweep_case *c, int p, bool vehicle)
{
	if (c->status != RW_OK)
		return NAN;
	if (!vehicle || p == 2)
		return rw_m_to_mm(c->metrics.max_deflection);
	return p == 0 ? rw_n_to_kn(c->ext.max_force) : c->ext.dynamic_factor;
}

/* A line's legend: vehicle and foundation (a random one is its range, not
 * a modulus), then what the line is. */
static void sweep_plot_label(const sweep_grid *g, const sweep_case *c, const char *what, char *out,
                             size_t cap)
{
	const sweep_foundation *f = &g->foundations[c->foundation];
	const rw_random *r = &g->base->track.random;
	if (r->enabled)
		snprintf(out, cap, "%s, %g-%g MPa%s", g->vehicles[c->vehicle].loads.name,
		         rw_pa_to_mpa(r->lo), rw_pa_to_mpa(r->hi), what);
	else
		snprintf(out, cap, "%s, %s %g MPa%s", g->vehicles[c->vehicle].loads.name, f->season,
		         rw_pa_to_mpa(f->modulus), what);
}

/* Case k's value in panel p over its realisations: the mean, the sample
 * standard deviation (0 for one) and the largest. */
static void sweep_plot_stats(const sweep_grid *g, long k, int p, bool vehicle, double *mean,
                             double *sd, double *max)
{
	const long R = g->realisations;
	double sum = 0.0, top = -HUGE_VAL, ss = 0.0;
	for (long r = 0; r < R; r++) {
		double v = sweep_plot_value(&g->cases[k * R + r], p, vehicle);
		sum += v;
		top = fmax(top, v);
	}
	*mean = sum / (double)R;
	for (long r = 0; r < R; r++) {
		double v = sweep_plot_value(&g->cases[k * R + r], p, vehicle) - *mean;
		ss += v * v;
	}
	*sd = R > 1 ? sqrt(ss / (double)(R - 1)) : 0.0;
	*max = top;
}

/* --png: max deflection against speed, one line per vehicle and
 * foundation (the paper's Fig. 4); for the coupled vehicle beside the max
 * contact force and the dynamic factor. A Monte Carlo sweep draws each
 * line's mean over the realisations with a band of +/- one standard
 * deviation, and their largest value dashed. Drawn by the renderer's chart
 * code (render_plot_write). */
int sweep_plot(const char *path, const sweep_grid *g, diag *d)
{
	const render_api *rm = render_loader_open("--png", d);
	if (!rm)
		return EXIT_RUNTIME;
	const bool vehicle = g->base->model == MODEL_VEHICLE, mc = g->monte_carlo;
	const int panels = vehicle ? 3 : 1, n = g->vehicle_count * g->foundation_count;
	const int per = mc ? 2 * n : n; /* lines a panel: the means, then the maxima */
	const size_t cases = (size_t)g->case_count;
	render_series *series = rw_alloc_zero((size_t)(per * panels), sizeof *series);
	/* the speeds, then per panel: the values (means), lower and upper band, maxima */
	double *xy = rw_alloc_array(cases * (1 + 4 * (size_t)panels), sizeof *xy);
	if (!series || !xy) {
		rw_free(series);
		rw_free(xy);
		return diag_fail(d, "out of memory for the plot");
	}
	/* the cases are ordered vehicle, foundation, speed: one run per line */
	double *speed = xy;
	for (long k = 0; k < g->case_count; k++)
		speed[k] = rw_ms_to_kmh(g->speeds[g->cases[k * g->realisations].speed]);
	for (int p = 0; p < panels; p++) {
		double *val = xy + cases * (1 + 4 * (size_t)p), *lo = val + cases, *hi = lo + cases,
		       *top = hi + cases;
		for (long k = 0; k < g->case_count; k++) {
			double sd;
			sweep_plot_stats(g, k, p, vehicle, &val[k], &sd, &top[k]);
			lo[k] = val[k] - sd;
			hi[k] = val[k] + sd;
		}
		for (int j = 0; j < n; j++) {
			const long first = (long)j * g->speed_count;
			const sweep_case *c0 = &g->cases[first * g->realisations];
			render_series *s = &series[p * per + j];
			*s = (render_series){.count = g->speed_count,
			                     .x = speed + first,
			                     .y = val + first,
			                     .colour = c0->vehicle,
			                     .dashed = !mc && c0->foundation % 2,
			                     .marker = c0->foundation % 4,
			                     .band_lo = mc ? lo + first : NULL,
			                     .band_hi = mc ? hi + first : NULL};
			sweep_plot_label(g, c0, mc ? ": mean \xc2\xb1 std" : "", s->label,
			                 sizeof s->label);
			if (!mc)
				continue;
			render_series *m = &series[p * per + n + j];
			*m = (render_series){.count = g->speed_count,
			                     .x = speed + first,
			                     .y = top + first,
			                     .colour = c0->vehicle,
			                     .dashed = true,
			                     .marker = 2 + c0->foundation % 2};
			sweep_plot_label(g, c0, ": max", m->label, sizeof m->label);
		}
	}
	char title[320], irr[160], sub[320], err[RENDER_ERROR_CAP] = "";
	render_panel panel[3] = {
	    {"speed, km/h", "max deflection w, mm", series, per, false},
	};
	char what[64] = "";
	if (mc)
		snprintf(what, sizeof what, ", %ld realisations each", g->realisations);
	if (vehicle) {
		report_irregularity_text(g->base, irr, sizeof irr);
		snprintf(title, sizeof title, "Coupled vehicle against speed, time domain%s: %s",
		         what, irr);
		panel[0] =
		    (render_panel){"speed, km/h", "max wheel-rail force, kN", series, per, true};
		panel[1] = (render_panel){"speed, km/h", "dynamic factor (max force / static)",
		                          series + per, per, true};
		panel[2] = (render_panel){"speed, km/h", "max deflection w, mm", series + 2 * per,
		                          per, false};
	} else {
		snprintf(title, sizeof title, "Max rail deflection against speed (%s%s)",
		         mc                          ? "finite elements over a random track"
		         : g->method == METHOD_EXACT ? "exact steady-state solver"
		                                     : "finite-element solver",
		         what);
	}
	sweep_plot_subtitle(g, sub, sizeof sub);
	render_plot_def def = {vehicle ? 2400 : 1600, 1000,   title, sub,
	                       "vehicle, foundation", panels, panel, panels};
	render_status st = rm->plot_write(path, &def, err, sizeof err);
	rw_free(series);
	rw_free(xy);
	return st == RENDER_OK ? EXIT_OK : diag_fail(d, "--png '%s': %s", path, err);
}
