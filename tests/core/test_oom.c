/* Failure injection, as Lua's ltests.c does it: an allocator installed
 * through rw_set_allocator makes the k-th allocation of a call fail, for
 * every k from 1 to the number N that a successful call makes. Every
 * create, init and rebuild of the public API must then return
 * RW_ERR_NOMEM, leave what it was given as it was, and hold no block once
 * whatever it returned is destroyed (counted here; LeakSanitizer counts too
 * in the sanitizer build). */
#include "testutil.h"

#include "oom.h"

#include <stdlib.h>

static const char *status_text(int st) { return rw_status_message((rw_status)st); }

#define CHECK(c) oom_every_allocation(c, #c, RW_ERR_NOMEM, status_text)

/* ------------------------------------------------------------ fixtures */

static const double profile_x[] = {0.0, 0.5, 1.0, 1.5, 2.0};
static const double profile_z[] = {0.0, 1e-4, 0.0, -1e-4, 0.0};

/* Every irregularity that takes memory: a measured profile, a random one
 * of FRA class 4, and dipped joints. */
static rw_irregularity_def every_irregularity(void)
{
	rw_irregularity_def d = rw_irregularity_default_def();
	d.profile_count = 5;
	d.profile_x = profile_x;
	d.profile_z = profile_z;
	d.track_class = 4;
	d.seed = 7;
	d.joint_dip = 0.002;
	return d;
}

static rw_track jointed_track(double spacing)
{
	rw_track_def d = rw_track_default_def();
	d.joints.spacing = spacing;
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	return t;
}

/* A track of two foundations on a tensionless support: the window is not
 * uniform and the support nonlinear, so every block of the window is
 * taken. */
static rw_track varied_nonlinear_track(void)
{
	rw_track_def d = rw_track_default_def();
	d.segment_count = 1;
	d.segments[0] = (rw_segment){.x = 5.0, .modulus = 40e6, .damping = -1.0};
	d.support.law = RW_SUPPORT_TENSIONLESS;
	rw_track t;
	rw_status st = rw_track_init(&t, &d);
	if (st != RW_OK)
		fail_msg("varied track: %s", rw_status_message(st));
	return t;
}

/* A layered track (pads, sleepers, ballast) of the kind given on the
 * Timoshenko rail; varied: jointed, so that every seat has its own layers
 * (and, discrete, with an element that does not divide the spacing, each
 * sleeper inside an element). */
static rw_track layered_track(rw_sleepers kind, bool varied)
{
	rw_track_def d = rw_track_default_def();
	d.rail_model = RW_RAIL_TIMOSHENKO;
	d.layers.enabled = true;
	d.layers.pad = (rw_layer){150e6, 30e3, 0.0};
	d.layers.sleeper_mass = 135.0;
	d.layers.ballast = (rw_layer){30e6, 50e3, 0.0};
	d.layers.sleepers = kind;
	d.modulus = rw_layers_modulus(&d.layers, d.sleeper_spacing);
	if (varied)
		d.joints.spacing = 25.0;
	rw_track t;
	rw_status st = rw_track_init(&t, &d);
	if (st != RW_OK)
		fail_msg("layered track: %s", rw_status_why(st));
	return t;
}

static rw_fe_def quick_def(void)
{
	rw_fe_def d = rw_fe_default_def();
	d.speed = 60.0 / 3.6;
	return d;
}

static rw_coupling_def rough_coupling(void)
{
	rw_coupling_def c = rw_coupling_default_def();
	c.irregularity = every_irregularity();
	return c;
}

static rw_fe *coupled_fe(const rw_track *t)
{
	rw_vehicle_def v = vehicle_d();
	rw_coupling_def c = rough_coupling();
	rw_fe_def d = quick_def();
	rw_fe *fe = NULL;
	rw_status st = rw_fe_create_coupled(&fe, t, &v, &c, &d);
	if (st != RW_OK)
		fail_msg("rw_fe_create_coupled: %s", rw_status_message(st));
	return fe;
}

/* What a failed rebuild must have left as it was. */
typedef struct fe_snapshot {
	double t, x, v, h, rail;
	int wheels, law;
	bool coupled;
} fe_snapshot;

