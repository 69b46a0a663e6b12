/* Newton's method with backtracking on a small dense system. */
#include "numeric/newton.h"

#include "numeric/dense.h"

#include <math.h>
#include <stdbool.h>
#include <string.h>

#define NEWTON_MAX_HALVE 30

rw_status rw_newton_solve(const rw_newton *nt, rw_newton_fn fn, const void *ctx, double *x,
                          int *iters)
{
	const int n = nt->n;
	double *trial = nt->trial, *step = nt->step;
	double merit = fn(ctx, x, nt->res, nt->jac);
	int unused;
	if (!iters)
		iters = &unused;
	*iters = 0;
	for (int it = 0; it < nt->max_iter; it++) {
		*iters = it + 1;
		if (!isfinite(merit))
			return RW_ERR_NONFINITE;
		if (!rw_dense_lu(n, nt->jac, nt->piv))
			return RW_ERR_NOT_CONVERGED;
		for (int i = 0; i < n; i++)
			step[i] = -nt->res[i];
		rw_dense_lu_solve(n, nt->jac, nt->piv, step);
		bool small = true;
		for (int i = 0; i < n; i++)
			small = small && fabs(step[i]) <= (i < nt->nx ? nt->tol_x : nt->tol_f);
		if (small) { /* what is left is below the tolerance */
			for (int i = 0; i < n; i++)
				x[i] += step[i];
			return RW_OK;
		}
		double t = 1.0, next = merit;
		for (int h = 0; h <= NEWTON_MAX_HALVE; h++, t *= 0.5) {
			for (int i = 0; i < n; i++)
				trial[i] = x[i] + t * step[i];
			next = fn(ctx, trial, nt->res, NULL);
			if (next <= (1.0 - 1e-4 * t) * merit || next == 0.0)
				break;
		}
		memcpy(x, trial, (size_t)n * sizeof *x);
		merit = fn(ctx, x, nt->res, nt->jac);
	}
	return RW_ERR_NOT_CONVERGED;
}
