/* railwave modes: the vehicle's natural modes on rigid track, the
 * wheelset's P2 frequency on the track, and the speeds at which the
 * periodic excitations meet them. */
#include "commands/modes.h"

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

/* "1-4, 7" for the wheelsets of a mask, numbered from 1. */
static void modes_wheel_list(uint64_t mask, char *buf, size_t cap)
{
	size_t len = 0;
	buf[0] = '\0';
	for (int j = 0; j < RW_MAX_WHEELS && len < cap; j++) {
		if (!(mask >> j & 1u))
			continue;
		int k = j;
		while (k + 1 < RW_MAX_WHEELS && (mask >> (k + 1) & 1u))
			k++;
		int n =
		    k > j ? snprintf(buf + len, cap - len, "%s%d-%d", len ? ", " : "", j + 1, k + 1)
		          : snprintf(buf + len, cap - len, "%s%d", len ? ", " : "", j + 1);
		if (n < 0)
			break;
		len += (size_t)n;
		j = k;
	}
}

/* P2 per wheelset, one entry for each distinct value: the unsprung mass on
 * one rail and the contact spring linearised at the static wheel load. */
static void modes_p2_all(modes_result *r, const rw_vehicle *veh, const rw_vehicle_def *def)
{
	rw_loads loads;
	rw_vehicle_static_loads(veh, &loads);
	const double hertz = def->hertz > 0.0 ? def->hertz : rw_hertz_constant(def->wheel_radius);
	const double mass = 0.5 * (def->wheelset_mass + def->motor_axle_share * def->motor_mass);
	r->p2_count = 0;
	for (int j = 0; j < loads.wheel_count; j++) {
		double load = loads.wheels[j].load;
		double k = rw_hertz_linear_stiffness(hertz, load);
		double f = rw_p2_frequency(&r->beam, mass, k);
		int g = 0;
		while (g < r->p2_count && fabs(r->p2[g].frequency - f) > 1e-9 * f)
			g++;
		if (g == r->p2_count)
			r->p2[r->p2_count++] = (modes_p2){0, mass, load, k, f};
		r->p2[g].wheels |= (uint64_t)1 << j;
	}
	if (!r->support_varies)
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

static void modes_add_excitation(modes_result *r, const char *name, double wavelength)
{
	modes_excitation *e = &r->excitations[r->excitation_count++];
	snprintf(e->name, sizeof e->name, "%s", name);
	e->wavelength = wavelength;
}

/* The periodic excitations of a run, each as its wavelength along the
 * track. */
static void modes_excitations(modes_result *r, const rw_vehicle_def *def)
{
	const rw_formula *f = &def->formula;
	const double turn = 2.0 * M_PI * def->wheel_radius;
	r->excitation_count = 0;
	for (int k = 1; k <= r->harmonics; k++) {
		char name[40];
		snprintf(name, sizeof name, "wheel harmonic %d", k);
		modes_add_excitation(r, name, turn / k);
	}
	if (r->joint_spacing > 0.0)
		modes_add_excitation(r, "joint passing", r->joint_spacing);
	modes_add_excitation(r, "sleeper passing", r->scn->track.sleeper_spacing);
	if (f->axles > 1)
		modes_add_excitation(r, "bogie base passing", f->bogie_base);
	if (f->axles > 2)
		modes_add_excitation(r, "axle spacing passing", f->bogie_base / (f->axles - 1));
	/* no section passing: the model's sections are not coupled, so no
	 * mode feels the wheels of two sections */
	if (f->bogies > 1)
		modes_add_excitation(r, "bogie centres passing", f->bogie_centres);
}

/* Frequencies this close are one: the same mode of identical parts (the
 * sections of a vehicle are not coupled, nor are a bogie's pitch and its
 * body), where the eigenvectors are any mix and their names arbitrary. */
#define MODES_EQUAL 1e-9

static bool modes_same_frequency(double a, double b) { return fabs(a - b) <= MODES_EQUAL * b; }

/* strcmp with digit runs compared as numbers: "bogie 2" before "bogie 10". */
static int modes_name_cmp(const char *a, const char *b)
{
	while (*a && *b) {
		if (*a >= '0' && *a <= '9' && *b >= '0' && *b <= '9') {
			char *ea, *eb;
			long x = strtol(a, &ea, 10), y = strtol(b, &eb, 10);
			if (x != y)
				return x < y ? -1 : 1;
			a = ea;
			b = eb;
			continue;
		}
		if (*a != *b)
			return (unsigned char)*a - (unsigned char)*b;
		a++;
		b++;
	}
	return (unsigned char)*a - (unsigned char)*b;
}

static int modes_mode_name_cmp(const void *a, const void *b)
{
	return modes_name_cmp(((const rw_mode *)a)->name, ((const rw_mode *)b)->name);
}

/* Modes of one frequency in the order of their names, so that the output
 * does not depend on which mix of them the eigensolver returned. */
static void modes_order_ties(modes_result *r)
{
	for (int i = 0; i < r->mode_count;) {
		int j = i + 1;
		while (j < r->mode_count &&
		       modes_same_frequency(r->modes[j].frequency, r->modes[i].frequency))
			j++;
		qsort(r->modes + i, (size_t)(j - i), sizeof r->modes[0], modes_mode_name_cmp);
		i = j;
	}
}

/* "bogie 3 pitch" into its part ("bogie"), number (3) and motion ("pitch");
 * false for any other form. */
static bool modes_numbered(const char *name, char *part, size_t cap, int *number,
                           const char **motion)
{
	const char *sp = strchr(name, ' ');
	if (!sp || (size_t)(sp - name) >= cap || sp[1] < '0' || sp[1] > '9')
		return false;
	char *end;
	long n = strtol(sp + 1, &end, 10);
	if (*end != ' ' || n < 1 || n > RW_MAX_WHEELS)
		return false;
	snprintf(part, cap, "%.*s", (int)(sp - name), name);
	*number = (int)n;
	*motion = end + 1;
	return true;
}

/* One name for the modes first..last of one frequency: "bogies 1-4 pitch"
 * for the same motion of numbered parts, "bogies bounce in phase (2
 * modes)" for one name repeated, else the names one after the other. */
static void modes_group_name(const rw_mode *modes, int first, int last, char *out, size_t cap)
{
	const char *name = modes[first].name;
	if (first == last) {
		snprintf(out, cap, "%s", name);
		return;
	}
	char part[16], part_i[16];
	const char *motion, *motion_i;
	int n;
	uint64_t numbers = 0;
	bool numbered = modes_numbered(name, part, sizeof part, &n, &motion);
	bool same = true;
	for (int i = first; i <= last; i++) {
		const char *ni = modes[i].name;
		same = same && strcmp(ni, name) == 0;
		if (numbered && modes_numbered(ni, part_i, sizeof part_i, &n, &motion_i) &&
		    strcmp(part_i, part) == 0 && strcmp(motion_i, motion) == 0 &&
		    !(numbers >> (n - 1) & 1u))
			numbers |= (uint64_t)1 << (n - 1);
		else
			numbered = false;
	}
	if (numbered) {
		char list[48];
		modes_wheel_list(numbers, list, sizeof list);
		const char *plural = strcmp(part, "body") == 0 ? "bodies" : NULL;
		if (plural)
			snprintf(out, cap, "%s %s %s", plural, list, motion);
		else
			snprintf(out, cap, "%ss %s %s", part, list, motion);
	} else if (same)
		snprintf(out, cap, "%s (%d modes)", name, last - first + 1);
	else {
		size_t len = 0;
		out[0] = '\0';
		for (int i = first; i <= last && len < cap; i++) {
			int k = snprintf(out + len, cap - len, "%s%s", i > first ? " / " : "",
			                 modes[i].name);
			if (k < 0)
				break;
			len += (size_t)k;
		}
	}
}

/* What the excitations can meet: the body and bogie modes, those of one
 * frequency as one, and P2 (the rigid track's wheelset modes are the P2
 * bounce once the rail gives). */
static void modes_targets(modes_result *r)
{
	r->target_count = 0;
	for (int m = 0; m < r->mode_count;) {
		const rw_mode *md = &r->modes[m];
		int last = m;
		while (last + 1 < r->mode_count &&
		       modes_same_frequency(r->modes[last + 1].frequency, md->frequency))
			last++;
		if (strncmp(md->name, "wheelset", 8) != 0) {
			modes_target *t = &r->targets[r->target_count++];
			char name[sizeof t->name];
			modes_group_name(r->modes, m, last, name, sizeof name);
			memcpy(t->name, name, sizeof name);
			t->frequency = md->frequency;
			t->damping_ratio = md->damping_ratio;
			t->has_damping = true;
		}
		m = last + 1;
	}
	for (int g = 0; g < r->p2_count; g++) {
		modes_target *t = &r->targets[r->target_count++];
		if (r->p2_count == 1)
			snprintf(t->name, sizeof t->name, "P2");
		else {
			char list[64];
			modes_wheel_list(r->p2[g].wheels, list, sizeof list);
			snprintf(t->name, sizeof t->name, "P2 wheelsets %s", list);
		}
		t->frequency = r->p2[g].frequency;
		t->damping_ratio = 0.0;
		t->has_damping = false;
	}
}

static int modes_hit_cmp(const void *a, const void *b)
{
	const modes_hit *x = a, *y = b;
	if (x->speed != y->speed)
		return x->speed < y->speed ? -1 : 1;
	if (x->excitation != y->excitation)
		return x->excitation - y->excitation;
	return x->target - y->target;
}

/* Every (excitation, target) whose frequencies meet within the speed
 * range: v = f wavelength. */
static int modes_hits(modes_result *r, diag *d)
{
	size_t cap = (size_t)r->excitation_count * (size_t)r->target_count;
	r->hits = calloc(cap ? cap : 1, sizeof *r->hits);
	if (!r->hits)
		return diag_fail(d, "out of memory");
	const double tol = 1e-12 * r->vmax; /* a range's own ends count */
	for (int e = 0; e < r->excitation_count; e++)
		for (int t = 0; t < r->target_count; t++) {
			double v = r->targets[t].frequency * r->excitations[e].wavelength;
			if (v >= r->vmin - tol && v <= r->vmax + tol)
				r->hits[r->hit_count++] = (modes_hit){e, t, v};
		}
	qsort(r->hits, (size_t)r->hit_count, sizeof *r->hits, modes_hit_cmp);
	return EXIT_OK;
}

int modes_compute(const modes_opts *o, modes_result *res, diag *d)
{
	memset(res, 0, sizeof *res);
	res->scn = calloc(1, sizeof *res->scn);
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
	res->support_varies = t->segment_count > 0 || t->random.enabled;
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
	modes_order_ties(res);
	modes_excitations(res, &def);
	modes_targets(res);
	return modes_hits(res, d);
}

void modes_result_free(modes_result *res)
{
	if (res->scn)
		scenario_free(res->scn);
	free(res->scn);
	free(res->hits);
	memset(res, 0, sizeof *res);
}

/* The header line shared by the text: vehicle, track and its modulus. */
static void modes_text_header(textbuf *tb, const modes_result *r)
{
	const scenario *s = r->scn;
	textbuf_printf(tb, "Vehicle %s (axle load %.1f kN) on track %s: %s, %s, modulus %g MPa\n",
	               s->vehicle_spec, rw_n_to_kn(rw_vehicle_def_axle_load(&r->vehicle)),
	               s->track_name, s->track.rail.name, s->season, rw_pa_to_mpa(r->beam.modulus));
	textbuf_printf(tb, "(on one rail: half of every whole-vehicle mass, spring and damper)\n");
}

static void modes_text_rigid(textbuf *tb, const modes_result *r)
{
	textbuf_printf(tb,
	               "\nRigid track (the wheelsets on the contact springs linearised at the "
	               "static wheel load)\n  %-30s %12s %14s\n",
	               "mode", "frequency Hz", "damping ratio");
	for (int m = 0; m < r->mode_count; m++)
		textbuf_printf(tb, "  %-30s %12.4g %14.3f\n", r->modes[m].name,
		               r->modes[m].frequency, r->modes[m].damping_ratio);
}

static void modes_text_p2(textbuf *tb, const modes_result *r)
{
	textbuf_printf(tb,
	               "\nP2: the wheelset on the track (EI %g MN*m^2, %g kg/m, modulus %g MPa)\n"
	               "  %-12s %12s %14s %13s %13s\n",
	               rw_nm2_to_mnm2(r->beam.ei), r->beam.mass, rw_pa_to_mpa(r->beam.modulus),
	               "wheelsets", "unsprung kg", "wheel load kN", "contact MN/m", "frequency Hz");
	for (int g = 0; g < r->p2_count; g++) {
		char list[200];
		modes_wheel_list(r->p2[g].wheels, list, sizeof list);
		textbuf_printf(tb, "  %-12s %12.4g %14.4g %13.4g %13.4g\n", list, r->p2[g].mass,
		               rw_n_to_kn(r->p2[g].load), r->p2[g].k_contact * 1e-6,
		               r->p2[g].frequency);
	}
	if (r->support_varies)
		textbuf_printf(
		    tb,
		    "  the track's modulus varies from %g to %g MPa: P2 from %.4g to %.4g "
		    "Hz;\n  this P2, and the coincidences with it, at %g MPa\n",
		    rw_pa_to_mpa(r->k_lo), rw_pa_to_mpa(r->k_hi), r->p2_lo, r->p2_hi,
		    rw_pa_to_mpa(r->beam.modulus));
}

static void modes_text_excitations(textbuf *tb, const modes_result *r)
{
	char lo[32], hi[32];
	snprintf(lo, sizeof lo, "Hz at %g km/h", rw_ms_to_kmh(r->vmin));
	snprintf(hi, sizeof hi, "Hz at %g km/h", rw_ms_to_kmh(r->vmax));
	textbuf_printf(tb,
	               "\nExcitations (frequency = speed / wavelength)\n  %-24s %12s %16s %16s\n",
	               "excitation", "wavelength m", lo, hi);
	for (int e = 0; e < r->excitation_count; e++) {
		const modes_excitation *x = &r->excitations[e];
		textbuf_printf(tb, "  %-24s %12.4g %16.4g %16.4g\n", x->name, x->wavelength,
		               r->vmin / x->wavelength, r->vmax / x->wavelength);
	}
	if (!(r->joint_spacing > 0.0))
		textbuf_printf(tb,
		               "  no joint passing: welded rail (--joints SPACING gives joints)\n");
}

static void modes_text_hits(textbuf *tb, const modes_result *r)
{
	textbuf_printf(tb,
	               "\nCoincidences within %g-%g km/h (an excitation's frequency on a mode's)\n",
	               rw_ms_to_kmh(r->vmin), rw_ms_to_kmh(r->vmax));
	if (r->hit_count == 0) {
		textbuf_printf(tb, "  none\n");
		return;
	}
	textbuf_printf(tb, "  %10s  %-21s  %-36s %12s %13s\n", "speed km/h", "excitation", "mode",
	               "frequency Hz", "damping ratio");
	for (int i = 0; i < r->hit_count; i++) {
		const modes_hit *h = &r->hits[i];
		const modes_target *t = &r->targets[h->target];
		textbuf_printf(tb, "  %10.1f  %-21s  %-36s %12.4g", rw_ms_to_kmh(h->speed),
		               r->excitations[h->excitation].name, t->name, t->frequency);
		if (t->has_damping)
			textbuf_printf(tb, " %13.3f\n", t->damping_ratio);
		else
			textbuf_printf(tb, " %13s\n", "-");
	}
}

void modes_text(textbuf *tb, const modes_result *r)
{
	modes_text_header(tb, r);
	modes_text_rigid(tb, r);
	modes_text_p2(tb, r);
	modes_text_excitations(tb, r);
	modes_text_hits(tb, r);
}

/* One CSV row; names hold no commas or quotes (the core's mode names and
 * this file's excitations). */
static void modes_csv_row(textbuf *tb, const char *table, const char *mode, double f,
                          const double *zeta, const char *excitation, double wavelength,
                          double speed)
{
	textbuf_printf(tb, "%s,%s,", table, mode ? mode : "");
	if (f >= 0.0)
		report_number(tb, f);
	textbuf_putc(tb, ',');
	if (zeta)
		report_number(tb, *zeta);
	textbuf_printf(tb, ",%s,", excitation ? excitation : "");
	if (wavelength > 0.0)
		report_number(tb, wavelength);
	textbuf_putc(tb, ',');
	if (speed >= 0.0)
		report_number(tb, speed);
	textbuf_putc(tb, '\n');
}

void modes_csv(textbuf *tb, const modes_result *r)
{
	textbuf_printf(tb, "table,mode,frequency_Hz,damping_ratio,excitation,wavelength_m,"
	                   "speed_kmh\n");
	for (int m = 0; m < r->mode_count; m++)
		modes_csv_row(tb, "rigid_track", r->modes[m].name, r->modes[m].frequency,
		              &r->modes[m].damping_ratio, NULL, 0.0, -1.0);
	for (int t = 0; t < r->target_count; t++)
		if (!r->targets[t].has_damping)
			modes_csv_row(tb, "p2", r->targets[t].name, r->targets[t].frequency, NULL,
			              NULL, 0.0, -1.0);
	for (int e = 0; e < r->excitation_count; e++)
		modes_csv_row(tb, "excitation", NULL, -1.0, NULL, r->excitations[e].name,
		              r->excitations[e].wavelength, -1.0);
	for (int i = 0; i < r->hit_count; i++) {
		const modes_hit *h = &r->hits[i];
		const modes_target *t = &r->targets[h->target];
		modes_csv_row(tb, "coincidence", t->name, t->frequency,
		              t->has_damping ? &t->damping_ratio : NULL,
		              r->excitations[h->excitation].name,
		              r->excitations[h->excitation].wavelength, rw_ms_to_kmh(h->speed));
	}
}

static void modes_json_key(textbuf *tb, const char *indent, const char *key, double v,
                           const char *end)
{
	textbuf_printf(tb, "%s\"%s\": ", indent, key);
	report_number(tb, v);
	textbuf_printf(tb, "%s", end);
}

static void modes_json_inputs(textbuf *tb, const modes_result *r)
{
	const scenario *s = r->scn;
	textbuf_printf(tb, "  \"vehicle\": ");
	textbuf_json_string(tb, s->vehicle_spec);
	textbuf_printf(tb, ",\n");
	modes_json_key(tb, "  ", "axle_load_kN", rw_n_to_kn(rw_vehicle_def_axle_load(&r->vehicle)),
	               ",\n");
	modes_json_key(tb, "  ", "wheel_radius_m", r->vehicle.wheel_radius, ",\n");
	textbuf_printf(tb, "  \"track\": {\n    \"name\": ");
	textbuf_json_string(tb, s->track_name);
	textbuf_printf(tb, ",\n    \"rail\": ");
	textbuf_json_string(tb, s->track.rail.name);
	textbuf_printf(tb, ",\n    \"season\": ");
	textbuf_json_string(tb, s->season);
	textbuf_printf(tb, ",\n");
	modes_json_key(tb, "    ", "ei_MNm2", rw_nm2_to_mnm2(r->beam.ei), ",\n");
	modes_json_key(tb, "    ", "mass_kg_per_m", r->beam.mass, ",\n");
	modes_json_key(tb, "    ", "modulus_MPa", rw_pa_to_mpa(r->beam.modulus), ",\n");
	textbuf_printf(tb, "    \"modulus_varies\": %s,\n", r->support_varies ? "true" : "false");
	modes_json_key(tb, "    ", "sleeper_spacing_m", s->track.sleeper_spacing, ",\n");
	if (r->joint_spacing > 0.0)
		modes_json_key(tb, "    ", "joint_spacing_m", r->joint_spacing, "\n");
	else
		textbuf_printf(tb, "    \"joint_spacing_m\": null\n");
	textbuf_printf(tb, "  },\n  \"speed_range_kmh\": [");
	report_number(tb, rw_ms_to_kmh(r->vmin));
	textbuf_printf(tb, ", ");
	report_number(tb, rw_ms_to_kmh(r->vmax));
	textbuf_printf(tb, "],\n  \"wheel_harmonics\": %d,\n", r->harmonics);
}

static void modes_json_p2(textbuf *tb, const modes_result *r)
{
	modes_json_key(tb, "  ", "p2_frequency_Hz", r->p2[0].frequency, ",\n");
	textbuf_printf(tb, "  \"p2\": [\n");
	for (int g = 0; g < r->p2_count; g++) {
		const modes_p2 *p = &r->p2[g];
		textbuf_printf(tb, "    {\"wheelsets\": [");
		for (int j = 0, n = 0; j < RW_MAX_WHEELS; j++)
			if (p->wheels >> j & 1u)
				textbuf_printf(tb, "%s%d", n++ ? ", " : "", j + 1);
		textbuf_printf(tb, "], ");
		modes_json_key(tb, "", "unsprung_mass_kg", p->mass, ", ");
		modes_json_key(tb, "", "wheel_load_kN", rw_n_to_kn(p->load), ", ");
		modes_json_key(tb, "", "contact_stiffness_MN_per_m", p->k_contact * 1e-6, ", ");
		modes_json_key(tb, "", "frequency_Hz", p->frequency, "");
		textbuf_printf(tb, "}%s\n", g + 1 < r->p2_count ? "," : "");
	}
	textbuf_printf(tb, "  ],\n");
	if (r->support_varies) {
		textbuf_printf(tb, "  \"p2_range_Hz\": [");
		report_number(tb, r->p2_lo);
		textbuf_printf(tb, ", ");
		report_number(tb, r->p2_hi);
		textbuf_printf(tb, "],\n");
	}
}

void modes_json(textbuf *tb, const modes_result *r)
{
	textbuf_printf(tb, "{\n");
	modes_json_inputs(tb, r);
	textbuf_printf(tb, "  \"rigid_track\": [\n");
	for (int m = 0; m < r->mode_count; m++) {
		textbuf_printf(tb, "    {\"name\": ");
		textbuf_json_string(tb, r->modes[m].name);
		modes_json_key(tb, ", ", "frequency_Hz", r->modes[m].frequency, "");
		modes_json_key(tb, ", ", "damping_ratio", r->modes[m].damping_ratio, "");
		textbuf_printf(tb, "}%s\n", m + 1 < r->mode_count ? "," : "");
	}
	textbuf_printf(tb, "  ],\n");
	modes_json_p2(tb, r);
	textbuf_printf(tb, "  \"excitations\": [\n");
	for (int e = 0; e < r->excitation_count; e++) {
		textbuf_printf(tb, "    {\"name\": ");
		textbuf_json_string(tb, r->excitations[e].name);
		modes_json_key(tb, ", ", "wavelength_m", r->excitations[e].wavelength, "");
		textbuf_printf(tb, "}%s\n", e + 1 < r->excitation_count ? "," : "");
	}
	textbuf_printf(tb, "  ],\n  \"coincidences\": [\n");
	for (int i = 0; i < r->hit_count; i++) {
		const modes_hit *h = &r->hits[i];
		const modes_target *t = &r->targets[h->target];
		textbuf_printf(tb, "    {\"excitation\": ");
		textbuf_json_string(tb, r->excitations[h->excitation].name);
		textbuf_printf(tb, ", \"mode\": ");
		textbuf_json_string(tb, t->name);
		modes_json_key(tb, ", ", "speed_kmh", rw_ms_to_kmh(h->speed), "");
		modes_json_key(tb, ", ", "frequency_Hz", t->frequency, "");
		modes_json_key(tb, ", ", "wavelength_m", r->excitations[h->excitation].wavelength,
		               "");
		textbuf_printf(tb, "}%s\n", i + 1 < r->hit_count ? "," : "");
	}
	textbuf_printf(tb, "  ]\n}\n");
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
