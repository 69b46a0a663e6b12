/* The exact steady-state solver against independent solutions: Zimmermann's
 * static formulas, a direct numerical Fourier integral of the same equation,
 * and the dynamic amplification table of PHYSICS.md. */
#include "testutil.h"

#include <complex.h>

#define J ((double complex)I)

static rw_steady steady_at(double modulus, double zeta, double alpha)
{
	rw_track t = uniform_track(modulus, zeta);
	rw_beam b = rw_track_beam_at(&t, 0.0);
	rw_steady st;
	assert_int_equal(rw_steady_init(&st, &b, alpha * rw_beam_critical_speed(&b)), RW_OK);
	return st;
}

/* Zimmermann: w = P/(2kL) e^-u (cos u + sin u), M = PL/4 e^-u (cos u - sin u), u = |x|/L.
 * The closed form is exact to rounding, so 0.1 % of the peak is a wide margin. */
static void static_deflection_and_moment_match_zimmermann_within_0_1_percent(void **state)
{
	(void)state;
	const double moduli[] = {24e6, 56e6, 92e6, 100e6};
	rw_loads v = single_wheel();
	for (int m = 0; m < 4; m++) {
		rw_steady st = steady_at(moduli[m], 0.0, 0.0);
		const double L = st.length, k = moduli[m];
		const double w0 = WHEEL_LOAD / (2 * k * L), m0 = WHEEL_LOAD * L / 4;
		const double ei = rw_track_default_def().rail.ei;
		for (double x = -6 * L; x <= 6 * L; x += L / 37) {
			double u = fabs(x) / L;
			rw_point p;
			rw_steady_eval(&st, &v, x, &p);
			assert_close(p.w, w0 * exp(-u) * (cos(u) + sin(u)), 1e-3 * w0);
			assert_close(-ei * p.d2w, m0 * exp(-u) * (cos(u) - sin(u)), 1e-3 * m0);
		}
	}
}

/* The landmarks of the static line and the PHYSICS.md table of R65 under
 * 115 kN (its figures are given to four digits). */
static void static_metrics_match_the_r65_table(void **state)
{
	(void)state;
	const struct {
		double modulus, L, w0_mm, m0_knm, foot_mpa;
	} table[] = {{24e6, 1.055, 2.271, 30.3, 69.7},
	             {56e6, 0.854, 1.203, 24.5, 56.4},
	             {92e6, 0.754, 0.829, 21.7, 49.8},
	             {100e6, 0.738, 0.779, 21.2, 48.8}};
	rw_loads v = single_wheel();
	for (int i = 0; i < 4; i++) {
		rw_track t = uniform_track(table[i].modulus, 0.0);
		rw_steady st = steady_at(table[i].modulus, 0.0, 0.0);
		rw_metrics m;
		assert_int_equal(rw_steady_metrics(&st, &t.def, &v, &m), RW_OK);
		assert_close(st.length, table[i].L, 0.0005);
		assert_close(m.max_deflection * 1e3, table[i].w0_mm, 0.0005);
		assert_close(m.max_moment / 1e3, table[i].m0_knm, 0.05);
		assert_close(m.max_foot_stress / 1e6, table[i].foot_mpa, 0.05);
		/* largest uplift e^-pi of the peak at pi L; no lag at rest */
		assert_close(m.max_uplift / m.max_deflection, exp(-M_PI), 1e-6);
		assert_close(m.max_uplift_xi, M_PI * st.length, 1e-6);
		assert_close(m.lag, 0.0, 1e-9);
		/* the moment vanishes at pi L / 4, the deflection at 3 pi L / 4 */
		rw_point p;
		rw_steady_eval(&st, &v, M_PI * st.length / 4, &p);
		assert_close(p.d2w, 0.0, 1e-9 * fabs(m.max_moment / t.def.rail.ei));
		rw_steady_eval(&st, &v, 3 * M_PI * st.length / 4, &p);
		assert_close(p.w, 0.0, 1e-9 * m.max_deflection);
	}
}

/* (1/2pi) int e^(i s u) / Q(s) ds over the real line by composite 8-point
 * Gauss-Legendre on [-S, S]; the tail beyond S is below 2/(3 S^3). */
static double fourier_w(double alpha, double zeta, double u)
{
	static const double gx[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
	                             0.9602898564975363};
	static const double gw[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
	                             0.1012285362903763};
	const double S = 400.0, panel = 0.01;
	double complex sum = 0.0;
	for (double a = -S; a < S; a += panel) {
		double mid = a + 0.5 * panel;
		for (int q = 0; q < 8; q++) {
			double s = mid + 0.5 * panel * (q < 4 ? -gx[q] : gx[q - 4]);
			double wq = 0.5 * panel * gw[q % 4];
			double complex Q = s * s * s * s - 4 * alpha * alpha * s * s -
			                   8 * J * alpha * zeta * s + 4;
			sum += wq * cexp(J * s * u) / Q;
		}
	}
	return creal(sum) / (2 * M_PI);
}

/* The residue sum against a direct quadrature of the inverse Fourier
 * transform of the same equation: quadrature and truncation errors are
 * below 1e-7 of the peak, so 0.1 % tests the closed form alone. */
