/* The coupled vehicle's time step (solve/coupled_vehicle.h): the rail's
 * step under the last forces, the contact forces by Newton's method on
 * the vehicle and the rail's compliance at the wheels (columns of the step
 * matrix's inverse, cached), the rail given the forces, and on a
 * nonlinear support the corrections until neither moves. The equations:
 * solve/README.md. */
#include "solve/coupled_vehicle.h"

#include "model/check.h"

#include "beam/window.h"
#include "numeric/dense.h"
#include "numeric/newton.h"
#include "solve/rail_state.h"
#include "vehicle/contact.h"
#include "vehicle/multibody.h"

#include <math.h>
#include <string.h>

/* ------------------------------------------------------------- Newton */

static double scaled_norm(const rw_coupled_vehicle *cp, const double *res, int n)
{
	double sum = 0.0, scale = 1.0 / cp->mean_load;
	for (int i = 0; i < n; i++)
		sum += (res[i] * scale) * (res[i] * scale);
	return sum;
}

/* Newton's method (numeric/newton.c) on nt's problem, counted. */
static rw_status solve_counted(rw_coupled_vehicle *cp, const rw_newton *nt, rw_newton_fn fn,
                               const void *ctx, double *x)
{
	int iters;
	rw_status st = rw_newton_solve(nt, fn, ctx, x, &iters);
	cp->contact_solves++;
	cp->contact_iters += iters;
	if (iters > cp->contact_most)
		cp->contact_most = iters;
	return st;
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

/* The whole system of a step with friction dampers, vehicle and contacts:
 * unknowns x (nv: the increment dz) and then F (nw). */
typedef struct whole {
	const rw_coupled_vehicle *cp;
	const double *a;    /* nv x nv */
	const double *b;    /* nv */
	const double *base; /* nv: z at the step's start */
	double c2;          /* 2/dt */
} whole;

static double system_residual(const void *ctx, const double *x, double *res, double *jac)
{
	const whole *p = ctx;
	const rw_coupled_vehicle *cp = p->cp;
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
	const rw_coupled_vehicle *cp;
	const double *free; /* nw, m */
	const double *t;    /* nw x nw, m/N */
} contacts;

static double contacts_residual(const void *ctx, const double *f, double *res, double *jac)
{
	const contacts *p = ctx;
	const rw_coupled_vehicle *cp = p->cp;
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

static void invalidate_columns(rw_coupled_vehicle *cp)
{
	for (int i = 0; i < cp->slots; i++)
		cp->cols[i].dof = -1;
	for (int i = 0; i < cp->slot_of_n; i++)
		cp->slot_of[i] = -1;
}

/* Column `dof` of the inverse of the rail's step matrix, from the cache. */
static const rw_column *get_column(rw_coupled_vehicle *cp, const rw_rail_state *rail, int dof)
{
	const rw_window *win = rw_rail_state_window(rail);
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
	rw_column *c = &cp->cols[s];
	if (c->dof >= 0)
		cp->slot_of[c->dof] = -1;
	const int n = win->n, zone = cp->zone_len;
	double *x = cp->scratch;
	x[dof] = 1.0; /* the scratch is zero between uses */
	rw_rail_state_solve(rail, x);
	for (int j = 0; j < cp->nw; j++)
		for (int i = 0; i < zone; i++) {
			int at = cp->zone[j] + i;
			c->val[j * zone + i] = at >= 0 && at < n ? x[at] : 0.0;
		}
	memset(x, 0, (size_t)n * sizeof *x);
	c->dof = dof;
	c->used = ++cp->tick;
	cp->slot_of[dof] = s;
	return c;
}

/* The rail's compliance at the wheels where they stand now, from the
 * columns of its step matrix's inverse. */
static void step_compliance(rw_coupled_vehicle *cp, const rw_rail_state *rail)
{
	const int nw = cp->nw, zone = cp->zone_len;
	const double *u = rw_rail_state_field(rail);
	const rw_column *col[RW_MAX_WHEELS][4];
	for (int k = 0; k < nw; k++)
		for (int b = 0; b < 4; b++)
			col[k][b] = get_column(cp, rail, cp->first[k] + b);
	for (int j = 0; j < nw; j++) {
		cp->w0[j] = rw_shape_dot(cp->shape[j], u, cp->first[j]);
		for (int k = 0; k < nw; k++) {
			double g = 0.0;
			const int at = j * zone + cp->first[j] - cp->zone[j];
			for (int b = 0; b < 4; b++) {
				const double *c = col[k][b]->val + at;
				double cb = cp->shape[j][0] * c[0] + cp->shape[j][1] * c[1] +
				            cp->shape[j][2] * c[2] + cp->shape[j][3] * c[3];
				g += cp->shape[k][b] * cb;
			}
			cp->s[j * nw + k] =
			    g + rw_coupled_clamped(cp, rw_rail_state_window(rail), j, k);
		}
	}
}

/* --------------------------------------------------------------- step */

/* The vehicle's step matrix for the window's dt. */
static rw_status step_matrix(rw_coupled_vehicle *cp, double dt)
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
static rw_status step_system(rw_coupled_vehicle *cp, double *f, double c2)
{
	const int nv = cp->nv, nw = cp->nw;
	whole p = {.cp = cp, .a = cp->av, .b = cp->b, .base = cp->z, .c2 = c2};
	memcpy(cp->unk, cp->dz, (size_t)nv * sizeof *cp->dz);
	memcpy(cp->unk + nv, f, (size_t)nw * sizeof *f);
	rw_status st = solve_counted(cp, &cp->nt_system, system_residual, &p, cp->unk);
	memcpy(cp->dz, cp->unk, (size_t)nv * sizeof *cp->dz);
	memcpy(f, cp->unk + nv, (size_t)nw * sizeof *f);
	return st;
}

/* The same without friction: the vehicle's step under F(n) alone, the
 * forces (from those in f) with the vehicle's compliance added to the
 * rail's, then the vehicle's increment under them. */
static rw_status step_contacts(rw_coupled_vehicle *cp, double *f)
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
	rw_status st = solve_counted(cp, &cp->nt_contacts, contacts_residual, &p, f);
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

/* The vehicle's right-hand side of a step: 2 G - B'F(n) - 2 K z + 4/dt M
 * z' - Q(z'). */
static void vehicle_rhs(rw_coupled_vehicle *cp, double c2)
{
	const rw_vehicle *v = cp->veh;
	const int nv = cp->nv, nw = cp->nw;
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
}

/* A nonlinear support's corrections in a step's iteration, *it of them so
 * far: the first adds the remainder at n and a guess of it at n + 1,
 * which the rail's step did not carry (so that the linear step's loop is
 * laid out as without them: one more solve a step), the others are the
 * rail's iterations (solve/rail_support.c). Each moves the free rail at
 * the wheels; it returns after one that moved it (*moved: the contacts
 * are solved again) or was within the tolerance (*done). f: the forces
 * the rail holds now. Out of line for the same reason. */
RW_NOINLINE static rw_status support_correct(rw_coupled_vehicle *cp, rw_rail_state *rail, int *it,
                                             const double *f, bool *done, bool *moved)
{
	memcpy(cp->held, f, (size_t)cp->nw * sizeof *f);
	*done = *moved = false;
	while (!*done && !*moved) {
		const int i = (*it)++;
		const double *y = rw_rail_state_change(rail);
		if (i == 0) {
			y = rw_rail_state_support_begin(rail);
		} else if (i > rw_rail_state_max_iter(rail)) {
			return RW_ERR_NOT_CONVERGED;
		} else if ((*done = rw_rail_state_support_iterate(rail, i - 1))) {
			rw_rail_state_support_count(rail, i);
		}
		for (int j = 0; j < cp->nw; j++) {
			const double dw = rw_shape_dot(cp->shape[j], y, cp->first[j]);
			cp->w0[j] += dw;
			*moved = *moved || dw != 0.0;
		}
	}
	return RW_OK;
}

rw_status rw_coupled_step(rw_load_model *m, rw_rail_state *rail, int steps)
{
	rw_coupled_vehicle *cp = (rw_coupled_vehicle *)m;
	const rw_window *win = rw_rail_state_window(rail);
	const int nv = cp->nv, nw = cp->nw;
	const double dt = win->dt, c2 = 2.0 / dt;
	if (cp->dt != dt) {
		rw_status st = step_matrix(cp, dt);
		if (st != RW_OK)
			return st;
	}
	double f[RW_MAX_WHEELS];
	for (int s = 0; s < steps; s++) {
		double x1, v1;
		rw_rail_state_kinematics(rail, dt, &x1, &v1);
		/* refused before anything moves: a step that carries the wheels
		 * over more than an element (faster than the window was made
		 * for), or out of their zones */
		if (x1 - rw_rail_state_position(rail) > win->h ||
		    !rw_coupled_locate_wheels(cp, rail, x1))
			return RW_ERR_COARSE;
		rw_rail_state_step_free(rail);
		rw_coupled_irregularities(cp, rail, x1);
		step_compliance(cp, rail);
		vehicle_rhs(cp, c2);
		memcpy(f, cp->force, (size_t)nw * sizeof *f);
		/* on a nonlinear support the forces and the rail are found again
		 * after each correction, and the rail takes the change of the
		 * forces (cp->held: what it holds so far, zero on a linear one) */
		bool done = !rw_rail_state_nonlinear(rail);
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
			rw_rail_state_apply(rail, y);
			if (RW_LIKELY(done))
				break;
			bool moved;
			if ((st = support_correct(cp, rail, &it, f, &done, &moved)) != RW_OK)
				return st;
			if (!moved)
				break; /* done, and the contacts stand */
		}
		if (rw_rail_state_nonlinear(rail))
			memset(cp->held, 0, sizeof cp->held);
		for (int i = 0; i < nv; i++) {
			cp->zd[i] = c2 * cp->dz[i] - cp->zd[i];
			cp->z[i] += cp->dz[i];
		}
		rw_coupled_record(cp, rail, f, x1);
		if ((st = rw_rail_state_advance(rail, x1, v1)) != RW_OK)
			return st;
	}
	return RW_OK;
}
