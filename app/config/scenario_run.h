/* railwave app: a scenario's solvers, opened with all their checks.
 *
 * The track of a scenario (its definition checked with messages naming the
 * value), the time-domain solver of its model (constant loads or the
 * coupled vehicle) and, for run and render, the whole of opening a
 * time-domain run: scenario_run_open. What the core refuses while a
 * solver is made or steps is said here too, in the user's words and units,
 * with the exit status its kind asks for.
 */
#ifndef RAILWAVE_APP_SCENARIO_RUN_H
#define RAILWAVE_APP_SCENARIO_RUN_H

#include "cli/diag.h"
#include "config/scenario.h"
#include "railwave/railwave.h"

#include <stdbool.h>
#include <stdint.h>

/* The largest time-domain run accepted (run, render): time steps, and time
 * steps x FE nodes, the work of about a minute on one core (some 7e7
 * node-steps a second). */
#define SCENARIO_MAX_STEPS 1e9
#define SCENARIO_MAX_WORK  4e9

/* Builds the core track, reporting a refused definition as bad input. */
int scenario_track_init(const scenario *s, rw_track *track, diag *d);

/* The FE definition of s with the leading wheel at start (m). */
rw_fe_def scenario_fe_def(const scenario *s, double start);

/* What one solver of a scenario runs where a sweep's case differs from the
 * scenario: its own vehicle, speed and random draw. */
typedef struct scenario_case {
	const vehicle_desc *vehicle;  /* constant loads; NULL: the scenario's */
	const rw_vehicle *coupled;    /* the coupled model's, built; NULL: the scenario's */
	double speed;                 /* m/s */
	bool reseed;                  /* the irregularities' random profile drawn from seed */
	uint64_t seed;
} scenario_case;

/* The time-domain solver of s's model with the leading wheel at start (m),
 * in static equilibrium: s's own vehicle and speed, or the case's (c NULL:
 * s's). */
rw_status scenario_fe_create(const scenario *s, const rw_track *track, const scenario_case *c,
                             double start, rw_fe **out);

/* rw_fe_step for any number of steps (it takes an int): in chunks. */
rw_status scenario_fe_step(rw_fe *fe, long n);

/* How long and from where a time-domain run goes, and what its command
 * checks itself. */
typedef struct scenario_span {
	double start;     /* m: the leading wheel at t = 0 */
	bool by_duration; /* --duration; else over a distance */
	double duration;  /* s */
	double distance;  /* m: the leading wheel's travel (not by_duration) */
	double within;    /* s: a time the run must reach (run --snapshot T); < 0: none */
	/* the command's checks, after the scenario's and before the solver is
	 * made (render's output directory); NULL: none */
	int (*check)(const void *ctx, diag *d);
	const void *ctx;
} scenario_span;

/* An open time-domain run. */
typedef struct scenario_run {
	rw_track track;
	rw_beam beam;    /* under the leading wheel at the start: the solver's messages name it */
	rw_fe *fe;       /* the solver, in static equilibrium at t = 0 */
	double duration; /* s */
	char length[96]; /* what set it ("--duration 2 s"), for a refusal of its size */
} scenario_run;

/* Opens a time-domain run of s over span, refusing, each in one line that
 * names its option: a track the core cannot take; a run over a distance
 * at speed 0; a `within` after the end; c = 0 at or above the critical
 * speed where a wheel passes; wheels outside a measured profile; what the
 * command's check refuses; the solver's refusals; more work than
 * SCENARIO_MAX_STEPS and SCENARIO_MAX_WORK. Close it with
 * scenario_run_close, also after a failure. */
int scenario_run_open(const scenario *s, const scenario_span *span, scenario_run *run, diag *d);
void scenario_run_close(scenario_run *run);

/* The message for a core status met while solving s on beam: bad input
 * (exit 2) such as c = 0 at or above the critical speed, or a runtime
 * failure (exit 1) such as a non-finite solution. */
int scenario_solver_error(const scenario *s, const rw_beam *beam, rw_status st, diag *d);

/* The one message for c = 0 at or above the critical speed of beam: what
 * names the option that gave speed (m/s), where adds to it (or ""). */
int scenario_undamped_error(const char *what, double speed, const char *where, const rw_beam *beam,
                            diag *d);

/* RW_ERR_COARSE: names the --element (m) and --dt (s) given (0: automatic)
 * and the limits rw_fe_limits gives for the track def under vehicle at
 * speed (m/s). */
int scenario_coarse_error(const rw_track_def *def, const rw_loads *vehicle, double speed,
                          double element, double dt, diag *d);

/* Refuses (exit 2) a run of duration s on fe beyond SCENARIO_MAX_STEPS and
 * SCENARIO_MAX_WORK; length names the options that set the duration
 * ("--duration 10 s"). */
int scenario_check_work(const scenario *s, const rw_fe *fe, double duration, const char *length,
                        diag *d);

#endif
