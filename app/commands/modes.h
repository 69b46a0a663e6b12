/* railwave modes: the vehicle's natural modes on rigid track, the
 * wheelset's P2 frequency on the track, and the speeds at which the
 * periodic excitations of a run meet them, as steps a caller can take one
 * by one: parse the options,
 * compute, then format as text, CSV or JSON. */
#ifndef RAILWAVE_APP_COMMANDS_MODES_H
#define RAILWAVE_APP_COMMANDS_MODES_H

#include "analysis/resonance.h"
#include "cli/diag.h"
#include "cli/options.h"
#include "cli/output.h"
#include "config/scenario.h"
#include "config/scenario_options.h"
#include "railwave/limits.h"
#include "railwave/railwave.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#define MODES_DEFAULT_VMIN_KMH  60.0
#define MODES_DEFAULT_VMAX_KMH  160.0
#define MODES_DEFAULT_HARMONICS 10
#define MODES_MAX_HARMONICS     RW_HARMONIC_ORDER_MAX
/* the harmonics, and joint, sleeper, bogie base, axle spacing and bogie
 * centres passing */
#define MODES_MAX_EXCITATIONS (MODES_MAX_HARMONICS + 5)

typedef enum modes_format { MODES_TEXT, MODES_CSV, MODES_JSON } modes_format;

typedef struct modes_opts {
	scenario_opts scn; /* ten of the physical options; --speed, --loads, --damping and
	                      the FE options are not taken */
	bool has_joints;
	double joints;     /* m */
	double vmin, vmax; /* km/h */
	int harmonics;
	modes_format format;
	const char *out; /* NULL: standard output */
} modes_opts;

/* A periodic excitation of frequency v / wavelength, with its name. */
typedef struct modes_excitation {
	char name[40];
	resonance_excitation x;
} modes_excitation;

/* What an excitation can meet: a body or bogie mode of the rigid track, or
 * P2. */
typedef struct modes_target {
	char name[96];
	double frequency; /* Hz */
	double damping_ratio;
	bool has_damping; /* P2 has none of its own here */
} modes_target;

/* Everything the output needs; modes_result_free frees it. */
typedef struct modes_result {
	scenario *scn;          /* what was computed */
	rw_vehicle_def vehicle; /* the vehicle's masses, --axle-load applied */
	rw_beam beam;           /* the track's beam at its modulus */
	bool modulus_varies;    /* segments or a random field: P2 is at the modulus alone */
	double p2_lo, p2_hi;    /* Hz, P2 over the track's moduli when modulus_varies */
	double k_lo, k_hi;      /* N/m^2, those moduli */
	double joint_spacing;   /* m; 0: no joints */
	double vmin, vmax;      /* m/s */
	int harmonics;
	int mode_count;
	rw_mode modes[RW_MAX_VEHICLE_DOFS];
	int p2_count;
	resonance_p2 p2[RW_MAX_WHEELS];
	int excitation_count;
	modes_excitation excitations[MODES_MAX_EXCITATIONS];
	int target_count;
	modes_target targets[RW_MAX_VEHICLE_DOFS + RW_MAX_WHEELS];
	int hit_count;
	resonance_hit *hits;
} modes_result;

/* The options (argv[0] is the subcommand's name); *help set for --help. */
int modes_parse(int argc, char **argv, modes_opts *o, bool *help, diag *d);
void modes_help(FILE *f);
/* Resolves the track and vehicle and computes. res is always initialised:
 * free it with modes_result_free, also after a failure. */
int modes_compute(const modes_opts *o, modes_result *res, diag *d);
void modes_result_free(modes_result *res);
void modes_text(textbuf *tb, const modes_result *res);
void modes_csv(textbuf *tb, const modes_result *res);
void modes_json(textbuf *tb, const modes_result *res);

#endif
