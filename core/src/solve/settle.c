/* Settling (railwave/fe.h's rw_fe_settle): running at constant speed until
 * the field under the vehicle no longer changes, the steady state a profile
 * is read from; what it needs is known before it steps. On discrete
 * sleepers (rw_fe_settle_over) the field repeats every sleeper bay
 * instead, and settling stops with the leading wheel at a given place in
 * its bay. */
#include "railwave/railwave.h"

#include "model/check.h"

#include "solve/fe_solver.h"
#include "solve/rail_state.h"

#include "beam/window.h"

#include <math.h>

/* rw_fe_settle gives up after this many unknown-steps (about 10 s). */
#define RW_SETTLE_BUDGET 2e9

static double peak_under_wheels(const rw_fe *fe)
{
	const rw_rail_state *r = &fe->rail;
	double m = 0.0;
	for (int j = 0; j < r->loads.wheel_count; j++) {
		rw_point p;
		rw_fe_eval(fe, r->x + r->loads.wheels[j].offset, &p);
		m = fmax(m, fabs(p.w));
	}
	return m;
}

/* A coupled vehicle's eight e-foldings of its least damped rigid-track
 * mode (its start's transient down to e^-8), s, at most a minute (an
 * undamped vehicle never settles: the field's own test then decides); 0
 * under constant loads; NaN when the modes found no memory. */
static double vehicle_settle_time(const rw_fe *fe)
{
	const rw_vehicle *v = rw_fe_vehicle(fe);
	if (!v)
		return 0.0;
	rw_mode modes[RW_MAX_VEHICLE_DOFS];
	int n = rw_vehicle_modes(v, modes, RW_MAX_VEHICLE_DOFS);
	if (n == 0)
		return (double)NAN;
	double rate = HUGE_VAL; /* 1/s */
	for (int i = 0; i < n && i < RW_MAX_VEHICLE_DOFS; i++)
		rate = fmin(rate, 2.0 * M_PI * modes[i].frequency * modes[i].damping_ratio);
	return rate > 0.0 ? fmin(8.0 / rate, 60.0) : 60.0;
}

/* What rw_fe_settle will do from here: the ramp from rest it starts with
 * (0: none) and its acceleration, and the least simulated time it runs. */
typedef struct settle_plan {
	bool from_rest;
	double ramp, accel, t_min;
} settle_plan;

static settle_plan settle_plan_make(const rw_fe *fe)
{
	const rw_rail_state *r = &fe->rail;
	const rw_beam weak = rw_window_weakest_beam(&fe->track.def);
	const double m = weak.mass, c = weak.damping;
	const double window = r->win.elems * r->win.h;
	const double zeta = c / rw_beam_critical_damping(&weak);
	settle_plan p = {false, 0.0, r->accel, 0.0};
	if (zeta < 0.05 && r->t == 0.0 && r->accel == 0.0) {
		/* Little damps the waves a sudden start sends out, and those
		 * travelling with the load stay with it: start from rest instead
		 * and accelerate gently, so the field follows the steady state.
		 * The steady state does not depend on the way it was reached. */
		double alpha = fmin(r->target / rw_beam_critical_speed(&weak), 0.99);
		p.from_rest = true;
		p.ramp = 50.0 * 2.0 * M_PI * sqrt(m / weak.modulus) / (1.0 - alpha);
		p.accel = r->target / p.ramp;
	} else if (r->accel > 0.0) {
		p.ramp = fabs(r->target - r->v) / r->accel;
	}
	/* Long enough for eight time constants of the damping (e^-8 of the
	 * start transient) or for the transient to leave the window behind. */
	const double t_damp = c > 0.0 ? 16.0 * m / c : HUGE_VAL;
	const double t_leave = window / fmax(r->target, 1e-3);
	const double t_vehicle = vehicle_settle_time(fe);
	/* NaN: the vehicle's modes ran out of memory (fmax would drop it) */
	p.t_min = isnan(t_vehicle) ? t_vehicle : fmax(fmin(t_damp, t_leave), t_vehicle) + p.ramp;
	return p;
}

static rw_status settle_need(const rw_fe *fe, const settle_plan *p, double *t_min, double *steps,
                             double *budget)
{
	const rw_rail_state *r = &fe->rail;
	const bool at_rest = r->v == 0.0 && r->target == 0.0;
	*t_min = at_rest ? 0.0 : p->t_min;
	*steps = ceil(*t_min / r->win.dt);
	*budget = floor(RW_SETTLE_BUDGET / r->win.n);
	if (isnan(*t_min))
		return RW_ERR_NOMEM;
	return *steps > *budget ? RW_ERR_SETTLE_BUDGET : RW_OK;
}

