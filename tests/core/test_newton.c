/* Newton's method with a line search (numeric/newton.c) on problems with
 * known roots: the iterates of x^2 = 2 follow Newton's error recursion
 * e+ = e^2 / 2x exactly (quadratic convergence observed, not assumed); a
 * 2 x 2 system within the quadratic bound M/2 |J^-1| e^2 its second
 * derivatives set; a linear problem in one step and one check; the line
 * search bringing back a step that plain Newton would send away; and the
 * failures: no root, a singular Jacobian, a residual that is not finite. */
#include "testutil.h"

#include "numeric/newton.h"

#include <float.h>

#define MAX_LOG 64

/* A problem's iterates: the points where the Jacobian was asked for. */
typedef struct problem {
	int n;
	double *log; /* MAX_LOG x n */
	int *count;
} problem;

static void note(const problem *p, const double *x)
{
	if (*p->count < MAX_LOG)
		for (int i = 0; i < p->n; i++)
			p->log[*p->count * p->n + i] = x[i];
	(*p->count)++;
}

static double square_minus_two(const void *ctx, const double *x, double *res, double *jac)
{
	res[0] = x[0] * x[0] - 2.0;
	if (jac) {
		note(ctx, x);
		jac[0] = 2.0 * x[0];
	}
	return res[0] * res[0];
}

/* x^2 + y^2 = 4, x y = 1: the root in the first quadrant with x > y is
 * x = sqrt(2 + sqrt 3), y = sqrt(2 - sqrt 3). */
static double circle_hyperbola(const void *ctx, const double *x, double *res, double *jac)
{
	res[0] = x[0] * x[0] + x[1] * x[1] - 4.0;
	res[1] = x[0] * x[1] - 1.0;
	if (jac) {
		note(ctx, x);
		jac[0] = 2.0 * x[0], jac[1] = 2.0 * x[1];
		jac[2] = x[1], jac[3] = x[0];
	}
	return res[0] * res[0] + res[1] * res[1];
}

static double linear(const void *ctx, const double *x, double *res, double *jac)
{
	(void)ctx;
	res[0] = 3.0 * x[0] + x[1] - 5.0;
	res[1] = x[0] - 2.0 * x[1] + 3.0; /* root (1, 2) */
	if (jac)
		jac[0] = 3.0, jac[1] = 1.0, jac[2] = 1.0, jac[3] = -2.0;
	return res[0] * res[0] + res[1] * res[1];
}

static double arctangent(const void *ctx, const double *x, double *res, double *jac)
{
	res[0] = atan(x[0]);
	if (jac) {
		note(ctx, x);
		jac[0] = 1.0 / (1.0 + x[0] * x[0]);
	}
	return res[0] * res[0];
}

static double no_root(const void *ctx, const double *x, double *res, double *jac)
{
	(void)ctx;
	res[0] = x[0] * x[0] + 1.0;
	if (jac)
		jac[0] = 2.0 * x[0];
	return res[0] * res[0];
}

static double flat(const void *ctx, const double *x, double *res, double *jac)
{
	(void)ctx;
	res[0] = 1.0 + 0.0 * x[0];
	if (jac)
		jac[0] = 0.0;
	return res[0] * res[0];
}

static double blows_up(const void *ctx, const double *x, double *res, double *jac)
{
	(void)ctx;
	res[0] = x[0] > 1.0 ? HUGE_VAL : 1.0 / (1.0 - x[0]);
	if (jac)
		jac[0] = 1.0 / ((1.0 - x[0]) * (1.0 - x[0]));
	return res[0] * res[0];
}

/* The caller's scratch, for n up to 2. */
typedef struct scratch {
	double jac[4], res[2], step[2], trial[2];
	int piv[2];
} scratch;

static rw_newton problem_of(scratch *s, int n, double tol)
{
	rw_newton nt = {.n = n,
	                .nx = n,
	                .tol_x = tol,
	                .tol_f = tol,
	                .max_iter = 50,
	                .jac = s->jac,
	                .res = s->res,
	                .step = s->step,
	                .trial = s->trial,
	                .piv = s->piv};
	return nt;
}

/* From x = 3 the iterates of x^2 = 2 obey e(k+1) = e(k)^2 / (2 x(k))
 * (exact for this f: Newton's error recursion with f'' / 2f' = 1 / 2x),
 * each to the rounding of one iterate, 4 eps sqrt 2, while e is above the
 * square root of that rounding; it ends within its tolerance of sqrt 2
 * (the last step, within 1e-12, taken). */
static void x_squared_equals_two_converges_quadratically(void **state)
{
	(void)state;
	scratch s;
	double log[MAX_LOG];
	int count = 0;
	problem p = {1, log, &count};
	rw_newton nt = problem_of(&s, 1, 1e-12);
	double x = 3.0;
	int iters;
	assert_int_equal(rw_newton_solve(&nt, square_minus_two, &p, &x, &iters), RW_OK);
	assert_int_equal(iters, count);
	const double root = sqrt(2.0), round = 4.0 * DBL_EPSILON * root;
	int checked = 0;
	for (int k = 0; k + 1 < count; k++) {
		const double e = log[k] - root, next = log[k + 1] - root;
		if (fabs(e) < sqrt(round))
			break;
		print_message("iterate %d: error %.3e, next %.3e, e^2/2x %.3e\n", k, e, next,
		              e * e / (2.0 * log[k]));
		assert_close(next, e * e / (2.0 * log[k]), round);
		checked++;
	}
	assert_true(checked >= 3);
	assert_close(x, root, 1e-12);
}

