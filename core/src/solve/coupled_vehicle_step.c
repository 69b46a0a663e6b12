/* The vehicle of masses and springs coupled to the rail's moving window.
 *
 * Both are advanced by the same Newmark average-acceleration step, so the
 * pair is one implicit system and keeps the scheme's unconditional
 * stability. In a step, everything but the contact forces F(n+1) is known:
 *   rail:    u' = u'0 + sum_k F_k A_r^-1 N_k       (u'0: the step with F(n) alone)
 *   vehicle: A_v dz = b - B' F - Q(z'(dz))          (Q: friction dampers)
 *   contact: F_j = law(z_w,j - w_j + r_j + eta_j),  w_j = N_j' u' + the clamped part
 * where A_r and A_v are the two systems' step matrices, N_k the shape of
 * wheel k's point load on its element and B picks the wheelsets' bounce.
 * The compliance of the rail at the wheels, N_j' A_r^-1 N_k, takes columns
 * of A_r^-1 at the few degrees of freedom the wheels stand on; they are
 * cached by local index (on uniform track the window's matrices are the
 * same after a shift) and computed again when the window is refactored.
 * Newton's method then solves the small system in (dz, F) together, the
 * friction dampers' smooth tanh included, and the rail takes the forces'
 * columns. Statics at the start are the same problem with K in place of
 * the step matrices.
 *
 * On a nonlinear support (beam/support_law.h) the rail's step carries the
 * remainder's nodal forces Q(n) + Q(n+1) as solve/fe.c's does, and the
 * step iterates: each iteration corrects the rail by A_r^-1 of the change
 * of Q, redoes the contact forces against the corrected free rail (the
 * compliance at the wheels is A_r's, which does not change) and gives the
 * rail the change of the forces, until an iteration changes no deflection
 * by more than RW_SUPPORT_TOL of the peak. Statics iterate Newton's method
 * on rail and vehicle together: the rail linearised at its last field
 * (the tangent factored, its compliance at the wheels and the free rail),
 * the vehicle and contacts solved exactly on it, the rail moved to the
 * linearised solution under the forces found.
 */
#include "railwave/railwave.h"

#include "model/check.h"

#include "solve/fe_solver.h"

#include "beam/support_law.h"
#include "beam/window.h"
#include "numeric/band.h"
#include "numeric/dense.h"
#include "numeric/element.h"
#include "numeric/newmark.h"
#include "numeric/newton.h"
#include "vehicle/contact.h"
#include "vehicle/multibody.h"
#include "vehicle/statics.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define NEWTON_MAX_ITER 60

/* A cached column of the rail's step matrix inverse, kept only where the
 * wheels can read it: ZONE entries around each wheel (its zone). */
typedef struct column {
	int dof;     /* local degree of freedom; -1: empty */
	long used;   /* for the least recently used slot */
	double *val; /* ZONE per wheel */
} column;

/* A wheel's zone: the degrees of freedom of the elements it can stand on
 * between two shifts of the window (and one more each side), fixed in the
 * window's coordinates since the window keeps the leading wheel within an
 * element of the same place. Elements E - 2 .. E + 2 of the element E it
 * stands on after a shift. */
#define ZONE 12

struct rw_coupled {
	rw_vehicle *veh;
	rw_coupling_def def; /* the profile arrays point at prof */
	double *prof;
	rw_irregularity *irr;
	int nv, nw;
	rw_contact law[RW_MAX_WHEELS];
	double mean_load; /* N, of the rigid-track statics: the scale of the tolerances */
	double mean_comp; /* m, its Hertz compression */
	double roll0;     /* m: the position where the wheels started rolling */

	/* vehicle: state and step matrix */
	double *mem;
	double *av;     /* nv x nv: K + 4/dt^2 M + 2/dt C */
	double *z, *zd; /* m, rad and their rates */
	double *dz;     /* the last step's increment: the next guess */
	double *b;      /* scratch: the vehicle's right-hand side */
	double *jac;    /* (nv + nw)^2 */
	double *res, *step, *trial, *unk;
	int *piv;
	double dt;     /* what av was built for */
	bool friction; /* a friction damper: the step solves the whole system */
	/* without friction the vehicle is eliminated: */
	double *av_lu; /* nv x nv, with av_piv */
	int *av_piv;
	double *hcol; /* nw columns of nv: A_v^-1 at each wheelset's bounce */
	double *h;    /* nw x nw: the vehicle's compliance at the wheels */
	double *t;    /* nw x nw scratch: rail and vehicle compliance */
	double *yv;   /* nv scratch: the vehicle's step under F(n) alone */

	/* contact */
	double force[RW_MAX_WHEELS];
	double static_load[RW_MAX_WHEELS];
	double comp[RW_MAX_WHEELS], rail_w[RW_MAX_WHEELS];
	double rail_irr[RW_MAX_WHEELS], wheel_irr[RW_MAX_WHEELS];
	double s[RW_MAX_WHEELS * RW_MAX_WHEELS]; /* the rail's compliance at the wheels, m/N */
	double w0[RW_MAX_WHEELS], irr_now[RW_MAX_WHEELS];
	double held[RW_MAX_WHEELS]; /* a step's forces the rail holds so far (nonlinear support) */
	double shape[RW_MAX_WHEELS][4];
	int first[RW_MAX_WHEELS]; /* the wheel's element's first degree of freedom */
	double at[RW_MAX_WHEELS]; /* m: where in that element it stands */

