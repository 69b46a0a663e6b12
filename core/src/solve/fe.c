/* Time-domain finite elements for the rail under constant moving loads.
 *
 * The space discretisation, the moving window and its matrices are
 * beam/window.c; this file is the state (u and v) and the time stepping.
 * Time: Newmark average acceleration (trapezoidal, unconditionally stable,
 * second order). Using the equation of motion at step n, a step becomes
 *   (K + 4/dt^2 M + 2/dt C) du = F(n+1) + F(n) - 2 K u + 4/dt M v,
 *   u += du,  v = 2/dt du - v,
 * so the state is u and v alone and one step is one fused pass over the
 * twisted factor (numeric/twisted.c) that builds the right-hand side inside
 * the forward substitution and updates the state in the backward one. No
 * allocation in the step loop.
 *
 * A nonlinear support (beam/support_law.h) keeps the same step matrix A and
 * moves what its law adds to the linear foundation, the remainder Q(u, v),
 * to the right-hand side as consistent nodal forces: F - Q(n) - Q(n+1).
 * Q(n+1) is not known, so the step iterates (modified Newton: A is not
 * refactored): the fused step with a guess of Q(n+1), then corrections
 * du += A^-1 (Q_guess - Q(u(n+1), v(n+1))), until a correction moves no
 * deflection by more than RW_SUPPORT_TOL of the window's peak;
 * RW_ERR_NOT_CONVERGED after RW_SUPPORT_MAX_ITER. The fixed A converges it
 * because the remainder's tangent is small against it:
 *  - the static laws' tangents lie in [0, k] and A carries k, so the
 *    remainder's lies in [-k, 0] against k + 4 m / dt^2: a contraction of
 *    about k dt^2 / 4 m, 0.02 at 24 MPa and 0.5 ms;
 *  - a dry friction's tangent is F / vref, 2 / dt per unit of du, against
 *    the mass's 4 m / dt^2: 0.7 of it at F = 1 kN/m and 0.5 ms, and beyond
 *    about 1.4 kN/m the plain iteration diverges (measured: 3 kN/m does).
 *    So half of it, F / (2 vref), is a damping of A (beam/window.c's
 *    extra_damping) and taken out of the remainder again, whose tangent
 *    then lies in +-F / (2 vref): the contraction X / (X + Y), X that half
 *    and Y the rest of A, is below 1 whatever F and dt, below 1/2 while
 *    F < 4 m vref / dt (2.6 kN/m at 0.5 ms), a quarter at 1 kN/m.
 * Two more cut the iterations: the guess of Q(n+1) is extrapolated from
 * Q(n) and Q(n-1), and the corrections are mixed (Anderson, the last
 * RW_SUPPORT_DEPTH of them: the guess that the last changes of the
 * correction say makes it least, in the least-squares sense; its state
 * follows without another solve, since A^-1 of a change of Q is minus the
 * change of the state and of the correction). Measured with locomotive D
 * at 100 km/h on R65, 24 MPa, h 0.1 m, dt 0.5 ms, 2 s from a sudden start
 * (constant loads; the coupled vehicle the same within 0.2): iterations a
 * step, mean and most, counting the last, the one within the tolerance:
 *   tensionless 3.0 (4), hardening (k0 8 MPa, w0 1 mm) 3.0 (3);
 *   friction 1 kN/m 4.7 (8), with tensionless or hardening 5.1 (8);
 *   friction 3 kN/m 7.3 (12).
 * Without the mixing, friction 1 kN/m took 6.1 (10), without the
 * extrapolation too 8.0 (10), without the damping in A too 20 (25); each
 * costs an evaluation of Q over the window and one solve. Statics at the
 * start are Newton's method, the tangent factored each iteration (5 to 7).
 */
#include "railwave/railwave.h"

#include "model/check.h"

#include "solve/fe_solver.h"

#include "beam/support_law.h"
#include "beam/window.h"
#include "numeric/anderson.h"
#include "numeric/band.h"
#include "numeric/element.h"
#include "numeric/newmark.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The loads' positions on the track with the leading one at x, and their
 * magnitudes, for the window's functions. */
static void load_positions(rw_fe *fe, double x)
{
	for (int j = 0; j < fe->loads.wheel_count; j++) {
		fe->load_x[j] = x + fe->loads.wheels[j].offset;
		fe->load_p[j] = fe->loads.wheels[j].load;
	}
}

static void wheel_forces(rw_fe *fe, double x, rw_nodal *out)
{
	load_positions(fe, x);
	rw_window_point_loads(&fe->win, fe->load_x, fe->load_p, fe->loads.wheel_count, out);
}

