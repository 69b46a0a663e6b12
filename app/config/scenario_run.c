/* railwave app: a scenario's track and solvers, and opening a run. */
#include "config/scenario_run.h"

#include "config/irregularity.h"
#include "railwave/units.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

/* The checks of rw_track_init, with a message naming the value: the track
 * may come from a file and from options applied on top of it. */
static int scenario_check_track(const scenario *s, diag *d)
{
	const rw_track_def *t = &s->track;
	const char *name = s->track_name;
	for (int i = 1; i < t->segment_count; i++)
		if (!(t->segments[i].x > t->segments[i - 1].x))
			return diag_usage(d,
			                  "track '%s': segment %d at x = %g m does not start after "
			                  "segment %d at x = %g m (segments must be sorted by x)",
			                  name, i + 1, t->segments[i].x, i, t->segments[i - 1].x);
	const rw_joints *j = &t->joints;
	if (j->spacing > 0.0 && j->zone > j->spacing)
		return diag_usage(d,
		                  "track '%s': joint spacing %g m (--joints or spacing_m) is "
		                  "shorter than the joint zone %g m (the spacing must be at "
		                  "least the zone)",
		                  name, j->spacing, j->zone);
	if (j->spacing > 0.0 && j->bar_length >= j->zone)
		return diag_usage(d,
		                  "track '%s': joint bar length %g m is not shorter than the "
		                  "joint zone %g m",
		                  name, j->bar_length, j->zone);
	const rw_random *r = &t->random;
	if (r->enabled && !(r->hi > r->lo))
		return diag_usage(d, "track '%s': random modulus HI %g MPa must exceed LO %g MPa",
		                  name, rw_pa_to_mpa(r->hi), rw_pa_to_mpa(r->lo));
	if (r->enabled && !(r->corr > 0.0))
		return diag_usage(
		    d, "track '%s': random correlation length %g m must be greater than 0", name,
		    r->corr);
	return EXIT_OK;
}

int scenario_track_init(const scenario *s, rw_track *track, diag *d)
{
	int rc = scenario_check_track(s, d);
	if (rc)
		return rc;
	rw_status st = rw_track_init(track, &s->track);
	if (st == RW_OK)
		return EXIT_OK;
	if (st == RW_ERR_NOMEM)
		return diag_fail(d, "%s", rw_status_why(st));
	return diag_usage(d, "track '%s': %s", s->track_name, rw_status_why(st));
}

rw_fe_def scenario_fe_def(const scenario *s, double start)
{
	rw_fe_def def = rw_fe_default_def();
	def.element = s->element;
	def.dt = s->dt;
	def.start = start;
	def.speed = s->speed;
	return def;
}

rw_status scenario_fe_create(const scenario *s, const rw_track *track, const scenario_case *c,
                             double start, rw_fe **out)
{
	rw_fe_def def = scenario_fe_def(s, start);
	if (!c) {
		if (s->model == MODEL_VEHICLE)
			return rw_fe_create_coupled_vehicle(out, track, s->coupled, &s->coupling,
			                                    &def);
		return rw_fe_create(out, track, &s->vehicle.loads, &def);
	}
	def.speed = c->speed;
	if (s->model == MODEL_VEHICLE) {
		rw_coupling_def coupling = s->coupling;
		if (c->reseed)
			coupling.irregularity.seed = c->seed;
		return rw_fe_create_coupled_vehicle(out, track, c->coupled ? c->coupled : s->coupled,
		                                    &coupling, &def);
	}
	return rw_fe_create(out, track, c->vehicle ? &c->vehicle->loads : &s->vehicle.loads, &def);
}

rw_status scenario_fe_step(rw_fe *fe, long n)
{
	while (n > 0) {
		int chunk = n > INT_MAX ? INT_MAX : (int)n;
		rw_status st = rw_fe_step(fe, chunk);
		if (st != RW_OK)
			return st;
		n -= chunk;
	}
	return RW_OK;
}

/* Without damping the steady state does not exist at or above the critical
 * speed, and the solver's window (sized from the steady response) cannot
 * promise to absorb what the wheels radiate: refuse it as profile does,
 * wherever any wheel passes (checked every 0.1 m, which resolves a
 * joint zone or a correlation length of a few metres). */
