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

/* w under a load moving at v, settled over a sleeper, as it passes nine
 * places from there to the next sleeper (between the steps around each,
 * linearly), into w[9]; the places into x[9]. */
static void moving_over_a_bay(const rw_track *t, double v, double *x, double *w)
{
	rw_loads l = single_wheel();
	rw_fe *fe = fe_on(t, &l, v, 0.0, 0.0, 0.0);
	assert_int_equal(rw_fe_settle_over(fe, 0.0), RW_OK);
	const double x0 = rw_fe_position(fe);
	double prev_x = x0, prev_w;
	rw_point p;
	rw_fe_eval(fe, x0, &p);
	prev_w = p.w;
	for (int k = 0; k <= 8; k++) {
		x[k] = x0 + k * 0.55 / 8.0;
		while (rw_fe_position(fe) < x[k]) {
			prev_x = rw_fe_position(fe);
			prev_w = p.w;
			assert_int_equal(rw_fe_step(fe, 1), RW_OK);
			rw_fe_eval(fe, rw_fe_position(fe), &p);
		}
		const double x1 = rw_fe_position(fe);
		w[k] = x1 > prev_x ? prev_w + (p.w - prev_w) * (x[k] - prev_x) / (x1 - prev_x) : p.w;
	}
	rw_fe_destroy(fe);
}

/* A load moving at 2 m/s over discrete sleepers (a thousandth of the
 * track's critical speed: its dynamic amplification below 1e-5) follows
 * the static field at each place in a bay: at nine places from a sleeper
 * to the next, w under the load (the wheel moves 0.7 mm a step) is the
 * solver's own static field there within 1e-4 of it, and over a sleeper
 * and at mid-span the static discrete track's (reference.py) within 2e-5
 * (the window reaches to 1e-4 of the field), on both rails. */
static void slow_load_over_discrete_sleepers_follows_the_static_field(void **state)
{
	(void)state;
	for (int rail = 0; rail < 2; rail++) {
		const rw_rail_model model = rail ? RW_RAIL_TIMOSHENKO : RW_RAIL_EULER_BERNOULLI;
		const rw_track_def def = layered_def(discrete_seat, 0.55, RW_SLEEPERS_DISCRETE, model);
		rw_track t = track_of(&def);
		double x[9], w[9];
		moving_over_a_bay(&t, 2.0, x, w);
		for (int k = 0; k <= 8; k++) {
			const double ws = at_rest(&t, x[k], 2.0);
			print_message("%s, %.4f of the bay: moving %.9e, static %.9e (off %.1e)\n",
			              rail_name(model), k / 8.0, w[k], ws, fabs(w[k] - ws) / ws);
			assert_close(w[k], ws, 1e-4 * ws);
			if (k % 4 == 0) {
				char name[96];
				snprintf(name, sizeof name, "discrete-%s-load-%s-at-%.3f", rail_name(model),
				         k == 4 ? "midspan" : "sleeper", k == 4 ? 0.275 : 0.0);
				const double want = WHEEL_LOAD * reference(name);
				assert_close(ws, want, 2e-5 * want);
			}
		}
	}
}

/* Where the ballast softens (to 70 % of its modulus from 1.2 m on: each
 * sleeper its own layers, the window refactored at every bay) the static
 * field under the load rises by 13 % over the bay, and the moving load's
 * lags it: the damping's force c v w' is first order in the speed, so at
 * 2 m/s its deflection stays below the static one by twice as much as at
 * 1 m/s (within 20 %; the uniform track's 3e-5 the noise), by at most
 * 1e-3. */
