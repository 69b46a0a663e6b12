/* railwave run: a time-domain run along a track whose support varies, as
 * steps a caller can take one by one (the program, the Python module):
 * parse the options, compute, then write the CSV and the snapshot. */
#ifndef RAILWAVE_APP_COMMANDS_RUN_H
#define RAILWAVE_APP_COMMANDS_RUN_H

#include "cli/diag.h"
#include "cli/options.h"
#include "cli/output.h"
#include "commands/extremes.h"
#include "config/scenario.h"
#include "config/scenario_options.h"

#include <stdbool.h>
#include <stdio.h>

typedef struct run_opts {
	scenario_opts scn;
	const char *summary; /* --summary FILE: the run's extremes as JSON */
	const char *png;     /* --png FILE: forces and w against time, drawn */
	double start;        /* m */
	bool has_distance, has_duration;
	double distance, duration; /* m, s */
	double interval;           /* s */
	const char *out;
	bool has_snapshot;
	double snapshot_t;         /* s */
	const char *snapshot_file; /* NULL: kept in memory only */
} run_opts;

/* The most columns a row has: t, x, w, then for the coupled vehicle per
 * wheel its force and bounce, per bogie its bounce and pitch, per section
 * its body's bounce and pitch. */
#define RUN_MAX_COLUMNS (3 + 2 * RW_MAX_WHEELS + 2 * RW_MAX_WHEELS + 2 * 8)

/* What a column holds. */
typedef enum run_column_kind {
	RUN_COL_TIME,
	RUN_COL_X,
	RUN_COL_W,
	RUN_COL_FORCE,   /* wheel `index` */
	RUN_COL_WHEEL_Z, /* vehicle degree of freedom `dof` */
	RUN_COL_BOGIE_Z,
	RUN_COL_BOGIE_PITCH,
	RUN_COL_BODY_Z,
	RUN_COL_BODY_PITCH,
} run_column_kind;

typedef struct run_column {
	run_column_kind kind;
	int index; /* wheel, bogie or section, from 0 */
	int dof;   /* the vehicle's degree of freedom, for the motions */
} run_column;

/* The recorded time series and snapshot, written after the run;
 * run_result_free frees it. */
typedef struct run_result {
	scenario *scn; /* what was run (owned) */
	int cols;
	run_column col[RUN_MAX_COLUMNS];
	double *rows; /* cols values per row (SI) */
	long count;
	long cap;
	double *snap; /* x, w per node */
	int snap_count;
	run_extremes ext;
	double element, dt; /* what the solver used */
	rw_fe_stats stats;  /* how hard it worked: the steps and iterations */
	double duration;    /* s */
} run_result;

/* The options (argv[0] is the subcommand's name); *help set for --help. */
int run_parse(int argc, char **argv, run_opts *o, bool *help, diag *d);
void run_help(FILE *f);
/* --snapshot T FILE given apart from argv (file NULL: in memory only). */
int run_set_snapshot(run_opts *o, const char *time, const char *file, diag *d);
/* Resolves the scenario and runs it. res is always initialised: free it
 * with run_result_free, also after a failure. */
int run_compute(const run_opts *o, run_result *res, diag *d);
void run_result_free(run_result *res);
/* Column k's CSV header ("t_s", "force_kN_2", ...) into buf. */
void run_column_name(const run_result *res, int k, char *buf, size_t cap);
/* Row i in the CSV's units (res->cols values: t s, x m, w mm, forces kN,
 * motions mm and mrad); a snapshot row: x m, w mm. */
void run_row_values(const run_result *res, long i, double *v);
void run_snapshot_values(const run_result *res, int i, double v[2]);
void run_csv(textbuf *tb, const run_result *res);
void run_snapshot_csv(textbuf *tb, const run_result *res);
/* Column k of the rows as (t, value) pairs in the CSV's units, thinned to
 * the first, smallest, largest and last value of each of `buckets` equal
 * spans of the rows, in time order, so an impact's peak survives however
 * long the run; returns the points written (at most 4 buckets). */
int run_plot_thin(const run_result *res, int k, int buckets, double *t, double *y);
/* --png: the run against time (each wheel's contact force above w under
 * the leading wheel), drawn by the renderer module. */
int run_plot(const char *path, const run_result *res, diag *d);
/* The run's extremes and inputs as JSON (--summary). */
void run_summary_json(textbuf *tb, const run_result *res);
/* The plot, the snapshot file and the summary (each when asked for), then
 * the CSV to --out, or without --out to standard output when to_stdout. */
int run_write(const run_opts *o, const run_result *res, bool to_stdout, diag *d);

#endif
