/* railwave sweep: a grid of vehicles x foundations x speeds, on all cores
 * (the files of commands/sweep_internal.h): the command itself, its
 * journal, its MPI ranks, the stop signals and what it writes. */
#include "cli/diag.h"
#include "cli/output.h"
#include "cli/render_loader.h"
#include "cli/signals.h"
#include "commands/commands.h"
#include "commands/journal.h"
#include "commands/sweep_internal.h"
#include "monotonic.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Writes the finished sweep to --out or standard output. */
static int sweep_write(const sweep_opts *o, const sweep_grid *g, diag *d)
{
	textbuf tb;
	textbuf_init(&tb);
	if (o->has_shard) {
		char fp[17];
		sweep_fingerprint(o, fp);
		sweep_shard_line(&tb, g, fp);
	}
	sweep_csv(&tb, g);
	int rc = o->out ? output_file(&tb, o->out, "--out", d) : output_stdout(&tb, d);
	textbuf_free(&tb);
	return rc;
}

/* --out FILE names a file that can be replaced (not a device or a pipe):
 * only then is there a journal beside it. */
static bool sweep_out_is_file(const char *path)
{
	struct stat st;
	return stat(path, &st) != 0 ? errno == ENOENT : S_ISREG(st.st_mode);
}

static int sweep_start_journal(const sweep_opts *o, sweep_grid *g, journal *j, bool *created,
                               diag *d)
{
	struct stat st;
	if (o->out && stat(o->out, &st) == 0 && S_ISDIR(st.st_mode))
		return diag_usage(d, "--out '%s': a directory (expected the name of a file)",
		                  o->out);
	if (!o->out || !sweep_out_is_file(o->out)) {
		if (o->resume)
			return diag_usage(d,
			                  "--resume with --out '%s': not a regular file, which has "
			                  "no journal",
			                  o->out);
		return EXIT_OK;
	}
	char fp[17], header[160];
	sweep_fingerprint(o, fp);
	snprintf(header, sizeof header,
	         "# railwave sweep journal of %s; shard %ld/%ld; units %ld\n", fp, g->shard,
	         g->shards, g->unit_count);
	long restored = 0;
	int rc = journal_open(j, o->out, header, o->resume, sweep_restore, g, &restored, d);
	*created = !rc && restored == 0 && !j->existed;
	if (!rc)
		g->journal = j;
	return rc;
}

/* Every rank must run this very sweep (an MPMD launch, or another
 * railwave on some node, would mix sweeps), and none may be left waiting
 * for one that could not start: the ranks agree on the fingerprint and on
 * rc, the status each prepared its sweep with. Returns the job's. */
static int sweep_agree(const sweep_parallel *par, const sweep_opts *o, sweep_result *res, int rc,
                       bool help, int rank, int ranks, bool journal_new, diag *d)
{
	char fp[17] = "help", why[DIAG_CAP] = "";
	if (!rc && !help)
		sweep_fingerprint(o, fp);
	int root_rc = 0;
	int job = par->agree(fp, rc, rank, why, sizeof why, &root_rc);
	/* a worker's own failure, unless rank 0 failed too and says it */
	if (rc && rank > 0 && !root_rc) {
		fprintf(stderr, "railwave: rank %d: %s\n", rank, d->msg);
		fflush(stderr);
	}
	if (job && !rc)
		rc = diag_set(d, job, "%s", why);
	if (res->grid) {
		res->grid->ranks = ranks;
		res->grid->parallel = par;
	}
	if (rc && res->grid && res->grid->journal)
		journal_close(res->grid->journal, journal_new); /* refused: as it was */
	return rc;
}

/* After a stop signal: what was kept, and where. */
static int sweep_interrupted(sweep_grid *g, diag *d)
{
	long kept = 0;
	for (long u = g->shard; u < g->unit_count; u += g->shards)
		kept += g->row[u] != NULL;
	if (!g->journal)
		return diag_fail(d, "interrupted; nothing was written");
	const char *path = g->journal->path;
	int e = journal_close(g->journal, false);
	if (e)
		return diag_fail(d,
		                 "interrupted; the journal '%s' could not be written whole (%s): "
		                 "its whole lines still count for --resume",
		                 path, strerror(e));
	return diag_fail(d,
	                 "interrupted: %ld of %ld units are done and kept in '%s'; the same "
	                 "command with --resume goes on from there",
	                 kept, (g->unit_count - g->shard + g->shards - 1) / g->shards, path);
}

