/* The rail in a time-domain run, internal to the core: the field on the
 * moving window, where the wheels are and what they put on the rail, the
 * nonlinear support's iteration, and the operations of a time step that a
 * load model (solve/load_model.h) drives it with. It knows no load model.
 * How a step and its iteration work: solve/README.md.
 */
#ifndef RW_SOLVE_RAIL_STATE_H
#define RW_SOLVE_RAIL_STATE_H

#include "railwave/railwave.h"

#include "beam/support_law.h"
#include "beam/window.h"
#include "numeric/anderson.h"

#include <math.h>
#include <stdbool.h>

/* A step's iteration on a nonlinear support gives up after this many
 * (tests lower a rail's max_iter), and its Anderson mixing combines this
 * many past iterations. */
#define RW_SUPPORT_MAX_ITER 60
#define RW_SUPPORT_DEPTH    2

/* The fields are the rail state's own (rail_state.c, rail_support.c) and
 * the solver's that builds it (fe.c); a load model uses the functions. */
typedef struct rw_rail_state {
	rw_window win;  /* its track points to the solver's copy */
	rw_loads loads; /* the wheels' offsets and the loads they put on the rail now */
	double t, x, v, target, accel; /* s, m (leading wheel), m/s, m/s, m/s^2 */

	double *mem;
	double *u, *vel, *y, *f; /* padded vectors of the window's n: field, rate, scratch, loads */
	rw_nodal f0;             /* the loads' nodal forces at the last step */
	/* A layered support: its seats' states, in the order of the window's
	 * seats (beam/seats.h); NULL on the Winkler layer. */
	rw_seat_state *seat;

	/* A nonlinear support (beam/support_law.h), when `nonlinear`: the
	 * remainder's nodal forces the right-hand side holds for step n + 1
	 * (qn; Q(n) at the start of a step), Q(n - 1) for the next step's
	 * predictor (qold; `history` once it holds one), scratch for an
	 * evaluation (g), the Anderson mixing's history: padded vectors of the
	 * window's n. The cap on a step's iterations. */
	bool nonlinear;
	rw_support_model nl;
	double *qn, *qold, *g;
	bool history;
	rw_anderson mix;
	int max_iter;

	/* What the steps did (rw_fe_stats): steps, the support's iterating
	 * steps, their iterations, the most in one, the latest statics'. */
	long steps, nl_steps, nl_iters;
	int nl_most, nl_statics;
	double load_x[RW_MAX_WHEELS], load_p[RW_MAX_WHEELS]; /* scratch: where, how much */
} rw_rail_state;

/* ------------------------------------------------ building (the solver) */

/* Sets the wheels, the motion and the support's model (no allocation). */
void rw_rail_state_init(rw_rail_state *r, const rw_track *track, const rw_loads *loads, double x,
                        double v, double target, double accel);
/* The state vectors for the window laid out in r->win (allocated with
 * it: rw_window_alloc first). */
rw_status rw_rail_state_alloc(rw_rail_state *r);
void rw_rail_state_free(rw_rail_state *r);
/* The field and its rate of old interpolated onto r's nodes. */
void rw_rail_state_transfer(rw_rail_state *r, const rw_rail_state *old);
/* Ready to step, the step matrix assembled: the loads' nodal forces and a
 * nonlinear support's remainder at the present state. */
void rw_rail_state_begin(rw_rail_state *r);
/* Steps of dt from now on: the step matrix assembled and factored again
 * (the state u, v carries over; a load model rebuilds what it derives
 * from dt on its next step). */
rw_status rw_rail_state_set_dt(rw_rail_state *r, double dt);

/* -------------------------------------- under loads as given (constant) */

/* The static equilibrium under the loads where they are: K u = F, and on
 * a nonlinear support Newton's method from there (the window's static
 * factor assembled). */
rw_status rw_rail_state_statics(rw_rail_state *r);
/* `steps` time steps under the loads as they are. */
rw_status rw_rail_state_step(rw_rail_state *r, int steps);

/* -------------------------- for a model that finds the loads each step */

static inline const rw_window *rw_rail_state_window(const rw_rail_state *r) { return &r->win; }
/* The field: w and the rotation (w' on an Euler-Bernoulli rail, psi on a
 * Timoshenko one) of each node (a padded vector of the window's n). */
static inline const double *rw_rail_state_field(const rw_rail_state *r) { return r->u; }
static inline double rw_rail_state_position(const rw_rail_state *r) { return r->x; }
static inline const rw_loads *rw_rail_state_loads(const rw_rail_state *r) { return &r->loads; }

