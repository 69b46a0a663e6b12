/* railwave sweep over MPI ranks (built with -Dmpi=enabled).
 *
 * `mpirun -n P railwave sweep ...`: every rank parses and prepares the
 * same sweep; they agree that it is the same one (its fingerprint) and
 * that every rank could start, or all stop with rank 0's word. Then rank 0
 * is a work queue: a thread of its own computes units like any worker,
 * while its main thread hands the next unit to whichever rank asks (units
 * take very different times across speeds and vehicles), takes back each
 * finished unit's row and keeps them in the journal and the grid. The
 * output is rank 0's, in the serial order, so it is the bytes of the
 * threaded sweep. A rank that dies takes the job with it (mpirun ends the
 * others); nothing waits on it.
 */
#include "cli/diag.h"
#include "commands/sweep.h"
#include "railwave/alloc.h"

#include <mpi.h>

#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

enum { TAG_RESULT = 1, TAG_WORK = 2, TAG_AGREE = 3 };

/* A worker's message: the unit it finished (-1: none yet), its status,
 * where its leading wheel ended, and its row. */
typedef struct result_head {
	int64_t unit;
	int32_t status;
	int32_t len;
	double x_end;
} result_head;

#define RESULT_CAP 16384 /* bytes: the head and a row of at most 64 numbers */

static bool mpi_begin(int *rank, int *size)
{
	/* only under a launcher: a plain `railwave sweep` must not pay for MPI */
	if (!getenv("OMPI_COMM_WORLD_SIZE") && !getenv("PMI_SIZE") && !getenv("PMIX_RANK"))
		return false;
	int provided;
	MPI_Init_thread(NULL, NULL, MPI_THREAD_FUNNELED, &provided);
	MPI_Comm_rank(MPI_COMM_WORLD, rank);
	MPI_Comm_size(MPI_COMM_WORLD, size);
	return true;
}

static void mpi_end(void)
{
	/* every rank is past what it had to say (see sweep_command_run) before any
	 * leaves: mpirun ends the job at the first that exits with a failure */
	MPI_Barrier(MPI_COMM_WORLD);
	MPI_Finalize();
}

typedef struct agreement {
	int32_t rc;
	char fingerprint[20];
} agreement;

static int mpi_agree(const char *fingerprint, int rc, int rank, char *why, size_t cap, int *root_rc)
{
	int size;
	MPI_Comm_size(MPI_COMM_WORLD, &size);
	agreement mine = {rc, ""};
	snprintf(mine.fingerprint, sizeof mine.fingerprint, "%s", fingerprint);
	agreement *all = rank == 0 ? rw_alloc_zero((size_t)size, sizeof *all) : NULL;
	MPI_Gather(&mine, (int)sizeof mine, MPI_BYTE, all, (int)sizeof mine, MPI_BYTE, 0,
	           MPI_COMM_WORLD);
	int job = EXIT_OK;
	if (rank == 0) {
		job = rc;
		for (int r = 1; all && !job && r < size; r++)
			if (all[r].rc) {
				job = all[r].rc;
				snprintf(why, cap,
				         "rank %d of %d could not start its sweep (its message is "
				         "above); nothing was computed",
				         r, size);
			}
		for (int r = 1; all && !job && r < size; r++)
			if (strcmp(all[r].fingerprint, mine.fingerprint) != 0) {
				job = EXIT_USAGE;
				snprintf(
				    why, cap,
				    "rank %d of %d runs another sweep (fingerprint %s, rank 0's "
				    "%s): give every rank the same command",
				    r, size, all[r].fingerprint, mine.fingerprint);
			}
		if (!all && !job) {
			job = EXIT_RUNTIME;
			snprintf(why, cap, "out of memory for %d ranks", size);
		}
	}
	rw_free(all);
	int both[2] = {job, rc};
	MPI_Bcast(both, 2, MPI_INT, 0, MPI_COMM_WORLD);
	*root_rc = both[1];
	return both[0];
}

/* Rank 0's own share: a worker thread beside the queue. */
static void *local_worker(void *arg) { return sweep_worker(arg); }

static void nap(void)
{
	/* a blocking MPI receive may spin: a millisecond's sleep keeps the
	 * queue off the core its own worker computes on */
	struct timespec t = {0, 1000000};
	nanosleep(&t, NULL);
}

static void serve(sweep_grid *g, int size)
{
	static char buf[RESULT_CAP]; /* no allocation that could fail with ranks waiting */
	pthread_t local;
	bool threaded = pthread_create(&local, NULL, local_worker, g) == 0;
	int active = size - 1;
	while (active > 0) {
		MPI_Request req;
		MPI_Status st;
		int done = 0;
		MPI_Irecv(buf, RESULT_CAP, MPI_BYTE, MPI_ANY_SOURCE, TAG_RESULT, MPI_COMM_WORLD,
		          &req);
		while (MPI_Test(&req, &done, &st), !done)
			nap();
		result_head h;
		memcpy(&h, buf, sizeof h);
		if (h.unit >= 0 && h.unit < g->unit_count) {
			long u = (long)h.unit;
			g->cases[u].status = (rw_status)h.status;
			g->cases[u].x_end = h.x_end;
			if (h.status == RW_OK && h.len > 0 &&
			    (size_t)h.len <= RESULT_CAP - sizeof h) {
				g->row[u] = text_dup(buf + sizeof h, (size_t)h.len);
				g->restored[u] = 2; /* the numbers are the row's */
				if (g->row[u])
					sweep_record(g, u);
				else
					g->cases[u].status = RW_ERR_NOMEM;
			}
		}
		int64_t next = sweep_claim(g);
		MPI_Send(&next, 1, MPI_INT64_T, st.MPI_SOURCE, TAG_WORK, MPI_COMM_WORLD);
		if (next < 0)
			active--;
	}
	if (!threaded)
		sweep_worker(g); /* no thread: rank 0 computes what is left itself */
	else
		pthread_join(local, NULL);
}

static void work(sweep_grid *g)
{
	static char buf[RESULT_CAP];
	result_head h = {-1, RW_OK, 0, 0.0};
	for (;;) {
		memcpy(buf, &h, sizeof h);
		if (h.len > 0)
			memcpy(buf + sizeof h, g->row[h.unit], (size_t)h.len);
		MPI_Send(buf, (int)(sizeof h + (size_t)h.len), MPI_BYTE, 0, TAG_RESULT,
		         MPI_COMM_WORLD);
		int64_t next;
		MPI_Recv(&next, 1, MPI_INT64_T, 0, TAG_WORK, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
		if (next < 0 || next >= g->unit_count)
			break;
		long u = (long)next;
		sweep_compute_unit(g, u);
		size_t len = g->row[u] ? strlen(g->row[u]) : 0;
		h = (result_head){next, (int32_t)g->cases[u].status,
		                  len <= RESULT_CAP - sizeof h ? (int32_t)len : 0,
		                  g->cases[u].x_end};
		if (g->cases[u].status == RW_OK && h.len == 0)
			h.status = RW_ERR_NOMEM;
	}
}

static void mpi_run(sweep_grid *g, int rank, int size)
{
	atomic_store(&g->next, 0);
	if (rank == 0)
		serve(g, size);
	else
		work(g);
}

const sweep_parallel sweep_mpi_runner = {
    .begin = mpi_begin,
    .run = mpi_run,
    .agree = mpi_agree,
    .end = mpi_end,
};
