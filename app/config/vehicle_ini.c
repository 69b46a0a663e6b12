/* railwave app: vehicle INI files (parsed by inih through ini_read). */
#include "config/vehicle_ini.h"

#include "config/assets.h"
#include "config/ini_read.h"
#include "cli/numbers.h"
#include "railwave/alloc.h"
#include "railwave/units.h"

#include <errno.h>
#include <stddef.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* The items of the masses' sections. */
typedef enum mass_item {
	MASS_BODY,
	MASS_BODY_PITCH,
	MASS_BOGIE,
	MASS_BOGIE_PITCH,
	MASS_WHEELSET,
	MASS_RADIUS,
	MASS_PRIMARY_K,
	MASS_PRIMARY_C,
	MASS_SECONDARY_K,
	MASS_SECONDARY_C,
	MASS_FRICTION,
	MASS_HERTZ,
	MASS_MOTOR,
	MASS_MOTOR_SHARE,
	MASS_COUNT
} mass_item;

/* Everything a file said, in user units, checked after the whole file is
 * read so that the order of the keys does not matter. */
typedef struct vehicle_parse {
	char name[32];
	char description[160];
	char source[240];
	bool in_formula, in_wheels;
	int formula_line; /* first line of each form, for the "both" error */
	int sections, bogies, axles;
	bool has_sections, has_bogies, has_axles, has_base, has_centres, has_pitch, has_load;
	double base, centres, pitch, axle_load; /* m, kN */
	int wheel_count;
	rw_wheel wheels[RW_MAX_WHEELS]; /* SI */
	const char *mass_section;       /* the first section of masses; NULL: none */
	bool has_mass[MASS_COUNT];
	double mass[MASS_COUNT]; /* user units, as in vehicle_keys */
} vehicle_parse;

static const num_spec NUM_BOGIE_BASE = {"m", 0.0, 30.0, false};
static const num_spec NUM_CENTRES = {"m", 0.0, 200.0, false};
static const num_spec NUM_PITCH = {"m", 0.0, 500.0, false};

/* The masses' ranges: every mass, inertia, stiffness and the radius greater
 * than 0 (the core divides by them); dampers and friction 0 or more. The
 * upper ends only catch a slip of the unit (kg for t, N for kN). */
static const num_spec NUM_BODY_MASS = {"t", 0.0, 1000.0, true};
static const num_spec NUM_BOGIE_MASS = {"t", 0.0, 200.0, true};
static const num_spec NUM_AXLE_MASS = {"t", 0.0, 50.0, true};
static const num_spec NUM_INERTIA = {"t m^2", 0.0, 1e5, true};
/* a wheel of 1e-300 m gave a Hertz spring so soft that the wheelset sank
 * 2e34 mm: rolling stock's wheels, with room for a model's */
static const num_spec NUM_RADIUS = {"m", 0.1, 2.0, false};
static const num_spec NUM_SPRING = {"kN/mm", 0.0, 1e4, true};
static const num_spec NUM_DAMPER = {"kN s/m", 0.0, 1e4, false};
static const num_spec NUM_FRICTION = {"kN", 0.0, 1e3, false};
/* steel on steel: 92 GN/m^1.5 for a 0.625 m wheel, a decade either way */
static const num_spec NUM_HERTZ = {"GN/m^1.5", 1.0, 1e4, false};
static const num_spec NUM_SHARE = {"a share", 0.0, 1.0, false};

#define VEHICLE_SECTIONS                                                                           \
	"[vehicle], [formula] or [wheels]; with a [formula], for the coupled model, [body], "      \
	"[bogie], [wheelset], [primary], [secondary], [contact], [motor]"

#define VEHICLE_WHEELS_MASSES                                                                      \
	"[%s] and [wheels] in one file: a list of wheels has no masses (give a [formula] instead)"

#define VEHICLE_NO_MASSES                                                                          \
	"no [body]/[bogie]/[wheelset]/[primary]/[secondary] sections: the vehicle has no masses"

/* A whole positive count up to VEHICLE_MAX_COUNT (sections, bogies, axles). */
#define VEHICLE_MAX_COUNT 8
static bool vehicle_count(ini_doc *doc, void *target, const ini_key *k, const char *value)
{
	char *end = NULL;
	errno = 0;
	long v = strtol(value, &end, 10);
	if (value[0] == '\0' || end == value || *end != '\0' || errno || v < 1 ||
	    v > VEHICLE_MAX_COUNT)
		return ini_doc_error(doc, "%s '%s': expected a whole number, 1 to %d", k->name,
		                     value, VEHICLE_MAX_COUNT);
	*(int *)((char *)target + k->at) = (int)v;
	ini_key_given(target, k);
	return true;
}

