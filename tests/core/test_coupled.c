/* The coupled vehicle-track solver against independent solutions: the
 * statics of the masses, today's constant-load solvers under the forces it
 * finds on smooth track, the exact coupled steady state of a three-axle
 * bogie, Hertz against its linearisation, the impact of a wheel flat under
 * refinement, and the contract of its API. The frequency-domain check of
 * linear theory and a dipped joint against Jenkins' P2 drive the program
 * (tests/app/coupled_test.py). */
#include "testutil.h"

#include <stdlib.h>
#include <string.h>

static rw_fe *coupled(const rw_track *t, const rw_vehicle_def *v, const rw_coupling_def *c,
                      double kmh, double h, double dt)
{
	rw_fe_def d = rw_fe_default_def();
	d.speed = kmh / 3.6;
	d.element = h;
	d.dt = dt;
	rw_fe *fe = NULL;
	rw_status st = rw_fe_create_coupled(&fe, t, v, c, &d);
	if (st != RW_OK)
		fail_msg("rw_fe_create_coupled: %s", rw_status_message(st));
	return fe;
}

/* The extremes of wheel j's force over `seconds` of running, and how long
 * it was off the rail. */
typedef struct force_range {
	double min, max, off; /* N, N, s */
} force_range;

static force_range run_force(rw_fe *fe, int j, double seconds)
{
	force_range r = {HUGE_VAL, -HUGE_VAL, 0.0};
	long steps = lround(seconds / rw_fe_dt(fe));
	for (long i = 0; i < steps; i++) {
		assert_int_equal(rw_fe_step(fe, 1), RW_OK);
		rw_wheel_state ws;
		rw_fe_wheel_state(fe, j, &ws);
		r.min = fmin(r.min, ws.force);
		r.max = fmax(r.max, ws.force);
		if (ws.force <= 0.0)
			r.off += rw_fe_dt(fe);
	}
	return r;
}

/* ------------------------------------------------------------- statics */

/* With nothing to excite it, the vehicle rolls on uniform track as it
 * stands: a statically determinate vehicle (two-axle bogies, a body on two
 * bogies) loads every wheel as on rigid track, and the rail is today's
 * constant-load solution under those loads. Tolerance for both, forces
 * and the rail against the exact steady state: 1e-4 (of the load, of the
 * rail's peak), what the Hermite elements leave, (h/L)^4 = 8e-5 at the
 * automatic h = 0.1 m, L = 1.05 m: in the rail's field, and as the ripple
 * of the forces while the wheels cross the elements (what is found, 2e-5,
 * is that and what the start's transient leaves after settling); the issue
 * asks 0.2 %. */
static void smooth_track_gives_static_loads_and_the_constant_load_rail(void **state)
{
	(void)state;
	rw_track t = uniform_track(24e6, 0.0);
	t.def.damping = 30e3;
	assert_int_equal(rw_track_init(&t, &t.def), RW_OK);
	const rw_vehicle_def vehicles[2] = {vehicle_d(), quarter_car()};
	const double speeds[2] = {10.0, 120.0};
	rw_coupling_def c = rw_coupling_default_def();
	for (int iv = 0; iv < 2; iv++)
		for (int is = 0; is < 2; is++) {
			rw_fe *fe = coupled(&t, &vehicles[iv], &c, speeds[is], 0.0, 0.0);
			rw_loads rigid;
			rw_vehicle_static_loads(rw_fe_vehicle(fe), &rigid);
			assert_int_equal(rw_fe_settle(fe), RW_OK);
			assert_int_equal(rw_fe_step(fe, (int)lround(2.0 / rw_fe_dt(fe))), RW_OK);
			const rw_loads *now = rw_fe_loads(fe);
			assert_int_equal(now->wheel_count, rigid.wheel_count);
			double dev = 0.0;
			for (int j = 0; j < now->wheel_count; j++) {
				rw_wheel_state ws;
				rw_fe_wheel_state(fe, j, &ws);
				dev = fmax(dev, fabs(ws.force / rigid.wheels[j].load - 1.0));
				assert_close(ws.force, rigid.wheels[j].load,
				             1e-4 * rigid.wheels[j].load);
				assert_close(ws.static_load, rigid.wheels[j].load,
				             1e-6 * rigid.wheels[j].load);
				assert_close(now->wheels[j].load, ws.force, 0.0);
			}
			rw_steady st;
			rw_beam b = rw_track_beam_at(&t, 0.0);
			assert_int_equal(rw_steady_init(&st, &b, speeds[is] / 3.6), RW_OK);
			double from, to, err = 0.0, peak = 0.0;
			rw_fe_extent(fe, &from, &to);
			for (double xi = from; xi <= to; xi += 0.02) {
				rw_point a, e;
				rw_fe_field(fe, xi, &a);
				rw_steady_eval(&st, &rigid, xi, &e);
				err = fmax(err, fabs(a.w - e.w));
				peak = fmax(peak, fabs(e.w));
			}
			print_message("%s at %g km/h: forces within %.2g of the static loads, rail "
			              "within %.2g of its peak\n",
			              vehicles[iv].name, speeds[is], dev, err / peak);
			if (!(err <= 1e-4 * peak))
				fail_msg("%s at %g km/h: rail off the exact solution by %.3g of "
				         "its peak",
				         vehicles[iv].name, speeds[is], err / peak);
			rw_fe_destroy(fe);
		}
}

