/* railwave app: the track's structure in a track file (PHYSICS.md section
 * 5): the rail as a beam ([rail]: Euler-Bernoulli or Timoshenko), the rail
 * seat's layers ([pad], [sleeper], [ballast], [subgrade]: per rail seat,
 * one rail and half a sleeper), a shear layer ([pasternak]) and where the
 * seats are ([support]: smeared or discrete sleepers). Read by
 * track_ini.c's handler, section by section, into a track_structure_parse
 * (the file's numbers in its units), then applied to the track's
 * definition in SI with the checks that need the whole file. The names of
 * the rail models and of the sleepers' placings are here too, for the
 * options (--rail-model, --sleepers) and the reports.
 */
#ifndef RAILWAVE_APP_TRACK_STRUCTURE_H
#define RAILWAVE_APP_TRACK_STRUCTURE_H

#include "config/ini_read.h"
#include "cli/numbers.h"
#include "railwave/railwave.h"

#include <stdbool.h>
#include <stddef.h>

/* The rows of the structure's sections, in the order their refusals list
 * them (track_structure.c's table). */
typedef enum track_key {
	TK_RAIL_MODEL,
	TK_SHEAR_MODULUS,
	TK_SHEAR_COEFFICIENT,
	TK_AREA,
	TK_PAD_STIFFNESS,
	TK_PAD_DAMPING,
	TK_PAD_LOSS,
	TK_SLEEPER_MASS,
	TK_BALLAST_STIFFNESS,
	TK_BALLAST_DAMPING,
	TK_BALLAST_LOSS,
	TK_BALLAST_MASS,
	TK_SUBGRADE_STIFFNESS,
	TK_SUBGRADE_DAMPING,
	TK_SUBGRADE_LOSS,
	TK_PASTERNAK,
	TK_SLEEPERS,
	TK_SLEEPER_OFFSET,
	TK_COUNT
} track_key;

/* What the structure's sections said, in the file's units; line[k]: the
 * line row k was read on (0: not given). */
typedef struct track_structure_parse {
	double value[TK_COUNT];
	int line[TK_COUNT];
	int section_line[TK_COUNT]; /* where key k's section began, when line[k] */
	int rail_model;             /* rw_rail_model, when line[TK_RAIL_MODEL] */
	int sleepers;               /* rw_sleepers, when line[TK_SLEEPERS] */
} track_structure_parse;

/* The sections track_structure_key reads, NULL-terminated ("rail", "pad",
 * ...), in the order a refusal lists them. */
extern const char *const TRACK_STRUCTURE_SECTIONS[];

/* One key of one of those sections; false after ini_doc_error (a value out
 * of its range, an unknown key listing the section's keys). */
bool track_structure_key(ini_doc *doc, track_structure_parse *st, const char *section,
                         const char *name, const char *value);

/* Where a track file gave what a later refusal names (0: not given), so
 * that the scenario's messages can point at the line. */
typedef struct track_lines {
	int modulus;   /* [track] season or modulus_MPa */
	int pad;       /* [pad] stiffness_MN_per_m */
	int loss[3];   /* loss_factor of [pad], [ballast], [subgrade] */
	int pasternak; /* [pasternak] shear_MN */
} track_lines;

/* The layers whose loss factors track_lines.loss holds, in its order. */
extern const char *const TRACK_LOSS_SECTIONS[3];

/* Applies what st holds to d (whose rail and spacing the [track] section
 * has set): the rail's model, shear modulus and coefficient and area, the
 * layers (enabled when any of [pad], [sleeper], [ballast] was given), the
 * shear layer, the sleepers. Refuses, into err, what only the whole file
 * shows: a layered track without one of the three or without its
 * required key, a layer's damping and loss factor both given, a subgrade
 * without a ballast mass or a ballast mass without a subgrade, [support]
 * on the Winkler layer, a shear layer on discrete sleepers. */
bool track_structure_apply(const track_structure_parse *st, rw_track_def *d, track_lines *lines,
                           char *err, size_t cap);

/* The ranges of the structure's numbers, in the file's units (shared by the
 * refusals that name a key's range). */
extern const num_spec NUM_LAYER_STIFFNESS;

/* "euler-bernoulli" | "timoshenko"; "smeared" | "discrete" */
const char *track_rail_model_name(rw_rail_model m);
const char *track_sleepers_name(rw_sleepers s);
/* Case-insensitive; false when name is none of them. */
bool track_rail_model_find(const char *name, rw_rail_model *out);
bool track_sleepers_find(const char *name, rw_sleepers *out);

/* The structure's units, converted here only (railwave/units.h has no
 * stiffness per seat, no GPa and no area). MN/m <-> N/m and MN <-> N;
 * GPa <-> Pa; cm^2 <-> m^2. kN s/m is rw_kns_to_ns's. */
static inline double track_mn_to_n(double mn) { return mn * 1e6; }
static inline double track_n_to_mn(double n) { return n * 1e-6; }
static inline double track_gpa_to_pa(double gpa) { return gpa * 1e9; }
static inline double track_pa_to_gpa(double pa) { return pa * 1e-9; }
static inline double track_cm2_to_m2(double cm2) { return cm2 * 1e-4; }
static inline double track_m2_to_cm2(double m2) { return m2 * 1e4; }

#endif
