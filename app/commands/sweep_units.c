/* railwave sweep: the units of work, a case's solver each, computed by
 * the workers of this process. */
#define _GNU_SOURCE /* sched_getaffinity, CPU_COUNT */
#include "cli/diag.h"
#include "commands/journal.h"
#include "commands/report.h"
#include "commands/sweep_internal.h"
#include "config/scenario_run.h"
#include "monotonic.h"
#include "railwave/units.h"

#include <math.h>
#include <pthread.h>
#include <sched.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* Set by a stop signal (cli/signals.h, sweep_main): the workers stop within a
 * step, the unit in progress abandoned. */
static atomic_int sweep_stop; /* lock-free: safe in the handler and across threads */

void sweep_on_signal(int sig)
{
	(void)sig;
	sweep_stop = 1;
}

/* A time-domain case (--model vehicle, or constant loads over a random
 * track with --realisations): its own lead-in, then measured over the
 * distance, the field's metrics every SWEEP_SAMPLE_M. */
static rw_status sweep_run_measured(const sweep_grid *g, rw_fe *fe, sweep_case *c)
{
	const double dt = rw_fe_dt(fe), speed = g->speeds[c->speed];
	rw_status st = RW_OK;
	/* the lead-in in pieces of about 0.1 s, so a signal is heard */
	const double settle = sweep_settle_time(g, fe, c->vehicle);
	for (long left = lround(settle / dt); st == RW_OK && left > 0 && !sweep_stop;) {
		long n = lround(0.1 / dt) > 0 ? lround(0.1 / dt) : 1;
		n = n < left ? n : left;
		st = scenario_fe_step(fe, n);
		left -= n;
	}
	long steps = lround(g->distance / (speed * dt));
	long every = lround(SWEEP_SAMPLE_M / (speed * dt));
	if (every < 1)
		every = 1;
	extremes_init(&c->ext);
	extremes_step(&c->ext, fe);
	if (st == RW_OK)
		st = extremes_sample(&c->ext, fe, true);
	for (long i = 1; st == RW_OK && i <= steps && !sweep_stop; i++) {
		st = rw_fe_step(fe, 1);
		extremes_step(&c->ext, fe);
		if (st == RW_OK && (i % every == 0 || i == steps))
			st = extremes_sample(&c->ext, fe, true);
	}
	c->metrics = c->ext.metrics;
	c->x_end = rw_fe_position(fe);
	return st;
}

/* One case. A fresh solver per case, owned by the worker that runs it:
 * reusing one across cases would make a case's result depend on which
 * case its worker ran before, and the output on the scheduling. */
static rw_status sweep_solve_case(const sweep_grid *g, sweep_case *c)
{
	rw_track_def def;
	rw_track track;
	rw_status st = sweep_track(g, c->foundation, c->seed, &def, &track);
	if (st != RW_OK)
		return st;
	const rw_loads *vehicle = &g->vehicles[c->vehicle].loads;
	double speed = g->speeds[c->speed];
	if (g->method == METHOD_EXACT) {
		rw_beam beam = rw_track_beam_at(&track, 0.0);
		rw_steady steady;
		st = rw_steady_init(&steady, &beam, speed);
		return st == RW_OK ? rw_steady_metrics(&steady, &def, vehicle, &c->metrics) : st;
	}
	const scenario_case one = {&g->vehicles[c->vehicle], g->models[c->vehicle], speed,
	                           g->monte_carlo, c->seed};
	rw_fe *fe = NULL;
	st = scenario_fe_create(g->base, &track, &one, 0.0, &fe);
	if (st != RW_OK)
		return st;
	if (g->base->model == MODEL_VEHICLE || g->monte_carlo) {
		/* its own settling: irregularities never settle */
		st = sweep_run_measured(g, fe, c);
	} else {
		st = rw_fe_settle(fe);
		if (st == RW_OK)
			st = rw_fe_metrics(fe, &c->metrics);
	}
	rw_fe_destroy(fe);
	return st;
}

