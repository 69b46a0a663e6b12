/* The time-domain solver on the track's structure: rail seats (pads,
 * sleepers, ballast) smeared or discrete under an Euler-Bernoulli or a
 * Timoshenko rail, against independent solutions: the static discrete
 * track and the moving load's steady state on a smeared one from
 * tests/track/reference.py (a long finite track by multiple shooting with
 * exact transfer matrices; wavenumber quadrature), stored in the file
 * argv[1] names (tests/data/track_reference.txt, which
 * tests/track/reference_values.py computes and checks); Zimmermann's
 * closed form as the sleepers close up; the exact steady state of the
 * plain beam when the pads are rigid; the constant loads' statics for the
 * coupled vehicle's. */
#include "testutil.h"

#include "beam/window.h"
#include "numeric/band.h"

#include <stdlib.h>

static const char *reference_path; /* argv[1] */

/* The value stored for name, or fails the test. */
static double reference(const char *name)
{
	FILE *f = fopen(reference_path, "r");
	if (!f)
		fail_msg("cannot read %s", reference_path);
	char line[256], key[128];
	double v = 0.0;
	bool found = false;
	while (!found && fgets(line, sizeof line, f))
		found = line[0] != '#' && sscanf(line, "%127s %lf", key, &v) == 2 &&
		        strcmp(key, name) == 0;
	fclose(f);
	if (!found)
		fail_msg("%s holds no value for %s", reference_path, name);
	return v;
}

/* ---------------------------------------------------------- the tracks */

/* R65 (as tests/track/reference_values.py) on rail seats every `spacing`
 * m: pads kp, sleepers ms, ballast kb (N/m, kg, per seat) with dampings
 * cp, cb; the track's static modulus the layers' own. */
typedef struct seat_numbers {
	double kp, cp, ms, kb, cb;
} seat_numbers;

static rw_track_def layered_def(seat_numbers s, double spacing, rw_sleepers kind,
                                rw_rail_model rail)
{
	rw_track_def d = rw_track_default_def();
	d.rail_model = rail;
	d.sleeper_spacing = spacing;
	d.layers.enabled = true;
	d.layers.pad = (rw_layer){s.kp, s.cp, 0.0};
	d.layers.sleeper_mass = s.ms;
	d.layers.ballast = (rw_layer){s.kb, s.cb, 0.0};
	d.layers.sleepers = kind;
	d.modulus = rw_layers_modulus(&d.layers, spacing);
	return d;
}

static rw_track track_of(const rw_track_def *d)
{
	rw_track t;
	rw_status st = rw_track_init(&t, d);
	if (st != RW_OK)
		fail_msg("track: %s", rw_status_why(st));
	return t;
}

/* reference_values.py's discrete track: pads 150 MN/m, ballast 60 MN/m. */
static const seat_numbers discrete_seat = {150e6, 30e3, 135.0, 60e6, 50e3};
/* and its smeared one */
static const seat_numbers smeared_seat = {60e6, 30e3, 135.0, 20e6, 40e3};

static const char *rail_name(rw_rail_model m)
{
	return m == RW_RAIL_TIMOSHENKO ? "timoshenko" : "eb";
}

static rw_fe *fe_on(const rw_track *t, const rw_loads *l, double speed, double start, double h,
                    double dt)
{
	rw_fe_def d = rw_fe_default_def();
	d.speed = speed;
	d.start = start;
	d.element = h;
	d.dt = dt;
	rw_fe *fe;
	rw_status st = rw_fe_create(&fe, t, l, &d);
	if (st != RW_OK)
		fail_msg("rw_fe_create: %s", rw_status_why(st));
	return fe;
}

/* ----------------------------------------- the window's static field */

/* The static field of P at x on a window of element h reaching 30
 * characteristic lengths each side (its ends leave the field at rounding
 * level), with what the seats carry: w at the points at[] into w[], the
 * sum of the seats' pad forces into *carried. */
