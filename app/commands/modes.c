/* railwave modes: the vehicle's natural modes on rigid track, the
 * wheelset's P2 frequency on the track, and the speeds at which the
 * periodic excitations meet them. */
#include "commands/modes.h"
#include "railwave/alloc.h"

#include "analysis/resonance.h"

#include "cli/diag.h"
#include "cli/options.h"
#include "cli/output.h"
#include "commands/report.h"
#include "commands/commands.h"
#include "config/scenario.h"
#include "config/scenario_run.h"
#include "railwave/units.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

void modes_help(FILE *f)
{
	fputs("Usage: railwave modes [OPTIONS]\n"
	      "The vehicle's natural modes on rigid track, the wheelset's P2 frequency on the\n"
	      "track, and the speeds at which the periodic excitations of a run meet them:\n"
	      "why a speed is unfavourable. The vehicle needs its masses (a [formula] file\n"
	      "with [body], [bogie], [wheelset], [primary] and [secondary]; see presets).\n"
	      "\n"
	      "Rigid track: the undamped natural frequencies (Hz, ascending) of the vehicle\n"
	      "on one rail (half of every whole-vehicle value), the wheelsets on the Hertz\n"
	      "contact springs linearised at the static wheel load; each mode is named for\n"
	      "the part that holds most of its kinetic energy, with its damping ratio from\n"
	      "the viscous dampers, phi'C phi / (2 w phi'M phi).\n"
	      "\n"
	      "P2: the wheelset's unsprung mass on one rail (half the wheelset with the axle's\n"
	      "share of the motor) on the rail, an undamped infinite beam of the rail's EI,\n"
	      "the rail's mass plus the added mass and the track's modulus, through the\n"
	      "contact spring in series; one line per distinct wheelset. Where the track's\n"
	      "modulus varies (segments, a random field) P2 is at its own modulus (--season,\n"
	      "--modulus, the file's), and the text gives the range over the others.\n"
	      "\n"
	      "Excitations, frequency = v / wavelength at the speed v: wheel harmonics\n"
	      "K = 1..N (--harmonics), wavelength 2 pi R / K; joint passing, every joint\n"
	      "spacing (--joints, else the track's [joints]; none on welded rail); sleeper\n"
	      "passing, every sleeper spacing; bogie base passing (the two end axles of a\n"
	      "bogie meet the same irregularity a bogie base apart), axle spacing passing\n"
	      "(bogies of three or more axles) and bogie centres passing (a body on two or\n"
	      "more bogies). The model's sections are not coupled: no section passing.\n"
	      "\n"
	      "Coincidences: each speed within --speeds at which an excitation's frequency\n"
	      "equals that of a body or bogie mode or of P2, sorted by speed; modes of one\n"
	      "frequency (identical sections or bogies) are one row. The rigid track's\n"
	      "wheelset modes are not among them: on the rail they become P2.\n"
	      "\n"
	      "  --speeds MIN:MAX       km/h, the range searched; default 60:160\n",
	      f);
	fprintf(f, "  --harmonics N          wheel harmonics 1 to N, N from 1 to %d; default %d\n",
	        MODES_MAX_HARMONICS, MODES_DEFAULT_HARMONICS);
	fputs("  --joints SPACING       joints every SPACING m; default: the track's [joints]\n"
	      "                         (none on welded rail: no joint passing)\n"
	      "  --format text|csv|json text (default): readable tables; csv: one table with\n"
	      "                         the columns table,mode,frequency_Hz,damping_ratio,\n"
	      "                         excitation,wavelength_m,speed_kmh (table: rigid_track,\n"
	      "                         p2, excitation or coincidence); json: the keys\n"
	      "                         rigid_track [{name, frequency_Hz, damping_ratio}],\n"
	      "                         p2_frequency_Hz, p2, excitations, coincidences\n"
	      "                         [{excitation, mode, speed_kmh, ...}] and the inputs\n"
	      "  --out FILE             write to FILE instead of standard output (whole or\n"
	      "                         not at all)\n"
	      "  -h, --help             this help\n"
	      "\n"
	      "Track and rail:\n"
	      "  --track NAME|FILE      track preset (default, soft, transition, jointed) or\n"
	      "                         an INI file; default: default\n"
	      "  --rail R65|UIC60       rail preset; default: the track's (R65)\n"
	      "  --ei MN*m^2            rail bending stiffness (overrides the rail's)\n"
	      "  --rail-mass KG/M       rail mass per metre (overrides the rail's)\n"
	      "  --added-mass KG/M      participating track mass added to the rail's; default 0\n"
	      "  --season summer|winter foundation modulus of paper Table 1; alone it gives\n"
	      "                         the season's default (the lower end of its range)\n"
	      "  --modulus MPA          foundation modulus per rail; with --season it must lie\n"
	      "                         in the season's range, alone it is a custom value\n"
	      "  --sleeper-spacing M    the sleeper passing wavelength; default: the track's\n"
	      "Vehicle:\n"
	      "  --vehicle A|C|D|quarter|FILE  vehicle preset or INI file with masses; default A\n"
	      "  --axle-load KN         scales the body mass (and its pitch inertia) to this\n"
	      "                         axle load\n",
	      f);
}

