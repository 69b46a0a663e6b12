/* The Hermite cubic beam element (numeric/element.c) against what defines
 * it: shape functions from the interpolation conditions solved here, the
 * stiffness and consistent mass as their integrals (a 5-point rule, exact
 * for them, not the element's own 4-point one) and as the textbook closed
 * forms; the clamped element's load solution against the beam equation
 * and its end conditions; and assembled, the cantilever's exact nodal
 * values with the interpolation error q h^4 / 384 EI between them, and a
 * beam on a Winkler foundation converging to Zimmermann at order 4. */
#include "testutil.h"

#include "numeric/band.h"
#include "numeric/element.h"

#include <float.h>
#include <stdlib.h>

/* 5-point Gauss-Legendre on [0, 1]: exact to degree 9. */
static const double g5x[5] = {0.04691007703066800, 0.2307653449471585, 0.5, 0.7692346550528415,
                              0.9530899229693320};
static const double g5w[5] = {0.1184634425280945, 0.2393143352496832, 0.2844444444444444,
                              0.2393143352496832, 0.1184634425280945};

/* The cubic coefficients c[a][p] (N_a(s) = sum c[a][p] s^p, s = x / h) of
 * the shapes with N_a's degree of freedom 1 and the others 0, w and dw/dx
 * at both ends, solved from the interpolation conditions by Gauss-Jordan
 * elimination with full pivoting written here (not numeric/dense.c's). */
static void hermite_coefficients(double h, double c[4][4])
{
	/* rows: w(0), w'(0), w(1), w'(1) of sum c_p s^p, x-derivatives; the
	 * right-hand sides the identity, so the solution is the inverse */
	double a[4][8] = {{1, 0, 0, 0, 1, 0, 0, 0},
	                  {0, 1 / h, 0, 0, 0, 1, 0, 0},
	                  {1, 1, 1, 1, 0, 0, 1, 0},
	                  {0, 1 / h, 2 / h, 3 / h, 0, 0, 0, 1}};
	int col_of[4] = {0, 1, 2, 3};
	for (int k = 0; k < 4; k++) {
		int pr = k, pc = k;
		for (int i = k; i < 4; i++)
			for (int j = k; j < 4; j++)
				if (fabs(a[i][j]) > fabs(a[pr][pc]))
					pr = i, pc = j;
		for (int j = 0; j < 8; j++) {
			double t = a[k][j];
			a[k][j] = a[pr][j];
			a[pr][j] = t;
		}
		for (int i = 0; i < 4; i++) {
			double t = a[i][k];
			a[i][k] = a[i][pc];
			a[i][pc] = t;
		}
		int t = col_of[k];
		col_of[k] = col_of[pc];
		col_of[pc] = t;
		const double d = a[k][k];
		for (int j = 0; j < 8; j++)
			a[k][j] /= d;
		for (int i = 0; i < 4; i++)
			if (i != k) {
				const double f = a[i][k];
				for (int j = 0; j < 8; j++)
					a[i][j] -= f * a[k][j];
			}
	}
	/* row k holds unknown col_of[k]; column 4 + dof the shape's conditions */
	for (int dof = 0; dof < 4; dof++)
		for (int k = 0; k < 4; k++)
			c[dof][col_of[k]] = a[k][4 + dof];
}

/* The k-th x-derivative of sum c[p] s^p at s. */
static double poly(const double c[4], double s, double h, int k)
{
	double v = 0.0;
	for (int p = k; p < 4; p++) {
		double f = 1.0;
		for (int j = 0; j < k; j++)
			f *= p - j;
		v += c[p] * f * pow(s, p - k) / pow(h, k);
	}
	return v;
}

static double max_abs(const double *e, int n)
{
	double m = 0.0;
	for (int i = 0; i < n; i++)
		m = fmax(m, fabs(e[i]));
	return m;
}

/* Shapes and their derivatives are the interpolation conditions' cubics;
 * the stiffness EI int N_a'' N_b'' and the mass m int N_a N_b are their
 * integrals and the textbook matrices EI/h^3 [12 6h -12 6h; ...] and
 * m h/420 [156 22h 54 -13h; ...], all to rounding. */
