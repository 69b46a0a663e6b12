/* railwave app: track INI files (parsed by inih through ini_read). */
#include "config/track_ini.h"

#include "config/assets.h"
#include "config/ini_read.h"
#include "config/track_structure.h"
#include "cli/numbers.h"
#include "railwave/alloc.h"
#include "railwave/units.h"

#include <errno.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* What a file said, in user units; applied in a fixed order after the
 * whole file is read (a rail preset before the overrides of its values). */
typedef struct track_parse {
	char name[64];
	char description[160];
	char source[240];
	const rw_rail *rail;
	const rw_season *season;
	bool has_ei, has_rail_mass, has_w_foot, has_w_head, has_modulus, has_damping, has_added,
	    has_sleeper;
	double ei, rail_mass, w_foot, w_head, modulus, damping, added, sleeper;
	int season_line, modulus_line, damping_line;
	int segment_count;
	rw_segment segments[RW_MAX_SEGMENTS]; /* SI */
	int segment_lines[RW_MAX_SEGMENTS];
	bool in_joints, has_spacing, has_offset, has_zone, has_dip, has_bar, has_bar_length;
	double spacing, offset, zone, dip, bar, bar_length;
	bool in_random, has_lo, has_hi, has_corr, has_seed;
	double lo, hi, corr;
	uint64_t seed;
	track_structure_parse structure; /* [rail], [pad], [sleeper], ... */
} track_parse;

static const num_spec NUM_BAR_LENGTH = {"m", 0.0, 10.0, false};
static const num_spec NUM_ZONE = {"m", 0.0, 100.0, true};

static bool track_rail(ini_doc *doc, void *target, const ini_key *k, const char *value)
{
	(void)k;
	track_parse *p = target;
	p->rail = rw_rail_find(value);
	return p->rail ? true
	               : ini_doc_error(doc, "rail '%s': unknown (expected R65 or UIC60)", value);
}

static bool track_season(ini_doc *doc, void *target, const ini_key *k, const char *value)
{
	(void)k;
	track_parse *p = target;
	p->season = rw_season_find(value);
	p->season_line = doc->line;
	return p->season
	           ? true
	           : ini_doc_error(doc, "season '%s': unknown (expected summer or winter)", value);
}

/* The modulus, and its line for a refusal once the season is known. */
static bool track_modulus(ini_doc *doc, void *target, const ini_key *k, const char *value)
{
	track_parse *p = target;
	p->modulus_line = doc->line;
	return ini_key_number(doc, target, k, value);
}

/* The damping, and its line for a refusal on a layered track. */
static bool track_damping(ini_doc *doc, void *target, const ini_key *k, const char *value)
{
	track_parse *p = target;
	p->damping_line = doc->line;
	return ini_key_number(doc, target, k, value);
}

static bool track_seed(ini_doc *doc, void *target, const ini_key *k, const char *value)
{
	(void)k;
	track_parse *p = target;
	char *end = NULL;
	errno = 0;
	unsigned long long v = strtoull(value, &end, 10);
	if (value[0] < '0' || value[0] > '9' || *end != '\0' || errno)
		return ini_doc_error(doc, "seed '%s': expected a whole number, 0 or more", value);
	p->seed = (uint64_t)v;
	return p->has_seed = true;
}

#define TEXT(S, N, F)                                                                              \
	{                                                                                          \
		(S), (N), ini_key_text, offsetof(track_parse, F), INI_NONE, NULL,                  \
		    sizeof(((track_parse *)0)->F)                                                  \
	}
#define NUMBER(S, N, F, G, R)                                                                      \
	{                                                                                          \
		(S), (N), ini_key_number, offsetof(track_parse, F), offsetof(track_parse, G), (R), \
		    0                                                                              \
	}
#define OWN(S, N, FN)                                                                              \
	{                                                                                          \
		(S), (N), (FN), 0, INI_NONE, NULL, 0                                               \
	}

/* The keys of [track], [joints] and [random], in the order their refusals
 * list them; [segments] has positions for keys. */
