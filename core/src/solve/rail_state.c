/* The rail in a time-domain run (solve/rail_state.h): its state vectors,
 * the loads on it, the fused Newmark step under loads as given, the shift
 * of the window, and the primitives a load model's step is made of. */
#include "solve/rail_state.h"

#include "railwave/alloc.h"

#include "beam/support_law.h"
#include "beam/window.h"
#include "numeric/band.h"
#include "numeric/newmark.h"

#include <assert.h>
#include <math.h>
#include <string.h>

void rw_rail_state_init(rw_rail_state *r, const rw_track *track, const rw_loads *loads, double x,
                        double v, double target, double accel)
{
	r->loads = *loads;
	r->x = x;
	r->v = v;
	r->target = target;
	r->accel = accel;
	r->nl = rw_support_model_of(&track->def);
	r->nonlinear = !rw_support_is_linear(&r->nl);
	r->max_iter = RW_SUPPORT_MAX_ITER;
}

rw_status rw_rail_state_alloc(rw_rail_state *r)
{
	rw_status st = rw_window_alloc(&r->win);
	if (st != RW_OK)
		return st;
	const size_t vec = (size_t)r->win.n + 2 * RW_BAND_PAD;
	double **vecs[7] = {&r->u, &r->vel, &r->y, &r->f, &r->qn, &r->qold, &r->g};
	const int count = r->nonlinear ? 7 : 4;
	const size_t mix = r->nonlinear ? rw_anderson_size(r->win.n, RW_SUPPORT_DEPTH) : 0;
	const size_t seat_doubles = sizeof(rw_seat_state) / sizeof(double);
	const size_t seats = (size_t)r->win.seats.cap * seat_doubles;
	r->mem = rw_alloc_zero((size_t)count * vec + mix + seats, sizeof(double));
	if (!r->mem)
		return RW_ERR_NOMEM;
	for (int i = 0; i < count; i++)
		*vecs[i] = r->mem + (size_t)i * vec + RW_BAND_PAD;
	if (r->nonlinear)
		rw_anderson_init(&r->mix, r->win.n, RW_SUPPORT_DEPTH, r->mem + (size_t)count * vec);
	r->seat = seats > 0 ? (rw_seat_state *)(r->mem + (size_t)count * vec + mix) : NULL;
	return RW_OK;
}

void rw_rail_state_free(rw_rail_state *r)
{
	rw_free(r->mem);
	r->mem = NULL;
	rw_window_free(&r->win);
}

/* The state of seat j of r from old's seats, from old's seat *from on
 * (both in order along the track; *from moves on with j): the same seat's
 * when old has one there (a sleeper, or a smeared seat on the same node),
 * else the smeared seats' field between the two around it, else at rest
 * under the rail. */
static void transfer_seat(rw_rail_state *r, int j, const rw_rail_state *old, int *from)
{
	const rw_seats *ns = &r->win.seats, *os = &old->win.seats;
	const double x = ns->seat[j].x, tol = 1e-9 * r->win.h;
	rw_seat_state *q = &r->seat[j];
	memset(q, 0, sizeof *q);
	int i = *from;
	while (i + 1 < os->count && os->seat[i + 1].x <= x + tol)
		i++;
	*from = i;
	if (i < os->count && os->discrete == ns->discrete) {
		const double xi = os->seat[i].x;
		if (fabs(xi - x) <= tol) {
			*q = old->seat[i];
			return;
		}
		if (!os->discrete && i + 1 < os->count && xi < x && os->seat[i + 1].x > x) {
			const double t = (x - xi) / (os->seat[i + 1].x - xi);
			const rw_seat_state *a = &old->seat[i], *b = &old->seat[i + 1];
			q->zs = a->zs + t * (b->zs - a->zs);
			q->vs = a->vs + t * (b->vs - a->vs);
			q->zb = a->zb + t * (b->zb - a->zb);
			q->vb = a->vb + t * (b->vb - a->vb);
			return;
		}
	}
	const rw_seat_coef *c = &ns->coef[ns->seat[j].coef];
	const double w = rw_seat_w(&ns->seat[j], r->u), v = rw_seat_w(&ns->seat[j], r->vel);
	q->zs = c->rs * w;
	q->vs = c->rs * v;
	q->zb = c->rb * w;
	q->vb = c->rb * v;
}

