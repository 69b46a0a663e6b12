/* The nonlinear support (railwave/track.h's rw_support) in both time-domain
 * solvers, against independent solutions: the static nonlinear beam by
 * finite differences and Newton's method written here (with the laws as
 * track.h states them, written again), the linear solver where the law is
 * linear, the rail's weight where it lifts, the energy a dry friction
 * takes out, and the refusals. */
#include "testutil.h"

#include "beam/support_law.h"
#include "numeric/band.h"
#include "solve/fe_solver.h"

#include <stdlib.h>
#include <string.h>

/* ------------------------------------------------------------ fixtures */

static rw_track make_track(rw_track_def d)
{
	rw_track t;
	rw_status st = rw_track_init(&t, &d);
	if (st != RW_OK)
		fail_msg("rw_track_init: %s", rw_status_message(st));
	return t;
}

/* R65 on 24 MPa with 30 kN s/m^2, the support given. */
static rw_track_def track_with(rw_support_law law)
{
	rw_track_def d = rw_track_default_def();
	d.support.law = law;
	if (law == RW_SUPPORT_HARDENING) {
		d.support.k0 = 8e6;
		d.support.w0 = 1e-3;
	}
	return d;
}

static rw_loads one_wheel(double load)
{
	rw_wheel w = {0.0, load};
	rw_loads v;
	rw_loads_from_wheels(&v, "one", &w, 1);
	return v;
}

static rw_fe *loads_at(const rw_track *t, const rw_loads *v, double speed)
{
	rw_fe_def d = rw_fe_default_def();
	d.speed = speed;
	rw_fe *fe = NULL;
	rw_status st = rw_fe_create(&fe, t, v, &d);
	if (st != RW_OK)
		fail_msg("rw_fe_create: %s", rw_status_message(st));
	return fe;
}

static rw_fe *coupled_at(const rw_track *t, const rw_vehicle_def *v, double speed)
{
	rw_fe_def d = rw_fe_default_def();
	d.speed = speed;
	rw_coupling_def c = rw_coupling_default_def();
	rw_fe *fe = NULL;
	rw_status st = rw_fe_create_coupled(&fe, t, v, &c, &d);
	if (st != RW_OK)
		fail_msg("rw_fe_create_coupled: %s", rw_status_message(st));
	return fe;
}

static rw_fe_stats stats_of(const rw_fe *fe)
{
	rw_fe_stats s;
	rw_fe_stats_get(fe, &s);
	return s;
}

static double weight_per_metre(const rw_track_def *d)
{
	return (d->rail.mass + d->added_mass) * RW_GRAVITY;
}

/* The characteristic length of the uniform track. */
static double char_length(const rw_track_def *d)
{
	rw_beam b = {d->rail.ei, d->rail.mass, d->modulus, 0.0};
	return rw_beam_char_length(&b);
}

/* -------------------------------------- the laws, as track.h states them */

static double law_q(const rw_track_def *d, double k, double w, double *dq)
{
	const rw_support *s = &d->support;
	if (s->law == RW_SUPPORT_TENSIONLESS) {
		const double wg = weight_per_metre(d) / k;
		if (w >= -0.95 * wg) {
			*dq = k;
			return k * w;
		}
		if (w <= -1.05 * wg) {
			*dq = 0.0;
			return -k * wg;
		}
		const double t = w + 1.05 * wg;
		*dq = 2.0 * k * t / (0.2 * wg);
		return -k * wg + k * t * t / (0.2 * wg);
	}
	if (s->law == RW_SUPPORT_HARDENING) {
		if (w <= 0.0) {
			*dq = s->k0;
			return s->k0 * w;
		}
		if (w >= s->w0) {
			*dq = k;
			return k * w - (k - s->k0) * s->w0 / 2.0;
		}
		const double r = w / s->w0;
		*dq = s->k0 + (k - s->k0) * r * r * (3.0 - 2.0 * r);
		return s->k0 * w + (k - s->k0) * s->w0 * (r * r * r - 0.5 * r * r * r * r);
	}
	*dq = k;
	return k * w;
}

/* --------------------------- the static nonlinear beam, by differences */