static bool vehicle_name(ini_doc *doc, void *target, const ini_key *k, const char *value)
{
	if (value[0] == '\0')
		return ini_doc_error(doc, "name: empty");
	return ini_key_text(doc, target, k, value);
}

#define P vehicle_parse
#define TEXT(S, N, F, FN)                                                                          \
	{                                                                                          \
		(S), (N), (FN), offsetof(P, F), INI_NONE, NULL, sizeof(((P *)0)->F)                \
	}
#define COUNT(N, F, G)                                                                             \
	{                                                                                          \
		"formula", (N), vehicle_count, offsetof(P, F), offsetof(P, G), NULL, 0             \
	}
#define NUMBER(N, F, G, R)                                                                         \
	{                                                                                          \
		"formula", (N), ini_key_number, offsetof(P, F), offsetof(P, G), (R), 0             \
	}
#define MASS(S, N, I, R)                                                                           \
	{                                                                                          \
		(S), (N), ini_key_section_number, offsetof(P, mass[I]), offsetof(P, has_mass[I]),  \
		    (R), 0                                                                         \
	}

/* The keys of [vehicle], [formula] and the masses' sections, in the order
 * their refusals list them; [wheels] has one key, given once a wheel. */
static const ini_key vehicle_keys[] = {
    TEXT("vehicle", "name", name, vehicle_name),
    TEXT("vehicle", "description", description, ini_key_text),
    TEXT("vehicle", "source", source, ini_key_text),
    COUNT("sections", sections, has_sections),
    COUNT("bogies_per_section", bogies, has_bogies),
    COUNT("axles_per_bogie", axles, has_axles),
    NUMBER("bogie_base_m", base, has_base, &NUM_BOGIE_BASE),
    NUMBER("bogie_centres_m", centres, has_centres, &NUM_CENTRES),
    NUMBER("section_pitch_m", pitch, has_pitch, &NUM_PITCH),
    NUMBER("axle_load_kN", axle_load, has_load, &NUM_AXLE_LOAD),
    MASS("body", "mass_t", MASS_BODY, &NUM_BODY_MASS),
    MASS("body", "pitch_inertia_tm2", MASS_BODY_PITCH, &NUM_INERTIA),
    MASS("bogie", "mass_t", MASS_BOGIE, &NUM_BOGIE_MASS),
    MASS("bogie", "pitch_inertia_tm2", MASS_BOGIE_PITCH, &NUM_INERTIA),
    MASS("wheelset", "mass_t", MASS_WHEELSET, &NUM_AXLE_MASS),
    MASS("wheelset", "radius_m", MASS_RADIUS, &NUM_RADIUS),
    MASS("primary", "stiffness_kN_per_mm", MASS_PRIMARY_K, &NUM_SPRING),
    MASS("primary", "damping_kNs_per_m", MASS_PRIMARY_C, &NUM_DAMPER),
    MASS("secondary", "stiffness_kN_per_mm", MASS_SECONDARY_K, &NUM_SPRING),
    MASS("secondary", "damping_kNs_per_m", MASS_SECONDARY_C, &NUM_DAMPER),
    MASS("secondary", "friction_kN", MASS_FRICTION, &NUM_FRICTION),
    MASS("contact", "hertz_GN_per_m1_5", MASS_HERTZ, &NUM_HERTZ),
    MASS("motor", "mass_t", MASS_MOTOR, &NUM_AXLE_MASS),
    MASS("motor", "axle_share", MASS_MOTOR_SHARE, &NUM_SHARE),
    {NULL, NULL, NULL, 0, INI_NONE, NULL, 0},
};

#undef P
#undef TEXT
#undef COUNT
#undef NUMBER
#undef MASS

/* The row of a mass item, for what is missing. */
static const ini_key *vehicle_mass_key(mass_item m)
{
	for (const ini_key *k = vehicle_keys; k->section; k++)
		if (k->at == offsetof(vehicle_parse, mass) + (size_t)m * sizeof(double))
			return k;
	return NULL;
}