/* Three axles on a bogie share its load as the rail lets them: the
 * forces then differ from the rigid-track ones, but they carry the
 * vehicle's weight exactly (the statics solved to RW_CONTACT_TOL). */
static void indeterminate_bogie_carries_the_weight(void **state)
{
	(void)state;
	rw_track t = uniform_track(24e6, 0.0);
	rw_vehicle_def a = vehicle_a();
	rw_coupling_def c = rw_coupling_default_def();
	rw_fe *fe = coupled(&t, &a, &c, 0.0, 0.0, 0.0);
	double weight = 0.5 * RW_GRAVITY *
	                (a.body_mass + 2.0 * a.bogie_mass + 6.0 * a.wheelset_mass); /* one rail */
	double sum = 0.0, spread = 0.0;
	for (int j = 0; j < 6; j++) {
		rw_wheel_state ws;
		rw_fe_wheel_state(fe, j, &ws);
		sum += ws.force;
		spread = fmax(spread, fabs(ws.force - weight / 6.0));
		/* the contact: Hertz at the compression it reports */
		assert_close(ws.force, rw_hertz_constant(a.wheel_radius) * pow(ws.compression, 1.5),
		             1e-9 * ws.force);
		assert_close(ws.compression, ws.wheel_z - ws.rail_w, 1e-12);
	}
	/* the vehicle's equations sum to this (the springs' forces cancel) */
	assert_close(sum, weight, 1e-9 * weight);
	assert_true(spread > 1.0); /* the rail does redistribute them */
	rw_fe_destroy(fe);
}

/* A's three-axle bogies share their load as the rail lets them: the
 * time-domain solver settles (rw_fe_settle, the vehicle's transient
 * included) to the coupled steady state that rw_steady_vehicle_loads
 * solves on the exact moving rail. Tolerance: the ripple of the wheels
 * crossing the elements, whose compliance to a point load varies inside an
 * element by (h/L)^4 of the static deflection, against the track's
 * stiffness under a wheel, 8 EI beta^3 (about 9 N here; found about 1 N):
 * still a tenth of what the rail moves between the axles (75 N off the
 * rigid track's loads), which the check must see. */