/* EI w'''' + q(w) = P delta(x) on uniform track, by central differences of
 * step h on [0, X] (w even in x, the load on node 0; w = w'' = 0 at X),
 * Newton's method from the linear solution until a correction is below
 * 1e-7 of w(0) (it converges quadratically: what is left is then at the
 * rounding floor of EI/h^4 against k, 1e-9 of w at h = 0.01 m). Returns the
 * deflection under the load; *uplift: the largest -w (a parabola through
 * the three nodes around it). */
static double fd_static(const rw_track_def *d, double p, double h, double x_end, double *uplift)
{
	const int n = (int)lround(x_end / h); /* unknowns w_0 .. w_{n-1}; w_n = 0 */
	const double c = d->rail.ei / (h * h * h * h), k = d->modulus;
	double *a = calloc(5 * (size_t)n, sizeof *a), *r = calloc((size_t)n, sizeof *r);
	double *w = calloc((size_t)n + 1, sizeof *w);
	assert_non_null(a);
	assert_non_null(r);
	assert_non_null(w);
	bool done = false;
	for (int it = 0; it < 100 && !done; it++) {
		const double st[5] = {1, -4, 6, -4, 1}; /* row i: a[5 i + 2 + j - i] */
		memset(a, 0, 5 * (size_t)n * sizeof *a);
		for (int i = 0; i < n; i++)
			for (int q = 0; q < 5; q++) {
				int j = i - 2 + q;
				double v = c * st[q];
				if (j < 0)
					j = -j; /* even */
				if (j == n)
					continue; /* w_n = 0 */
				if (j == n + 1) {
					j = n - 1; /* w'' = 0: w_{n+1} = -w_{n-1} */
					v = -v;
				}
				a[5 * i + 2 + j - i] += v;
			}
		for (int i = 0; i < n; i++) {
			double s = 0.0, dq;
			for (int q = 0; q < 5; q++) {
				int j = i - 2 + q;
				if (j >= 0 && j < n)
					s += a[5 * i + q] * w[j];
			}
			const double qv = it == 0 ? (dq = k) * w[i] : law_q(d, k, w[i], &dq);
			r[i] = -(s + qv - (i == 0 ? p / h : 0.0));
			a[5 * i + 2] += dq;
		}
		for (int i = 0; i < n; i++) /* banded elimination, half band 2 */
			for (int q = 1; q <= 2 && i + q < n; q++) {
				double *row = a + 5 * (i + q);
				const double l = row[2 - q] / a[5 * i + 2];
				for (int s = 0; s <= 2 && i + s < n; s++)
					row[2 - q + s] -= l * a[5 * i + 2 + s];
				r[i + q] -= l * r[i];
			}
		double big = 0.0;
		for (int i = n - 1; i >= 0; i--) {
			double s = r[i];
			for (int q = 1; q <= 2 && i + q < n; q++)
				s -= a[5 * i + 2 + q] * r[i + q];
			r[i] = s / a[5 * i + 2];
			big = fmax(big, fabs(r[i]));
		}
		for (int i = 0; i < n; i++)
			w[i] += r[i];
		done = it > 0 && big <= 1e-7 * fabs(w[0]);
	}
	assert_true(done);
	int top = 1;
	for (int i = 1; i < n; i++)
		if (w[i] < w[top])
			top = i;
	const double wl = w[top - 1], wm = w[top], wr = w[top + 1];
	*uplift = -(wm - 0.125 * (wr - wl) * (wr - wl) / (wl - 2.0 * wm + wr));
	const double w0 = w[0];
	free(a);
	free(r);
	free(w);
	return w0;
}

/* The static beam, Richardson-extrapolated from steps h and h/2 (the
 * differences are second order); *err: the estimate of what is left, the
 * two results' difference. */
static double fd_extrapolated(const rw_track_def *d, double p, double h, double x_end,
                              double *uplift, double *err, double *uplift_err)
{
	double u1, u2;
	const double w1 = fd_static(d, p, h, x_end, &u1), w2 = fd_static(d, p, 0.5 * h, x_end, &u2);
	*uplift = (4.0 * u2 - u1) / 3.0;
	*err = fabs(w2 - w1);
	*uplift_err = fabs(u2 - u1);
	return (4.0 * w2 - w1) / 3.0;
}

