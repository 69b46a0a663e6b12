/* railwave profile: the steady-state profile under the vehicle. */
#include "cli/diag.h"
#include "commands/commands.h"
#include "config/scenario_run.h"
#include "commands/profile.h"
#include "cli/options.h"
#include "cli/output.h"
#include "commands/report.h"
#include "config/scenario.h"
#include "railwave/units.h"
#include "railwave/alloc.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* The default xi range reaches this far beyond the vehicle at least, and
 * further where the exact response has not yet decayed to PROFILE_DECAY of
 * a wheel's. */
#define PROFILE_MARGIN_M    15.0
#define PROFILE_MAX_REACH_M 300.0
#define PROFILE_DECAY       1e-3
#define PROFILE_STEP_M      0.05
#define PROFILE_MAX_POINTS  2000000

void profile_help(FILE *f)
{
	fputs("Usage: railwave profile [OPTIONS]\n"
	      "The steady-state deflection profile under the vehicle, on a uniform track,\n"
	      "in the frame moving with it (xi = x - x_lead, positive ahead of the leading\n"
	      "wheel; w positive downward).\n\n"
	      "  --method exact|fe      exact closed form (default) or time-domain finite\n"
	      "                         elements run until steady\n"
	      "  --from M --to M        xi range; default: 15 m behind the last wheel to 15 m\n"
	      "                         ahead, widened to where the response decays to 0.1 %\n"
	      "                         (with fe: cut to the solver's window, which --from\n"
	      "                         and --to may not leave)\n"
	      "  --step M               xi spacing of the rows; default 0.05\n"
	      "  --format csv|json      csv (default): xi_m,w_mm,moment_kNm,foot_stress_MPa,\n"
	      "                         head_stress_MPa,pressure_kN_per_m; json: the metrics\n"
	      "                         and every input used\n"
	      "  -h, --help             this help\n\n"
	      "With --model vehicle the wheel loads are the masses' own on the moving rail\n"
	      "(on uniform smooth track the steady state of the coupled vehicle is its\n"
	      "static equilibrium); irregularities have no steady state: use railwave run.\n"
	      "The exact method needs a linear support.\n\n",
	      f);
	model_help(f);
	fputc('\n', f);
	phys_help(f);
}

static int profile_method_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                                diag *d)
{
	(void)s;
	(void)w;
	profile_opts *o = t;
	return scenario_parse_method("--method", arg, &o->method, d);
}

static int profile_format_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                                diag *d)
{
	(void)s;
	(void)w;
	profile_opts *o = t;
	if (strcasecmp(arg, "json") == 0 || strcasecmp(arg, "csv") == 0) {
		o->json = strcasecmp(arg, "json") == 0;
		return EXIT_OK;
	}
	return diag_usage(d, "--format '%s': unknown format (expected csv or json)", arg);
}

static const num_spec NUM_PROFILE_STEP = {"m", 0.0, 1e3, true};

static const opt_spec PROFILE_OPTIONS[] = {
    OPT_CUSTOM("method", profile_method_store),
    OPT_NUMBER("from", profile_opts, from, has_from, &NUM_POSITION),
    OPT_NUMBER("to", profile_opts, to, has_to, &NUM_POSITION),
    OPT_NUMBER("step", profile_opts, step, has_step, &NUM_PROFILE_STEP),
    OPT_CUSTOM("format", profile_format_store),
    OPT_END,
};

/* The xi grid: the user's bounds, or the defaults around the vehicle. */
typedef struct profile_range {
	double from, to, step; /* m */
	int count;
} profile_range;

