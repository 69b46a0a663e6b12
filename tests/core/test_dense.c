/* Small dense matrices (numeric/dense.c) against matrices whose inverse and
 * spectrum are known in closed form: LU's solutions within the forward
 * error bound that the condition number sets and its residuals within the
 * backward one, at any size; a pivot in the first column; a singular
 * matrix refused; the Hilbert matrices, whose partial pivoting
 * interchanges rows after the first column, against their integer
 * inverses; Jacobi's eigenvalues and vectors of the second difference
 * matrix. */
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

static double binomial(int n, int k)
{
	double c = 1.0;
	for (int i = 1; i <= k; i++)
		c = c * (n - k + i) / i;
	return c;
}

/* The Hilbert matrix's inverse, integers: (-1)^(i+j) (i+j+1)
 * C(n+i, n-j-1) C(n+j, n-i-1) C(i+j, i)^2, from 0. */
static double hilbert_inverse(int n, int i, int j)
{
	const double b = binomial(i + j, i);
	return ((i + j) % 2 ? -1.0 : 1.0) * (i + j + 1) * binomial(n + i, n - j - 1) *
	       binomial(n + j, n - i - 1) * b * b;
}

/* The Hilbert matrices of orders 4 to 8, whose pivoting interchanges rows
 * after the first column (order 6: rows 1-2, then 2-5, 3-5 and 4-5): the
 * columns of the inverse within the forward bound 4 n eps kappa, kappa the
 * max-norm condition number from the exact inverse (2.8e4 to 3.4e10), and
 * the residuals within the backward bound. */
static void hilbert_matrices_with_interchanges_solve_within_their_bounds(void **state)
{
	(void)state;
	for (int n = 4; n <= 8; n++) {
		double a[64], lu[64], inv_norm = 0.0, a_norm = 0.0;
		int piv[8], swaps = 0;
		for (int i = 0; i < n; i++) {
			double ra = 0.0, ri = 0.0;
			for (int j = 0; j < n; j++) {
				a[i * n + j] = lu[i * n + j] = 1.0 / (i + j + 1);
				ra += fabs(a[i * n + j]);
				ri += fabs(hilbert_inverse(n, i, j));
			}
			a_norm = fmax(a_norm, ra);
			inv_norm = fmax(inv_norm, ri);
		}
		assert_true(rw_dense_lu(n, lu, piv));
		for (int k = 1; k < n; k++)
			swaps += piv[k] != k;
		assert_true(swaps > 0);
		const double kappa = a_norm * inv_norm;
		double worst = 0.0, worst_res = 0.0;
		for (int j = 0; j < n; j++) {
			double x[8] = {0};
			x[j] = 1.0;
			rw_dense_lu_solve(n, lu, piv, x);
			double err = 0.0, norm = 0.0, xnorm = 0.0, res = 0.0;
			for (int i = 0; i < n; i++) {
				err = fmax(err, fabs(x[i] - hilbert_inverse(n, i, j)));
				norm = fmax(norm, fabs(hilbert_inverse(n, i, j)));
				xnorm = fmax(xnorm, fabs(x[i]));
				double r = -(i == j);
				for (int k = 0; k < n; k++)
					r += a[i * n + k] * x[k];
				res = fmax(res, fabs(r));
			}
			worst = fmax(worst, err / norm);
			worst_res = fmax(worst_res, res / (a_norm * xnorm));
		}
		print_message("Hilbert %d, kappa %.3g, %d interchanges after the first column: "
		              "forward error %.2g (bound %.2g), residual %.2g\n",
		              n, kappa, swaps, worst, 4.0 * n * DBL_EPSILON * kappa, worst_res);
		assert_true(worst <= 4.0 * n * DBL_EPSILON * kappa);
		assert_true(worst_res <= 4.0 * n * DBL_EPSILON);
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
	    cmocka_unit_test(hilbert_matrices_with_interchanges_solve_within_their_bounds),
	    cmocka_unit_test(jacobi_finds_the_second_difference_spectrum),
	};
	return cmocka_run_group_tests_name("dense matrices", tests, NULL, NULL);
}