/* "MIN:MAX" in km/h, MIN below MAX. */
static int modes_speeds(modes_opts *o, const char *text, diag *d)
{
	char buf[128], *f[3];
	int n = text_split(text, ':', buf, sizeof buf, f, 3);
	if (n != 2)
		return diag_usage(d,
		                  "--speeds '%s': expected MIN:MAX in km/h (the range searched for "
		                  "coincidences; the modes do not depend on the speed)",
		                  text);
	const char *names[2] = {"MIN", "MAX"};
	double v[2];
	for (int i = 0; i < 2; i++) {
		int rc = opt_item_number(d, f[i], &NUM_SPEED, &v[i], "--speeds '%s': %s", text,
		                         names[i]);
		if (rc)
			return rc;
	}
	if (!(v[0] < v[1]))
		return diag_usage(d, "--speeds '%s': MIN %g must be below MAX %g", text, v[0],
		                  v[1]);
	o->vmin = v[0];
	o->vmax = v[1];
	return EXIT_OK;
}

static int modes_speeds_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                              diag *d)
{
	(void)s;
	(void)w;
	return modes_speeds(t, arg, d);
}

static int modes_harmonics_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                                 diag *d)
{
	(void)s;
	(void)w;
	modes_opts *o = t;
	static const num_spec spec = {"a whole number", 1.0, MODES_MAX_HARMONICS, false};
	double n;
	int rc = opt_number("--harmonics", arg, &spec, &n, d);
	if (rc)
		return rc;
	if (n != floor(n))
		return diag_usage(d, "--harmonics '%s': not a whole number (expected 1 to %d)", arg,
		                  MODES_MAX_HARMONICS);
	o->harmonics = (int)n;
	return EXIT_OK;
}

static int modes_format_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                              diag *d)
{
	(void)s;
	(void)w;
	modes_opts *o = t;
	if (strcasecmp(arg, "text") == 0)
		o->format = MODES_TEXT;
	else if (strcasecmp(arg, "csv") == 0)
		o->format = MODES_CSV;
	else if (strcasecmp(arg, "json") == 0)
		o->format = MODES_JSON;
	else
		return diag_usage(d, "--format '%s': unknown format (expected text, csv or json)",
		                  arg);
	return EXIT_OK;
}

static const opt_spec MODES_OPTIONS[] = {
    OPT_CUSTOM("speeds", modes_speeds_store),
    OPT_CUSTOM("harmonics", modes_harmonics_store),
    OPT_NUMBER("joints", modes_opts, joints, has_joints, &NUM_JOINT_SPACING),
    OPT_CUSTOM("format", modes_format_store),
    OPT_OUT_FILE("out", modes_opts, out),
    OPT_END,
};

/* The shared options that bear on the modes and P2 (the section moduli,
 * the damping, a speed, explicit loads and the FE options do not): those
 * that do not apply are unknown here, not silently ignored. */
static const char *const MODES_PHYS[] = {
    "track",           "rail",    "ei",        "rail-mass", "added-mass", "season", "modulus",
    "sleeper-spacing", "vehicle", "axle-load", NULL,
};

int modes_parse(int argc, char **argv, modes_opts *o, bool *help, diag *d)
{
	memset(o, 0, sizeof *o);
	scenario_opts_init(&o->scn);
	/* P2 on the track's dynamic stiffness, the frequency domain: a layer's
	 * loss factor is an input there */
	o->scn.frequency_domain = true;
	o->vmin = MODES_DEFAULT_VMIN_KMH;
	o->vmax = MODES_DEFAULT_VMAX_KMH;
	o->harmonics = MODES_DEFAULT_HARMONICS;
	o->format = MODES_TEXT;
	const opt_group groups[] = {
	    {PHYS_OPTIONS, &o->scn.phys, MODES_PHYS},
	    {MODES_OPTIONS, o, NULL},
	};
	return opt_parse("modes", argc, argv, groups, 2, help, d);
}

