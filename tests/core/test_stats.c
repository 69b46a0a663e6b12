/* The iteration statistics (railwave/fe.h's rw_fe_stats_get) count what
 * they say: the steps taken, no iterations where nothing iterates, and on
 * a nonlinear support the iterations each step needed, proved by the cap:
 * a step counted at k iterations fails under a cap of k - 1 (the cap is
 * the rail state's, which the test lowers). The coupled vehicle's contact
 * solves are Newton's method on a problem that is linear with the linear
 * contact law, so each takes one step and one more to see it is done. */
#include "testutil.h"

#include "solve/fe_solver.h"

static rw_fe_stats stats_of(const rw_fe *fe)
{
	rw_fe_stats s;
	rw_fe_stats_get(fe, &s);
	return s;
}

static rw_track track_of(rw_support_law law)
{
	rw_track_def d = rw_track_default_def(); /* R65, 24 MPa, 30 kN s/m^2 */
	d.support.law = law;
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	return t;
}

/* Locomotive D's constant loads at 100 km/h, element 0.1 m, 0.5 ms. */
static rw_fe *loads_d(const rw_track *t)
{
	rw_loads v;
	rw_formula f = {2, 2, 2, 3.0, 7.5, 16.42, 230e3};
	assert_int_equal(rw_loads_from_formula(&v, "D", &f), RW_OK);
	rw_fe_def d = rw_fe_default_def();
	d.speed = 100 / 3.6;
	d.element = 0.1;
	d.dt = 5e-4;
	rw_fe *fe = NULL;
	assert_int_equal(rw_fe_create(&fe, t, &v, &d), RW_OK);
	return fe;
}

static rw_fe *quarter_car_at(const rw_track *t, rw_contact_law contact, double speed)
{
	rw_vehicle_def q = quarter_car();
	rw_coupling_def c = rw_coupling_default_def();
	c.contact = contact;
	c.irregularity.rail_amplitude = 0.5e-3; /* forces that change every step */
	c.irregularity.rail_wavelength = 2.0;
	rw_fe_def d = rw_fe_default_def();
	d.speed = speed;
	rw_fe *fe = NULL;
	assert_int_equal(rw_fe_create_coupled(&fe, t, &q, &c, &d), RW_OK);
	return fe;
}

/* A linear support iterates nothing: the steps are counted (through a
 * rebuild too), the support's and the statics' iterations are zero, and
 * constant loads solve no contacts. */
static void a_linear_support_counts_steps_and_no_iterations(void **state)
{
	(void)state;
	rw_track t = track_of(RW_SUPPORT_LINEAR);
	rw_fe *fe = loads_d(&t);
	rw_fe_stats s = stats_of(fe);
	assert_int_equal(s.steps, 0);
	assert_int_equal(rw_fe_step(fe, 300), RW_OK);
	assert_int_equal(rw_fe_set_max_speed(fe, 150 / 3.6), RW_OK); /* a rebuild */
	assert_int_equal(rw_fe_step(fe, 100), RW_OK);
	s = stats_of(fe);
	assert_int_equal(s.steps, 400);
	assert_int_equal(s.support_steps, 0);
	assert_int_equal(s.support_iters, 0);
	assert_int_equal(s.support_most, 0);
	assert_int_equal(s.statics_iters, 0);
	assert_int_equal(s.contact_solves, 0);
	assert_int_equal(s.contact_iters, 0);
	assert_int_equal(s.contact_most, 0);
	rw_fe_destroy(fe);
}

/* On a tensionless support (the rail lifts ahead of the wheels) under
 * locomotive D from a sudden start, every step iterates: its count is
 * what it needed, for steps early, in the middle and late in 0.1 s: a
 * twin run to the step before with the cap one below that count fails
 * there, and with the cap at it succeeds. Over the run the mean lies
 * between 2 (a step that moves the field checks at least once more) and
 * the most, which is the cap the whole run needs. */