static const ini_key track_keys[] = {
    TEXT("track", "name", name),
    TEXT("track", "description", description),
    TEXT("track", "source", source),
    OWN("track", "rail", track_rail),
    NUMBER("track", "ei_MNm2", ei, has_ei, &NUM_EI),
    NUMBER("track", "rail_mass_kg_per_m", rail_mass, has_rail_mass, &NUM_RAIL_MASS),
    NUMBER("track", "w_foot_cm3", w_foot, has_w_foot, &NUM_SECTION_MODULUS),
    NUMBER("track", "w_head_cm3", w_head, has_w_head, &NUM_SECTION_MODULUS),
    OWN("track", "season", track_season),
    {"track", "modulus_MPa", track_modulus, offsetof(track_parse, modulus),
     offsetof(track_parse, has_modulus), &NUM_MODULUS, 0},
    {"track", "damping_kNs_per_m2", track_damping, offsetof(track_parse, damping),
     offsetof(track_parse, has_damping), &NUM_DAMPING, 0},
    NUMBER("track", "added_mass_kg_per_m", added, has_added, &NUM_ADDED_MASS),
    NUMBER("track", "sleeper_spacing_m", sleeper, has_sleeper, &NUM_SLEEPER),
    NUMBER("joints", "spacing_m", spacing, has_spacing, &NUM_JOINT_SPACING),
    NUMBER("joints", "offset_m", offset, has_offset, &NUM_POSITION),
    NUMBER("joints", "zone_m", zone, has_zone, &NUM_ZONE),
    NUMBER("joints", "dip", dip, has_dip, &NUM_FACTOR),
    NUMBER("joints", "bar", bar, has_bar, &NUM_FACTOR),
    NUMBER("joints", "bar_length_m", bar_length, has_bar_length, &NUM_BAR_LENGTH),
    NUMBER("random", "lo_MPa", lo, has_lo, &NUM_MODULUS),
    NUMBER("random", "hi_MPa", hi, has_hi, &NUM_MODULUS),
    NUMBER("random", "corr_m", corr, has_corr, &NUM_CORR),
    OWN("random", "seed", track_seed),
    {NULL, NULL, NULL, 0, INI_NONE, NULL, 0},
};

#undef TEXT
#undef NUMBER
#undef OWN

/* "X = MODULUS [: DAMPING]" */
static bool track_key_segment(ini_doc *doc, track_parse *p, const char *name, const char *value)
{
	if (p->segment_count == RW_MAX_SEGMENTS)
		return ini_doc_error(doc, "more than %d segments", RW_MAX_SEGMENTS);
	double x, modulus, damping = -1.0;
	if (!ini_doc_number(doc, "segment position", name, &NUM_POSITION, &x))
		return false;
	char buf[128], *f[3];
	int n = text_split(value, ':', buf, sizeof buf, f, 3);
	if (n < 1 || n > 2)
		return ini_doc_error(
		    doc, "segment '%s = %s': expected X = MODULUS_MPa [: DAMPING_kNs_per_m2]", name,
		    value);
	if (!ini_doc_number(doc, "segment modulus", text_trim(f[0]), &NUM_MODULUS, &modulus))
		return false;
	if (n == 2) {
		if (!ini_doc_number(doc, "segment damping", text_trim(f[1]), &NUM_DAMPING,
		                    &damping))
			return false;
		damping = rw_kns_to_ns(damping);
	}
	rw_segment *s = &p->segments[p->segment_count];
	s->x = x;
	s->modulus = rw_mpa_to_pa(modulus);
	s->damping = damping;
	p->segment_lines[p->segment_count] = doc->line;
	p->segment_count++;
	return true;
}

/* The sections of a track file, in the order a refusal lists them: these,
 * then the structure's (TRACK_STRUCTURE_SECTIONS). */
static const char *const TRACK_SECTIONS[] = {"track", "segments", "joints", "random", NULL};

static bool track_section_in(const char *const *names, const char *section)
{
	for (; *names; names++)
		if (strcmp(*names, section) == 0)
			return true;
	return false;
}

/* "[track], [segments], ... or [support]", from the two lists. */
static void track_sections_text(char *buf, size_t cap)
{
	const char *const *lists[2] = {TRACK_SECTIONS, TRACK_STRUCTURE_SECTIONS};
	int total = 0, n = 0;
	for (int l = 0; l < 2; l++)
		for (const char *const *s = lists[l]; *s; s++)
			total++;
	size_t len = 0;
	buf[0] = '\0';
	for (int l = 0; l < 2; l++)
		for (const char *const *s = lists[l]; *s && len < cap; s++, n++) {
			const char *sep = n == 0 ? "" : n == total - 1 ? " or " : ", ";
			int w = snprintf(buf + len, cap - len, "%s[%s]", sep, *s);
			len = w > 0 ? len + (size_t)w : len;
		}
}