/* The masses' sections, as they stand in the table, or NULL. */
static const char *vehicle_mass_section(const char *section)
{
	for (const ini_key *k = vehicle_keys; k->section; k++)
		if (k->read == ini_key_section_number && strcmp(k->section, section) == 0)
			return k->section;
	return NULL;
}

/* "OFFSET : LOAD" of one wheel. */
static bool vehicle_key_wheel(ini_doc *doc, vehicle_parse *p, const char *name, const char *value)
{
	if (strcmp(name, "wheel_m_kN") != 0)
		return ini_doc_error(
		    doc, "unknown key '%s' in [wheels] (expected wheel_m_kN = OFFSET : LOAD)",
		    name);
	if (p->wheel_count == RW_MAX_WHEELS)
		return ini_doc_error(doc, "more than %d wheels", RW_MAX_WHEELS);
	char buf[128], *f[3];
	int n = text_split(value, ':', buf, sizeof buf, f, 3);
	if (n != 2)
		return ini_doc_error(doc, "wheel_m_kN '%s': expected OFFSET : LOAD (m, kN)", value);
	double offset, load;
	if (!ini_doc_number(doc, "wheel offset", text_trim(f[0]), &NUM_OFFSET, &offset) ||
	    !ini_doc_number(doc, "wheel load", text_trim(f[1]), &NUM_WHEEL_LOAD, &load))
		return false;
	p->wheels[p->wheel_count].offset = offset;
	p->wheels[p->wheel_count].load = rw_kn_to_n(load);
	p->wheel_count++;
	return true;
}

static bool vehicle_handler(ini_doc *doc, void *user, const char *section, const char *name,
                            const char *value)
{
	vehicle_parse *p = user;
	if (strcmp(section, "vehicle") == 0)
		return ini_key_read(doc, vehicle_keys, p, section, name, value);
	if (strcmp(section, "formula") == 0) {
		if (p->in_wheels)
			return ini_doc_error(
			    doc, "[formula] and [wheels] in one file: keep one of them");
		p->in_formula = true;
		return ini_key_read(doc, vehicle_keys, p, section, name, value);
	}
	if (strcmp(section, "wheels") == 0) {
		if (p->in_formula)
			return ini_doc_error(
			    doc, "[formula] and [wheels] in one file: keep one of them");
		if (p->mass_section)
			return ini_doc_error(doc, VEHICLE_WHEELS_MASSES, p->mass_section);
		p->in_wheels = true;
		doc->repeatable = true; /* one wheel_m_kN line per wheel */
		return vehicle_key_wheel(doc, p, name, value);
	}
	const char *mass_section = vehicle_mass_section(section);
	if (mass_section) {
		/* a list of wheel loads has no masses to put on springs */
		if (p->in_wheels)
			return ini_doc_error(doc, VEHICLE_WHEELS_MASSES, mass_section);
		if (!p->mass_section)
			p->mass_section = mass_section;
		return ini_key_read(doc, vehicle_keys, p, mass_section, name, value);
	}
	if (section[0] == '\0')
		return ini_doc_error(doc, "'%s' outside a section (expected " VEHICLE_SECTIONS ")",
		                     name);
	return ini_doc_error(doc, "unknown section [%s] (expected " VEHICLE_SECTIONS ")", section);
}

/* The first item the coupled model needs that the file left out, or -1.
 * A pitch inertia is needed only where there is a pitch: a body on more
 * than one bogie, a bogie of more than one axle. */
static int vehicle_mass_missing(const vehicle_parse *p)
{
	static const mass_item required[] = {MASS_BODY,        MASS_BODY_PITCH, MASS_BOGIE,
	                                     MASS_BOGIE_PITCH, MASS_WHEELSET,   MASS_RADIUS,
	                                     MASS_PRIMARY_K,   MASS_SECONDARY_K};
	for (size_t i = 0; i < sizeof required / sizeof required[0]; i++) {
		mass_item m = required[i];
		if ((m == MASS_BODY_PITCH && p->bogies < 2) ||
		    (m == MASS_BOGIE_PITCH && p->axles < 2))
			continue;
		if (!p->has_mass[m])
			return (int)m;
	}
	/* a motor is optional, but half of one is not */
	bool motor = p->has_mass[MASS_MOTOR] || p->has_mass[MASS_MOTOR_SHARE];
	if (motor && !p->has_mass[MASS_MOTOR])
		return MASS_MOTOR;
	if (motor && !p->has_mass[MASS_MOTOR_SHARE])
		return MASS_MOTOR_SHARE;
	return -1;
}