/* The largest upward deflection ahead of x over the window, sampled at 1 mm. */
static double fe_uplift(const rw_fe *fe, double x)
{
	double up = 0.0;
	for (double xi = 0.0; xi < 10.0; xi += 1e-3) {
		rw_point p;
		rw_fe_eval(fe, x + xi, &p);
		up = fmax(up, -p.w);
	}
	return up;
}

/* -------------------------------------------------------------- inputs */

static void support_values_are_checked_when_the_track_is_built(void **state)
{
	(void)state;
	rw_track t;
	rw_track_def d = rw_track_default_def();
	d.support.law = (rw_support_law)3;
	assert_int_equal(rw_track_init(&t, &d), RW_ERR_RANGE);
	d.support.law = (rw_support_law)-1;
	assert_int_equal(rw_track_init(&t, &d), RW_ERR_RANGE);
	const double bad_friction[3] = {-1.0, (double)NAN, (double)INFINITY};
	for (int i = 0; i < 3; i++) {
		d = rw_track_default_def();
		d.support.friction = bad_friction[i];
		assert_int_equal(rw_track_init(&t, &d), RW_ERR_RANGE);
	}
	d = rw_track_default_def();
	d.support.law = RW_SUPPORT_TENSIONLESS;
	d.support.friction = 1e3;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	assert_false(rw_track_is_linear(&t));

	/* hardening: k0 and w0 positive, k0 below the smallest modulus */
	rw_track_def h = track_with(RW_SUPPORT_HARDENING);
	assert_int_equal(rw_track_init(&t, &h), RW_OK);
	const double bad[4][2] = {{0.0, 1e-3}, {-1e6, 1e-3}, {8e6, 0.0}, {8e6, (double)NAN}};
	for (int i = 0; i < 4; i++) {
		d = h;
		d.support.k0 = bad[i][0];
		d.support.w0 = bad[i][1];
		assert_int_equal(rw_track_init(&t, &d), RW_ERR_RANGE);
	}
	d = h;
	d.support.k0 = d.modulus;
	assert_int_equal(rw_track_init(&t, &d), RW_ERR_RANGE);
	d.support.k0 = 0.999 * d.modulus;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	/* a softer segment, the joints' dip and the random field's lo count */
	d = h;
	d.segment_count = 1;
	d.segments[0] = (rw_segment){50.0, 7e6, -1.0};
	assert_int_equal(rw_track_init(&t, &d), RW_ERR_RANGE);
	d.segments[0].modulus = 9e6;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	d = h;
	d.joints.spacing = 25.0; /* dip 0.6: 14.4 MPa at the joints */
	d.support.k0 = 15e6;
	assert_int_equal(rw_track_init(&t, &d), RW_ERR_RANGE);
	d.support.k0 = 14e6;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	d = h;
	d.random.enabled = true; /* lo 55 MPa */
	d.support.k0 = 56e6;
	assert_int_equal(rw_track_init(&t, &d), RW_ERR_RANGE);
	d.support.k0 = 54e6;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);

	/* a track changed after rw_track_init is refused by the solver */
	rw_track ok = make_track(h);
	ok.def.support.k0 = 30e6;
	rw_loads v = single_wheel();
	rw_fe_def fd = rw_fe_default_def();
	rw_fe *fe = (rw_fe *)&ok;
	assert_int_equal(rw_fe_create(&fe, &ok, &v, &fd), RW_ERR_RANGE);
	assert_null(fe);
}

/* -------------------------------------------------------------- statics */

/* The static rail on a hardening (two loads: the deflection under the
 * load beyond w0, and within the transition) and on a tensionless support
 * (its rail lifting off ahead and behind) against the independent beam by
 * differences. Tolerances: the deflection under the load to (h/L)^4
 * (8e-5 at h = 0.1 m, L = 1.05 m: the order of the Hermite elements'
 * error, and of the Gauss points' on the smooth hardening law) plus what
 * the extrapolation leaves; the tensionless uplift, where the law's corner
 * is a kink of q(w(x)) inside an element that the 4-point rule
 * integrates, to (h/L)^2. Each static solve iterated to RW_SUPPORT_TOL. */