/* ---------------------------------------------------------------- public */

rw_fe_def rw_fe_default_def(void)
{
	rw_fe_def d = {
	    .element = 0.0, .dt = 0.0, .start = 0.0, .speed = 0.0, .max_speed = 0.0, .accel = 0.0};
	return d;
}

static rw_status check_def(const rw_fe_def *d)
{
	if (rw_need_nonnegative(d->element, "element, m") ||
	    rw_need_nonnegative(d->dt, "time step, s") ||
	    (!(fabs(d->start) <= RW_FE_MAX_START) &&
	     rw_range("start, m %g: must be within %g of 0 (the window's element indices)",
	              d->start, RW_FE_MAX_START)) ||
	    rw_need_nonnegative(d->speed, "speed, m/s") ||
	    rw_need_nonnegative(d->max_speed, "max speed, m/s") ||
	    rw_need_nonnegative(d->accel, "acceleration, m/s^2"))
		return RW_ERR_RANGE;
	return RW_OK;
}

static void free_state(rw_fe *fe)
{
	rw_free(fe->mem);
	fe->mem = NULL;
	rw_window_free(&fe->win);
}

static rw_status alloc_state(rw_fe *fe)
{
	const size_t vec = (size_t)fe->win.n + 2 * RW_BAND_PAD;
	double **vecs[7] = {&fe->u, &fe->vel, &fe->y, &fe->f, &fe->qn, &fe->qold, &fe->g};
	const int count = fe->nonlinear ? 7 : 4;
	const size_t mix = fe->nonlinear ? rw_anderson_size(fe->win.n, RW_SUPPORT_DEPTH) : 0;
	fe->mem = rw_alloc_zero((size_t)count * vec + mix, sizeof(double));
	if (!fe->mem)
		return RW_ERR_NOMEM;
	for (int i = 0; i < count; i++)
		*vecs[i] = fe->mem + (size_t)i * vec + RW_BAND_PAD;
	if (fe->nonlinear)
		rw_anderson_init(&fe->mix, fe->win.n, RW_SUPPORT_DEPTH, fe->mem + (size_t)count * vec);
	return RW_OK;
}

double rw_fe_peak_w(const rw_fe *fe, const double *x)
{
	double m = 0.0;
	for (int i = 0; i < fe->win.n; i += 2)
		m = fmax(m, fabs(x[i]));
	return m;
}

void rw_fe_support_count(rw_fe *fe, int iters)
{
	fe->nl_steps++;
	fe->nl_iters += iters;
	if (iters > fe->nl_most)
		fe->nl_most = iters;
}

void rw_fe_support_predict(rw_fe *fe, double *f)
{
	const int n = fe->win.n;
	double *qn = fe->qn, *qold = fe->qold;
	if (!fe->history) {
		for (int i = 0; i < n; i++) {
			qold[i] = qn[i];
			f[i] = -2.0 * qn[i];
		}
		fe->history = true;
		return;
	}
	for (int i = 0; i < n; i++) {
		const double now = qn[i], guess = 2.0 * now - qold[i];
		qold[i] = now;
		qn[i] = guess;
		f[i] = -(now + guess);
	}
}

bool rw_fe_support_iterate(rw_fe *fe, int it)
{
	const int n = fe->win.n, depth = fe->mix.depth;
	const double c2 = 2.0 / fe->win.dt;
	double *y = fe->y, *qn = fe->qn, *g = fe->g;
	rw_support_forces(&fe->nl, &fe->win, fe->u, fe->vel, g);
	/* the plain correction f = A^-1 (Q_guess - Q(u)) */
	bool any = false;
	for (int i = 0; i < n; i++) {
		y[i] = qn[i] - g[i];
		any = any || y[i] != 0.0;
	}
	if (!any)
		return true;
	rw_twisted_solve(&fe->win.tw, y);
	const bool done = rw_fe_peak_w(fe, y) <= RW_SUPPORT_TOL * rw_fe_peak_w(fe, fe->u);
	int m = 0, slot[RW_ANDERSON_MAX_DEPTH];
	double gamma[RW_ANDERSON_MAX_DEPTH];
	if (!done && depth > 0) {
		rw_anderson_record(&fe->mix, it, y, g);
		m = rw_anderson_coefficients(&fe->mix, it, y, gamma, slot);
	}
	/* the guess Q_mix = Q(u) - sum gamma dQ, and the state under it:
	 * u += f - sum gamma (p + df), p the past iterations' changes (A^-1 of
	 * dQ is -(p + df)) */
	for (int i = 0; i < n; i++) {
		double q = g[i], d = y[i];
		rw_anderson_mix(&fe->mix, m, gamma, slot, i, &q, &d);
		qn[i] = q;
		y[i] = d;
		fe->u[i] += d;
		fe->vel[i] += c2 * d;
	}
	if (!done && depth > 0)
		rw_anderson_applied(&fe->mix, it, y);
	return done;
}

