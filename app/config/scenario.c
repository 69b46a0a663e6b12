/* railwave app: options and files into a scenario. */
#include "config/scenario.h"

#include "config/assets.h"
#include "cli/diag.h"
#include "config/ini_read.h"
#include "config/track_ini.h"
#include "railwave/alloc.h"
#include "railwave/units.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* A copy of src that always fits dst, for names kept in fixed fields. */
static void scenario_copy(char *dst, size_t cap, const char *src)
{
	snprintf(dst, cap, "%.*s", (int)(cap - 1), src);
}

/* --track, or the built-in default track. */
static int scenario_track(const phys_opts *o, scenario *s, diag *d)
{
	track_desc *t = rw_alloc_zero(1, sizeof *t);
	if (!t)
		return diag_fail(d, "out of memory");
	char err[320];
	config_status st = o->track ? track_load(o->track, t, err, sizeof err)
	                            : track_load_default(t, err, sizeof err);
	if (st != CONFIG_OK) {
		rw_free(t);
		if (o->track)
			return diag_set(d, config_exit(st), "--track '%s': %s", o->track, err);
		return diag_fail(d, "built-in default track: %s", err);
	}
	s->track = t->def;
	/* a preset is known by its own spelling, a file by its path */
	bool is_file = o->track && assets_is_file_spec(o->track);
	scenario_copy(s->track_name, sizeof s->track_name, is_file ? o->track : t->name);
	scenario_copy(s->season, sizeof s->season, t->season);
	s->track_lines = t->lines;
	rw_free(t);
	return EXIT_OK;
}

/* --rail, --ei, --rail-mass, --w-foot, --w-head. */
static int scenario_rail(const phys_opts *o, scenario *s, diag *d)
{
	if (o->rail) {
		const rw_rail *r = rw_rail_find(o->rail);
		if (!r)
			return diag_usage(d, "--rail '%s': unknown rail (expected R65 or UIC60)",
			                  o->rail);
		s->track.rail = *r;
	}
	if (o->has_ei)
		s->track.rail.ei = rw_mnm2_to_nm2(o->ei);
	if (o->has_rail_mass)
		s->track.rail.mass = o->rail_mass;
	if (o->has_w_foot)
		s->track.rail.w_foot = rw_cm3_to_m3(o->w_foot);
	if (o->has_w_head)
		s->track.rail.w_head = rw_cm3_to_m3(o->w_head);
	if (o->has_rail_model)
		s->track.rail_model = o->rail_model;
	return EXIT_OK;
}

static int scenario_set_season(scenario *s, const char *what, const char *name, diag *d)
{
	const rw_season *season = rw_season_find(name);
	if (!season)
		return diag_usage(d, "%s '%s': unknown season (expected summer or winter)", what,
		                  name);
	s->track.modulus = season->modulus;
	scenario_copy(s->season, sizeof s->season, season->name);
	return EXIT_OK;
}

/* A layered track: --sleepers places its rail seats; its modulus is its
 * layers' own static modulus over the (final) spacing unless a season or
 * a modulus is given, by the options or the file; its Winkler damping does
 * not act (0; --damping is refused by scenario_check_structure). */
static int scenario_structure(const phys_opts *o, scenario *s)
{
	rw_track_def *t = &s->track;
	if (!t->layers.enabled)
		return EXIT_OK;
	if (o->has_sleepers)
		t->layers.sleepers = o->sleepers;
	if (!o->season && !o->has_modulus && !s->track_lines.modulus)
		t->modulus = rw_layers_modulus(&t->layers, t->sleeper_spacing);
	if (!o->has_damping)
		t->damping = 0.0;
	return EXIT_OK;
}

/* --season, --modulus: a season alone gives its default; both together
 * must agree; a modulus alone is a custom value. */