rw_status rw_fe_settle_need(const rw_fe *fe, double *t_min, double *steps, double *budget)
{
	const settle_plan p = settle_plan_make(fe);
	return settle_need(fe, &p, t_min, steps, budget);
}

rw_status rw_fe_settle(rw_fe *fe)
{
	rw_rail_state *r = &fe->rail;
	if (r->v == 0.0 && r->target == 0.0)
		return RW_OK; /* the static equilibrium it started from */
	/* the field is taken as settled no sooner than t_min, and the steps
	 * to it are known now: a run that cannot reach it is not begun */
	const settle_plan plan = settle_plan_make(fe);
	double need, steps, budget;
	rw_status ok = settle_need(fe, &plan, &need, &steps, &budget);
	if (ok != RW_OK)
		return ok;
	const double saved_accel = r->accel;
	if (plan.from_rest)
		r->v = 0.0;
	r->accel = plan.accel;
	const double t_min = plan.t_min;
	const double t_max = 4.0 * t_min;
	const double chunk = fmax(0.125 * t_min, 20.0 * r->win.dt);
	const double t0 = r->t;
	double prev = (double)NAN, steps_done = 0.0;
	rw_status st = RW_OK;
	while (st == RW_OK && r->t - t0 < t_max) {
		/* never beyond the budget, so that t_min within it is reached */
		if (steps_done >= budget) {
			st = RW_ERR_NOT_SETTLED;
			break;
		}
		int n = (int)fmin(fmin(ceil(chunk / r->win.dt), 1e6), budget - steps_done);
		st = rw_fe_step(fe, n);
		steps_done += n;
		double now = peak_under_wheels(fe);
		if (r->t - t0 >= t_min && fabs(now - prev) <= 1e-6 * now)
			break;
		prev = now;
	}
	r->accel = saved_accel;
	return st;
}

/* -------------------------------------------- over a place in a bay */

static bool on_discrete_sleepers(const rw_fe *fe)
{
	const rw_layers *l = &fe->track.def.layers;
	return l->enabled && l->sleepers == RW_SLEEPERS_DISCRETE;
}

/* Where x is in its sleeper bay, as a share of the spacing in [0, 1). */
static double bay_fraction(const rw_fe *fe, double x)
{
	const rw_track_def *d = &fe->track.def;
	const double f = (x - d->layers.sleeper_offset) / d->sleeper_spacing;
	const double r = f - floor(f);
	return r < 1.0 ? r : 0.0;
}

/* The bays settling over a place runs at the least after rw_fe_settle's
 * least time: two, the second's pass compared with the first's. */
#define SETTLE_BAYS 2.0

static rw_status settle_over_need(const rw_fe *fe, const settle_plan *p, double *t_min,
                                  double *steps, double *budget)
{
	rw_status st = settle_need(fe, p, t_min, steps, budget);
	const rw_rail_state *r = &fe->rail;
	if (isnan(*t_min) || (r->v == 0.0 && r->target == 0.0))
		return st;
	*t_min += SETTLE_BAYS * fe->track.def.sleeper_spacing / r->target;
	*steps = ceil(*t_min / r->win.dt) + 1.0; /* the step that puts the wheel in place */
	return *steps > *budget ? RW_ERR_SETTLE_BUDGET : RW_OK;
}

static rw_status check_fraction(double fraction)
{
	if (!(fraction >= 0.0 && fraction < 1.0))
		return rw_range("place in the sleeper bay %g: a share of the spacing from 0 (over a "
		                "sleeper) up to 1 (0.5: mid-span)",
		                fraction);
	return RW_OK;
}

rw_status rw_fe_settle_over_need(const rw_fe *fe, double fraction, double *t_min, double *steps,
                                 double *budget)
{
	if (check_fraction(fraction) != RW_OK)
		return RW_ERR_RANGE;
	const settle_plan p = settle_plan_make(fe);
	if (!on_discrete_sleepers(fe))
		return settle_need(fe, &p, t_min, steps, budget);
	return settle_over_need(fe, &p, t_min, steps, budget);
}