static void stiffness_and_mass_are_the_integrals_of_the_hermite_shapes(void **state)
{
	(void)state;
	const double ei = 7.434e6, m = 64.72, h = 0.37;
	double c[4][4];
	hermite_coefficients(h, c);
	for (int i = 0; i <= 10; i++) {
		const double s = 0.1 * i;
		double n[4], d1[4], d2[4], d3[4], q[4] = {0.3, -0.7, 1.1, 0.2}, out[4];
		rw_element_shape(s, h, n);
		rw_element_derivs(s, h, d1, d2, d3);
		rw_element_eval(q, s, h, out);
		double want[4] = {0, 0, 0, 0};
		for (int a = 0; a < 4; a++) {
			assert_close(n[a], poly(c[a], s, h, 0), 1e-14);
			assert_close(d1[a], poly(c[a], s, h, 1), 1e-13 / h);
			assert_close(d2[a], poly(c[a], s, h, 2), 1e-12 / (h * h));
			assert_close(d3[a], poly(c[a], s, h, 3), 1e-11 / (h * h * h));
			for (int k = 0; k < 4; k++)
				want[k] += q[a] * poly(c[a], s, h, k);
		}
		for (int k = 0; k < 4; k++)
			assert_close(out[k], want[k], 1e-11 * pow(h, -k));
	}
	double kb[16], me[16], ki[16] = {0}, mi[16] = {0};
	rw_element_bending(ei, h, kb);
	rw_element_mass(m, h, me);
	for (int g = 0; g < 5; g++)
		for (int a = 0; a < 4; a++)
			for (int b = 0; b < 4; b++) {
				ki[4 * a + b] += h * g5w[g] * ei * poly(c[a], g5x[g], h, 2) *
				                 poly(c[b], g5x[g], h, 2);
				mi[4 * a + b] += h * g5w[g] * m * poly(c[a], g5x[g], h, 0) *
				                 poly(c[b], g5x[g], h, 0);
			}
	const double h2 = h * h, kc = ei / (h * h * h), mc = m * h / 420.0;
	const double kbook[16] = {12,  6 * h,  -12, 6 * h,  6 * h, 4 * h2, -6 * h, 2 * h2,
	                          -12, -6 * h, 12,  -6 * h, 6 * h, 2 * h2, -6 * h, 4 * h2};
	const double mbook[16] = {156, 22 * h, 54,  -13 * h, 22 * h,  4 * h2,  13 * h,  -3 * h2,
	                          54,  13 * h, 156, -22 * h, -13 * h, -3 * h2, -22 * h, 4 * h2};
	const double kscale = max_abs(kb, 16), mscale = max_abs(me, 16);
	for (int i = 0; i < 16; i++) {
		assert_close(kb[i], ki[i], 1e-12 * kscale);
		assert_close(kb[i], kc * kbook[i], 1e-14 * kscale);
		assert_close(me[i], mi[i], 1e-12 * mscale);
		assert_close(me[i], mc * mbook[i], 1e-14 * mscale);
	}
	/* rigid motions strain nothing; a translation carries the mass m h */
	const double up[4] = {1, 0, 1, 0}, tilt[4] = {0, 1, h, 1};
	double mass = 0.0;
	for (int a = 0; a < 4; a++) {
		double ku = 0.0, kt = 0.0;
		for (int b = 0; b < 4; b++) {
			ku += kb[4 * a + b] * up[b];
			kt += kb[4 * a + b] * tilt[b];
			mass += up[a] * me[4 * a + b] * up[b];
		}
		assert_close(ku, 0.0, 1e-14 * kscale);
		assert_close(kt, 0.0, 1e-14 * kscale * h);
	}
	assert_close(mass, m * h, 1e-14 * m * h);
}

static double kinked(const void *ctx, double x)
{
	const double *k = ctx; /* k[0] + k[1] x below k[2], k[3] + k[4] (x - k[2]) above */
	return x < k[2] ? k[0] + k[1] * x : k[3] + k[4] * (x - k[2]);
}

static void plain_shape(const void *ctx, double s, double h, double n[4])
{
	(void)ctx;
	rw_element_shape(s, h, n);
}

/* integral of g N_a N_b for a density with a jump and a change of slope
 * inside the element, split at that break: the exact integral (the
 * 5-point rule on each piece, exact for degree 7). */
static void integrate_is_exact_for_a_density_linear_between_breaks(void **state)
{
	(void)state;
	const double xa = 2.0, h = 0.4, brk = 2.13;
	const double k[5] = {24e6, 1e6, brk, 60e6, -3e6};
	double e[16];
	rw_element_integrate(kinked, k, plain_shape, NULL, &brk, 1, xa, h, e);
	double c[4][4], want[16] = {0};
	hermite_coefficients(h, c);
	const double cut[3] = {xa, brk, xa + h};
	for (int p = 0; p < 2; p++)
		for (int g = 0; g < 5; g++) {
			const double x = cut[p] + (cut[p + 1] - cut[p]) * g5x[g];
			const double wq = (cut[p + 1] - cut[p]) * g5w[g] *
			                  (p == 0 ? k[0] + k[1] * x : k[3] + k[4] * (x - brk));
			for (int a = 0; a < 4; a++)
				for (int b = 0; b < 4; b++)
					want[4 * a + b] += wq * poly(c[a], (x - xa) / h, h, 0) *
					                   poly(c[b], (x - xa) / h, h, 0);
		}
	const double scale = max_abs(want, 16);
	for (int i = 0; i < 16; i++)
		assert_close(e[i], want[i], 1e-13 * scale);
}

