/* railwave run: a time-domain run along a track whose support varies. */
#include "cli/diag.h"
#include "cli/options.h"
#include "commands/commands.h"
#include "config/scenario_run.h"
#include "commands/run.h"
#include "cli/output.h"
#include "cli/render_loader.h"
#include "commands/report.h"
#include "config/scenario.h"
#include "railwave/units.h"
#include "render.h"
#include "railwave/alloc.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define RUN_DEFAULT_DISTANCE_M 100.0
#define RUN_DEFAULT_INTERVAL_S 1e-3
#define RUN_MAX_ROWS           5000000L

static const num_spec NUM_DISTANCE = {"m", 0.0, 1e6, true};
static const num_spec NUM_DURATION = {"s", 0.0, 1e4, true};
static const num_spec NUM_INTERVAL = {"s", 0.0, 1e3, true};
static const num_spec NUM_SNAP_TIME = {"s", 0.0, 1e4, false};

void run_help(FILE *f)
{
	fputs("Usage: railwave run [OPTIONS]\n"
	      "A time-domain finite-element run along a track whose support may vary. At\n"
	      "t = 0 the rail is at rest in static equilibrium under the wheels at --start\n"
	      "(with --model vehicle: vehicle and rail together under gravity); then the\n"
	      "vehicle moves at --speed. Writes CSV t_s,x_m,w_mm: the deflection under the\n"
	      "leading wheel (w positive downward) and its position x, m; with --model\n"
	      "vehicle then force_kN_1..N (each wheel's contact force, 1 = leading),\n"
	      "wheel_z_mm_1..N, bogie_z_mm_*, bogie_pitch_mrad_* (bogies of more than one\n"
	      "axle), body_z_mm_*, body_pitch_mrad_* (bodies on more than one bogie): z\n"
	      "positive downward like w, pitch positive nose-down.\n\n"
	      "  --modulus-profile \"X:MPA,...\"  piecewise-constant modulus from each X (m) on;\n"
	      "                         replaces the track's segments; before the first X\n"
	      "                         the track's modulus applies\n"
	      "  --joints SPACING       rail joints every SPACING m (paper Fig. 1 profile; zone,\n"
	      "                         dip and bar from the track file or the core defaults)\n"
	      "  --random-stiffness LO:HI:CORR_M:SEED  seeded random modulus field within\n"
	      "                         LO..HI MPa with correlation length CORR_M. The support\n"
	      "                         stiffness of 30-130 kN/mm per rail seat measured mid-rail\n"
	      "                         is about 55-236 MPa as a modulus at 0.55 m spacing\n"
	      "  --start X              leading wheel position at t = 0, m; default 0\n"
	      "  --distance M           run length, m; default 100\n"
	      "  --duration S           run time, s (instead of --distance). A run may take\n"
	      "                         at most 1e9 time steps and 4e9 steps x FE nodes\n"
	      "                         (about a minute of work)\n"
	      "  --interval S           time between output rows, s; default 0.001 (rounded\n"
	      "                         to whole time steps, at least one)\n"
	      "  --out FILE             write the CSV to FILE (whole or not at all)\n"
	      "  --snapshot T FILE      also write the whole field at time T as x_m,w_mm\n"
	      "  --summary FILE         write the run's extremes as JSON: max_force_kN,\n"
	      "                         min_force_kN, dynamic_factor (largest force over the\n"
	      "                         wheel's static load), contact_loss_s (time any wheel\n"
	      "                         was off the rail; with --contact linear, pulled),\n"
	      "                         max_deflection_mm (under a wheel),\n"
	      "                         max_uplift_mm (anywhere, sampled every --interval),\n"
	      "                         what the solver did (time_steps, support_steps and\n"
	      "                         support_iterations on a nonlinear support,\n"
	      "                         support_iterations_most in one step,\n"
	      "                         statics_iterations, contact_solves and\n"
	      "                         contact_iterations of a coupled vehicle,\n"
	      "                         contact_iterations_most) and the inputs used\n"
	      "  --png FILE             also draw the run against time as a PNG: each\n"
	      "                         wheel's contact force (--model vehicle; the constant\n"
	      "                         loads otherwise) above w under the leading wheel, as\n"
	      "                         sampled every --interval (the renderer's module)\n"
	      "  -h, --help             this help\n\n",
	      f);
	model_help(f);
	fputc('\n', f);
	phys_help(f);
}

