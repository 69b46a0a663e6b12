/* railwave app: a track file's structure sections (track_structure.h). */
#include "config/track_structure.h"

#include "railwave/units.h"

#include <stdio.h>
#include <string.h>
#include <strings.h>

/* Per rail seat: pads 60-500 MN/m, ballast 20-200, a subgrade about 80
 * (PHYSICS.md section 5); a sleeper 125-150 kg, the participating ballast
 * 300-700 kg; damping 15-80 kN s/m; loss factors up to about 1 (the
 * core's limit is 2). A rail's shear modulus is 81 GPa, its shear
 * coefficient 0.34-0.5 (at most 1), its area 60-100 cm^2. The bounds are
 * generous: they refuse what is no track's, not what is unusual. */
const num_spec NUM_LAYER_STIFFNESS = {"MN/m", 0.0, 1e4, true};
static const num_spec NUM_LAYER_DAMPING = {"kN s/m", 0.0, 1e4, false};
static const num_spec NUM_LOSS_FACTOR = {"a loss factor", 0.0, 2.0, true};
static const num_spec NUM_SLEEPER_MASS = {"kg", 0.0, 1e4, true};
static const num_spec NUM_BALLAST_MASS = {"kg", 0.0, 1e5, true};
static const num_spec NUM_SHEAR_MODULUS = {"GPa", 0.0, 1e3, true};
static const num_spec NUM_SHEAR_COEFFICIENT = {"a shear coefficient", 0.0, 1.0, true};
static const num_spec NUM_RAIL_AREA = {"cm^2", 0.0, 1e3, true};
static const num_spec NUM_PASTERNAK = {"MN", 0.0, 1e4, true};

static const char *const RAIL_MODEL_NAMES[] = {"euler-bernoulli", "timoshenko"};
static const char *const SLEEPERS_NAMES[] = {"smeared", "discrete"};

const char *const TRACK_STRUCTURE_SECTIONS[] = {
    "rail", "pad", "sleeper", "ballast", "subgrade", "pasternak", "support", NULL,
};

const char *const TRACK_LOSS_SECTIONS[3] = {"pad", "ballast", "subgrade"};

const char *track_rail_model_name(rw_rail_model m) { return RAIL_MODEL_NAMES[m]; }
const char *track_sleepers_name(rw_sleepers s) { return SLEEPERS_NAMES[s]; }

static int track_name_index(const char *name, const char *const names[2])
{
	for (int i = 0; i < 2; i++)
		if (strcasecmp(name, names[i]) == 0)
			return i;
	return -1;
}

bool track_rail_model_find(const char *name, rw_rail_model *out)
{
	int i = track_name_index(name, RAIL_MODEL_NAMES);
	if (i >= 0)
		*out = (rw_rail_model)i;
	return i >= 0;
}

bool track_sleepers_find(const char *name, rw_sleepers *out)
{
	int i = track_name_index(name, SLEEPERS_NAMES);
	if (i >= 0)
		*out = (rw_sleepers)i;
	return i >= 0;
}

static bool track_key_rail_model(ini_doc *doc, void *target, const ini_key *k, const char *value)
{
	rw_rail_model m;
	if (!track_rail_model_find(value, &m))
		return ini_doc_error(doc, "[%s] %s '%s': unknown (expected %s or %s)", k->section,
		                     k->name, value, RAIL_MODEL_NAMES[0], RAIL_MODEL_NAMES[1]);
	((track_structure_parse *)target)->rail_model = (int)m;
	return true;
}

static bool track_key_sleepers(ini_doc *doc, void *target, const ini_key *k, const char *value)
{
	rw_sleepers s;
	if (!track_sleepers_find(value, &s))
		return ini_doc_error(doc, "[%s] %s '%s': unknown (expected %s or %s)", k->section,
		                     k->name, value, SLEEPERS_NAMES[0], SLEEPERS_NAMES[1]);
	((track_structure_parse *)target)->sleepers = (int)s;
	return true;
}

