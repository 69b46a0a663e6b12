/* railwave explorer: the model. */
#include "tui/model.h"

#include "tui/model_parts.h"

#include "config/scenario_run.h"

#include "cli/diag.h"
#include "railwave/units.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* The vehicles `b` cycles through, before any the user named: those with
 * masses for the coupled model first. */
static const char *const preset_vehicles[] = {"A", "C", "D", "quarter", "single"};

/* The damping values `d` cycles through, kN s/m^2: PHYSICS.md gives 30-100
 * for pads and ballast; 10 and 20 show a lightly damped track, 45 is the
 * soft preset's. */
const double tui_damping_steps_kns[TUI_DAMPING_STEPS] = {10.0, 20.0, 30.0, 45.0, 60.0, 100.0};

#define N_OF(a) ((int)(sizeof(a) / sizeof((a)[0])))

void tui_note_set(tui_note *n, bool warn, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(n->text, sizeof n->text, fmt, ap);
	va_end(ap);
	n->warn = warn;
}

const char *tui_season_name(tui_season s)
{
	return s == TUI_SUMMER ? "summer" : s == TUI_WINTER ? "winter" : "custom";
}

/* Axle load of a vehicle as loaded: twice its heaviest wheel. */
static double vehicle_axle_load(const rw_loads *v)
{
	double p = 0.0;
	for (int i = 0; i < v->wheel_count; i++)
		p = fmax(p, v->wheels[i].load);
	return 2.0 * p;
}

/* The current vehicle with its wheels scaled to the chosen axle load, so a
 * vehicle whose wheels differ keeps their proportions. */
void tui_model_loaded_vehicle(const tui_model *m, rw_loads *out)
{
	*out = m->vehicles[m->vehicle].loads;
	double base = vehicle_axle_load(out);
	for (int i = 0; i < out->wheel_count; i++)
		out->wheels[i].load *= base > 0.0 ? m->axle_load / base : 1.0;
}

rw_beam tui_model_nominal_beam(const rw_track_def *d)
{
	rw_beam b = {d->rail.ei, d->rail.mass + d->added_mass, d->modulus, d->damping};
	return b;
}

double tui_model_vcr(const tui_model *m)
{
	rw_beam b = tui_model_nominal_beam(&m->track_def);
	return rw_beam_critical_speed(&b);
}

double tui_model_vmax(const tui_model *m) { return TUI_SPEED_MAX_RATIO * tui_model_vcr(m); }

void tui_model_modulus_range(const tui_model *m, double *lo, double *hi)
{
	if (m->season == TUI_CUSTOM) {
		*lo = rw_mpa_to_pa(TUI_CUSTOM_MIN_MPA);
		*hi = rw_mpa_to_pa(TUI_CUSTOM_MAX_MPA);
		return;
	}
	const rw_season *s = rw_season_find(tui_season_name(m->season));
	*lo = s->modulus_lo;
	*hi = s->modulus_hi;
}

/* The track that runs: the scenario's, with the current modulus and
 * damping in track_def and the joints and random field switched. */
static void model_compose_track(tui_model *m)
{
	rw_track_def *d = &m->track_def;
	const rw_track_def *b = &m->base_track;
	d->joints = b->joints;
	d->joints.spacing = !m->joints                ? 0.0
	                    : b->joints.spacing > 0.0 ? b->joints.spacing
	                                              : TUI_JOINT_SPACING;
	d->random = b->random;
	if (m->random && !(b->random.enabled && d->modulus == b->modulus)) {
		d->random.lo = (1.0 - TUI_RANDOM_SPREAD) * d->modulus;
		d->random.hi = (1.0 + TUI_RANDOM_SPREAD) * d->modulus;
		d->random.corr = TUI_RANDOM_CORR;
	}
	d->random.enabled = m->random;
	tui_model_law(m, d);
}

/* The maxima "since the last change" start again. */
static void maxima_clear(tui_model *m)
{
	for (int j = 0; j < RW_MAX_WHEELS; j++) {
		m->force_max[j] = 0.0;
		m->lost_since[j] = false;
	}
	m->dyn_max = m->dyn_now = 0.0;
	m->force_peak = 0.0;
}

/* Rebuilds the solver's track after an input change; on failure the hint
 * says why and the caller restores the inputs. */