void sweep_progress_show(sweep_progress *p, bool last)
{
	double now = monotonic_seconds();
	if (!last && now - p->shown < (p->tty ? 0.25 : 10.0))
		return;
	p->shown = now;
	double rate = (double)p->done / fmax(now - p->t0, 1e-9);
	char left[48] = "";
	if (!last && p->done > 0)
		snprintf(left, sizeof left, ", about %.0f s left",
		         (double)(p->total - p->done) / rate);
	fprintf(stderr, "%ssweep: %ld/%ld units, %.3g units/s%s%s", p->tty ? "\r\033[K" : "",
	        p->done, p->total, rate, left, p->tty && !last ? "" : "\n");
	fflush(stderr);
}

/* Unit u's row, formatted once it is computed; NULL when out of memory
 * (the sweep then fails). */
static char *sweep_format_row(const sweep_grid *g, long u)
{
	textbuf tb;
	textbuf_init(&tb);
	sweep_csv_row(&tb, g, u);
	if (tb.failed || !tb.data) {
		textbuf_free(&tb);
		return NULL;
	}
	tb.data[tb.len - 1] = '\0'; /* the line break */
	return tb.data;
}

bool sweep_stopping(void) { return sweep_stop != 0; }

long sweep_claim(sweep_grid *g)
{
	for (;;) {
		long u = atomic_fetch_add(&g->next, 1);
		if (u >= g->unit_count || sweep_stop)
			return -1;
		if (u % g->shards == g->shard && !g->row[u])
			return u; /* this shard's, and not done before an interruption */
	}
}

void sweep_compute_unit(sweep_grid *g, long u)
{
	sweep_case *c = &g->cases[u];
	c->status = sweep_solve_case(g, c);
	if (sweep_stop)
		return; /* abandoned part-way */
	if (c->status == RW_OK && !report_metrics_finite(&c->metrics))
		c->status = RW_ERR_NONFINITE;
	/* a run beyond its measured profile is refused (sweep_check says so)
	 * and so never journalled as done */
	if (c->status == RW_OK && g->profile_hi > g->profile_lo &&
	    (-rw_loads_length(&g->vehicles[c->vehicle].loads) < g->profile_lo ||
	     c->x_end > g->profile_hi))
		c->status = RW_ERR_RANGE;
	if (c->status == RW_OK) /* a failure is reported in row order once all have run */
		c->status = (g->row[u] = sweep_format_row(g, u)) ? RW_OK : RW_ERR_NOMEM;
}

void sweep_record(sweep_grid *g, long u)
{
	if (g->journal)
		journal_add(g->journal, u, g->row[u]);
	if (g->progress) {
		pthread_mutex_lock(&g->progress->lock);
		g->progress->done++;
		sweep_progress_show(g->progress, false);
		pthread_mutex_unlock(&g->progress->lock);
	}
}

void *sweep_worker(void *arg)
{
	sweep_grid *g = arg;
	long u;
	while ((u = sweep_claim(g)) >= 0) {
		sweep_compute_unit(g, u);
		if (g->row[u])
			sweep_record(g, u); /* finished, even as a signal comes: kept */
		if (sweep_stop)
			return NULL;
	}
	return NULL;
}

/* The cores this process may run on: its affinity (taskset, a batch
 * system's cpuset), not the machine's count. */
static long sweep_cores(void)
{
	cpu_set_t set;
	if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0)
		return CPU_COUNT(&set);
	long cpus = sysconf(_SC_NPROCESSORS_ONLN);
	return cpus < 1 ? 1 : cpus;
}

