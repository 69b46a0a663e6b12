/* railwave sweep: the grid of the options on the scenario, checked
 * before any case runs. */
#include "cli/diag.h"
#include "commands/sweep_internal.h"
#include "config/scenario.h"
#include "config/scenario_run.h"
#include "railwave/limits.h"
#include "railwave/units.h"
#include "railwave/alloc.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int sweep_vehicles(const sweep_opts *o, const scenario *base, sweep_grid *g, diag *d)
{
	if (!o->vehicles && (o->scn.phys.vehicle || o->scn.phys.loads)) {
		g->vehicles[0] = base->vehicle;
		g->vehicle_defs[0] = base->vehicle_def;
		g->models[0] = base->coupled;
		g->vehicle_count = 1;
		return EXIT_OK;
	}
	const char *list = o->vehicles ? o->vehicles : SWEEP_DEFAULT_VEHICLES;
	char buf[2048], *items[SWEEP_MAX_VEHICLES + 1];
	int n = text_split(list, ',', buf, sizeof buf, items, SWEEP_MAX_VEHICLES + 1);
	if (n < 0 || n > SWEEP_MAX_VEHICLES)
		return diag_usage(d, "--vehicles: at most %d vehicles", SWEEP_MAX_VEHICLES);
	for (int i = 0; i < n; i++) {
		if (items[i][0] == '\0')
			return diag_usage(d, "--vehicles '%s': item %d is empty", list, i + 1);
		int rc = scenario_load_vehicle("--vehicles", items[i], o->scn.phys.has_axle_load,
		                               o->scn.phys.axle_load, &g->vehicles[i], d);
		if (!rc && base->model == MODEL_VEHICLE) {
			rc = scenario_couple_vehicle(items[i], &o->scn, &g->vehicles[i],
			                             &g->vehicle_defs[i], &g->owned[i], d);
			g->models[i] = g->owned[i];
		}
		if (rc)
			return rc;
	}
	g->vehicle_count = n;
	return EXIT_OK;
}

static int sweep_foundations(const sweep_opts *o, const scenario *base, sweep_grid *g, diag *d)
{
	if (base->track.random.enabled) {
		/* the field is the foundation: k uniform in [lo, hi], its mean */
		snprintf(g->foundations[0].season, sizeof g->foundations[0].season, "random");
		g->foundations[0].modulus = 0.5 * (base->track.random.lo + base->track.random.hi);
		g->foundation_count = 1;
		return EXIT_OK;
	}
	bool explicit_one = o->scn.phys.season || o->scn.phys.has_modulus || o->scn.phys.track;
	if (!o->seasons && !o->moduli && explicit_one) {
		snprintf(g->foundations[0].season, sizeof g->foundations[0].season, "%s",
		         base->season);
		g->foundations[0].modulus = base->track.modulus;
		g->foundation_count = 1;
		return EXIT_OK;
	}
	const char *list = o->moduli ? o->moduli : o->seasons ? o->seasons : SWEEP_DEFAULT_SEASONS;
	const char *what = o->moduli ? "--moduli" : "--seasons";
	char buf[2048], *items[SWEEP_MAX_FOUNDATIONS + 1];
	int n = text_split(list, ',', buf, sizeof buf, items, SWEEP_MAX_FOUNDATIONS + 1);
	if (n < 0 || n > SWEEP_MAX_FOUNDATIONS)
		return diag_usage(d, "%s: at most %d values", what, SWEEP_MAX_FOUNDATIONS);
	for (int i = 0; i < n; i++) {
		sweep_foundation *f = &g->foundations[i];
		if (o->moduli) {
			double mpa;
			int rc = opt_item_number(d, items[i], &NUM_MODULUS, &mpa,
			                         "--moduli '%s': item %d", list, i + 1);
			if (rc)
				return rc;
			snprintf(f->season, sizeof f->season, "custom");
			f->modulus = rw_mpa_to_pa(mpa);
		} else {
			const rw_season *s = rw_season_find(items[i]);
			if (!s)
				return diag_usage(
				    d,
				    "--seasons '%s': item %d '%s': unknown season (expected "
				    "summer or winter)",
				    list, i + 1, items[i]);
			snprintf(f->season, sizeof f->season, "%s", s->name);
			f->modulus = s->modulus;
		}
		/* a layered track's ballast is scaled to each: its pads must allow it */
		char item[2200];
		snprintf(item, sizeof item, "%s '%s': item %d", what, list, i + 1);
		int rc = scenario_check_pads(base, f->modulus, item, d);
		if (rc)
			return rc;
	}
	g->foundation_count = n;
	return EXIT_OK;
}