static bool model_apply_track(tui_model *m, tui_note *note)
{
	model_compose_track(m);
	rw_status st = rw_track_init(&m->track, &m->track_def);
	if (st == RW_OK)
		st = rw_fe_set_track(m->fe, &m->track);
	if (st != RW_OK) {
		tui_note_set(note, true, "refused: %s", rw_status_why(st));
		return false;
	}
	m->changed_at = rw_fe_time(m->fe);
	maxima_clear(m);
	return true;
}

/* The speed to size the window for when the target is v (m/s). */
static double window_speed(double v)
{
	return fmax(TUI_WINDOW_MARGIN * v, v + rw_kmh_to_ms(TUI_WINDOW_MIN_EXTRA));
}

/* Sets the solver's target speed, widening its window first (with some
 * margin, so not every key press reallocates). */
static bool model_set_target(tui_model *m, double v, tui_note *note)
{
	if (v > rw_fe_max_speed(m->fe)) {
		rw_status st = rw_fe_set_max_speed(m->fe, window_speed(v));
		if (st != RW_OK) {
			tui_note_set(note, true, "speed %.0f km/h refused: %s", rw_ms_to_kmh(v),
			             rw_status_why(st));
			return false;
		}
	}
	rw_fe_set_speed(m->fe, v);
	m->target = v;
	return true;
}

/* After the critical speed changed: keep the target inside the range. */
static void model_clamp_target(tui_model *m, tui_note *note)
{
	double vmax = tui_model_vmax(m);
	if (m->target > vmax) {
		model_set_target(m, vmax, note);
		tui_note_set(note, false, "speed lowered to %.0f km/h = 1.5 v_cr of the new track",
		             rw_ms_to_kmh(vmax));
	}
}

static void time_clear(tui_model *m)
{
	m->time_head = m->time_count = 0;
	m->last_sample = -1.0;
}

void tui_model_changed(tui_model *m)
{
	m->changed_at = rw_fe_time(m->fe);
	time_clear(m);
	maxima_clear(m);
}

/* Builds the solver for the current inputs at the starting position. */
static rw_status model_build(tui_model *m)
{
	model_compose_track(m);
	rw_status st = rw_track_init(&m->track, &m->track_def);
	if (st != RW_OK)
		return st;
	tui_model_loaded_vehicle(m, &m->veh);
	rw_fe_def def = scenario_fe_def(&m->start.scn, 0.0);
	def.speed = m->target;
	def.max_speed = window_speed(m->target);
	def.accel = m->accel;
	rw_fe *fe = NULL;
	st = rw_fe_create(&fe, &m->track, &m->veh, &def);
	if (st != RW_OK)
		return st;
	rw_fe_destroy(m->fe);
	m->fe = fe;
	m->steady_ok = false;
	m->steady_key[0] = -1.0;
	m->changed_at = 0.0;
	time_clear(m);
	maxima_clear(m);
	return RW_OK;
}

/* Inputs from the starting scenario. */
static void model_inputs_from_start(tui_model *m, int vehicle)
{
	const scenario *s = &m->start.scn;
	m->vehicle = vehicle;
	m->axle_load = vehicle_axle_load(&s->vehicle.loads);
	m->season = strcmp(s->season, "summer") == 0   ? TUI_SUMMER
	            : strcmp(s->season, "winter") == 0 ? TUI_WINTER
	                                               : TUI_CUSTOM;
	m->base_track = s->track;
	m->track_def = s->track;
	m->joints = s->track.joints.spacing > 0.0;
	m->random = s->track.random.enabled;
	m->target = s->speed;
	m->accel = m->start.accel;
	m->wheel = 0;
	m->support = s->track.support.law;
	tui_coupled_defaults(m);
}

static int model_find_vehicle(const tui_model *m, const char *spec)
{
	for (int i = 0; i < m->vehicle_count; i++)
		if (strcasecmp(m->vehicle_names[i], spec) == 0)
			return i;
	return -1;
}