static void exact_matches_fourier_integral_within_0_1_percent(void **state)
{
	(void)state;
	const double alphas[] = {0.5, 0.9, 1.2};
	rw_loads v = single_wheel();
	for (int i = 0; i < 3; i++) {
		rw_steady st = steady_at(24e6, 0.1, alphas[i]);
		const double k = 24e6, scale = 4 * WHEEL_LOAD / (k * st.length);
		double peak = 0.0;
		for (double u = -4.0; u <= 4.0; u += 0.25) {
			rw_point p;
			rw_steady_eval(&st, &v, u * st.length, &p);
			peak = fmax(peak, fabs(p.w));
		}
		for (double u = -4.0; u <= 4.0; u += 0.25) {
			rw_point p;
			rw_steady_eval(&st, &v, u * st.length, &p);
			assert_close(p.w, scale * fourier_w(alphas[i], 0.1, u), 1e-3 * peak);
		}
	}
}

/* PHYSICS.md: DAF = w_max / (P / 2kL) and the peak position (units of L). */
static void dynamic_amplification_matches_the_table_to_3_figures(void **state)
{
	(void)state;
	const double alpha[4] = {0.5, 0.9, 1.0, 1.5};
	const double zeta[5] = {0.0, 0.05, 0.1, 0.2, 0.3};
	const double daf[4][5] = {{1.1547, 1.1536, 1.1503, 1.1374, 1.1173},
	                          {2.2942, 2.2237, 2.0604, 1.7077, 1.4400},
	                          {(double)NAN, 3.782, 2.647, 1.823, 1.449},
	                          {(double)NAN, 1.334, 1.233, 1.066, 0.934}};
	const double pos[4][5] = {{0.0, -0.017, -0.034, -0.070, -0.105},
	                          {0.0, -0.120, -0.228, -0.381, -0.475},
	                          {(double)NAN, -0.628, -0.657, -0.695, -0.722},
	                          {(double)NAN, -2.200, -2.114, -1.963, -1.838}};
	rw_loads v = single_wheel();
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 5; j++) {
			rw_track t = uniform_track(24e6, zeta[j]);
			rw_beam b = rw_track_beam_at(&t, 0.0);
			rw_steady st;
			rw_status s =
			    rw_steady_init(&st, &b, alpha[i] * rw_beam_critical_speed(&b));
			if (isnan(daf[i][j])) {
				/* undamped at or above the critical speed: refused */
				assert_int_equal(s, RW_ERR_UNDAMPED_CRITICAL);
				continue;
			}
			assert_int_equal(s, RW_OK);
			rw_metrics m;
			assert_int_equal(rw_steady_metrics(&st, &t.def, &v, &m), RW_OK);
			double got = m.max_deflection / (WHEEL_LOAD / (2 * b.modulus * st.length));
			/* three significant figures: half a unit in the third */
			assert_close(got, daf[i][j], 0.5 * pow(10, floor(log10(daf[i][j])) - 2));
			assert_close(m.max_deflection_xi / st.length, pos[i][j], 0.0005);
		}
}

/* A multi-axle profile at rest is the sum of Zimmermann lines, one per wheel
 * (an independent closed form): the superposition and the wheel offsets. */
static void multi_axle_static_profile_is_the_sum_of_zimmermann_lines(void **state)
{
	(void)state;
	rw_formula f = {2, 2, 2, 3.0, 7.5, 16.42, 230e3};
	rw_loads v;
	assert_int_equal(rw_loads_from_formula(&v, "2(2-2)", &f), RW_OK);
	assert_int_equal(v.wheel_count, 8);
	rw_steady st = steady_at(56e6, 0.0, 0.0);
	const double L = st.length, k = 56e6, ei = rw_track_default_def().rail.ei;
	double peak = 0.0, sum_w[600], sum_m[600];
	int n = 0;
	for (double x = -40; x <= 10 && n < 600; x += 0.173, n++) {
		sum_w[n] = sum_m[n] = 0.0;
		for (int j = 0; j < v.wheel_count; j++) {
			double u = fabs(x - v.wheels[j].offset) / L, P = v.wheels[j].load;
			sum_w[n] += P / (2 * k * L) * exp(-u) * (cos(u) + sin(u));
			sum_m[n] += P * L / 4 * exp(-u) * (cos(u) - sin(u));
		}
		peak = fmax(peak, fabs(sum_w[n]));
	}
	n = 0;
	for (double x = -40; x <= 10 && n < 600; x += 0.173, n++) {
		rw_point p;
		rw_steady_eval(&st, &v, x, &p);
		assert_close(p.w, sum_w[n], 1e-9 * peak);
		assert_close(-ei * p.d2w, sum_m[n], 1e-9 * WHEEL_LOAD * L);
	}
}