static void moving_load_lags_the_static_field_where_the_support_changes(void **state)
{
	(void)state;
	rw_track_def def = layered_def(discrete_seat, 0.55, RW_SLEEPERS_DISCRETE, RW_RAIL_TIMOSHENKO);
	def.segment_count = 1;
	def.segments[0] = (rw_segment){.x = 1.2, .modulus = 0.7 * def.modulus, .damping = -1.0};
	rw_track t = track_of(&def);
	double x2[9], w2[9], x1[9], w1[9];
	moving_over_a_bay(&t, 2.0, x2, w2);
	moving_over_a_bay(&t, 1.0, x1, w1);
	double lo = HUGE_VAL, hi = 0.0;
	for (int k = 0; k <= 8; k++) {
		assert_close(x1[k], x2[k], 1e-9);
		const double ws = at_rest(&t, x2[k], 2.0), d2 = ws - w2[k], d1 = ws - w1[k];
		print_message("at %.3f m: static %.9e, below it at 2 m/s by %.2e, at 1 m/s by %.2e "
		              "(ratio %.2f)\n",
		              x2[k], ws, d2 / ws, d1 / ws, d2 / d1);
		assert_true(d2 > 0.0 && d2 < 1e-3 * ws);
		assert_close(d2 / d1, 2.0, 0.4);
		lo = fmin(lo, ws);
		hi = fmax(hi, ws);
	}
	assert_true(hi / lo > 1.1);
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


/* Pads a hundred times stiffer than the ballast (1e10 N/m): the smeared
 * seat is the sleeper's mass on the ballast, and the track the plain beam
 * of section 1 with the rail's and the sleepers' mass per metre, the
 * ballast's stiffness and damping over the spacing (its pads' compliance
 * in series taken with it: the static modulus). At 150 m/s the settled
 * field is the exact steady state of that beam (rw_steady, by residues)
 * within 1 % of the peak (the solver's accuracy; 2e-3 found), while the
 * soft pads' field of the test above differs from it by more. */
static void rigid_pads_make_the_smeared_track_the_plain_beam(void **state)
{
	(void)state;
	seat_numbers s = smeared_seat;
	s.kp = 1e10;
	const rw_track_def def = layered_def(s, 0.55, RW_SLEEPERS_SMEARED, RW_RAIL_EULER_BERNOULLI);
	rw_track t = track_of(&def);
	const double sp = def.sleeper_spacing, v = 150.0;
	const rw_beam beam = {def.rail.ei, def.rail.mass + s.ms / sp, def.modulus, s.cb / sp};
	rw_steady st;
	assert_int_equal(rw_steady_init(&st, &beam, v), RW_OK);
	rw_loads l = single_wheel();
	rw_fe *fe = fe_on(&t, &l, v, 0.0, 0.0, 0.0);
	assert_int_equal(rw_fe_settle(fe), RW_OK);
	double err = 0.0, peak = 0.0, soft = 0.0;
	for (int i = 0; i < 25; i++) {
		const double xi = -6.0 + 0.5 * i;
		rw_point a, b;
		rw_fe_field(fe, xi, &a);
		rw_steady_eval(&st, &l, xi, &b);
		char name[64];
		snprintf(name, sizeof name, "smeared-eb-at-%+.2f", xi);
		err = fmax(err, fabs(a.w - b.w));
		peak = fmax(peak, fabs(b.w));
		soft = fmax(soft, fabs(WHEEL_LOAD * reference(name) - b.w));
	}
	print_message("rigid pads: off the plain beam's steady state by %.3e of the peak (soft "
	              "pads: %.3e)\n",
	              err / peak, soft / peak);
	assert_true(err < 0.01 * peak);
	assert_true(soft > 5.0 * err);
	rw_fe_destroy(fe);
}

/* ----------------------------------------------- the coupled vehicle */

/* The coupled locomotive A (three-axle bogies: statically indeterminate,
 * its wheel loads depend on the rail's compliance) on a discrete
 * Timoshenko track starts in static equilibrium: its wheels carry its
 * weight (the rigid-track loads' sum, to 1e-9), shared otherwise than on
 * rigid track (by a thousand times the contact's tolerance at least; 35 N
 * of 115 kN found), and the rail's field is the constant loads' static field
 * under those loads, to the contact's tolerance (1e-9 of the mean load:
 * 1e-8 of the peak allowed), over the window. */
static void coupled_vehicle_statics_are_the_constant_loads_on_discrete_sleepers(void **state)
{
	(void)state;
	const rw_track_def def =
	    layered_def(discrete_seat, 0.55, RW_SLEEPERS_DISCRETE, RW_RAIL_TIMOSHENKO);
	rw_track t = track_of(&def);
	rw_vehicle_def v = vehicle_a();
	rw_coupling_def c = rw_coupling_default_def();
	rw_fe_def d = rw_fe_default_def();
	d.start = 1.234;
	rw_fe *cfe;
	assert_int_equal(rw_fe_create_coupled(&cfe, &t, &v, &c, &d), RW_OK);
	rw_loads l = *rw_fe_loads(cfe), rigid;
	rw_vehicle_static_loads(rw_fe_vehicle(cfe), &rigid);
	double weight = 0.0, sum = 0.0, moved = 0.0;
	for (int j = 0; j < l.wheel_count; j++) {
		rw_wheel_state ws;
		rw_fe_wheel_state(cfe, j, &ws);
		l.wheels[j].load = ws.static_load;
		weight += rigid.wheels[j].load;
		sum += ws.static_load;
		moved = fmax(moved, fabs(ws.static_load - rigid.wheels[j].load));
	}
	print_message("wheels carry %.6f of the weight; the most a load moved from rigid "
	              "track's %.1f N\n",
	              sum / weight, moved);
	assert_close(sum, weight, 1e-9 * weight);
	assert_true(moved > 1e3 * RW_CONTACT_TOL * weight / l.wheel_count);
	rw_fe *fe;
	assert_int_equal(rw_fe_create(&fe, &t, &l, &d), RW_OK);
	double from, to, err = 0.0, peak = 0.0;
	rw_fe_extent(fe, &from, &to);
	for (double xi = from; xi <= to; xi += 0.05) {
		rw_point a, b;
		rw_fe_field(cfe, xi, &a);
		rw_fe_field(fe, xi, &b);
		err = fmax(err, fabs(a.w - b.w));
		peak = fmax(peak, fabs(b.w));
	}
	print_message("coupled statics off the constant loads' by %.3e of the peak\n", err / peak);
	assert_true(err < 1e-8 * peak);
	rw_fe_destroy(fe);
	rw_fe_destroy(cfe);
}

/* In each step the coupled vehicle finds the contact forces from the
 * rail's compliance at the wheels, columns of the inverse of the condensed
 * step matrix, and predicts the rail under each wheel; the rail then takes
 * the forces and its seats follow. The prediction is the rail's
 * deflection there after the step, within 1e-9 of the peak, over 0.5 s of
 * locomotive D at 100 km/h on an FRA class 4 profile, on discrete and
 * smeared seats under a Timoshenko rail: the seats' condensation is what
 * the rail does. */
static void coupled_contact_sees_the_rail_with_its_seats_moving(void **state)
{
	(void)state;
	for (int kind = 0; kind < 2; kind++) {
		const rw_track_def def =
		    layered_def(discrete_seat, 0.55, kind ? RW_SLEEPERS_SMEARED : RW_SLEEPERS_DISCRETE,
		                RW_RAIL_TIMOSHENKO);
		rw_track t = track_of(&def);
		rw_vehicle_def v = vehicle_d();
		rw_coupling_def c = rw_coupling_default_def();
		c.irregularity.track_class = 4;
		c.irregularity.seed = 3;
		rw_fe_def d = rw_fe_default_def();
		d.speed = 100.0 / 3.6;
		rw_fe *fe;
		assert_int_equal(rw_fe_create_coupled(&fe, &t, &v, &c, &d), RW_OK);
		double err = 0.0, peak = 0.0, fmin_ = HUGE_VAL, fmax_ = 0.0;
		const int steps = (int)(0.5 / rw_fe_dt(fe));
		for (int s = 0; s < steps; s++) {
			assert_int_equal(rw_fe_step(fe, 1), RW_OK);
			for (int j = 0; j < rw_fe_loads(fe)->wheel_count; j++) {
				rw_wheel_state ws;
				rw_point p;
				rw_fe_wheel_state(fe, j, &ws);
				rw_fe_eval(fe, rw_fe_position(fe) + rw_fe_loads(fe)->wheels[j].offset, &p);
				err = fmax(err, fabs(ws.rail_w - p.w));
				peak = fmax(peak, fabs(p.w));
				fmin_ = fmin(fmin_, ws.force);
				fmax_ = fmax(fmax_, ws.force);
			}
		}
		print_message("%s: predicted rail under the wheels off by %.3e of the peak; contact "
		              "forces %.1f to %.1f kN\n",
		              kind ? "smeared" : "discrete", err / peak, 1e-3 * fmin_, 1e-3 * fmax_);
		assert_true(err < 1e-9 * peak);
		rw_fe_destroy(fe);
	}
}


/* Zhai, Wang & Lin's three layers (a ballast mass on the subgrade under
 * the sleeper; reference_values.py's smeared3) under a load at 90 m/s,
 * half the critical speed of the track with its sleepers' and ballast's
 * mass: the settled field against the wavenumber quadrature within 1e-3
 * of the peak (the automatic discretisation; the two-mass seats found
 * within 1e-4 above). */
static void three_layer_seats_match_their_steady_state(void **state)
{
	(void)state;
	rw_track_def def = rw_track_default_def();
	def.sleeper_spacing = 0.6;
	def.layers.enabled = true;
	def.layers.pad = (rw_layer){65e6, 75e3, 0.0};
	def.layers.sleeper_mass = 125.5;
	def.layers.ballast = (rw_layer){137.75e6, 58.8e3, 0.0};
	def.layers.ballast_mass = 531.4;
	def.layers.subgrade = (rw_layer){77.5e6, 31.15e3, 0.0};
	def.layers.sleepers = RW_SLEEPERS_SMEARED;
	def.modulus = rw_layers_modulus(&def.layers, def.sleeper_spacing);
	rw_track t = track_of(&def);
	rw_loads l = single_wheel();
	rw_fe *fe = fe_on(&t, &l, 90.0, 0.0, 0.0, 0.0);
	assert_int_equal(rw_fe_settle(fe), RW_OK);
	double err = 0.0, peak = 0.0;
	for (int i = 4; i < 29; i++) {
		const double xi = -8.0 + 0.5 * i;
		char name[64];
		snprintf(name, sizeof name, "smeared3-eb-at-%+.2f", xi);
		const double want = WHEEL_LOAD * reference(name);
		rw_point a;
		rw_fe_field(fe, xi, &a);
		err = fmax(err, fabs(a.w - want));
		peak = fmax(peak, fabs(want));
	}
	print_message("three layers at 90 m/s: off %.3e of the peak\n", err / peak);
	assert_true(err < 1e-3 * peak);
	rw_fe_destroy(fe);
}

/* ------------------------------------------ the sleepers, the metrics */

/* At rest over a sleeper on discrete seats: every sleeper's pad carries
 * its seat's static stiffness times the rail over it, and the sleeper sits
 * at kp / (kp + kb) of the rail; together they carry the load, to the
 * window's reach (1e-4); the metrics' largest seat load is that of the
 * sleeper under the wheel, the static discrete track's k_s w(0) within
 * the solver's static accuracy (2e-5), the pressure it over the spacing.
 * On smeared seats the reaction, the pads' force per metre, integrates to
 * the load likewise. */
static void sleepers_carry_the_load_and_give_the_seat_load(void **state)
{
	(void)state;
	const rw_track_def def =
	    layered_def(discrete_seat, 0.55, RW_SLEEPERS_DISCRETE, RW_RAIL_TIMOSHENKO);
	rw_track t = track_of(&def);
	rw_loads l = single_wheel();
	rw_fe *fe = fe_on(&t, &l, 0.0, 1.1, 0.0, 0.0);
	rw_fe_sleeper sl[512];
	const int n = rw_fe_sleepers(fe, sl, 512);
	assert_true(n > 10 && n <= 512);
	const double ks = discrete_seat.kp * discrete_seat.kb / (discrete_seat.kp + discrete_seat.kb);
	double sum = 0.0, most = 0.0;
	for (int i = 0; i < n; i++) {
		assert_close(sl[i].pad_force, ks * sl[i].rail_w, 1e-9 * WHEEL_LOAD);
		assert_close(sl[i].sleeper_w,
		             sl[i].rail_w * discrete_seat.kp / (discrete_seat.kp + discrete_seat.kb),
		             1e-12);
		assert_close(sl[i].ballast_w, 0.0, 0.0);
		assert_close(remainder(sl[i].x, 0.55), 0.0, 1e-9);
		sum += sl[i].pad_force;
		most = fmax(most, sl[i].pad_force);
	}
	print_message("%d sleepers carry %.8f of the load\n", n, sum / WHEEL_LOAD);
	assert_close(sum, WHEEL_LOAD, 1e-4 * WHEEL_LOAD);
	rw_metrics m;
	assert_int_equal(rw_fe_metrics(fe, &m), RW_OK);
	const double want = ks * WHEEL_LOAD * reference("discrete-timoshenko-load-sleeper-at-0.000");
	print_message("largest seat load %.2f N, static discrete track's %.2f N\n",
	              m.max_seat_load, want);
	assert_close(m.max_seat_load, most, 0.0);
	assert_close(m.max_seat_load, want, 2e-5 * want);
	assert_close(m.max_pressure, m.max_seat_load / 0.55, 1e-12 * m.max_pressure);
	rw_fe_destroy(fe);

	const rw_track_def sdef =
	    layered_def(smeared_seat, 0.55, RW_SLEEPERS_SMEARED, RW_RAIL_EULER_BERNOULLI);
	rw_track st = track_of(&sdef);
	fe = fe_on(&st, &l, 0.0, 1.1, 0.0, 0.0);
	double from, to, q = 0.0;
	rw_fe_extent(fe, &from, &to);
	const double dx = 0.01;
	for (double xi = from; xi <= to; xi += dx) {
		rw_point p;
		rw_fe_field(fe, xi, &p);
		q += p.reaction * dx;
	}
	print_message("smeared: the reaction integrates to %.8f of the load\n", q / WHEEL_LOAD);
	assert_close(q, WHEEL_LOAD, 1e-4 * WHEEL_LOAD);
	rw_fe_destroy(fe);
}

/* ------------------------------------------------------------ settling */

/* Where x is in its bay of 0.55 m (sleepers at n * 0.55), in [0, 1). */
static double bay_place(double x)
{
	const double f = x / 0.55 - floor(x / 0.55);
	return f < 1.0 ? f : 0.0;
}

/* Settling on discrete sleepers at 100 km/h stops with the wheel where it
 * is asked, to 1e-9 of the spacing, mid-span and over a sleeper, and puts
 * the window's step back; the field there repeats from bay to bay (a
 * second settling, its least time and its bays later, leaves w under the
 * wheel within 1e-6 of itself a bay run); deeper at mid-span than over a
 * sleeper. Its
 * budget counts the two bays. At rest it is the static field where the
 * wheel stands, or a refusal; a place outside [0, 1) is refused. On
 * smeared seats it is rw_fe_settle. */
static void settling_over_a_sleeper_or_at_mid_span(void **state)
{
	(void)state;
	const rw_track_def def =
	    layered_def(discrete_seat, 0.55, RW_SLEEPERS_DISCRETE, RW_RAIL_TIMOSHENKO);
	rw_track t = track_of(&def);
	rw_loads l = single_wheel();
	rw_fe *fe = fe_on(&t, &l, 100.0 / 3.6, 0.0, 0.0, 0.0);
	const double dt = rw_fe_dt(fe);
	double t1, s1, b1, t2, s2, b2;
	assert_int_equal(rw_fe_settle_need(fe, &t1, &s1, &b1), RW_OK);
	assert_int_equal(rw_fe_settle_over_need(fe, 0.5, &t2, &s2, &b2), RW_OK);
	assert_close(t2, t1 + 2.0 * 0.55 / (100.0 / 3.6), 1e-12 * t2);
	assert_true(s2 > s1 && b2 == b1);
	rw_point p;
	double w[3], at_t[3];
	const double places[3] = {0.5, 0.0, 0.0};
	for (int i = 0; i < 3; i++) {
		assert_int_equal(rw_fe_settle_over(fe, places[i]), RW_OK);
		at_t[i] = rw_fe_time(fe);
		const double at = bay_place(rw_fe_position(fe));
		print_message("settled at %.12f of the bay (asked %.1f), t %.3f s\n", at, places[i],
		              rw_fe_time(fe));
		assert_close(fmin(fabs(at - places[i]), 1.0 - fabs(at - places[i])), 0.0, 1e-9);
		assert_close(rw_fe_dt(fe), dt, 0.0);
		rw_fe_eval(fe, rw_fe_position(fe), &p);
		w[i] = p.w;
	}
	print_message("w at mid-span %.9e, over a sleeper %.9e, again %.9e\n", w[0], w[1], w[2]);
	assert_true(w[0] > w[1]);
	const double bays = (at_t[2] - at_t[1]) / (0.55 / (100.0 / 3.6));
	assert_close(w[2], w[1], 1e-6 * bays * w[1]);
	assert_int_equal(rw_fe_settle_over(fe, 1.0), RW_ERR_RANGE);
	assert_int_equal(rw_fe_settle_over(fe, -0.1), RW_ERR_RANGE);
	assert_non_null(strstr(rw_status_why(RW_ERR_RANGE), "place in the sleeper bay"));
	rw_fe_destroy(fe);

	fe = fe_on(&t, &l, 0.0, 0.55 * 7 + 0.275, 0.0, 0.0);
	assert_int_equal(rw_fe_settle_over(fe, 0.5), RW_OK);
	assert_int_equal(rw_fe_settle_over(fe, 0.0), RW_ERR_RANGE);
	rw_fe_destroy(fe);

	const rw_track_def sdef =
	    layered_def(smeared_seat, 0.55, RW_SLEEPERS_SMEARED, RW_RAIL_EULER_BERNOULLI);
	rw_track st = track_of(&sdef);
	rw_fe *a = fe_on(&st, &l, 30.0, 0.0, 0.0, 0.0), *b = fe_on(&st, &l, 30.0, 0.0, 0.0, 0.0);
	assert_int_equal(rw_fe_settle(a), RW_OK);
	assert_int_equal(rw_fe_settle_over(b, 0.5), RW_OK);
	assert_close(rw_fe_time(a), rw_fe_time(b), 0.0);
	rw_point pa, pb;
	rw_fe_field(a, 0.0, &pa);
	rw_fe_field(b, 0.0, &pb);
	assert_close(pa.w, pb.w, 0.0);
	rw_fe_destroy(a);
	rw_fe_destroy(b);
}

/* The coupled vehicle settles over a sleeper too (no irregularity: the
 * field repeats), its step the window's after. */
static void coupled_vehicle_settles_over_a_sleeper(void **state)
{
	(void)state;
	const rw_track_def def =
	    layered_def(discrete_seat, 0.55, RW_SLEEPERS_DISCRETE, RW_RAIL_TIMOSHENKO);
	rw_track t = track_of(&def);
	rw_vehicle_def v = quarter_car();
	rw_coupling_def c = rw_coupling_default_def();
	rw_fe_def d = rw_fe_default_def();
	d.speed = 80.0 / 3.6;
	rw_fe *fe;
	assert_int_equal(rw_fe_create_coupled(&fe, &t, &v, &c, &d), RW_OK);
	const double dt = rw_fe_dt(fe);
	assert_int_equal(rw_fe_settle_over(fe, 0.0), RW_OK);
	assert_close(remainder(rw_fe_position(fe), 0.55), 0.0, 1e-9 * 0.55);
	assert_close(rw_fe_dt(fe), dt, 0.0);
	rw_wheel_state ws;
	rw_fe_wheel_state(fe, 0, &ws);
	print_message("quarter car over a sleeper at 80 km/h: contact force %.1f N of %.1f\n",
	              ws.force, ws.static_load);
	assert_close(ws.force, ws.static_load, 0.05 * ws.static_load);
	assert_int_equal(rw_fe_step(fe, 100), RW_OK);
	rw_fe_destroy(fe);
}

/* ------------------------------------------------------------ refusals */

/* What the time domain cannot take is refused, naming it: a layer's loss
 * factor (hysteretic damping is the frequency domain's), a nonlinear law
 * or a friction on layers; an element longer than the sleeper spacing; a
 * step beyond an eighth of the period of the pads' resonance, which
 * rw_fe_limits gives: the higher root of the two-mass chain's (a bay's
 * rail on the pad over the sleeper on the ballast) characteristic
 * equation m1 m2 w^4 - (m1 (kp + kb) + m2 kp) w^2 + kp kb = 0. */
static void what_the_time_domain_cannot_take_is_refused(void **state)
{
	(void)state;
	rw_loads l = single_wheel();
	rw_fe_def d = rw_fe_default_def();
	rw_fe *fe = NULL;
	const char *names[3] = {"pad loss factor", "ballast loss factor", "subgrade loss factor"};
	for (int i = 0; i < 3; i++) {
		rw_track_def def = layered_def(discrete_seat, 0.55, RW_SLEEPERS_DISCRETE,
		                               RW_RAIL_EULER_BERNOULLI);
		def.layers.ballast_mass = 400.0;
		def.layers.subgrade = (rw_layer){80e6, 30e3, 0.0};
		def.modulus = rw_layers_modulus(&def.layers, def.sleeper_spacing);
		rw_layer *y[3] = {&def.layers.pad, &def.layers.ballast, &def.layers.subgrade};
		y[i]->loss_factor = 0.2;
		rw_track t = track_of(&def);
		assert_int_equal(rw_fe_create(&fe, &t, &l, &d), RW_ERR_RANGE);
		assert_null(fe);
		print_message("%s\n", rw_status_why(RW_ERR_RANGE));
		assert_non_null(strstr(rw_status_why(RW_ERR_RANGE), names[i]));
	}
	rw_track_def def =
	    layered_def(discrete_seat, 0.55, RW_SLEEPERS_SMEARED, RW_RAIL_EULER_BERNOULLI);
	def.support.law = RW_SUPPORT_TENSIONLESS;
	rw_track t = track_of(&def);
	assert_int_equal(rw_fe_create(&fe, &t, &l, &d), RW_ERR_RANGE);
	assert_non_null(strstr(rw_status_why(RW_ERR_RANGE), "tensionless"));
	def.support.law = RW_SUPPORT_LINEAR;
	def.support.friction = 500.0;
	t = track_of(&def);
	rw_vehicle_def v = vehicle_d();
	rw_coupling_def c = rw_coupling_default_def();
	assert_int_equal(rw_fe_create_coupled(&fe, &t, &v, &c, &d), RW_ERR_RANGE);
	assert_non_null(strstr(rw_status_why(RW_ERR_RANGE), "friction"));

	def = layered_def(discrete_seat, 0.55, RW_SLEEPERS_DISCRETE, RW_RAIL_TIMOSHENKO);
	t = track_of(&def);
	double hmax, dtmax;
	rw_fe_limits(&t, 0.0, 0.0, &hmax, &dtmax);
	const double m1 = def.rail.mass * 0.55, m2 = discrete_seat.ms, kp = discrete_seat.kp,
	             kb = discrete_seat.kb;
	const double bb = m1 * (kp + kb) + m2 * kp, top = sqrt((bb + sqrt(bb * bb - 4.0 * m1 * m2 * kp * kb)) / (2.0 * m1 * m2));
	print_message("pads' resonance %.1f Hz: step limit %.4g ms, element limit %.3f m\n",
	              top / (2.0 * M_PI), 1e3 * dtmax, hmax);
	assert_close(dtmax, 2.0 * M_PI / top / 8.0, 1e-12 * dtmax);
	assert_true(hmax <= 0.55);
	d.element = 0.6;
	assert_int_equal(rw_fe_create(&fe, &t, &l, &d), RW_ERR_COARSE);
	d.element = 0.0;
	d.dt = 1.01 * dtmax;
	assert_int_equal(rw_fe_create(&fe, &t, &l, &d), RW_ERR_COARSE);
	d.dt = 0.99 * dtmax;
	assert_int_equal(rw_fe_create(&fe, &t, &l, &d), RW_OK);
	/* an automatic element divides the spacing; so does a given one within
	 * 1e-9 of it, made exact */
	assert_close(0.55 / rw_fe_element(fe), round(0.55 / rw_fe_element(fe)), 1e-12);
	rw_fe_destroy(fe);
	d.element = 0.55 / 6.0 * (1.0 + 1e-10);
	assert_int_equal(rw_fe_create(&fe, &t, &l, &d), RW_OK);
	assert_close(rw_fe_element(fe), 0.55 / 6.0, 1e-17);
	rw_fe_destroy(fe);
}


/* A rebuild onto the same track (as a season key does with the modulus
 * unchanged) carries the rail's field and its seats' states over: every
 * sleeper in both windows moving (40 m/s) the same after it as before, to
 * the bit (the rail under it to rounding: 1e-12 of a millimetre), on
 * discrete and smeared seats; onto a track of stiffer
 * ballast it goes on from there, the seats from the old ones' states, the
 * field soon the new track's (w under the load within 2e-3 of the settled
 * one 1 s later, at 5 m/s: what is left of the change's transient). */
static void a_rebuild_carries_the_seats_over(void **state)
{
	(void)state;
	for (int kind = 0; kind < 2; kind++) {
		const rw_track_def def =
		    layered_def(discrete_seat, 0.55, kind ? RW_SLEEPERS_SMEARED : RW_SLEEPERS_DISCRETE,
		                RW_RAIL_TIMOSHENKO);
		rw_track t = track_of(&def);
		rw_loads l = single_wheel();
		rw_fe *fe = fe_on(&t, &l, 40.0, 0.0, 0.0, 0.0);
		assert_int_equal(rw_fe_step(fe, 500), RW_OK);
		static rw_fe_sleeper before[512], after[512];
		const int nb = rw_fe_sleepers(fe, before, 512);
		assert_int_equal(rw_fe_set_track(fe, &t), RW_OK);
		const int na = rw_fe_sleepers(fe, after, 512);
		assert_true(nb > 10 && nb <= 512 && na > 10 && na <= 512);
		int same = 0;
		for (int i = 0, j = 0; i < nb && j < na;) {
			if (after[j].x < before[i].x - 1e-9) {
				j++;
			} else if (before[i].x < after[j].x - 1e-9) {
				i++;
			} else {
				assert_close(after[j].sleeper_w, before[i].sleeper_w, 0.0);
				assert_close(after[j].ballast_w, before[i].ballast_w, 0.0);
				/* the rail's nodes read through the old window's
				 * interpolation, to rounding */
				assert_close(after[j].rail_w, before[i].rail_w, 1e-12 * 1e-3);
				assert_close(after[j].pad_force, before[i].pad_force, 1e-9);
				same++, i++, j++;
			}
		}
		print_message("%s: %d sleepers the same after the rebuild\n", kind ? "smeared" : "discrete",
		              same);
		assert_true(same > 10);
		rw_fe_set_speed(fe, 5.0);
		rw_track_def stiff = def;
		stiff.modulus *= 1.3;
		rw_track ts = track_of(&stiff);
		assert_int_equal(rw_fe_set_track(fe, &ts), RW_OK);
		assert_int_equal(rw_fe_step(fe, (int)(1.0 / rw_fe_dt(fe))), RW_OK);
		rw_fe *c = fe_on(&ts, &l, 5.0, rw_fe_position(fe), 0.0, 0.0);
		assert_int_equal(rw_fe_settle_over(c, bay_place(rw_fe_position(fe))), RW_OK);
		rw_point pb, pc;
		rw_fe_field(fe, 0.0, &pb);
		rw_fe_field(c, 0.0, &pc);
		print_message("  onto stiffer ballast: %.6e, settled there %.6e\n", pb.w, pc.w);
		assert_close(pb.w, pc.w, 2e-3 * pc.w);
		rw_fe_destroy(fe);
		rw_fe_destroy(c);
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
	    cmocka_unit_test(moving_load_lags_the_static_field_where_the_support_changes),
	    cmocka_unit_test(load_at_speed_ripples_at_the_sleeper_passing_frequency),
	    cmocka_unit_test(smeared_seats_match_the_layered_steady_state),
	    cmocka_unit_test(rigid_pads_make_the_smeared_track_the_plain_beam),
	    cmocka_unit_test(coupled_vehicle_statics_are_the_constant_loads_on_discrete_sleepers),
	    cmocka_unit_test(coupled_contact_sees_the_rail_with_its_seats_moving),
	    cmocka_unit_test(three_layer_seats_match_their_steady_state),
	    cmocka_unit_test(sleepers_carry_the_load_and_give_the_seat_load),
	    cmocka_unit_test(settling_over_a_sleeper_or_at_mid_span),
	    cmocka_unit_test(coupled_vehicle_settles_over_a_sleeper),
	    cmocka_unit_test(what_the_time_domain_cannot_take_is_refused),
	    cmocka_unit_test(a_rebuild_carries_the_seats_over),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