static void static_deflection_on_nonlinear_supports_matches_differences(void **state)
{
	(void)state;
	const struct {
		rw_support_law law;
		double load;
	} cases[] = {{RW_SUPPORT_HARDENING, 115e3},
	             {RW_SUPPORT_HARDENING, 20e3},
	             {RW_SUPPORT_TENSIONLESS, 115e3},
	             {RW_SUPPORT_LINEAR, 115e3}};
	for (int i = 0; i < 4; i++) {
		rw_track_def d = track_with(cases[i].law);
		rw_track t = make_track(d);
		rw_loads v = one_wheel(cases[i].load);
		rw_fe *fe = loads_at(&t, &v, 0.0);
		const double L = char_length(&d), h = rw_fe_element(fe);
		double up, err, up_err;
		const double w = fd_extrapolated(&d, cases[i].load, 0.01, 15.0, &up, &err, &up_err);
		rw_point p;
		rw_fe_eval(fe, 0.0, &p);
		const double fe_up = fe_uplift(fe, 0.0);
		const double tol_w = pow(h / L, 4) * w + err;
		const double tol_up =
		    (cases[i].law == RW_SUPPORT_TENSIONLESS ? pow(h / L, 2) : pow(h / L, 4)) * up +
		    up_err;
		print_message("law %d, %.0f kN: w %.6f mm (differences %.6f, off %.2g), uplift "
		              "%.5f mm (%.5f, off %.2g); %d Newton iterations\n",
		              (int)cases[i].law, cases[i].load / 1e3, 1e3 * p.w, 1e3 * w,
		              fabs(p.w - w) / w, 1e3 * fe_up, 1e3 * up, fabs(fe_up - up) / up,
		              stats_of(fe).statics_iters);
		assert_close(p.w, w, tol_w);
		assert_close(fe_up, up, tol_up);
		if (cases[i].law == RW_SUPPORT_HARDENING) { /* the law matters: softer than k */
			const rw_track_def linear = track_with(RW_SUPPORT_LINEAR);
			assert_true(p.w >
			            1.05 * fd_static(&linear, cases[i].load, 0.01, 15.0, &up));
		}
		/* the metrics' pressure is the law's at the deepest point */
		rw_metrics m;
		assert_int_equal(rw_fe_metrics(fe, &m), RW_OK);
		double dq;
		const double q = law_q(&d, d.modulus, m.max_deflection, &dq);
		assert_close(m.max_pressure, q, 1e-12 * q);
		assert_close(m.max_seat_load, q * d.sleeper_spacing, 1e-12 * q);
		rw_fe_destroy(fe);
	}
}

/* At rest the step reproduces the static equilibrium (a dry friction
 * does nothing at rest) to 1e-8, under a constant load and under the
 * quarter car, and a wheel rolling at 1 m/s over 2 m, through twenty
 * shifts of the window, stays on the static solution where it arrives:
 * the remainder's forces move with the window exactly. The dynamic part at
 * that speed is of order (v / v_cr)^2 and (c v / k L)^2, under 1e-5; 1e-5
 * of the deflection is the tolerance. */
