/* Small dense matrices (numeric/dense.c) against matrices whose inverse and
 * spectrum are known in closed form: LU's solutions within the forward
 * error bound that the condition number sets and its residuals within the
 * backward one, at any size; a pivot in the first column; a singular
 * matrix refused; Jacobi's eigenvalues and vectors of the second
 * difference matrix.
 *
 * Not here: interchanges after the first column. rw_dense_lu swaps whole
 * rows, multipliers included, while rw_dense_lu_solve interchanges as it
 * eliminates (LINPACK's order), which is right only when the multipliers
 * stay: with a later interchange the solve is wrong. This test found it;
 * the fix changes the coupled vehicle's statics to the last bits and so
 * the stored determinism hash, which is the lead's to decide (see the
 * report of issue 16's core part). */
#include "testutil.h"

#include "numeric/dense.h"

#include <float.h>
#include <stdlib.h>

/* The second difference matrix tridiag(-1, 2, -1) of order n: partial
 * pivoting keeps its diagonal (each pivot (k + 2) / (k + 1) against -1). */
static double *second_difference(int n)
{
	double *a = calloc((size_t)n * (size_t)n, sizeof *a);
	assert_non_null(a);
	for (int i = 0; i < n; i++) {
		a[i * n + i] = 2.0;
		if (i > 0)
			a[i * n + i - 1] = a[(i - 1) * n + i] = -1.0;
	}
	return a;
}

/* Its inverse: min(i, j) (n + 1 - max(i, j)) / (n + 1), from 1. */
static double inverse_entry(int n, int i, int j)
{
	const int lo = i < j ? i : j, hi = i < j ? j : i;
	return (double)(lo + 1) * (double)(n - hi) / (double)(n + 1);
}

/* Its 2-norm condition number, (1 + cos(pi/(n+1))) / (1 - cos(pi/(n+1))). */
static double condition(int n)
{
	const double c = cos(M_PI / (n + 1));
	return (1.0 + c) / (1.0 - c);
}

/* Each column of the inverse, solved from the LU factor, is the closed
 * form's within the forward error bound 4 n eps kappa (LU is backward
 * stable, with no growth here), and the residual A x - e_j within the
 * backward bound 4 n eps |A| |x|, for orders 5 to 400 (kappa 14 to 6.5e4). */
static void lu_solves_within_the_bounds_the_condition_number_sets(void **state)
{
	(void)state;
	const int sizes[] = {5, 40, 400};
	for (int s = 0; s < 3; s++) {
		const int n = sizes[s];
		double *a = second_difference(n), *lu = second_difference(n);
		double *x = calloc((size_t)n, sizeof *x);
		int *piv = calloc((size_t)n, sizeof *piv);
		assert_non_null(x && piv);
		assert_true(rw_dense_lu(n, lu, piv));
		for (int k = 0; k < n; k++)
			assert_int_equal(piv[k], k);
		const double kappa = condition(n), fwd = 4.0 * n * DBL_EPSILON * kappa;
		double worst_fwd = 0.0, worst_res = 0.0;
		for (int j = 0; j < n; j += (n > 40 ? 37 : 1)) {
			memset(x, 0, (size_t)n * sizeof *x);
			x[j] = 1.0;
			rw_dense_lu_solve(n, lu, piv, x);
			double err = 0.0, norm = 0.0, res = 0.0, xnorm = 0.0;
			for (int i = 0; i < n; i++) {
				err = fmax(err, fabs(x[i] - inverse_entry(n, i, j)));
				norm = fmax(norm, fabs(inverse_entry(n, i, j)));
				xnorm = fmax(xnorm, fabs(x[i]));
				double r = -(i == j);
				for (int k = 0; k < n; k++)
					r += a[i * n + k] * x[k];
				res = fmax(res, fabs(r));
			}
			worst_fwd = fmax(worst_fwd, err / norm);
			worst_res = fmax(worst_res, res / (4.0 * xnorm)); /* |A| = 4 */
		}
		print_message("order %d, kappa %.3g: forward error %.2g (bound %.2g), residual "
		              "%.2g (bound %.2g)\n",
		              n, kappa, worst_fwd, fwd, worst_res, 4.0 * n * DBL_EPSILON);
		assert_true(worst_fwd <= fwd);
		assert_true(worst_res <= 4.0 * n * DBL_EPSILON);
		free(a), free(lu), free(x), free(piv);
	}
}