static int scenario_foundation(const phys_opts *o, scenario *s, diag *d)
{
	if (o->season) {
		int rc = scenario_set_season(s, "--season", o->season, d);
		if (rc)
			return rc;
		if (o->has_modulus) {
			const rw_season *season = rw_season_find(o->season);
			char why[160];
			if (!track_modulus_in_season(season, rw_mpa_to_pa(o->modulus), why,
			                             sizeof why))
				return diag_usage(d, "--modulus '%g' with --season %s: %s",
				                  o->modulus, season->name, why);
			s->track.modulus = rw_mpa_to_pa(o->modulus);
		}
	} else if (o->has_modulus) {
		s->track.modulus = rw_mpa_to_pa(o->modulus);
		scenario_copy(s->season, sizeof s->season, "custom");
	}
	if (o->has_damping)
		s->track.damping = rw_kns_to_ns(o->damping);
	if (o->has_added_mass)
		s->track.added_mass = o->added_mass;
	if (o->has_sleeper)
		s->track.sleeper_spacing = o->sleeper;
	return scenario_structure(o, s);
}

/* One "A:B" pair of numbers from a list option; item is 1-based. */
static int scenario_pair(const char *what, const char *text, int item, char *field,
                         const char *names[2], const num_spec *specs[2], double out[2], diag *d)
{
	char buf[128], *f[3];
	int n = text_split(field, ':', buf, sizeof buf, f, 3);
	if (n != 2)
		return diag_usage(d, "%s '%s': item %d '%s': expected %s:%s", what, text, item,
		                  text_trim(field), names[0], names[1]);
	for (int i = 0; i < 2; i++) {
		int rc = opt_item_number(d, text_trim(f[i]), specs[i], &out[i],
		                         "%s '%s': item %d: %s", what, text, item, names[i]);
		if (rc)
			return rc;
	}
	return EXIT_OK;
}

/* --loads "OFFSET:KN,...": explicit wheel loads on this rail. */
static int scenario_loads(const char *text, vehicle_desc *out, diag *d)
{
	static const char *names[2] = {"OFFSET_M", "LOAD_KN"};
	const num_spec *specs[2] = {&NUM_OFFSET, &NUM_WHEEL_LOAD};
	char buf[4096], *items[RW_MAX_WHEELS + 1];
	int n = text_split(text, ',', buf, sizeof buf, items, RW_MAX_WHEELS + 1);
	if (n < 0 || n > RW_MAX_WHEELS)
		return diag_usage(d, "--loads '%.40s...': at most %d wheels", text, RW_MAX_WHEELS);
	rw_wheel wheels[RW_MAX_WHEELS];
	for (int i = 0; i < n; i++) {
		double v[2];
		int rc = scenario_pair("--loads", text, i + 1, items[i], names, specs, v, d);
		if (rc)
			return rc;
		wheels[i].offset = v[0];
		wheels[i].load = rw_kn_to_n(v[1]);
	}
	memset(out, 0, sizeof *out);
	rw_status st = rw_loads_from_wheels(&out->loads, "loads", wheels, n);
	if (st != RW_OK)
		return diag_usage(d, "--loads '%s': %s", text, rw_status_why(st));
	scenario_copy(out->description, sizeof out->description, "explicit wheel loads (--loads)");
	return EXIT_OK;
}

int scenario_load_vehicle(const char *what, const char *spec, bool has_axle_load,
                          double axle_load_kn, vehicle_desc *out, diag *d)
{
	char err[320];
	config_status st = vehicle_load(spec, out, err, sizeof err);
	if (st != CONFIG_OK)
		return diag_set(d, config_exit(st), "%s '%s': %s", what, spec, err);
	if (has_axle_load) {
		rw_loads_set_axle_load(&out->loads, rw_kn_to_n(axle_load_kn));
		if (out->has_formula)
			out->formula.axle_load = rw_kn_to_n(axle_load_kn);
	}
	return EXIT_OK;
}