int run_set_snapshot(run_opts *o, const char *time, const char *file, diag *d)
{
	int rc = opt_number("--snapshot", time, &NUM_SNAP_TIME, &o->snapshot_t, d);
	if (rc)
		return rc;
	/* NULL: the Python module's snapshot in memory */
	o->snapshot_file = file;
	rc = file ? opt_out_file("--snapshot", file, &o->snapshot_file, d) : EXIT_OK;
	if (rc)
		return rc;
	o->has_snapshot = true;
	return EXIT_OK;
}

static int run_snapshot_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                              diag *d)
{
	(void)s;
	run_opts *o = t;
	double time;
	int rc = opt_number("--snapshot", arg, &NUM_SNAP_TIME, &time, d);
	if (rc)
		return rc;
	/* the second value of --snapshot is the next word */
	if (optind >= w->argc || w->argv[optind][0] == '\0' ||
	    (w->argv[optind][0] == '-' && w->argv[optind][1] == '-'))
		return diag_usage(
		    d, "--snapshot %s: needs a FILE after the time (--snapshot T FILE)", arg);
	return run_set_snapshot(o, arg, w->argv[optind++], d);
}

/* run's own options; the variation options come first in the help */
static const opt_spec RUN_OPTIONS[] = {
    OPT_NUMBER_ONLY("start", run_opts, start, &NUM_POSITION),
    OPT_NUMBER("distance", run_opts, distance, has_distance, &NUM_DISTANCE),
    OPT_NUMBER("duration", run_opts, duration, has_duration, &NUM_DURATION),
    OPT_NUMBER_ONLY("interval", run_opts, interval, &NUM_INTERVAL),
    OPT_OUT_FILE("out", run_opts, out),
    OPT_CUSTOM("snapshot", run_snapshot_store),
    OPT_OUT_FILE("summary", run_opts, summary),
    OPT_OUT_FILE("png", run_opts, png),
    OPT_END,
};

/* The columns: t, x, w, and the coupled vehicle's. */
static void run_columns(const rw_fe *fe, run_result *res)
{
	res->cols = 0;
	for (int k = RUN_COL_TIME; k <= RUN_COL_W; k++)
		res->col[res->cols++] = (run_column){(run_column_kind)k, 0, -1};
	const rw_vehicle *v = rw_fe_vehicle(fe);
	if (!v)
		return;
	const int wheels = rw_fe_loads(fe)->wheel_count, n = rw_vehicle_dof_count(v);
	for (int j = 0; j < wheels; j++)
		res->col[res->cols++] = (run_column){RUN_COL_FORCE, j, -1};
	static const struct {
		run_column_kind col;
		rw_dof_kind dof;
	} motions[] = {{RUN_COL_WHEEL_Z, RW_DOF_WHEELSET},
	               {RUN_COL_BOGIE_Z, RW_DOF_BOGIE_BOUNCE},
	               {RUN_COL_BOGIE_PITCH, RW_DOF_BOGIE_PITCH},
	               {RUN_COL_BODY_Z, RW_DOF_BODY_BOUNCE},
	               {RUN_COL_BODY_PITCH, RW_DOF_BODY_PITCH}};
	for (size_t m = 0; m < sizeof motions / sizeof motions[0]; m++)
		for (int i = 0; i < n; i++) {
			rw_dof dof = rw_vehicle_dof(v, i);
			if (dof.kind == motions[m].dof)
				res->col[res->cols++] = (run_column){motions[m].col, dof.index, i};
		}
	assert(res->cols <= RUN_MAX_COLUMNS);
}

static int run_record(const rw_fe *fe, run_result *res, diag *d)
{
	assert(res->count < res->cap && "more rows than planned");
	rw_point p;
	double x = rw_fe_position(fe);
	rw_fe_eval(fe, x, &p);
	double z[RW_MAX_VEHICLE_DOFS];
	rw_fe_vehicle_state(fe, z, NULL, RW_MAX_VEHICLE_DOFS);
	double *row = &res->rows[(size_t)res->cols * (size_t)res->count++];
	for (int k = 0; k < res->cols; k++) {
		const run_column *c = &res->col[k];
		rw_wheel_state ws;
		switch (c->kind) {
		case RUN_COL_TIME:
			row[k] = rw_fe_time(fe);
			break;
		case RUN_COL_X:
			row[k] = x;
			break;
		case RUN_COL_W:
			row[k] = p.w;
			break;
		case RUN_COL_FORCE:
			rw_fe_wheel_state(fe, c->index, &ws);
			row[k] = ws.force;
			break;
		default:
			row[k] = z[c->dof];
			break;
		}
		if (!isfinite(row[k]))
			return diag_fail(
			    d, "the solution became non-finite at t = %g s; nothing was printed",
			    rw_fe_time(fe));
	}
	return EXIT_OK;
}

