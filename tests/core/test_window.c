/* The rail's moving window (beam/window.c) on its own, without a solver:
 * its static assembly under a point load against Zimmermann's closed form
 * for the infinite beam on a Winkler foundation, converging at the order
 * of Hermite cubics; a shift by one element against a window laid out one
 * element on; the consistent nodal forces of a point load against the
 * load's resultant and moment. */
#include "testutil.h"

#include "beam/window.h"
#include "numeric/band.h"

#include <stdlib.h>

static rw_track track_from(rw_track_def d)
{
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	return t;
}

/* A window of element h on track, for one wheel at x at rest, reaching
 * `reach` characteristic lengths each side (beyond the solver's own reach,
 * so that its clamped front and its ends leave the field untouched at
 * rounding level), allocated and with its static matrix K factored. */
static void static_window(rw_window *w, const rw_track *track, double h, double reach, double x)
{
	const rw_beam b = rw_track_beam_at(track, x);
	const double L = rw_beam_char_length(&b);
	rw_window_reach r = {reach * L, reach * L, L};
	assert_int_equal(rw_window_lay_out(w, track, &r, 0.0, 0.0, h, 1e-4, x), RW_OK);
	assert_int_equal(rw_window_alloc(w), RW_OK);
	assert_int_equal(rw_window_assemble(w, true), RW_OK);
}

/* The static field K u = F of load p at x on w, into u (a padded vector). */
static void static_field(const rw_window *w, double x, double p, double *u)
{
	rw_nodal f;
	rw_window_point_loads(w, &x, &p, 1, &f);
	memset(u - RW_BAND_PAD, 0, ((size_t)w->n + 2 * RW_BAND_PAD) * sizeof *u);
	for (int i = 0; i < f.count; i++)
		u[f.idx[i]] += f.val[i];
	rw_twisted_solve(&w->tw, u);
}

static double *padded(int n)
{
	double *v = calloc((size_t)n + 2 * RW_BAND_PAD, sizeof *v);
	assert_non_null(v);
	return v + RW_BAND_PAD;
}

/* Zimmermann: w and M at distance d from a load P on the infinite beam. */
static void zimmermann(const rw_beam *b, double P, double d, double *w, double *m)
{
	const double L = rw_beam_char_length(b), s = fabs(d) / L, e = exp(-s);
	*w = P / (2.0 * b->modulus * L) * e * (cos(s) + sin(s));
	*m = P * L / 4.0 * e * (cos(s) - sin(s));
}

/* Under a point load the window's static field is Zimmermann's: the
 * deflection under the load and 0.4 L away converges as h^4, Hermite
 * cubics' order for the field, and the moment under the load (with the
 * clamped element's correction inside the loaded element) as h^2, the
 * order of a second derivative, from h = L/5 to L/40, the load and the
 * probe mid-element where the interpolation is weakest. The observed
 * order over each halving is the expected one within 0.3, and the finest
 * errors are below (h/L)^4 and (h/L)^2 of the peak. */
static void static_load_converges_to_zimmermann_at_the_orders_of_hermite_cubics(void **state)
{
	(void)state;
	rw_track t = track_from(rw_track_default_def()); /* R65 on 24 MPa */
	const rw_beam b = rw_track_beam_at(&t, 0.0);
	const double L = rw_beam_char_length(&b), P = WHEEL_LOAD;
	double w0, m0, wq, mq;
	zimmermann(&b, P, 0.0, &w0, &m0);
	zimmermann(&b, P, 0.4 * L, &wq, &mq);
	double err[4][3];
	const int levels = 4;
	for (int k = 0; k < levels; k++) {
		const double h = L / (5.0 * pow(2.0, k));
		const double x = 0.5 * h; /* mid-element */
		rw_window w;
		static_window(&w, &t, h, 30.0, x);
		double *u = padded(w.n);
		static_field(&w, x, P, u);
		rw_point p0, pq;
		rw_window_eval(&w, u, &x, &P, 1, x, &p0);
		rw_window_eval(&w, u, &x, &P, 1, x + 0.4 * L, &pq);
		err[k][0] = fabs(p0.w - w0) / w0;
		err[k][1] = fabs(pq.w - wq) / w0;
		err[k][2] = fabs(-b.ei * p0.d2w - m0) / m0;
		print_message("h = L/%-3.0f w0 off %.3e, w(0.4 L) off %.3e, M0 off %.3e\n", L / h,
		              err[k][0], err[k][1], err[k][2]);
		free(u - RW_BAND_PAD);
		rw_window_free(&w);
	}
	const double expected[3] = {4.0, 4.0, 2.0};
	for (int q = 0; q < 3; q++) {
		for (int k = 1; k < levels; k++) {
			const double order = log2(err[k - 1][q] / err[k][q]);
			print_message("quantity %d, h = L/%.0f: observed order %.2f\n", q,
			              5.0 * pow(2.0, k), order);
			assert_true(fabs(order - expected[q]) <= 0.3);
		}
		assert_true(err[levels - 1][q] <=
		            pow(1.0 / (5.0 * pow(2.0, levels - 1)), expected[q]));
	}
}