static bool track_handler(ini_doc *doc, void *user, const char *section, const char *name,
                          const char *value)
{
	track_parse *p = user;
	if (strcmp(section, "segments") == 0)
		return track_key_segment(doc, p, name, value);
	const bool joints = strcmp(section, "joints") == 0, random = strcmp(section, "random") == 0;
	p->in_joints |= joints;
	p->in_random |= random;
	if (track_section_in(TRACK_SECTIONS, section))
		return ini_key_read(doc, track_keys, p, section, name, value);
	if (track_section_in(TRACK_STRUCTURE_SECTIONS, section))
		return track_structure_key(doc, &p->structure, section, name, value);
	char expected[200];
	track_sections_text(expected, sizeof expected);
	if (section[0] == '\0')
		return ini_doc_error(doc, "'%s' outside a section (expected %s)", name, expected);
	return ini_doc_error(doc, "unknown section [%s] (expected %s)", section, expected);
}

bool track_modulus_in_season(const rw_season *season, double modulus, char *err, size_t cap)
{
	if (modulus >= season->modulus_lo && modulus <= season->modulus_hi)
		return true;
	snprintf(err, cap, "outside the %s range (expected %g to %g MPa, or leave out the season)",
	         season->name, rw_pa_to_mpa(season->modulus_lo), rw_pa_to_mpa(season->modulus_hi));
	return false;
}

static int track_segment_cmp(const void *a, const void *b)
{
	const rw_segment *sa = a, *sb = b;
	return (sa->x > sb->x) - (sa->x < sb->x);
}

/* Rail, foundation and mass of [track]. */
static bool track_apply_track(const track_parse *p, track_desc *out, char *err, size_t cap)
{
	rw_track_def *d = &out->def;
	if (p->rail)
		d->rail = *p->rail;
	if (p->has_ei)
		d->rail.ei = rw_mnm2_to_nm2(p->ei);
	if (p->has_rail_mass)
		d->rail.mass = p->rail_mass;
	if (p->has_w_foot)
		d->rail.w_foot = rw_cm3_to_m3(p->w_foot);
	if (p->has_w_head)
		d->rail.w_head = rw_cm3_to_m3(p->w_head);
	snprintf(out->season, sizeof out->season, "%s", "custom");
	if (p->season) {
		d->modulus = p->season->modulus;
		snprintf(out->season, sizeof out->season, "%s", p->season->name);
	}
	if (p->has_modulus) {
		d->modulus = rw_mpa_to_pa(p->modulus);
		char why[160];
		if (p->season && !track_modulus_in_season(p->season, d->modulus, why, sizeof why)) {
			snprintf(err, cap, "line %d: modulus_MPa '%g': %s", p->modulus_line,
			         p->modulus, why);
			return false;
		}
		if (!p->season)
			snprintf(out->season, sizeof out->season, "%s", "custom");
	}
	if (!p->season && !p->has_modulus) {
		/* the core's default modulus is the summer default */
		const rw_season *summer = rw_season_find("summer");
		if (summer && d->modulus == summer->modulus)
			snprintf(out->season, sizeof out->season, "%s", "summer");
	}
	if (p->has_damping)
		d->damping = rw_kns_to_ns(p->damping);
	if (p->has_added)
		d->added_mass = p->added;
	if (p->has_sleeper)
		d->sleeper_spacing = p->sleeper;
	return true;
}

/* The layers' damping acts on a layered track, not the Winkler layer's: a
 * damping of [track] or of a segment is refused. */
static bool track_layered_damping(const track_parse *p, char *err, size_t cap)
{
	static const char *const why =
	    "the layers' damping acts: give damping_kNs_per_m in [pad] and [ballast]";
	if (p->has_damping) {
		snprintf(err, cap,
		         "line %d: damping_kNs_per_m2 with [pad], [sleeper] and [ballast]: %s",
		         p->damping_line, why);
		return false;
	}
	for (int i = 0; i < p->segment_count; i++)
		if (p->segments[i].damping >= 0.0) {
			snprintf(
			    err, cap,
			    "line %d: a segment's damping with [pad], [sleeper] and [ballast]: "
			    "%s",
			    p->segment_lines[i], why);
			return false;
		}
	return true;
}