/* --vehicle or --loads, then --axle-load. */
static int scenario_vehicle(const phys_opts *o, scenario *s, diag *d)
{
	if (o->loads) {
		if (o->vehicle)
			return diag_usage(d, "--loads '%s' with --vehicle '%s': give one of them",
			                  o->loads, o->vehicle);
		if (o->has_axle_load)
			return diag_usage(
			    d,
			    "--axle-load '%g' with --loads: the loads already give every "
			    "wheel's load",
			    o->axle_load);
		scenario_copy(s->vehicle_spec, sizeof s->vehicle_spec, "loads");
		return scenario_loads(o->loads, &s->vehicle, d);
	}
	const char *spec = o->vehicle ? o->vehicle : SCENARIO_DEFAULT_VEHICLE;
	scenario_copy(s->vehicle_spec, sizeof s->vehicle_spec, spec);
	return scenario_load_vehicle("--vehicle", spec, o->has_axle_load, o->axle_load, &s->vehicle,
	                             d);
}

int scenario_resolve_values(const phys_opts *o, scenario *out, diag *d)
{
	memset(out, 0, sizeof *out);
	int rc = scenario_track(o, out, d);
	if (!rc)
		rc = scenario_rail(o, out, d);
	if (!rc)
		rc = scenario_foundation(o, out, d);
	if (!rc)
		rc = scenario_vehicle(o, out, d);
	if (rc)
		return rc;
	out->speed = rw_kmh_to_ms(o->has_speed ? o->speed : SCENARIO_DEFAULT_SPEED_KMH);
	out->element = o->has_element ? o->element : 0.0;
	out->dt = o->has_dt ? o->dt : 0.0;
	return EXIT_OK;
}

/* The values, what their combination refuses, and the pads against the
 * modulus the track asks of them. */
static int scenario_resolve_in(const phys_opts *o, bool frequency_domain, scenario *s, diag *d)
{
	int rc = scenario_resolve_values(o, s, d);
	if (!rc)
		rc = scenario_check_structure(o, s, frequency_domain, d);
	return rc;
}

int scenario_resolve(const phys_opts *o, scenario *s, diag *d)
{
	int rc = scenario_resolve_in(o, false, s, d);
	if (!rc)
		rc = scenario_check_modulus(o, s, d);
	return rc;
}

static int scenario_segment_cmp(const void *a, const void *b)
{
	const rw_segment *sa = a, *sb = b;
	return (sa->x > sb->x) - (sa->x < sb->x);
}

/* --modulus-profile "X:MPA,...": replaces the track's segments. */
static int scenario_modulus_profile(scenario *s, const char *text, diag *d)
{
	static const char *names[2] = {"X_M", "MODULUS_MPA"};
	const num_spec *specs[2] = {&NUM_POSITION, &NUM_MODULUS};
	char *buf = rw_alloc_array(strlen(text) + 1, 1);
	char **items = rw_alloc_array(RW_MAX_SEGMENTS + 1, sizeof *items);
	if (!buf || !items) {
		rw_free(buf);
		rw_free(items);
		return diag_fail(d, "out of memory");
	}
	int rc = EXIT_OK;
	int n = text_split(text, ',', buf, strlen(text) + 1, items, RW_MAX_SEGMENTS + 1);
	if (n < 0 || n > RW_MAX_SEGMENTS)
		rc = diag_usage(d, "--modulus-profile: at most %d segments", RW_MAX_SEGMENTS);
	for (int i = 0; !rc && i < n; i++) {
		double v[2];
		rc = scenario_pair("--modulus-profile", text, i + 1, items[i], names, specs, v, d);
		s->track.segments[i] = (rw_segment){v[0], rw_mpa_to_pa(v[1]), -1.0};
	}
	rw_free(buf);
	rw_free(items);
	if (rc)
		return rc;
	qsort(s->track.segments, (size_t)n, sizeof s->track.segments[0], scenario_segment_cmp);
	for (int i = 1; i < n; i++)
		if (s->track.segments[i].x == s->track.segments[i - 1].x)
			return diag_usage(d,
			                  "--modulus-profile '%s': two segments start at x = %g m",
			                  text, s->track.segments[i].x);
	s->track.segment_count = n;
	return EXIT_OK;
}

