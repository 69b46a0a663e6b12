/* railwave app: the irregularity options of the coupled model, and the
 * core's definition built from them.
 *
 * run, sweep and profile take the same options; each command appends
 * irregularity_option_table() to its own and hands the codes for which
 * irregularity_is_option() holds to irregularity_option(). Values are
 * checked as they are read, in the user's units (mm, degrees, mrad, m);
 * irregularity_build converts them to SI in one place and reads the
 * measured profile. What depends on the vehicle or the track (the flat's
 * wheel, joints for the dips, the profile's range) is checked once those
 * are known, by the irregularity_check_* functions.
 */
#ifndef RAILWAVE_APP_CONFIG_IRREGULARITY_H
#define RAILWAVE_APP_CONFIG_IRREGULARITY_H

#include "cli/diag.h"
#include "cli/options.h"
#include "railwave/railwave.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

/* The codes: a fixed block of their own, above the codes commands number
 * from OPT_COMMAND_FIRST (fewer than 64 each), so any command can take
 * them beside its own. */
enum {
	OPT_IRR_WHEEL_HARMONICS = OPT_COMMAND_FIRST + 64,
	OPT_IRR_WHEEL_FLAT,
	OPT_IRR_RAIL_HARMONIC,
	OPT_IRR_JOINT_DIP,
	OPT_IRR_TRACK_CLASS,
	OPT_IRR_SEED,
	OPT_IRR_PROFILE,
	OPT_IRR_END,
};

/* The options as given, in the user's units; NULL / 0 / false: not given. */
typedef struct irregularity_opts {
	const char *wheel_harmonics; /* the text, for messages */
	int harmonic_count;
	int order[RW_MAX_HARMONICS];
	double amplitude_mm[RW_MAX_HARMONICS];
	double phase_deg[RW_MAX_HARMONICS];
	const char *wheel_flat;
	int flat_wheel; /* 1: the leading wheel */
	double flat_length_mm;
	const char *rail_harmonic;
	double rail_wavelength_m;
	double rail_amplitude_mm;
	const char *joint_dip;
	double joint_dip_mrad;
	int track_class; /* 1..6; 0: none */
	const char *seed_text;
	uint64_t seed;       /* default 1 */
	const char *profile; /* the CSV file's name */
} irregularity_opts;

void irregularity_opts_init(irregularity_opts *o);
/* --wheel-harmonics ... --irregularity, and a zero entry. */
const struct option *irregularity_option_table(void);
static inline bool irregularity_is_option(int code)
{
	return code >= OPT_IRR_WHEEL_HARMONICS && code < OPT_IRR_END;
}
/* Stores one of them (code OPT_IRR_*); returns 0 or EXIT_USAGE with d
 * filled. */
int irregularity_option(irregularity_opts *o, int code, const char *arg, diag *d);
/* The help lines of these options, with their units and the sign
 * convention. */
void irregularity_help(FILE *f);

/* The core's definition and the measured profile it points into. */
typedef struct irregularity_def {
	rw_irregularity_def def;
	double *profile_x; /* m; owned */
	double *profile_z; /* m; owned */
} irregularity_def;

/* Builds out from o: SI units, the profile file read (refused with its
 * line and why). Returns 0, EXIT_USAGE for bad input or EXIT_RUNTIME when
 * memory runs out; out is then empty. Free it with irregularity_def_free. */
int irregularity_build(const irregularity_opts *o, irregularity_def *out, diag *d);
void irregularity_def_free(irregularity_def *def);

/* Refuses a flat on a wheel the vehicle does not have (wheel_count on this
 * rail) or one as long as the wheel's circumference (radius, m). */
int irregularity_check_vehicle(const irregularity_opts *o, int wheel_count, double radius, diag *d);
/* Refuses a joint dip on a track without joints (joint_spacing, m, 0:
 * welded). */
int irregularity_check_joints(const irregularity_opts *o, double joint_spacing, diag *d);
/* Refuses a run whose wheels pass outside the measured profile: from and
 * to (m) are the extremes of track position any wheel reaches. */
int irregularity_check_range(const irregularity_opts *o, const irregularity_def *def, double from,
                             double to, diag *d);

#endif