static void static_window(const rw_track *track, double h, double x, double P, const double *at,
                          int n_at, double *w, double *carried)
{
	const rw_beam b = rw_track_beam_at(track, x);
	const double L = rw_beam_char_length(&b);
	rw_window win;
	rw_window_reach r = {30.0 * L, 30.0 * L, L};
	assert_int_equal(rw_window_lay_out(&win, track, &r, 0.0, 0.0, h, 1e-4, x), RW_OK);
	assert_int_equal(rw_window_alloc(&win), RW_OK);
	assert_int_equal(rw_window_assemble(&win, true), RW_OK);
	rw_nodal f;
	rw_window_point_loads(&win, &x, &P, 1, &f);
	double *mem = calloc((size_t)win.n + 2 * RW_BAND_PAD, sizeof *mem), *u = mem + RW_BAND_PAD;
	assert_non_null(mem);
	for (int i = 0; i < f.count; i++)
		u[f.idx[i]] += f.val[i];
	rw_twisted_solve(&win.tw, u);
	/* at rest a seat carries its static stiffness times the rail there;
	 * a seat inside an element is a point load on it, as the wheel */
	const int n = win.seats.count + 1;
	double *lx = calloc((size_t)n, sizeof *lx), *lp = calloc((size_t)n, sizeof *lp);
	assert_true(lx && lp);
	lx[0] = x;
	lp[0] = P;
	double sum = 0.0;
	for (int j = 0; j < win.seats.count; j++) {
		const rw_seat *s = &win.seats.seat[j];
		const double force = s->wt * win.seats.coef[s->coef].stat * rw_seat_w(s, u);
		lx[j + 1] = s->x;
		lp[j + 1] = -force;
		sum += force;
	}
	*carried = sum;
	for (int i = 0; i < n_at; i++) {
		rw_point p;
		rw_window_eval(&win, u, lx, lp, n, at[i], &p);
		w[i] = p.w;
	}
	free(lx);
	free(lp);
	free(mem);
	rw_window_free(&win);
}

/* On discrete sleepers the rail between two seats carries no distributed
 * load at rest, and both rails' elements solve an unloaded span exactly
 * (Hermite cubics; the Timoshenko element's interdependent interpolation),
 * so the static field at the nodes is the long finite track's by exact
 * transfer matrices, to the far ends' e^-30 and rounding: under a unit
 * load over a sleeper and at mid-span, at the sleeper, mid-span and the
 * next sleeper, within 1e-9 of the peak, on both rails; and the seats
 * carry the load, to the same. With the sleepers inside elements (an
 * element of 0.55 / 5.5 m, which does not divide the spacing), each pad
 * in series with the element's own compliance there and its force a
 * point load in the element's field: exact too. */
static void static_discrete_track_is_the_long_finite_tracks(void **state)
{
	(void)state;
	for (int rail = 0; rail < 2; rail++) {
		const rw_rail_model model = rail ? RW_RAIL_TIMOSHENKO : RW_RAIL_EULER_BERNOULLI;
		const rw_track_def def = layered_def(discrete_seat, 0.55, RW_SLEEPERS_DISCRETE, model);
		rw_track t = track_of(&def);
		const char *load_at[2] = {"sleeper", "midspan"};
		const double at[3] = {0.0, 0.275, 0.55};
		for (int l = 0; l < 2; l++) {
			const double x = 0.275 * l, P = 1.0;
			double w[3], wi[3], carried, carried_i;
			static_window(&t, 0.55 / 6.0, x, P, at, 3, w, &carried);
			static_window(&t, 0.1, x, P, at, 3, wi, &carried_i);
			const double peak = reference(l ? "discrete-eb-load-midspan-at-0.275"
			                                : "discrete-eb-load-sleeper-at-0.000");
			for (int i = 0; i < 3; i++) {
				char name[96];
				snprintf(name, sizeof name, "discrete-%s-load-%s-at-%.3f",
				         rail_name(model), load_at[l], at[i]);
				const double want = reference(name);
				print_message("%s: %.10e, reference %.10e (off %.1e); sleepers inside "
				              "elements off %.1e\n",
				              name, w[i], want, fabs(w[i] - want) / peak,
				              fabs(wi[i] - want) / peak);
				assert_close(w[i], want, 1e-9 * peak);
				assert_close(wi[i], want, 1e-9 * peak);
			}
			assert_close(carried, P, 1e-9);
		}
	}
}

/* The sleepers closing up at a fixed static modulus (spacing 0.55 m
 * halved three times, each seat's pads and ballast halved with it, an
 * element of a sixth of the spacing, Euler-Bernoulli): the static field
 * over a sleeper and at mid-span tends to Zimmermann's smeared one. The
 * discrete support differs from the smeared by its harmonics at 2 pi n /
 * d, which the rail answers with EI (2 pi n / d)^4: the difference falls
 * as d^4, observed within 0.5; and over a sleeper the rail is stiffer,
 * at mid-span softer. */