/* "FROM:TO:STEP" (TO included) or a single speed, km/h. */
static int sweep_speeds(const sweep_opts *o, const scenario *base, sweep_grid *g, diag *d)
{
	double v[3];
	int n;
	const char *text = o->speeds ? o->speeds : SWEEP_DEFAULT_SPEEDS;
	if (!o->speeds && o->scn.phys.has_speed) {
		n = 1;
		v[0] = rw_ms_to_kmh(base->speed);
	} else {
		char buf[256], *f[4];
		n = text_split(text, ':', buf, sizeof buf, f, 4);
		if (n != 1 && n != 3)
			return diag_usage(
			    d, "--speeds '%s': expected FROM:TO:STEP in km/h, or one speed", text);
		static const num_spec step = {"km/h", 0.0, (RW_SPEED_MAX * NUM_KMH_PER_MS), true};
		const char *names[3] = {"FROM", "TO", "STEP"};
		for (int i = 0; i < n; i++) {
			int rc = opt_item_number(d, f[i], i == 2 ? &step : &NUM_SPEED, &v[i],
			                         "--speeds '%s': %s", text, names[i]);
			if (rc)
				return rc;
		}
		if (n == 3 && v[0] > v[1])
			return diag_usage(d, "--speeds '%s': FROM %g is above TO %g", text, v[0],
			                  v[1]);
	}
	double count = n == 1 ? 1.0 : floor((v[1] - v[0]) / v[2] + 1e-9) + 1.0;
	if (count > SWEEP_MAX_SPEEDS)
		return diag_usage(d, "--speeds '%s': %.0f speeds, more than %d", text, count,
		                  SWEEP_MAX_SPEEDS);
	g->speed_count = (int)count;
	g->speeds = rw_alloc_array((size_t)g->speed_count, sizeof *g->speeds);
	if (!g->speeds)
		return diag_fail(d, "out of memory");
	for (int i = 0; i < g->speed_count; i++)
		g->speeds[i] = rw_kmh_to_ms(n == 1 ? v[0] : v[0] + i * v[2]);
	return EXIT_OK;
}

uint64_t sweep_realisation_seed(uint64_t seed, long r)
{
	/* output r of splitmix64 from the seed: realisation r depends on the
	 * seed and r only, and neighbours are unrelated */
	return rw_splitmix64_at(seed, (uint64_t)r);
}

static int sweep_build(const sweep_opts *o, const scenario *base, sweep_grid *g, diag *d)
{
	int rc = sweep_vehicles(o, base, g, d);
	if (!rc)
		rc = sweep_foundations(o, base, g, d);
	if (!rc)
		rc = sweep_speeds(o, base, g, d);
	if (rc)
		return rc;
	g->case_count = (long)g->vehicle_count * g->foundation_count * g->speed_count;
	g->realisations = o->has_realisations ? o->realisations : 1;
	g->monte_carlo = o->has_realisations;
	g->master_seed = o->master_seed;
	if (g->case_count * g->realisations > SWEEP_MAX_CASES)
		return diag_usage(d, "sweep: %ld cases x %ld realisations, more than %ld runs",
		                  g->case_count, g->realisations, SWEEP_MAX_CASES);
	g->unit_count = g->case_count * g->realisations;
	g->threads = o->threads;
	g->cases = rw_alloc_zero((size_t)g->unit_count, sizeof *g->cases);
	if (!g->cases)
		return diag_fail(d, "out of memory for %ld cases", g->unit_count);
	g->shards = o->has_shard ? o->shards : 1;
	g->shard = o->has_shard ? o->shard : 0;
	g->row = rw_alloc_zero((size_t)g->unit_count, sizeof *g->row);
	g->restored = rw_alloc_zero((size_t)g->unit_count, 1);
	if (!g->row || !g->restored)
		return diag_fail(d, "out of memory for %ld units", g->unit_count);
	long k = 0;
	for (int vi = 0; vi < g->vehicle_count; vi++)
		for (int fi = 0; fi < g->foundation_count; fi++)
			for (int si = 0; si < g->speed_count; si++)
				for (long r = 0; r < g->realisations; r++)
					g->cases[k++] = (sweep_case){
					    .vehicle = vi,
					    .foundation = fi,
					    .speed = si,
					    .realisation = r,
					    .seed = sweep_realisation_seed(g->master_seed, r)};
	return EXIT_OK;
}

/* The track of one foundation of the grid; a random field drawn from the
 * seed (a realisation's; the first one's for the checks before the run). */