	/* the columns of A_r^-1 */
	int slots;
	column *cols;
	double *col_mem;
	int zone[RW_MAX_WHEELS]; /* the first degree of freedom of wheel j's zone */
	int *slot_of;            /* per local degree of freedom, or -1 */
	int slot_of_n;
	long version, tick;
	double *scratch; /* padded, the window's n */
};

/* ------------------------------------------------------------- Newton */

static double scaled_norm(const struct rw_coupled *cp, const double *res, int n)
{
	double sum = 0.0, scale = 1.0 / cp->mean_load;
	for (int i = 0; i < n; i++)
		sum += (res[i] * scale) * (res[i] * scale);
	return sum;
}

/* Newton's method on n unknowns (nx displacements, then forces) with cp's
 * scratch: no allocation in a step. Done when a full step changes no
 * displacement by more than RW_CONTACT_TOL of the mean static compression
 * and no force by more than that share of the mean static load. */
static rw_status newton(struct rw_coupled *cp, rw_newton_fn fn, const void *ctx, int n, int nx,
                        double *x)
{
	rw_newton nt = {.n = n,
	                .nx = nx,
	                .tol_x = RW_CONTACT_TOL * cp->mean_comp,
	                .tol_f = RW_CONTACT_TOL * cp->mean_load,
	                .max_iter = NEWTON_MAX_ITER,
	                .jac = cp->jac,
	                .res = cp->res,
	                .step = cp->step,
	                .trial = cp->trial,
	                .piv = cp->piv};
	return rw_newton_solve(&nt, fn, ctx, x, NULL);
}

/* The friction dampers' forces on the degrees of freedom at rates zd,
 * added into q; with jac, their derivative with respect to the increment
 * (c2 times that with respect to the rates) into the nv x nv block of a
 * matrix whose rows are `ld` long. */
static void friction(const rw_vehicle *v, const double *zd, double *q, double *jac, int ld,
                     double c2)
{
	for (int s = 0; s < v->spring_count; s++) {
		const rw_spring *sp = &v->springs[s];
		if (sp->friction <= 0.0)
			continue;
		double rate = 0.0;
		for (int a = 0; a < 3; a++)
			if (sp->dof[a] >= 0)
				rate += sp->coef[a] * zd[sp->dof[a]];
		double th = tanh(rate / RW_FRICTION_VREF);
		double slope = sp->friction * (1.0 - th * th) / RW_FRICTION_VREF * c2;
		for (int a = 0; a < 3; a++) {
			if (sp->dof[a] < 0)
				continue;
			q[sp->dof[a]] += sp->coef[a] * sp->friction * th;
			if (jac)
				for (int b = 0; b < 3; b++)
					if (sp->dof[b] >= 0)
						jac[sp->dof[a] * ld + sp->dof[b]] +=
						    sp->coef[a] * sp->coef[b] * slope;
		}
	}
}

/* The whole system, vehicle and contacts: the statics, and a step with
 * friction dampers. Unknowns x (nv: the increment dz, or z itself in
 * statics) and then F (nw). */
typedef struct system {
	const struct rw_coupled *cp;
	const double *a;    /* nv x nv */
	const double *b;    /* nv */
	const double *base; /* nv: z at the step's start; NULL in statics */
	double c2;          /* 2/dt; 0 in statics (no friction at rest) */
} whole;

static double system_residual(const void *ctx, const double *x, double *res, double *jac)
{
	const whole *p = ctx;
	const struct rw_coupled *cp = p->cp;
	const rw_vehicle *v = cp->veh;
	const int nv = cp->nv, nw = cp->nw, ld = nv + nw;
	const double *f = x + nv;
	if (jac)
		memset(jac, 0, (size_t)ld * (size_t)ld * sizeof *jac);
	for (int i = 0; i < nv; i++) {
		double r = -p->b[i];
		for (int k = 0; k < nv; k++)
			r += p->a[i * nv + k] * x[k];
		res[i] = r;
		if (jac)
			for (int k = 0; k < nv; k++)
				jac[i * ld + k] = p->a[i * nv + k];
	}
	if (p->c2 > 0.0) {
		double zd1[RW_MAX_VEHICLE_DOFS];
		for (int i = 0; i < nv; i++)
			zd1[i] = p->c2 * x[i] - cp->zd[i];
		friction(v, zd1, res, jac, ld, p->c2);
	}
	for (int j = 0; j < nw; j++) {
		const int wd = v->wheel_dof[j];
		res[wd] += f[j];
		if (jac)
			jac[wd * ld + nv + j] += 1.0;
		double d = x[wd] + (p->base ? p->base[wd] : 0.0) - cp->w0[j] + cp->irr_now[j];
		for (int k = 0; k < nw; k++)
			d -= cp->s[j * nw + k] * f[k];
		double slope, law = rw_contact_force(&cp->law[j], d, &slope);
		res[nv + j] = f[j] - law;
		if (jac) {
			double *row = jac + (nv + j) * ld;
			row[wd] -= slope;
			for (int k = 0; k < nw; k++)
				row[nv + k] += slope * cp->s[j * nw + k];
			row[nv + j] += 1.0;
		}
	}
	return scaled_norm(cp, res, ld);
}

/* A step without friction: the vehicle is linear and eliminated, so the
 * unknowns are the forces alone, delta = free - T F with T the rail's and
 * the vehicle's compliance at the wheels together. */
typedef struct contacts {
	const struct rw_coupled *cp;
	const double *free; /* nw, m */
	const double *t;    /* nw x nw, m/N */
} contacts;

