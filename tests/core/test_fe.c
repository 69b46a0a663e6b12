/* The time-domain finite elements against the exact steady state on uniform
 * track, under refinement, over long runs, through speed changes, and on
 * tracks whose support changes. */
#include "testutil.h"

#include <string.h>

static rw_loads locomotive_a(void)
{
	rw_formula f = {1, 2, 3, 4.6, 11.4, 0.0, 230e3};
	rw_loads v;
	assert_int_equal(rw_loads_from_formula(&v, "A", &f), RW_OK);
	return v;
}

static rw_fe *fe_at(const rw_track *t, const rw_loads *v, double speed, double h, double dt)
{
	rw_fe_def d = rw_fe_default_def();
	d.speed = speed;
	d.element = h;
	d.dt = dt;
	rw_fe *fe;
	assert_int_equal(rw_fe_create(&fe, t, v, &d), RW_OK);
	return fe;
}

/* Largest |w_fe - w_exact| over [from, to] (xi, m), and the exact peak. */
static double error_against_exact(const rw_fe *fe, const rw_steady *st, const rw_loads *v,
                                  double from, double to, double *peak)
{
	double e = 0.0, p = 0.0;
	for (double xi = from; xi <= to; xi += 0.01) {
		rw_point a, b;
		rw_fe_field(fe, xi, &a);
		rw_steady_eval(st, v, xi, &b);
		e = fmax(e, fabs(a.w - b.w));
		p = fmax(p, fabs(b.w));
	}
	*peak = p;
	return e;
}

/* Three speeds, one of them at half the critical speed with 10 % damping,
 * and that speed without damping (reached by a gentle start, since nothing
 * damps the waves of a sudden one): the whole window (inside the absorbing
 * layers) within 1 % of the peak. */
static void fe_matches_exact_at_three_speeds_within_1_percent(void **state)
{
	(void)state;
	rw_loads v = locomotive_a();
	const struct {
		double zeta, alpha, kmh;
	} cases[] = {{-1, 0, 100}, {0.1, 0.5, 0}, {0.1, 0.9, 0}, {0.0, 0.5, 0}};
	for (int i = 0; i < 4; i++) {
		rw_track t = uniform_track(24e6, 0.0);
		rw_beam b = rw_track_beam_at(&t, 0.0);
		t.def.damping =
		    cases[i].zeta < 0 ? 30e3 : cases[i].zeta * rw_beam_critical_damping(&b);
		assert_int_equal(rw_track_init(&t, &t.def), RW_OK);
		b = rw_track_beam_at(&t, 0.0);
		double speed = cases[i].kmh > 0 ? cases[i].kmh / 3.6
		                                : cases[i].alpha * rw_beam_critical_speed(&b);
		rw_steady st;
		assert_int_equal(rw_steady_init(&st, &b, speed), RW_OK);
		rw_fe *fe = fe_at(&t, &v, speed, 0.0, 0.0);
		assert_int_equal(rw_fe_settle(fe), RW_OK);
		double from, to, peak;
		rw_fe_extent(fe, &from, &to);
		double err = error_against_exact(fe, &st, &v, from, to, &peak);
		if (!(err < 0.01 * peak))
			fail_msg("case %d: error %.3g of peak %.3g", i, err, peak);
		rw_metrics mf, me;
		assert_int_equal(rw_fe_metrics(fe, &mf), RW_OK);
		assert_int_equal(rw_steady_metrics(&st, &t.def, &v, &me), RW_OK);
		assert_close(mf.max_deflection, me.max_deflection, 0.01 * me.max_deflection);
		assert_close(mf.max_uplift, me.max_uplift, 0.01 * me.max_deflection);
		assert_close(mf.max_moment, me.max_moment, 0.01 * me.max_moment);
		if (cases[i].zeta == 0.0) /* symmetric field: two equally deep points */
			assert_close(fabs(mf.lag), fabs(me.lag), 1e-3);
		else
			assert_close(mf.lag, me.lag, 1e-3); /* to the millimetre */
		rw_fe_destroy(fe);
	}
}

/* Hermite cubics converge in deflection as h^4. With dt shrinking as h^2
 * the time error keeps the same order, so the observed order over
 * h = L/4 .. L/16 must be near 4; 3.5 allows for pre-asymptotic scatter.
 * (L/4 is the coarsest element the solver accepts.) */