static void three_axle_bogies_settle_to_the_exact_coupled_steady_state(void **state)
{
	(void)state;
	rw_track t = uniform_track(24e6, 0.0);
	t.def.damping = 30e3;
	assert_int_equal(rw_track_init(&t, &t.def), RW_OK);
	rw_vehicle_def a = vehicle_a();
	rw_coupling_def c = rw_coupling_default_def();
	const double kmh = 100.0;
	rw_fe *fe = coupled(&t, &a, &c, kmh, 0.0, 0.0);
	assert_int_equal(rw_fe_settle(fe), RW_OK);
	rw_steady st;
	rw_beam b = rw_track_beam_at(&t, 0.0);
	assert_int_equal(rw_steady_init(&st, &b, kmh / 3.6), RW_OK);
	rw_loads exact, rigid;
	assert_int_equal(rw_steady_vehicle_loads(&st, &a, RW_CONTACT_HERTZ, &exact), RW_OK);
	rw_vehicle_static_loads(rw_fe_vehicle(fe), &rigid);
	double spread = 0.0, worst = 0.0;
	for (int j = 0; j < 6; j++) {
		rw_wheel_state ws;
		rw_fe_wheel_state(fe, j, &ws);
		spread = fmax(spread, fabs(exact.wheels[j].load - rigid.wheels[j].load));
		worst = fmax(worst, fabs(ws.force - exact.wheels[j].load));
	}
	print_message("A at 100 km/h: forces %.2g N off the exact coupled steady state (they "
	              "differ from the rigid track's by up to %.0f N)\n",
	              worst, spread);
	const double h_over_l = rw_fe_element(fe) / rw_beam_char_length(&b);
	const double beta = 1.0 / rw_beam_char_length(&b);
	const double ripple =
	    pow(h_over_l, 4.0) * 115e3 / (2.0 * b.modulus / beta) * 8.0 * b.ei * beta * beta * beta;
	assert_true(spread > 5.0 * ripple); /* the check can tell the two apart */
	assert_true(worst <= ripple);
	rw_fe_destroy(fe);
}

/* ------------------------------------------------------ contact laws */

/* The force amplitude of a small wheel harmonic, Hertz or linear contact,
 * with the contact constant scaled by `stiffer`. */
static double harmonic_amplitude(rw_contact_law law, double stiffer)
{
	rw_track t = uniform_track(92e6, 0.0); /* winter: the contact's share matters */
	t.def.damping = 30e3;
	assert_int_equal(rw_track_init(&t, &t.def), RW_OK);
	rw_vehicle_def q = quarter_car();
	q.hertz = stiffer * rw_hertz_constant(q.wheel_radius);
	rw_coupling_def c = rw_coupling_default_def();
	c.contact = law;
	c.irregularity.harmonic_count = 1;
	/* the 5th harmonic at 100 km/h, 35 Hz: at the wheelset's P2 on this
	 * track, where the contact's stiffness counts most */
	c.irregularity.harmonics[0] = (rw_harmonic){5, 0.01e-3, 0.0};
	rw_fe *fe = coupled(&t, &q, &c, 100.0, 0.0, 0.0);
	run_force(fe, 0, 3.0); /* the start's transient dies away */
	force_range r = run_force(fe, 0, 1.0);
	rw_fe_destroy(fe);
	return 0.5 * (r.max - r.min);
}

/* A small wheel harmonic: Hertz and its linearisation at the static load
 * give the same force amplitude to second order in the force's relative
 * swing e: the Hertz force's curvature adds about e^2 / 12 (e about 8 %
 * here: 6e-4; found 2e-4); the tolerance, 0.2 %, is three times that, and
 * a contact twice as stiff moves the amplitude by 16 %, so a wrong
 * linearisation cannot pass (the check asks more than 1 %). */
static void hertz_and_linear_agree_for_a_small_harmonic(void **state)
{
	(void)state;
	double hertz = harmonic_amplitude(RW_CONTACT_HERTZ, 1.0);
	double linear = harmonic_amplitude(RW_CONTACT_LINEAR, 1.0);
	double stiffer = harmonic_amplitude(RW_CONTACT_LINEAR, 2.0);
	print_message("5th harmonic at P2: amplitude %.1f N (Hertz), %.1f N (linear), %.1f N "
	              "(linear, contact twice as stiff)\n",
	              hertz, linear, stiffer);
	assert_true(hertz > 0.02 * 115e3);
	assert_close(hertz, linear, 2e-3 * linear);
	assert_true(fabs(stiffer / linear - 1.0) > 1e-2);
}

/* A 60 mm flat at 120 km/h: the wheel drops off the rail, lands and hits
 * it. The peak and the time off the rail converge as the element and the
 * step are refined (each halving changes them by less than the last). */
