/* railwave sweep: metrics over a grid of vehicles x foundations x speeds,
 * as steps a caller can take one by one (the program, the Python module):
 * parse the options, compute on all cores, then the CSV and the plot. */
#ifndef RAILWAVE_APP_COMMANDS_SWEEP_H
#define RAILWAVE_APP_COMMANDS_SWEEP_H

#include "cli/diag.h"
#include "cli/options.h"
#include "cli/output.h"
#include "commands/extremes.h"
#include "config/scenario.h"
#include "config/scenario_options.h"

#include <stdatomic.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>

#define SWEEP_MAX_VEHICLES    32
#define SWEEP_MAX_FOUNDATIONS 64

typedef struct sweep_opts {
	scenario_opts scn; /* of the variations --joints and --random-stiffness only */
	bool has_method, has_distance;
	double distance; /* m, --model vehicle: the run measured after settling */
	scenario_method method;
	const char *vehicles, *seasons, *moduli, *speeds;
	const char *png; /* --png FILE: the plot of max deflection against speed */
	const char *out; /* --out FILE: the CSV to a file (with a journal to resume from) */
	bool resume;     /* --resume: continue the journal of an interrupted --out */
	bool progress;   /* --progress: report on standard error even when not a terminal */
	int threads;     /* --threads N; 0: one per core */
	bool has_realisations;
	long realisations;    /* --realisations N */
	uint64_t master_seed; /* --seed: realisation r's seed comes from it and r */
	const char *stats;    /* --stats FILE: per case mean, std, min, max, design */
	bool has_shard;
	long shard, shards; /* --shard I/N: the units with index = I mod N */
	/* the command line, for the sweep's fingerprint: argv without the
	 * options that only say where the output goes (skip[] indices) */
	int argc;
	char **argv;
	int skip[64];
	int skip_count;
} sweep_opts;

/* One foundation of the grid: a season's default modulus or a custom one. */
typedef struct sweep_foundation {
	char season[16];
	double modulus; /* Pa */
} sweep_foundation;

typedef struct sweep_case {
	int vehicle, foundation, speed;
	long realisation; /* --realisations: which, from 0 */
	uint64_t seed;    /* ... and its seed (sweep_realisation_seed) */
	rw_status status;
	rw_metrics metrics; /* --model vehicle: their extremes over the run */
	run_extremes ext;   /* --model vehicle */
	double x_end;       /* m: where the leading wheel ended (--model vehicle) */
} sweep_case;

/* The grid and its results, shared by the workers; each worker only
 * writes the cases it claimed through `next`. */
typedef struct sweep_grid {
	const scenario *base;
	scenario_method method;
	vehicle_desc vehicles[SWEEP_MAX_VEHICLES];
	rw_vehicle_def vehicle_defs[SWEEP_MAX_VEHICLES]; /* --model vehicle: their masses */
	const rw_vehicle *models[SWEEP_MAX_VEHICLES];    /* ... built from them once */
	rw_vehicle *owned[SWEEP_MAX_VEHICLES];           /* those the grid built (--vehicles) */
	double settle[SWEEP_MAX_VEHICLES];               /* s, their lead-in before a case's run */
	int vehicle_count;
	double distance; /* m, --model vehicle */
	sweep_foundation foundations[SWEEP_MAX_FOUNDATIONS];
	int foundation_count;
	double *speeds; /* m/s */
	int speed_count;
	sweep_case *cases; /* one per unit: case k's realisation r is unit k R + r */
	long case_count;   /* vehicles x foundations x speeds */
	long realisations; /* R: 1 without --realisations */
	bool monte_carlo;  /* --realisations given: the realisation, seed columns */
	uint64_t master_seed;
	/* The units of work: one per case (and realisation); this process
	 * computes those of its shard that are not done yet. row[u] is unit
	 * u's CSV row (no line break) once it is done, from this run or from
	 * the journal of an interrupted one. */
	long unit_count;
	long shard, shards;
	char **row;
	/* row[u] came from the journal (1) or another rank (2): cases[u] holds
	 * no numbers but the row's */
	unsigned char *restored;
	struct journal *journal; /* NULL: none (standard output, a device, a shard's stdout) */
	struct sweep_progress *progress;
	int ranks; /* processes the units are spread over (MPI); 1: this one */
	const struct sweep_parallel *parallel; /* how, when ranks > 1 */
	int threads;                           /* --threads; 0: one per core the process may use */
	double profile_lo, profile_hi;         /* m, a measured profile's extent; equal: none */
	atomic_long next;
} sweep_grid;