static fe_snapshot snapshot(const rw_fe *fe)
{
	fe_snapshot s = {rw_fe_time(fe),
	                 rw_fe_position(fe),
	                 rw_fe_speed(fe),
	                 rw_fe_element(fe),
	                 0.0,
	                 rw_fe_loads(fe)->wheel_count,
	                 (int)rw_fe_track(fe)->def.support.law,
	                 rw_fe_vehicle(fe) != NULL};
	rw_irregularity *ir = rw_fe_irregularity(fe);
	if (ir) /* at a joint of the old track (spacing 25 m), not of the new */
		s.rail = rw_irregularity_rail(ir, 50.0);
	return s;
}

/* After a failure, fe is as it was and still runs; after a success it runs
 * too. */
static void check_left_as_it_was(rw_fe *fe, const fe_snapshot *before, rw_status st)
{
	if (st != RW_OK) {
		fe_snapshot now = snapshot(fe);
		assert_close(now.t, before->t, 0.0);
		assert_close(now.x, before->x, 0.0);
		assert_close(now.v, before->v, 0.0);
		assert_close(now.h, before->h, 0.0);
		assert_close(now.rail, before->rail, 0.0);
		assert_int_equal(now.wheels, before->wheels);
		assert_int_equal(now.law, before->law);
		assert_int_equal(now.coupled, before->coupled);
	}
	assert_int_equal(rw_fe_step(fe, 20), RW_OK);
}

/* --------------------------------------------------------------- cases */

static int irregularity_create(void)
{
	rw_irregularity_def d = every_irregularity();
	rw_joints j = {.spacing = 25.0, .offset = 0.0};
	rw_irregularity *ir = (rw_irregularity *)&d; /* must become NULL on failure */
	oom_arm();
	rw_status st = rw_irregularity_create(&ir, &d, &j);
	oom_disarm();
	if (st != RW_OK)
		assert_null(ir);
	rw_irregularity_destroy(ir);
	return st;
}

static int vehicle_create(void)
{
	rw_vehicle_def d = vehicle_a();
	rw_vehicle *v = (rw_vehicle *)&d;
	oom_arm();
	rw_status st = rw_vehicle_create(&v, &d);
	oom_disarm();
	if (st != RW_OK)
		assert_null(v);
	rw_vehicle_destroy(v);
	return st;
}

static int vehicle_modes(void)
{
	rw_vehicle_def d = vehicle_d();
	rw_vehicle *v;
	assert_int_equal(rw_vehicle_create(&v, &d), RW_OK);
	rw_mode modes[RW_MAX_VEHICLE_DOFS];
	oom_arm();
	int n = rw_vehicle_modes(v, modes, RW_MAX_VEHICLE_DOFS);
	oom_disarm();
	rw_vehicle_destroy(v);
	return n > 0 ? RW_OK : RW_ERR_NOMEM; /* 0: out of memory (vehicle.h) */
}

static int steady_vehicle_loads(void)
{
	rw_track t = uniform_track(24e6, 0.05);
	rw_beam b = rw_track_beam_at(&t, 0.0);
	rw_steady s;
	assert_int_equal(rw_steady_init(&s, &b, 50.0), RW_OK);
	rw_vehicle_def d = vehicle_a();
	rw_loads l;
	oom_arm();
	rw_status st = rw_steady_vehicle_loads(&s, &d, RW_CONTACT_HERTZ, &l);
	oom_disarm();
	return st;
}

static int fe_create(void)
{
	rw_track t = uniform_track(24e6, 0.05);
	rw_loads l = single_wheel();
	rw_fe_def d = quick_def();
	rw_fe *fe = (rw_fe *)&d;
	oom_arm();
	rw_status st = rw_fe_create(&fe, &t, &l, &d);
	oom_disarm();
	if (st != RW_OK)
		assert_null(fe);
	rw_fe_destroy(fe);
	return st;
}

static int fe_create_nonlinear(void)
{
	rw_track t = varied_nonlinear_track();
	rw_loads l = single_wheel();
	rw_fe_def d = quick_def();
	rw_fe *fe = (rw_fe *)&d;
	oom_arm();
	rw_status st = rw_fe_create(&fe, &t, &l, &d);
	oom_disarm();
	if (st != RW_OK)
		assert_null(fe);
	rw_fe_destroy(fe);
	return st;
}