void rw_rail_state_transfer(rw_rail_state *r, const rw_rail_state *old)
{
	const rw_window *w = &r->win;
	for (int i = 0; i <= w->elems; i++) {
		const double x = rw_window_x0(w) + i * w->h;
		double wv[RW_EVAL_COUNT], vv[RW_EVAL_COUNT];
		if (!rw_window_interpolate(&old->win, old->u, x, wv) ||
		    !rw_window_interpolate(&old->win, old->vel, x, vv))
			continue;
		r->u[2 * i] = wv[RW_EVAL_W];
		r->u[2 * i + 1] = wv[RW_EVAL_PSI];
		r->vel[2 * i] = vv[RW_EVAL_W];
		r->vel[2 * i + 1] = vv[RW_EVAL_PSI];
	}
	const int n = w->n;
	r->u[n - 2] = r->u[n - 1] = r->vel[n - 2] = r->vel[n - 1] = 0.0;
	int from = 0;
	for (int j = 0; j < w->seats.count; j++)
		transfer_seat(r, j, old, &from);
}

/* The nodal forces of the loads with the leading wheel at x. */
static void wheel_forces(rw_rail_state *r, double x, rw_nodal *out)
{
	for (int j = 0; j < r->loads.wheel_count; j++) {
		r->load_x[j] = x + r->loads.wheels[j].offset;
		r->load_p[j] = r->loads.wheels[j].load;
	}
	rw_window_point_loads(&r->win, r->load_x, r->load_p, r->loads.wheel_count, out);
}

void rw_rail_state_begin(rw_rail_state *r)
{
	wheel_forces(r, r->x, &r->f0);
	if (r->nonlinear)
		rw_support_forces(&r->nl, &r->win, r->u, r->vel, r->qn);
}

rw_status rw_rail_state_set_dt(rw_rail_state *r, double dt)
{
	r->win.dt = dt;
	return rw_window_assemble(&r->win, false);
}

void rw_rail_state_set_loads(rw_rail_state *r, const double *p, double x)
{
	for (int j = 0; j < r->loads.wheel_count; j++)
		r->loads.wheels[j].load = p[j];
	wheel_forces(r, x, &r->f0);
}

void rw_rail_state_rest(rw_rail_state *r, const rw_nodal *f)
{
	const int n = r->win.n;
	memset(r->u - RW_BAND_PAD, 0, (size_t)(n + 2 * RW_BAND_PAD) * sizeof *r->u);
	memset(r->vel - RW_BAND_PAD, 0, (size_t)(n + 2 * RW_BAND_PAD) * sizeof *r->vel);
	for (int i = 0; i < f->count; i++)
		if (f->idx[i] < n - 2) /* the clamped front node */
			r->u[f->idx[i]] += f->val[i];
	rw_twisted_solve(&r->win.tw, r->u);
	if (r->seat)
		rw_seats_rest(&r->win.seats, r->u, r->seat);
}

rw_status rw_rail_state_statics(rw_rail_state *r)
{
	rw_nodal f;
	wheel_forces(r, r->x, &f);
	rw_rail_state_rest(r, &f);
	if (rw_rail_state_law_at_rest(r))
		return rw_rail_state_support_statics(r, &f);
	return RW_OK;
}

/* Drops the rearmost `stride` elements and adds as many ahead; the nodes
 * are points of the track, so the state just moves over by as many nodes,
 * and the seats' by the seats dropped. */
