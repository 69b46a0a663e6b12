/* The exact steady state of a smeared track of any structure
 * (solve/steady_track.c): the paper's track through rw_steady_init_track
 * is rw_steady_init's to the bit; the general polynomial on the Winkler
 * layer meets the quartic's independent root finder; a layered track at
 * rest is Zimmermann's on its static modulus and tends to it at order 1 in
 * the speed (2 undamped); stiff pads on a vanishing sleeper tend to the Winkler layer,
 * a Timoshenko rail of growing area to Euler-Bernoulli, at order 1; the
 * field satisfies the rail's two equations and the pads carry the load;
 * the undamped track's real roots go where vanishing damping puts them;
 * the metrics of a structured field read psi' and the pads' force. The
 * quadratures of tests/track/reference.py are tests/track/track_test.py's. */
#include "testutil.h"

#include "layered.h"

#include "freq/local.h"
#include "solve/steady_local.h"

#include <float.h>

static rw_track_def layered_def(void)
{
	return layered_track_def(RW_SLEEPERS_SMEARED, RW_RAIL_EULER_BERNOULLI);
}

static rw_track track_of(const rw_track_def *d)
{
	rw_track t;
	assert_int_equal(rw_track_init(&t, d), RW_OK);
	return t;
}

static rw_steady steady_of(const rw_track_def *d, double speed)
{
	rw_track t = track_of(d);
	rw_steady st;
	assert_int_equal(rw_steady_init_track(&st, &t, speed), RW_OK);
	return st;
}

static rw_point at(const rw_steady *st, double xi)
{
	rw_loads v = single_wheel();
	rw_point p;
	rw_steady_eval(st, &v, xi, &p);
	return p;
}

/* The largest |difference| in w over xi in [-6, 6] m relative to b's peak. */
static double distance(const rw_steady *a, const rw_steady *b)
{
	double worst = 0.0, peak = 0.0;
	for (double xi = -6.0; xi <= 6.0; xi += 0.0625) {
		rw_point p = at(a, xi), q = at(b, xi);
		worst = fmax(worst, fabs(p.w - q.w));
		peak = fmax(peak, fabs(q.w));
	}
	return worst / peak;
}

static void paper_track_through_the_track_is_rw_steady_init_to_the_bit(void **state)
{
	(void)state;
	const double speeds[] = {0.0, 30.0, 150.0};
	for (int i = 0; i < 3; i++) {
		rw_track t = uniform_track(24e6, 0.1);
		rw_beam b = rw_track_beam_at(&t, 0.0);
		rw_steady a, c;
		assert_int_equal(rw_steady_init(&a, &b, speeds[i]), RW_OK);
		assert_int_equal(rw_steady_init_track(&c, &t, speeds[i]), RW_OK);
		assert_false(c.structured);
		assert_memory_equal(a.root_re, c.root_re, 4 * sizeof(double));
		assert_memory_equal(a.root_im, c.root_im, 4 * sizeof(double));
		assert_memory_equal(a.res_re, c.res_re, 4 * sizeof(double));
		assert_memory_equal(a.res_im, c.res_im, 4 * sizeof(double));
		for (double xi = -3.0; xi < 3.0; xi += 0.7) {
			rw_point p = at(&a, xi), q = at(&c, xi);
			assert_true(p.w == q.w && p.d2w == q.d2w && p.d3w == q.d3w);
		}
	}
}

/* The general polynomial (Aberth-Ehrlich, numeric/poly.c) on the Winkler
 * layer against the quartic's own roots (Durand-Kerner, steady.c), below
 * and above the critical speed, to rounding amplified by the roots'
 * conditioning (1e-11 of the peak, w to w'''). */