static double contacts_residual(const void *ctx, const double *f, double *res, double *jac)
{
	const contacts *p = ctx;
	const struct rw_coupled *cp = p->cp;
	const int nw = cp->nw;
	for (int j = 0; j < nw; j++) {
		const double *tj = p->t + j * nw;
		double d = p->free[j];
		for (int k = 0; k < nw; k++)
			d -= tj[k] * f[k];
		double slope, law = rw_contact_force(&cp->law[j], d, &slope);
		res[j] = f[j] - law;
		if (jac) {
			for (int k = 0; k < nw; k++)
				jac[j * nw + k] = slope * tj[k];
			jac[j * nw + j] += 1.0;
		}
	}
	return scaled_norm(cp, res, nw);
}

/* ----------------------------------------------------- rail compliance */

static void invalidate_columns(struct rw_coupled *cp)
{
	for (int i = 0; i < cp->slots; i++)
		cp->cols[i].dof = -1;
	for (int i = 0; i < cp->slot_of_n; i++)
		cp->slot_of[i] = -1;
}

/* Column `dof` of the inverse of the factor in win, from the cache. */
static const column *get_column(struct rw_coupled *cp, const rw_window *win, int dof)
{
	if (cp->version != win->version) {
		invalidate_columns(cp);
		cp->version = win->version;
	}
	int s = cp->slot_of[dof];
	if (s >= 0) {
		cp->cols[s].used = ++cp->tick;
		return &cp->cols[s];
	}
	s = 0;
	for (int i = 1; i < cp->slots; i++)
		if (cp->cols[i].used < cp->cols[s].used)
			s = i;
	column *c = &cp->cols[s];
	if (c->dof >= 0)
		cp->slot_of[c->dof] = -1;
	const int n = win->n;
	double *x = cp->scratch;
	x[dof] = 1.0; /* the scratch is zero between uses */
	rw_twisted_solve(&win->tw, x);
	for (int j = 0; j < cp->nw; j++)
		for (int i = 0; i < ZONE; i++) {
			int at = cp->zone[j] + i;
			c->val[j * ZONE + i] = at >= 0 && at < n ? x[at] : 0.0;
		}
	memset(x, 0, (size_t)n * sizeof *x);
	c->dof = dof;
	c->used = ++cp->tick;
	cp->slot_of[dof] = s;
	return c;
}

/* The wheels' elements and shapes with the leading wheel at x; false when
 * a wheel is outside its zone (a step carried it over more than an
 * element: the step is too coarse for the speed). */
static bool locate_wheels(struct rw_coupled *cp, const rw_fe *fe, double x)
{
	const rw_window *w = &fe->win;
	for (int j = 0; j < cp->nw; j++) {
		int e;
		double s;
		if (!rw_window_locate(w, x + fe->loads.wheels[j].offset, &e, &s) ||
		    e >= w->elems - 1 || 2 * e < cp->zone[j] || 2 * e + 4 > cp->zone[j] + ZONE)
			return false;
		cp->first[j] = 2 * e;
		cp->at[j] = s * w->h;
		rw_element_shape(s, w->h, cp->shape[j]);
	}
	return true;
}

/* The deflection at wheel j under a unit load at wheel k inside their
 * element, clamped at its nodes (what rw_window_eval adds to the nodal
 * field for every load in the element); 0 when they stand in different
 * elements. */
static double clamped(const struct rw_coupled *cp, const rw_window *w, int j, int k)
{
	if (cp->first[j] != cp->first[k])
		return 0.0;
	double acc[4] = {0.0, 0.0, 0.0, 0.0};
	rw_element_clamped_load(w->track->def.rail.ei, w->h, cp->at[k], 1.0, cp->at[j], acc);
	return acc[0];
}

/* The irregularities under the wheels with the leading one at x. */
static void irregularities(struct rw_coupled *cp, const rw_fe *fe, double x)
{
	for (int j = 0; j < cp->nw; j++) {
		double xj = x + fe->loads.wheels[j].offset;
		cp->rail_irr[j] = cp->irr ? rw_irregularity_rail(cp->irr, xj) : 0.0;
		cp->wheel_irr[j] = cp->irr ? rw_irregularity_wheel(cp->irr, j, x - cp->roll0,
		                                                   cp->veh->wheel_radius)
		                           : 0.0;
		cp->irr_now[j] = cp->rail_irr[j] + cp->wheel_irr[j];
	}
}

static double shape_dot(const double n[4], const double *u, int first)
{
	return n[0] * u[first] + n[1] * u[first + 1] + n[2] * u[first + 2] + n[3] * u[first + 3];
}

/* After a solve: the forces into the loads (what evaluation, metrics and
 * snapshots read), what each contact is doing, and the nodal forces of
 * the step just taken. */
static void record(struct rw_coupled *cp, rw_fe *fe, const double *f, double x)
{
	const rw_vehicle *v = cp->veh;
	for (int j = 0; j < cp->nw; j++) {
		cp->force[j] = f[j];
		fe->loads.wheels[j].load = f[j];
		double d = cp->z[v->wheel_dof[j]] - cp->w0[j] + cp->irr_now[j];
		for (int k = 0; k < cp->nw; k++)
			d -= cp->s[j * cp->nw + k] * f[k];
		cp->comp[j] = d;
		cp->rail_w[j] = cp->z[v->wheel_dof[j]] + cp->irr_now[j] - d;
	}
	for (int j = 0; j < cp->nw; j++) {
		fe->load_x[j] = x + fe->loads.wheels[j].offset;
		fe->load_p[j] = f[j];
	}
	rw_window_point_loads(&fe->win, fe->load_x, fe->load_p, cp->nw, &fe->f0);
}

/* ------------------------------------------------------------ statics */

/* The rail's compliance at the wheels under the window's factor (K or the
 * static tangent): its inverse of each wheel's shape, read at the others'. */