static int run_snapshot(const rw_fe *fe, run_result *res, diag *d)
{
	rw_fe_view view;
	rw_fe_view_get(fe, &view);
	res->snap = rw_alloc_array(2 * (size_t)view.nodes, sizeof *res->snap);
	if (!res->snap)
		return diag_fail(d, "out of memory for the snapshot");
	for (int i = 0; i < view.nodes; i++) {
		res->snap[2 * i] = view.x0 + i * view.h;
		res->snap[2 * i + 1] = view.dof[2 * i];
		if (!isfinite(view.dof[2 * i]))
			return diag_fail(d,
			                 "the snapshot field is non-finite; nothing was printed");
	}
	res->snap_count = view.nodes;
	return EXIT_OK;
}

/* Steps the solver to the end, recording every `every` steps and taking
 * the snapshot at step `snap_step` (-1: none); with a summary, one step at
 * a time, following the extremes. */
static int run_loop(rw_fe *fe, const scenario *s, const rw_beam *beam, long steps, long every,
                    long snap_step, bool summary, run_result *res, diag *d)
{
	int rc = run_record(fe, res, d);
	if (!rc && snap_step == 0)
		rc = run_snapshot(fe, res, d);
	if (summary) {
		extremes_step(&res->ext, fe);
		extremes_sample(&res->ext, fe, false);
	}
	long done = 0;
	while (!rc && done < steps) {
		long n = summary ? 1 : every - done % every;
		if (n > steps - done)
			n = steps - done;
		if (snap_step > done && snap_step < done + n)
			n = snap_step - done;
		rw_status st = scenario_fe_step(fe, n);
		if (st != RW_OK)
			return scenario_solver_error(s, beam, st, d);
		done += n;
		if (summary)
			extremes_step(&res->ext, fe);
		if (done == snap_step)
			rc = run_snapshot(fe, res, d);
		if (!rc && (done % every == 0 || done == steps)) {
			rc = run_record(fe, res, d);
			if (summary)
				extremes_sample(&res->ext, fe, false);
		}
	}
	return rc;
}

static int run_solve(const run_opts *o, const scenario *s, run_result *res, diag *d)
{
	const scenario_span span = {
	    .start = o->start,
	    .by_duration = o->has_duration,
	    .duration = o->duration,
	    .distance = o->has_distance ? o->distance : RUN_DEFAULT_DISTANCE_M,
	    .within = o->has_snapshot ? o->snapshot_t : -1.0,
	};
	scenario_run run;
	int rc = scenario_run_open(s, &span, &run, d);
	if (rc) {
		scenario_run_close(&run);
		return rc;
	}
	rw_fe *fe = run.fe;
	const double dt = rw_fe_dt(fe), duration = run.duration;
	run_columns(fe, res);
	res->element = rw_fe_element(fe);
	res->dt = dt;
	res->duration = duration;
	extremes_init(&res->ext);
	long steps = (long)ceil(duration / dt - 1e-9);
	/* an interval longer than the run is one row at each end; compared
	 * before rounding, as --interval 1000 --dt 1e-20 does not fit a long
	 * (lround gave LONG_MIN: a row every step) */
	const double per_row = o->interval / dt;
	long every = per_row >= (double)steps ? steps : lround(per_row);
	if (every < 1)
		every = 1;
	res->cap = steps / every + 2;
	long snap_step = o->has_snapshot ? lround(o->snapshot_t / dt) : -1;
	if (snap_step > steps)
		snap_step = steps;
	if (res->cap > RUN_MAX_ROWS) {
		rc = diag_usage(d,
		                "--interval %g: %ld rows, more than %ld (give a larger --interval)",
		                o->interval, res->cap, RUN_MAX_ROWS);
	} else if (!(res->rows =
	                 rw_alloc_array((size_t)res->cols * (size_t)res->cap, sizeof *res->rows))) {
		rc = diag_fail(d, "out of memory for %ld rows", res->cap);
	} else {
		rc =
		    run_loop(fe, s, &run.beam, steps, every, snap_step, o->summary != NULL, res, d);
	}
	rw_fe_stats_get(fe, &res->stats);
	scenario_run_close(&run);
	return rc;
}