static void wheel_flat_loses_contact_and_lands_converging(void **state)
{
	(void)state;
	rw_track t = uniform_track(90e6, 0.0);
	t.def.damping = 30e3;
	assert_int_equal(rw_track_init(&t, &t.def), RW_OK);
	rw_vehicle_def q = quarter_car();
	rw_coupling_def c = rw_coupling_default_def();
	c.irregularity.flat_wheel = 0;
	c.irregularity.flat_length = 0.08;
	const double h[3] = {0.1, 0.05, 0.025}, dt[3] = {1e-4, 5e-5, 2.5e-5};
	double peak[3], off[3], low[3];
	/* the flat meets the rail at s = pi R: run once round the wheel */
	const double seconds = 2.0 * M_PI * q.wheel_radius / (120.0 / 3.6);
	for (int i = 0; i < 3; i++) {
		rw_fe *fe = coupled(&t, &q, &c, 120.0, h[i], dt[i]);
		force_range r = run_force(fe, 0, seconds);
		peak[i] = r.max;
		off[i] = r.off;
		low[i] = r.min;
		rw_fe_destroy(fe);
	}
	print_message("flat 80 mm, 120 km/h: peak %.1f %.1f %.1f kN, low %.1f %.1f %.1f kN, "
	              "off %.3g %.3g %.3g ms\n",
	              peak[0] / 1e3, peak[1] / 1e3, peak[2] / 1e3, low[0] / 1e3, low[1] / 1e3,
	              low[2] / 1e3, off[0] * 1e3, off[1] * 1e3, off[2] * 1e3);
	for (int i = 0; i < 3; i++) {
		assert_true(off[i] > 0.0);
		assert_true(peak[i] > 1.5 * 115e3);
	}
	assert_true(fabs(peak[2] - peak[1]) < fabs(peak[1] - peak[0]));
	assert_true(fabs(peak[2] - peak[1]) < 0.05 * peak[2]);
	assert_true(fabs(off[2] - off[1]) < 0.05 * off[2] + 2.0 * dt[1]);
}

/* ---------------------------------------------------------------- API */

static void coupled_loads_cannot_be_set_and_switching_works(void **state)
{
	(void)state;
	rw_track t = uniform_track(24e6, 0.0);
	rw_vehicle_def d = vehicle_d();
	rw_coupling_def c = rw_coupling_default_def();
	rw_fe *fe = coupled(&t, &d, &c, 60.0, 0.0, 0.0);
	rw_loads l = *rw_fe_loads(fe);
	assert_int_equal(rw_fe_update_loads(fe, &l), RW_ERR_COUPLED);
	assert_int_equal(rw_fe_set_loads(fe, &l), RW_ERR_COUPLED);
	assert_int_equal(rw_fe_vehicle_state(fe, NULL, NULL, 0), 2 * 2 + 4 * 2 + 8);
	assert_int_equal(rw_fe_step(fe, 100), RW_OK);
	double t0 = rw_fe_time(fe), x0 = rw_fe_position(fe);
	/* back to constant loads where it stands: the vehicle's static ones */
	assert_int_equal(rw_fe_set_coupling(fe, NULL, NULL), RW_OK);
	assert_null(rw_fe_vehicle(fe));
	assert_close(rw_fe_time(fe), t0, 0.0);
	assert_close(rw_fe_position(fe), x0, 0.0);
	assert_int_equal(rw_fe_vehicle_state(fe, NULL, NULL, 0), 0);
	assert_int_equal(rw_fe_update_loads(fe, &l), RW_OK);
	/* and coupled again */
	assert_int_equal(rw_fe_set_coupling(fe, &d, &c), RW_OK);
	assert_non_null(rw_fe_vehicle(fe));
	assert_int_equal(rw_fe_step(fe, 100), RW_OK);
	/* the support changed live (the state kept), then the irregularities
	 * (a restart in equilibrium where the vehicle stands) */
	rw_track soft = t;
	soft.def.support.law = RW_SUPPORT_TENSIONLESS;
	assert_int_equal(rw_track_init(&soft, &soft.def), RW_OK);
	double x1 = rw_fe_position(fe);
	assert_int_equal(rw_fe_set_track(fe, &soft), RW_OK);
	assert_close(rw_fe_position(fe), x1, 0.0);
	assert_int_equal(rw_fe_track(fe)->def.support.law, RW_SUPPORT_TENSIONLESS);
	assert_int_equal(rw_fe_step(fe, 100), RW_OK);
	rw_coupling_def rough = c;
	rough.irregularity.track_class = 5;
	assert_int_equal(rw_fe_set_coupling(fe, &d, &rough), RW_OK);
	assert_int_equal(rw_fe_step(fe, 100), RW_OK);
	rw_wheel_state ws;
	rw_fe_wheel_state(fe, 0, &ws);
	assert_true(ws.rail_irregularity != 0.0);
	double z[RW_MAX_VEHICLE_DOFS], zd[RW_MAX_VEHICLE_DOFS];
	assert_int_equal(rw_fe_vehicle_state(fe, z, zd, RW_MAX_VEHICLE_DOFS), 2 * 2 + 4 * 2 + 8);
	assert_true(isfinite(z[0]) && isfinite(zd[0]));
	/* a bad vehicle leaves the solver as it was */
	rw_vehicle_def bad = d;
	bad.wheelset_mass = -1.0;
	assert_int_equal(rw_fe_set_coupling(fe, &bad, &c), RW_ERR_RANGE);
	assert_non_null(rw_fe_vehicle(fe));
	assert_int_equal(rw_fe_step(fe, 10), RW_OK);
	rw_fe_destroy(fe);

	rw_fe *none = (rw_fe *)&fe;
	assert_int_equal(rw_fe_create_coupled(&none, &t, &bad, &c, &(rw_fe_def){0}), RW_ERR_RANGE);
	assert_null(none);
}

