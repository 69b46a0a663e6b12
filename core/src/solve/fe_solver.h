/* The time-domain solver's state, internal to the core: shared by the
 * constant-load stepping (solve/fe.c) and the coupled vehicle's
 * (solve/coupled.c). */
#ifndef RW_SOLVE_FE_SOLVER_H
#define RW_SOLVE_FE_SOLVER_H

#include "railwave/railwave.h"

#include "beam/support_law.h"
#include "beam/window.h"
#include "numeric/anderson.h"

#include <math.h>

/* For what a time step's loop does only on a nonlinear support: out of
 * the loop's function and on its unlikely side, so that the compiler lays
 * the linear step out as it does without it (else the coupled loop's
 * fused step took 0.6 to 3 % more instructions, callgrind). */
#if defined(__GNUC__)
#define RW_NOINLINE  __attribute__((noinline))
#define RW_LIKELY(x) __builtin_expect(!!(x), 1)
#else
#define RW_NOINLINE
#define RW_LIKELY(x) (x)
#endif

/* rw_fe_settle gives up after this many unknown-steps (about 10 s). */
#define RW_SETTLE_BUDGET 2e9

struct rw_fe {
	rw_track track;
	rw_loads loads;
	rw_fe_def def;
	rw_window win; /* its track points to `track` */

	double t, x, v, target, accel; /* s, m (leading load), m/s, m/s, m/s^2 */

	double *mem;
	double *u, *vel, *y, *f; /* padded vectors of the window's n */
	rw_nodal f0;             /* the loads' nodal forces at the last step */

	/* A nonlinear support (beam/support_law.h), when `nonlinear`: the
	 * remainder's nodal forces the right-hand side holds for step n + 1
	 * (qn; Q(n) at the start of a step), Q(n - 1) for the next step's
	 * predictor (qold; `history` once it holds one), scratch for an
	 * evaluation (g), and the Anderson mixing's history (solve/fe.c):
	 * padded vectors of the window's n. The cap on a step's iterations
	 * (RW_SUPPORT_MAX_ITER; tests lower it), the mixing's depth, and what
	 * the iterations did: steps, iterations, the most in one step, the
	 * static equilibrium's Newton iterations. */
	bool nonlinear;
	rw_support_model nl;
	double *qn, *qold, *g;
	bool history;
	rw_anderson mix;
	int nl_max_iter;
	long nl_steps, nl_iters;
	int nl_most, nl_statics;
	double load_x[RW_MAX_WHEELS], load_p[RW_MAX_WHEELS]; /* scratch: where, how much */
	struct rw_coupled *cp; /* the vehicle of masses and springs; NULL: constant loads */
	rw_status failed;      /* a step that failed half taken: every later one returns it */
};

/* The speed and the leading wheel's position after a step of dt, the
 * speed ramping towards the target at the acceleration. */
static inline void rw_fe_kinematics(const rw_fe *fe, double dt, double *x1, double *v1)
{
	double dv = fe->target - fe->v;
	double lim = fe->accel > 0.0 ? fe->accel * dt : HUGE_VAL;
	*v1 = fe->v + fmax(-lim, fmin(lim, dv));
	*x1 = fe->x + 0.5 * (fe->v + *v1) * dt;
}

/* Moves the window and the state one element ahead (solve/fe.c). */
rw_status rw_fe_shift(rw_fe *fe);

/* A nonlinear support's step (solve/fe.c). Predict: the right-hand
 * side's remainder for the step, -Q(n) - the guess of Q(n+1), into f (the
 * window's n entries, written over). Iterate (it = 0,
 * 1, ... after the fused step): the remainder at the state now, the state
 * corrected for it (the change in fe->y, zero on return true with
 * nothing to change); true when the plain correction was within
 * RW_SUPPORT_TOL of the peak (it is then the one applied). Count: one step
 * of `iters` iterations. */
void rw_fe_support_predict(rw_fe *fe, double *f);
bool rw_fe_support_iterate(rw_fe *fe, int it);
void rw_fe_support_count(rw_fe *fe, int iters);
/* The largest |w| of a padded vector's deflection entries. */
double rw_fe_peak_w(const rw_fe *fe, const double *x);

/* The coupled vehicle (solve/coupled.c). Create builds the vehicle and the
 * irregularities for track; attach sizes what depends on the window (after
 * every window change); statics finds the equilibrium with the window's
 * static factor in place (and the leading wheel at fe->x); step advances. */
rw_status rw_coupled_create(struct rw_coupled **out, const rw_vehicle_def *vdef,
                            const rw_coupling_def *cdef, const rw_track *track);
void rw_coupled_destroy(struct rw_coupled *cp);
/* Builds the irregularities again for another track's joints. The ones
 * replaced go to *old when old is not NULL (the caller's, to destroy or to
 * put back with rw_coupled_swap_irregularity), else are destroyed. */
rw_status rw_coupled_retrack(struct rw_coupled *cp, const rw_track *track, rw_irregularity **old);
/* Puts irr in place of cp's irregularities and returns those. */
rw_irregularity *rw_coupled_swap_irregularity(struct rw_coupled *cp, rw_irregularity *irr);
rw_status rw_coupled_attach(struct rw_coupled *cp, const rw_window *win, const rw_loads *loads);
/* The wheels' irregularities roll from here (m). */
void rw_coupled_set_roll(struct rw_coupled *cp, double x);
double rw_coupled_dt_limit(struct rw_coupled *cp, const rw_track *track, double vmax);
rw_status rw_coupled_statics(rw_fe *fe);
rw_status rw_coupled_step(rw_fe *fe, int steps);
const rw_vehicle *rw_coupled_vehicle(const struct rw_coupled *cp);
void rw_coupled_wheel_state(const struct rw_coupled *cp, int wheel, rw_wheel_state *out);
int rw_coupled_state(const struct rw_coupled *cp, double *z, double *zd, int cap);
rw_irregularity *rw_coupled_irregularity(const struct rw_coupled *cp);
double rw_coupled_rolled(const struct rw_coupled *cp, double x);

#endif