static void discrete_track_tends_to_winkler_as_the_sleepers_close_up(void **state)
{
	(void)state;
	double err[4][2];
	rw_beam b = {0};
	for (int k = 0; k < 4; k++) {
		const double d = 0.55 / pow(2.0, k), scale = d / 0.55;
		seat_numbers s = discrete_seat;
		s.kp *= scale;
		s.kb *= scale;
		s.ms *= scale;
		const rw_track_def def = layered_def(s, d, RW_SLEEPERS_DISCRETE, RW_RAIL_EULER_BERNOULLI);
		rw_track t = track_of(&def);
		b = (rw_beam){t.def.rail.ei, t.def.rail.mass, t.def.modulus, 0.0};
		const double L = rw_beam_char_length(&b), w0 = WHEEL_LOAD / (2.0 * b.modulus * L);
		for (int m = 0; m < 2; m++) {
			const double x = 0.5 * d * m;
			double w, carried;
			static_window(&t, d / 6.0, x, WHEEL_LOAD, &x, 1, &w, &carried);
			err[k][m] = (w - w0) / w0;
		}
		print_message("spacing %.4f m (L/%.1f): over a sleeper %+.3e, mid-span %+.3e of "
		              "Zimmermann's\n",
		              d, L / d, err[k][0], err[k][1]);
		assert_true(err[k][0] < 0.0 && err[k][1] > 0.0);
	}
	for (int m = 0; m < 2; m++)
		for (int k = 1; k < 4; k++) {
			const double order = log2(err[k - 1][m] / err[k][m]);
			print_message("%s, spacing halved to %.4f m: order %.2f\n",
			              m ? "mid-span" : "over a sleeper", 0.55 / pow(2.0, k), order);
			assert_true(fabs(order - 4.0) <= 0.5);
		}
}


/* ------------------------------------------------------- moving loads */

/* w under the load of the solver at rest with the wheel at x, its window
 * made for vmax. */
static double at_rest(const rw_track *t, double x, double vmax)
{
	rw_loads l = single_wheel();
	rw_fe_def d = rw_fe_default_def();
	d.start = x;
	d.max_speed = vmax;
	rw_fe *fe;
	assert_int_equal(rw_fe_create(&fe, t, &l, &d), RW_OK);
	rw_point p;
	rw_fe_eval(fe, x, &p);
	rw_fe_destroy(fe);
	return p.w;
}

/* A load moving at 2 m/s over discrete sleepers (a thousandth of the
 * track's critical speed: its dynamic amplification below 1e-5) follows
 * the static field at each place in a bay: at nine places from a sleeper
 * to the next, w under the load (between the steps around each place,
 * linearly; the wheel moves 0.3 mm a step) is the solver's own static
 * field there within 1e-4 of it, and over a sleeper and at mid-span the
 * static discrete track's (reference.py) within 2e-5 (the window reaches
 * to 1e-4 of the field), on both rails. */
static void slow_load_over_discrete_sleepers_follows_the_static_field(void **state)
{
	(void)state;
	for (int rail = 0; rail < 2; rail++) {
		const rw_rail_model model = rail ? RW_RAIL_TIMOSHENKO : RW_RAIL_EULER_BERNOULLI;
		const rw_track_def def = layered_def(discrete_seat, 0.55, RW_SLEEPERS_DISCRETE, model);
		rw_track t = track_of(&def);
		const double v = 2.0, d = 0.55;
		rw_loads l = single_wheel();
		rw_fe *fe = fe_on(&t, &l, v, 0.0, 0.0, 0.0);
		assert_int_equal(rw_fe_settle_over(fe, 0.0), RW_OK);
		const double x0 = rw_fe_position(fe);
		double prev_x = x0, prev_w;
		rw_point p;
		rw_fe_eval(fe, x0, &p);
		prev_w = p.w;
		for (int k = 0; k <= 8; k++) {
			const double xk = x0 + k * d / 8.0;
			while (rw_fe_position(fe) < xk) {
				prev_x = rw_fe_position(fe);
				prev_w = p.w;
				assert_int_equal(rw_fe_step(fe, 1), RW_OK);
				rw_fe_eval(fe, rw_fe_position(fe), &p);
			}
			const double x1 = rw_fe_position(fe);
			const double w = x1 > prev_x ? prev_w + (p.w - prev_w) * (xk - prev_x) / (x1 - prev_x)
			                             : p.w;
			const double ws = at_rest(&t, xk, v);
			print_message("%s, %.4f of the bay: moving %.9e, static %.9e (off %.1e)\n",
			              rail_name(model), k / 8.0, w, ws, fabs(w - ws) / ws);
			assert_close(w, ws, 1e-4 * ws);
			if (k % 4 == 0) {
				char name[96];
				snprintf(name, sizeof name, "discrete-%s-load-%s-at-%.3f", rail_name(model),
				         k == 4 ? "midspan" : "sleeper", k == 4 ? 0.275 : 0.0);
				const double want = WHEEL_LOAD * reference(name);
				assert_close(ws, want, 2e-5 * want);
			}
		}
		rw_fe_destroy(fe);
	}
}