static void hardening_rail_rolling_slowly_stays_on_its_static_solution(void **state)
{
	(void)state;
	rw_track_def d = track_with(RW_SUPPORT_HARDENING);
	d.support.friction = 1e3;
	rw_track rough = make_track(d);
	d.support.friction = 0.0; /* rolling, it is a damper of F / vref: no longer quasi-static */
	rw_track t = make_track(d);
	rw_loads v = single_wheel();
	rw_fe *rest = loads_at(&rough, &v, 0.0);
	rw_point p0, p1;
	rw_fe_eval(rest, 0.0, &p0);
	assert_int_equal(rw_fe_step(rest, 200), RW_OK);
	rw_fe_eval(rest, 0.0, &p1);
	assert_close(p1.w, p0.w, 1e-8 * p0.w);
	rw_fe_destroy(rest);
	rw_vehicle_def q = quarter_car();
	rest = coupled_at(&rough, &q, 0.0);
	rw_wheel_state w0, w1;
	rw_fe_wheel_state(rest, 0, &w0);
	assert_int_equal(rw_fe_step(rest, 200), RW_OK);
	rw_fe_wheel_state(rest, 0, &w1);
	assert_close(w1.rail_w, w0.rail_w, 1e-8 * w0.rail_w);
	assert_close(w1.force, w0.force, 1e-8 * w0.force);
	rw_fe_destroy(rest);

	rw_fe *fe = loads_at(&t, &v, 1.0);
	const long base = fe->rail.win.base;
	const int steps = (int)lround(2.0 / rw_fe_dt(fe));
	assert_int_equal(rw_fe_step(fe, steps), RW_OK);
	assert_true(fe->rail.win.base - base >= 19);
	const double x = rw_fe_position(fe);
	/* the static solution with the wheel where it is now, on the same mesh */
	rw_fe_def sd = rw_fe_default_def();
	sd.start = x;
	rw_fe *there;
	assert_int_equal(rw_fe_create(&there, &t, &v, &sd), RW_OK);
	rw_point a, b;
	rw_fe_eval(fe, x, &a);
	rw_fe_eval(there, x, &b);
	print_message("rolling at 1 m/s: %.7f mm, static there %.7f mm (%.2g); %.2f iterations "
	              "a step, at most %d\n",
	              1e3 * a.w, 1e3 * b.w, fabs(a.w - b.w) / b.w,
	              (double)stats_of(fe).support_iters / (double)stats_of(fe).support_steps,
	              stats_of(fe).support_most);
	assert_close(a.w, b.w, 1e-5 * b.w);
	rw_fe_destroy(fe);
	rw_fe_destroy(there);
}

/* What a step carries to the next across shifts of the window, the
 * remainder's nodal forces at its end, is what the new window's field
 * gives (recomputed from scratch after every step, through 25 shifts, on
 * a hardening support with friction at 60 km/h, on uniform track and on
 * jointed track, whose window keeps each element's own Gauss points, on
 * pieces between the joints' kinks): the carried forces are
 * the remainder at the state before the step's last correction, which
 * moved no deflection by more than RW_SUPPORT_TOL of the peak, so they
 * differ by at most the remainder's tangent (k, and F / 2 vref times 2/dt
 * by the rate) times that over an element, h. */
static void the_remainder_carried_across_shifts_is_the_new_windows(void **state)
{
	(void)state;
	for (int jointed = 0; jointed < 2; jointed++) {
		rw_track_def d = track_with(RW_SUPPORT_HARDENING);
		d.support.friction = 1e3;
		d.joints.spacing = jointed ? 12.5 : 0.0;
		rw_track t = make_track(d);
		rw_loads v = single_wheel();
		rw_fe *fe = loads_at(&t, &v, 60 / 3.6);
		assert_true(fe->rail.win.uniform == !jointed);
		const long base = fe->rail.win.base;
		double *q = calloc((size_t)fe->rail.win.n, sizeof *q);
		assert_non_null(q);
		const double tangent =
		    d.modulus + d.support.friction / (2.0 * RW_SUPPORT_VREF) * 2.0 / rw_fe_dt(fe);
		double worst = 0.0;
		while (fe->rail.win.base - base < 25) {
			assert_int_equal(rw_fe_step(fe, 1), RW_OK);
			rw_support_forces(&fe->rail.nl, &fe->rail.win, fe->rail.u, fe->rail.vel, q);
			const double bound = 4.0 * tangent * fe->rail.win.h * RW_SUPPORT_TOL *
			                     rw_rail_state_peak(&fe->rail, fe->rail.u);
			for (int i = 0; i < fe->rail.win.n; i++) {
				worst = fmax(worst, fabs(q[i] - fe->rail.qn[i]) / bound);
				if (!(fabs(q[i] - fe->rail.qn[i]) <= bound))
					fail_msg("step %ld, dof %d: carried %.9g N, the field's "
					         "%.9g N",
					         fe->rail.nl_steps, i, fe->rail.qn[i], q[i]);
			}
		}
		print_message("%s track: carried remainder within %.2g of the bound\n",
		              jointed ? "jointed" : "uniform", worst);
		free(q);
		rw_fe_destroy(fe);
	}
}