int tui_model_init(tui_model *m, const scenario *scn, double accel, diag *d)
{
	memset(m, 0, sizeof *m);
	m->start.scn = *scn;
	m->start.accel = accel;
	for (int i = 0; i < N_OF(preset_vehicles); i++) {
		char err[320];
		if (vehicle_load(preset_vehicles[i], &m->vehicles[i], err, sizeof err) != CONFIG_OK)
			return diag_fail(d, "built-in vehicle %s: %s", preset_vehicles[i], err);
		snprintf(m->vehicle_names[i], sizeof m->vehicle_names[i], "%s", preset_vehicles[i]);
	}
	m->vehicle_count = N_OF(preset_vehicles);
	int v = model_find_vehicle(m, scn->vehicle_spec);
	if (v < 0) { /* a file or --loads: one more entry of the cycle */
		v = m->vehicle_count++;
		m->vehicles[v] = scn->vehicle;
		/* a file is known by its name, so it is not taken for a preset */
		const char *slash = strrchr(scn->vehicle_spec, '/');
		snprintf(m->vehicle_names[v], sizeof m->vehicle_names[v], "%.31s",
		         slash ? slash + 1 : scn->vehicle_spec);
	}
	/* a preset keeps its own loads in the list; --axle-load comes in
	 * through axle_load, read off the scenario's vehicle */
	model_inputs_from_start(m, v);
	if (m->target > tui_model_vmax(m))
		return diag_usage(d,
		                  "--speed %g km/h: above the explorer's range, 1.5 times the "
		                  "critical speed %.0f km/h of this track (at most %.0f km/h)",
		                  rw_ms_to_kmh(m->target), rw_ms_to_kmh(tui_model_vcr(m)),
		                  rw_ms_to_kmh(tui_model_vmax(m)));
	rw_status st = model_build(m);
	if (st != RW_OK) {
		rw_beam b = tui_model_nominal_beam(&m->track_def);
		return scenario_solver_error(scn, &b, st, d);
	}
	m->series_now = -1;
	for (int i = 0; i < TUI_SERIES; i++)
		m->series[i].used = false;
	return EXIT_OK;
}

void tui_model_free(tui_model *m)
{
	rw_fe_destroy(m->fe);
	m->fe = NULL;
}

bool tui_model_reset(tui_model *m, tui_note *note)
{
	int v = model_find_vehicle(m, m->start.scn.vehicle_spec);
	model_inputs_from_start(m, v < 0 ? m->vehicle_count - 1 : v);
	rw_status st = model_build(m);
	if (st != RW_OK) {
		tui_note_set(note, true, "reset failed: %s", rw_status_why(st));
		return false;
	}
	tui_note_set(note, false, "reset to the starting scenario (the gathered curves are kept)");
	return true;
}

bool tui_model_speed_step(tui_model *m, double kmh, tui_note *note)
{
	const double vmax = tui_model_vmax(m), vcr = tui_model_vcr(m);
	double v = m->target + rw_kmh_to_ms(kmh);
	if (v > vmax) {
		if (m->target >= vmax * (1.0 - 1e-9)) {
			tui_note_set(note, true,
			             "speed stops at %.0f km/h: 1.5 x the critical speed %.0f km/h"
			             " of this track",
			             rw_ms_to_kmh(vmax), rw_ms_to_kmh(vcr));
			return false;
		}
		v = vmax;
	}
	if (v < 0.0) {
		if (m->target <= 0.0) {
			tui_note_set(note, true,
			             "speed stops at 0 km/h: the locomotive stands still");
			return false;
		}
		v = 0.0;
	}
	if (!model_set_target(m, v, note))
		return false;
	maxima_clear(m); /* the maxima are of the speed set */
	return true;
}

bool tui_model_season_next(tui_model *m, tui_note *note)
{
	tui_season old = m->season;
	double old_k = m->track_def.modulus;
	m->season = (tui_season)((m->season + 1) % 3);
	if (m->season != TUI_CUSTOM)
		m->track_def.modulus = rw_season_find(tui_season_name(m->season))->modulus;
	else
		m->track_def.modulus = fmin(fmax(old_k, rw_mpa_to_pa(TUI_CUSTOM_MIN_MPA)),
		                            rw_mpa_to_pa(TUI_CUSTOM_MAX_MPA));
	if (!model_apply_track(m, note)) {
		m->season = old;
		m->track_def.modulus = old_k;
		return false;
	}
	double lo, hi;
	tui_model_modulus_range(m, &lo, &hi);
	tui_note_set(note, false, "%s: modulus %.0f MPa ([ ] within %.0f-%.0f MPa)",
	             tui_season_name(m->season), rw_pa_to_mpa(m->track_def.modulus),
	             rw_pa_to_mpa(lo), rw_pa_to_mpa(hi));
	model_clamp_target(m, note);
	return true;
}