/* The static equilibrium on a nonlinear support, K u + Q(u) = F, by
 * Newton's method from the linear solution in u, the tangent K + T(u)
 * factored each iteration (a handful, once at the start). The remainder
 * is monotone in w, so the tangent stays positive definite. */
static rw_status support_statics(rw_fe *fe, const rw_nodal *load)
{
	rw_window *w = &fe->win;
	const int n = w->n;
	double *r = fe->y;
	for (int it = 1; it <= fe->nl_max_iter; it++) {
		rw_support_forces(&fe->nl, w, fe->u, NULL, fe->g);
		rw_band_matvec(n, w->krow, fe->u, r); /* -2 K u */
		for (int i = 0; i < n; i++)
			r[i] = -0.5 * r[i] + fe->g[i];
		for (int i = 0; i < load->count; i++)
			if (load->idx[i] < n - 2)
				r[load->idx[i]] -= load->val[i];
		rw_status st = rw_window_factor_tangent(w, &fe->nl, fe->u);
		if (st != RW_OK)
			return st;
		rw_twisted_solve(&w->tw, r);
		for (int i = 0; i < n; i++)
			fe->u[i] -= r[i];
		fe->nl_statics = it;
		if (rw_fe_peak_w(fe, r) <= RW_SUPPORT_TOL * rw_fe_peak_w(fe, fe->u))
			return RW_OK;
	}
	return RW_ERR_NOT_CONVERGED;
}

/* Interpolates the state of `old` (w, w' and their rates) onto fe's nodes. */
static void transfer_state(rw_fe *fe, const rw_fe *old)
{
	const rw_window *w = &fe->win;
	for (int i = 0; i <= w->elems; i++) {
		int e;
		double s, wv[4], vv[4];
		if (!rw_window_locate(&old->win, rw_window_x0(w) + i * w->h, &e, &s))
			continue;
		rw_element_eval(old->u + 2 * e, s, old->win.h, wv);
		rw_element_eval(old->vel + 2 * e, s, old->win.h, vv);
		fe->u[2 * i] = wv[0];
		fe->u[2 * i + 1] = wv[1];
		fe->vel[2 * i] = vv[0];
		fe->vel[2 * i + 1] = vv[1];
	}
	const int n = w->n;
	fe->u[n - 2] = fe->u[n - 1] = fe->vel[n - 2] = fe->vel[n - 1] = 0.0;
}

/* How far the steady response reaches at speed v, with at least 5 % of
 * critical damping assumed so an undamped design speed still gives a size. */
static void steady_reach(const rw_beam *weak, double v, rw_window_reach *r)
{
	rw_beam b = *weak;
	b.damping = fmax(b.damping, 0.05 * rw_beam_critical_damping(&b));
	rw_steady st;
	if (rw_steady_init(&st, &b, v) != RW_OK) {
		r->ahead = r->behind = 20.0 * rw_beam_char_length(&b);
		r->shortest_wave = rw_beam_char_length(&b);
		return;
	}
	rw_steady_decay(&st, 1e-4, &r->ahead, &r->behind);
	double kmax = 0.0;
	for (int i = 0; i < 4; i++)
		kmax = fmax(kmax, fabs(st.root_re[i]));
	r->shortest_wave = kmax > 0.0 ? 2.0 * M_PI * st.length / kmax : HUGE_VAL;
}

/* The window's reach on the weakest beam of the track: the farther of at
 * rest and at vmax, the shortest wave at vmax. */
static rw_window_reach window_reach(const rw_track *track, double vmax)
{
	const rw_beam weak = rw_window_weakest_beam(&track->def);
	rw_window_reach r0, r1;
	steady_reach(&weak, 0.0, &r0);
	steady_reach(&weak, vmax, &r1);
	rw_window_reach r = {fmax(r0.ahead, r1.ahead), fmax(r0.behind, r1.behind),
	                     r1.shortest_wave};
	return r;
}

/* Lays the window out for the loads (and the coupled vehicle's excitations,
 * whose automatic step may be shorter than the rail's). */