static void general_polynomial_on_the_winkler_layer_meets_the_quartic(void **state)
{
	(void)state;
	const double alphas[] = {0.0, 0.5, 0.9, 1.0, 1.3};
	for (int i = 0; i < 5; i++) {
		rw_track t = uniform_track(24e6, 0.1);
		rw_beam b = rw_track_beam_at(&t, 0.0);
		const double v = alphas[i] * rw_beam_critical_speed(&b);
		rw_steady a, g;
		assert_int_equal(rw_steady_init(&a, &b, v), RW_OK);
		rw_local l;
		rw_local_at(&t, 0.0, &l);
		assert_int_equal(rw_steady_init_local(&g, &l, &b, v), RW_OK);
		assert_true(g.structured && g.roots == 4 && g.up == 2);
		assert_close(g.critical_speed / rw_beam_critical_speed(&b), 1.0, 1e-12);
		double peak[4] = {0.0}, worst[4] = {0.0};
		for (double xi = -8.0; xi <= 8.0; xi += 0.1) {
			rw_point p = at(&a, xi), q = at(&g, xi);
			const double pv[4] = {p.w, p.dw, p.d2w, p.d3w}, qv[4] = {q.w, q.dw, q.d2w, q.d3w};
			for (int k = 0; k < 4; k++) {
				peak[k] = fmax(peak[k], fabs(pv[k]));
				worst[k] = fmax(worst[k], fabs(pv[k] - qv[k]));
			}
		}
		for (int k = 0; k < 4; k++)
			assert_close(worst[k], 0.0, 1e-11 * peak[k]);
	}
}

/* At v = 0 the speed's terms vanish: Zimmermann's deflection on the static
 * modulus to rounding; as v grows the dashpots enter as v, the inertia as
 * v^2. */
static void layered_track_at_low_speed_tends_to_the_static_solution_at_orders_one_and_two(void **state)
{
	(void)state;
	rw_track_def d = layered_def();
	const double k = d.modulus, ei = d.rail.ei, l = pow(4.0 * ei / k, 0.25);
	rw_steady st = steady_of(&d, 0.0);
	for (double xi = -3.0; xi <= 3.0; xi += 0.25) {
		const double u = fabs(xi) / l;
		const double want = WHEEL_LOAD / (2.0 * k * l) * exp(-u) * (cos(u) + sin(u));
		assert_close(at(&st, xi).w, want, 1e-13 * WHEEL_LOAD / (2.0 * k * l));
		/* at rest the pads carry k w */
		assert_close(at(&st, xi).reaction, k * want, 1e-12 * WHEEL_LOAD / l);
	}
	/* the dashpots' c v w' enters at order 1, the masses' m v^2 w'' at 2 */
	for (int damped = 1; damped >= 0; damped--) {
		if (!damped)
			d.layers.pad.damping = d.layers.ballast.damping = 0.0;
		double prev = 0.0;
		for (double v = 8.0; v >= 0.5; v /= 2.0) {
			rw_steady m = steady_of(&d, v);
			double err = distance(&m, &st);
			if (prev > 0.0)
				assert_close(log2(prev / err), damped ? 1.0 : 2.0, 0.05);
			prev = err;
		}
	}
}

/* Pads stiffer and stiffer (k_p = K k_seat), a sleeper lighter and lighter
 * (m_s / K) and the ballast's dashpot c d: the smeared seat
 * k_p (k_b - m_s w^2) / (k_p + k_b - m_s w^2) / d tends to the Winkler
 * layer's k + i w c at order 1 in 1 / K. */
static void stiff_pads_on_a_vanishing_sleeper_tend_to_the_winkler_layer(void **state)
{
	(void)state;
	rw_track w = uniform_track(24e6, 0.2);
	rw_steady ws;
	rw_beam b = rw_track_beam_at(&w, 0.0);
	const double v = 0.7 * rw_beam_critical_speed(&b);
	assert_int_equal(rw_steady_init(&ws, &b, v), RW_OK);
	double prev = 0.0;
	for (double big = 1e2; big <= 1e4; big *= 10.0) {
		rw_track_def d = layered_def();
		const double seat = 24e6 * d.sleeper_spacing;
		d.layers.pad = (rw_layer){big * seat, 0.0, 0.0};
		d.layers.ballast = (rw_layer){1.0 / (1.0 / seat - 1.0 / (big * seat)),
		                              w.def.damping * d.sleeper_spacing, 0.0};
		d.layers.sleeper_mass = 10.0 / big;
		d.modulus = 24e6;
		rw_steady st = steady_of(&d, v);
		double err = distance(&st, &ws);
		if (prev > 0.0)
			assert_close(prev / err, 10.0, 0.3);
		prev = err;
	}
	assert_true(prev < 1e-4);
}