void run_column_name(const run_result *res, int k, char *buf, size_t cap)
{
	static const char *const names[] = {"t_s",
	                                    "x_m",
	                                    "w_mm",
	                                    "force_kN",
	                                    "wheel_z_mm",
	                                    "bogie_z_mm",
	                                    "bogie_pitch_mrad",
	                                    "body_z_mm",
	                                    "body_pitch_mrad"};
	const run_column *c = &res->col[k];
	if (c->kind <= RUN_COL_W)
		snprintf(buf, cap, "%s", names[c->kind]);
	else
		snprintf(buf, cap, "%s_%d", names[c->kind], c->index + 1);
}

void run_row_values(const run_result *res, long i, double *v)
{
	const double *r = &res->rows[(size_t)res->cols * (size_t)i];
	for (int k = 0; k < res->cols; k++) {
		switch (res->col[k].kind) {
		case RUN_COL_TIME:
		case RUN_COL_X:
			v[k] = r[k];
			break;
		case RUN_COL_FORCE:
			v[k] = rw_n_to_kn(r[k]);
			break;
		case RUN_COL_BOGIE_PITCH:
		case RUN_COL_BODY_PITCH:
			v[k] = r[k] * 1e3; /* rad -> mrad */
			break;
		default:
			v[k] = rw_m_to_mm(r[k]);
			break;
		}
	}
}

void run_snapshot_values(const run_result *res, int i, double v[2])
{
	v[0] = res->snap[2 * i];
	v[1] = rw_m_to_mm(res->snap[2 * i + 1]);
}

void run_csv(textbuf *tb, const run_result *res)
{
	for (int k = 0; k < res->cols; k++) {
		char name[32];
		run_column_name(res, k, name, sizeof name);
		textbuf_printf(tb, "%s%s", k ? "," : "", name);
	}
	textbuf_putc(tb, '\n');
	for (long i = 0; i < res->count; i++) {
		double v[RUN_MAX_COLUMNS];
		run_row_values(res, i, v);
		textbuf_printf(tb, "%.9g,%.9g", v[0], v[1]);
		for (int k = 2; k < res->cols; k++) {
			textbuf_putc(tb, ',');
			report_number(tb, v[k]);
		}
		textbuf_putc(tb, '\n');
	}
}

int run_plot_thin(const run_result *res, int k, int buckets, double *t, double *y)
{
	int m = 0;
	for (int b = 0; b < buckets; b++) {
		long i0 = res->count * b / buckets, i1 = res->count * (b + 1) / buckets;
		if (i1 <= i0)
			continue;
		long lo = i0, hi = i0;
		for (long i = i0; i < i1; i++) {
			double v = res->rows[(size_t)res->cols * (size_t)i + (size_t)k];
			if (v < res->rows[(size_t)res->cols * (size_t)lo + (size_t)k])
				lo = i;
			if (v > res->rows[(size_t)res->cols * (size_t)hi + (size_t)k])
				hi = i;
		}
		long pick[4] = {i0, lo < hi ? lo : hi, lo < hi ? hi : lo, i1 - 1};
		for (int q = 0; q < 4; q++) {
			if (q > 0 && pick[q] == pick[q - 1])
				continue;
			double v[RUN_MAX_COLUMNS];
			run_row_values(res, pick[q], v);
			t[m] = v[0];
			y[m] = v[k];
			m++;
		}
	}
	return m;
}

#define RUN_PLOT_BUCKETS 2000 /* about one a pixel column of the plot */

