/* railwave merge: the shard files read and put together, without the
 * command line (merge_command) or the writing, for the fuzz target too. */
#ifndef RAILWAVE_APP_MERGE_H
#define RAILWAVE_APP_MERGE_H

#include "cli/diag.h"
#include "cli/output.h"

/* Reads the n shard files at paths, checks they are the whole of one sweep
 * and appends the merged CSV to tb; with stats (a file name, or NULL) writes
 * the Monte Carlo statistics there too. Returns 0, or EXIT_USAGE naming the
 * file and what is wrong, or EXIT_RUNTIME. */
int merge_shards(int n, const char *const *paths, const char *stats, textbuf *tb, diag *d);

#endif
