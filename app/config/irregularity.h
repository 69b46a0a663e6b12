/* railwave app: the irregularity options of the coupled model, and the
 * core's definition built from them.
 *
 * The rows of IRREGULARITY_OPTIONS store into an irregularity_opts, in the
 * user's units (mm, degrees, mrad, m), each value checked as it is read;
 * irregularity_build converts them to SI in one place and reads the
 * measured profile (config/rail_profile.h) for the scenario that owns it.
 * What depends on the vehicle or the track (the flat's wheel, joints for
 * the dips, the profile's range) is checked once those are known, by the
 * irregularity_check_* functions.
 */
#ifndef RAILWAVE_APP_CONFIG_IRREGULARITY_H
#define RAILWAVE_APP_CONFIG_IRREGULARITY_H

#include "cli/diag.h"
#include "cli/options.h"
#include "config/rail_profile.h"
#include "railwave/railwave.h"

#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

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
/* --wheel-harmonics, --wheel-flat, --rail-harmonic, --joint-dip,
 * --track-class, --seed, --irregularity. */
extern const opt_spec IRREGULARITY_OPTIONS[];
/* The help lines of these options, with their units and the sign
 * convention. */
void irregularity_help(FILE *f);

/* The core's definition of o, in SI: the one conversion of the
 * irregularities' units (the explorer's keys go through it too); no file
 * is read and nothing is checked. */
void irregularity_to_def(const irregularity_opts *o, rw_irregularity_def *def);
/* The core's definition of o into def, in SI, and the measured profile
 * read into profile, which def points into (its owner frees it with
 * rail_profile_free). Returns 0, EXIT_USAGE for bad input or EXIT_RUNTIME
 * when memory runs out; def is then the core's default and profile
 * empty. */
int irregularity_build(const irregularity_opts *o, rw_irregularity_def *def, rail_profile *profile,
                       diag *d);

/* Refuses a flat on a wheel the vehicle does not have (wheel_count on this
 * rail) or one as long as the wheel's circumference (radius, m). */
int irregularity_check_vehicle(const irregularity_opts *o, int wheel_count, double radius, diag *d);
/* Refuses a joint dip on a track without joints (joint_spacing, m, 0:
 * welded). */
int irregularity_check_joints(const irregularity_opts *o, double joint_spacing, diag *d);
/* Refuses a run whose wheels pass outside the measured profile read from
 * file (NULL: none): from and to (m) are the extremes of track position
 * any wheel reaches. */
int irregularity_check_range(const char *file, const rail_profile *profile, double from, double to,
                             diag *d);

#endif