#define NUMBER(K, S, N, R)                                                                         \
	[K] = {(S),                                                                                \
	       (N),                                                                                \
	       ini_key_section_number,                                                             \
	       offsetof(track_structure_parse, value) + (size_t)(K) * sizeof(double),              \
	       INI_NONE,                                                                           \
	       (R),                                                                                \
	       0}
#define OWN(K, S, N, FN) [K] = {(S), (N), (FN), 0, INI_NONE, NULL, 0}

/* Row k of the table is key k of track_key; the sections' keys in the order
 * a refusal lists them. */
static const ini_key structure_keys[TK_COUNT + 1] = {
    OWN(TK_RAIL_MODEL, "rail", "model", track_key_rail_model),
    NUMBER(TK_SHEAR_MODULUS, "rail", "shear_modulus_GPa", &NUM_SHEAR_MODULUS),
    NUMBER(TK_SHEAR_COEFFICIENT, "rail", "shear_coefficient", &NUM_SHEAR_COEFFICIENT),
    NUMBER(TK_AREA, "rail", "area_cm2", &NUM_RAIL_AREA),
    NUMBER(TK_PAD_STIFFNESS, "pad", "stiffness_MN_per_m", &NUM_LAYER_STIFFNESS),
    NUMBER(TK_PAD_DAMPING, "pad", "damping_kNs_per_m", &NUM_LAYER_DAMPING),
    NUMBER(TK_PAD_LOSS, "pad", "loss_factor", &NUM_LOSS_FACTOR),
    NUMBER(TK_SLEEPER_MASS, "sleeper", "mass_kg", &NUM_SLEEPER_MASS),
    NUMBER(TK_BALLAST_STIFFNESS, "ballast", "stiffness_MN_per_m", &NUM_LAYER_STIFFNESS),
    NUMBER(TK_BALLAST_DAMPING, "ballast", "damping_kNs_per_m", &NUM_LAYER_DAMPING),
    NUMBER(TK_BALLAST_LOSS, "ballast", "loss_factor", &NUM_LOSS_FACTOR),
    NUMBER(TK_BALLAST_MASS, "ballast", "mass_kg", &NUM_BALLAST_MASS),
    NUMBER(TK_SUBGRADE_STIFFNESS, "subgrade", "stiffness_MN_per_m", &NUM_LAYER_STIFFNESS),
    NUMBER(TK_SUBGRADE_DAMPING, "subgrade", "damping_kNs_per_m", &NUM_LAYER_DAMPING),
    NUMBER(TK_SUBGRADE_LOSS, "subgrade", "loss_factor", &NUM_LOSS_FACTOR),
    NUMBER(TK_PASTERNAK, "pasternak", "shear_MN", &NUM_PASTERNAK),
    OWN(TK_SLEEPERS, "support", "sleepers", track_key_sleepers),
    NUMBER(TK_SLEEPER_OFFSET, "support", "offset_m", &NUM_POSITION),
    [TK_COUNT] = {NULL, NULL, NULL, 0, INI_NONE, NULL, 0},
};

#undef NUMBER
#undef OWN

bool track_structure_key(ini_doc *doc, track_structure_parse *st, const char *section,
                         const char *name, const char *value)
{
	for (int k = 0; k < TK_COUNT; k++) {
		const ini_key *row = &structure_keys[k];
		if (strcmp(row->section, section) != 0 || strcmp(row->name, name) != 0)
			continue;
		if (!row->read(doc, st, row, value))
			return false;
		st->line[k] = doc->line;
		st->section_line[k] = ini_doc_section_line(doc, section);
		return true;
	}
	/* the refusal, listing the section's keys */
	return ini_key_read(doc, structure_keys, st, section, name, value);
}

/* The line a section began on; 0 when none of its keys was given (inih
 * tells a reader of a section by its keys only). */