static void static_compliance(struct rw_coupled *cp, rw_fe *fe)
{
	const int nw = cp->nw, n = fe->win.n;
	double *x = cp->scratch;
	for (int k = 0; k < nw; k++) {
		for (int a = 0; a < 4; a++)
			x[cp->first[k] + a] = cp->shape[k][a];
		rw_twisted_solve(&fe->win.tw, x);
		for (int j = 0; j < nw; j++)
			cp->s[j * nw + k] =
			    shape_dot(cp->shape[j], x, cp->first[j]) + clamped(cp, &fe->win, j, k);
		memset(x, 0, (size_t)n * sizeof *x);
	}
}

/* The vehicle's equilibrium on the rail as the compliance s and the free
 * rail w0 give it, from the forces in unk + nv (z then F into unk). */
static rw_status equilibrium(struct rw_coupled *cp)
{
	double slack[RW_MAX_WHEELS];
	for (int j = 0; j < cp->nw; j++)
		slack[j] = cp->irr_now[j] - cp->w0[j];
	return rw_vehicle_equilibrium(cp->veh, cp->law, cp->s, slack, cp->unk, cp->unk + cp->nv);
}

/* The statics on a nonlinear support, from the linear ones: Newton's
 * method on rail and vehicle together (see the head of the file). Each
 * iteration factors the tangent at the rail's field u, so the rail at the
 * wheels is w = N'(u + y0) + S_t F with y0 = K_t^-1 (-K u - Q(u)); the
 * vehicle and contacts are solved on that, then u += K_t^-1 (-K u - Q(u) +
 * N F), until that changes no deflection by more than RW_SUPPORT_TOL of
 * the peak. */
static rw_status support_statics(rw_fe *fe)
{
	struct rw_coupled *cp = fe->cp;
	rw_window *win = &fe->win;
	const int nv = cp->nv, nw = cp->nw, n = win->n;
	double *b0 = fe->g, *y = fe->y;
	for (int it = 1; it <= fe->nl_max_iter; it++) {
		rw_support_forces(&fe->nl, win, fe->u, NULL, fe->qn);
		rw_band_matvec(n, win->krow, fe->u, b0); /* -2 K u */
		for (int i = 0; i < n; i++)
			b0[i] = 0.5 * b0[i] - fe->qn[i];
		rw_status st = rw_window_factor_tangent(win, &fe->nl, fe->u);
		if (st != RW_OK)
			return st;
		static_compliance(cp, fe);
		memcpy(y, b0, (size_t)n * sizeof *y);
		rw_twisted_solve(&win->tw, y);
		for (int j = 0; j < nw; j++)
			cp->w0[j] = shape_dot(cp->shape[j], fe->u, cp->first[j]) +
			            shape_dot(cp->shape[j], y, cp->first[j]);
		/* the vehicle on the linearised rail, from the forces so far */
		if ((st = equilibrium(cp)) != RW_OK)
			return st;
		const double *f = cp->unk + nv;
		for (int k = 0; k < nw; k++)
			for (int a = 0; a < 4; a++)
				b0[cp->first[k] + a] += f[k] * cp->shape[k][a];
		rw_twisted_solve(&win->tw, b0);
		for (int i = 0; i < n; i++)
			fe->u[i] += b0[i];
		fe->nl_statics = it;
		if (rw_fe_peak_w(fe, b0) <= RW_SUPPORT_TOL * rw_fe_peak_w(fe, fe->u))
			return RW_OK;
	}
	return RW_ERR_NOT_CONVERGED;
}

rw_status rw_coupled_statics(rw_fe *fe)
{
	struct rw_coupled *cp = fe->cp;
	const rw_vehicle *v = cp->veh;
	const int nv = cp->nv, nw = cp->nw, n = fe->win.n;
	if (!locate_wheels(cp, fe, fe->x))
		return rw_range("a wheel at %g m lies outside the window's contact zone", fe->x);
	irregularities(cp, fe, fe->x);
	static_compliance(cp, fe);
	for (int k = 0; k < nw; k++)
		cp->w0[k] = 0.0;
	double f[RW_MAX_WHEELS], *z = cp->z;
	for (int j = 0; j < nw; j++)
		cp->unk[nv + j] = v->static_load[j];
	rw_status st = equilibrium(cp);
	if (st != RW_OK)
		return st;
	/* the rail under the forces found */
	memset(fe->u - RW_BAND_PAD, 0, (size_t)(n + 2 * RW_BAND_PAD) * sizeof *fe->u);
	memset(fe->vel - RW_BAND_PAD, 0, (size_t)(n + 2 * RW_BAND_PAD) * sizeof *fe->vel);
	for (int k = 0; k < nw; k++)
		for (int a = 0; a < 4; a++)
			fe->u[cp->first[k] + a] += cp->unk[nv + k] * cp->shape[k][a];
	rw_twisted_solve(&fe->win.tw, fe->u);
	if (fe->nl.law != RW_SUPPORT_LINEAR && (st = support_statics(fe)) != RW_OK)
		return st; /* (a friction alone does nothing at rest) */
	memcpy(z, cp->unk, (size_t)nv * sizeof *z);
	memcpy(f, cp->unk + nv, (size_t)nw * sizeof *f);
	memset(cp->zd, 0, (size_t)nv * sizeof *cp->zd);
	memset(cp->dz, 0, (size_t)nv * sizeof *cp->dz);
	for (int j = 0; j < nw; j++)
		cp->static_load[j] = f[j];
	record(cp, fe, f, fe->x);
	return RW_OK;
}

/* --------------------------------------------------------------- step */