/* The circle and the hyperbola from (2, 1): each error within Newton's
 * quadratic bound. The residuals are quadratic, so exactly e(k+1) =
 * J(x_k)^-1 f''[e, e] / 2, and in max norms f''[e, e] / 2 is at most
 * 2 e^2: e(k+1) <= 2 |J(x_k)^-1| e(k)^2, plus the rounding of an iterate;
 * and the root to the tolerance. */
static void a_two_by_two_system_stays_within_the_quadratic_bound(void **state)
{
	(void)state;
	scratch s;
	double log[2 * MAX_LOG];
	int count = 0;
	problem p = {2, log, &count};
	rw_newton nt = problem_of(&s, 2, 1e-13);
	double x[2] = {2.0, 1.0};
	assert_int_equal(rw_newton_solve(&nt, circle_hyperbola, &p, x, NULL), RW_OK);
	const double rx = sqrt(2.0 + sqrt(3.0)), ry = sqrt(2.0 - sqrt(3.0));
	int checked = 0;
	for (int k = 0; k + 1 < count; k++) {
		const double *a = log + 2 * k, *b = a + 2;
		const double e = fmax(fabs(a[0] - rx), fabs(a[1] - ry));
		const double next = fmax(fabs(b[0] - rx), fabs(b[1] - ry));
		if (e < 1e-7)
			break;
		/* |J^-1| in the max norm: J = [[2x, 2y], [y, x]], det 2 (x^2 - y^2) */
		const double det = 2.0 * (a[0] * a[0] - a[1] * a[1]);
		const double jinv =
		    fmax(fabs(a[0]) + 2.0 * fabs(a[1]), fabs(a[1]) + 2.0 * fabs(a[0])) / fabs(det);
		print_message("iterate %d: error %.3e, next %.3e, bound %.3e\n", k, e, next,
		              2.0 * jinv * e * e);
		assert_true(next <= 2.0 * jinv * e * e + 8.0 * DBL_EPSILON * rx);
		checked++;
	}
	assert_true(checked >= 2);
	assert_close(x[0], rx, 1e-13);
	assert_close(x[1], ry, 1e-13);
}

/* A linear problem: the first step is the solution, the second within
 * the tolerance: two iterations, the root to rounding. */
static void a_linear_problem_takes_one_step_and_one_check(void **state)
{
	(void)state;
	scratch s;
	rw_newton nt = problem_of(&s, 2, 1e-12);
	double x[2] = {10.0, -7.0};
	int iters;
	assert_int_equal(rw_newton_solve(&nt, linear, NULL, x, &iters), RW_OK);
	assert_int_equal(iters, 2);
	assert_close(x[0], 1.0, 8 * DBL_EPSILON);
	assert_close(x[1], 2.0, 8 * DBL_EPSILON);
}

/* atan x = 0 from x = 1.5: the plain Newton step lands at
 * x - (1 + x^2) atan x = -1.69, farther from the root than it started (and
 * on from there it diverges); the line search halves it until the merit
 * falls, and the iteration reaches the root. */
static void the_line_search_brings_back_a_step_that_overshoots(void **state)
{
	(void)state;
	const double x0 = 1.5, plain = x0 - (1.0 + x0 * x0) * atan(x0);
	assert_true(fabs(plain) > fabs(x0));
	scratch s;
	double log[MAX_LOG];
	int count = 0;
	problem p = {1, log, &count};
	rw_newton nt = problem_of(&s, 1, 1e-12);
	double x = x0;
	assert_int_equal(rw_newton_solve(&nt, arctangent, &p, &x, NULL), RW_OK);
	assert_true(count >= 2 && fabs(log[1]) < fabs(x0)); /* the damped step came closer */
	assert_close(x, 0.0, 1e-12);
}

/* No root, a singular Jacobian: not converged; a residual that is not
 * finite: said so. */
static void failures_are_reported(void **state)
{
	(void)state;
	scratch s;
	rw_newton nt = problem_of(&s, 1, 1e-12);
	double x = 0.5;
	assert_int_equal(rw_newton_solve(&nt, no_root, NULL, &x, NULL), RW_ERR_NOT_CONVERGED);
	x = 0.5;
	assert_int_equal(rw_newton_solve(&nt, flat, NULL, &x, NULL), RW_ERR_NOT_CONVERGED);
	x = 2.0;
	assert_int_equal(rw_newton_solve(&nt, blows_up, NULL, &x, NULL), RW_ERR_NONFINITE);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(x_squared_equals_two_converges_quadratically),
	    cmocka_unit_test(a_two_by_two_system_stays_within_the_quadratic_bound),
	    cmocka_unit_test(a_linear_problem_takes_one_step_and_one_check),
	    cmocka_unit_test(the_line_search_brings_back_a_step_that_overshoots),
	    cmocka_unit_test(failures_are_reported),
	};
	return cmocka_run_group_tests_name("Newton iteration", tests, NULL, NULL);
}