static int track_section_line(const track_structure_parse *st, const char *section)
{
	for (int k = 0; k < TK_COUNT; k++)
		if (st->line[k] && strcmp(structure_keys[k].section, section) == 0)
			return st->section_line[k];
	return 0;
}

/* "[pad] on line 4: stiffness_MN_per_m is missing (expected MN/m, ...)". */
static bool track_missing(const track_structure_parse *st, track_key k, char *err, size_t cap)
{
	const ini_key *row = &structure_keys[k];
	char range[96];
	num_range(row->range, range, sizeof range);
	snprintf(err, cap, "[%s] on line %d: %s is missing (expected %s)", row->section,
	         track_section_line(st, row->section), row->name, range);
	return false;
}

/* A layer's keys: stiffness, damping, loss factor. */
typedef struct track_layer_keys {
	track_key stiffness, damping, loss;
} track_layer_keys;
static const track_layer_keys LAYER_KEYS[3] = {
    {TK_PAD_STIFFNESS, TK_PAD_DAMPING, TK_PAD_LOSS},
    {TK_BALLAST_STIFFNESS, TK_BALLAST_DAMPING, TK_BALLAST_LOSS},
    {TK_SUBGRADE_STIFFNESS, TK_SUBGRADE_DAMPING, TK_SUBGRADE_LOSS},
};

static rw_layer track_layer(const track_structure_parse *st, const track_layer_keys *k)
{
	return (rw_layer){
	    .stiffness = track_mn_to_n(st->value[k->stiffness]),
	    .damping = st->line[k->damping] ? rw_kns_to_ns(st->value[k->damping]) : 0.0,
	    .loss_factor = st->line[k->loss] ? st->value[k->loss] : 0.0,
	};
}

/* [pad], [sleeper] and [ballast] all there, each with its required key. */
static bool track_layers_complete(const track_structure_parse *st, char *err, size_t cap)
{
	static const char *const three[3] = {"pad", "sleeper", "ballast"};
	static const track_key required[3] = {TK_PAD_STIFFNESS, TK_SLEEPER_MASS,
	                                      TK_BALLAST_STIFFNESS};
	const char *given = NULL;
	for (int i = 0; i < 3 && !given; i++)
		if (track_section_line(st, three[i]))
			given = three[i];
	for (int i = 0; i < 3; i++)
		if (!track_section_line(st, three[i])) {
			snprintf(err, cap,
			         "[%s] is missing: [%s] on line %d makes the track layered, which "
			         "needs [pad], [sleeper] and [ballast]",
			         three[i], given, track_section_line(st, given));
			return false;
		}
	for (int i = 0; i < 3; i++)
		if (!st->line[required[i]])
			return track_missing(st, required[i], err, cap);
	return true;
}

/* A layer's damping is viscous or hysteretic, not both; the subgrade and
 * the ballast mass come together. */
static bool track_layers_consistent(const track_structure_parse *st, char *err, size_t cap)
{
	for (int i = 0; i < 3; i++) {
		const track_layer_keys *k = &LAYER_KEYS[i];
		int c = st->line[k->damping], eta = st->line[k->loss];
		if (c && eta) {
			snprintf(err, cap,
			         "line %d: [%s] %s with %s (line %d): give one of them (a viscous "
			         "damping for the time domain, a loss factor for the frequency "
			         "domain)",
			         c > eta ? c : eta, TRACK_LOSS_SECTIONS[i],
			         structure_keys[c > eta ? k->damping : k->loss].name,
			         structure_keys[c > eta ? k->loss : k->damping].name,
			         c > eta ? eta : c);
			return false;
		}
	}
	const int subgrade = track_section_line(st, "subgrade"), mass = st->line[TK_BALLAST_MASS];
	if (subgrade && !mass) {
		snprintf(
		    err, cap,
		    "line %d: [subgrade] without mass_kg in [ballast]: the subgrade carries the "
		    "ballast mass (give [ballast] mass_kg)",
		    subgrade);
		return false;
	}
	if (mass && !subgrade) {
		snprintf(err, cap,
		         "line %d: [ballast] mass_kg without [subgrade]: the ballast mass rests on "
		         "the subgrade (give [subgrade] stiffness_MN_per_m)",
		         mass);
		return false;
	}
	if (subgrade && !st->line[TK_SUBGRADE_STIFFNESS])
		return track_missing(st, TK_SUBGRADE_STIFFNESS, err, cap);
	return true;
}