/* A solver given a vehicle its caller built (and then destroyed) is the
 * solver of the vehicle's definition, bit for bit, created and switched
 * to, over a flat's impacts on a random profile. */
static void a_built_vehicle_gives_the_solver_of_its_definition(void **state)
{
	(void)state;
	rw_track t = uniform_track(24e6, 0.1);
	rw_vehicle_def d = vehicle_d();
	rw_coupling_def c = rw_coupling_default_def();
	c.irregularity.track_class = 4;
	c.irregularity.flat_wheel = 0;
	c.irregularity.flat_length = 0.04;
	rw_fe_def fd = rw_fe_default_def();
	fd.speed = 100.0 / 3.6;
	rw_vehicle *built;
	assert_int_equal(rw_vehicle_create(&built, &d), RW_OK);
	rw_fe *a = coupled(&t, &d, &c, 100.0, 0.0, 0.0), *b = NULL, *s = NULL;
	assert_int_equal(rw_fe_create_coupled_vehicle(&b, &t, built, &c, &fd), RW_OK);
	assert_int_equal(rw_fe_create(&s, &t, rw_fe_loads(a), &fd), RW_OK);
	rw_vehicle_destroy(built); /* the solvers keep their own */
	assert_int_equal(rw_vehicle_create(&built, &d), RW_OK);
	assert_int_equal(rw_fe_set_coupling_vehicle(s, built, &c), RW_OK);
	rw_vehicle_destroy(built);
	for (int k = 0; k < 20; k++) {
		assert_int_equal(rw_fe_step(a, 50), RW_OK);
		assert_int_equal(rw_fe_step(b, 50), RW_OK);
		assert_int_equal(rw_fe_step(s, 50), RW_OK);
		double za[RW_MAX_VEHICLE_DOFS], zb[RW_MAX_VEHICLE_DOFS], zs[RW_MAX_VEHICLE_DOFS];
		int n = rw_fe_vehicle_state(a, za, NULL, RW_MAX_VEHICLE_DOFS);
		assert_int_equal(rw_fe_vehicle_state(b, zb, NULL, RW_MAX_VEHICLE_DOFS), n);
		assert_int_equal(rw_fe_vehicle_state(s, zs, NULL, RW_MAX_VEHICLE_DOFS), n);
		assert_memory_equal(za, zb, sizeof za[0] * (size_t)n);
		assert_memory_equal(za, zs, sizeof za[0] * (size_t)n);
		rw_fe_view va, vb;
		rw_fe_view_get(a, &va);
		rw_fe_view_get(b, &vb);
		assert_int_equal(va.nodes, vb.nodes);
		assert_memory_equal(va.dof, vb.dof, sizeof va.dof[0] * 2 * (size_t)va.nodes);
	}
	rw_fe_destroy(a);
	rw_fe_destroy(b);
	rw_fe_destroy(s);
}