rw_status sweep_track(const sweep_grid *g, int foundation, uint64_t seed, rw_track_def *def,
                      rw_track *track)
{
	*def = g->base->track;
	def->modulus = g->foundations[foundation].modulus;
	if (def->random.enabled && g->monte_carlo)
		def->random.seed = sweep_realisation_seed(seed, 0); /* apart from the profile's */
	return rw_track_init(track, def);
}

/* c = 0 at or above the critical speed, refused before any case runs: the
 * FE would run the whole of its step budget and then not settle. */
int sweep_check_undamped(const sweep_grid *g, diag *d)
{
	if (scenario_layers_damped(&g->base->track))
		return EXIT_OK; /* the layers' damping acts, not the Winkler layer's */
	for (long k = 0; k < g->unit_count; k += g->realisations) {
		const sweep_case *c = &g->cases[k];
		rw_track_def def;
		rw_track track;
		if (sweep_track(g, c->foundation, c->seed, &def, &track) != RW_OK)
			continue; /* reported by sweep_check */
		rw_beam beam = rw_track_beam_at(&track, 0.0);
		double speed = g->speeds[c->speed];
		if (beam.damping > 0.0 || speed < rw_beam_critical_speed(&beam))
			continue;
		char where[64];
		snprintf(where, sizeof where, " at %g MPa", rw_pa_to_mpa(beam.modulus));
		return scenario_undamped_error("--speeds", speed, where, &beam, d);
	}
	return EXIT_OK;
}

/* How long the coupled vehicle runs after the rail settled before it is
 * measured: four e-foldings of its least damped rigid-track mode. NaN
 * when the modes found no memory. */
static double sweep_vehicle_settle(const rw_vehicle *v)
{
	rw_mode modes[RW_MAX_VEHICLE_DOFS];
	int n = rw_vehicle_modes(v, modes, RW_MAX_VEHICLE_DOFS);
	if (n == 0)
		return (double)NAN; /* out of memory (railwave/vehicle.h) */
	double rate = HUGE_VAL;     /* 1/s */
	for (int i = 0; i < n && i < RW_MAX_VEHICLE_DOFS; i++)
		rate = fmin(rate, 2.0 * M_PI * modes[i].frequency * modes[i].damping_ratio);
	double t = rate > 0.0 ? 4.0 / rate : HUGE_VAL;
	return fmin(fmax(t, SWEEP_SETTLE_MIN_S), SWEEP_SETTLE_MAX_S);
}

/* The coupled vehicles' lead-ins, each once from its modes. */
static int sweep_settle_times(sweep_grid *g, diag *d)
{
	for (int vi = 0; vi < g->vehicle_count; vi++)
		if (isnan(g->settle[vi] = sweep_vehicle_settle(g->models[vi])))
			return diag_fail(d, "out of memory");
	return EXIT_OK;
}

/* How long a case runs before it is measured: its vehicle's lead-in; with
 * constant loads over a random track (a Monte Carlo sweep), eight
 * e-foldings of the rail's own transient, whose amplitude decays as
 * exp(-c t / 2m). */
double sweep_settle_time(const sweep_grid *g, const rw_fe *fe, int vehicle)
{
	if (g->base->model == MODEL_VEHICLE)
		return g->settle[vehicle];
	rw_beam b = rw_track_beam_at(rw_fe_track(fe), rw_fe_position(fe));
	double t = b.damping > 0.0 ? 16.0 * b.mass / b.damping : HUGE_VAL;
	return fmin(fmax(t, SWEEP_SETTLE_LOADS_S), SWEEP_SETTLE_MAX_S);
}

/* --model vehicle or --realisations (the runs sweep_run_measured makes),
 * before any case runs: every speed above 0 (the run is a distance), and
 * the slowest case of each vehicle and foundation (the longest run) within
 * the work a run may take, so that its step counts are known to fit. */
static int sweep_check_vehicle_runs(const sweep_grid *g, diag *d)
{
	double slowest = HUGE_VAL;
	for (int i = 0; i < g->speed_count; i++)
		slowest = fmin(slowest, g->speeds[i]);
	if (!(slowest > 0.0))
		return diag_usage(d,
		                  "--speeds: 0 km/h with %s: the measured run of "
		                  "--distance %g m needs a speed above 0",
		                  g->base->model == MODEL_VEHICLE ? "--model vehicle"
		                                                  : "--realisations",
		                  g->distance);
	for (int vi = 0; vi < g->vehicle_count; vi++)
		for (int fi = 0; fi < g->foundation_count; fi++) {
			rw_track_def def;
			rw_track track;
			if (sweep_track(g, fi, g->cases[0].seed, &def, &track) != RW_OK)
				continue; /* reported by the case */
			const scenario_case one = {&g->vehicles[vi], g->models[vi], slowest,
			                           false, 0};
			rw_fe *fe = NULL;
			if (scenario_fe_create(g->base, &track, &one, 0.0, &fe) != RW_OK)
				continue; /* reported by the case */
			char length[160];
			const double settle = sweep_settle_time(g, fe, vi);
			double duration = settle + g->distance / slowest;
			snprintf(length, sizeof length,
			         "--distance %g m at %g km/h (after %.3g s of settling)",
			         g->distance, rw_ms_to_kmh(slowest), settle);
			int rc = scenario_check_work(g->base, fe, duration, length, d);
			rw_fe_destroy(fe);
			if (rc)
				return rc;
		}
	return EXIT_OK;
}