/* [support] and [pasternak]: where the seats are, and a shear layer only
 * on a continuous support. */
static bool track_support_consistent(const track_structure_parse *st, bool layered, char *err,
                                     size_t cap)
{
	const int support = track_section_line(st, "support");
	if (support && !layered) {
		snprintf(err, cap,
		         "line %d: [support]: the Winkler layer has no sleepers to place (give "
		         "[pad], [sleeper] and [ballast])",
		         support);
		return false;
	}
	const int discrete = st->line[TK_SLEEPERS] && st->sleepers == RW_SLEEPERS_DISCRETE
	                         ? st->line[TK_SLEEPERS]
	                         : 0;
	if (discrete && st->line[TK_PASTERNAK]) {
		snprintf(err, cap,
		         "line %d: [pasternak] shear_MN with [support] sleepers = discrete (line "
		         "%d): a shear layer needs a continuous support (smeared sleepers or the "
		         "Winkler layer)",
		         st->line[TK_PASTERNAK], discrete);
		return false;
	}
	return true;
}

static void track_apply_rail(const track_structure_parse *st, rw_track_def *d)
{
	if (st->line[TK_RAIL_MODEL])
		d->rail_model = (rw_rail_model)st->rail_model;
	if (st->line[TK_SHEAR_MODULUS])
		d->shear_modulus = track_gpa_to_pa(st->value[TK_SHEAR_MODULUS]);
	if (st->line[TK_SHEAR_COEFFICIENT])
		d->shear_coefficient = st->value[TK_SHEAR_COEFFICIENT];
	if (st->line[TK_AREA])
		d->rail.area = track_cm2_to_m2(st->value[TK_AREA]);
	if (st->line[TK_PASTERNAK])
		d->pasternak = track_mn_to_n(st->value[TK_PASTERNAK]);
}

bool track_structure_apply(const track_structure_parse *st, rw_track_def *d, track_lines *lines,
                           char *err, size_t cap)
{
	track_apply_rail(st, d);
	lines->pasternak = st->line[TK_PASTERNAK];
	const bool layered = track_section_line(st, "pad") || track_section_line(st, "sleeper") ||
	                     track_section_line(st, "ballast");
	if ((layered && !track_layers_complete(st, err, cap)) ||
	    !track_layers_consistent(st, err, cap) ||
	    !track_support_consistent(st, layered, err, cap))
		return false;
	if (!layered)
		return true;
	rw_layers *l = &d->layers;
	l->enabled = true;
	l->pad = track_layer(st, &LAYER_KEYS[0]);
	l->sleeper_mass = st->value[TK_SLEEPER_MASS];
	l->ballast = track_layer(st, &LAYER_KEYS[1]);
	if (st->line[TK_BALLAST_MASS]) {
		l->ballast_mass = st->value[TK_BALLAST_MASS];
		l->subgrade = track_layer(st, &LAYER_KEYS[2]);
	}
	l->sleepers = st->line[TK_SLEEPERS] ? (rw_sleepers)st->sleepers : RW_SLEEPERS_SMEARED;
	l->sleeper_offset = st->line[TK_SLEEPER_OFFSET] ? st->value[TK_SLEEPER_OFFSET] : 0.0;
	lines->pad = st->line[TK_PAD_STIFFNESS];
	for (int i = 0; i < 3; i++)
		lines->loss[i] = st->line[LAYER_KEYS[i].loss];
	return true;
}