/* The vehicle's step matrix for the window's dt. */
static rw_status step_matrix(struct rw_coupled *cp, double dt)
{
	const rw_vehicle *v = cp->veh;
	const int nv = cp->nv, nw = cp->nw;
	for (int i = 0; i < nv * nv; i++)
		cp->av[i] = v->k[i] + 2.0 / dt * v->c[i];
	for (int i = 0; i < nv; i++)
		cp->av[i * nv + i] += 4.0 / (dt * dt) * v->mass[i];
	memcpy(cp->av_lu, cp->av, (size_t)(nv * nv) * sizeof *cp->av);
	if (!rw_dense_lu(nv, cp->av_lu, cp->av_piv))
		return rw_range("the vehicle's step matrix is singular to working precision at "
		                "time step %g s",
		                dt);
	for (int k = 0; k < nw; k++) {
		double *col = cp->hcol + k * nv;
		memset(col, 0, (size_t)nv * sizeof *col);
		col[v->wheel_dof[k]] = 1.0;
		rw_dense_lu_solve(nv, cp->av_lu, cp->av_piv, col);
		for (int j = 0; j < nw; j++)
			cp->h[j * nw + k] = col[v->wheel_dof[j]];
	}
	cp->dt = dt;
	return RW_OK;
}

/* A step's vehicle and forces, friction dampers and all, from the last
 * increment found and the forces in f. */
static rw_status step_system(struct rw_coupled *cp, double *f, double c2)
{
	const int nv = cp->nv, nw = cp->nw;
	whole p = {.cp = cp, .a = cp->av, .b = cp->b, .base = cp->z, .c2 = c2};
	memcpy(cp->unk, cp->dz, (size_t)nv * sizeof *cp->dz);
	memcpy(cp->unk + nv, f, (size_t)nw * sizeof *f);
	rw_status st = newton(cp, system_residual, &p, nv + nw, nv, cp->unk);
	memcpy(cp->dz, cp->unk, (size_t)nv * sizeof *cp->dz);
	memcpy(f, cp->unk + nv, (size_t)nw * sizeof *f);
	return st;
}

/* The same without friction: the vehicle's step under F(n) alone, the
 * forces (from those in f) with the vehicle's compliance added to the
 * rail's, then the vehicle's increment under them. */
static rw_status step_contacts(struct rw_coupled *cp, double *f)
{
	const rw_vehicle *v = cp->veh;
	const int nv = cp->nv, nw = cp->nw;
	memcpy(cp->yv, cp->b, (size_t)nv * sizeof *cp->yv);
	rw_dense_lu_solve(nv, cp->av_lu, cp->av_piv, cp->yv);
	double free[RW_MAX_WHEELS];
	for (int j = 0; j < nw; j++) {
		const int wd = v->wheel_dof[j];
		free[j] = cp->z[wd] + cp->yv[wd] - cp->w0[j] + cp->irr_now[j];
	}
	for (int i = 0; i < nw * nw; i++)
		cp->t[i] = cp->s[i] + cp->h[i];
	contacts p = {.cp = cp, .free = free, .t = cp->t};
	rw_status st = newton(cp, contacts_residual, &p, nw, 0, f);
	if (st != RW_OK)
		return st;
	for (int i = 0; i < nv; i++) {
		double d = cp->yv[i];
		for (int k = 0; k < nw; k++)
			d -= f[k] * cp->hcol[k * nv + i];
		cp->dz[i] = d;
	}
	return RW_OK;
}

/* A nonlinear support's corrections in a step's iteration (see the head
 * of the file), *it of them so far: the first adds the remainder at n and
 * a guess of it at n + 1, which the fused step did not carry (so that the
 * linear step's loop is laid out as without them: one more solve a step),
 * the others are solve/fe.c's iterations. Each moves the free rail at the
 * wheels; it returns after one that moved it (*moved: the contacts are
 * solved again) or was within the tolerance (*done). f: the forces the
 * rail holds now. Out of line for the same reason. */
RW_NOINLINE static rw_status support_correct(struct rw_coupled *cp, rw_fe *fe, int *it,
                                             const double *f, bool *done, bool *moved)
{
	const int n = fe->win.n;
	double *y = fe->y;
	memcpy(cp->held, f, (size_t)cp->nw * sizeof *f);
	*done = *moved = false;
	while (!*done && !*moved) {
		const int i = (*it)++;
		if (i == 0) {
			const double c2 = 2.0 / fe->win.dt;
			rw_fe_support_predict(fe, y);
			rw_twisted_solve(&fe->win.tw, y);
			for (int k = 0; k < n; k++) {
				fe->u[k] += y[k];
				fe->vel[k] += c2 * y[k];
			}
		} else if (i > fe->nl_max_iter) {
			return RW_ERR_NOT_CONVERGED;
		} else if ((*done = rw_fe_support_iterate(fe, i - 1))) {
			rw_fe_support_count(fe, i);
		}
		for (int j = 0; j < cp->nw; j++) {
			const double dw = shape_dot(cp->shape[j], y, cp->first[j]);
			cp->w0[j] += dw;
			*moved = *moved || dw != 0.0;
		}
	}
	return RW_OK;
}

