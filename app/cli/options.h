/* railwave app: the shared command-line options and the one option loop.
 *
 * The physical options (track, rail, foundation, vehicle, speed and FE
 * discretisation) are the same for profile, run and sweep, and will be for
 * the terminal explorer and the renderer: they are declared once here, in
 * one table with one handler, and each subcommand appends its own options.
 * Values are validated the moment they are read, so a bad number is
 * reported with the option that carried it.
 */
#ifndef RAILWAVE_APP_OPTIONS_H
#define RAILWAVE_APP_OPTIONS_H

#include "cli/diag.h"
#include "cli/numbers.h"

#include <getopt.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

/* Codes of the shared options (long only). Subcommands number theirs from
 * OPT_COMMAND_FIRST on. */
enum {
	OPT_RAIL = 256,
	OPT_EI,
	OPT_RAIL_MASS,
	OPT_W_FOOT,
	OPT_W_HEAD,
	OPT_ADDED_MASS,
	OPT_MODULUS,
	OPT_SEASON,
	OPT_DAMPING,
	OPT_SLEEPER,
	OPT_TRACK,
	OPT_VEHICLE,
	OPT_AXLE_LOAD,
	OPT_LOADS,
	OPT_SPEED,
	OPT_ELEMENT,
	OPT_DT,
	OPT_PHYS_END,
	OPT_COMMAND_FIRST = 320,
};

/* The physical options as the user gave them, in user units; resolved into
 * a scenario by scenario_resolve. NULL / false: not given. */
typedef struct phys_opts {
	const char *track;   /* preset name or file */
	const char *rail;    /* R65 | UIC60 */
	const char *season;  /* summer | winter */
	const char *vehicle; /* A | C | D | single | file */
	const char *loads;   /* "OFFSET:KN,..." */
	bool has_ei, has_rail_mass, has_w_foot, has_w_head, has_added_mass, has_modulus,
	    has_damping;
	bool has_sleeper, has_axle_load, has_speed, has_element, has_dt;
	double ei;         /* MN m^2 */
	double rail_mass;  /* kg/m */
	double w_foot;     /* cm^3 */
	double w_head;     /* cm^3 */
	double added_mass; /* kg/m */
	double modulus;    /* MPa */
	double damping;    /* kN s/m^2 */
	double sleeper;    /* m */
	double axle_load;  /* kN */
	double speed;      /* km/h */
	double element;    /* m */
	double dt;         /* s */
} phys_opts;

void phys_opts_init(phys_opts *o);
/* The shared options' getopt table (ending in a zero entry), for readers
 * that check a name against it (the scenario file). */
const struct option *phys_option_table(void);
/* True when code is one of the shared option codes. */
bool phys_is_option(int code);
/* Stores one shared option; returns 0 or EXIT_USAGE with d filled. */
int phys_handle(phys_opts *o, int code, const char *arg, diag *d);
/* The help lines of the shared options. */
void phys_help(FILE *f);

/* Parses an option's number; on failure records
 * "--what 'text': REASON" and returns EXIT_USAGE. */
int opt_number(const char *what, const char *text, const num_spec *spec, double *out, diag *d);
/* A file name option's value: stored in *out; an empty one refused (exit
 * 2, "WHAT '': empty file name"). */
int opt_file(const char *what, const char *arg, const char **out, diag *d);
/* The same for a file the command will write: also refused, before any
 * work, a directory and a name whose directory does not exist, which
 * would fail only once everything is computed. Whether the file can be
 * written is known only when it is (afile.h). */
int opt_out_file(const char *what, const char *arg, const char **out, diag *d);
/* The same for a value inside a list option, the text before the value
 * formatted from fmt: "railwave: --speeds '60:x:10': TO 'x': REASON". */
int opt_item_number(diag *d, const char *text, const num_spec *spec, double *out, const char *fmt,
                    ...) __attribute__((format(printf, 5, 6)));

/* A subcommand's own options: code is the option's val, arg its value
 * (optarg). argc/argv let an option take a second word (--snapshot T FILE)
 * by advancing optind. Returns 0 or an exit status with d filled. */
typedef int (*option_fn)(void *ctx, int code, const char *arg, int argc, char **argv, diag *d);

/* Copies table a then table b (each ending in a zero entry) into out, with
 * a zero entry at the end; at most cap entries in all. */
void options_join(struct option *out, size_t cap, const struct option *a, const struct option *b);

/* The one option loop of every subcommand: getopt_long over the shared
 * physical options (when phys is not NULL) followed by extra (terminated by
 * a zero entry; -h/--help is always there), unknown options and stray
 * operands reported in d as one line. Sets *help and stops at -h. Returns 0 or
 * EXIT_USAGE. */
int options_parse(const char *command, int argc, char **argv, phys_opts *phys,
                  const struct option *extra, option_fn fn, void *ctx, bool *help, diag *d);

#endif