/* The masses of a formula vehicle in SI (def->formula left to the caller);
 * false, with the reason in out->masses_missing, when the coupled model
 * lacks one of them. */
static bool vehicle_build_masses(const vehicle_parse *p, rw_vehicle_def *def, vehicle_desc *out)
{
	int missing = p->mass_section ? vehicle_mass_missing(p) : -1;
	if (!p->mass_section || missing >= 0) {
		if (!p->mass_section)
			snprintf(out->masses_missing, sizeof out->masses_missing, "%s",
			         VEHICLE_NO_MASSES);
		else
			snprintf(
			    out->masses_missing, sizeof out->masses_missing, "[%s] %s is missing%s",
			    vehicle_mass_key((mass_item)missing)->section,
			    vehicle_mass_key((mass_item)missing)->name,
			    missing == MASS_BODY_PITCH ? " (a body on two or more bogies pitches)"
			    : missing == MASS_BOGIE_PITCH
			        ? " (a bogie of two or more axles pitches)"
			        : "");
		return false;
	}
	const double *m = p->mass;
	memset(def, 0, sizeof *def);
	snprintf(def->name, sizeof def->name, "%s", p->name);
	def->body_mass = vehicle_t_to_kg(m[MASS_BODY]);
	def->body_pitch_inertia = vehicle_t_to_kg(m[MASS_BODY_PITCH]);
	def->bogie_mass = vehicle_t_to_kg(m[MASS_BOGIE]);
	def->bogie_pitch_inertia = vehicle_t_to_kg(m[MASS_BOGIE_PITCH]);
	def->wheelset_mass = vehicle_t_to_kg(m[MASS_WHEELSET]);
	def->wheel_radius = m[MASS_RADIUS];
	def->motor_mass = vehicle_t_to_kg(m[MASS_MOTOR]);
	def->motor_axle_share = m[MASS_MOTOR_SHARE];
	def->primary_stiffness = vehicle_knpmm_to_npm(m[MASS_PRIMARY_K]);
	def->primary_damping = vehicle_knspm_to_nspm(m[MASS_PRIMARY_C]);
	def->secondary_stiffness = vehicle_knpmm_to_npm(m[MASS_SECONDARY_K]);
	def->secondary_damping = vehicle_knspm_to_nspm(m[MASS_SECONDARY_C]);
	def->secondary_friction = rw_kn_to_n(m[MASS_FRICTION]);
	def->hertz = vehicle_gn_to_n(m[MASS_HERTZ]); /* 0: the core's default */
	return true;
}

/* The formula's required keys and a geometry whose bogies and sections
 * do not overlap; with masses, an axle load that agrees with them. */