/* n steps, within what is left of the budget. */
static rw_status steps_within(rw_fe *fe, int n, double *done, double budget)
{
	if (*done + n > budget)
		return RW_ERR_NOT_SETTLED;
	*done += n;
	return rw_fe_step(fe, n);
}

/* At constant speed v, steps of dt = d / (v N), N a bay: the state then
 * repeats every N steps once the field is periodic. One shorter step
 * first puts the grid of the wheel's places through the asked one; then
 * whole bays until the peak under the wheels there changes by no more than
 * 1e-6 of itself from one pass to the next (or t_max has passed), the
 * wheel stopping there. The window's step is restored at the end. */
static rw_status settle_in_bays(rw_fe *fe, double fraction, double t_max, double *done,
                                double budget)
{
	rw_rail_state *r = &fe->rail;
	const double sp = fe->track.def.sleeper_spacing, v = r->v, dt0 = r->win.dt;
	const double per_bay = ceil(sp / (v * dt0) * (1.0 - 1e-12));
	const int n = (int)per_bay;
	const double dts = sp / (v * per_bay), cell = sp / per_bay;
	/* the distance to the asked place ahead, on the grid of cells */
	double ahead = (fraction - bay_fraction(fe, r->x)) * sp;
	if (ahead < 0.0)
		ahead += sp;
	const double first = fmod(ahead, cell);
	int to_place = (int)floor(ahead / cell + 0.5); /* steps of dts to it after the first */
	rw_status st = RW_OK;
	if (first > 1e-9 * cell && first < cell * (1.0 - 1e-9)) {
		to_place = (int)floor((ahead - first) / cell + 0.5);
		if ((st = rw_rail_state_set_dt(r, first / v)) != RW_OK ||
		    (st = steps_within(fe, 1, done, budget)) != RW_OK)
			goto restore;
	}
	if ((st = rw_rail_state_set_dt(r, dts)) != RW_OK)
		goto restore;
	if (to_place > 0 && (st = steps_within(fe, to_place, done, budget)) != RW_OK)
		goto restore;
	double prev = (double)NAN;
	const double t0 = r->t;
	for (;;) {
		const double now = peak_under_wheels(fe);
		if (fabs(now - prev) <= 1e-6 * now || r->t - t0 >= t_max)
			break;
		prev = now;
		if ((st = steps_within(fe, n, done, budget)) != RW_OK)
			break;
	}
restore:;
	rw_status back = rw_rail_state_set_dt(r, dt0);
	return st != RW_OK ? st : back;
}

rw_status rw_fe_settle_over(rw_fe *fe, double fraction)
{
	if (check_fraction(fraction) != RW_OK)
		return RW_ERR_RANGE;
	if (!on_discrete_sleepers(fe))
		return rw_fe_settle(fe); /* the field is the same wherever the wheel is */
	rw_rail_state *r = &fe->rail;
	const double sp = fe->track.def.sleeper_spacing;
	if (r->v == 0.0 && r->target == 0.0) {
		const double at = bay_fraction(fe, r->x), off = fabs(at - fraction);
		if (fmin(off, 1.0 - off) * sp <= 1e-9 * sp)
			return RW_OK;
		return rw_range("place in the sleeper bay %g at rest: the leading wheel stands at %g "
		                "of its bay, where it started (rw_fe_def.start)",
		                fraction, at);
	}
	const settle_plan plan = settle_plan_make(fe);
	double need, steps, budget;
	rw_status st = settle_over_need(fe, &plan, &need, &steps, &budget);
	if (st != RW_OK)
		return st;
	const double saved_accel = r->accel;
	if (plan.from_rest)
		r->v = 0.0;
	r->accel = plan.accel;
	const double t0 = r->t, chunk = fmax(0.125 * plan.t_min, 20.0 * r->win.dt);
	double done = 0.0;
	/* rw_fe_settle's least time, the speed ramped to the target */
	while (st == RW_OK && (r->t - t0 < plan.t_min || r->v != r->target)) {
		const double left = fmax(plan.t_min - (r->t - t0), r->win.dt);
		st = steps_within(fe, (int)fmin(fmin(ceil(fmin(chunk, left) / r->win.dt), 1e6),
		                                fmax(1.0, budget - done)),
		                  &done, budget);
	}
	if (st == RW_OK)
		st = settle_in_bays(fe, fraction, 3.0 * plan.t_min, &done, budget);
	r->accel = saved_accel;
	return st;
}