/* The coupled statics on a tensionless support: the wheel's force carries
 * the masses' weight (the statics solve it to RW_CONTACT_TOL), and the
 * rail under it is the constant-load solver's static rail under that
 * force, another code path (the same mesh, both to RW_SUPPORT_TOL: 1e-8 of
 * the peak). */
static void coupled_statics_on_a_tensionless_support_carry_the_weight(void **state)
{
	(void)state;
	rw_track t = make_track(track_with(RW_SUPPORT_TENSIONLESS));
	rw_vehicle_def q = quarter_car();
	rw_fe *fe = coupled_at(&t, &q, 0.0);
	rw_wheel_state ws;
	rw_fe_wheel_state(fe, 0, &ws);
	const double weight = 0.5 * RW_GRAVITY * (q.body_mass + q.bogie_mass + q.wheelset_mass);
	assert_close(ws.force, weight, 1e-8 * weight);
	assert_true(stats_of(fe).statics_iters >= 2); /* the rail did lift off: the law was used */
	rw_loads v = one_wheel(ws.force);
	rw_fe *ref = loads_at(&t, &v, 0.0);
	double peak = 0.0, err = 0.0;
	for (double xi = -10.0; xi <= 10.0; xi += 0.01) {
		rw_point a, b;
		rw_fe_eval(fe, xi, &a);
		rw_fe_eval(ref, xi, &b);
		peak = fmax(peak, fabs(b.w));
		err = fmax(err, fabs(a.w - b.w));
	}
	assert_true(err <= 1e-8 * peak);
	rw_fe_destroy(fe);
	rw_fe_destroy(ref);
}

/* ----------------------------------------------------------- tensionless */

/* The smallest deflection over the window's nodes. */
static double lowest_node(const rw_fe *fe)
{
	double m = 0.0;
	for (int i = 0; i < fe->rail.win.n; i += 2)
		m = fmin(m, fe->rail.u[i]);
	return m;
}

/* Where the rail never lifts (a track whose sleepers and ballast, 300
 * kg/m, follow the rail: the sag under the weight w_g is then larger than
 * the linear uplift, 0.66 of it), tensionless is linear: at 60 km/h the
 * same fields as the linear support to RW_SUPPORT_TOL of the peak, under
 * constant loads and under the coupled quarter car; the linear run is
 * checked not to go below -0.95 w_g, where the law's corner begins. */
static void tensionless_equals_linear_where_the_rail_never_lifts(void **state)
{
	(void)state;
	rw_track_def d = track_with(RW_SUPPORT_LINEAR);
	d.added_mass = 300.0;
	rw_track lin = make_track(d);
	d.support.law = RW_SUPPORT_TENSIONLESS;
	rw_track tl = make_track(d);
	const double wg = weight_per_metre(&d) / d.modulus;
	rw_loads v = single_wheel();
	rw_vehicle_def q = quarter_car();
	for (int model = 0; model < 2; model++) {
		rw_fe *a = model ? coupled_at(&lin, &q, 60 / 3.6) : loads_at(&lin, &v, 60 / 3.6);
		rw_fe *b = model ? coupled_at(&tl, &q, 60 / 3.6) : loads_at(&tl, &v, 60 / 3.6);
		double lowest = 0.0;
		for (int s = 0; s < 50; s++) {
			assert_int_equal(rw_fe_step(a, 20), RW_OK);
			assert_int_equal(rw_fe_step(b, 20), RW_OK);
			lowest = fmin(lowest, lowest_node(a));
		}
		assert_true(lowest > -0.95 * wg);
		assert_int_equal(a->rail.win.n, b->rail.win.n);
		assert_int_equal(a->rail.win.base, b->rail.win.base);
		const double peak = rw_rail_state_peak(&a->rail, a->rail.u);
		for (int i = 0; i < a->rail.win.n; i++)
			assert_close(b->rail.u[i], a->rail.u[i], RW_SUPPORT_TOL * peak);
		rw_wheel_state wa, wb;
		rw_fe_wheel_state(a, 0, &wa);
		rw_fe_wheel_state(b, 0, &wb);
		assert_close(wb.force, wa.force, RW_SUPPORT_TOL * wa.force);
		print_message("%s: lowest %.3f w_g, fields equal\n",
		              model ? "quarter car" : "loads", lowest / wg);
		rw_fe_destroy(a);
		rw_fe_destroy(b);
	}
}