static int profile_default_range(const profile_opts *o, const scenario *s, const rw_steady *steady,
                                 double window_lo, double window_hi, profile_range *r, diag *d)
{
	double ahead = 0.0, behind = 0.0;
	rw_steady_decay(steady, PROFILE_DECAY, &ahead, &behind);
	double last = -rw_loads_length(&s->vehicle.loads);
	double reach_ahead = fmin(fmax(PROFILE_MARGIN_M, ahead), PROFILE_MAX_REACH_M);
	double reach_behind = fmin(fmax(PROFILE_MARGIN_M, behind), PROFILE_MAX_REACH_M);
	r->step = o->has_step ? o->step : PROFILE_STEP_M;
	/* on whole multiples of the step, so that the rows of both methods and
	 * of different ranges fall on the same xi */
	double from =
	    fmax(floor((last - reach_behind) / r->step), ceil(window_lo / r->step)) * r->step;
	double to = fmin(ceil(reach_ahead / r->step), floor(window_hi / r->step)) * r->step;
	r->from = o->has_from ? o->from : from;
	r->to = o->has_to ? o->to : to;
	if (r->from >= r->to)
		return diag_usage(d, "--from %g%s must be less than --to %g%s", r->from,
		                  o->has_from ? "" : " (the default)", r->to,
		                  o->has_to ? "" : " (the default)");
	if (o->has_from && o->from < window_lo)
		return diag_usage(d,
		                  "--from %g: outside the finite-element window (%.2f to %.2f m "
		                  "around the leading wheel)",
		                  o->from, window_lo, window_hi);
	if (o->has_to && o->to > window_hi)
		return diag_usage(
		    d,
		    "--to %g: outside the finite-element window (%.2f to %.2f m around "
		    "the leading wheel)",
		    o->to, window_lo, window_hi);
	double n = floor((r->to - r->from) / r->step + 1e-9) + 1.0;
	if (n > PROFILE_MAX_POINTS)
		return diag_usage(d,
		                  "--step %g: %.3g rows from %g to %g, more than %d (give a larger "
		                  "--step)",
		                  r->step, n, r->from, r->to, PROFILE_MAX_POINTS);
	r->count = (int)n;
	return EXIT_OK;
}

static bool profile_row_finite(const profile_row *r)
{
	return isfinite(r->q.w) && isfinite(r->q.moment) && isfinite(r->q.foot_stress) &&
	       isfinite(r->q.head_stress) && isfinite(r->q.pressure);
}

static int profile_fill_rows(const scenario *s, const profile_range *r, const rw_steady *steady,
                             const rw_fe *fe, profile_result *res, diag *d)
{
	res->rows = rw_alloc_array((size_t)r->count, sizeof *res->rows);
	if (!res->rows)
		return diag_fail(d, "out of memory for %d rows", r->count);
	res->count = r->count;
	double lead = fe ? rw_fe_position(fe) : 0.0;
	for (int i = 0; i < r->count; i++) {
		profile_row *row = &res->rows[i];
		row->xi = r->from + i * r->step;
		rw_point p;
		if (fe)
			rw_fe_eval(fe, lead + row->xi, &p);
		else
			rw_steady_eval(steady, &s->vehicle.loads, row->xi, &p);
		row->q = rw_quantities_at(&s->track, &p);
		if (!profile_row_finite(row))
			return diag_fail(
			    d, "the solution became non-finite at xi = %g m; nothing was printed",
			    row->xi);
	}
	return EXIT_OK;
}