static bool vehicle_build_formula(const vehicle_parse *p, vehicle_desc *out, char *err, size_t cap)
{
	rw_vehicle_def def;
	bool masses = vehicle_build_masses(p, &def, out);
	const char *missing = !p->has_sections                     ? "sections"
	                      : !p->has_bogies                     ? "bogies_per_section"
	                      : !p->has_axles                      ? "axles_per_bogie"
	                      : !p->has_base                       ? "bogie_base_m"
	                      : (!p->has_load && !masses)          ? "axle_load_kN"
	                      : (p->bogies > 1 && !p->has_centres) ? "bogie_centres_m"
	                      : (p->sections > 1 && !p->has_pitch) ? "section_pitch_m"
	                                                           : NULL;
	if (missing) {
		snprintf(err, cap, "[formula]: %s is missing", missing);
		return false;
	}
	if (p->axles > 1 && p->base <= 0.0) {
		snprintf(err, cap,
		         "[formula]: bogie_base_m must be greater than 0 with %d axles per bogie",
		         p->axles);
		return false;
	}
	if (p->bogies > 1 && p->centres <= p->base) {
		snprintf(
		    err, cap,
		    "[formula]: bogie_centres_m %g must exceed bogie_base_m %g (bogies overlap)",
		    p->centres, p->base);
		return false;
	}
	double section_length = (p->bogies - 1) * (p->has_centres ? p->centres : 0.0) + p->base;
	if (p->sections > 1 && p->pitch <= section_length) {
		snprintf(err, cap,
		         "[formula]: section_pitch_m %g must exceed the %g m from first to last "
		         "axle of a "
		         "section",
		         p->pitch, section_length);
		return false;
	}
	rw_formula f = {
	    .sections = p->sections,
	    .bogies = p->bogies,
	    .axles = p->axles,
	    .bogie_base = p->base,
	    .bogie_centres = p->has_centres ? p->centres : 0.0,
	    .section_pitch = p->has_pitch ? p->pitch : 0.0,
	    .axle_load = rw_kn_to_n(p->axle_load),
	};
	if (masses) {
		/* the constant-load model then carries the weight of the same masses */
		def.formula = f;
		double weight = rw_vehicle_def_axle_load(&def);
		if (!p->has_load)
			f.axle_load = weight;
		else if (fabs(f.axle_load - weight) > 0.01 * weight) {
			snprintf(
			    err, cap,
			    "[formula]: axle_load_kN %g disagrees with the masses' %.1f kN (more "
			    "than 1 %%)",
			    p->axle_load, rw_n_to_kn(weight));
			return false;
		}
	}
	rw_status st = rw_loads_from_formula(&out->loads, p->name, &f);
	if (st != RW_OK) {
		snprintf(err, cap, "[formula]: %s", rw_status_why(st));
		return false;
	}
	if (masses) {
		def.formula = f;
		st = rw_vehicle_def_check(&def);
		if (st != RW_OK) {
			snprintf(err, cap, "masses: %s", rw_status_why(st));
			return false;
		}
		out->has_masses = true;
		out->body_def = def;
	}
	out->has_formula = true;
	out->formula = f;
	return true;
}

/* The parsed file as a vehicle. */
static bool vehicle_build(const vehicle_parse *p, vehicle_desc *out, char *err, size_t cap)
{
	snprintf(out->description, sizeof out->description, "%s", p->description);
	snprintf(out->source, sizeof out->source, "%s", p->source);
	if (p->in_formula)
		return vehicle_build_formula(p, out, err, cap);
	if (!p->in_wheels || p->wheel_count == 0) {
		snprintf(err, cap, "no wheels: expected a [formula] or a [wheels] section");
		return false;
	}
	snprintf(out->masses_missing, sizeof out->masses_missing,
	         "a list of [wheels] has no masses: the coupled model needs a [formula] with "
	         "[body], [bogie], [wheelset], [primary], [secondary]");
	rw_status st = rw_loads_from_wheels(&out->loads, p->name, p->wheels, p->wheel_count);
	if (st != RW_OK) {
		snprintf(err, cap, "[wheels]: %s", rw_status_why(st));
		return false;
	}
	return true;
}

/* The default name of a file's vehicle: its base name without ".ini". */
static void vehicle_default_name(const char *spec, char *name, size_t cap)
{
	const char *base = strrchr(spec, '/');
	base = base ? base + 1 : spec;
	size_t len = strlen(base);
	if (len >= 4 && strcasecmp(base + len - 4, ".ini") == 0)
		len -= 4;
	if (len >= cap)
		len = cap - 1;
	memcpy(name, base, len);
	name[len] = '\0';
}

bool vehicle_masses_missing(const vehicle_desc *v, char *what, size_t cap)
{
	if (v->has_masses)
		return false;
	/* explicit --loads never went through a file */
	snprintf(what, cap, "%s", v->masses_missing[0] ? v->masses_missing : VEHICLE_NO_MASSES);
	return true;
}

config_status vehicle_load(const char *spec, vehicle_desc *out, char *err, size_t cap)
{
	memset(out, 0, sizeof *out);
	vehicle_parse *p = rw_alloc_zero(1, sizeof *p);
	if (!p)
		return config_nomem(err, cap);
	const asset *a;
	config_status st = ini_resolve_spec("vehicles", "vehicle", spec, &a, err, cap);
	if (st == CONFIG_OK) {
		if (a)
			snprintf(p->name, sizeof p->name, "%s", a->name);
		else
			vehicle_default_name(spec, p->name, sizeof p->name);
		st = ini_read_spec(a, spec, vehicle_handler, p, err, cap);
		if (st == CONFIG_OK && !vehicle_build(p, out, err, cap))
			st = CONFIG_BAD;
	}
	rw_free(p);
	return st;
}
