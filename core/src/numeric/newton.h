/* Newton's method on a small dense system, internal to the core: the
 * contact forces of a coupled step, the statics of vehicle and rail, the
 * steady state of a vehicle on uniform track. */
#ifndef RW_NUMERIC_NEWTON_H
#define RW_NUMERIC_NEWTON_H

#include "railwave/status.h"

/* The residual of the unknowns x into res and, with jac not NULL, its
 * Jacobian (n x n, row-major); returns the merit, a scaled sum of squares
 * of res that a step must decrease. */
typedef double (*rw_newton_fn)(const void *ctx, const double *x, double *res, double *jac);

/* The problem's size, tolerances and scratch (the caller's: no
 * allocation). Unknowns 0..nx-1 are displacements (tolerance tol_x), the
 * rest forces (tol_f). */
typedef struct rw_newton {
	int n, nx;
	double tol_x, tol_f;
	int max_iter; /* iterations before RW_ERR_NOT_CONVERGED */
	double *jac;  /* n x n */
	double *res;  /* n each: */
	double *step;
	double *trial;
	int *piv; /* n */
} rw_newton;

/* Solves from the guess in x (overwritten by the solution) with a
 * backtracking line search on the merit; done when a full step changes
 * every unknown by less than its tolerance (that last step is taken).
 * RW_ERR_NOT_CONVERGED when it does not within max_iter, or the Jacobian
 * is singular; RW_ERR_NONFINITE when the residual is. *iters (when not
 * NULL): the iterations it ran (each factors the Jacobian once), the last,
 * whose step was within the tolerance, included: 1 when the guess was the
 * solution. */
rw_status rw_newton_solve(const rw_newton *nt, rw_newton_fn fn, const void *ctx, double *x,
                          int *iters);

#endif