/* Step of `[`/`]`, MPa: fine inside the narrow winter range, coarser as
 * the custom modulus grows. */
static double modulus_step_mpa(const tui_model *m, double mpa, int dir)
{
	if (m->season == TUI_WINTER)
		return TUI_WINTER_STEP_MPA;
	if (m->season == TUI_SUMMER)
		return TUI_SUMMER_STEP_MPA;
	double probe = dir > 0 ? mpa : mpa - 1e-9;
	return probe < 10.0 ? 1.0 : probe < 40.0 ? 2.0 : probe < 100.0 ? 5.0 : 10.0;
}

bool tui_model_modulus_step(tui_model *m, int dir, tui_note *note)
{
	double lo, hi, old = m->track_def.modulus;
	tui_model_modulus_range(m, &lo, &hi);
	double mpa = rw_pa_to_mpa(old);
	double k = rw_mpa_to_pa(mpa + dir * modulus_step_mpa(m, mpa, dir));
	const char *why = m->season == TUI_CUSTOM ? "of the custom range"
	                                          : "of the season's range (paper Table 1)";
	if ((dir > 0 && old >= hi * (1.0 - 1e-9)) || (dir < 0 && old <= lo * (1.0 + 1e-9))) {
		tui_note_set(note, true, "modulus stops at %.0f MPa: the %s end %s%s",
		             rw_pa_to_mpa(old), dir > 0 ? "top" : "bottom", why,
		             m->season == TUI_CUSTOM ? "" : "; s to custom for more");
		return false;
	}
	m->track_def.modulus = fmin(fmax(k, lo), hi);
	if (!model_apply_track(m, note)) {
		m->track_def.modulus = old;
		return false;
	}
	model_clamp_target(m, note);
	return true;
}

bool tui_model_axle_step(tui_model *m, int dir, tui_note *note)
{
	double kn = rw_n_to_kn(m->axle_load) + dir * TUI_AXLE_LOAD_STEP;
	if (kn > TUI_AXLE_LOAD_MAX_KN + 1e-9 || kn < TUI_AXLE_LOAD_MIN_KN - 1e-9) {
		tui_note_set(note, true, "axle load stops at %.0f kN: the range is %.0f-%.0f kN",
		             rw_n_to_kn(m->axle_load), TUI_AXLE_LOAD_MIN_KN, TUI_AXLE_LOAD_MAX_KN);
		return false;
	}
	if (m->coupled && dir < 0) { /* the body's mass scales: it cannot go below none */
		rw_vehicle_def bare = m->vehicles[m->vehicle].body_def;
		bare.body_mass = 0.0;
		double lo = rw_vehicle_def_axle_load(&bare);
		if (rw_kn_to_n(kn) <= lo) {
			tui_note_set(note, true,
			             "axle load stops at %.0f kN: the bogies and wheelsets of %s "
			             "alone put %.1f kN on an axle",
			             rw_n_to_kn(m->axle_load), m->vehicle_names[m->vehicle],
			             rw_n_to_kn(lo));
			return false;
		}
	}
	double old = m->axle_load;
	m->axle_load = rw_kn_to_n(kn);
	if (m->coupled) { /* the body's mass scaled to the axle load, at the commit */
		tui_coupled_request(m);
		return true;
	}
	rw_loads v;
	tui_model_loaded_vehicle(m, &v);
	rw_status st = rw_fe_update_loads(m->fe, &v);
	if (st != RW_OK) {
		m->axle_load = old;
		tui_note_set(note, true, "axle load refused: %s", rw_status_why(st));
		return false;
	}
	m->veh = v;
	m->steady_ok = false;
	m->changed_at = rw_fe_time(m->fe);
	maxima_clear(m);
	return true;
}