/* The speed and the leading wheel's position after a step of dt, the
 * speed ramping towards the target at the acceleration. */
static inline void rw_rail_state_kinematics(const rw_rail_state *r, double dt, double *x1,
                                            double *v1)
{
	double dv = r->target - r->v;
	double lim = r->accel > 0.0 ? r->accel * dt : HUGE_VAL;
	*v1 = r->v + fmax(-lim, fmin(lim, dv));
	*x1 = r->x + 0.5 * (r->v + *v1) * dt;
}

/* The rail's step with the last step's loads F(n) alone on the right-hand
 * side (what the loads of step n + 1 add comes after: rw_rail_state_apply). */
void rw_rail_state_step_free(rw_rail_state *r);
/* The response to the nodal forces y added to this step: y = A^-1 y (A
 * the step matrix), u += y, v += 2/dt y; y (a padded vector of the
 * window's n) is zero again on return. The rail seats follow the rail's
 * whole increment when the step ends (rw_rail_state_advance). */
void rw_rail_state_apply(rw_rail_state *r, double *y);
/* y = the inverse of the window's factor (the step matrix, K, or the
 * static tangent) times y. */
void rw_rail_state_solve(const rw_rail_state *r, double *y);
/* The field at rest under the nodal forces f: u = K^-1 f, v = 0 (the
 * window's static factor), and the rail seats at rest under it. */
void rw_rail_state_rest(rw_rail_state *r, const rw_nodal *f);
/* The loads p (N, one a wheel) the wheels put on the rail now, with the
 * leading one at x: what evaluation reads and the next step's F(n). */
void rw_rail_state_set_loads(rw_rail_state *r, const double *p, double x);
/* After a step: the rail seats' increments from the rail's, the clock,
 * the leading wheel at x1 at speed v1, and the window moved ahead while
 * it is due. */
rw_status rw_rail_state_advance(rw_rail_state *r, double x1, double v1);

/* The nonlinear support in a model's step (rail_support.c): whether there
 * is one; the step's first correction (the remainder at n and the guess
 * of it at n + 1, which rw_rail_state_step_free did not carry: its change
 * of the field returned); iteration it (from 0) after that, true when it
 * was within the tolerance (its change of the field in
 * rw_rail_state_change); a step of `iters` iterations counted. */
static inline bool rw_rail_state_nonlinear(const rw_rail_state *r) { return r->nonlinear; }
/* True when the statics need the support's law (a law other than linear:
 * a friction alone does nothing at rest). */
static inline bool rw_rail_state_law_at_rest(const rw_rail_state *r)
{
	return r->nl.law != RW_SUPPORT_LINEAR;
}
static inline int rw_rail_state_max_iter(const rw_rail_state *r) { return r->max_iter; }
const double *rw_rail_state_support_begin(rw_rail_state *r);
bool rw_rail_state_support_iterate(rw_rail_state *r, int it);
static inline const double *rw_rail_state_change(const rw_rail_state *r) { return r->y; }
void rw_rail_state_support_count(rw_rail_state *r, int iters);
/* Statics on a nonlinear support: b = -K u - Q(u) at the field now, with
 * the static tangent K + T(u) factored in the window; the field moved by
 * du; the Newton iterations taken so far. */
rw_status rw_rail_state_linearise(rw_rail_state *r, double *b);
void rw_rail_state_move(rw_rail_state *r, const double *du);
void rw_rail_state_statics_count(rw_rail_state *r, int iters);
/* The largest |w| of a padded vector's deflection entries. */
double rw_rail_state_peak(const rw_rail_state *r, const double *x);

/* The field at track position x, with the loads inside their elements
 * (and a discrete seat's pad force inside its), and on smeared seats the
 * pads' force per metre (the reaction). */
void rw_rail_state_eval(const rw_rail_state *r, double x, rw_point *out);
/* The pad's force on the rail of the window's seat j, N (a whole seat's;
 * positive against a downward rail). */
double rw_rail_state_pad_force(const rw_rail_state *r, int j);
/* False when the field holds a value that is not finite. */
bool rw_rail_state_finite(const rw_rail_state *r);

/* Between rail_state.c and rail_support.c: a nonlinear support's predictor
 * of the step's remainder, -Q(n) - the guess of Q(n+1), into f (the
 * window's n entries, written over); the step's iteration after the fused
 * step; the static equilibrium from the linear one under the load. */
void rw_rail_state_support_predict(rw_rail_state *r, double *f);
rw_status rw_rail_state_support_finish(rw_rail_state *r);
rw_status rw_rail_state_support_statics(rw_rail_state *r, const rw_nodal *load);

#endif