int run_plot(const char *path, const run_result *res, diag *d)
{
	const render_api *rm = render_loader_open("--png", d);
	if (!rm)
		return EXIT_RUNTIME;
	const scenario *s = res->scn;
	const rw_loads *loads = &s->vehicle.loads;
	const int wheels = loads->wheel_count, cap = 4 * RUN_PLOT_BUCKETS;
	int w_col = -1, force_col[RW_MAX_WHEELS];
	for (int j = 0; j < wheels; j++)
		force_col[j] = -1;
	for (int k = 0; k < res->cols; k++) {
		if (res->col[k].kind == RUN_COL_W)
			w_col = k;
		else if (res->col[k].kind == RUN_COL_FORCE && res->col[k].index < wheels)
			force_col[res->col[k].index] = k;
	}
	render_series *series = rw_alloc_zero((size_t)wheels + 1, sizeof *series);
	double *xy = rw_alloc_array(2 * (size_t)cap * ((size_t)wheels + 1), sizeof *xy);
	if (!series || !xy || w_col < 0 || res->count < 1) {
		rw_free(series);
		rw_free(xy);
		return diag_fail(d, "--png: %s",
		                 res->count < 1 ? "no rows to draw" : "out of memory");
	}
	double t_end = res->rows[(size_t)res->cols * (size_t)(res->count - 1)];
	double lo = HUGE_VAL, hi = -HUGE_VAL;
	for (int j = 0; j < wheels; j++) {
		render_series *f = &series[j];
		double *t = xy + 2L * cap * j, *y = t + cap;
		if (force_col[j] >= 0) {
			f->count = run_plot_thin(res, force_col[j], RUN_PLOT_BUCKETS, t, y);
		} else { /* constant loads: the load itself, all along */
			t[0] = res->rows[0];
			t[1] = t_end;
			y[0] = y[1] = rw_n_to_kn(loads->wheels[j].load);
			f->count = 2;
		}
		lo = fmin(lo, rw_n_to_kn(loads->wheels[j].load));
		hi = fmax(hi, rw_n_to_kn(loads->wheels[j].load));
		snprintf(f->label, sizeof f->label, "wheel %d (%+.2f m)", j + 1,
		         loads->wheels[j].offset);
		f->x = t;
		f->y = y;
		f->colour = j;
		f->dashed = false;
		f->marker = -1;
	}
	render_series *w = &series[wheels];
	double *wt = xy + 2L * cap * wheels;
	w->count = run_plot_thin(res, w_col, RUN_PLOT_BUCKETS, wt, wt + cap);
	w->x = wt;
	w->y = wt + cap;
	w->colour = 0; /* the leading wheel's */
	w->marker = -1;
	snprintf(w->label, sizeof w->label, "w under wheel 1");
	char model[REPORT_MODEL_TEXT_CAP], irr[160], title[320], sub[640];
	const bool vehicle = s->model == MODEL_VEHICLE;
	if (vehicle)
		report_irregularity_text(s, irr, sizeof irr);
	snprintf(title, sizeof title, "%s at %g km/h, %s: %s and rail deflection against time",
	         loads->name, rw_ms_to_kmh(s->speed), vehicle ? irr : "constant loads",
	         vehicle ? "contact forces" : "wheel loads");
	snprintf(sub, sizeof sub,
	         "%s; track %s, %s, modulus %g MPa; static wheel loads %.4g to %.4g kN; "
	         "sampled every %g s (dt %g s)",
	         report_model_text(s, model, sizeof model), s->track_name, s->season,
	         rw_pa_to_mpa(s->track.modulus), lo, hi,
	         res->count > 1 ? res->rows[(size_t)res->cols] - res->rows[0] : res->dt, res->dt);
	render_panel panel[2] = {
	    {"time t, s", vehicle ? "contact force, kN" : "wheel load, kN", series, wheels, true},
	    {"time t, s", "w under the leading wheel, mm", w, 1, true},
	};
	render_plot_def def = {1600, 1000, title, sub, "wheel (offset)", 1, panel, 2};
	char err[RENDER_ERROR_CAP] = "";
	render_status st = rm->plot_write(path, &def, err, sizeof err);
	rw_free(series);
	rw_free(xy);
	return st == RENDER_OK ? EXIT_OK : diag_fail(d, "--png '%s': %s", path, err);
}

void run_summary_json(textbuf *tb, const run_result *res)
{
	const run_extremes *e = &res->ext;
	char model[REPORT_MODEL_TEXT_CAP];
	textbuf_printf(tb, "{\n  \"model\": \"%s\",\n",
	               report_model_text(res->scn, model, sizeof model));
	report_key_number(tb, "  ", "max_force_kN", rw_n_to_kn(e->max_force));
	report_key_number(tb, "  ", "min_force_kN", rw_n_to_kn(e->min_force));
	report_key_number(tb, "  ", "dynamic_factor", e->dynamic_factor);
	report_key_number(tb, "  ", "contact_loss_s", e->contact_loss);
	report_key_number(tb, "  ", "max_deflection_mm", rw_m_to_mm(e->max_deflection));
	report_key_number(tb, "  ", "max_uplift_mm", rw_m_to_mm(e->max_uplift));
	report_key_number(tb, "  ", "duration_s", res->duration);
	/* what the solver did, to trust the run: every step's iterations on a
	 * nonlinear support and of a coupled vehicle's contact forces */
	const rw_fe_stats *st = &res->stats;
	textbuf_printf(tb,
	               "  \"time_steps\": %ld,\n  \"support_steps\": %ld,\n"
	               "  \"support_iterations\": %ld,\n  \"support_iterations_most\": %d,\n"
	               "  \"statics_iterations\": %d,\n  \"contact_solves\": %ld,\n"
	               "  \"contact_iterations\": %ld,\n  \"contact_iterations_most\": %d,\n",
	               st->steps, st->support_steps, st->support_iters, st->support_most,
	               st->statics_iters, st->contact_solves, st->contact_iters, st->contact_most);
	report_inputs_json(tb, res->scn, METHOD_FE, res->element, res->dt, "  ");
	textbuf_printf(tb, "\n}\n");
}