bool tui_model_vehicle_next(tui_model *m, tui_note *note)
{
	int old = m->vehicle;
	double old_load = m->axle_load;
	m->vehicle = (m->vehicle + 1) % m->vehicle_count;
	/* the coupled model takes only the vehicles with masses */
	while (m->coupled && !m->vehicles[m->vehicle].has_masses && m->vehicle != old)
		m->vehicle = (m->vehicle + 1) % m->vehicle_count;
	m->axle_load = vehicle_axle_load(&m->vehicles[m->vehicle].loads);
	if (m->coupled) {
		if (m->vehicle == old) {
			tui_note_set(
			    note, true,
			    "no other vehicle has masses for the coupled model (m: constant "
			    "loads)");
			m->axle_load = old_load;
			return false;
		}
		tui_coupled_request(m);
		tui_note_set(note, false, "coupled vehicle %s at its own axle load, %.0f kN: %s",
		             m->vehicle_names[m->vehicle], rw_n_to_kn(m->axle_load),
		             m->vehicles[m->vehicle].description);
		return true;
	}
	rw_loads v;
	tui_model_loaded_vehicle(m, &v);
	rw_status st = rw_fe_set_loads(m->fe, &v);
	if (st != RW_OK) {
		m->vehicle = old;
		m->axle_load = old_load;
		tui_note_set(note, true, "vehicle refused: %s", rw_status_why(st));
		return false;
	}
	m->veh = v;
	m->steady_ok = false;
	if (m->wheel >= v.wheel_count)
		m->wheel = 0;
	tui_model_changed(m);
	tui_note_set(note, false, "vehicle %s at its own axle load, %.0f kN: %s",
	             m->vehicle_names[m->vehicle], rw_n_to_kn(m->axle_load),
	             m->vehicles[m->vehicle].description);
	return true;
}

bool tui_model_damping_next(tui_model *m, tui_note *note)
{
	double old = m->track_def.damping, kns = rw_ns_to_kns(old);
	double next = tui_damping_steps_kns[0];
	for (int i = 0; i < N_OF(tui_damping_steps_kns); i++)
		if (tui_damping_steps_kns[i] > kns + 1e-9) {
			next = tui_damping_steps_kns[i];
			break;
		}
	m->track_def.damping = rw_kns_to_ns(next);
	if (!model_apply_track(m, note)) {
		m->track_def.damping = old;
		return false;
	}
	rw_beam b = tui_model_nominal_beam(&m->track_def);
	tui_note_set(note, false,
	             "damping %.0f kN s/m^2 = %.3f of critical (d cycles 10, 20, 30, "
	             "45, 60, 100)",
	             next, b.damping / rw_beam_critical_damping(&b));
	return true;
}

bool tui_model_joints_toggle(tui_model *m, tui_note *note)
{
	m->joints = !m->joints;
	if (!model_apply_track(m, note)) {
		m->joints = !m->joints;
		return false;
	}
	/* the dips sit on the joints: the coupled vehicle starts again on them */
	if (m->coupled && m->irr.dip_mrad > 0.0)
		tui_coupled_request(m);
	if (m->joints)
		tui_note_set(note, false,
		             "rail joints every %.1f m (zone %.2f m, k x %.2f at the "
		             "bar edges, x %.2f under the bars)",
		             m->track_def.joints.spacing, m->track_def.joints.zone,
		             m->track_def.joints.dip, m->track_def.joints.bar);
	else
		tui_note_set(note, false, "continuously welded rail: no joints");
	return true;
}

bool tui_model_random_toggle(tui_model *m, tui_note *note)
{
	m->random = !m->random;
	if (!model_apply_track(m, note)) {
		m->random = !m->random;
		return false;
	}
	if (m->random)
		tui_note_set(note, false, "random k between %.0f and %.0f MPa, correlation %.1f m",
		             rw_pa_to_mpa(m->track_def.random.lo),
		             rw_pa_to_mpa(m->track_def.random.hi), m->track_def.random.corr);
	else
		tui_note_set(note, false, "random stiffness off: k = %.0f MPa",
		             rw_pa_to_mpa(m->track_def.modulus));
	return true;
}