/* Where it does lift (the rail's own weight, w_g = 0.026 mm, against a
 * linear uplift of 0.1 mm), at 60 km/h: ahead of the wheel a stretch of
 * rail hangs free, the foundation's reaction there (the law, as the
 * metrics read it) is the weight's alone, -m g, and nowhere below it; and
 * with nothing pulling it down but its weight the rail lifts more than on
 * the linear support (the classic result of a tensionless foundation), as
 * the static beam by differences said (3.5 times: the statics' test). */
static void tensionless_rail_lifts_off_held_down_by_its_weight(void **state)
{
	(void)state;
	rw_track_def d = track_with(RW_SUPPORT_TENSIONLESS);
	rw_track t = make_track(d), lin = make_track(track_with(RW_SUPPORT_LINEAR));
	rw_loads v = single_wheel();
	rw_fe *fe = loads_at(&t, &v, 60 / 3.6), *ref = loads_at(&lin, &v, 60 / 3.6);
	assert_int_equal(rw_fe_step(fe, 1000), RW_OK);
	assert_int_equal(rw_fe_step(ref, 1000), RW_OK);
	const double mg = weight_per_metre(&d), wg = mg / d.modulus, x = rw_fe_position(fe);
	double free_ahead = 0.0, lowest_q = HUGE_VAL;
	for (double xi = -10.0; xi <= 10.0; xi += 1e-3) {
		rw_point p;
		rw_fe_eval(fe, x + xi, &p);
		rw_quantities qs = rw_quantities_at(&d, &p);
		lowest_q = fmin(lowest_q, qs.pressure);
		if (xi > 0.0 && p.w < -1.05 * wg) {
			assert_close(qs.pressure, -mg, 1e-12 * mg);
			free_ahead += 1e-3;
		}
	}
	assert_true(lowest_q >= -mg * (1.0 + 1e-12));
	assert_true(free_ahead > 0.5 * char_length(&d));
	rw_metrics m, ml;
	assert_int_equal(rw_fe_metrics(fe, &m), RW_OK);
	assert_int_equal(rw_fe_metrics(ref, &ml), RW_OK);
	print_message("lifts %.4f mm (linear %.4f), free over %.2f m ahead\n", 1e3 * m.max_uplift,
	              1e3 * ml.max_uplift, free_ahead);
	assert_true(m.max_uplift > 2.0 * ml.max_uplift);
	rw_fe_destroy(fe);
	rw_fe_destroy(ref);
}

/* ------------------------------------------------------------- friction */

/* The window's mechanical energy: 1/2 v'M v + 1/2 u'K u - F'u under the
 * loads' nodal forces F (constant at rest). */
static double energy(const rw_fe *fe)
{
	const int n = fe->rail.win.n;
	double *y = malloc((size_t)n * sizeof *y);
	assert_non_null(y);
	double e = 0.0;
	rw_band_matvec(n, fe->rail.win.mrow, fe->rail.vel, y); /* 4/dt M v */
	for (int i = 0; i < n; i++)
		e += 0.125 * fe->rail.win.dt * fe->rail.vel[i] * y[i];
	rw_band_matvec(n, fe->rail.win.krow, fe->rail.u, y); /* -2 K u */
	for (int i = 0; i < n; i++)
		e -= 0.25 * fe->rail.u[i] * y[i];
	for (int i = 0; i < fe->rail.f0.count; i++)
		e -= fe->rail.f0.val[i] * fe->rail.u[fe->rail.f0.idx[i]];
	free(y);
	return e;
}

/* A wheel's load put on the rail at once, at rest, on lightly damped
 * track (5 % of critical): a dry friction of 1 kN/m only ever takes energy
 * out. The average-acceleration step turns the friction's power into
 * (v_n + v_n+1) (tanh v_n + tanh v_n+1) >= 0, so the mechanical energy
 * must not rise in any step by more than what an error of RW_SUPPORT_TOL
 * of the deflection could do (P RW_SUPPORT_TOL w); and the vibration it
 * leaves after 0.05 s holds less than a tenth of the energy it holds
 * without friction. A friction of the wrong sign fails both. */