static void fe_error_falls_as_h_to_the_fourth(void **state)
{
	(void)state;
	rw_loads v = single_wheel();
	rw_track t = uniform_track(24e6, 0.2);
	rw_beam b = rw_track_beam_at(&t, 0.0);
	const double L = rw_beam_char_length(&b), speed = 0.3 * rw_beam_critical_speed(&b);
	rw_steady st;
	assert_int_equal(rw_steady_init(&st, &b, speed), RW_OK);
	double err[3], peak;
	for (int r = 0; r < 3; r++) {
		double h = L / (4 << r), dt = 5e-5 * pow(4.0 * h / L, 2);
		rw_fe *fe = fe_at(&t, &v, speed, h, dt);
		assert_int_equal(rw_fe_settle(fe), RW_OK);
		assert_int_equal(rw_fe_step(fe, (int)(0.2 / dt)), RW_OK);
		err[r] = error_against_exact(fe, &st, &v, -4 * L, 4 * L, &peak);
		rw_fe_destroy(fe);
	}
	double order = log2(err[0] / err[2]) / 2.0;
	for (int r = 1; r < 3; r++)
		assert_true(err[r] < err[r - 1] / 8.0); /* never worse than third order */
	if (!(order > 3.5 && order < 4.5))
		fail_msg("observed order %.2f (errors %.3g %.3g %.3g)", order, err[0], err[1],
		         err[2]);
}

/* An element or step beyond rw_fe_limits is refused, not run inaccurately. */
static void too_coarse_a_discretisation_is_refused(void **state)
{
	(void)state;
	rw_loads v = single_wheel();
	rw_track t = uniform_track(24e6, 0.2);
	double h_max, dt_max;
	rw_fe_limits(&t, 30.0, 0.1, &h_max, &dt_max);
	rw_beam b = rw_track_beam_at(&t, 0.0);
	assert_close(h_max, rw_beam_char_length(&b) / 4, 1e-12);
	assert_close(dt_max, 2 * M_PI * sqrt(b.mass / b.modulus) / 8, 1e-12);
	rw_fe_def d = rw_fe_default_def();
	d.speed = 30.0;
	rw_fe *fe;
	d.element = 1.01 * h_max;
	assert_int_equal(rw_fe_create(&fe, &t, &v, &d), RW_ERR_COARSE);
	d.element = 0.1;
	d.dt = 1.01 * dt_max;
	assert_int_equal(rw_fe_create(&fe, &t, &v, &d), RW_ERR_COARSE);
	d.dt = 0.99 * dt_max;
	assert_int_equal(rw_fe_create(&fe, &t, &v, &d), RW_OK);
	rw_fe_destroy(fe);
	d.speed = 300.0; /* now the wheels would cross more than an element a step */
	rw_fe_limits(&t, d.speed, 0.1, &h_max, &dt_max);
	assert_close(dt_max, 0.1 / 300.0, 1e-15);
	assert_int_equal(rw_fe_create(&fe, &t, &v, &d), RW_ERR_COARSE);
}

/* A start too far out for the window's element indices (a long: 1e300 m
 * over a 0.1 m element overflowed it, undefined behaviour) is refused;
 * the bound itself is accepted. */
static void a_start_beyond_reach_is_refused(void **state)
{
	(void)state;
	rw_loads v = single_wheel();
	rw_track t = uniform_track(24e6, 0.2);
	rw_fe_def d = rw_fe_default_def();
	d.speed = 30.0;
	const double refused[] = {1e300, -1e300, 1.01 * RW_FE_MAX_START, NAN};
	for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++) {
		rw_fe *fe = NULL;
		d.start = refused[i];
		assert_int_equal(rw_fe_create(&fe, &t, &v, &d), RW_ERR_RANGE);
		assert_null(fe);
	}
	rw_fe *fe = NULL;
	d.start = -RW_FE_MAX_START;
	assert_int_equal(rw_fe_create(&fe, &t, &v, &d), RW_OK);
	assert_close(rw_fe_position(fe), -RW_FE_MAX_START, 0.0);
	rw_fe_destroy(fe);
}

/* rw_fe_settle_need says before a step what settling takes: no less than
 * the shorter of 16 m/c (eight time constants of the damping) and the
 * window's length over the speed, the steps of dt to it, and whether they
 * fit the budget; a run that cannot fit is refused having done nothing. */