static int scenario_check_undamped(const scenario *s, const rw_track *track, double start,
                                   double length, diag *d)
{
	if (scenario_layers_damped(&s->track))
		return EXIT_OK; /* the layers' damping acts, not the Winkler layer's */
	/* the trailing wheels start a vehicle length behind the leading one */
	double from = start - rw_loads_length(&s->vehicle.loads);
	double span = length + (start - from);
	long n = lround(span / 0.1) + 1;
	if (n > 1000000)
		n = 1000000;
	for (long i = 0; i <= n; i++) {
		double x = from + span * (double)i / (double)n;
		rw_beam beam = rw_track_beam_at(track, x);
		if (beam.damping > 0.0 || s->speed < rw_beam_critical_speed(&beam))
			continue;
		return scenario_solver_error(s, &beam, RW_ERR_UNDAMPED_CRITICAL, d);
	}
	return EXIT_OK;
}

/* The run's duration from its span, and what set it. */
static int scenario_span_duration(const scenario *s, const scenario_span *span, scenario_run *run,
                                  diag *d)
{
	if (span->by_duration) {
		run->duration = span->duration;
		snprintf(run->length, sizeof run->length, "--duration %g s", span->duration);
		return EXIT_OK;
	}
	if (s->speed <= 0.0)
		return diag_usage(
		    d, "--speed 0 without --duration: a run over a distance needs a speed "
		       "above 0 (or give --duration S)");
	run->duration = span->distance / s->speed;
	snprintf(run->length, sizeof run->length, "--distance %g m at --speed %g km/h",
	         span->distance, rw_ms_to_kmh(s->speed));
	return EXIT_OK;
}

/* What the run asks of the scenario before a solver is made. */
static int scenario_run_checks(const scenario *s, const scenario_span *span, scenario_run *run,
                               diag *d)
{
	int rc = scenario_span_duration(s, span, run, d);
	if (rc)
		return rc;
	if (span->within >= 0.0 && span->within > run->duration * (1.0 + 1e-12))
		return diag_usage(d, "--snapshot %g: after the end of the run (%g s)", span->within,
		                  run->duration);
	const double travel = run->duration * s->speed;
	rc = scenario_check_undamped(s, &run->track, span->start, travel, d);
	if (rc)
		return rc;
	/* a measured profile must cover every wheel of the run */
	rc = irregularity_check_range(s->profile_file, &s->profile,
	                              span->start - rw_loads_length(&s->vehicle.loads),
	                              span->start + travel, d);
	if (!rc && span->check)
		rc = span->check(span->ctx, d);
	return rc;
}

int scenario_run_open(const scenario *s, const scenario_span *span, scenario_run *run, diag *d)
{
	memset(run, 0, sizeof *run);
	int rc = scenario_track_init(s, &run->track, d);
	if (!rc)
		rc = scenario_run_checks(s, span, run, d);
	if (rc)
		return rc;
	run->beam = rw_track_beam_at(&run->track, span->start);
	rw_status st = scenario_fe_create(s, &run->track, NULL, span->start, &run->fe);
	if (st != RW_OK) {
		run->fe = NULL;
		return scenario_solver_error(s, &run->beam, st, d);
	}
	return scenario_check_work(s, run->fe, run->duration, run->length, d);
}

void scenario_run_close(scenario_run *run)
{
	rw_fe_destroy(run->fe);
	run->fe = NULL;
}

int scenario_undamped_error(const char *what, double speed, const char *where, const rw_beam *beam,
                            diag *d)
{
	double vcr = rw_ms_to_kmh(rw_beam_critical_speed(beam));
	return diag_usage(d,
	                  "%s %g km/h with damping 0%s: at or above the critical speed %.1f "
	                  "km/h there is no steady state without damping (give --damping "
	                  "greater than 0 or a speed below %.1f km/h)",
	                  what, rw_ms_to_kmh(speed), where, vcr, vcr);
}

/* The element the FE picks by itself for this track, vehicle and speed,
 * m; 0 when it cannot say. */
static double scenario_auto_element(const rw_track *track, const rw_loads *vehicle, double speed)
{
	rw_fe_def fd = rw_fe_default_def();
	fd.speed = speed;
	rw_fe *fe = NULL;
	if (rw_fe_create(&fe, track, vehicle, &fd) != RW_OK)
		return 0.0;
	double h = rw_fe_element(fe);
	rw_fe_destroy(fe);
	return h;
}

/* v rounded down to three significant digits: a limit printed so is one
 * that may be given (0.2638 is "0.263", not "0.264", which is too coarse). */
static double scenario_floor3(double v)
{
	if (!(v > 0.0) || !isfinite(v))
		return v;
	double unit = pow(10.0, floor(log10(v)) - 2.0);
	return floor(v / unit * (1.0 + 1e-12)) * unit;
}