/* The solver on layered tracks: the window's seats (shared layers, or one
 * set a seat) and their states. */
static int create_layered(rw_sleepers kind, bool varied, double element)
{
	rw_track t = layered_track(kind, varied);
	rw_loads l = single_wheel();
	rw_fe_def d = quick_def();
	d.element = element;
	rw_fe *fe = (rw_fe *)&d;
	oom_arm();
	rw_status st = rw_fe_create(&fe, &t, &l, &d);
	oom_disarm();
	if (st != RW_OK)
		assert_null(fe);
	rw_fe_destroy(fe);
	return st;
}

static int fe_create_discrete(void) { return create_layered(RW_SLEEPERS_DISCRETE, false, 0.0); }
static int fe_create_discrete_varied(void)
{
	return create_layered(RW_SLEEPERS_DISCRETE, true, 0.1);
}
static int fe_create_smeared_varied(void) { return create_layered(RW_SLEEPERS_SMEARED, true, 0.0); }

/* rw_fe_create_coupled of v on t with the rough coupling; a refusal
 * returns no solver. */
static int create_coupled_on(const rw_track *t, const rw_vehicle_def *v)
{
	rw_coupling_def c = rough_coupling();
	rw_fe_def d = quick_def();
	rw_fe *fe = (rw_fe *)&d;
	oom_arm();
	rw_status st = rw_fe_create_coupled(&fe, t, v, &c, &d);
	oom_disarm();
	if (st != RW_OK)
		assert_null(fe);
	rw_fe_destroy(fe);
	return st;
}

static int fe_create_coupled(void)
{
	rw_track t = jointed_track(25.0);
	rw_vehicle_def v = vehicle_d();
	return create_coupled_on(&t, &v);
}

/* The solver of a vehicle its caller built keeps a copy of it. */
static int fe_create_coupled_vehicle(void)
{
	rw_track t = jointed_track(25.0);
	rw_vehicle_def v = vehicle_d();
	rw_vehicle *built;
	assert_int_equal(rw_vehicle_create(&built, &v), RW_OK);
	rw_coupling_def c = rough_coupling();
	rw_fe_def d = quick_def();
	rw_fe *fe = (rw_fe *)&d;
	oom_arm();
	rw_status st = rw_fe_create_coupled_vehicle(&fe, &t, built, &c, &d);
	oom_disarm();
	if (st != RW_OK)
		assert_null(fe);
	rw_fe_destroy(fe);
	rw_vehicle_destroy(built);
	return st;
}

/* On discrete sleepers the window moves a bay at a time: the vehicle's
 * contact zones and columns cover it. */
static int fe_create_coupled_discrete(void)
{
	rw_track t = layered_track(RW_SLEEPERS_DISCRETE, false);
	rw_vehicle_def v = vehicle_d();
	return create_coupled_on(&t, &v);
}

/* On a nonlinear support the coupled statics iterate rail and vehicle
 * together. */
static int fe_create_coupled_nonlinear(void)
{
	rw_track t = varied_nonlinear_track();
	rw_vehicle_def v = vehicle_a();
	return create_coupled_on(&t, &v);
}

static int fe_set_loads(void)
{
	rw_track t = uniform_track(24e6, 0.05);
	rw_loads one = single_wheel(), two;
	rw_wheel w[2] = {{0.0, WHEEL_LOAD}, {-2.0, WHEEL_LOAD}};
	assert_int_equal(rw_loads_from_wheels(&two, "two", w, 2), RW_OK);
	rw_fe_def d = quick_def();
	rw_fe *fe;
	assert_int_equal(rw_fe_create(&fe, &t, &one, &d), RW_OK);
	assert_int_equal(rw_fe_step(fe, 20), RW_OK);
	fe_snapshot before = snapshot(fe);
	oom_arm();
	rw_status st = rw_fe_set_loads(fe, &two);
	oom_disarm();
	check_left_as_it_was(fe, &before, st);
	rw_fe_destroy(fe);
	return st;
}