static void dry_friction_only_takes_energy_out(void **state)
{
	(void)state;
	double excess[2];
	for (int withf = 0; withf < 2; withf++) {
		rw_track_def d = track_with(RW_SUPPORT_LINEAR);
		rw_beam b = {d.rail.ei, d.rail.mass, d.modulus, 0.0};
		d.damping = 0.05 * rw_beam_critical_damping(&b);
		d.support.friction = withf ? 1e3 : 0.0;
		rw_track t = make_track(d);
		rw_loads v = one_wheel(0.0);
		rw_fe *fe = loads_at(&t, &v, 0.0);
		v.wheels[0].load = WHEEL_LOAD;
		assert_int_equal(rw_fe_update_loads(fe, &v), RW_OK);
		assert_int_equal(rw_fe_step(fe, 1), RW_OK); /* the load on: F constant from here */
		rw_fe *rest = loads_at(&t, &v, 0.0);
		const double e_static = energy(rest);
		rw_point ps;
		rw_fe_eval(rest, 0.0, &ps);
		const double slack = WHEEL_LOAD * RW_SUPPORT_TOL * ps.w;
		double prev = energy(fe), rise = -HUGE_VAL;
		const int steps = (int)lround(0.05 / rw_fe_dt(fe));
		for (int s = 0; s < steps; s++) {
			assert_int_equal(rw_fe_step(fe, 1), RW_OK);
			const double e = energy(fe);
			rise = fmax(rise, e - prev);
			prev = e;
		}
		excess[withf] = prev - e_static;
		print_message("friction %s: largest rise of the energy in a step %.3g J, left "
		              "%.4g J over the static state\n",
		              withf ? "1 kN/m" : "none", rise, excess[withf]);
		assert_true(rise <= slack);
		assert_true(excess[withf] > 0.0);
		rw_fe_destroy(fe);
		rw_fe_destroy(rest);
	}
	assert_true(excess[1] < 0.1 * excess[0]);
}

/* ------------------------------------------------------------ failures */

/* A step that does not reach the tolerance stops with
 * RW_ERR_NOT_CONVERGED. Nothing in the inputs makes the iteration diverge
 * (its contraction is below 1/2 by construction, core/src/solve/README.md), so the cap
 * is lowered to one iteration: a step on a lifting rail needs three. */
static void a_step_that_does_not_converge_says_so(void **state)
{
	(void)state;
	rw_track t = make_track(track_with(RW_SUPPORT_TENSIONLESS));
	rw_loads v = single_wheel();
	rw_vehicle_def q = quarter_car();
	for (int model = 0; model < 2; model++) {
		rw_fe *fe = model ? coupled_at(&t, &q, 60 / 3.6) : loads_at(&t, &v, 60 / 3.6);
		assert_int_equal(rw_fe_step(fe, 10), RW_OK);
		fe->rail.max_iter = 1;
		assert_int_equal(rw_fe_step(fe, 10), RW_ERR_NOT_CONVERGED);
		rw_fe_destroy(fe);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(support_values_are_checked_when_the_track_is_built),
	    cmocka_unit_test(static_deflection_on_nonlinear_supports_matches_differences),
	    cmocka_unit_test(hardening_rail_rolling_slowly_stays_on_its_static_solution),
	    cmocka_unit_test(the_remainder_carried_across_shifts_is_the_new_windows),
	    cmocka_unit_test(coupled_statics_on_a_tensionless_support_carry_the_weight),
	    cmocka_unit_test(tensionless_equals_linear_where_the_rail_never_lifts),
	    cmocka_unit_test(tensionless_rail_lifts_off_held_down_by_its_weight),
	    cmocka_unit_test(dry_friction_only_takes_energy_out),
	    cmocka_unit_test(a_step_that_does_not_converge_says_so),
	};
	return cmocka_run_group_tests_name("nonlinear support", tests, NULL, NULL);
}