static void a_tensionless_steps_count_is_the_iterations_it_needed(void **state)
{
	(void)state;
	rw_track t = track_of(RW_SUPPORT_TENSIONLESS);
	const int total = 200, probes[3] = {0, 80, 199};
	for (int p = 0; p < 3; p++) {
		rw_fe *a = loads_d(&t), *b = loads_d(&t), *c = loads_d(&t);
		if (probes[p] > 0) {
			assert_int_equal(rw_fe_step(a, probes[p]), RW_OK);
			assert_int_equal(rw_fe_step(b, probes[p]), RW_OK);
			assert_int_equal(rw_fe_step(c, probes[p]), RW_OK);
		}
		const long before = stats_of(a).support_iters;
		assert_int_equal(rw_fe_step(a, 1), RW_OK);
		const int k = (int)(stats_of(a).support_iters - before);
		assert_true(k >= 2);
		b->rail.max_iter = k - 1;
		assert_int_equal(rw_fe_step(b, 1), RW_ERR_NOT_CONVERGED);
		c->rail.max_iter = k;
		assert_int_equal(rw_fe_step(c, 1), RW_OK);
		print_message("step %d took %d iterations\n", probes[p] + 1, k);
		rw_fe_destroy(a);
		rw_fe_destroy(b);
		rw_fe_destroy(c);
	}
	rw_fe *fe = loads_d(&t);
	assert_int_equal(rw_fe_step(fe, total), RW_OK);
	rw_fe_stats s = stats_of(fe);
	assert_int_equal(s.steps, total);
	assert_int_equal(s.support_steps, total);
	const double mean = (double)s.support_iters / (double)s.support_steps;
	print_message("tensionless, locomotive D, 100 km/h: %.2f iterations a step, at most %d; "
	              "statics %d\n",
	              mean, s.support_most, s.statics_iters);
	assert_true(mean >= 2.0 && mean <= s.support_most);
	assert_true(s.statics_iters >= 2); /* the rail lifts at rest: Newton moved it */
	rw_fe *capped = loads_d(&t);
	capped->rail.max_iter = s.support_most;
	assert_int_equal(rw_fe_step(capped, total), RW_OK);
	rw_fe_destroy(capped);
	capped = loads_d(&t);
	capped->rail.max_iter = s.support_most - 1;
	assert_int_equal(rw_fe_step(capped, total), RW_ERR_NOT_CONVERGED);
	rw_fe_destroy(capped);
	rw_fe_destroy(fe);
}

/* The coupled quarter car with the linear contact law on linear track:
 * one contact solve a step, each of one or two Newton iterations (the
 * exact step, then one within the tolerance), two when the forces move;
 * and on tensionless track the support's count is the cap the coupled
 * run needs, as under constant loads. */
static void coupled_contact_solves_are_counted(void **state)
{
	(void)state;
	rw_track lin = track_of(RW_SUPPORT_LINEAR);
	rw_fe *fe = quarter_car_at(&lin, RW_CONTACT_LINEAR, 100 / 3.6);
	assert_int_equal(rw_fe_step(fe, 300), RW_OK);
	rw_fe_stats s = stats_of(fe);
	assert_int_equal(s.steps, 300);
	assert_int_equal(s.contact_solves, 300);
	assert_int_equal(s.contact_most, 2);
	assert_true(s.contact_iters >= 300 && s.contact_iters <= 600);
	assert_int_equal(s.support_steps, 0);
	rw_fe_destroy(fe);

	rw_track tl = track_of(RW_SUPPORT_TENSIONLESS);
	fe = quarter_car_at(&tl, RW_CONTACT_HERTZ, 60 / 3.6);
	assert_int_equal(rw_fe_step(fe, 300), RW_OK);
	s = stats_of(fe);
	print_message("quarter car on tensionless track: %ld contact solves in 300 steps, "
	              "%.2f Newton iterations each, at most %d; support %.2f, at most %d\n",
	              s.contact_solves, (double)s.contact_iters / (double)s.contact_solves,
	              s.contact_most, (double)s.support_iters / (double)s.support_steps,
	              s.support_most);
	assert_true(s.contact_solves >= 300);
	assert_true(s.support_steps > 0 && s.support_most >= 1);
	rw_fe *capped = quarter_car_at(&tl, RW_CONTACT_HERTZ, 60 / 3.6);
	capped->rail.max_iter = s.support_most;
	assert_int_equal(rw_fe_step(capped, 300), RW_OK);
	rw_fe_destroy(capped);
	capped = quarter_car_at(&tl, RW_CONTACT_HERTZ, 60 / 3.6);
	capped->rail.max_iter = s.support_most - 1;
	assert_int_equal(rw_fe_step(capped, 300), RW_ERR_NOT_CONVERGED);
	rw_fe_destroy(capped);
	rw_fe_destroy(fe);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(a_linear_support_counts_steps_and_no_iterations),
	    cmocka_unit_test(a_tensionless_steps_count_is_the_iterations_it_needed),
	    cmocka_unit_test(coupled_contact_solves_are_counted),
	};
	return cmocka_run_group_tests_name("iteration statistics", tests, NULL, NULL);
}