/* The solved grid written: the plot, the statistics, the CSV; the journal
 * kept when the output failed (its units are still good), removed once the
 * output is in place (its errors then no longer matter). */
static int sweep_finish(const sweep_opts *o, sweep_grid *g, int rc, diag *d)
{
	/* the plot from the rows, as printed: an interrupted, resumed or MPI
	 * sweep draws the very numbers an uninterrupted one does */
	for (long u = 0; !rc && o->png && u < g->unit_count; u++)
		if (g->row[u])
			sweep_case_from_row(g, u);
	if (!rc && o->png)
		rc = sweep_plot(o->png, g, d);
	if (!rc && o->stats)
		rc = sweep_stats(g, o->stats, d);
	if (!rc)
		rc = sweep_write(o, g, d);
	if (g->journal)
		(void)journal_close(g->journal, rc == EXIT_OK);
	return rc;
}

/* The units of this process's shard computed on its threads, with the
 * progress and the stop signals; rank 0 of several farms them out. */
static int sweep_compute_all(const sweep_opts *o, sweep_result *res, diag *d)
{
	sweep_grid *g = res->grid;
	sweep_progress prog = {isatty(STDERR_FILENO) != 0, 0,   0,
	                       monotonic_seconds(),        0.0, PTHREAD_MUTEX_INITIALIZER};
	for (long u = g->shard; u < g->unit_count; u += g->shards)
		prog.total += g->row[u] == NULL;
	/* a sweep of a few seconds says nothing, unless asked */
	if (o->progress || (prog.tty && prog.total > 1))
		g->progress = &prog;
	stop_signals saved;
	stop_signals_catch(sweep_on_signal, &saved);
	int rc = sweep_solve(res, d);
	if (g->progress && prog.done > 0)
		sweep_progress_show(&prog, true);
	g->progress = NULL;
	stop_signals_restore(&saved);
	return rc;
}

static int sweep_main(const sweep_parallel *par, int argc, char **argv, int rank, int ranks,
                      diag *d)
{
	sweep_opts o;
	sweep_result res;
	journal j;
	bool help = false;
	memset(&res, 0, sizeof res);
	/* bad input first, then a missing renderer, then the grid runs */
	int rc = sweep_parse(argc, argv, &o, &help, d);
	if (!rc && help && rank == 0)
		sweep_help(stdout);
	else if (!rc && !help)
		rc = sweep_prepare(&o, &res, d);
	/* rank 0's own checks come before the ranks agree, so that a refusal
	 * here (a journal to resume, no renderer) leaves no worker waiting */
	bool journal_new = false;
	if (!rc && !help && rank == 0 && o.png && !render_loader_open("--png", d))
		rc = EXIT_RUNTIME;
	if (!rc && !help && rank == 0)
		rc = sweep_start_journal(&o, res.grid, &j, &journal_new, d);
	if (ranks > 1)
		rc = sweep_agree(par, &o, &res, rc, help, rank, ranks, journal_new, d);
	if (rc || help || rank > 0) {
		/* a worker computes the units rank 0 hands out, and says nothing:
		 * rank 0 speaks for the job */
		if (!rc && !help)
			par->run(res.grid, rank, ranks);
		sweep_result_free(&res);
		if (rank > 0)
			d->msg[0] = '\0';
		return rc;
	}
	rc = sweep_compute_all(&o, &res, d);
	rc = sweep_stopping() ? sweep_interrupted(res.grid, d) : sweep_finish(&o, res.grid, rc, d);
	sweep_result_free(&res);
	return rc;
}

/* Under MPI (a program built with -Dmpi=enabled, launched by mpirun) every
 * rank runs the same sweep: rank 0 hands out the units and writes, the
 * others compute (commands/sweep_mpi.c). The whole command, its parse
 * too, runs between the runner's begin and end. */
static int sweep_command_run(const command_env *env, int argc, char **argv, diag *d)
{
	const sweep_parallel *par = env->parallel;
	int rank = 0, ranks = 1;
	if (!par || !par->begin(&rank, &ranks))
		return sweep_main(NULL, argc, argv, 0, 1, d);
	int rc = sweep_main(par, argc, argv, rank, ranks, d);
	/* rank 0 speaks before any rank leaves: mpirun ends the job as soon as
	 * one exits with a failure, which would cut rank 0's line off */
	if (rank == 0) {
		diag_print(d, stderr);
		fflush(stderr);
		d->msg[0] = d->note[0] = '\0';
	}
	par->end();
	return rc;
}

const command_steps sweep_command = {.run = sweep_command_run};