/* The grid of the options on the scenario base, checked before any case
 * runs. */
static int sweep_build_grid(const sweep_opts *o, const scenario *base, sweep_grid *g, diag *d)
{
	rw_track track;
	int rc = scenario_track_init(base, &track, d);
	if (rc)
		return rc;
	bool random_only = base->track.random.enabled && base->track.segment_count == 0 &&
	                   base->track.joints.spacing == 0.0;
	if (base->model != MODEL_VEHICLE && !rw_track_is_uniform(&track) &&
	    !(o->has_realisations && random_only))
		return diag_usage(d,
		                  "sweep: track '%s' is not uniform (segments, joints or a random "
		                  "field); a sweep needs uniform track",
		                  base->track_name);
	if (base->model == MODEL_VEHICLE && base->track.random.enabled && !o->has_realisations)
		return diag_usage(d,
		                  "sweep --model vehicle: track '%s' has a random modulus field, "
		                  "which would replace the grid's foundations",
		                  base->track_name);
	if (base->model != MODEL_VEHICLE && o->method == METHOD_EXACT &&
	    !rw_track_is_linear(&track))
		return diag_usage(
		    d,
		    "sweep --method exact with --support %s%s: the exact steady state "
		    "needs a linear support without friction (give --method fe)",
		    model_law_name(base->track.support.law),
		    base->track.support.friction > 0.0 ? " and --support-friction" : "");
	if (base->model != MODEL_VEHICLE && o->method == METHOD_EXACT && !o->has_realisations &&
	    base->track.layers.enabled && base->track.layers.sleepers == RW_SLEEPERS_DISCRETE)
		return diag_usage(d, "sweep --method exact with discrete sleepers: a discrete "
		                     "track has no steady state in the moving frame (give --method "
		                     "fe, or --sleepers smeared)");
	g->base = base;
	g->method = base->model == MODEL_VEHICLE || o->has_realisations ? METHOD_FE : o->method;
	g->distance = o->has_distance ? o->distance : SWEEP_DEFAULT_DISTANCE;
	rc = sweep_build(o, base, g, d);
	if (!rc && base->model == MODEL_VEHICLE)
		rc = sweep_settle_times(g, d);
	if (!rc)
		rc = sweep_check_undamped(g, d);
	if (!rc && (base->model == MODEL_VEHICLE || g->monte_carlo))
		rc = sweep_check_vehicle_runs(g, d);
	return rc;
}

int sweep_prepare(const sweep_opts *o, sweep_result *res, diag *d)
{
	memset(res, 0, sizeof *res);
	res->base = rw_alloc_zero(1, sizeof *res->base);
	res->grid = rw_alloc_zero(1, sizeof *res->grid);
	if (!res->base || !res->grid)
		return diag_fail(d, "out of memory");
	int rc = scenario_build(&o->scn, res->base, d);
	if (!rc)
		rc = sweep_build_grid(o, res->base, res->grid, d);
	/* where a measured profile ends: every run must stay on it */
	res->grid->profile_lo = res->grid->profile_hi = 0.0;
	const rail_profile *p = &res->base->profile;
	if (!rc && res->base->profile_file && p->count >= 2) {
		res->grid->profile_lo = p->x[0];
		res->grid->profile_hi = p->x[p->count - 1];
	}
	return rc;
}

void sweep_result_free(sweep_result *res)
{
	if (res->grid) {
		rw_free(res->grid->speeds);
		rw_free(res->grid->cases);
		for (long u = 0; res->grid->row && u < res->grid->unit_count; u++)
			rw_free(res->grid->row[u]);
		rw_free(res->grid->row);
		rw_free(res->grid->restored);
		for (int i = 0; i < SWEEP_MAX_VEHICLES; i++)
			rw_vehicle_destroy(res->grid->owned[i]);
	}
	rw_free(res->grid);
	if (res->base)
		scenario_free(res->base);
	rw_free(res->base);
	memset(res, 0, sizeof *res);
}