/* The clamped element under a point load P at a solves EI w'''' = P
 * delta(x - a): a cubic on each side (w''' constant), w = w' = 0 at both
 * ends, w, w' and w'' continuous at the load and EI w''' jumping by P
 * there, at loads from near an end to the middle. */
static void clamped_load_solves_the_clamped_beam(void **state)
{
	(void)state;
	const double ei = 7.434e6, h = 0.25, P = 115e3;
	for (int i = 1; i < 10; i++) {
		const double a = 0.1 * i * h, tiny = 1e-9 * h;
		double end0[4] = {0}, end1[4] = {0}, lo[4] = {0}, hi[4] = {0}, lo2[4] = {0};
		rw_element_clamped_load(ei, h, a, P, 0.0, end0);
		rw_element_clamped_load(ei, h, a, P, h, end1);
		rw_element_clamped_load(ei, h, a, P, a - tiny, lo);
		rw_element_clamped_load(ei, h, a, P, a + tiny, hi);
		rw_element_clamped_load(ei, h, a, P, 0.5 * a, lo2);
		const double wscale = P * h * h * h / ei;
		assert_close(end0[0], 0.0, 1e-15 * wscale);
		assert_close(end0[1], 0.0, 1e-15 * wscale / h);
		assert_close(end1[0], 0.0, 1e-14 * wscale);
		assert_close(end1[1], 0.0, 1e-14 * wscale / h);
		assert_close(hi[0], lo[0], 1e-8 * wscale);
		assert_close(hi[1], lo[1], 1e-8 * wscale / h);
		assert_close(hi[2], lo[2], 1e-7 * wscale / (h * h));
		assert_close(ei * (hi[3] - lo[3]), P, 1e-12 * P);
		assert_close(lo2[3], lo[3], 1e-12 * fabs(lo[3]) + 1e-12 * P / ei);
	}
}

/* The cantilever of length l under a uniform load q, n elements with the
 * consistent load q int N: the nodal deflections are exact (its Green's
 * function lies in the Hermite space), and at each element's middle the
 * field falls short of the exact quartic by the Hermite interpolation
 * error, (q / EI) / 4! (h/2)^4 = q h^4 / 384 EI, so by a factor 16 a
 * halving of h: both to the rounding of the solve (the stiffness's
 * condition, of order ne^4, times the unit roundoff). Solved with the
 * plain banded LDL^T. */
static void cantilever_is_exact_at_the_nodes_and_hermite_between_them(void **state)
{
	(void)state;
	const double ei = 7.434e6, q = 1e4, l = 3.0;
	const double tip = q * l * l * l * l / (8.0 * ei);
	double mid_err[2], tol_fine = 0.0;
	for (int level = 0; level < 2; level++) {
		const int ne = 6 << level, n = 2 * (ne + 1);
		const double h = l / ne;
		/* the rounding of a solve: the stiffness's condition, of order
		 * ne^4, times the unit roundoff, with a margin of 10 */
		const double tol = 10.0 * pow(ne, 4) * DBL_EPSILON * tip;
		tol_fine = tol;
		double *rows = calloc((size_t)n * RW_BAND_ROW, sizeof *rows);
		double *lf = calloc(3 * (size_t)(n + 3), sizeof *lf),
		       *dinv = calloc((size_t)n, sizeof *dinv);
		double *x = calloc((size_t)n + 2 * RW_BAND_PAD, sizeof *x);
		assert_non_null(rows && lf && dinv && x);
		double kb[16];
		rw_element_bending(ei, h, kb);
		const double fe[4] = {q * h / 2, q * h * h / 12, q * h / 2, -q * h * h / 12};
		double *u = x + RW_BAND_PAD;
		for (int e = 0; e < ne; e++) {
			rw_band_add_element(rows, 2 * e, kb, 1.0);
			for (int a = 0; a < 4; a++)
				u[2 * e + a] += fe[a];
		}
		/* node 0 clamped: its rows and columns the identity, no load */
		for (int i = 0; i < 2; i++) {
			for (int d = -RW_BAND_HALF; d <= RW_BAND_HALF; d++)
				if (i + d >= 0) {
					rows[i * RW_BAND_ROW + RW_BAND_HALF + d] = 0.0;
					rows[(i + d) * RW_BAND_ROW + RW_BAND_HALF - d] = 0.0;
				}
			rows[i * RW_BAND_ROW + RW_BAND_HALF] = 1.0;
			u[i] = 0.0;
		}
		assert_int_equal(rw_band_factor(n, rows, lf, dinv), -1);
		rw_band_solve(n, lf, dinv, u);
		double worst_node = 0.0, worst_mid = 0.0;
		for (int e = 0; e < ne; e++) {
			const double xe = (e + 1) * h;
			const double exact =
			    q * xe * xe * (6 * l * l - 4 * l * xe + xe * xe) / (24.0 * ei);
			worst_node = fmax(worst_node, fabs(u[2 * e + 2] - exact));
			double out[4];
			rw_element_eval(u + 2 * e, 0.5, h, out);
			const double xm = xe - 0.5 * h;
			const double exact_mid =
			    q * xm * xm * (6 * l * l - 4 * l * xm + xm * xm) / (24.0 * ei);
			const double interp = q * h * h * h * h / (384.0 * ei);
			assert_close(exact_mid - out[0], interp, tol);
			worst_mid = fmax(worst_mid, exact_mid - out[0]);
		}
		print_message("%d elements: nodes off %.2e of the tip deflection\n", ne,
		              worst_node / tip);
		assert_true(worst_node <= tol);
		mid_err[level] = worst_mid;
		free(rows), free(lf), free(dinv), free(x);
	}
	/* the observed order: 4, to what the per-element check leaves */
	assert_close(mid_err[0] / mid_err[1], 16.0, 2.0 * 16.0 * tol_fine / mid_err[1]);
}