static rw_status lay_out(rw_fe *fe, const rw_fe_def *def, double vmax)
{
	const double length = rw_loads_length(&fe->loads);
	const rw_window_reach reach = window_reach(&fe->track, vmax);
	rw_status st = rw_window_lay_out(&fe->win, &fe->track, &reach, length, vmax, def->element,
	                                 def->dt, fe->x);
	if (st != RW_OK || !fe->cp || def->dt > 0.0)
		return st;
	const double limit = rw_coupled_dt_limit(fe->cp, &fe->track, vmax);
	if (fe->win.dt <= limit)
		return RW_OK;
	return rw_window_lay_out(&fe->win, &fe->track, &reach, length, vmax, def->element, limit,
	                         fe->x);
}

/* Builds fe for track and loads at the time, place and speed of `old`, or
 * at rest in static equilibrium at def->start when old is NULL. With cp,
 * the coupled vehicle (whose static loads `loads` are); fe owns it from
 * the start when old is NULL, else old keeps it unless this succeeds. */
static rw_status build(rw_fe **out, const rw_track *track, const rw_loads *loads,
                       const rw_fe_def *def, const rw_fe *old, struct rw_coupled *cp)
{
	rw_status st = loads->wheel_count <= 0 ? RW_ERR_NO_WHEELS : check_def(def);
	rw_fe *fe = st == RW_OK ? rw_alloc_zero(1, sizeof *fe) : NULL;
	if (st == RW_OK && !fe)
		st = RW_ERR_NOMEM;
	if (st != RW_OK) {
		if (!old)
			rw_coupled_destroy(cp); /* fe would have owned it */
		return st;
	}
	fe->track = *track;
	fe->loads = *loads;
	fe->def = *def;
	fe->cp = cp;
	fe->failed = old ? old->failed : RW_OK;
	fe->t = old ? old->t : 0.0;
	fe->x = old ? old->x : def->start;
	fe->v = old ? old->v : def->speed;
	fe->target = old ? old->target : def->speed;
	fe->accel = old ? old->accel : def->accel;
	fe->nl = rw_support_model_of(&track->def);
	fe->nonlinear = !rw_support_is_linear(&fe->nl);
	fe->nl_max_iter = RW_SUPPORT_MAX_ITER;
	/* hardening needs a softer start than the track's softest modulus
	 * (rw_track_init checks it too; the copy here may have been changed) */
	if (fe->nl.law == RW_SUPPORT_HARDENING &&
	    !(fe->nl.k0 < rw_window_weakest_beam(&track->def).modulus)) {
		st = rw_range("hardening k0 %g N/m^2: must be below the smallest modulus %g N/m^2",
		              fe->nl.k0, rw_window_weakest_beam(&track->def).modulus);
		goto fail;
	}
	const double vmax = fmax(def->max_speed, fmax(def->speed, fe->target));
	/* a new vehicle is attached to the window now, for its statics; old's
	 * only once nothing else can fail (attaching is all or nothing), so
	 * that a failed rebuild leaves it on old's window */
	if ((st = lay_out(fe, def, vmax)) != RW_OK || (st = rw_window_alloc(&fe->win)) != RW_OK ||
	    (st = alloc_state(fe)) != RW_OK ||
	    (cp && !old && (st = rw_coupled_attach(cp, &fe->win, &fe->loads)) != RW_OK))
		goto fail;
	if (old) {
		transfer_state(fe, old);
	} else if ((st = rw_window_assemble(&fe->win, true)) != RW_OK) {
		goto fail;
	} else if (cp) {
		rw_coupled_set_roll(cp, fe->x);
		if ((st = rw_coupled_statics(fe)) != RW_OK)
			goto fail;
	} else {
		/* Static equilibrium under the wheels: K u = F. */
		rw_nodal f;
		wheel_forces(fe, fe->x, &f);
		for (int i = 0; i < f.count; i++)
			if (f.idx[i] < fe->win.n - 2)
				fe->u[f.idx[i]] += f.val[i];
		rw_twisted_solve(&fe->win.tw, fe->u);
		/* (a friction alone does nothing at rest) */
		if (fe->nl.law != RW_SUPPORT_LINEAR && (st = support_statics(fe, &f)) != RW_OK)
			goto fail;
	}
	if ((st = rw_window_assemble(&fe->win, false)) != RW_OK ||
	    (cp && old && (st = rw_coupled_attach(cp, &fe->win, &fe->loads)) != RW_OK))
		goto fail;
	wheel_forces(fe, fe->x, &fe->f0);
	if (fe->nonlinear)
		rw_support_forces(&fe->nl, &fe->win, fe->u, fe->vel, fe->qn);
	*out = fe;
	return RW_OK;
fail:
	if (old)
		fe->cp = NULL; /* still old's */
	rw_fe_destroy(fe);
	return st;
}