static void settling_beyond_its_budget_is_refused_before_a_step(void **state)
{
	(void)state;
	rw_loads v = locomotive_a();
	rw_track t = uniform_track(24e6, 0.0);
	t.def.damping = 30e3;
	assert_int_equal(rw_track_init(&t, &t.def), RW_OK);
	const double speed = 100 / 3.6;
	rw_fe *fe = fe_at(&t, &v, speed, 0.0, 0.0);
	double need, steps, budget;
	assert_int_equal(rw_fe_settle_need(fe, &need, &steps, &budget), RW_OK);
	rw_fe_view view;
	rw_fe_view_get(fe, &view);
	const double window = (view.nodes - 1) * view.h;
	const double m = t.def.rail.mass + t.def.added_mass;
	assert_close(need, fmin(16.0 * m / t.def.damping, window / speed), 1e-12);
	assert_close(steps, ceil(need / rw_fe_dt(fe)), 0.0);
	assert_int_equal(rw_fe_settle(fe), RW_OK);
	assert_true(rw_fe_time(fe) >= need);
	rw_fe_destroy(fe);
	/* the same run with a step the budget cannot carry to t_min, either
	 * side of the boundary (the window, so need and budget, stay) */
	for (int i = 0; i < 2; i++) {
		double dt = need / (budget * (i ? 1.001 : 0.999));
		fe = fe_at(&t, &v, speed, 0.0, dt);
		double need2, steps2, budget2;
		rw_status want = i ? RW_ERR_SETTLE_BUDGET : RW_OK;
		assert_int_equal(rw_fe_settle_need(fe, &need2, &steps2, &budget2), want);
		assert_close(need2, need, 1e-12);
		assert_close(budget2, budget, 0.0);
		if (i) {
			assert_int_equal(rw_fe_settle(fe), RW_ERR_SETTLE_BUDGET);
			assert_true(rw_fe_time(fe) == 0.0);
		}
		rw_fe_destroy(fe);
	}
}

/* The explorer runs for minutes: after 2 km the window still matches the
 * exact solution (no drift, no reflections piling up). */
static void fe_runs_two_kilometres_without_drift(void **state)
{
	(void)state;
	rw_loads v = locomotive_a();
	rw_track t = uniform_track(24e6, 0.0);
	t.def.damping = 30e3;
	assert_int_equal(rw_track_init(&t, &t.def), RW_OK);
	rw_beam b = rw_track_beam_at(&t, 0.0);
	rw_steady st;
	assert_int_equal(rw_steady_init(&st, &b, 120 / 3.6), RW_OK);
	rw_fe *fe = fe_at(&t, &v, 120 / 3.6, 0.0, 0.0);
	int steps = (int)(2000.0 / (120 / 3.6) / rw_fe_dt(fe));
	assert_int_equal(rw_fe_step(fe, steps), RW_OK);
	assert_true(rw_fe_position(fe) > 1999.0);
	double from, to, peak;
	rw_fe_extent(fe, &from, &to);
	double err = error_against_exact(fe, &st, &v, from, to, &peak);
	assert_true(err < 1e-3 * peak);
	rw_fe_destroy(fe);
}

/* A speed change ramps at the set acceleration and settles on the exact
 * solution of the new speed, in a window resized for it on the way. */
static void speed_ramp_reaches_the_new_steady_state(void **state)
{
	(void)state;
	rw_loads v = single_wheel();
	rw_track t = uniform_track(24e6, 0.2);
	rw_beam b = rw_track_beam_at(&t, 0.0);
	const double v1 = 0.2 * rw_beam_critical_speed(&b), v2 = 0.6 * rw_beam_critical_speed(&b);
	rw_fe_def d = rw_fe_default_def();
	d.speed = v1;
	d.accel = 2000.0;
	rw_fe *fe;
	assert_int_equal(rw_fe_create(&fe, &t, &v, &d), RW_OK);
	assert_close(rw_fe_max_speed(fe), v1, 1e-12);
	assert_int_equal(rw_fe_step(fe, 50), RW_OK);
	double x = rw_fe_position(fe), dt1 = rw_fe_dt(fe);
	assert_int_equal(rw_fe_set_max_speed(fe, v2), RW_OK);
	assert_close(rw_fe_position(fe), x, 1e-12);
	assert_true(rw_fe_dt(fe) < dt1); /* the automatic step follows the speed */
	rw_fe_set_speed(fe, v2);
	assert_close(rw_fe_max_speed(fe), v2, 1e-12);
	rw_fe_set_speed(fe, 2 * v2); /* a target alone does not resize the window */
	assert_close(rw_fe_max_speed(fe), v2, 1e-12);
	rw_fe_set_speed(fe, v2);
	assert_int_equal(rw_fe_step(fe, 10), RW_OK);
	assert_close(rw_fe_speed(fe), v1 + 2000.0 * 10 * rw_fe_dt(fe), 1e-9);
	assert_int_equal(rw_fe_settle(fe), RW_OK);
	assert_close(rw_fe_speed(fe), v2, 1e-12);
	rw_steady st;
	assert_int_equal(rw_steady_init(&st, &b, v2), RW_OK);
	double from, to, peak;
	rw_fe_extent(fe, &from, &to);
	assert_true(error_against_exact(fe, &st, &v, from, to, &peak) < 0.01 * peak);
	rw_fe_destroy(fe);
}