/* kGA grows and rho I falls with the area (EI and m held): the Timoshenko
 * steady state tends to Euler-Bernoulli's at order 1 in 1 / A. */
static void timoshenko_steady_state_tends_to_euler_bernoullis(void **state)
{
	(void)state;
	rw_track_def d = layered_def();
	rw_steady eb = steady_of(&d, 150.0);
	d.rail_model = RW_RAIL_TIMOSHENKO;
	double prev = 0.0;
	for (int k = 1; k <= 3; k++) {
		d.rail.area = 82.65e-4 * pow(10.0, k);
		rw_steady st = steady_of(&d, 150.0);
		double err = distance(&st, &eb);
		if (prev > 0.0)
			assert_close(prev / err, 10.0, 0.2);
		prev = err;
	}
}

/* Away from the load the field satisfies, in the moving frame (d/dt =
 * -v d/dxi), EI psi'' + kGA (w' - psi) - rho I v^2 psi'' = 0 and
 * kGA (w'' - psi') - m v^2 w'' - q = 0, q the pads' force, each to
 * rounding of its largest term; and the pads carry the load: the integral
 * of q over xi is P (the inertia terms integrate to zero), by Simpson's
 * rule on both sides of the load, where q jumps (the dashpots follow w',
 * which has a kink), to 1e-7. */
static void structured_field_satisfies_the_rails_equations_and_carries_the_load(void **state)
{
	(void)state;
	for (int m = 0; m < 2; m++) {
		rw_track_def d = layered_def();
		d.rail_model = m ? RW_RAIL_TIMOSHENKO : RW_RAIL_EULER_BERNOULLI;
		const double v = 120.0;
		rw_steady st = steady_of(&d, v);
		double kga = HUGE_VAL, rhoi = 0.0;
		if (m)
			rw_track_timoshenko(&d, &kga, &rhoi);
		const double ei = d.rail.ei, mass = d.rail.mass;
		for (double xi = -4.0; xi <= 4.0; xi += 0.37) {
			rw_point p = at(&st, xi);
			if (m) {
				const double t1 = ei * p.dcurvature, t2 = kga * (p.dw - p.rotation);
				const double t3 = rhoi * v * v * p.dcurvature;
				const double scale = fmax(fabs(t1), fmax(fabs(t2), fabs(t3)));
				assert_close(t1 + t2 - t3, 0.0, 1e-9 * scale);
				const double s1 = kga * (p.d2w - p.curvature), s2 = mass * v * v * p.d2w;
				const double s3 = p.reaction;
				const double sc = fmax(fabs(s1), fmax(fabs(s2), fabs(s3)));
				assert_close(s1 - s2 - s3, 0.0, 1e-9 * sc);
			} else {
				/* -EI w'''' = ... : EI w'''' + m v^2 w'' + q = 0, w'''' from
				 * the curvature's second difference */
				const double h = 1e-3;
				const double w4 = (at(&st, xi + h).d2w - 2.0 * p.d2w + at(&st, xi - h).d2w) / (h * h);
				const double a1 = ei * w4, a2 = mass * v * v * p.d2w, a3 = p.reaction;
				const double sc = fmax(fabs(a1), fmax(fabs(a2), fabs(a3)));
				assert_close(a1 + a2 + a3, 0.0, 1e-5 * sc);
			}
		}
		/* the integral of the pads' force */
		double total = 0.0;
		const int n = 40000;
		const double len = 40.0, h = len / n;
		for (int side = -1; side <= 1; side += 2)
			for (int i = 0; i <= n; i++) {
				const double xi = side * (i == 0 ? 1e-12 : i * h);
				const double wgt = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
				total += wgt * at(&st, xi).reaction * h / 3.0;
			}
		assert_close(total, WHEEL_LOAD, 1e-7 * WHEEL_LOAD);
	}
}

/* Undamped, the sleepers' branch meets the load at any speed (its phase
 * speed falls to 0): its real roots go where a vanishing damping puts
 * them, so the field is the limit of the damped ones. */
