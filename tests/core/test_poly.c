/* numeric/poly.c, cdense.c and golden.c on their own: the roots of
 * polynomials built from known roots, each within the forward error its
 * condition number allows at the iteration's backward error; roots of
 * sizes 1e-3 to 1e10 together (a slow load's sleeper roots); quotients of
 * large arguments without overflow; the matrix exponential against closed
 * forms; a pivoting complex solve; golden section. */
#include "testutil.h"

#include "numeric/cdense.h"
#include "numeric/golden.h"
#include "numeric/poly.h"

#include <complex.h>
#include <float.h>

#define J ((double complex)I)

static rw_poly from_roots(const double complex *r, int n, double complex lead)
{
	rw_poly p = rw_poly_const(lead);
	for (int i = 0; i < n; i++) {
		rw_poly f = rw_poly_linear(-r[i], 1.0);
		p = rw_poly_mul(&p, &f);
	}
	return p;
}

/* Each true root has a found one within 8 (n + 1) eps cond |r|, cond the
 * root's condition number sum |c_k| |r|^k / (|r| |p'(r)|): the iteration
 * stops at a residual of 4 (n + 1) eps sum |c_k| |z|^k, and the polish
 * step may leave twice that. The coefficients are rounded when the
 * polynomial is built, which the same bound covers. */
static void assert_roots(const rw_poly *p, const double complex *truth)
{
	double complex z[RW_POLY_MAX_DEGREE];
	assert_int_equal(rw_poly_roots(p, z), RW_OK);
	const rw_poly dp = rw_poly_derivative(p);
	bool used[RW_POLY_MAX_DEGREE] = {false};
	for (int i = 0; i < p->n; i++) {
		const double complex r = truth[i];
		double bound = 0.0, ar = cabs(r);
		for (int k = p->n; k >= 0; k--)
			bound = bound * ar + cabs(p->c[k]);
		const double cond = ar > 0.0 ? bound / (ar * cabs(rw_poly_eval(&dp, r))) : 1.0;
		const double tol = 8.0 * (p->n + 1) * DBL_EPSILON * cond * fmax(ar, DBL_MIN);
		int best = -1;
		for (int j = 0; j < p->n; j++)
			if (!used[j] && (best < 0 || cabs(z[j] - r) < cabs(z[best] - r)))
				best = j;
		used[best] = true;
		assert_close(cabs(z[best] - r), 0.0, tol);
	}
}

static void roots_of_the_static_winkler_quartic_are_one_plus_minus_i(void **state)
{
	(void)state;
	/* s^4 + 4: the paper's track at rest in units of L */
	rw_poly p = {4, {4.0, 0.0, 0.0, 0.0, 1.0}};
	const double complex truth[4] = {1.0 + J, 1.0 - J, -1.0 + J, -1.0 - J};
	assert_roots(&p, truth);
}

static void roots_of_very_different_sizes_are_all_found(void **state)
{
	(void)state;
	/* a slow load's degree-8 polynomial: four roots of order one, two pairs
	 * far out with a leading coefficient 1e-20 */
	const double complex truth[8] = {1.0 + 0.9 * J, -1.1 + 0.8 * J, 0.7 - 1.2 * J,
	                                 -0.9 - 1.0 * J, 1e5 + 3.0 * J,  -1e5 + 3.0 * J,
	                                 2e10 - 1e7 * J, -2e10 - 1e7 * J};
	rw_poly p = from_roots(truth, 8, 1e-20);
	assert_roots(&p, truth);
}

static void roots_of_a_complex_polynomial_with_a_cluster(void **state)
{
	(void)state;
	const double complex truth[6] = {1e-3, 1e-3 + 1e-5 * J, -0.5 * J, 2.0 + 2.0 * J, 30.0,
	                                 -4.0 + 0.1 * J};
	rw_poly p = from_roots(truth, 6, 3.0 - 2.0 * J);
	assert_roots(&p, truth);
}

static void roots_at_zero_are_split_off(void **state)
{
	(void)state;
	rw_poly p = {3, {0.0, 0.0, -3.0, 1.0}}; /* z^2 (z - 3) */
	const double complex truth[3] = {3.0, 0.0, 0.0};
	assert_roots(&p, truth);
}