int scenario_coarse_error(const rw_track_def *def, const rw_loads *vehicle, double speed,
                          double element, double dt, diag *d)
{
	rw_track track;
	if (rw_track_init(&track, def) != RW_OK)
		return diag_usage(d, "%s", rw_status_message(RW_ERR_COARSE));
	/* the step limit depends on the element: the one given or the automatic one */
	double h = element > 0.0 ? element : scenario_auto_element(&track, vehicle, speed);
	double h_max, dt_max;
	rw_fe_limits(&track, speed, h, &h_max, &dt_max);
	char given[96];
	if (element > h_max * (1.0 + 1e-12) && dt > 0.0)
		snprintf(given, sizeof given, "--element %g m with --dt %g s", element, dt);
	else if (element > h_max * (1.0 + 1e-12))
		snprintf(given, sizeof given, "--element %g m", element);
	else
		snprintf(given, sizeof given, "--dt %g s", dt);
	return diag_usage(d,
	                  "%s: too coarse for this track at %g km/h (at most --element "
	                  "%.3g m and --dt %.3g s)",
	                  given, rw_ms_to_kmh(speed), scenario_floor3(h_max),
	                  scenario_floor3(dt_max));
}

int scenario_check_work(const scenario *s, const rw_fe *fe, double duration, const char *length,
                        diag *d)
{
	rw_fe_view view;
	rw_fe_view_get(fe, &view);
	double dt = rw_fe_dt(fe);
	double steps = ceil(duration / dt - 1e-9);
	if (steps <= SCENARIO_MAX_STEPS && steps * view.nodes <= SCENARIO_MAX_WORK)
		return EXIT_OK;
	const char *step_is = s->dt > 0.0 ? "" : " (the automatic step)";
	if (steps > SCENARIO_MAX_STEPS)
		return diag_usage(d,
		                  "%s with --dt %g s%s: %.3g time steps, more than %.0e "
		                  "(give a shorter run or a larger --dt)",
		                  length, dt, step_is, steps, SCENARIO_MAX_STEPS);
	return diag_usage(d,
	                  "%s with --dt %g s%s: %.3g time steps x %d nodes, more than "
	                  "%.0e (about a minute of work; give a shorter run, a larger "
	                  "--dt or a larger --element)",
	                  length, dt, step_is, steps, view.nodes, SCENARIO_MAX_WORK);
}

int scenario_solver_error(const scenario *s, const rw_beam *beam, rw_status st, diag *d)
{
	/* the exit status from the status's kind (railwave/status.h): 2 for
	 * input no run can succeed with, 1 for a run that failed */
	const int code = rw_status_is_input(st) ? EXIT_USAGE : EXIT_RUNTIME;
	switch (st) {
	case RW_OK:
		return EXIT_OK;
	case RW_ERR_UNDAMPED_CRITICAL:
		return scenario_undamped_error("--speed", s->speed, "", beam, d);
	case RW_ERR_COARSE:
		return scenario_coarse_error(&s->track, &s->vehicle.loads, s->speed, s->element,
		                             s->dt, d);
	case RW_ERR_ROOTS:
		return diag_usage(
		    d,
		    "%s (modulus %g MPa, EI %g MN*m^2, mass %g kg/m, damping %g kN*s/m^2, %g "
		    "km/h): give values nearer the usual ones for track",
		    rw_status_why(st), rw_pa_to_mpa(beam->modulus), rw_nm2_to_mnm2(beam->ei),
		    beam->mass, rw_ns_to_kns(beam->damping), rw_ms_to_kmh(s->speed));
	case RW_ERR_NONFINITE:
		return diag_fail(
		    d, "the solution became non-finite (NaN or infinite); nothing was printed");
	case RW_ERR_NOMEM:
		return diag_set(d, code, "%s", rw_status_why(st));
	case RW_ERR_NOT_SETTLED:
		return diag_set(d, code,
		                "%s: damping %g kN*s/m^2 is light at %g km/h (v/v_cr %.3g); "
		                "--method exact gives the steady state",
		                rw_status_why(st), rw_ns_to_kns(beam->damping),
		                rw_ms_to_kmh(s->speed), s->speed / rw_beam_critical_speed(beam));
	case RW_ERR_TOO_LARGE: {
		char element[64] = "automatic";
		if (s->element > 0.0)
			snprintf(element, sizeof element, "%g m", s->element);
		return diag_set(d, code,
		                "%s (damping %g kN*s/m^2, %g km/h, v/v_cr %.3g, element %s): "
		                "give more damping, a lower speed or a larger --element, "
		                "or use --method exact",
		                rw_status_why(st), rw_ns_to_kns(beam->damping),
		                rw_ms_to_kmh(s->speed), s->speed / rw_beam_critical_speed(beam),
		                element);
	}
	default:
		return diag_set(d, code, "%s", rw_status_why(st));
	}
}