/* The vehicle's coupled-model definition, with --axle-load applied. */
static int modes_vehicle_def(const modes_opts *o, const scenario *s, rw_vehicle_def *def, diag *d)
{
	const phys_opts *p = &o->scn.phys;
	double bare = 0.0;
	scenario_masses m = scenario_vehicle_masses(
	    &s->vehicle, p->has_axle_load ? rw_kn_to_n(p->axle_load) : 0.0, def, &bare);
	return scenario_masses_error(m, MASSES_FOR_MODES, s->vehicle_spec, &s->vehicle,
	                             p->axle_load, bare, d);
}

/* P2 per wheelset, one entry for each distinct value; where the track's
 * modulus varies, P2's range over its moduli. */
static void modes_p2_all(modes_result *r, const rw_vehicle *veh, const rw_vehicle_def *def)
{
	rw_loads loads;
	rw_vehicle_static_loads(veh, &loads);
	r->p2_count = resonance_p2s(&r->beam, def, &loads, r->p2);
	if (!r->modulus_varies)
		return;
	/* P2 rises with the modulus: its range over the track's moduli */
	const rw_track_def *t = &r->scn->track;
	double lo = t->modulus, hi = t->modulus;
	if (t->random.enabled) {
		lo = t->random.lo;
		hi = t->random.hi;
	} else
		for (int i = 0; i < t->segment_count; i++) {
			lo = fmin(lo, t->segments[i].modulus);
			hi = fmax(hi, t->segments[i].modulus);
		}
	rw_beam b = r->beam;
	r->k_lo = lo;
	r->k_hi = hi;
	r->p2_lo = INFINITY;
	r->p2_hi = 0.0;
	for (int g = 0; g < r->p2_count; g++) {
		b.modulus = lo;
		r->p2_lo = fmin(r->p2_lo, rw_p2_frequency(&b, r->p2[g].mass, r->p2[g].k_contact));
		b.modulus = hi;
		r->p2_hi = fmax(r->p2_hi, rw_p2_frequency(&b, r->p2[g].mass, r->p2[g].k_contact));
	}
}

/* The periodic excitations of a run, each as its wavelength along the
 * track, named as modes prints them. */
static void modes_excitations(modes_result *r, const rw_vehicle_def *def)
{
	resonance_excitation x[RESONANCE_MAX_EXCITATIONS];
	int n = resonance_excitations(def->wheel_radius, r->harmonics, 0, r->joint_spacing,
	                              r->scn->track.sleeper_spacing, &def->formula, x);
	static const char *const names[] = {
	    [RESONANCE_JOINTS] = "joint passing",
	    [RESONANCE_SLEEPERS] = "sleeper passing",
	    [RESONANCE_BOGIE_BASE] = "bogie base passing",
	    [RESONANCE_AXLE_SPACING] = "axle spacing passing",
	    [RESONANCE_BOGIE_CENTRES] = "bogie centres passing",
	};
	r->excitation_count = n;
	for (int i = 0; i < n; i++) {
		modes_excitation *e = &r->excitations[i];
		e->x = x[i];
		if (x[i].kind == RESONANCE_HARMONIC)
			snprintf(e->name, sizeof e->name, "wheel harmonic %d", x[i].order);
		else
			snprintf(e->name, sizeof e->name, "%s", names[x[i].kind]);
	}
}

/* What the excitations can meet: the body and bogie modes, those of one
 * frequency as one, and P2. */
static void modes_targets(modes_result *r)
{
	resonance_group groups[RW_MAX_VEHICLE_DOFS];
	int n = resonance_groups(r->modes, r->mode_count, groups);
	r->target_count = 0;
	for (int i = 0; i < n; i++) {
		const rw_mode *md = &r->modes[groups[i].first];
		modes_target *t = &r->targets[r->target_count++];
		resonance_group_name(r->modes, groups[i], t->name, sizeof t->name);
		t->frequency = md->frequency;
		t->damping_ratio = md->damping_ratio;
		t->has_damping = true;
	}
	for (int g = 0; g < r->p2_count; g++) {
		modes_target *t = &r->targets[r->target_count++];
		if (r->p2_count == 1)
			snprintf(t->name, sizeof t->name, "P2");
		else {
			char list[64];
			resonance_wheel_list(r->p2[g].wheels, list, sizeof list);
			snprintf(t->name, sizeof t->name, "P2 wheelsets %s", list);
		}
		t->frequency = r->p2[g].frequency;
		t->damping_ratio = 0.0;
		t->has_damping = false;
	}
}

