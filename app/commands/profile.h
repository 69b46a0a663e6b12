/* railwave profile: the steady-state profile under the vehicle, as steps a
 * caller can take one by one (the program, the Python module): parse the
 * options, compute, then format as CSV or JSON. */
#ifndef RAILWAVE_APP_COMMANDS_PROFILE_H
#define RAILWAVE_APP_COMMANDS_PROFILE_H

#include "cli/diag.h"
#include "cli/options.h"
#include "cli/output.h"
#include "config/scenario.h"
#include "config/scenario_options.h"

#include <stdbool.h>
#include <stdio.h>

typedef struct profile_opts {
	scenario_opts scn; /* all but the variation options: a steady profile needs uniform track */
	scenario_method method;
	bool has_from, has_to, has_step;
	double from, to, step; /* m */
	bool json;
} profile_opts;

/* One row of the CSV, computed before anything is printed. */
typedef struct profile_row {
	double xi;
	rw_quantities q;
} profile_row;

/* Everything the output needs; profile_result_free frees it. */
typedef struct profile_result {
	scenario *scn; /* what was computed (owned) */
	scenario_method method;
	rw_metrics metrics;
	profile_row *rows; /* none with --format json */
	int count;
	double element, dt; /* what FE used */
} profile_result;

/* The columns of a row in user units, in REPORT_PROFILE_HEADER's order. */
#define PROFILE_COLUMNS 6
void profile_row_values(const profile_row *r, double v[PROFILE_COLUMNS]);

/* The options (argv[0] is the subcommand's name); *help set for --help. */
int profile_parse(int argc, char **argv, profile_opts *o, bool *help, diag *d);
void profile_help(FILE *f);
/* Resolves the scenario and solves it. res is always initialised: free it
 * with profile_result_free, also after a failure. */
int profile_compute(const profile_opts *o, profile_result *res, diag *d);
void profile_result_free(profile_result *res);
void profile_csv(textbuf *tb, const profile_result *res);
void profile_json(textbuf *tb, const profile_result *res);

#endif