/* Deflection under the wheel at x after running there from start. */
static double w_under_wheel(const rw_track *t, double start, double x, double h)
{
	rw_loads v = single_wheel();
	rw_fe_def d = rw_fe_default_def();
	d.start = start;
	d.speed = 100 / 3.6;
	d.element = h;
	rw_fe *fe;
	assert_int_equal(rw_fe_create(&fe, t, &v, &d), RW_OK);
	int steps = (int)floor((x - start) / d.speed / rw_fe_dt(fe));
	assert_int_equal(rw_fe_step(fe, steps), RW_OK);
	rw_point p;
	rw_fe_eval(fe, rw_fe_position(fe), &p);
	double w = p.w;
	rw_fe_destroy(fe);
	return w;
}

static double exact_static_w(double modulus, double damping, double speed)
{
	rw_track t = uniform_track(modulus, 0.0);
	rw_beam b = rw_track_beam_at(&t, 0.0);
	b.damping = damping;
	rw_steady st;
	assert_int_equal(rw_steady_init(&st, &b, speed), RW_OK);
	rw_loads v = single_wheel();
	rw_point p;
	rw_steady_eval(&st, &v, 0.0, &p);
	return p.w;
}

/* Soft-to-stiff transition (24 -> 92 MPa at x = 60 m): 20 m either side the
 * wheel sees the local exact value; at the change the result converges. */
static void transition_matches_local_exact_and_converges(void **state)
{
	(void)state;
	rw_track_def d = rw_track_default_def();
	d.segment_count = 1;
	d.segments[0] = (rw_segment){60.0, 92e6, -1.0};
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	assert_false(rw_track_is_uniform(&t));
	const double v = 100 / 3.6;
	double before = w_under_wheel(&t, 0.0, 40.0, 0.0);
	double after = w_under_wheel(&t, 0.0, 80.0, 0.0);
	assert_close(before, exact_static_w(24e6, d.damping, v), 0.005 * before);
	assert_close(after, exact_static_w(92e6, d.damping, v), 0.005 * after);
	/* at the change: successive differences shrink under halving h */
	double w1 = w_under_wheel(&t, 20.0, 60.0, 0.2);
	double w2 = w_under_wheel(&t, 20.0, 60.0, 0.1);
	double w3 = w_under_wheel(&t, 20.0, 60.0, 0.05);
	assert_true(w3 < before && w3 > after);
	assert_true(fabs(w3 - w2) < 0.5 * fabs(w2 - w1));
	assert_true(fabs(w3 - w2) < 1e-3 * w3);
}

/* Jointed rail every 25 m: mid-rail the wheel sees plain track; over a joint
 * the softer support deflects more; the joint result converges. */
static void jointed_track_matches_mid_rail_and_converges(void **state)
{
	(void)state;
	rw_track_def d = rw_track_default_def();
	d.joints.spacing = 25.0;
	d.joints.offset = 0.0;
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	const double v = 100 / 3.6;
	double mid = w_under_wheel(&t, 30.0, 62.5, 0.0);
	assert_close(mid, exact_static_w(d.modulus, d.damping, v), 0.002 * mid);
	double w1 = w_under_wheel(&t, 50.0, 75.0, 0.2);
	double w2 = w_under_wheel(&t, 50.0, 75.0, 0.1);
	double w3 = w_under_wheel(&t, 50.0, 75.0, 0.05);
	assert_true(w3 > 1.05 * mid);
	assert_true(fabs(w3 - w2) < 0.5 * fabs(w2 - w1));
	assert_true(fabs(w3 - w2) < 1e-3 * w3);
}

/* Changing the track under a running vehicle (summer to winter) settles on
 * the exact solution of the new track. */
static void season_change_mid_run_settles_on_new_exact(void **state)
{
	(void)state;
	rw_loads v = locomotive_a();
	rw_track summer = uniform_track(24e6, 0.0), winter = uniform_track(92e6, 0.0);
	summer.def.damping = winter.def.damping = 30e3;
	assert_int_equal(rw_track_init(&summer, &summer.def), RW_OK);
	assert_int_equal(rw_track_init(&winter, &winter.def), RW_OK);
	rw_fe *fe = fe_at(&summer, &v, 100 / 3.6, 0.0, 0.0);
	assert_int_equal(rw_fe_step(fe, 200), RW_OK);
	double x = rw_fe_position(fe);
	assert_int_equal(rw_fe_set_track(fe, &winter), RW_OK);
	assert_close(rw_fe_position(fe), x, 1e-12);
	assert_int_equal(rw_fe_settle(fe), RW_OK);
	rw_beam b = rw_track_beam_at(&winter, 0.0);
	rw_steady st;
	assert_int_equal(rw_steady_init(&st, &b, 100 / 3.6), RW_OK);
	double from, to, peak;
	rw_fe_extent(fe, &from, &to);
	assert_true(error_against_exact(fe, &st, &v, from, to, &peak) < 0.01 * peak);
	rw_fe_destroy(fe);
}