static int fe_set_max_speed(void)
{
	rw_track t = uniform_track(24e6, 0.05);
	rw_loads l = single_wheel();
	rw_fe_def d = quick_def();
	rw_fe *fe;
	assert_int_equal(rw_fe_create(&fe, &t, &l, &d), RW_OK);
	assert_int_equal(rw_fe_step(fe, 20), RW_OK);
	fe_snapshot before = snapshot(fe);
	oom_arm();
	rw_status st = rw_fe_set_max_speed(fe, 2.0 * d.speed);
	oom_disarm();
	check_left_as_it_was(fe, &before, st);
	rw_fe_destroy(fe);
	return st;
}

/* The coupled solver onto a track of other joints and support: its
 * irregularities are rebuilt for the new joints, its window for the new
 * support. */
static int fe_set_track(void)
{
	rw_track t = jointed_track(25.0);
	rw_fe *fe = coupled_fe(&t);
	assert_int_equal(rw_fe_step(fe, 20), RW_OK);
	fe_snapshot before = snapshot(fe);
	rw_track other = jointed_track(30.0);
	other.def.support.law = RW_SUPPORT_TENSIONLESS;
	assert_int_equal(rw_track_init(&other, &other.def), RW_OK);
	oom_arm();
	rw_status st = rw_fe_set_track(fe, &other);
	oom_disarm();
	check_left_as_it_was(fe, &before, st);
	rw_fe_destroy(fe);
	return st;
}

/* The coupled solver from the Winkler layer onto discrete sleepers: the
 * rail's field carried over, the seats started from it. */
static int fe_set_track_layered(void)
{
	rw_track t = jointed_track(25.0);
	rw_fe *fe = coupled_fe(&t);
	assert_int_equal(rw_fe_step(fe, 20), RW_OK);
	fe_snapshot before = snapshot(fe);
	rw_track other = layered_track(RW_SLEEPERS_DISCRETE, true);
	oom_arm();
	rw_status st = rw_fe_set_track(fe, &other);
	oom_disarm();
	check_left_as_it_was(fe, &before, st);
	rw_fe_destroy(fe);
	return st;
}

static int fe_set_coupling(void)
{
	rw_track t = jointed_track(25.0);
	rw_fe *fe = coupled_fe(&t);
	assert_int_equal(rw_fe_step(fe, 20), RW_OK);
	fe_snapshot before = snapshot(fe);
	rw_vehicle_def a = vehicle_a();
	rw_coupling_def c = rough_coupling();
	oom_arm();
	rw_status st = rw_fe_set_coupling(fe, &a, &c);
	oom_disarm();
	check_left_as_it_was(fe, &before, st);
	rw_fe_destroy(fe);
	return st;
}

/* Back to constant loads: the window is rebuilt without the vehicle. */
static int fe_set_coupling_off(void)
{
	rw_track t = jointed_track(25.0);
	rw_fe *fe = coupled_fe(&t);
	assert_int_equal(rw_fe_step(fe, 20), RW_OK);
	fe_snapshot before = snapshot(fe);
	oom_arm();
	rw_status st = rw_fe_set_coupling(fe, NULL, NULL);
	oom_disarm();
	check_left_as_it_was(fe, &before, st);
	rw_fe_destroy(fe);
	return st;
}

/* Settling a coupled solver asks for the vehicle's modes first. */
static int fe_settle_coupled(void)
{
	rw_track t = jointed_track(25.0);
	rw_vehicle_def v = quarter_car();
	rw_coupling_def c = rw_coupling_default_def();
	rw_fe_def d = quick_def();
	rw_fe *fe;
	assert_int_equal(rw_fe_create_coupled(&fe, &t, &v, &c, &d), RW_OK);
	fe_snapshot before = snapshot(fe);
	oom_arm();
	rw_status st = rw_fe_settle(fe);
	oom_disarm();
	if (st != RW_OK) {
		fe_snapshot now = snapshot(fe);
		assert_close(now.t, before.t, 0.0); /* refused before any step */
	}
	rw_fe_destroy(fe);
	return st;
}

/* Settling over a sleeper asks for the coupled vehicle's modes first, as
 * rw_fe_settle. */
