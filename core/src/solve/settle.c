/* Settling (railwave/fe.h's rw_fe_settle): running at constant speed until
 * the field under the vehicle no longer changes, the steady state a profile
 * is read from; what it needs is known before it steps. */
#include "railwave/railwave.h"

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