rw_status rw_fe_create(rw_fe **out, const rw_track *track, const rw_loads *loads,
                       const rw_fe_def *def)
{
	*out = NULL;
	return build(out, track, loads, def, NULL, NULL);
}

rw_coupling_def rw_coupling_default_def(void)
{
	rw_coupling_def d = {.contact = RW_CONTACT_HERTZ,
	                     .irregularity = rw_irregularity_default_def()};
	return d;
}

rw_status rw_fe_create_coupled(rw_fe **out, const rw_track *track, const rw_vehicle_def *vehicle,
                               const rw_coupling_def *coupling, const rw_fe_def *def)
{
	*out = NULL;
	struct rw_coupled *cp;
	rw_status st = rw_coupled_create(&cp, vehicle, coupling, track);
	if (st != RW_OK)
		return st;
	rw_loads loads;
	rw_vehicle_static_loads(rw_coupled_vehicle(cp), &loads);
	return build(out, track, &loads, def, NULL, cp); /* fe owns cp, even on failure */
}

rw_status rw_fe_set_coupling(rw_fe *fe, const rw_vehicle_def *vehicle,
                             const rw_coupling_def *coupling)
{
	struct rw_coupled *cp = NULL;
	rw_loads loads;
	rw_status st;
	if (vehicle) {
		if ((st = rw_coupled_create(&cp, vehicle, coupling, &fe->track)) != RW_OK)
			return st;
		rw_vehicle_static_loads(rw_coupled_vehicle(cp), &loads);
	} else if (fe->cp) {
		rw_vehicle_static_loads(rw_coupled_vehicle(fe->cp), &loads);
	} else {
		loads = fe->loads;
	}
	rw_fe_def def = fe->def;
	def.start = fe->x;
	def.max_speed = fmax(def.max_speed, fe->win.design_speed);
	rw_fe *next;
	if ((st = build(&next, &fe->track, &loads, &def, NULL, cp)) != RW_OK)
		return st; /* build destroyed cp */
	next->t = fe->t;
	next->v = fe->v;
	next->target = fe->target;
	next->accel = fe->accel;
	next->def = fe->def;
	free_state(fe);
	rw_coupled_destroy(fe->cp);
	*fe = *next;
	fe->win.track = &fe->track;
	rw_free(next);
	return RW_OK;
}

const rw_vehicle *rw_fe_vehicle(const rw_fe *fe)
{
	return fe->cp ? rw_coupled_vehicle(fe->cp) : NULL;
}

void rw_fe_wheel_state(const rw_fe *fe, int wheel, rw_wheel_state *out)
{
	assert(wheel >= 0 && wheel < fe->loads.wheel_count);
	memset(out, 0, sizeof *out);
	if (fe->cp) {
		rw_coupled_wheel_state(fe->cp, wheel, out);
	} else {
		out->force = out->static_load = fe->loads.wheels[wheel].load;
		rw_point p;
		rw_fe_eval(fe, fe->x + fe->loads.wheels[wheel].offset, &p);
		out->rail_w = out->wheel_z = p.w;
	}
}

int rw_fe_vehicle_state(const rw_fe *fe, double *z, double *zdot, int cap)
{
	return fe->cp ? rw_coupled_state(fe->cp, z, zdot, cap) : 0;
}

rw_irregularity *rw_fe_irregularity(const rw_fe *fe)
{
	return fe->cp ? rw_coupled_irregularity(fe->cp) : NULL;
}

double rw_fe_rolled(const rw_fe *fe) { return fe->cp ? rw_coupled_rolled(fe->cp, fe->x) : 0.0; }

void rw_fe_destroy(rw_fe *fe)
{
	if (!fe)
		return;
	free_state(fe);
	rw_coupled_destroy(fe->cp);
	rw_free(fe);
}

/* Replaces fe's contents by a rebuild for another track or loads. */
static rw_status rebuild(rw_fe *fe, const rw_track *track, const rw_loads *loads)
{
	rw_fe *next;
	rw_fe_def def = fe->def;
	rw_status st = build(&next, track, loads, &def, fe, fe->cp);
	if (st != RW_OK)
		return st;
	free_state(fe);
	*fe = *next;
	fe->win.track = &fe->track; /* the copy's own */
	rw_free(next);
	return RW_OK;
}

rw_status rw_fe_set_loads(rw_fe *fe, const rw_loads *loads)
{
	if (fe->cp)
		return RW_ERR_COUPLED;
	return rebuild(fe, &fe->track, loads);
}