void run_snapshot_csv(textbuf *tb, const run_result *res)
{
	textbuf_printf(tb, "x_m,w_mm\n");
	for (int i = 0; i < res->snap_count; i++) {
		double v[2];
		run_snapshot_values(res, i, v);
		textbuf_printf(tb, "%.9g,", v[0]);
		report_number(tb, v[1]);
		textbuf_putc(tb, '\n');
	}
}

int run_write(const run_opts *o, const run_result *res, bool to_stdout, diag *d)
{
	textbuf tb;
	textbuf_init(&tb);
	/* the plot first: the renderer is the likeliest to fail, and then no
	 * other file has been written */
	int rc = o->png ? run_plot(o->png, res, d) : EXIT_OK;
	if (!rc && o->has_snapshot && o->snapshot_file) {
		run_snapshot_csv(&tb, res);
		rc = output_file(&tb, o->snapshot_file, "--snapshot", d);
		textbuf_free(&tb);
	}
	if (!rc && o->summary) {
		run_summary_json(&tb, res);
		rc = output_file(&tb, o->summary, "--summary", d);
		textbuf_free(&tb);
	}
	if (!rc && (o->out || to_stdout)) {
		run_csv(&tb, res);
		rc = o->out ? output_file(&tb, o->out, "--out", d) : output_stdout(&tb, d);
		textbuf_free(&tb);
	}
	return rc;
}

int run_parse(int argc, char **argv, run_opts *o, bool *help, diag *d)
{
	memset(o, 0, sizeof *o);
	o->interval = RUN_DEFAULT_INTERVAL_S;
	scenario_opts_init(&o->scn);
	const opt_group groups[] = {
	    {PHYS_OPTIONS, &o->scn.phys, NULL},
	    {VARIATION_OPTIONS, &o->scn.var, NULL},
	    {RUN_OPTIONS, o, NULL},
	    {MODEL_OPTIONS, &o->scn.model, NULL},
	    {IRREGULARITY_OPTIONS, &o->scn.irr, NULL},
	};
	int rc = opt_parse("run", argc, argv, groups, 5, help, d);
	if (!rc && !*help && o->has_distance && o->has_duration)
		rc = diag_usage(d, "--distance %g with --duration %g: give one of them",
		                o->distance, o->duration);
	return rc;
}

int run_compute(const run_opts *o, run_result *res, diag *d)
{
	memset(res, 0, sizeof *res);
	res->scn = rw_alloc_zero(1, sizeof *res->scn);
	if (!res->scn)
		return diag_fail(d, "out of memory");
	int rc = scenario_build(&o->scn, res->scn, d);
	/* bad input first, then a missing renderer, then the run */
	if (!rc && o->png && !render_loader_open("--png", d))
		rc = EXIT_RUNTIME;
	if (!rc)
		rc = run_solve(o, res->scn, res, d);
	return rc;
}

void run_result_free(run_result *res)
{
	rw_free(res->rows);
	rw_free(res->snap);
	if (res->scn)
		scenario_free(res->scn);
	rw_free(res->scn);
	memset(res, 0, sizeof *res);
}

/* The command's steps (commands/commands.h). */
static int run_parse_step(int argc, char **argv, void *o, bool *help, diag *d)
{
	return run_parse(argc, argv, o, help, d);
}

static int run_compute_step(const command_env *env, const void *o, void *res, diag *d)
{
	(void)env;
	return run_compute(o, res, d);
}

static int run_write_step(const void *o, const void *res, diag *d)
{
	return run_write(o, res, true, d);
}

static void run_free_step(void *res) { run_result_free(res); }

const command_steps run_command = {
    .opts_size = sizeof(run_opts),
    .result_size = sizeof(run_result),
    .parse = run_parse_step,
    .help = run_help,
    .compute = run_compute_step,
    .write = run_write_step,
    .free = run_free_step,
};