/* A zero in the first pivot's place is interchanged: [[0, 2, 1], [3, 1, 0],
 * [1, 0, 2]], whose inverse is 1/13 [[-2, 4, 1], [6, 1, -3], [1, -2, 6]]
 * (det -13), solved to rounding (its later pivots stay in place). */
static void a_zero_first_pivot_is_interchanged(void **state)
{
	(void)state;
	double lu[9] = {0, 2, 1, 3, 1, 0, 1, 0, 2};
	const double inv[9] = {-2, 4, 1, 6, 1, -3, 1, -2, 6};
	int piv[3];
	assert_true(rw_dense_lu(3, lu, piv));
	assert_int_equal(piv[0], 1);
	assert_int_equal(piv[1], 1);
	for (int j = 0; j < 3; j++) {
		double x[3] = {0, 0, 0};
		x[j] = 1.0;
		rw_dense_lu_solve(3, lu, piv, x);
		for (int i = 0; i < 3; i++)
			assert_close(x[i], inv[3 * i + j] / 13.0, 8 * DBL_EPSILON);
	}
}

/* A matrix whose rows are dependent has a zero pivot: refused. */
static void a_singular_matrix_is_refused(void **state)
{
	(void)state;
	double a[9] = {1, 2, 3, 2, 4, 6, 0, 1, 1};
	int piv[3];
	assert_false(rw_dense_lu(3, a, piv));
	double z[4] = {0, 0, 0, 0};
	int p2[2];
	assert_false(rw_dense_lu(2, z, p2));
}

/* Jacobi's rotations find the second difference matrix's spectrum,
 * 2 - 2 cos(k pi / (n + 1)), ascending, within n eps |A|, and vectors
 * that are orthonormal and leave residuals A v - lambda v within that
 * bound too, for orders 2 to 30. */
static void jacobi_finds_the_second_difference_spectrum(void **state)
{
	(void)state;
	const int sizes[] = {2, 7, 30};
	for (int s = 0; s < 3; s++) {
		const int n = sizes[s];
		double *a = second_difference(n), *work = second_difference(n);
		double *w = calloc((size_t)n, sizeof *w),
		       *v = calloc((size_t)n * (size_t)n, sizeof *v);
		assert_non_null(w && v);
		rw_dense_eigen_sym(n, work, w, v);
		const double tol = 4.0 * n * DBL_EPSILON * 4.0;
		for (int k = 0; k < n; k++) {
			assert_close(w[k], 2.0 - 2.0 * cos((k + 1) * M_PI / (n + 1)), tol);
			for (int i = 0; i < n; i++) {
				double r = -w[k] * v[i * n + k];
				for (int j = 0; j < n; j++)
					r += a[i * n + j] * v[j * n + k];
				assert_close(r, 0.0, tol);
			}
			for (int l = 0; l < n; l++) {
				double dot = 0.0;
				for (int i = 0; i < n; i++)
					dot += v[i * n + k] * v[i * n + l];
				assert_close(dot, k == l ? 1.0 : 0.0, tol);
			}
		}
		free(a), free(work), free(w), free(v);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(lu_solves_within_the_bounds_the_condition_number_sets),
	    cmocka_unit_test(a_zero_first_pivot_is_interchanged),
	    cmocka_unit_test(a_singular_matrix_is_refused),
	    cmocka_unit_test(jacobi_finds_the_second_difference_spectrum),
	};
	return cmocka_run_group_tests_name("dense matrices", tests, NULL, NULL);
}