/* --random-stiffness "LO:HI:CORR_M:SEED". */
static int scenario_random(scenario *s, const char *text, diag *d)
{
	static const char *form = "LO_MPA:HI_MPA:CORR_M:SEED";
	char buf[256], *f[5];
	int n = text_split(text, ':', buf, sizeof buf, f, 5);
	if (n != 4)
		return diag_usage(d, "--random-stiffness '%s': expected %s", text, form);
	const num_spec *specs[3] = {&NUM_MODULUS, &NUM_MODULUS, &NUM_CORR};
	const char *names[3] = {"LO_MPA", "HI_MPA", "CORR_M"};
	double v[3];
	for (int i = 0; i < 3; i++) {
		int rc = opt_item_number(d, f[i], specs[i], &v[i], "--random-stiffness '%s': %s",
		                         text, names[i]);
		if (rc)
			return rc;
	}
	if (v[1] <= v[0])
		return diag_usage(d, "--random-stiffness '%s': HI_MPA %g must exceed LO_MPA %g",
		                  text, v[1], v[0]);
	char *end = NULL;
	errno = 0;
	unsigned long long seed = strtoull(f[3], &end, 10);
	if (f[3][0] < '0' || f[3][0] > '9' || *end != '\0' || errno)
		return diag_usage(
		    d,
		    "--random-stiffness '%s': SEED '%s': expected a whole number, 0 or "
		    "more",
		    text, f[3]);
	s->track.random = (rw_random){
	    .enabled = true,
	    .lo = rw_mpa_to_pa(v[0]),
	    .hi = rw_mpa_to_pa(v[1]),
	    .corr = v[2],
	    .seed = (uint64_t)seed,
	};
	return EXIT_OK;
}

/* The options of a track whose support varies, on top of the resolved
 * track. */
static int scenario_apply_variation(scenario *s, const variation_opts *v, diag *d)
{
	/* the core's random field replaces the modulus of every segment */
	if (v->modulus_profile && v->random)
		return diag_usage(d,
		                  "--modulus-profile '%s' with --random-stiffness '%s': the "
		                  "random field replaces the segments' moduli; give one of them",
		                  v->modulus_profile, v->random);
	if (v->modulus_profile) {
		int rc = scenario_modulus_profile(s, v->modulus_profile, d);
		if (rc)
			return rc;
	}
	if (v->has_joints)
		s->track.joints.spacing = v->joint_spacing; /* the rest: core or track file */
	if (v->random)
		return scenario_random(s, v->random, d);
	return EXIT_OK;
}

double scenario_min_modulus(const rw_track_def *t)
{
	double k = t->random.enabled ? t->random.lo : t->modulus;
	for (int i = 0; i < t->segment_count && !t->random.enabled; i++)
		k = fmin(k, t->segments[i].modulus);
	if (t->joints.spacing > 0.0)
		k *= fmin(1.0, fmin(t->joints.dip, t->joints.bar));
	return k;
}

double scenario_max_modulus(const rw_track_def *t)
{
	double k = t->random.enabled ? t->random.hi : t->modulus;
	for (int i = 0; i < t->segment_count && !t->random.enabled; i++)
		k = fmax(k, t->segments[i].modulus);
	if (t->joints.spacing > 0.0)
		k *= fmax(1.0, fmax(t->joints.dip, t->joints.bar));
	return k;
}

/* --support, --support-k0, --support-w0, --support-friction: the
 * foundation's law. */