rw_status rw_coupled_step(rw_fe *fe, int steps)
{
	struct rw_coupled *cp = fe->cp;
	const rw_vehicle *v = cp->veh;
	const int nv = cp->nv, nw = cp->nw;
	const double dt = fe->win.dt, c2 = 2.0 / dt;
	if (cp->dt != dt) {
		rw_status st = step_matrix(cp, dt);
		if (st != RW_OK)
			return st;
	}
	double f[RW_MAX_WHEELS];
	const column *col[RW_MAX_WHEELS][4];
	for (int s = 0; s < steps; s++) {
		double x1, v1;
		rw_fe_kinematics(fe, dt, &x1, &v1);
		/* refused before anything moves: a step that carries the wheels
		 * over more than an element (faster than the window was made
		 * for), or out of their zones */
		if (x1 - fe->x > fe->win.h || !locate_wheels(cp, fe, x1))
			return RW_ERR_COARSE;
		/* the rail's step under F(n) alone */
		for (int i = 0; i < fe->f0.count; i++)
			fe->f[fe->f0.idx[i]] += fe->f0.val[i];
		rw_twisted_newmark(&fe->win.tw, fe->win.krow, fe->win.mrow, fe->u, fe->vel, fe->f,
		                   fe->y, c2);
		for (int i = 0; i < fe->f0.count; i++)
			fe->f[fe->f0.idx[i]] = 0.0;
		irregularities(cp, fe, x1);
		for (int k = 0; k < nw; k++)
			for (int b = 0; b < 4; b++)
				col[k][b] = get_column(cp, &fe->win, cp->first[k] + b);
		for (int j = 0; j < nw; j++) {
			cp->w0[j] = shape_dot(cp->shape[j], fe->u, cp->first[j]);
			for (int k = 0; k < nw; k++) {
				double g = 0.0;
				const int at = j * ZONE + cp->first[j] - cp->zone[j];
				for (int b = 0; b < 4; b++) {
					const double *c = col[k][b]->val + at;
					double cb = cp->shape[j][0] * c[0] +
					            cp->shape[j][1] * c[1] +
					            cp->shape[j][2] * c[2] + cp->shape[j][3] * c[3];
					g += cp->shape[k][b] * cb;
				}
				cp->s[j * nw + k] = g + clamped(cp, &fe->win, j, k);
			}
		}
		/* the vehicle's right-hand side: 2 G - B'F(n) - 2 K z + 4/dt M z' - Q(z') */
		for (int i = 0; i < nv; i++) {
			double r = 2.0 * v->gravity[i] + 2.0 * c2 * v->mass[i] * cp->zd[i];
			for (int k = 0; k < nv; k++)
				r -= 2.0 * v->k[i * nv + k] * cp->z[k];
			cp->b[i] = r;
		}
		for (int j = 0; j < nw; j++)
			cp->b[v->wheel_dof[j]] -= cp->force[j];
		double q[RW_MAX_VEHICLE_DOFS] = {0.0};
		friction(v, cp->zd, q, NULL, 0, 0.0);
		for (int i = 0; i < nv; i++)
			cp->b[i] -= q[i];
		memcpy(f, cp->force, (size_t)nw * sizeof *f);
		/* on a nonlinear support the forces and the rail are found again
		 * after each correction, and the rail takes the change of the
		 * forces (cp->held: what it holds so far, zero on a linear one) */
		bool done = !fe->nonlinear;
		rw_status st;
		int it = 0;
		for (;;) {
			st = cp->friction ? step_system(cp, f, c2) : step_contacts(cp, f);
			if (st != RW_OK)
				return st;
			/* the rail takes the forces (one solve: cheaper than adding the
			 * forces' columns, which reach a few tens of metres), the
			 * vehicle its increment */
			double *y = cp->scratch; /* zero outside this block */
			for (int k = 0; k < nw; k++)
				for (int b = 0; b < 4; b++)
					y[cp->first[k] + b] +=
					    (f[k] - cp->held[k]) * cp->shape[k][b];
			rw_twisted_solve(&fe->win.tw, y);
			for (int i = 0; i < fe->win.n; i++) {
				fe->u[i] += y[i];
				fe->vel[i] += c2 * y[i];
				y[i] = 0.0;
			}
			if (RW_LIKELY(done))
				break;
			bool moved;
			if ((st = support_correct(cp, fe, &it, f, &done, &moved)) != RW_OK)
				return st;
			if (!moved)
				break; /* done, and the contacts stand */
		}
		if (fe->nonlinear)
			memset(cp->held, 0, sizeof cp->held);
		for (int i = 0; i < nv; i++) {
			cp->zd[i] = c2 * cp->dz[i] - cp->zd[i];
			cp->z[i] += cp->dz[i];
		}
		record(cp, fe, f, x1);
		fe->t += dt;
		fe->x = x1;
		fe->v = v1;
		while (rw_window_due(&fe->win, fe->x)) {
			if ((st = rw_fe_shift(fe)) != RW_OK)
				return st;
		}
	}
	return RW_OK;
}

/* ------------------------------------------------------ create, attach */

static rw_status copy_profile(struct rw_coupled *cp)
{
	rw_irregularity_def *d = &cp->def.irregularity;
	if (d->profile_count <= 0) {
		d->profile_count = 0;
		d->profile_x = d->profile_z = NULL;
		return RW_OK;
	}
	if (!d->profile_x || !d->profile_z)
		return rw_range("measured profile of %d points without its points",
		                d->profile_count);
	const size_t n = (size_t)d->profile_count;
	cp->prof = rw_alloc_array(2 * n, sizeof *cp->prof);
	if (!cp->prof)
		return RW_ERR_NOMEM;
	memcpy(cp->prof, d->profile_x, n * sizeof *cp->prof);
	memcpy(cp->prof + n, d->profile_z, n * sizeof *cp->prof);
	d->profile_x = cp->prof;
	d->profile_z = cp->prof + n;
	return RW_OK;
}

