/* The vehicle standing on an elastic rail: its static equilibrium with the
 * contact forces, through the rail's compliance at the wheels. */
#include "model/check.h"
#include "vehicle/statics.h"

#include "railwave/alloc.h"

#include "numeric/dense.h"
#include "numeric/newton.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct problem {
	const rw_vehicle *v;
	const rw_contact *law;
	const double *s, *slack;
	double scale; /* 1 / the mean static load */
} problem;

/* Unknowns z (n) then F (wheels): K z + B'F - G and F - law(z_w + free - S F). */
static double residual(const void *ctx, const double *x, double *res, double *jac)
{
	const problem *p = ctx;
	const rw_vehicle *v = p->v;
	const int n = v->n, nw = v->wheels, ld = n + nw;
	const double *f = x + n;
	if (jac)
		memset(jac, 0, (size_t)ld * (size_t)ld * sizeof *jac);
	for (int i = 0; i < n; i++) {
		double r = -v->gravity[i];
		for (int k = 0; k < n; k++)
			r += v->k[i * n + k] * x[k];
		res[i] = r;
		if (jac)
			memcpy(jac + i * ld, v->k + i * n, (size_t)n * sizeof *jac);
	}
	for (int j = 0; j < nw; j++) {
		const int wd = v->wheel_dof[j];
		res[wd] += f[j];
		double d = x[wd] + p->slack[j];
		for (int k = 0; k < nw; k++)
			d -= p->s[j * nw + k] * f[k];
		double slope;
		res[n + j] = f[j] - rw_contact_force(&p->law[j], d, &slope);
		if (jac) {
			jac[wd * ld + n + j] += 1.0;
			double *row = jac + (n + j) * ld;
			row[wd] -= slope;
			for (int k = 0; k < nw; k++)
				row[n + k] += slope * p->s[j * nw + k];
			row[n + j] += 1.0;
		}
	}
	double sum = 0.0;
	for (int i = 0; i < ld; i++)
		sum += (res[i] * p->scale) * (res[i] * p->scale);
	return sum;
}

rw_status rw_vehicle_equilibrium(const rw_vehicle *v, const rw_contact *law, const double *s,
                                 const double *slack, double *z, double *f)
{
	const int n = v->n, nw = v->wheels, ld = n + nw, nf = n - nw;
	double mean = 0.0;
	for (int j = 0; j < nw; j++)
		mean += v->static_load[j] / nw;
	double *mem = rw_alloc_zero((size_t)(ld * ld + 4 * ld), sizeof *mem);
	int *piv = rw_alloc_zero((size_t)ld, sizeof *piv);
	if (!mem || !piv) {
		rw_free(mem);
		rw_free(piv);
		return RW_ERR_NOMEM;
	}
	rw_newton nt = {.n = ld,
	                .nx = n,
	                .tol_x = RW_CONTACT_TOL * rw_hertz_compression(law[0].hertz, mean),
	                .tol_f = RW_CONTACT_TOL * mean,
	                .max_iter = 100,
	                .jac = mem,
	                .res = mem + ld * ld,
	                .step = mem + ld * ld + ld,
	                .trial = mem + ld * ld + 2 * ld,
	                .piv = piv};
	double *x = mem + ld * ld + 3 * ld;
	/* guess: the forces f, the wheels where they would press the rail by
	 * what Hertz needs for them, the sprung parts in equilibrium on them
	 * (the wheelsets are the last degrees of freedom; their K block alone
	 * is singular): every contact closed, so Newton starts with a tangent */
	for (int j = 0; j < nw; j++)
		x[n + j] = f[j];
	for (int j = 0; j < nw; j++) {
		double w = 0.0;
		for (int k = 0; k < nw; k++)
			w += s[j * nw + k] * x[n + k];
		x[v->wheel_dof[j]] = rw_hertz_compression(law[j].hertz, x[n + j]) + w - slack[j];
	}
	rw_status st = RW_OK;
	if (nf > 0) {
		double *a = nt.jac; /* scratch until Newton starts */
		for (int i = 0; i < nf; i++) {
			x[i] = v->gravity[i];
			for (int k = 0; k < nf; k++)
				a[i * nf + k] = v->k[i * n + k];
			for (int k = nf; k < n; k++)
				x[i] -= v->k[i * n + k] * x[k];
		}
		if (!rw_dense_lu(nf, a, piv))
			st = rw_range("the suspension's stiffness matrix is singular to working "
			              "precision (a spring far softer than the others?)");
		else
			rw_dense_lu_solve(nf, a, piv, x);
	}
	problem p = {v, law, s, slack, 1.0 / mean};
	if (st == RW_OK)
		st = rw_newton_solve(&nt, residual, &p, x, NULL);
	if (st == RW_OK) {
		memcpy(z, x, (size_t)n * sizeof *z);
		memcpy(f, x + n, (size_t)nw * sizeof *f);
	}
	rw_free(mem);
	rw_free(piv);
	return st;
}
