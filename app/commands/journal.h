/* railwave commands: the durable record of a sweep's finished units.
 *
 * sweep --out FILE keeps FILE.journal while it runs: a first line that
 * identifies the sweep, then a line "UNIT,ROW" for each finished unit, in
 * the order they finish. A line counts once it is whole (ends in a line
 * break and its unit is one the sweep has); the journal is synced at most
 * a second after a line is added and when the sweep stops, so a sweep
 * killed at any point (a signal, SIGKILL, a power loss) loses at most the
 * last second of its units, and `--resume` recomputes exactly those. The
 * finished FILE is written whole (output.h) and then the journal removed.
 */
#ifndef RAILWAVE_APP_COMMANDS_JOURNAL_H
#define RAILWAVE_APP_COMMANDS_JOURNAL_H

#include "cli/diag.h"

#include <pthread.h>
#include <stdbool.h>
#include <stddef.h>

#define JOURNAL_SYNC_S 1.0 /* a finished unit is on disk within this long */

typedef struct journal {
	int fd;
	char path[4200];
	bool existed; /* it was there before (and resumed) */
	bool dirty;   /* lines written since the last sync */
	bool closing;
	int error; /* the first errno of a write or sync; 0: none */
	pthread_mutex_t lock;
	pthread_cond_t wake;
	pthread_t syncer; /* syncs a dirty journal within JOURNAL_SYNC_S */
	bool has_syncer;
} journal;

/* A restored line: unit u's row (len bytes, no line break, not
 * terminated). Returns false when the line is not one of this sweep's
 * (a unit out of range, another shard's, a row of the wrong shape): the
 * journal is then read no further, as after a torn last line. */
typedef bool (*journal_fn)(void *ctx, long unit, const char *row, size_t len);

/* The journal of `out` (out + ".journal"), locked against a second sweep
 * writing it (exit 2 while another holds it). Without resume an existing
 * one is refused (exit 2: an interrupted sweep's, to continue with
 * --resume or remove); with resume an existing one must start with
 * `header` (exit 2 naming both when it is another sweep's; one cut short
 * in its header, by a crash as it was made, counts as empty) and its whole
 * lines are handed to fn, the rest cut off; a missing one is started
 * afresh. 0, EXIT_USAGE or EXIT_RUNTIME with d filled. */
int journal_open(journal *j, const char *out, const char *header, bool resume, journal_fn fn,
                 void *ctx, long *restored, diag *d);
/* Appends "UNIT,ROW\n" (thread-safe); a thread of the journal's syncs it
 * within JOURNAL_SYNC_S. A failure is kept for journal_close. */
void journal_add(journal *j, long unit, const char *row);
/* Syncs and closes; with remove (the output is in place) deletes it.
 * Returns the first errno met (0: none). */
int journal_close(journal *j, bool remove);

#endif