static int scenario_law(scenario *s, const model_opts *o, diag *d)
{
	rw_support *sp = &s->track.support;
	const char *law = model_law_name(o->law);
	if (o->law != RW_SUPPORT_HARDENING && (o->has_k0 || o->has_w0))
		return diag_usage(d, "%s %g with --support %s: it shapes --support hardening",
		                  o->has_k0 ? "--support-k0" : "--support-w0",
		                  o->has_k0 ? o->k0_mpa : o->w0_mm, law);
	sp->law = o->law;
	sp->friction = o->has_friction ? rw_kn_to_n(o->friction_kn_per_m) : 0.0;
	if (o->law != RW_SUPPORT_HARDENING)
		return EXIT_OK;
	if (!o->has_k0 || !o->has_w0)
		return diag_usage(d,
		                  "--support hardening without %s: give the modulus at no load "
		                  "(--support-k0 MPA) and the deflection where it reaches the "
		                  "track's (--support-w0 MM)",
		                  o->has_k0 ? "--support-w0" : "--support-k0");
	const double kmin = scenario_min_modulus(&s->track);
	if (!(rw_mpa_to_pa(o->k0_mpa) < kmin))
		return diag_usage(
		    d,
		    "--support-k0 %g: not below the track's smallest modulus, %.4g MPa "
		    "(expected the support to harden towards it)",
		    o->k0_mpa, rw_pa_to_mpa(kmin));
	sp->k0 = rw_mpa_to_pa(o->k0_mpa);
	sp->w0 = rw_mm_to_m(o->w0_mm);
	return EXIT_OK;
}

scenario_masses scenario_vehicle_masses(const vehicle_desc *v, double axle_load,
                                        rw_vehicle_def *out, double *bare)
{
	if (bare) {
		rw_vehicle_def alone = v->body_def;
		alone.body_mass = 0.0;
		*bare = rw_vehicle_def_axle_load(&alone);
	}
	if (!v->has_masses)
		return MASSES_NONE;
	*out = v->body_def;
	if (axle_load > 0.0 && rw_vehicle_def_set_axle_load(out, axle_load) != RW_OK)
		return MASSES_LIGHT;
	return MASSES_OK;
}

int scenario_masses_error(scenario_masses m, scenario_masses_for purpose, const char *spec,
                          const vehicle_desc *v, double axle_load_kn, double bare, diag *d)
{
	char why[200];
	if (m == MASSES_LIGHT)
		return diag_usage(
		    d,
		    purpose == MASSES_FOR_MODES
		        ? "--axle-load '%g': below what the bogies and wheelsets of "
		          "'%s' alone put on an axle, %.1f kN (the body's mass is "
		          "scaled to reach the axle load)"
		        : "--axle-load %g: below what the bogies and wheelsets of '%s' "
		          "alone put on an axle, %.1f kN (the body's mass is scaled "
		          "to reach the axle load)",
		    axle_load_kn, spec, rw_n_to_kn(bare));
	if (m != MASSES_NONE)
		return EXIT_OK;
	if (purpose == MASSES_FOR_MODES && !v->has_formula)
		return diag_usage(d,
		                  "--vehicle '%s': a [wheels] list of loads has no masses (modes "
		                  "needs a [formula] vehicle with [body], [bogie], [wheelset], "
		                  "[primary] and [secondary])",
		                  spec);
	vehicle_masses_missing(v, why, sizeof why);
	if (purpose == MASSES_FOR_MODES)
		return diag_usage(
		    d,
		    "--vehicle '%s': %s; modes needs the masses and springs (railwave "
		    "presets lists the vehicles that have them)",
		    spec, why);
	return diag_usage(d, "--model vehicle: vehicle '%s' cannot be coupled: %s", spec, why);
}

int scenario_build_vehicle(const char *spec, const rw_vehicle_def *def, rw_vehicle **out, diag *d)
{
	*out = NULL;
	rw_status st = rw_vehicle_create(out, def);
	if (st == RW_OK)
		return EXIT_OK;
	*out = NULL;
	return diag_set(d, st == RW_ERR_NOMEM ? EXIT_RUNTIME : EXIT_USAGE, "--vehicle '%s': %s",
	                spec, rw_status_why(st));
}