/* The solved grid; sweep_result_free frees it. Case k of grid->cases is
 * row k of the CSV. */
typedef struct sweep_result {
	scenario *base;
	sweep_grid *grid;
} sweep_result;

/* The options (argv[0] is the subcommand's name); *help set for --help. */
int sweep_parse(int argc, char **argv, sweep_opts *o, bool *help, diag *d);
void sweep_help(FILE *f);
/* Resolves the scenario, builds the grid and solves every case. res is
 * always initialised: free it with sweep_result_free, also after a
 * failure. */
int sweep_compute(const sweep_opts *o, sweep_result *res, diag *d);
/* sweep_compute in two steps: the scenario and the grid, checked (bad
 * input is told here); then every case solved. */
int sweep_prepare(const sweep_opts *o, sweep_result *res, diag *d);
int sweep_solve(sweep_result *res, diag *d);
void sweep_result_free(sweep_result *res);
/* The CSV of the units of this shard, in order: with shards, after a
 * first line "# railwave sweep shard I/N of FINGERPRINT; units U" that
 * railwave merge checks. */
void sweep_csv(textbuf *tb, const sweep_grid *g);
/* Unit u's row with its line break, from its case's numbers. */
void sweep_csv_row(textbuf *tb, const sweep_grid *g, long u);
/* The steps of the workers, for a runner that spreads the units over
 * processes (commands/sweep_mpi.c): the next unit this process should
 * compute (-1: none left, or stopping), computing it (its status and row
 * set), and recording a finished one (journal, progress; not
 * thread-safe against itself for progress beyond its lock). */
long sweep_claim(sweep_grid *g);
void sweep_compute_unit(sweep_grid *g, long u);
void sweep_record(sweep_grid *g, long u);
/* A thread of the threaded sweep: claims, computes and records until no
 * unit is left. */
void *sweep_worker(void *arg);
/* True once SIGINT, SIGTERM or SIGHUP asked the sweep to stop. */
bool sweep_stopping(void);

typedef struct sweep_parallel sweep_parallel;

/* A runner of the units over processes (MPI), when the program has one:
 * begin (false when not launched as several processes), the units spread
 * over the ranks (rank 0 keeps the grid), end. */
struct sweep_parallel {
	bool (*begin)(int *rank, int *size);
	void (*run)(sweep_grid *g, int rank, int size);
	/* After every rank prepared its sweep (status rc): the job's status,
	 * the same on every rank, and rank 0's own (*root_rc). Rank 0 decides:
	 * its own failure; else a worker's (which says why itself; why names
	 * it); else a rank whose fingerprint is not rank 0's (another sweep). */
	int (*agree)(const char *fingerprint, int rc, int rank, char *why, size_t cap,
	             int *root_rc);
	void (*end)(void);
};
/* commands/sweep_mpi.c, in a program built with -Dmpi=enabled: main hands
 * it to the command (commands/commands.h, command_env). */
extern const sweep_parallel sweep_mpi_runner;

/* --stats from the rows of a Monte Carlo sweep (no line breaks; case k's
 * realisation r is rows[k R + r], realisation and seed after the case's
 * four words, then the m values named by keys): per case the mean, the
 * sample standard deviation, the extremes and mean + 2.5 std of each,
 * written to path whole. */
int sweep_stats_write(const char *path, char *const *rows, long cases, long R,
                      const char *const *keys, int m, diag *d);
/* The seed of realisation r of a Monte Carlo sweep of seed `seed`. */
uint64_t sweep_realisation_seed(uint64_t seed, long r);
/* The sweep's fingerprint: 16 hex digits of a hash of railwave's version
 * and the command line less --out, --shard, --resume, --progress, --png,
 * --stats and --threads (where the output goes and how the work is
 * spread). The words, not what they name: a file edited in between is
 * not seen. */
void sweep_fingerprint(const sweep_opts *o, char out[17]);
/* --png: max deflection against speed (needs the renderer module). */
int sweep_plot(const char *path, const sweep_grid *g, diag *d);

#endif