static int fe_settle_over_coupled(void)
{
	rw_track t = layered_track(RW_SLEEPERS_DISCRETE, false);
	rw_vehicle_def v = quarter_car();
	rw_coupling_def c = rw_coupling_default_def();
	rw_fe_def d = quick_def();
	rw_fe *fe;
	assert_int_equal(rw_fe_create_coupled(&fe, &t, &v, &c, &d), RW_OK);
	fe_snapshot before = snapshot(fe);
	oom_arm();
	rw_status st = rw_fe_settle_over(fe, 0.5);
	oom_disarm();
	if (st != RW_OK) {
		fe_snapshot now = snapshot(fe);
		assert_close(now.t, before.t, 0.0); /* refused before any step */
	}
	rw_fe_destroy(fe);
	return st;
}

static void every_create_returns_nomem_and_frees_all(void **state)
{
	(void)state;
	CHECK(irregularity_create);
	CHECK(vehicle_create);
	CHECK(vehicle_modes);
	CHECK(steady_vehicle_loads);
	CHECK(fe_create);
	CHECK(fe_create_nonlinear);
	CHECK(fe_create_coupled);
	CHECK(fe_create_coupled_vehicle);
	CHECK(fe_create_coupled_nonlinear);
	CHECK(fe_create_discrete);
	CHECK(fe_create_discrete_varied);
	CHECK(fe_create_smeared_varied);
	CHECK(fe_create_coupled_discrete);
}

static void every_rebuild_returns_nomem_and_changes_nothing(void **state)
{
	(void)state;
	CHECK(fe_set_loads);
	CHECK(fe_set_max_speed);
	CHECK(fe_set_track);
	CHECK(fe_set_coupling);
	CHECK(fe_set_coupling_off);
	CHECK(fe_settle_coupled);
	CHECK(fe_set_track_layered);
	CHECK(fe_settle_over_coupled);
}

/* The time step allocates nothing (house rule), through window shifts, a
 * coupled vehicle and a nonlinear support: so no step can fail for memory. */
static void stepping_allocates_nothing(void **state)
{
	(void)state;
	rw_track t = varied_nonlinear_track();
	rw_fe *fe = coupled_fe(&t);
	rw_set_allocator(oom_alloc, NULL);
	atomic_store(&oom.calls, 0);
	atomic_store(&oom.fail_at, 1);
	atomic_store(&oom.failed, 0);
	const double x0 = rw_fe_position(fe), h = rw_fe_element(fe);
	oom_arm();
	while (rw_fe_position(fe) < x0 + 10.0 * h)
		assert_int_equal(rw_fe_step(fe, 10), RW_OK);
	oom_disarm();
	assert_int_equal(atomic_load(&oom.calls), 0);
	rw_set_allocator(NULL, NULL);
	rw_fe_destroy(fe);
}

/* Nor on rail seats, discrete (the window a bay at a time, the factor
 * kept) and inside elements on varied track (refactored at every shift),
 * under the coupled vehicle; nor settling over a sleeper, which changes
 * the step twice and back. */
static void stepping_on_seats_allocates_nothing(void **state)
{
	(void)state;
	for (int varied = 0; varied < 2; varied++) {
		rw_track t = layered_track(RW_SLEEPERS_DISCRETE, varied);
		rw_vehicle_def v = quarter_car();
		rw_coupling_def c = rw_coupling_default_def();
		rw_fe_def d = quick_def();
		d.element = varied ? 0.1 : 0.0;
		rw_fe *fe;
		assert_int_equal(rw_fe_create_coupled(&fe, &t, &v, &c, &d), RW_OK);
		rw_set_allocator(oom_alloc, NULL);
		atomic_store(&oom.calls, 0);
		atomic_store(&oom.fail_at, 1);
		atomic_store(&oom.failed, 0);
		const double x0 = rw_fe_position(fe);
		oom_arm();
		while (rw_fe_position(fe) < x0 + 3.0)
			assert_int_equal(rw_fe_step(fe, 10), RW_OK);
		oom_disarm();
		assert_int_equal(atomic_load(&oom.calls), 0);
		rw_set_allocator(NULL, NULL);
		rw_fe_destroy(fe);
	}
	rw_track t = layered_track(RW_SLEEPERS_DISCRETE, false);
	rw_loads l = single_wheel();
	rw_fe_def d = quick_def();
	rw_fe *fe;
	assert_int_equal(rw_fe_create(&fe, &t, &l, &d), RW_OK);
	rw_set_allocator(oom_alloc, NULL);
	atomic_store(&oom.calls, 0);
	oom_arm();
	assert_int_equal(rw_fe_settle_over(fe, 0.5), RW_OK);
	oom_disarm();
	assert_int_equal(atomic_load(&oom.calls), 0);
	rw_set_allocator(NULL, NULL);
	rw_fe_destroy(fe);
}