/* The FE solution, run at constant speed until it no longer changes. */
static int profile_fe(const profile_opts *o, scenario *s, const rw_track *track,
                      const rw_steady *steady, const rw_beam *beam, profile_result *res, diag *d)
{
	rw_fe *fe = NULL;
	rw_status st = scenario_fe_create(s, track, NULL, 0.0, &fe);
	if (st != RW_OK)
		return scenario_solver_error(s, beam, st, d);
	int rc = EXIT_OK;
	double need, steps, budget;
	st = rw_fe_settle_need(fe, &need, &steps, &budget);
	if (st != RW_OK && st != RW_ERR_SETTLE_BUDGET) { /* the modes out of memory */
		rw_fe_destroy(fe);
		return scenario_solver_error(s, beam, st, d);
	}
	if (st == RW_ERR_SETTLE_BUDGET) {
		/* known before a step is taken: say why instead of computing
		 * for the budget's 10 s and failing then */
		rw_fe_view view;
		rw_fe_view_get(fe, &view);
		rc = diag_usage(
		    d,
		    "--method fe: the field settles in no less than %.3g s of travel, %.3g time "
		    "steps of %g s%s, more than the %.3g this %d-node window may take (about 10 s "
		    "of computing): give a larger --dt, more --damping or a lower --speed, or use "
		    "--method exact",
		    need, steps, rw_fe_dt(fe), s->dt > 0.0 ? "" : " (the automatic step)", budget,
		    view.nodes);
		rw_fe_destroy(fe);
		return rc;
	}
	st = rw_fe_settle(fe);
	if (st == RW_OK)
		st = rw_fe_metrics(fe, &res->metrics);
	if (s->model == MODEL_VEHICLE)
		s->vehicle.loads = *rw_fe_loads(fe); /* the contact forces it settled to */
	if (st != RW_OK)
		rc = scenario_solver_error(s, beam, st, d);
	double lo, hi;
	rw_fe_extent(fe, &lo, &hi);
	profile_range r;
	if (!rc)
		rc = profile_default_range(o, s, steady, lo, hi, &r, d);
	if (!rc && !o->json)
		rc = profile_fill_rows(s, &r, NULL, fe, res, d);
	res->element = rw_fe_element(fe);
	res->dt = rw_fe_dt(fe);
	rw_fe_destroy(fe);
	return rc;
}

static int profile_solve(const profile_opts *o, scenario *s, profile_result *res, diag *d)
{
	rw_track track;
	int rc = scenario_track_init(s, &track, d);
	if (rc)
		return rc;
	if (!rw_track_is_uniform(&track))
		return diag_usage(
		    d,
		    "profile: track '%s' is not uniform (segments, joints or a random "
		    "field); a steady profile needs uniform track: use railwave run",
		    s->track_name);
	if (o->method == METHOD_EXACT && !rw_track_is_linear(&track))
		return diag_usage(
		    d,
		    "profile --method exact with --support %s%s: the exact steady state "
		    "needs a linear support without friction (give --method fe)",
		    model_law_name(s->track.support.law),
		    s->track.support.friction > 0.0 ? " and --support-friction" : "");
	if (o->method == METHOD_EXACT && s->track.layers.enabled &&
	    s->track.layers.sleepers == RW_SLEEPERS_DISCRETE)
		return diag_usage(d, "profile --method exact with discrete sleepers: a discrete "
		                     "track has no steady state in the moving frame (give --method "
		                     "fe, or --sleepers smeared)");
	rw_beam beam = rw_track_beam_at(&track, 0.0);
	rw_steady steady;
	rw_status st = rw_steady_init(&steady, &beam, s->speed);
	if (st != RW_OK)
		return scenario_solver_error(s, &beam, st, d);
	if (o->method == METHOD_FE)
		return profile_fe(o, s, &track, &steady, &beam, res, d);
	if (s->model == MODEL_VEHICLE) {
		/* the coupled vehicle's wheel loads on this rail at this speed */
		st = rw_steady_vehicle_loads(&steady, &s->vehicle_def, s->coupling.contact,
		                             &s->vehicle.loads);
		if (st != RW_OK)
			return scenario_solver_error(s, &beam, st, d);
	}
	st = rw_steady_metrics(&steady, &s->track, &s->vehicle.loads, &res->metrics);
	if (st != RW_OK)
		return scenario_solver_error(s, &beam, st, d);
	profile_range r;
	rc = profile_default_range(o, s, &steady, -HUGE_VAL, HUGE_VAL, &r, d);
	if (!rc && !o->json)
		rc = profile_fill_rows(s, &r, &steady, NULL, res, d);
	return rc;
}

void profile_row_values(const profile_row *r, double v[PROFILE_COLUMNS])
{
	v[0] = r->xi;
	v[1] = rw_m_to_mm(r->q.w);
	v[2] = rw_nm_to_knm(r->q.moment);
	v[3] = rw_pa_to_mpa(r->q.foot_stress);
	v[4] = rw_pa_to_mpa(r->q.head_stress);
	v[5] = rw_npm_to_knpm(r->q.pressure);
}