/* Axle formula geometry: 3_0-3_0 with 4.6 m bogies 11 m apart. */
static void axle_formula_places_the_axles(void **state)
{
	(void)state;
	rw_formula f = {1, 2, 3, 4.6, 11.0, 0.0, 230e3};
	rw_loads v;
	assert_int_equal(rw_loads_from_formula(&v, "A", &f), RW_OK);
	const double want[6] = {0, -2.3, -4.6, -11.0, -13.3, -15.6};
	assert_int_equal(v.wheel_count, 6);
	for (int i = 0; i < 6; i++) {
		assert_close(v.wheels[i].offset, want[i], 1e-12);
		assert_close(v.wheels[i].load, 115e3, 1e-9);
	}
	f.bogie_centres = 4.0; /* bogies overlapping */
	assert_int_equal(rw_loads_from_formula(&v, "bad", &f), RW_ERR_RANGE);
}

/* Speed hardly matters at the paper's speeds: with the rail's own mass
 * v/v_cr < 0.06 and the constant-load DAF < 1.002 (PHYSICS.md section 2). */
static void paper_speeds_are_far_below_critical(void **state)
{
	(void)state;
	rw_loads v = single_wheel();
	rw_track t = uniform_track(24e6, 0.0);
	t.def.damping = 30e3;
	rw_beam b = rw_track_beam_at(&t, 0.0);
	b.damping = 30e3;
	rw_steady st;
	assert_int_equal(rw_steady_init(&st, &b, 120 / 3.6), RW_OK);
	rw_metrics m;
	assert_int_equal(rw_steady_metrics(&st, &t.def, &v, &m), RW_OK);
	assert_true(m.speed_ratio < 0.06);
	assert_close(m.max_deflection * 1e3, 2.273, 0.0005);
	assert_close(m.lag * 1e3, 10.5, 0.05);
}

/* The closed form is a linear support's: a nonlinear one is refused rather
 * than reported with the wrong pressure. */
static void metrics_refuse_a_nonlinear_support(void **state)
{
	(void)state;
	rw_loads v = single_wheel();
	rw_track t = uniform_track(24e6, 0.0);
	rw_steady st = steady_at(24e6, 0.0, 0.0);
	rw_metrics m;
	const rw_support laws[3] = {{RW_SUPPORT_TENSIONLESS, 0.0, 0.0, 0.0},
	                            {RW_SUPPORT_HARDENING, 8e6, 1e-3, 0.0},
	                            {RW_SUPPORT_LINEAR, 0.0, 0.0, 1e3}};
	for (int i = 0; i < 3; i++) {
		t.def.support = laws[i];
		assert_int_equal(rw_steady_metrics(&st, &t.def, &v, &m), RW_ERR_NONLINEAR);
	}
}

/* A smooth bump that counts its evaluations. */
static long field_calls;
static void counted_field(const void *ctx, double xi, rw_point *out)
{
	(void)ctx;
	field_calls++;
	const double g = exp(-xi * xi);
	const double dw = -2e-3 * xi * g, d2w = 1e-3 * (4.0 * xi * xi - 2.0) * g;
	const double d3w = 1e-3 * (12.0 * xi - 8.0 * xi * xi * xi) * g;
	*out = (rw_point){1e-3 * g, dw, d2w, d3w, 24e6, dw, d2w, d3w, 0.0};
}

/* A grid too fine to count in a long (1e300 points) is refused before it is
 * converted (the cast was undefined behaviour), and so is one that fits
 * but is too much work; the field is not evaluated. */
static void metrics_refuse_a_grid_too_fine_to_count(void **state)
{
	(void)state;
	rw_loads v = single_wheel();
	rw_track t = uniform_track(24e6, 0.0);
	rw_beam beam = rw_track_beam_at(&t, 0.0);
	const double samples[] = {1e-300, 1e-100, 1e-8};
	rw_metrics m;
	for (size_t i = 0; i < sizeof samples / sizeof samples[0]; i++) {
		field_calls = 0;
		assert_int_equal(rw_metrics_compute(counted_field, NULL, &t.def, &v, &beam, 10.0,
		                                    -1.0, 1.0, samples[i], &m),
		                 RW_ERR_RANGE);
		assert_int_equal(field_calls, 0);
	}
	field_calls = 0;
	assert_int_equal(
	    rw_metrics_compute(counted_field, NULL, &t.def, &v, &beam, 10.0, -1.0, 1.0, 1e-3, &m),
	    RW_OK);
	assert_true(field_calls > 2000);
	assert_close(m.max_deflection, 1e-3, 1e-9);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(static_deflection_and_moment_match_zimmermann_within_0_1_percent),
	    cmocka_unit_test(static_metrics_match_the_r65_table),
	    cmocka_unit_test(exact_matches_fourier_integral_within_0_1_percent),
	    cmocka_unit_test(dynamic_amplification_matches_the_table_to_3_figures),
	    cmocka_unit_test(multi_axle_static_profile_is_the_sum_of_zimmermann_lines),
	    cmocka_unit_test(axle_formula_places_the_axles),
	    cmocka_unit_test(paper_speeds_are_far_below_critical),
	    cmocka_unit_test(metrics_refuse_a_nonlinear_support),
	    cmocka_unit_test(metrics_refuse_a_grid_too_fine_to_count),
	};
	return cmocka_run_group_tests_name("exact steady state", tests, NULL, NULL);
}