/* A step too fast for the window is refused before anything moves: the
 * solver goes on as if it had never been asked. */
static void a_refused_step_changes_nothing(void **state)
{
	(void)state;
	rw_track t = uniform_track(24e6, 0.0);
	t.def.damping = 30e3;
	assert_int_equal(rw_track_init(&t, &t.def), RW_OK);
	rw_vehicle_def q = quarter_car();
	rw_coupling_def c = rw_coupling_default_def();
	c.irregularity.harmonic_count = 1;
	c.irregularity.harmonics[0] = (rw_harmonic){2, 0.2e-3, 0.0};
	rw_fe *a = coupled(&t, &q, &c, 100.0, 0.0, 0.0);
	rw_fe *b = coupled(&t, &q, &c, 100.0, 0.0, 0.0);
	assert_int_equal(rw_fe_step(a, 300), RW_OK);
	assert_int_equal(rw_fe_step(b, 300), RW_OK);
	double t0 = rw_fe_time(a), x0 = rw_fe_position(a);
	rw_fe_set_speed(a, 8000.0 / 3.6); /* far beyond the 100 km/h of the window */
	assert_int_equal(rw_fe_step(a, 1), RW_ERR_COARSE);
	assert_close(rw_fe_time(a), t0, 0.0);
	assert_close(rw_fe_position(a), x0, 0.0);
	rw_fe_set_speed(a, 100.0 / 3.6);
	assert_int_equal(rw_fe_step(a, 300), RW_OK);
	assert_int_equal(rw_fe_step(b, 300), RW_OK);
	rw_wheel_state wa, wb;
	rw_fe_wheel_state(a, 0, &wa);
	rw_fe_wheel_state(b, 0, &wb);
	assert_close(wa.force, wb.force, 0.0);
	assert_close(wa.rail_w, wb.rail_w, 0.0);
	rw_fe_destroy(a);
	rw_fe_destroy(b);
}

/* Two wheels in one element: each feels the other's clamped part too, so
 * the rail a contact reports is the rail the field has there. */
static void wheels_in_one_element_see_each_other(void **state)
{
	(void)state;
	rw_track t = uniform_track(24e6, 0.0);
	rw_vehicle_def d = vehicle_d();
	d.formula.bogie_base = 0.06; /* under the 0.1 m element */
	d.bogie_pitch_inertia = 50.0;
	rw_coupling_def c = rw_coupling_default_def();
	rw_fe *fe = coupled(&t, &d, &c, 60.0, 0.1, 0.0);
	for (int round = 0; round < 2; round++) {
		for (int j = 0; j < rw_fe_loads(fe)->wheel_count; j++) {
			rw_wheel_state ws;
			rw_fe_wheel_state(fe, j, &ws);
			rw_point p;
			rw_fe_eval(fe, rw_fe_position(fe) + rw_fe_loads(fe)->wheels[j].offset, &p);
			assert_close(ws.rail_w, p.w, 1e-12);
		}
		assert_int_equal(rw_fe_step(fe, 37), RW_OK);
	}
	rw_fe_destroy(fe);
}

/* What a flat may be, and the step it gets. */
static void flats_are_checked_and_resolved(void **state)
{
	(void)state;
	rw_track t = uniform_track(24e6, 0.0);
	rw_vehicle_def q = quarter_car();
	rw_coupling_def c = rw_coupling_default_def();
	rw_fe_def fd = rw_fe_default_def();
	fd.speed = 300.0 / 3.6;
	rw_fe *fe = NULL;
	c.irregularity.flat_wheel = 1; /* the quarter car has one wheel, 0 */
	c.irregularity.flat_length = 0.03;
	assert_int_equal(rw_fe_create_coupled(&fe, &t, &q, &c, &fd), RW_ERR_RANGE);
	c.irregularity.flat_wheel = 0;
	c.irregularity.flat_length = 4.0; /* the circumference is 3.93 m */
	assert_int_equal(rw_fe_create_coupled(&fe, &t, &q, &c, &fd), RW_ERR_RANGE);
	assert_null(fe);
	/* a bad definition after the vehicle is built: nothing leaks (the
	 * sanitizer build checks) */
	c.irregularity.flat_length = 0.03;
	fd.speed = -1.0;
	assert_int_equal(rw_fe_create_coupled(&fe, &t, &q, &c, &fd), RW_ERR_RANGE);
	fd.speed = 300.0 / 3.6;
	assert_int_equal(rw_fe_create_coupled(&fe, &t, &q, &c, &fd), RW_OK);
	/* twenty steps while the wheel rolls over the 30 mm */
	assert_true(rw_fe_dt(fe) <= 0.03 / (20.0 * fd.speed) * (1.0 + 1e-12));
	rw_fe_destroy(fe);
}