static void quotient_at_a_huge_argument_neither_overflows_nor_loses_digits(void **state)
{
	(void)state;
	rw_poly num = {2, {1.0, 0.0, 2.0}};           /* 2 z^2 + 1 */
	rw_poly den = {6, {1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0}}; /* z^6 + 1 */
	const double complex z = 1e60 * (0.6 + 0.8 * J);
	/* (2 z^2 + 1) / (z^6 + 1) = 2 z^-4 to the last bit at |z| = 1e60 */
	const double complex want = 2.0 / (z * z * z * z);
	const double complex got = rw_poly_quotient(&num, &den, z);
	assert_close(cabs(got - want) / cabs(want), 0.0, 8 * DBL_EPSILON);
	/* and at a small argument, the direct quotient */
	const double complex w = 0.3 - 0.2 * J;
	assert_close(cabs(rw_poly_quotient(&num, &den, w) - (2.0 * w * w + 1.0) / (cpow(w, 6) + 1.0)),
	             0.0, 8 * DBL_EPSILON);
}

/* exp of [[0, -t], [t, 0]] is the rotation by t: the scaling by 2^-s and s
 * squarings leave an error of order s eps on an orthogonal matrix. */
static void exponential_of_a_rotation_generator_is_the_rotation(void **state)
{
	(void)state;
	const double angles[] = {0.1, 1.0, 7.0, 50.0};
	for (int i = 0; i < 4; i++) {
		const double t = angles[i];
		double a[4] = {0.0, -t, t, 0.0}, e[4];
		rw_expm(2, a, e);
		const double tol = 16.0 * DBL_EPSILON * fmax(1.0, log2(t / 0.25) + 1.0);
		assert_close(e[0], cos(t), tol);
		assert_close(e[1], -sin(t), tol);
		assert_close(e[2], sin(t), tol);
		assert_close(e[3], cos(t), tol);
	}
}

/* The bare Euler-Bernoulli rail at rest, y' = A y with A nilpotent: exp(A h)
 * is I + A h + A^2 h^2 / 2 + A^3 h^3 / 6 exactly (the static beam's
 * polynomials). */
static void exponential_of_the_static_beam_is_its_polynomial(void **state)
{
	(void)state;
	const double a[16] = {0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, 0};
	const double h = 3.0;
	double ah[16], e[16];
	for (int k = 0; k < 16; k++)
		ah[k] = a[k] * h;
	rw_expm(4, ah, e);
	const double want[16] = {1, h, h * h / 2, -h * h * h / 6, 0, 1, h, -h * h / 2,
	                         0, 0, 1, -h,          0, 0, 0, 1};
	for (int k = 0; k < 16; k++)
		assert_close(e[k], want[k], 16 * DBL_EPSILON * 27.0);
}

static void complex_solve_pivots_and_refuses_a_singular_matrix(void **state)
{
	(void)state;
	/* a zero first pivot: needs the interchange */
	double complex a[9] = {0.0, 2.0, 1.0 - J, 3.0 * J, 1.0, 0.0, 1.0, -1.0, 4.0};
	const double complex x[3] = {1.0 + 2.0 * J, -3.0, 0.5 * J};
	double complex b[3], m[9];
	for (int i = 0; i < 3; i++) {
		b[i] = 0.0;
		for (int k = 0; k < 3; k++)
			b[i] += a[3 * i + k] * x[k];
	}
	memcpy(m, a, sizeof a);
	assert_true(rw_csolve(3, m, b));
	for (int i = 0; i < 3; i++)
		assert_close(cabs(b[i] - x[i]), 0.0, 64 * DBL_EPSILON * 4.0);
	double complex s[4] = {1.0, 2.0, 2.0, 4.0}, r[2] = {1.0, 2.0};
	assert_false(rw_csolve(2, s, r));
}

static double parabola(const void *ctx, double x)
{
	(void)ctx;
	return -(x - 0.3) * (x - 0.3);
}

static void golden_section_finds_a_maximum_to_its_tolerance(void **state)
{
	(void)state;
	double v;
	double x = rw_golden_max(parabola, NULL, 0.0, 1.0, 1e-9, &v);
	assert_close(x, 0.3, 1e-9);
	assert_true(v <= 0.0 && v > -1e-18);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(roots_of_the_static_winkler_quartic_are_one_plus_minus_i),
	    cmocka_unit_test(roots_of_very_different_sizes_are_all_found),
	    cmocka_unit_test(roots_of_a_complex_polynomial_with_a_cluster),
	    cmocka_unit_test(roots_at_zero_are_split_off),
	    cmocka_unit_test(quotient_at_a_huge_argument_neither_overflows_nor_loses_digits),
	    cmocka_unit_test(exponential_of_a_rotation_generator_is_the_rotation),
	    cmocka_unit_test(exponential_of_the_static_beam_is_its_polynomial),
	    cmocka_unit_test(complex_solve_pivots_and_refuses_a_singular_matrix),
	    cmocka_unit_test(golden_section_finds_a_maximum_to_its_tolerance),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