static void undamped_track_is_the_limit_of_vanishing_damping(void **state)
{
	(void)state;
	rw_track_def d = layered_def();
	d.layers.pad.damping = d.layers.ballast.damping = 0.0;
	rw_steady free = steady_of(&d, 300.0);
	rw_steady damped[2];
	for (int i = 0; i < 2; i++) {
		d.layers.pad.damping = d.layers.ballast.damping = i ? 1e-3 : 1e-1;
		damped[i] = steady_of(&d, 300.0);
	}
	const double e1 = distance(&damped[0], &free), e2 = distance(&damped[1], &free);
	assert_true(e1 < 1e-5);
	assert_close(e1 / e2, 100.0, 5.0); /* the damping's effect is linear in it */
	/* and at or above the critical speed it is refused */
	d.layers.pad.damping = d.layers.ballast.damping = 0.0;
	rw_track t = track_of(&d);
	double vcr;
	assert_int_equal(rw_track_critical_speed(&d, d.modulus, &vcr), RW_OK);
	rw_steady st;
	assert_int_equal(rw_steady_init_track(&st, &t, vcr), RW_ERR_UNDAMPED_CRITICAL);
	assert_int_equal(rw_steady_init_track(&st, &t, 0.99 * vcr), RW_OK);
}

static void steady_state_refuses_what_has_none(void **state)
{
	(void)state;
	rw_steady st;
	rw_track_def d = layered_def();
	d.layers.sleepers = RW_SLEEPERS_DISCRETE;
	rw_track t = track_of(&d);
	assert_int_equal(rw_steady_init_track(&st, &t, 30.0), RW_ERR_RANGE);
	assert_non_null(strstr(rw_status_why(RW_ERR_RANGE), "sleepers discrete"));
	d = layered_def();
	d.layers.pad.loss_factor = 0.2;
	t = track_of(&d);
	assert_int_equal(rw_steady_init_track(&st, &t, 30.0), RW_ERR_RANGE);
	assert_non_null(strstr(rw_status_why(RW_ERR_RANGE), "pad loss factor 0.2"));
	d = layered_def();
	d.segment_count = 1;
	d.segments[0] = (rw_segment){10.0, 40e6, -1.0};
	t = track_of(&d);
	assert_int_equal(rw_steady_init_track(&st, &t, 30.0), RW_ERR_NOT_UNIFORM);
	d = layered_def();
	d.rail_model = RW_RAIL_TIMOSHENKO;
	t = track_of(&d);
	assert_int_equal(rw_steady_init_track(&st, &t, 2500.0), RW_ERR_RANGE);
	assert_non_null(strstr(rw_status_why(RW_ERR_RANGE), "shear and bar wave speeds"));
}

/* The metrics of a structured field: the moment from psi' (Timoshenko), the
 * pressure and the seat load from the pads' force (layers), against a
 * fine scan of the field (the metrics refine by root finding, so they
 * reach at least the scan's extremes and no more than rounding past the
 * scan's step's worth); the critical speed is the track's. */
static void metrics_of_a_structured_field_read_psi_prime_and_the_pads_force(void **state)
{
	(void)state;
	rw_track_def d = layered_def();
	d.rail_model = RW_RAIL_TIMOSHENKO;
	rw_steady st = steady_of(&d, 200.0);
	rw_loads v = single_wheel();
	rw_metrics m;
	assert_int_equal(rw_steady_metrics(&st, &d, &v, &m), RW_OK);
	double mmax = -HUGE_VAL, mmin = HUGE_VAL, qmax = -HUGE_VAL, d2 = -HUGE_VAL;
	for (double xi = -10.0; xi <= 10.0; xi += 1e-4) {
		rw_point p = at(&st, xi);
		mmax = fmax(mmax, -d.rail.ei * p.curvature);
		mmin = fmin(mmin, -d.rail.ei * p.curvature);
		qmax = fmax(qmax, p.reaction);
		d2 = fmax(d2, -d.rail.ei * p.d2w);
	}
	assert_true(m.max_moment >= mmax && m.max_moment < mmax * (1.0 + 1e-6));
	assert_true(m.min_moment <= mmin && m.min_moment > mmin * (1.0 + 1e-6));
	assert_true(fabs(m.max_moment - d2) > 1e-3 * d2); /* not -EI w'' */
	assert_true(m.max_pressure >= qmax && m.max_pressure < qmax * (1.0 + 1e-9));
	assert_close(m.max_seat_load, m.max_pressure * d.sleeper_spacing, 0.0);
	double vcr;
	assert_int_equal(rw_track_critical_speed(&d, d.modulus, &vcr), RW_OK);
	assert_close(m.critical_speed, vcr, 0.0);
	assert_close(m.critical_speed, st.critical_speed, 1e-12 * vcr);
}