rw_status rw_coupled_retrack(struct rw_coupled *cp, const rw_track *track, rw_irregularity **old)
{
	rw_irregularity *irr = NULL;
	if (rw_irregularity_any(&cp->def.irregularity)) {
		rw_status st =
		    rw_irregularity_create(&irr, &cp->def.irregularity, &track->def.joints);
		if (st != RW_OK)
			return st;
	}
	irr = rw_coupled_swap_irregularity(cp, irr);
	if (old)
		*old = irr;
	else
		rw_irregularity_destroy(irr);
	return RW_OK;
}

rw_irregularity *rw_coupled_swap_irregularity(struct rw_coupled *cp, rw_irregularity *irr)
{
	rw_irregularity *was = cp->irr;
	cp->irr = irr;
	return was;
}

rw_status rw_coupled_create(struct rw_coupled **out, const rw_vehicle_def *vdef,
                            const rw_coupling_def *cdef, const rw_track *track)
{
	*out = NULL;
	if (cdef->contact != RW_CONTACT_HERTZ && cdef->contact != RW_CONTACT_LINEAR)
		return rw_range("contact law %d: Hertz or linear", (int)cdef->contact);
	struct rw_coupled *cp = rw_alloc_zero(1, sizeof *cp);
	if (!cp)
		return RW_ERR_NOMEM;
	cp->def = *cdef;
	rw_status st = rw_vehicle_create(&cp->veh, vdef);
	if (st == RW_OK)
		st = copy_profile(cp);
	if (st == RW_OK)
		st = rw_coupled_retrack(cp, track, NULL);
	if (st != RW_OK) {
		rw_coupled_destroy(cp);
		return st;
	}
	const rw_vehicle *v = cp->veh;
	cp->nv = v->n;
	cp->nw = v->wheels;
	double sum = 0.0;
	for (int j = 0; j < cp->nw; j++) {
		cp->law[j] = rw_contact_make(cdef->contact, v->hertz, v->static_load[j]);
		sum += v->static_load[j];
	}
	cp->mean_load = sum / cp->nw;
	/* a flat on a wheel the vehicle has, shorter than its circumference */
	const rw_irregularity_def *ir = &cdef->irregularity;
	if (ir->flat_wheel >= cp->nw ||
	    (ir->flat_wheel >= 0 && !(ir->flat_length < 2.0 * M_PI * v->wheel_radius))) {
		rw_status why =
		    ir->flat_wheel >= cp->nw
		        ? rw_range("flat on wheel %d of a vehicle of %d", ir->flat_wheel + 1,
		                   cp->nw)
		        : rw_range("flat length %g m: shorter than the wheel's circumference %g m",
		                   ir->flat_length, 2.0 * M_PI * v->wheel_radius);
		rw_coupled_destroy(cp);
		return why;
	}
	cp->mean_comp = rw_hertz_compression(v->hertz, cp->mean_load);
	if (!(cp->mean_load > 0.0)) {
		rw_coupled_destroy(cp);
		return rw_range("the wheels' mean static load %g N: must be positive",
		                cp->mean_load);
	}
	const size_t nv = (size_t)cp->nv, nw = (size_t)cp->nw, ld = nv + nw;
	cp->mem = rw_alloc_zero(2 * nv * nv + 5 * nv + ld * ld + 4 * ld + nv * nw + 2 * nw * nw,
	                        sizeof(double));
	cp->piv = rw_alloc_zero(ld, sizeof *cp->piv);
	cp->av_piv = rw_alloc_zero(nv, sizeof *cp->av_piv);
	if (!cp->mem || !cp->piv || !cp->av_piv) {
		rw_coupled_destroy(cp);
		return RW_ERR_NOMEM;
	}
	double *p = cp->mem;
	cp->av = p, p += nv * nv;
	cp->z = p, p += nv;
	cp->zd = p, p += nv;
	cp->dz = p, p += nv;
	cp->b = p, p += nv;
	cp->jac = p, p += ld * ld;
	cp->res = p, p += ld;
	cp->step = p, p += ld;
	cp->trial = p, p += ld;
	cp->unk = p, p += ld;
	cp->av_lu = p, p += nv * nv;
	cp->hcol = p, p += nv * nw;
	cp->h = p, p += nw * nw;
	cp->t = p, p += nw * nw;
	cp->yv = p;
	for (int i = 0; i < v->spring_count; i++)
		cp->friction = cp->friction || v->springs[i].friction > 0.0;
	for (int j = 0; j < cp->nw; j++)
		cp->force[j] = cp->static_load[j] = v->static_load[j];
	*out = cp;
	return RW_OK;
}

static void free_columns(struct rw_coupled *cp)
{
	rw_free(cp->col_mem);
	rw_free(cp->cols);
	rw_free(cp->slot_of);
	rw_free(cp->scratch ? cp->scratch - RW_BAND_PAD : NULL);
	cp->cols = NULL;
	cp->col_mem = NULL;
	cp->slot_of = NULL;
	cp->scratch = NULL;
	cp->slots = cp->slot_of_n = 0;
}