int scenario_couple_vehicle(const char *spec, const scenario_opts *o, vehicle_desc *v,
                            rw_vehicle_def *out, rw_vehicle **built, diag *d)
{
	*built = NULL;
	if (o->phys.loads)
		return diag_usage(
		    d, "--model vehicle with --loads: explicit wheel loads have no masses "
		       "(give --vehicle A, C, D, quarter or a file with masses)");
	const double axle_load = o->phys.has_axle_load ? rw_kn_to_n(o->phys.axle_load) : 0.0;
	double bare = 0.0;
	scenario_masses m = scenario_vehicle_masses(v, axle_load, out, &bare);
	if (m != MASSES_OK)
		return scenario_masses_error(m, MASSES_FOR_COUPLING, spec, v, o->phys.axle_load,
		                             bare, d);
	/* the loads the masses stand for, on rigid track: what the reports and
	 * the window's size go by */
	int rc = scenario_build_vehicle(spec, out, built, d);
	if (rc)
		return rc;
	rw_vehicle_static_loads(*built, &v->loads);
	return irregularity_check_vehicle(&o->irr, v->loads.wheel_count, out->wheel_radius, d);
}

/* The model's options on top of the resolved (and varied) scenario: the
 * foundation's law for either model; for --model vehicle the masses
 * (refused with what is missing), --axle-load as a scaled body mass, the
 * contact and the irregularities, which the scenario then owns. The
 * options of the coupled model without it are refused. */
static int scenario_apply_model(scenario *s, const scenario_opts *o, diag *d)
{
	s->model = MODEL_LOADS;
	s->coupling = rw_coupling_default_def();
	int rc = scenario_law(s, &o->model, d);
	if (rc)
		return rc;
	const char *coupled_only = model_coupled_option(&o->model, &o->irr);
	if (o->model.model != MODEL_VEHICLE) {
		if (coupled_only)
			return diag_usage(
			    d,
			    "%s without --model vehicle: constant loads have no contact "
			    "and feel no irregularity (give --model vehicle)",
			    coupled_only);
		return EXIT_OK;
	}
	rw_irregularity_def irr;
	if ((rc = scenario_couple_vehicle(s->vehicle_spec, o, &s->vehicle, &s->vehicle_def,
	                                  &s->coupled, d)) != EXIT_OK ||
	    (rc = irregularity_check_joints(&o->irr, s->track.joints.spacing, d)) != EXIT_OK ||
	    (rc = irregularity_build(&o->irr, &irr, &s->profile, d)) != EXIT_OK)
		return rc;
	s->model = MODEL_VEHICLE;
	s->coupling.contact = o->model.contact;
	s->coupling.irregularity = irr;
	s->profile_file = o->irr.profile;
	return EXIT_OK;
}

int scenario_build(const scenario_opts *o, scenario *s, diag *d)
{
	int rc = scenario_resolve_in(&o->phys, o->frequency_domain, s, d);
	if (!rc)
		rc = scenario_apply_variation(s, &o->var, d);
	if (!rc)
		rc = scenario_check_modulus(&o->phys, s, d);
	if (!rc)
		rc = scenario_apply_model(s, o, d);
	return rc;
}

void scenario_free(scenario *s)
{
	rw_vehicle_destroy(s->coupled);
	s->coupled = NULL;
	rail_profile_free(&s->profile);
	s->coupling.irregularity.profile_count = 0;
	s->coupling.irregularity.profile_x = s->coupling.irregularity.profile_z = NULL;
}

int scenario_parse_method(const char *what, const char *arg, scenario_method *out, diag *d)
{
	if (strcasecmp(arg, "exact") == 0)
		*out = METHOD_EXACT;
	else if (strcasecmp(arg, "fe") == 0)
		*out = METHOD_FE;
	else
		return diag_usage(d, "%s '%s': unknown method (expected exact or fe)", what, arg);
	return EXIT_OK;
}

const char *scenario_method_name(scenario_method m) { return m == METHOD_FE ? "fe" : "exact"; }