/* The inits that fill the caller's structures take no memory, so they can
 * never fail for it: the track (random field and joints), the loads, the
 * steady state and the metrics of both solvers. */
static void inits_and_metrics_allocate_nothing(void **state)
{
	(void)state;
	rw_track_def def = rw_track_default_def();
	def.random = (rw_random){.enabled = true, .lo = 40e6, .hi = 90e6, .corr = 2.0, .seed = 3};
	def.joints.spacing = 25.0;
	rw_track jointed = jointed_track(25.0), uniform = uniform_track(24e6, 0.05);
	rw_fe_def fd = quick_def();
	rw_loads l = single_wheel();
	rw_fe *fe;
	assert_int_equal(rw_fe_create(&fe, &jointed, &l, &fd), RW_OK);
	rw_set_allocator(oom_alloc, NULL);
	atomic_store(&oom.calls, 0);
	atomic_store(&oom.fail_at, 1);
	atomic_store(&oom.failed, 0);
	oom_arm();
	rw_track t;
	assert_int_equal(rw_track_init(&t, &def), RW_OK);
	rw_formula f = {2, 2, 2, 3.0, 7.5, 16.42, 230e3};
	rw_loads v;
	assert_int_equal(rw_loads_from_formula(&v, "2(2-2)", &f), RW_OK);
	rw_beam b = rw_track_beam_at(&uniform, 0.0);
	rw_steady st;
	assert_int_equal(rw_steady_init(&st, &b, 30.0), RW_OK);
	rw_metrics m;
	assert_int_equal(rw_steady_metrics(&st, &uniform.def, &v, &m), RW_OK);
	assert_int_equal(rw_fe_metrics(fe, &m), RW_OK);
	oom_disarm();
	assert_int_equal(atomic_load(&oom.calls), 0);
	rw_set_allocator(NULL, NULL);
	rw_fe_destroy(fe);
}

/* The hook's own edges: a size that overflows never reaches it, a block of
 * nothing is still a block, NULL restores libc's allocator. */
static void sizes_that_overflow_are_refused_before_the_hook(void **state)
{
	(void)state;
	rw_set_allocator(oom_alloc, NULL);
	atomic_store(&oom.live, 0);
	atomic_store(&oom.calls, 0);
	atomic_store(&oom.fail_at, 0);
	oom_arm();
	assert_null(rw_alloc_array(SIZE_MAX / 2, 3));
	assert_null(rw_alloc_zero(3, SIZE_MAX / 2));
	void *p = rw_alloc_array(0, 8);
	assert_non_null(p);
	assert_null(rw_realloc_array(p, SIZE_MAX / 4, 8)); /* p kept */
	double *q = rw_realloc_array(p, 4, sizeof *q);
	assert_non_null(q);
	double *z = rw_alloc_zero(4, sizeof *z);
	assert_non_null(z);
	for (int i = 0; i < 4; i++)
		assert_true(z[i] == 0.0);
	oom_disarm();
	assert_int_equal(atomic_load(&oom.calls), 3); /* the overflows never came */
	assert_int_equal(atomic_load(&oom.live), 2);
	rw_free(q);
	rw_free(z);
	rw_free(NULL);
	assert_int_equal(atomic_load(&oom.live), 0);
	void *ud = NULL;
	assert_true(rw_get_allocator(&ud) == oom_alloc);
	rw_set_allocator(NULL, &ud);
	assert_true(rw_get_allocator(&ud) != oom_alloc);
	assert_null(ud);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(sizes_that_overflow_are_refused_before_the_hook),
	    cmocka_unit_test(every_create_returns_nomem_and_frees_all),
	    cmocka_unit_test(every_rebuild_returns_nomem_and_changes_nothing),
	    cmocka_unit_test(stepping_allocates_nothing),
	    cmocka_unit_test(stepping_on_seats_allocates_nothing),
	    cmocka_unit_test(inits_and_metrics_allocate_nothing),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