static void sweep_run(sweep_grid *g)
{
	long n = g->threads > 0 ? g->threads : sweep_cores();
	if (n > g->unit_count)
		n = g->unit_count;
	if (n > 256)
		n = 256;
	pthread_t threads[256];
	long started = 0;
	atomic_store(&g->next, 0);
	/* the main thread is one of the workers */
	for (long i = 1; i < n; i++) {
		if (pthread_create(&threads[started], NULL, sweep_worker, g) != 0)
			break; /* fewer threads: the others take the cases */
		started++;
	}
	sweep_worker(g);
	for (long i = 0; i < started; i++)
		pthread_join(threads[i], NULL);
}

/* The first failed case in row order, so the message is deterministic;
 * then a measured profile the runs went beyond. */
static int sweep_check_cases(const sweep_grid *g, diag *d);

static int sweep_check(const sweep_grid *g, diag *d)
{
	int rc = EXIT_OK;
	const char *file = g->base->profile_file;
	for (long k = g->shard; !rc && file && k < g->unit_count; k += g->shards) {
		const sweep_case *c = &g->cases[k];
		if (g->restored[k] == 1 || (c->status != RW_OK && c->status != RW_ERR_RANGE))
			continue; /* checked by the run that computed it, or failed otherwise */
		double from = -rw_loads_length(&g->vehicles[c->vehicle].loads);
		rc = irregularity_check_range(file, &g->base->profile, from, c->x_end, d);
	}
	return rc ? rc : sweep_check_cases(g, d);
}

static int sweep_check_cases(const sweep_grid *g, diag *d)
{
	for (long k = g->shard; k < g->unit_count; k += g->shards) {
		const sweep_case *c = &g->cases[k];
		if (c->status == RW_OK)
			continue;
		const sweep_foundation *f = &g->foundations[c->foundation];
		double kmh = rw_ms_to_kmh(g->speeds[c->speed]);
		if (c->status == RW_ERR_UNDAMPED_CRITICAL) {
			int rc = sweep_check_undamped(g, d);
			if (rc)
				return rc;
		}
		if (c->status == RW_ERR_COARSE) {
			rw_track_def def = g->base->track;
			def.modulus = f->modulus;
			return scenario_coarse_error(&def, &g->vehicles[c->vehicle].loads,
			                             g->speeds[c->speed], g->base->element,
			                             g->base->dt, d);
		}
		const char *msg = rw_status_message(c->status);
		if (c->status == RW_ERR_SETTLE_BUDGET) {
			char dt[64] = "the automatic step";
			if (g->base->dt > 0.0)
				snprintf(dt, sizeof dt, "--dt %g s", g->base->dt);
			return diag_usage(d,
			                  "sweep case vehicle %s, %s %g MPa, %g km/h: %s with %s "
			                  "(railwave profile --method fe with this case gives the "
			                  "figures): give a larger --dt, more --damping or a lower "
			                  "speed, or use --method exact",
			                  g->vehicles[c->vehicle].loads.name, f->season,
			                  rw_pa_to_mpa(f->modulus), kmh, msg, dt);
		}
		if (!rw_status_is_input(c->status))
			return diag_fail(
			    d, "sweep case vehicle %s, %s %g MPa, %g km/h: %s; nothing was printed",
			    g->vehicles[c->vehicle].loads.name, f->season, rw_pa_to_mpa(f->modulus),
			    kmh, msg);
		return diag_usage(d, "sweep case vehicle %s, %s %g MPa, %g km/h: %s",
		                  g->vehicles[c->vehicle].loads.name, f->season,
		                  rw_pa_to_mpa(f->modulus), kmh, msg);
	}
	return EXIT_OK;
}

int sweep_solve(sweep_result *res, diag *d)
{
	sweep_grid *g = res->grid;
	if (g->ranks > 1)
		g->parallel->run(g, 0, g->ranks);
	else
		sweep_run(g);
	return sweep_check(res->grid, d);
}

int sweep_compute(const sweep_opts *o, sweep_result *res, diag *d)
{
	int rc = sweep_prepare(o, res, d);
	return rc ? rc : sweep_solve(res, d);
}