static rw_status shift(rw_rail_state *r)
{
	const int n = r->win.n, k = r->win.stride, dofs = 2 * k;
	/* a nonlinear support: the remainder's forces as the new window's
	 * elements give them, without the element dropped behind and with the
	 * last one's on its front node, free from now on (the new element
	 * ahead is at rest and adds nothing) */
	double back[4] = {0.0}, front[4] = {0.0};
	assert(!r->nonlinear || k == 1); /* a nonlinear support is the Winkler layer's */
	if (r->nonlinear) {
		rw_support_element_forces(&r->nl, &r->win, 0, r->u, r->vel, back);
		rw_support_element_forces(&r->nl, &r->win, r->win.elems - 1, r->u, r->vel, front);
	}
	memmove(r->u, r->u + dofs, (size_t)(n - dofs) * sizeof(double));
	memmove(r->vel, r->vel + dofs, (size_t)(n - dofs) * sizeof(double));
	memset(r->u + n - dofs, 0, (size_t)dofs * sizeof(double));
	memset(r->vel + n - dofs, 0, (size_t)dofs * sizeof(double));
	int kept = 0;
	for (int i = 0; i < r->f0.count; i++) {
		if (r->f0.idx[i] >= dofs) {
			r->f0.idx[kept] = r->f0.idx[i] - dofs;
			r->f0.val[kept] = r->f0.val[i];
			kept++;
		}
	}
	r->f0.count = kept;
	if (r->nonlinear) {
		double *q = r->qn, *old = r->qold;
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
	if (!r->seat)
		return rw_window_shift(&r->win);
	const int drop = rw_seats_behind(&r->win.seats, k), had = r->win.seats.count;
	rw_status st = rw_window_shift(&r->win);
	memmove(r->seat, r->seat + drop, (size_t)(had - drop) * sizeof *r->seat);
	for (int j = had - drop; j < r->win.seats.count; j++)
		memset(&r->seat[j], 0, sizeof r->seat[j]); /* at rest, as the rail ahead */
	return st;
}

rw_status rw_rail_state_advance(rw_rail_state *r, double x1, double v1)
{
	if (r->seat)
		rw_seats_after(&r->win.seats, r->u, r->seat, 2.0 / r->win.dt);
	r->t += r->win.dt;
	r->x = x1;
	r->v = v1;
	r->steps++;
	while (rw_window_due(&r->win, r->x)) {
		rw_status st = shift(r);
		if (st != RW_OK)
			return st;
	}
	return RW_OK;
}

rw_status rw_rail_state_step(rw_rail_state *r, int steps)
{
	const double dt = r->win.dt;
	rw_nodal f1;
	/* one loop, and in it the one call of the fused step, for the linear
	 * support and the nonlinear one: with a second call the compiler keeps
	 * the step out of line, a fifth slower (numeric/newmark.h) */
	for (int s = 0; s < steps; s++) {
		double x1, v1;
		rw_rail_state_kinematics(r, dt, &x1, &v1);
		wheel_forces(r, x1, &f1);
		if (r->nonlinear)
			rw_rail_state_support_predict(r, r->f);
		if (r->seat)
			rw_seats_before(&r->win.seats, r->u, r->seat, r->f);
		for (int i = 0; i < f1.count; i++)
			r->f[f1.idx[i]] += f1.val[i];
		for (int i = 0; i < r->f0.count; i++)
			r->f[r->f0.idx[i]] += r->f0.val[i];
		/* the factor's fields copied, so that the compiler knows no store
		 * of the step's changes them (else it reloads them in the loop:
		 * 0.6 % more instructions a step, callgrind) */
		const rw_twisted tw = r->win.tw;
		rw_twisted_newmark(&tw, r->win.krow, r->win.mrow, r->u, r->vel, r->f, r->y,
		                   2.0 / dt);
		if (r->nonlinear) {
			rw_status st = rw_rail_state_support_finish(r);
			if (st != RW_OK)
				return st;
		} else {
			for (int i = 0; i < f1.count; i++)
				r->f[f1.idx[i]] = 0.0;
			for (int i = 0; i < r->f0.count; i++)
				r->f[r->f0.idx[i]] = 0.0;
			if (r->seat)
				rw_seats_clear(&r->win.seats, r->f);
		}
		r->f0.count = f1.count;
		memcpy(r->f0.idx, f1.idx, (size_t)f1.count * sizeof f1.idx[0]);
		memcpy(r->f0.val, f1.val, (size_t)f1.count * sizeof f1.val[0]);
		rw_status st = rw_rail_state_advance(r, x1, v1);
		if (st != RW_OK)
			return st;
	}
	return RW_OK;
}

void rw_rail_state_step_free(rw_rail_state *r)
{
	for (int i = 0; i < r->f0.count; i++)
		r->f[r->f0.idx[i]] += r->f0.val[i];
	if (r->seat)
		rw_seats_before(&r->win.seats, r->u, r->seat, r->f);
	const rw_twisted tw = r->win.tw; /* (as in rw_rail_state_step) */
	rw_twisted_newmark(&tw, r->win.krow, r->win.mrow, r->u, r->vel, r->f, r->y,
	                   2.0 / r->win.dt);
	for (int i = 0; i < r->f0.count; i++)
		r->f[r->f0.idx[i]] = 0.0;
	if (r->seat)
		rw_seats_clear(&r->win.seats, r->f);
}

void rw_rail_state_apply(rw_rail_state *r, double *y)
{
	const double c2 = 2.0 / r->win.dt;
	rw_twisted_solve(&r->win.tw, y);
	for (int i = 0; i < r->win.n; i++) {
		r->u[i] += y[i];
		r->vel[i] += c2 * y[i];
		y[i] = 0.0;
	}
}

void rw_rail_state_solve(const rw_rail_state *r, double *y) { rw_twisted_solve(&r->win.tw, y); }

bool rw_rail_state_finite(const rw_rail_state *r)
{
	double sum = 0.0;
	for (int i = 0; i < r->win.n; i++)
		sum += r->u[i];
	return isfinite(sum);
}

double rw_rail_state_pad_force(const rw_rail_state *r, int j)
{
	return rw_seats_pad_force(&r->win.seats, j, r->seat, r->u, r->vel);
}

/* The seat (index) whose element holds x, first of them; -1 when none. */
static int seat_near(const rw_seats *s, const rw_window *w, double x)
{
	int lo = 0, hi = s->count; /* the first seat at or beyond x - h */
	while (lo < hi) {
		const int mid = (lo + hi) / 2;
		if (s->seat[mid].x < x - w->h)
			lo = mid + 1;
		else
			hi = mid;
	}
	return lo < s->count ? lo : -1;
}

/* A smeared support's pads' force per metre at x (seats on the nodes
 * around x, their states linear between them), N/m. */
static double smeared_reaction(const rw_rail_state *r, double x, const rw_point *p)
{
	const rw_window *w = &r->win;
	const rw_seats *s = &w->seats;
	int e;
	double t;
	if (!rw_window_locate(w, x, &e, &t) || e >= s->count)
		return 0.0;
	const rw_seat_state *a = &r->seat[e], *b = e + 1 < s->count ? &r->seat[e + 1] : a;
	const double zs = a->zs + t * (b->zs - a->zs), vs = a->vs + t * (b->vs - a->vs);
	double rate[RW_EVAL_COUNT];
	rw_window_interpolate(w, r->vel, x, rate);
	const rw_seat_coef *c = &s->coef[s->seat[e].coef];
	return (c->kp * (p->w - zs) + c->cp * (rate[RW_EVAL_W] - vs)) / w->track->def.sleeper_spacing;
}

void rw_rail_state_eval(const rw_rail_state *r, double x, rw_point *out)
{
	double lx[RW_MAX_WHEELS + 2], lp[RW_MAX_WHEELS + 2];
	int count = r->loads.wheel_count;
	for (int j = 0; j < count; j++) {
		lx[j] = r->x + r->loads.wheels[j].offset;
		lp[j] = r->loads.wheels[j].load;
	}
	const rw_seats *s = &r->win.seats;
	if (s->discrete && r->seat) {
		/* a sleeper inside x's element is a point load on it, the pad's:
		 * it is one of the two from x - h on (they are at least h apart) */
		const int j = seat_near(s, &r->win, x);
		for (int i = j; i >= 0 && i < s->count && i < j + 2; i++)
			if (s->seat[i].n[0] != 1.0) { /* on a node it is in the field */
				lx[count] = s->seat[i].x;
				lp[count++] = -rw_rail_state_pad_force(r, i);
			}
	}
	rw_window_eval(&r->win, r->u, lx, lp, count, x, out);
	if (r->seat && !s->discrete)
		out->reaction = smeared_reaction(r, x, out);
}
