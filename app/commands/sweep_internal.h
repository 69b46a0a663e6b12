/* railwave sweep: what its files share with each other. The Python
 * module and the MPI runner see commands/sweep.h.
 *
 *   sweep.c          the command: the journal, the ranks, the signals, the writing
 *   sweep_options.c  its options, help and the refusals of their combinations
 *   sweep_grid.c     the grid of the options, checked before any case runs
 *   sweep_units.c    the units of work: a case's solver, the workers, the progress
 *   sweep_csv.c      the rows, the fingerprint, the journal's lines, --stats
 *   sweep_plot.c     --png
 */
#ifndef RAILWAVE_APP_SWEEP_INTERNAL_H
#define RAILWAVE_APP_SWEEP_INTERNAL_H

#include "commands/sweep.h"

#include <pthread.h>
#include <stdbool.h>
#include <stdint.h>

#define SWEEP_MAX_SPEEDS       10001
#define SWEEP_MAX_CASES        200000L
#define SWEEP_DEFAULT_VEHICLES "A,C,D"
#define SWEEP_DEFAULT_SEASONS  "summer,winter"
#define SWEEP_DEFAULT_SPEEDS   "60:120:10"
#define SWEEP_DEFAULT_DISTANCE 200.0 /* m, --model vehicle */
/* --model vehicle: the field's metrics every this many metres of travel */
#define SWEEP_SAMPLE_M 0.5
/* --model vehicle: how long the vehicle runs before the measurement, at
 * most: four e-foldings of its least damped mode (its start's transient
 * down to 2 %), within these bounds, s */
#define SWEEP_SETTLE_MIN_S   1.0
#define SWEEP_SETTLE_MAX_S   20.0
#define SWEEP_SETTLE_LOADS_S 0.1 /* constant loads: at least, s */

/* sweep_grid.c */
/* The track of one foundation of the grid; a random field drawn from the
 * seed (a realisation's; the first one's for the checks before the run). */
rw_status sweep_track(const sweep_grid *g, int foundation, uint64_t seed, rw_track_def *def,
                      rw_track *track);
/* c = 0 at or above the critical speed, refused before any case runs. */
int sweep_check_undamped(const sweep_grid *g, diag *d);
/* How long a case runs before it is measured (a time-domain case). */
double sweep_settle_time(const sweep_grid *g, const rw_fe *fe, int vehicle);

/* sweep_units.c */
/* The stop signals' handler (cli/signals.h): the workers stop within a
 * step, the unit in progress abandoned. */
void sweep_on_signal(int sig);
/* Progress on standard error: units done of this run's, their rate and
 * the time left, redrawn in place on a terminal at most 4 times a second,
 * a line every 10 s otherwise (--progress). */
typedef struct sweep_progress {
	bool tty;
	long total, done;
	double t0, shown;
	pthread_mutex_t lock;
} sweep_progress;
void sweep_progress_show(sweep_progress *p, bool last);

/* sweep_csv.c */
/* The first line of a shard's CSV. */
void sweep_shard_line(textbuf *tb, const sweep_grid *g, const char *fingerprint);
/* A journal line of an interrupted run: a unit of this shard not seen
 * yet, with a row of this sweep's shape (journal.h's restore). */
bool sweep_restore(void *ctx, long u, const char *row, size_t len);
/* The numbers the plot draws of a unit restored from the journal, read
 * back from its row. */
void sweep_case_from_row(const sweep_grid *g, long u);
/* --stats of a whole sweep. */
int sweep_stats(const sweep_grid *g, const char *path, diag *d);

#endif