bool tui_model_support_next(tui_model *m, tui_note *note)
{
	rw_support_law old = m->support;
	m->support = (rw_support_law)((m->support + 1) % 3);
	if (!model_apply_track(m, note)) {
		m->support = old;
		return false;
	}
	const rw_support *s = &m->track_def.support;
	if (m->support == RW_SUPPORT_LINEAR)
		tui_note_set(note, false, "linear support: q = k w");
	else if (m->support == RW_SUPPORT_TENSIONLESS)
		tui_note_set(note, false,
		             "tensionless support: no reaction where the sleepers lift off");
	else
		tui_note_set(note, false,
		             "hardening support: tangent from k0 %.1f MPa at no load to k from "
		             "w0 %.0f mm",
		             rw_pa_to_mpa(s->k0), rw_m_to_mm(s->w0));
	return true;
}

bool tui_model_wheel_next(tui_model *m, int dir, tui_note *note)
{
	int n = m->veh.wheel_count;
	m->wheel = ((m->wheel + dir) % n + n) % n;
	time_clear(m);
	tui_note_set(note, false, "w(t) under wheel %d of %d (%.2f m behind the leading wheel)",
	             m->wheel + 1, n, -m->veh.wheels[m->wheel].offset);
	return true;
}

long tui_model_advance(tui_model *m, long want, double deadline, double (*now_fn)(void),
                       const tui_watch *watch, bool *capped, tui_note *note)
{
	const double dt = rw_fe_dt(m->fe);
	/* the coupled vehicle is read after every step (a flat's impact lasts
	 * a few of them: its peak must not fall between two readings) */
	const bool coupled = rw_fe_vehicle(m->fe) != NULL;
	/* bounded before the conversion, and so that the deadline is looked at
	 * often enough: --dt 1e-40 makes 2e37 steps a sample */
	const long chunk =
	    coupled ? 1 : (long)fmin(fmax(1.0, floor(TUI_SAMPLE_DT / dt)), TUI_CHUNK_MAX);
	long done = 0;
	*capped = false;
	while (done < want) {
		long n = want - done < chunk ? want - done : chunk;
		if (watch)
			n = watch->steps(watch->ctx, m->fe, n);
		rw_status st = rw_fe_step(m->fe, (int)n);
		if (st != RW_OK) {
			tui_note_set(note, true, "the solver stopped: %s; paused (0 resets)",
			             rw_status_why(st));
			return -1;
		}
		done += n;
		if (watch)
			watch->stepped(watch->ctx, m->fe);
		if (coupled)
			tui_coupled_read(m);
		tui_model_record_time(m);
		if (done < want && now_fn() > deadline) {
			*capped = true;
			break;
		}
	}
	return done;
}

void tui_model_observe(tui_model *m, double deadline, double (*now_fn)(void))
{
	if (!rw_fe_vehicle(m->fe))
		tui_coupled_read(m); /* the constant loads, for the panels */
	tui_coupled_observe(m);
	m->metrics_ok = rw_fe_metrics(m->fe, &m->metrics) == RW_OK;
	const double v = rw_fe_speed(m->fe);
	m->local = rw_track_beam_at(&m->track, rw_fe_position(m->fe));
	double key[3] = {v, m->local.modulus, m->local.damping};
	if (memcmp(key, m->steady_key, sizeof key) != 0 || !m->steady_ok) {
		memcpy(m->steady_key, key, sizeof key);
		m->steady_ok = rw_steady_init(&m->steady, &m->local, v) == RW_OK &&
		               rw_steady_metrics(&m->steady, &m->track_def, &m->veh,
		                                 &m->steady_metrics) == RW_OK;
	}
	tui_series *s = tui_model_series(m);
	/* the start and every change but speed set off a transient: leave
	 * it out of the curve of max deflection against speed */
	if (m->metrics_ok && rw_fe_time(m->fe) - m->changed_at > TUI_SETTLE_S) {
		int bin = (int)(v / s->vmax * TUI_SPEED_BINS);
		if (bin >= 0 && bin < TUI_SPEED_BINS) {
			s->fe[bin] = (float)m->metrics.max_deflection;
			/* the largest force in the bin: a flat's blows come and go */
			if (m->coupled &&
			    (isnan(s->force[bin]) || m->force_peak > (double)s->force[bin]))
				s->force[bin] = (float)m->force_peak;
		}
	}
	m->force_peak = 0.0;
	tui_model_series_exact(m, s, deadline, now_fn);
}