rw_status rw_fe_set_track(rw_fe *fe, const rw_track *track)
{
	rw_loads l = fe->loads;
	rw_status st;
	rw_irregularity *old = NULL;
	if (fe->cp && (st = rw_coupled_retrack(fe->cp, track, &old)) != RW_OK)
		return st;
	/* all or nothing: the old joints' irregularities are kept until the
	 * rebuild has succeeded (building them again could fail for memory) */
	if ((st = rebuild(fe, track, &l)) != RW_OK && fe->cp)
		old = rw_coupled_swap_irregularity(fe->cp, old);
	rw_irregularity_destroy(old);
	return st;
}

rw_status rw_fe_set_max_speed(rw_fe *fe, double max_speed)
{
	if (rw_need_nonnegative(max_speed, "max speed, m/s"))
		return RW_ERR_RANGE;
	fe->def.max_speed = max_speed;
	rw_loads l = fe->loads;
	rw_track t = fe->track;
	return rebuild(fe, &t, &l);
}

double rw_fe_max_speed(const rw_fe *fe) { return fe->win.design_speed; }

rw_status rw_fe_update_loads(rw_fe *fe, const rw_loads *loads)
{
	if (fe->cp)
		return RW_ERR_COUPLED;
	if (loads->wheel_count != fe->loads.wheel_count)
		return rw_range("%d wheels for new loads on a vehicle of %d (rw_fe_set_loads "
		                "changes the vehicle)",
		                loads->wheel_count, fe->loads.wheel_count);
	for (int j = 0; j < loads->wheel_count; j++) {
		if (loads->wheels[j].offset != fe->loads.wheels[j].offset)
			return rw_range("wheel %d at %g m for new loads, not at the vehicle's %g m",
			                j + 1, loads->wheels[j].offset, fe->loads.wheels[j].offset);
		fe->loads.wheels[j].load = loads->wheels[j].load;
	}
	return RW_OK;
}

void rw_fe_set_speed(rw_fe *fe, double target)
{
	assert(isfinite(target) && target >= 0.0);
	fe->target = target;
}

void rw_fe_set_accel(rw_fe *fe, double accel)
{
	assert(isfinite(accel) && accel >= 0.0);
	fe->accel = accel;
}

/* Drops the rearmost element and adds one ahead; the nodes are points of the
 * track, so the state just moves over by one node. */
rw_status rw_fe_shift(rw_fe *fe)
{
	const int n = fe->win.n;
	/* a nonlinear support: the remainder's forces as the new window's
	 * elements give them, without the element dropped behind and with the
	 * last one's on its front node, free from now on (the new element
	 * ahead is at rest and adds nothing) */
	double back[4] = {0.0}, front[4] = {0.0};
	if (fe->nonlinear) {
		rw_support_element_forces(&fe->nl, &fe->win, 0, fe->u, fe->vel, back);
		rw_support_element_forces(&fe->nl, &fe->win, fe->win.elems - 1, fe->u, fe->vel,
		                          front);
	}
	memmove(fe->u, fe->u + 2, (size_t)(n - 2) * sizeof(double));
	memmove(fe->vel, fe->vel + 2, (size_t)(n - 2) * sizeof(double));
	fe->u[n - 2] = fe->u[n - 1] = fe->vel[n - 2] = fe->vel[n - 1] = 0.0;
	int k = 0;
	for (int i = 0; i < fe->f0.count; i++) {
		if (fe->f0.idx[i] >= 2) {
			fe->f0.idx[k] = fe->f0.idx[i] - 2;
			fe->f0.val[k] = fe->f0.val[i];
			k++;
		}
	}
	fe->f0.count = k;
	if (fe->nonlinear) {
		double *q = fe->qn, *old = fe->qold;
		memmove(q, q + 2, (size_t)(n - 2) * sizeof(double));
		q[0] -= back[2];
		q[1] -= back[3];
		q[n - 4] += front[2];
		q[n - 3] += front[3];
		q[n - 2] = q[n - 1] = 0.0;
		/* the predictor's Q(n - 1) moves alone: it is only a guess */
		memmove(old, old + 2, (size_t)(n - 2) * sizeof(double));
		old[n - 2] = old[n - 1] = 0.0;
	}
	return rw_window_shift(&fe->win);
}

/* A step's iteration on a nonlinear support, after the fused step (see the
 * head of the file). */