rw_status rw_coupled_attach(struct rw_coupled *cp, const rw_window *win, const rw_loads *loads)
{
	/* all or nothing: a failure leaves cp attached as it was */
	const int n = win->n, slots = 6 * cp->nw + 8; /* two elements a wheel between shifts */
	column *cols = rw_alloc_zero((size_t)slots, sizeof *cols);
	double *col_mem = rw_alloc_array((size_t)slots * ZONE * (size_t)cp->nw, sizeof *col_mem);
	int *slot_of = rw_alloc_array((size_t)n, sizeof *slot_of);
	double *scratch = rw_alloc_zero((size_t)n + 2 * RW_BAND_PAD, sizeof *scratch);
	if (!cols || !col_mem || !slot_of || !scratch) {
		rw_free(cols);
		rw_free(col_mem);
		rw_free(slot_of);
		rw_free(scratch);
		return RW_ERR_NOMEM;
	}
	free_columns(cp);
	cp->slots = slots;
	cp->cols = cols;
	cp->col_mem = col_mem;
	cp->slot_of = slot_of;
	for (int i = 0; i < cp->slots; i++)
		cp->cols[i].val = cp->col_mem + (size_t)i * ZONE * (size_t)cp->nw;
	for (int j = 0; j < cp->nw; j++) {
		int e = (int)floor((win->lead_at + loads->wheels[j].offset) / win->h);
		cp->zone[j] = 2 * (e - 2);
	}
	cp->scratch = scratch + RW_BAND_PAD;
	cp->slot_of_n = n;
	invalidate_columns(cp);
	cp->version = win->version;
	cp->dt = 0.0; /* the step matrix is rebuilt for the window's dt */
	return RW_OK;
}

void rw_coupled_destroy(struct rw_coupled *cp)
{
	if (!cp)
		return;
	free_columns(cp);
	rw_irregularity_destroy(cp->irr);
	rw_vehicle_destroy(cp->veh);
	rw_free(cp->prof);
	rw_free(cp->mem);
	rw_free(cp->piv);
	rw_free(cp->av_piv);
	rw_free(cp);
}

/* The stiffest beam the track offers: it sets the highest P2 frequency. */
static rw_beam stiffest_beam(const rw_track_def *d)
{
	double k = d->random.enabled ? d->random.hi : d->modulus;
	for (int i = 0; i < d->segment_count && !d->random.enabled; i++)
		k = fmax(k, d->segments[i].modulus);
	if (d->joints.spacing > 0.0)
		k *= fmax(1.0, d->joints.bar);
	rw_beam b = {d->rail.ei, d->rail.mass + d->added_mass, k, d->damping};
	return b;
}

/* The largest step that resolves what excites the vehicle at speed vmax:
 * 20 steps a period of the wheelsets' P2 bounce on the stiffest track, of
 * each wheel harmonic, of the rail's wave and of the shortest random
 * wavelength; for an impact 1e-4 s and at most a twentieth of the time a
 * flat takes to pass; ten steps over a measured profile's shortest
 * interval. The rigid-track modes of the
 * wheelsets on the contact springs are not among them: on the rail they
 * become the P2 bounce, and the stiffer P1 of wheel and rail masses on the
 * contact spring matters only in an impact. */
double rw_coupled_dt_limit(struct rw_coupled *cp, const rw_track *track, double vmax)
{
	const rw_irregularity_def *d = &cp->def.irregularity;
	const rw_vehicle *v = cp->veh;
	const rw_beam stiff = stiffest_beam(&track->def);
	double top = 0.0; /* Hz */
	for (int j = 0; j < v->wheels; j++) {
		double k_contact = rw_hertz_linear_stiffness(v->hertz, v->static_load[j]);
		top = fmax(top, rw_p2_frequency(&stiff, v->mass[v->wheel_dof[j]], k_contact));
	}
	const double roll = vmax / (2.0 * M_PI * v->wheel_radius); /* Hz per order */
	for (int i = 0; i < d->harmonic_count; i++)
		top = fmax(top, d->harmonics[i].order * roll);
	if (d->rail_amplitude != 0.0 && d->rail_wavelength > 0.0)
		top = fmax(top, vmax / d->rail_wavelength);
	if (d->track_class > 0)
		top = fmax(top, vmax / RW_FRA_LAMBDA_MIN);
	double dt = 1.0 / (20.0 * top);
	if (d->flat_wheel >= 0 || d->joint_dip != 0.0)
		dt = fmin(dt, 1e-4);
	/* a flat's impact lasts the time the wheel takes to roll over it */
	if (d->flat_wheel >= 0 && vmax > 0.0)
		dt = fmin(dt, d->flat_length / (20.0 * vmax));
	/* a measured profile bends at every sample: ten steps over the
	 * shortest interval */
	for (int i = 1; i < d->profile_count && vmax > 0.0; i++)
		dt = fmin(dt, (d->profile_x[i] - d->profile_x[i - 1]) / (10.0 * vmax));
	return dt;
}

/* -------------------------------------------------------------- state */

const rw_vehicle *rw_coupled_vehicle(const struct rw_coupled *cp) { return cp->veh; }

void rw_coupled_wheel_state(const struct rw_coupled *cp, int j, rw_wheel_state *out)
{
	out->force = cp->force[j];
	out->compression = cp->comp[j];
	out->wheel_z = cp->z[cp->veh->wheel_dof[j]];
	out->rail_w = cp->rail_w[j];
	out->rail_irregularity = cp->rail_irr[j];
	out->wheel_irregularity = cp->wheel_irr[j];
	out->static_load = cp->static_load[j];
}

int rw_coupled_state(const struct rw_coupled *cp, double *z, double *zd, int cap)
{
	for (int i = 0; i < cp->nv && i < cap; i++) {
		if (z)
			z[i] = cp->z[i];
		if (zd)
			zd[i] = cp->zd[i];
	}
	return cp->nv;
}

void rw_coupled_set_roll(struct rw_coupled *cp, double x) { cp->roll0 = x; }

rw_irregularity *rw_coupled_irregularity(const struct rw_coupled *cp) { return cp->irr; }

/* The s the wheel irregularities are evaluated at (see irregularities). */
double rw_coupled_rolled(const struct rw_coupled *cp, double x) { return x - cp->roll0; }