/* Every (excitation, target) whose frequencies meet within the speed
 * range. */
static int modes_hits(modes_result *r, diag *d)
{
	size_t cap = (size_t)r->excitation_count * (size_t)r->target_count;
	r->hits = rw_alloc_zero(cap, sizeof *r->hits);
	if (!r->hits)
		return diag_fail(d, "out of memory");
	resonance_excitation x[RESONANCE_MAX_EXCITATIONS];
	double f[RW_MAX_VEHICLE_DOFS + RW_MAX_WHEELS];
	for (int e = 0; e < r->excitation_count; e++)
		x[e] = r->excitations[e].x;
	for (int t = 0; t < r->target_count; t++)
		f[t] = r->targets[t].frequency;
	r->hit_count =
	    resonance_hits(x, r->excitation_count, f, r->target_count, r->vmin, r->vmax, r->hits);
	return EXIT_OK;
}

int modes_compute(const modes_opts *o, modes_result *res, diag *d)
{
	memset(res, 0, sizeof *res);
	res->scn = rw_alloc_zero(1, sizeof *res->scn);
	if (!res->scn)
		return diag_fail(d, "out of memory");
	scenario *s = res->scn;
	int rc = scenario_build(&o->scn, s, d);
	rw_vehicle_def def;
	if (!rc)
		rc = modes_vehicle_def(o, s, &def, d);
	rw_track track;
	if (!rc)
		rc = scenario_track_init(s, &track, d);
	if (rc)
		return rc;
	const rw_track_def *t = &s->track;
	res->beam = (rw_beam){t->rail.ei, t->rail.mass + t->added_mass, t->modulus, t->damping};
	res->modulus_varies = t->segment_count > 0 || t->random.enabled;
	res->joint_spacing = o->has_joints ? o->joints : t->joints.spacing;
	res->vmin = rw_kmh_to_ms(o->vmin);
	res->vmax = rw_kmh_to_ms(o->vmax);
	res->harmonics = o->harmonics;
	res->vehicle = def;
	rw_vehicle *veh = NULL;
	rc = scenario_build_vehicle(s->vehicle_spec, &def, &veh, d);
	if (rc)
		return rc;
	res->mode_count = rw_vehicle_modes(veh, res->modes, RW_MAX_VEHICLE_DOFS);
	if (res->mode_count > 0)
		modes_p2_all(res, veh, &def);
	rw_vehicle_destroy(veh);
	if (res->mode_count == 0)
		return diag_fail(d, "out of memory");
	resonance_order_ties(res->modes, res->mode_count);
	modes_excitations(res, &def);
	modes_targets(res);
	return modes_hits(res, d);
}

void modes_result_free(modes_result *res)
{
	if (res->scn)
		scenario_free(res->scn);
	rw_free(res->scn);
	rw_free(res->hits);
	memset(res, 0, sizeof *res);
}

/* The command's steps (commands/commands.h). */
static int modes_parse_step(int argc, char **argv, void *o, bool *help, diag *d)
{
	return modes_parse(argc, argv, o, help, d);
}

static int modes_compute_step(const command_env *env, const void *o, void *res, diag *d)
{
	(void)env;
	return modes_compute(o, res, d);
}

static int modes_write_step(const void *opts, const void *res, diag *d)
{
	const modes_opts *o = opts;
	textbuf tb;
	textbuf_init(&tb);
	if (o->format == MODES_JSON)
		modes_json(&tb, res);
	else if (o->format == MODES_CSV)
		modes_csv(&tb, res);
	else
		modes_text(&tb, res);
	int rc = o->out ? output_file(&tb, o->out, "--out", d) : output_stdout(&tb, d);
	textbuf_free(&tb);
	return rc;
}

static void modes_free_step(void *res) { modes_result_free(res); }

const command_steps modes_command = {
    .opts_size = sizeof(modes_opts),
    .result_size = sizeof(modes_result),
    .parse = modes_parse_step,
    .help = modes_help,
    .compute = modes_compute_step,
    .write = modes_write_step,
    .free = modes_free_step,
};