static rw_status support_finish(rw_fe *fe)
{
	memset(fe->f, 0, (size_t)fe->win.n * sizeof *fe->f);
	int it = 0;
	while (!rw_fe_support_iterate(fe, it))
		if (++it >= fe->nl_max_iter)
			return RW_ERR_NOT_CONVERGED;
	rw_fe_support_count(fe, it + 1);
	return RW_OK;
}

static rw_status step_any(rw_fe *fe, int steps);

rw_status rw_fe_step(rw_fe *fe, int steps)
{
	if (fe->failed != RW_OK)
		return fe->failed;
	rw_status st = step_any(fe, steps);
	/* a coupled step too coarse for the wheels is refused before anything
	 * moves; any other failure leaves a step half taken */
	if (st != RW_OK && !(st == RW_ERR_COARSE && fe->cp))
		fe->failed = st;
	return st;
}

static rw_status step_any(rw_fe *fe, int steps)
{
	const double dt = fe->win.dt;
	rw_nodal f1;
	if (fe->cp) {
		rw_status st = rw_coupled_step(fe, steps);
		if (st != RW_OK)
			return st;
		steps = 0;
	}
	/* one loop, and in it the one call of the fused step, for the linear
	 * support and the nonlinear one: with a second call the compiler keeps
	 * the step out of line, a fifth slower (numeric/newmark.h) */
	for (int s = 0; s < steps; s++) {
		double x1, v1;
		rw_fe_kinematics(fe, dt, &x1, &v1);
		wheel_forces(fe, x1, &f1);
		if (fe->nonlinear)
			rw_fe_support_predict(fe, fe->f);
		for (int i = 0; i < f1.count; i++)
			fe->f[f1.idx[i]] += f1.val[i];
		for (int i = 0; i < fe->f0.count; i++)
			fe->f[fe->f0.idx[i]] += fe->f0.val[i];
		rw_twisted_newmark(&fe->win.tw, fe->win.krow, fe->win.mrow, fe->u, fe->vel, fe->f,
		                   fe->y, 2.0 / dt);
		if (fe->nonlinear) {
			rw_status st = support_finish(fe);
			if (st != RW_OK)
				return st;
		} else {
			for (int i = 0; i < f1.count; i++)
				fe->f[f1.idx[i]] = 0.0;
			for (int i = 0; i < fe->f0.count; i++)
				fe->f[fe->f0.idx[i]] = 0.0;
		}
		fe->f0.count = f1.count;
		memcpy(fe->f0.idx, f1.idx, (size_t)f1.count * sizeof f1.idx[0]);
		memcpy(fe->f0.val, f1.val, (size_t)f1.count * sizeof f1.val[0]);
		fe->t += dt;
		fe->x = x1;
		fe->v = v1;
		while (rw_window_due(&fe->win, fe->x)) {
			rw_status st = rw_fe_shift(fe);
			if (st != RW_OK)
				return st;
		}
	}
	double sum = 0.0;
	for (int i = 0; i < fe->win.n; i++)
		sum += fe->u[i];
	return isfinite(sum) ? RW_OK : RW_ERR_NONFINITE;
}