/* The FE model is linear: the field of all the wheels equals the sum of the
 * fields with one wheel loaded at a time (the others kept at zero load, so
 * every run has the same window), through shifts and a varying track. */
static void fe_field_is_the_sum_of_single_wheel_fields(void **state)
{
	(void)state;
	rw_track_def d = rw_track_default_def();
	d.joints.spacing = 25.0;
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	rw_loads all = locomotive_a();
	const int steps = 600;
	rw_fe *fe = fe_at(&t, &all, 100 / 3.6, 0.0, 0.0);
	assert_int_equal(rw_fe_step(fe, steps), RW_OK);
	double from, to;
	rw_fe_extent(fe, &from, &to);
	enum { N = 400 };
	double sum[N] = {0}, ref[N], peak = 0.0;
	for (int i = 0; i < N; i++) {
		rw_point p;
		rw_fe_field(fe, from + (to - from) * i / (N - 1), &p);
		ref[i] = p.w;
		peak = fmax(peak, fabs(p.w));
	}
	rw_fe_destroy(fe);
	for (int j = 0; j < all.wheel_count; j++) {
		rw_loads one = all;
		for (int k = 0; k < one.wheel_count; k++)
			one.wheels[k].load = k == j ? all.wheels[k].load : 0.0;
		fe = fe_at(&t, &one, 100 / 3.6, 0.0, 0.0);
		assert_int_equal(rw_fe_step(fe, steps), RW_OK);
		for (int i = 0; i < N; i++) {
			rw_point p;
			rw_fe_field(fe, from + (to - from) * i / (N - 1), &p);
			sum[i] += p.w;
		}
		rw_fe_destroy(fe);
	}
	for (int i = 0; i < N; i++)
		assert_close(sum[i], ref[i], 1e-9 * peak); /* rounding only */
}

/* Same inputs, same bits: two runs over a random, jointed track. */
static void identical_runs_give_identical_bytes(void **state)
{
	(void)state;
	rw_track_def d = rw_track_default_def();
	d.random.enabled = true;
	d.random.seed = 42;
	d.joints.spacing = 25.0;
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	rw_loads v = locomotive_a();
	double trace[2][400];
	rw_fe_view view[2];
	rw_fe *fe[2];
	for (int r = 0; r < 2; r++) {
		fe[r] = fe_at(&t, &v, 100 / 3.6, 0.0, 0.0);
		for (int i = 0; i < 400; i++) {
			assert_int_equal(rw_fe_step(fe[r], 10), RW_OK);
			rw_point p;
			rw_fe_eval(fe[r], rw_fe_position(fe[r]), &p);
			trace[r][i] = p.w;
		}
		rw_fe_view_get(fe[r], &view[r]);
	}
	assert_memory_equal(trace[0], trace[1], sizeof trace[0]);
	assert_int_equal(view[0].nodes, view[1].nodes);
	assert_memory_equal(view[0].dof, view[1].dof, 2 * (size_t)view[0].nodes * sizeof(double));
	rw_fe_destroy(fe[0]);
	rw_fe_destroy(fe[1]);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(fe_matches_exact_at_three_speeds_within_1_percent),
	    cmocka_unit_test(fe_error_falls_as_h_to_the_fourth),
	    cmocka_unit_test(too_coarse_a_discretisation_is_refused),
	    cmocka_unit_test(a_start_beyond_reach_is_refused),
	    cmocka_unit_test(settling_beyond_its_budget_is_refused_before_a_step),
	    cmocka_unit_test(fe_runs_two_kilometres_without_drift),
	    cmocka_unit_test(speed_ramp_reaches_the_new_steady_state),
	    cmocka_unit_test(transition_matches_local_exact_and_converges),
	    cmocka_unit_test(jointed_track_matches_mid_rail_and_converges),
	    cmocka_unit_test(season_change_mid_run_settles_on_new_exact),
	    cmocka_unit_test(fe_field_is_the_sum_of_single_wheel_fields),
	    cmocka_unit_test(identical_runs_give_identical_bytes),
	};
	return cmocka_run_group_tests_name("time-domain finite elements", tests, NULL, NULL);
}