/* At 100 km/h the load feels the sleepers pass at v / d, 50.5 Hz: the
 * spectrum of w under it over 1.5 s, settled (Hann window, the power on a
 * grid of 0.01 Hz from 5 to 300 Hz), peaks there within a sixth of the
 * record's resolution 1/T; and the deflection is deepest between sleepers
 * and shallowest over them (the ripple's extremes within 30 degrees of
 * mid-span and of a sleeper). */
static void load_at_speed_ripples_at_the_sleeper_passing_frequency(void **state)
{
	(void)state;
	const rw_track_def def =
	    layered_def(discrete_seat, 0.55, RW_SLEEPERS_DISCRETE, RW_RAIL_TIMOSHENKO);
	rw_track t = track_of(&def);
	const double v = 100.0 / 3.6, d = 0.55, T = 1.5;
	rw_loads l = single_wheel();
	rw_fe *fe = fe_on(&t, &l, v, 0.0, 0.0, 0.0);
	assert_int_equal(rw_fe_settle_over(fe, 0.0), RW_OK);
	const double dt = rw_fe_dt(fe);
	const int n = (int)(T / dt);
	double *w = calloc((size_t)n, sizeof *w), mean = 0.0, lo = HUGE_VAL, hi = -HUGE_VAL;
	double at_lo = 0.0, at_hi = 0.0;
	assert_non_null(w);
	for (int i = 0; i < n; i++) {
		assert_int_equal(rw_fe_step(fe, 1), RW_OK);
		rw_point p;
		rw_fe_eval(fe, rw_fe_position(fe), &p);
		w[i] = p.w;
		mean += p.w / n;
		const double phase = fmod(rw_fe_position(fe), d) / d;
		if (p.w < lo)
			lo = p.w, at_lo = phase;
		if (p.w > hi)
			hi = p.w, at_hi = phase;
	}
	double best = 0.0, f_best = 0.0;
	for (double f = 5.0; f <= 300.0; f += 0.01) {
		double re = 0.0, im = 0.0;
		for (int i = 0; i < n; i++) {
			const double hann = 0.5 - 0.5 * cos(2.0 * M_PI * i / (n - 1));
			re += hann * (w[i] - mean) * cos(2.0 * M_PI * f * i * dt);
			im += hann * (w[i] - mean) * sin(2.0 * M_PI * f * i * dt);
		}
		if (re * re + im * im > best)
			best = re * re + im * im, f_best = f;
	}
	print_message("peak of the spectrum at %.2f Hz, v / d %.2f Hz; ripple %.3e of the mean, "
	              "deepest at %.3f of the bay, shallowest at %.3f\n",
	              f_best, v / d, (hi - lo) / mean, at_hi, at_lo);
	assert_close(f_best, v / d, 1.0 / (6.0 * T));
	assert_close(at_hi, 0.5, 1.0 / 12.0);
	assert_true(fabs(at_lo - 0.5) > 0.5 - 1.0 / 12.0);
	free(w);
	rw_fe_destroy(fe);
}


/* ------------------------------------------------------ smeared seats */

/* The largest |w_fe - w_ref| over reference_values.py's places from xi =
 * -6 to 6 m every 0.5 m (beyond them the window's reach, to 1e-4 of the
 * field, shows at 1e-7 of the peak) of a unit load's steady field on the
 * smeared track at 150 m/s, and the reference's peak; the FE under
 * WHEEL_LOAD, its field averaged over the steps of 20 element crossings
 * (below). */
static double smeared_error(rw_fe *fe, rw_rail_model model, double *peak)
{
	double sum[29] = {0.0};
	const int steps = (int)ceil(20.0 * rw_fe_element(fe) / (rw_fe_speed(fe) * rw_fe_dt(fe)));
	for (int s = 0; s < steps; s++) {
		assert_int_equal(rw_fe_step(fe, 1), RW_OK);
		for (int i = 0; i < 29; i++) {
			rw_point a;
			rw_fe_field(fe, -8.0 + 0.5 * i, &a);
			sum[i] += a.w / steps;
		}
	}
	double e = 0.0, p = 0.0;
	for (int i = 4; i < 29; i++) {
		char name[64];
		snprintf(name, sizeof name, "smeared-%s-at-%+.2f", rail_name(model), -8.0 + 0.5 * i);
		const double want = WHEEL_LOAD * reference(name);
		e = fmax(e, fabs(sum[i] - want));
		p = fmax(p, fabs(want));
	}
	*peak = p;
	return e;
}