/* A shift by one element gives the matrices and the factor a window laid
 * out one element further on has, bit for bit (the ring keeps each track
 * element by its global number), on uniform track (the factor kept) and
 * on a jointed one (reassembled): the static field of a load at the same
 * track position is then the same field, node for node, to the rounding
 * of the load's place in its element. */
static void a_shift_by_one_element_is_the_window_laid_out_there(void **state)
{
	(void)state;
	for (int jointed = 0; jointed < 2; jointed++) {
		rw_track_def d = rw_track_default_def();
		if (jointed) {
			d.joints.spacing = 12.5;
			d.joints.offset = 3.3;
			d.joints.zone = 2.55;
			d.joints.dip = 0.6;
			d.joints.bar = 1.4;
			d.joints.bar_length = 0.8;
		}
		rw_track t = track_from(d);
		const double h = 0.1, x = 1.234;
		rw_window a, b;
		static_window(&a, &t, h, 12.0, x);
		static_window(&b, &t, h, 12.0, x + h);
		assert_int_equal(b.base, a.base + 1);
		assert_true(a.uniform == !jointed);
		assert_int_equal(rw_window_shift(&a), RW_OK);
		/* uniform: the matrices are kept as they were; jointed: the shift
		 * reassembled them for a step, so the static factor again */
		if (jointed)
			assert_int_equal(rw_window_assemble(&a, true), RW_OK);
		assert_int_equal(a.base, b.base);
		const size_t band = (size_t)a.n * RW_BAND_ROW;
		assert_memory_equal(a.krow, b.krow, band * sizeof(double));
		assert_memory_equal(a.mrow, b.mrow, band * sizeof(double));
		assert_memory_equal(a.keff, b.keff, band * sizeof(double));
		double *ua = padded(a.n), *ub = padded(b.n);
		const double load_at = x + 3.0;
		static_field(&a, load_at, WHEEL_LOAD, ua);
		static_field(&b, load_at, WHEEL_LOAD, ub);
		double peak = 0.0;
		for (int i = 0; i < a.n; i += 2)
			peak = fmax(peak, fabs(ub[i]));
		for (int i = 0; i < a.n; i++) /* the load's place in its element, to rounding */
			assert_close(ua[i], ub[i], 1e-13 * peak);
		free(ua - RW_BAND_PAD);
		free(ub - RW_BAND_PAD);
		rw_window_free(&a);
		rw_window_free(&b);
	}
}

/* The consistent nodal forces of a point load anywhere in an element are
 * statically equivalent to it: their translational forces sum to P and,
 * with the nodal moments, give its moment P x about the window's origin
 * (Hermite shapes reproduce 1 and x). A load outside the window adds
 * nothing. */
static void point_loads_are_statically_equivalent(void **state)
{
	(void)state;
	rw_track t = track_from(rw_track_default_def());
	rw_window w;
	static_window(&w, &t, 0.1, 12.0, 0.0);
	const double x0 = rw_window_x0(&w);
	for (int i = 0; i < 50; i++) {
		const double x = x0 + 3.0 + 0.0137 * i, p = 1e5 + 1e3 * i;
		rw_nodal f;
		rw_window_point_loads(&w, &x, &p, 1, &f);
		assert_int_equal(f.count, 4);
		double force = 0.0, moment = 0.0;
		for (int k = 0; k < f.count; k++) {
			const int dof = f.idx[k], node = dof / 2;
			if (dof % 2 == 0) {
				force += f.val[k];
				moment += f.val[k] * (node * w.h);
			} else {
				moment += f.val[k];
			}
		}
		assert_close(force, p, 1e-14 * p);
		assert_close(moment, p * (x - x0), 1e-13 * p * (x - x0));
	}
	const double out = x0 - 1.0, p = 1e5;
	rw_nodal f;
	rw_window_point_loads(&w, &out, &p, 1, &f);
	assert_int_equal(f.count, 0);
	rw_window_free(&w);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(static_load_converges_to_zimmermann_at_the_orders_of_hermite_cubics),
	    cmocka_unit_test(a_shift_by_one_element_is_the_window_laid_out_there),
	    cmocka_unit_test(point_loads_are_statically_equivalent),
	};
	return cmocka_run_group_tests_name("moving window", tests, NULL, NULL);
}