static double peak_under_wheels(const rw_fe *fe)
{
	double m = 0.0;
	for (int j = 0; j < fe->loads.wheel_count; j++) {
		rw_point p;
		rw_fe_eval(fe, fe->x + fe->loads.wheels[j].offset, &p);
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
	const rw_beam weak = rw_window_weakest_beam(&fe->track.def);
	const double m = weak.mass, c = weak.damping;
	const double window = fe->win.elems * fe->win.h;
	const double zeta = c / rw_beam_critical_damping(&weak);
	settle_plan p = {false, 0.0, fe->accel, 0.0};
	if (zeta < 0.05 && fe->t == 0.0 && fe->accel == 0.0) {
		/* Little damps the waves a sudden start sends out, and those
		 * travelling with the load stay with it: start from rest instead
		 * and accelerate gently, so the field follows the steady state.
		 * The steady state does not depend on the way it was reached. */
		double alpha = fmin(fe->target / rw_beam_critical_speed(&weak), 0.99);
		p.from_rest = true;
		p.ramp = 50.0 * 2.0 * M_PI * sqrt(m / weak.modulus) / (1.0 - alpha);
		p.accel = fe->target / p.ramp;
	} else if (fe->accel > 0.0) {
		p.ramp = fabs(fe->target - fe->v) / fe->accel;
	}
	/* Long enough for eight time constants of the damping (e^-8 of the
	 * start transient) or for the transient to leave the window behind. */
	const double t_damp = c > 0.0 ? 16.0 * m / c : HUGE_VAL;
	const double t_leave = window / fmax(fe->target, 1e-3);
	const double t_vehicle = vehicle_settle_time(fe);
	/* NaN: the vehicle's modes ran out of memory (fmax would drop it) */
	p.t_min = isnan(t_vehicle) ? t_vehicle : fmax(fmin(t_damp, t_leave), t_vehicle) + p.ramp;
	return p;
}

static rw_status settle_need(const rw_fe *fe, const settle_plan *p, double *t_min, double *steps,
                             double *budget)
{
	const bool at_rest = fe->v == 0.0 && fe->target == 0.0;
	*t_min = at_rest ? 0.0 : p->t_min;
	*steps = ceil(*t_min / fe->win.dt);
	*budget = floor(RW_SETTLE_BUDGET / fe->win.n);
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
	if (fe->v == 0.0 && fe->target == 0.0)
		return RW_OK; /* the static equilibrium it started from */
	/* the field is taken as settled no sooner than t_min, and the steps
	 * to it are known now: a run that cannot reach it is not begun */
	const settle_plan plan = settle_plan_make(fe);
	double need, steps, budget;
	rw_status ok = settle_need(fe, &plan, &need, &steps, &budget);
	if (ok != RW_OK)
		return ok;
	const double saved_accel = fe->accel;
	if (plan.from_rest)
		fe->v = 0.0;
	fe->accel = plan.accel;
	const double t_min = plan.t_min;
	const double t_max = 4.0 * t_min;
	const double chunk = fmax(0.125 * t_min, 20.0 * fe->win.dt);
	const double t0 = fe->t;
	double prev = (double)NAN, steps_done = 0.0;
	rw_status st = RW_OK;
	while (st == RW_OK && fe->t - t0 < t_max) {
		/* never beyond the budget, so that t_min within it is reached */
		if (steps_done >= budget) {
			st = RW_ERR_NOT_SETTLED;
			break;
		}
		int n = (int)fmin(fmin(ceil(chunk / fe->win.dt), 1e6), budget - steps_done);
		st = rw_fe_step(fe, n);
		steps_done += n;
		double now = peak_under_wheels(fe);
		if (fe->t - t0 >= t_min && fabs(now - prev) <= 1e-6 * now)
			break;
		prev = now;
	}
	fe->accel = saved_accel;
	return st;
}

double rw_fe_time(const rw_fe *fe) { return fe->t; }
double rw_fe_position(const rw_fe *fe) { return fe->x; }
double rw_fe_speed(const rw_fe *fe) { return fe->v; }
double rw_fe_target_speed(const rw_fe *fe) { return fe->target; }
double rw_fe_dt(const rw_fe *fe) { return fe->win.dt; }
double rw_fe_element(const rw_fe *fe) { return fe->win.h; }
const rw_track *rw_fe_track(const rw_fe *fe) { return &fe->track; }
const rw_loads *rw_fe_loads(const rw_fe *fe) { return &fe->loads; }

void rw_fe_view_get(const rw_fe *fe, rw_fe_view *out)
{
	out->nodes = fe->win.elems + 1;
	out->x0 = rw_window_x0(&fe->win);
	out->h = fe->win.h;
	out->dof = fe->u;
}

void rw_fe_eval(const rw_fe *fe, double x, rw_point *out)
{
	double lx[RW_MAX_WHEELS], lp[RW_MAX_WHEELS];
	for (int j = 0; j < fe->loads.wheel_count; j++) {
		lx[j] = fe->x + fe->loads.wheels[j].offset;
		lp[j] = fe->loads.wheels[j].load;
	}
	rw_window_eval(&fe->win, fe->u, lx, lp, fe->loads.wheel_count, x, out);
}

void rw_fe_field(const void *ctx, double xi, rw_point *out)
{
	const rw_fe *fe = ctx;
	rw_fe_eval(fe, fe->x + xi, out);
}

void rw_fe_extent(const rw_fe *fe, double *from, double *to)
{
	const rw_window *w = &fe->win;
	*from = rw_window_x0(w) + w->sponge_back - fe->x;
	*to = rw_window_x0(w) + w->elems * w->h - w->sponge_front - fe->x;
}

rw_status rw_fe_metrics(const rw_fe *fe, rw_metrics *out)
{
	double from, to;
	rw_fe_extent(fe, &from, &to);
	rw_beam beam = rw_track_beam_at(&fe->track, fe->x);
	return rw_metrics_compute(rw_fe_field, fe, &fe->track.def, &fe->loads, &beam, fe->v, from,
	                          to, 0.25 * fe->win.h, out);
}