/* Smeared seats (pads 60 MN/m, sleepers 135 kg, ballast 20 MN/m, viscous)
 * under a load at 150 m/s, half the track's critical speed with the
 * sleepers' mass: the settled field against the wavenumber quadrature of
 * the layered dispersion (reference.py's smeared_moving), on both rails,
 * within 1 % of the peak (the solver's accuracy) at the automatic
 * discretisation; and under refinement (h = L/5, L/10, L/20, the step
 * falling as h^2 so that the time error keeps the element's order) the
 * error falls as h^4 on Euler-Bernoulli (Hermite cubics', the seats'
 * masses and springs on the nodes keeping it) and as h^2 on Timoshenko
 * (its element's shear strain is constant inside it), within 0.5, until
 * the comparison's floor. The load moving over the
 * nodes shakes the mesh at v / h and its harmonics, which on the
 * Timoshenko rail reach its shear's undamped cut-off (kGA / rho I)^1/2 /
 * 2 pi, 4.9 kHz, where waves do not travel away: w under the load wavers
 * by some 1e-3 of itself at h = 0.1 m, falling as h; so the field
 * compared is its mean over 20 element crossings. */
static void smeared_seats_match_the_layered_steady_state(void **state)
{
	(void)state;
	for (int rail = 0; rail < 2; rail++) {
		const rw_rail_model model = rail ? RW_RAIL_TIMOSHENKO : RW_RAIL_EULER_BERNOULLI;
		const rw_track_def def = layered_def(smeared_seat, 0.55, RW_SLEEPERS_SMEARED, model);
		rw_track t = track_of(&def);
		rw_loads l = single_wheel();
		rw_fe *fe = fe_on(&t, &l, 150.0, 0.0, 0.0, 0.0);
		assert_int_equal(rw_fe_settle(fe), RW_OK);
		double peak, err = smeared_error(fe, model, &peak);
		print_message("%s, automatic (h %.3f m, dt %.3g ms): off %.3e of the peak\n",
		              rail_name(model), rw_fe_element(fe), 1e3 * rw_fe_dt(fe), err / peak);
		assert_true(err < 0.01 * peak);
		rw_fe_destroy(fe);
		const rw_beam b = rw_window_weakest_beam(&t.def);
		const double L = rw_beam_char_length(&b);
		double e[3];
		for (int k = 0; k < 3; k++) {
			const double h = L / (5 << k), dt = 1e-4 * pow(5.0 * h / L, 2.0);
			fe = fe_on(&t, &l, 150.0, 0.0, h, dt);
			assert_int_equal(rw_fe_settle(fe), RW_OK);
			e[k] = smeared_error(fe, model, &peak) / peak;
			print_message("%s, h = L/%d, dt %.3g ms: off %.3e of the peak\n", rail_name(model),
			              5 << k, 1e3 * dt, e[k]);
			rw_fe_destroy(fe);
		}
		/* Euler-Bernoulli's second halving reaches the reference's floor,
		 * 1e-7 of the peak (its quadrature's: a finer mesh, a longer window
		 * or a longer settling leave it there) */
		for (int k = 1; k < 3; k++) {
			const double order = log2(e[k - 1] / e[k]);
			print_message("observed order %.2f\n", order);
			if (rail || k == 1)
				assert_true(fabs(order - (rail ? 2.0 : 4.0)) <= 0.5);
			else
				assert_true(e[k] < 1e-7);
		}
	}
}

int main(int argc, char **argv)
{
	if (argc < 2) {
		fprintf(stderr, "usage: %s tests/data/track_reference.txt\n", argv[0]);
		return 2;
	}
	reference_path = argv[1];
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(static_discrete_track_is_the_long_finite_tracks),
	    cmocka_unit_test(discrete_track_tends_to_winkler_as_the_sleepers_close_up),
	    cmocka_unit_test(slow_load_over_discrete_sleepers_follows_the_static_field),
	    cmocka_unit_test(load_at_speed_ripples_at_the_sleeper_passing_frequency),
	    cmocka_unit_test(smeared_seats_match_the_layered_steady_state),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