/* What the solver exposes of its irregularities reproduces, under every
 * wheel, the r(x) and eta(s) it applied in its last step (the renderer draws
 * them along the whole span from the same object), and the distance rolled
 * is the distance travelled since the wheels started, again from zero when
 * the coupling restarts. */
static void exposed_irregularities_are_those_under_the_wheels(void **state)
{
	(void)state;
	rw_track t = uniform_track(24e6, 0.0);
	rw_vehicle_def d = vehicle_d();
	rw_coupling_def c = rw_coupling_default_def();
	rw_fe *fe = coupled(&t, &d, &c, 80.0, 0.0, 0.0);
	assert_null(rw_fe_irregularity(fe));
	rw_fe_destroy(fe);
	c.irregularity.track_class = 4;
	c.irregularity.seed = 7;
	c.irregularity.flat_wheel = 2;
	c.irregularity.flat_length = 0.05;
	c.irregularity.harmonic_count = 1;
	c.irregularity.harmonics[0] = (rw_harmonic){3, 1e-4, 0.4};
	fe = coupled(&t, &d, &c, 80.0, 0.0, 0.0);
	rw_irregularity *irr = rw_fe_irregularity(fe);
	assert_non_null(irr);
	double x0 = rw_fe_position(fe);
	assert_int_equal(rw_fe_step(fe, 3000), RW_OK);
	double x = rw_fe_position(fe);
	assert_close(rw_fe_rolled(fe), x - x0, 1e-12 * fmax(1.0, x));
	const rw_loads *l = rw_fe_loads(fe);
	for (int j = 0; j < l->wheel_count; j++) {
		rw_wheel_state ws;
		rw_fe_wheel_state(fe, j, &ws);
		assert_close(rw_irregularity_rail(irr, x + l->wheels[j].offset),
		             ws.rail_irregularity, 1e-15);
		assert_close(rw_irregularity_wheel(irr, j, rw_fe_rolled(fe), d.wheel_radius),
		             ws.wheel_irregularity, 1e-15);
	}
	assert_int_equal(rw_fe_set_coupling(fe, &d, &c), RW_OK);
	assert_close(rw_fe_rolled(fe), 0.0, 0.0);
	assert_int_equal(rw_fe_set_coupling(fe, NULL, NULL), RW_OK);
	assert_null(rw_fe_irregularity(fe));
	assert_close(rw_fe_rolled(fe), 0.0, 0.0);
	rw_fe_destroy(fe);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(smooth_track_gives_static_loads_and_the_constant_load_rail),
	    cmocka_unit_test(indeterminate_bogie_carries_the_weight),
	    cmocka_unit_test(three_axle_bogies_settle_to_the_exact_coupled_steady_state),
	    cmocka_unit_test(hertz_and_linear_agree_for_a_small_harmonic),
	    cmocka_unit_test(wheel_flat_loses_contact_and_lands_converging),
	    cmocka_unit_test(coupled_loads_cannot_be_set_and_switching_works),
	    cmocka_unit_test(a_refused_step_changes_nothing),
	    cmocka_unit_test(a_built_vehicle_gives_the_solver_of_its_definition),
	    cmocka_unit_test(wheels_in_one_element_see_each_other),
	    cmocka_unit_test(flats_are_checked_and_resolved),
	    cmocka_unit_test(exposed_irregularities_are_those_under_the_wheels),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