void profile_csv(textbuf *tb, const profile_result *res)
{
	textbuf_printf(tb, "%s\n", REPORT_PROFILE_HEADER);
	for (int i = 0; i < res->count; i++) {
		double v[PROFILE_COLUMNS];
		profile_row_values(&res->rows[i], v);
		for (int k = 0; k < PROFILE_COLUMNS; k++) {
			if (k)
				textbuf_putc(tb, ',');
			report_number(tb, v[k]);
		}
		textbuf_putc(tb, '\n');
	}
}

void profile_json(textbuf *tb, const profile_result *res)
{
	char model[REPORT_MODEL_TEXT_CAP];
	textbuf_printf(tb, "{\n  \"model\": \"%s\",\n  \"method\": \"%s\",\n",
	               report_model_text(res->scn, model, sizeof model),
	               scenario_method_name(res->method));
	report_metrics_json(tb, &res->metrics, "  ");
	report_inputs_json(tb, res->scn, res->method, res->element, res->dt, "  ");
	textbuf_printf(tb, "\n}\n");
}

int profile_parse(int argc, char **argv, profile_opts *o, bool *help, diag *d)
{
	memset(o, 0, sizeof *o);
	scenario_opts_init(&o->scn);
	const opt_group groups[] = {
	    {PHYS_OPTIONS, &o->scn.phys, NULL},
	    {PROFILE_OPTIONS, o, NULL},
	    {MODEL_OPTIONS, &o->scn.model, NULL},
	    {IRREGULARITY_OPTIONS, &o->scn.irr, NULL},
	};
	return opt_parse("profile", argc, argv, groups, 4, help, d);
}

int profile_compute(const profile_opts *o, profile_result *res, diag *d)
{
	memset(res, 0, sizeof *res);
	res->method = o->method;
	res->scn = rw_alloc_zero(1, sizeof *res->scn);
	if (!res->scn)
		return diag_fail(d, "out of memory");
	int rc = scenario_build(&o->scn, res->scn, d);
	const char *irregular = model_coupled_option(&o->scn.model, &o->scn.irr);
	if (!rc && irregular && strcmp(irregular, "--contact") != 0)
		rc = diag_usage(d,
		                "profile with %s: an irregular track or wheel has no steady state "
		                "(use railwave run --model vehicle)",
		                irregular);
	if (!rc)
		rc = profile_solve(o, res->scn, res, d);
	if (!rc && !report_metrics_finite(&res->metrics))
		rc = diag_fail(d, "a metric became non-finite; nothing was printed");
	return rc;
}

void profile_result_free(profile_result *res)
{
	rw_free(res->rows);
	if (res->scn)
		scenario_free(res->scn);
	rw_free(res->scn);
	memset(res, 0, sizeof *res);
}

/* The command's steps (commands/commands.h). */
static int profile_parse_step(int argc, char **argv, void *o, bool *help, diag *d)
{
	return profile_parse(argc, argv, o, help, d);
}

static int profile_compute_step(const command_env *env, const void *o, void *res, diag *d)
{
	(void)env;
	return profile_compute(o, res, d);
}

static int profile_write_step(const void *opts, const void *res, diag *d)
{
	const profile_opts *o = opts;
	textbuf tb;
	textbuf_init(&tb);
	if (o->json)
		profile_json(&tb, res);
	else
		profile_csv(&tb, res);
	int rc = output_stdout(&tb, d);
	textbuf_free(&tb);
	return rc;
}

static void profile_free_step(void *res) { profile_result_free(res); }

const command_steps profile_command = {
    .opts_size = sizeof(profile_opts),
    .result_size = sizeof(profile_result),
    .parse = profile_parse_step,
    .help = profile_help,
    .compute = profile_compute_step,
    .write = profile_write_step,
    .free = profile_free_step,
};