/* rw_quantities_at reads what the track's structure fills and nothing
 * else: the paper's track w'' and k w, whatever the new fields hold. */
static void quantities_read_the_fields_of_the_structure(void **state)
{
	(void)state;
	rw_point p = {.w = 1e-3, .dw = 0.0, .d2w = 2e-3, .d3w = 0.0, .modulus = 24e6,
	              .rotation = 9.0, .curvature = 5e-3, .dcurvature = 9.0, .reaction = 7e4};
	rw_track_def d = rw_track_default_def();
	rw_quantities q = rw_quantities_at(&d, &p);
	assert_true(q.moment == -d.rail.ei * 2e-3 && q.pressure == 24e6 * 1e-3);
	d.rail_model = RW_RAIL_TIMOSHENKO;
	q = rw_quantities_at(&d, &p);
	assert_true(q.moment == -d.rail.ei * 5e-3 && q.pressure == 24e6 * 1e-3);
	d = layered_def();
	q = rw_quantities_at(&d, &p);
	assert_true(q.moment == -d.rail.ei * 5e-3 && q.pressure == 7e4);
	assert_true(q.seat_load == 7e4 * d.sleeper_spacing);
}

/* The decay lengths bound the field: beyond them |w| stays below ratio
 * times w under the load, and they are not much longer than that (at 0.7
 * of them it is still above), whatever a slow load's far sleeper roots
 * (of negligible weight) would say alone. */
static void decay_lengths_bound_the_field(void **state)
{
	(void)state;
	rw_track_def d = layered_def();
	const double speeds[] = {5.0, 200.0, 600.0};
	for (int i = 0; i < 3; i++) {
		rw_steady st = steady_of(&d, speeds[i]);
		assert_true(st.roots == 6);
		double ahead, behind;
		rw_steady_decay(&st, 1e-4, &ahead, &behind);
		const double level = 1e-4 * at(&st, 0.0).w;
		for (int side = -1; side <= 1; side += 2) {
			const double r = side > 0 ? ahead : behind;
			double beyond = 0.0, before = 0.0;
			for (double x = 0.7 * r; x < r + 10.0; x += 1e-3) {
				const double w = fabs(at(&st, side * x).w);
				if (x >= r)
					beyond = fmax(beyond, w);
				else
					before = fmax(before, w);
			}
			assert_true(beyond <= level);
			assert_true(before > level);
		}
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(paper_track_through_the_track_is_rw_steady_init_to_the_bit),
	    cmocka_unit_test(general_polynomial_on_the_winkler_layer_meets_the_quartic),
	    cmocka_unit_test(layered_track_at_low_speed_tends_to_the_static_solution_at_orders_one_and_two),
	    cmocka_unit_test(stiff_pads_on_a_vanishing_sleeper_tend_to_the_winkler_layer),
	    cmocka_unit_test(timoshenko_steady_state_tends_to_euler_bernoullis),
	    cmocka_unit_test(structured_field_satisfies_the_rails_equations_and_carries_the_load),
	    cmocka_unit_test(undamped_track_is_the_limit_of_vanishing_damping),
	    cmocka_unit_test(steady_state_refuses_what_has_none),
	    cmocka_unit_test(metrics_of_a_structured_field_read_psi_prime_and_the_pads_force),
	    cmocka_unit_test(quantities_read_the_fields_of_the_structure),
	    cmocka_unit_test(decay_lengths_bound_the_field),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