/* A beam on a Winkler foundation (the foundation's matrix k int N_a N_b,
 * the mass matrix's pattern) 40 characteristic lengths long with free
 * ends, a point load at its middle node: the deflection under the load
 * converges to Zimmermann's P / 2kL at order 4 from h = L/4 to L/32
 * (observed within 0.3 of 4 over each halving), the finest within
 * (h/L)^4. Assembled and solved here with the plain banded LDL^T. */
static void beam_on_foundation_converges_to_zimmermann_at_order_four(void **state)
{
	(void)state;
	const double ei = 7.434e6, k = 24e6, P = 115e3;
	const double L = pow(4.0 * ei / k, 0.25), w0 = P / (2.0 * k * L);
	double err[4];
	for (int level = 0; level < 4; level++) {
		const double h = L / (4.0 * (1 << level));
		const int ne = 2 * (int)lround(20.0 * L / h), n = 2 * (ne + 1);
		double *rows = calloc((size_t)n * RW_BAND_ROW, sizeof *rows);
		double *l = calloc(3 * (size_t)(n + 3), sizeof *l),
		       *dinv = calloc((size_t)n, sizeof *dinv);
		double *x = calloc((size_t)n + 2 * RW_BAND_PAD, sizeof *x);
		assert_non_null(rows && l && dinv && x);
		double kb[16], kf[16];
		rw_element_bending(ei, h, kb);
		rw_element_mass(k, h, kf); /* k int N_a N_b */
		for (int e = 0; e < ne; e++) {
			rw_band_add_element(rows, 2 * e, kb, 1.0);
			rw_band_add_element(rows, 2 * e, kf, 1.0);
		}
		double *u = x + RW_BAND_PAD;
		u[2 * (ne / 2)] = P;
		assert_int_equal(rw_band_factor(n, rows, l, dinv), -1);
		rw_band_solve(n, l, dinv, u);
		err[level] = fabs(u[2 * (ne / 2)] - w0) / w0;
		print_message("h = L/%d: w0 off %.3e\n", 4 << level, err[level]);
		free(rows), free(l), free(dinv), free(x);
	}
	for (int level = 1; level < 4; level++)
		assert_true(fabs(log2(err[level - 1] / err[level]) - 4.0) <= 0.3);
	assert_true(err[3] <= pow(1.0 / 32.0, 4));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(stiffness_and_mass_are_the_integrals_of_the_hermite_shapes),
	    cmocka_unit_test(integrate_is_exact_for_a_density_linear_between_breaks),
	    cmocka_unit_test(clamped_load_solves_the_clamped_beam),
	    cmocka_unit_test(cantilever_is_exact_at_the_nodes_and_hermite_between_them),
	    cmocka_unit_test(beam_on_foundation_converges_to_zimmermann_at_order_four),
	};
	return cmocka_run_group_tests_name("Hermite beam element", tests, NULL, NULL);
}