/* [rail], [pad], [sleeper], [ballast], [subgrade], [pasternak] and
 * [support]. A layered track's modulus is its layers' own static modulus
 * unless the file gives a season or modulus_MPa (the core then scales the
 * ballast to it); its Winkler damping does not act (0). */
static bool track_apply_structure(const track_parse *p, track_desc *out, char *err, size_t cap)
{
	rw_track_def *d = &out->def;
	if (!track_structure_apply(&p->structure, d, &out->lines, err, cap))
		return false;
	out->lines.modulus = p->has_modulus ? p->modulus_line : p->season ? p->season_line : 0;
	if (!d->layers.enabled)
		return true;
	if (!track_layered_damping(p, err, cap))
		return false;
	d->damping = 0.0;
	if (!out->lines.modulus) {
		d->modulus = rw_layers_modulus(&d->layers, d->sleeper_spacing);
		snprintf(out->season, sizeof out->season, "%s", "custom");
	}
	return true;
}

/* [segments], [joints] and [random]. */
static bool track_apply_variation(track_parse *p, track_desc *out, char *err, size_t cap)
{
	rw_track_def *d = &out->def;
	qsort(p->segments, (size_t)p->segment_count, sizeof p->segments[0], track_segment_cmp);
	for (int i = 1; i < p->segment_count; i++)
		if (p->segments[i].x == p->segments[i - 1].x) {
			snprintf(err, cap, "[segments]: two segments start at x = %g m",
			         p->segments[i].x);
			return false;
		}
	d->segment_count = p->segment_count;
	memcpy(d->segments, p->segments, sizeof p->segments[0] * (size_t)p->segment_count);
	if (p->in_joints) {
		if (!p->has_spacing) {
			snprintf(err, cap, "[joints]: spacing_m is missing");
			return false;
		}
		d->joints.spacing = p->spacing;
		if (p->has_offset)
			d->joints.offset = p->offset;
		if (p->has_zone)
			d->joints.zone = p->zone;
		if (p->has_dip)
			d->joints.dip = p->dip;
		if (p->has_bar)
			d->joints.bar = p->bar;
		if (p->has_bar_length)
			d->joints.bar_length = p->bar_length;
	}
	if (p->in_random) {
		const char *missing = !p->has_lo     ? "lo_MPa"
		                      : !p->has_hi   ? "hi_MPa"
		                      : !p->has_corr ? "corr_m"
		                      : !p->has_seed ? "seed"
		                                     : NULL;
		if (missing) {
			snprintf(err, cap, "[random]: %s is missing", missing);
			return false;
		}
		if (p->hi <= p->lo) {
			snprintf(err, cap, "[random]: hi_MPa %g must exceed lo_MPa %g", p->hi,
			         p->lo);
			return false;
		}
		d->random.enabled = true;
		d->random.lo = rw_mpa_to_pa(p->lo);
		d->random.hi = rw_mpa_to_pa(p->hi);
		d->random.corr = p->corr;
		d->random.seed = p->seed;
	}
	return true;
}

static bool track_build(track_parse *p, track_desc *out, char *err, size_t cap)
{
	out->def = rw_track_default_def();
	snprintf(out->name, sizeof out->name, "%s", p->name);
	snprintf(out->description, sizeof out->description, "%s", p->description);
	snprintf(out->source, sizeof out->source, "%s", p->source);
	return track_apply_track(p, out, err, cap) && track_apply_structure(p, out, err, cap) &&
	       track_apply_variation(p, out, err, cap);
}

config_status track_load(const char *spec, track_desc *out, char *err, size_t cap)
{
	memset(out, 0, sizeof *out);
	track_parse *p = rw_alloc_zero(1, sizeof *p);
	if (!p)
		return config_nomem(err, cap);
	const asset *a;
	config_status st = ini_resolve_spec("tracks", "track", spec, &a, err, cap);
	if (st == CONFIG_OK) {
		snprintf(p->name, sizeof p->name, "%s", a ? a->name : spec);
		st = ini_read_spec(a, spec, track_handler, p, err, cap);
		if (st == CONFIG_OK && !track_build(p, out, err, cap))
			st = CONFIG_BAD;
	}
	rw_free(p);
	return st;
}

config_status track_load_default(track_desc *out, char *err, size_t cap)
{
	return track_load("default", out, err, cap);
}
