/* The track's receptance, resonances, critical speed and P2 against closed
 * forms and limits: the Winkler track's static and harmonic receptance in
 * Zimmermann's form, a discrete track's static deflection converging to
 * Winkler's as the spacing shrinks (observed order 4), the Timoshenko rail
 * tending to Euler-Bernoulli (order 1 in 1 / kGA), reciprocity of the
 * Floquet solution, the pinned-pinned frequency where the mid-span peak
 * is, the Winkler track's resonance in closed form, the critical speed on
 * a Pasternak layer, P2 on stiff pads tending to the paper's. The long
 * finite track and the quadratures of tests/track/reference.py are
 * tests/track/track_test.py's. */
#include "testutil.h"

#include "layered.h"
#include "oom.h"

#include "freq/local.h"
#include "freq/receptance.h"

#include <complex.h>
#include <float.h>

#define J ((double complex)I)

static double complex alpha(const rw_track *t, double f, double xf, double xr)
{
	double re, im;
	assert_int_equal(rw_receptance(t, f, xf, xr, &re, &im), RW_OK);
	return re + J * im;
}

static rw_track track_of(const rw_track_def *d)
{
	rw_track t;
	assert_int_equal(rw_track_init(&t, d), RW_OK);
	return t;
}

static rw_track_def layered_def(rw_sleepers where)
{
	return layered_track_def(where, RW_RAIL_EULER_BERNOULLI);
}

static void static_receptance_of_the_paper_track_is_zimmermanns(void **state)
{
	(void)state;
	rw_track t = uniform_track(24e6, 0.1);
	const double ei = t.def.rail.ei, beta = pow(24e6 / (4.0 * ei), 0.25);
	const double xs[] = {0.0, 0.3, 1.0, 2.5};
	for (int i = 0; i < 4; i++) {
		const double bx = beta * xs[i];
		const double want = exp(-bx) * (cos(bx) + sin(bx)) / (8.0 * ei * beta * beta * beta);
		double complex a = alpha(&t, 0.0, 1.0, 1.0 + xs[i]);
		const double w0 = 1.0 / (8.0 * ei * beta * beta * beta);
		assert_close(creal(a), want, 1e-13 * w0);
		assert_close(cimag(a), 0.0, 1e-13 * w0);
	}
}

/* A harmonic force on the Winkler layer: the four roots beta (+-1 +- i),
 * beta^4 = (k + i Omega c - m Omega^2) / 4EI, give Zimmermann's form with a
 * complex beta (the principal root puts beta (1 + i) and beta (-1 + i) in
 * the upper half plane). */
static void harmonic_receptance_of_the_paper_track_is_zimmermanns_with_complex_beta(void **state)
{
	(void)state;
	rw_track t = uniform_track(24e6, 0.1);
	const double ei = t.def.rail.ei, m = t.def.rail.mass, c = t.def.damping;
	const double fs[] = {20.0, 80.0, 300.0, 2000.0};
	for (int i = 0; i < 4; i++) {
		const double w = 2.0 * M_PI * fs[i];
		const double complex beta = cpow((24e6 + J * w * c - m * w * w) / (4.0 * ei), 0.25);
		for (double x = 0.0; x < 2.0; x += 0.65) {
			const double complex want = cexp(-beta * x) * (ccos(beta * x) + csin(beta * x)) /
			                            (8.0 * ei * beta * beta * beta);
			assert_close(cabs(alpha(&t, fs[i], 0.0, x) - want), 0.0, 1e-13 * cabs(want));
		}
	}
}

/* The discrete support is the smeared one plus its aliases at wavenumbers
 * 2 pi n / d, whose share falls as (beta d)^4: the static deflection over a
 * sleeper and at mid-span converges to Zimmermann's at order 4 as the
 * spacing shrinks at a fixed static modulus (each seat k d, pads five times
 * the ballast's share). */
static void discrete_static_deflection_converges_to_winklers_at_order_four(void **state)
{
	(void)state;
	const double u = 24e6;
	rw_track_def d = layered_def(RW_SLEEPERS_DISCRETE);
	const double ei = d.rail.ei, beta = pow(u / (4.0 * ei), 0.25);
	const double w0 = 1.0 / (8.0 * ei * beta * beta * beta);
	double prev[2] = {0.0, 0.0};
	for (double s = 0.8; s > 0.04; s /= 2.0) {
		d.sleeper_spacing = s;
		d.layers.pad.stiffness = 5.0 * u * s;
		d.layers.ballast.stiffness = 1.0 / (1.0 / (u * s) - 1.0 / d.layers.pad.stiffness);
		d.modulus = u;
		rw_track t = track_of(&d);
		double err[2] = {creal(alpha(&t, 0.0, 0.0, 0.0)) / w0 - 1.0,
		                 creal(alpha(&t, 0.0, 0.5 * s, 0.5 * s)) / w0 - 1.0};
		for (int k = 0; k < 2; k++) {
			if (prev[k] != 0.0 && s < 0.3) {
				double order = log2(prev[k] / err[k]);
				assert_close(order, 4.0, 0.15);
			}
			prev[k] = err[k];
		}
		/* stiffer than Winkler over a sleeper, softer at mid-span */
		assert_true(err[0] < 0.0 && err[1] > 0.0);
	}
}

/* kGA grows and rho I falls as the area A grows with EI and m held: both
 * corrections of the Timoshenko rail are of order 1 / A, so the distance
 * to the Euler-Bernoulli receptance falls tenfold per decade of A. */
static void timoshenko_tends_to_euler_bernoulli_at_order_one_in_the_shear_flexibility(void **state)
{
	(void)state;
	for (int w = 0; w < 2; w++) {
		rw_track_def d = layered_def(w ? RW_SLEEPERS_DISCRETE : RW_SLEEPERS_SMEARED);
		d.layers.pad.loss_factor = 0.2;
		rw_track eb = track_of(&d);
		d.rail_model = RW_RAIL_TIMOSHENKO;
		const double fs[2] = {300.0, 1500.0};
		for (int i = 0; i < 2; i++) {
			double prev = 0.0;
			for (int k = 2; k <= 4; k++) {
				d.rail.area = 82.65e-4 * pow(10.0, k);
				rw_track t = track_of(&d);
				double err = 0.0;
				for (double x = 0.0; x < 0.6; x += 0.275) {
					double complex a = alpha(&eb, fs[i], 0.0, x);
					err = fmax(err, cabs(alpha(&t, fs[i], 0.0, x) - a) / cabs(a));
				}
				if (prev > 0.0)
					assert_close(prev / err, 10.0, 0.2);
				prev = err;
			}
		}
	}
}

/* Maxwell-Betti: the displacement at b under a force at a is the one at a
 * under the force at b, a property of the track the Floquet solution is
 * not built to have (its two sides differ). To the rounding its decaying
 * waves allow: their eigenvectors come out of a bay matrix whose largest
 * eigenvalue is e^(beta d), beta of the Euler-Bernoulli rail (which
 * decays faster than Timoshenko's), so 16 eps e^(2 beta d), 1.4e-10 at
 * 5 kHz and 6e-6 at 20 kHz on R65 at 0.55 m. */
static void discrete_receptance_is_reciprocal(void **state)
{
	(void)state;
	for (int m = 0; m < 2; m++) {
		rw_track_def d = layered_def(RW_SLEEPERS_DISCRETE);
		d.rail_model = m ? RW_RAIL_TIMOSHENKO : RW_RAIL_EULER_BERNOULLI;
		d.layers.ballast.loss_factor = 0.5;
		rw_track t = track_of(&d);
		const double fs[] = {0.0, 77.0, 400.0, 1100.0, 3000.0, 5000.0, 2e4};
		for (int i = 0; i < 7; i++) {
			const double w = 2.0 * M_PI * fs[i];
			const double bd = pow(d.rail.mass * w * w / d.rail.ei, 0.25) * d.sleeper_spacing;
			double complex ab = alpha(&t, fs[i], 0.1, 1.3), ba = alpha(&t, fs[i], 1.3, 0.1);
			assert_close(cabs(ab - ba), 0.0, 16.0 * DBL_EPSILON * exp(2.0 * bd) * cabs(ab));
		}
	}
}

/* Without any damping a propagating wave is taken in the limit of
 * vanishing damping: the receptance is the damped one's limit, the
 * damping's effect linear in it (smeared and discrete, in the pass bands
 * above the full-track resonance). */
static void undamped_receptance_is_the_limit_of_vanishing_damping(void **state)
{
	(void)state;
	for (int w = 0; w < 2; w++) {
		rw_track_def d = layered_def(w ? RW_SLEEPERS_DISCRETE : RW_SLEEPERS_SMEARED);
		d.layers.pad.damping = d.layers.ballast.damping = 0.0;
		rw_track free = track_of(&d);
		rw_track damped[2];
		for (int i = 0; i < 2; i++) {
			d.layers.pad.damping = d.layers.ballast.damping = i ? 1e-3 : 1e-1;
			damped[i] = track_of(&d);
		}
		const double fs[] = {150.0, 700.0, 1500.0, 3000.0};
		for (int i = 0; i < 4; i++) {
			double complex a0 = alpha(&free, fs[i], 0.0, 2.3);
			double e1 = cabs(alpha(&damped[0], fs[i], 0.0, 2.3) - a0) / cabs(a0);
			double e2 = cabs(alpha(&damped[1], fs[i], 0.0, 2.3) - a0) / cabs(a0);
			assert_true(e1 < 1e-5);
			assert_close(e1 / e2, 100.0, 10.0);
		}
	}
}

/* A loss factor eta is the dashpot c = eta k / Omega at that frequency. */
static void loss_factor_is_the_equivalent_dashpot_at_its_frequency(void **state)
{
	(void)state;
	for (int w = 0; w < 2; w++) {
		rw_track_def d = layered_def(w ? RW_SLEEPERS_DISCRETE : RW_SLEEPERS_SMEARED);
		const double f = 250.0, omega = 2.0 * M_PI * f;
		d.layers.pad = (rw_layer){150e6, 0.0, 0.25};
		rw_track a = track_of(&d);
		d.layers.pad = (rw_layer){150e6, 0.25 * 150e6 / omega, 0.0};
		rw_track b = track_of(&d);
		double complex x = alpha(&a, f, 0.0, 0.4), y = alpha(&b, f, 0.0, 0.4);
		assert_close(cabs(x - y), 0.0, 1e-13 * cabs(y));
	}
}

typedef struct peak_probe {
	const rw_track *t;
	double x;
} peak_probe;

static double magnitude_at(const peak_probe *p, double f) { return cabs(alpha(p->t, f, p->x, p->x)); }

/* The pinned-pinned mode has nodes at the sleepers: its frequency is the
 * bare rail's at the wavenumber pi / d, and the mid-span's point
 * receptance peaks there. Checked on the receptance itself (the largest
 * of |alpha| at mid-span on a fine grid about it), and against PHYSICS.md's
 * figures (R65 at 0.55 m: 1760 Hz Euler-Bernoulli, about 1.25 kHz
 * Timoshenko; UIC60 at 0.6 m: 1.44 and 1.08 kHz quoted, 1.42 and 1.07 from
 * their formulas with UIC60's I = 3055 cm^4 and 60.21 kg/m). */
static void pinned_pinned_frequency_is_where_the_mid_span_peaks(void **state)
{
	(void)state;
	const struct {
		const char *rail;
		double spacing, eb, timoshenko, tol;
	} cases[] = {{"R65", 0.55, 1760.0, 1250.0, 0.002}, {"UIC60", 0.6, 1440.0, 1080.0, 0.015}};
	for (int c = 0; c < 2; c++) {
		for (int m = 0; m < 2; m++) {
			rw_track_def d = layered_def(RW_SLEEPERS_DISCRETE);
			d.rail = *rw_rail_find(cases[c].rail);
			d.sleeper_spacing = cases[c].spacing;
			d.modulus = rw_layers_modulus(&d.layers, d.sleeper_spacing);
			d.rail_model = m ? RW_RAIL_TIMOSHENKO : RW_RAIL_EULER_BERNOULLI;
			rw_track t = track_of(&d);
			const double fpp = rw_track_pinned_pinned(&t);
			const double quoted = m ? cases[c].timoshenko : cases[c].eb;
			assert_close(fpp / quoted, 1.0, cases[c].tol);
			if (!m)
				assert_close(fpp,
				             pow(M_PI / d.sleeper_spacing, 2) *
				                 sqrt(d.rail.ei / d.rail.mass) / (2.0 * M_PI),
				             1e-12 * fpp);
			/* the peak on a grid of steps 1e-4 f_pp about it */
			peak_probe p = {&t, 0.5 * d.sleeper_spacing};
			double best = 0.0, at = 0.0;
			for (int i = -20; i <= 20; i++) {
				const double f = fpp * (1.0 + 1e-4 * (i + 0.5));
				const double a = magnitude_at(&p, f);
				if (a > best) {
					best = a;
					at = f;
				}
			}
			assert_close(at / fpp, 1.0, 1e-4);
		}
	}
}

/* On the Winkler layer |alpha(0)| = 1 / (8 EI |beta|^3) is largest where
 * |k + i Omega c - m Omega^2| is least: Omega^2 = k / m - c^2 / (2 m^2). */
static void winkler_resonance_is_where_the_support_stiffness_is_least(void **state)
{
	(void)state;
	rw_track t = uniform_track(56e6, 0.2);
	rw_resonance r[RW_MAX_RESONANCES];
	int n;
	assert_int_equal(rw_track_resonances(&t, r, &n), RW_OK);
	assert_int_equal(n, 1);
	assert_int_equal(r[0].kind, RW_RESONANCE_FULL_TRACK);
	const double k = 56e6, m = t.def.rail.mass, c = t.def.damping;
	assert_close(r[0].frequency, sqrt(k / m - c * c / (2.0 * m * m)) / (2.0 * M_PI),
	             2e-6 * r[0].frequency);
}

/* Each resonance is what it says: a peak or a dip of |alpha| at the
 * sleeper, the sleeper anti-resonance near the seat's own pole
 * sqrt((k_p + k_b) / m_s), the full-track resonance below it, the pad
 * resonance above, the pinned-pinned frequency last. */
static void resonances_are_the_extrema_they_name(void **state)
{
	(void)state;
	for (int w = 0; w < 2; w++) {
		rw_track_def d = layered_def(w ? RW_SLEEPERS_DISCRETE : RW_SLEEPERS_SMEARED);
		d.rail_model = RW_RAIL_TIMOSHENKO;
		rw_track t = track_of(&d);
		rw_resonance r[RW_MAX_RESONANCES];
		int n;
		assert_int_equal(rw_track_resonances(&t, r, &n), RW_OK);
		assert_int_equal(n, w ? 5 : 3);
		const rw_resonance_kind order[] = {RW_RESONANCE_FULL_TRACK, RW_RESONANCE_SLEEPER_ANTI,
		                                   RW_RESONANCE_PAD, RW_RESONANCE_PINNED_PINNED,
		                                   RW_RESONANCE_PINNED_ANTI};
		peak_probe p = {&t, 0.0};
		for (int i = 0; i < n; i++) {
			assert_int_equal(r[i].kind, order[i]);
			assert_true(i == 0 || r[i].frequency > r[i - 1].frequency);
			if (r[i].kind == RW_RESONANCE_PINNED_PINNED)
				continue;
			const double here = magnitude_at(&p, r[i].frequency);
			const double sign = r[i].kind == RW_RESONANCE_FULL_TRACK || r[i].kind == RW_RESONANCE_PAD
			                        ? 1.0
			                        : -1.0;
			for (int s = -1; s <= 1; s += 2)
				assert_true(sign * (here - magnitude_at(&p, r[i].frequency * (1 + 1e-3 * s))) > 0);
		}
		const double pole = sqrt((150e6 + 60e6) / 135.0) / (2.0 * M_PI);
		assert_true(fabs(log(r[1].frequency / pole)) < log(2.0));
		assert_true(r[0].frequency > 50.0 && r[0].frequency < 300.0); /* PHYSICS.md's band */
	}
}

/* On the Winkler layer the critical speed is (4 k EI / m^2)^(1/4), with a
 * Pasternak layer sqrt((2 sqrt(k EI) + G_p) / m): the general search
 * (phase speeds' minima) against both. */
static void critical_speed_with_a_pasternak_layer_is_the_closed_form(void **state)
{
	(void)state;
	rw_track_def d = rw_track_default_def();
	d.modulus = 56e6;
	double v;
	assert_int_equal(rw_track_critical_speed(&d, d.modulus, &v), RW_OK);
	rw_beam b = {d.rail.ei, d.rail.mass, 56e6, 0.0};
	assert_true(v == rw_beam_critical_speed(&b));
	const double gps[] = {1e5, 1e6, 2e7};
	for (int i = 0; i < 3; i++) {
		d.pasternak = gps[i];
		assert_int_equal(rw_track_critical_speed(&d, d.modulus, &v), RW_OK);
		const double want = sqrt((2.0 * sqrt(56e6 * d.rail.ei) + gps[i]) / d.rail.mass);
		assert_close(v, want, 1e-9 * want);
	}
	/* and on a Timoshenko rail of a huge area, the Euler-Bernoulli figure */
	d.pasternak = 0.0;
	d.rail_model = RW_RAIL_TIMOSHENKO;
	d.rail.area = 1e3;
	assert_int_equal(rw_track_critical_speed(&d, d.modulus, &v), RW_OK);
	assert_close(v, rw_beam_critical_speed(&b), 1e-5 * v);
}

/* P2 on the paper's track is rw_p2_frequency's figure to the bit. On
 * layers whose static modulus is the paper's, the seat's stiffness departs
 * from it only through the sleeper's inertia: as the sleeper's mass
 * vanishes (on pads a hundred times the seat, no damping but a trace in the
 * ballast), P2 tends to the paper's, at order one in the mass (it adds to
 * the rail's), until the peak search's 5e-8 of its frequency. */
static void p2_on_a_vanishing_sleeper_tends_to_the_papers(void **state)
{
	(void)state;
	rw_track t = uniform_track(24e6, 0.1);
	const double mass = 2760.0, kh = 1.4e9;
	double f;
	assert_int_equal(rw_p2_frequency_track(&t, 24e6, 0.0, mass, kh, &f), RW_OK);
	rw_beam b = rw_track_beam_at(&t, 0.0);
	assert_true(f == rw_p2_frequency(&b, mass, kh));
	const double want = f;
	double prev = 0.0;
	for (double ms = 1.0; ms > 1e-3; ms /= 10.0) {
		rw_track_def d = layered_def(RW_SLEEPERS_SMEARED);
		const double seat = 24e6 * d.sleeper_spacing;
		d.layers.pad = (rw_layer){100.0 * seat, 0.0, 0.0};
		d.layers.ballast = (rw_layer){1.0 / (1.0 / seat - 1.0 / (100.0 * seat)), 1.0, 0.0};
		d.layers.sleeper_mass = ms;
		d.modulus = 24e6;
		rw_track l = track_of(&d);
		assert_int_equal(rw_p2_frequency_track(&l, 24e6, 0.0, mass, kh, &f), RW_OK);
		double err = fabs(f / want - 1.0);
		if (prev > 0.0)
			assert_close(prev / err, 10.0, 0.5);
		prev = err;
	}
	assert_true(prev < 1e-5);
}

static void sweep_is_log_spaced_and_pointwise(void **state)
{
	(void)state;
	rw_track_def d = layered_def(RW_SLEEPERS_DISCRETE);
	rw_track t = track_of(&d);
	double f[5], re[5], im[5];
	assert_int_equal(rw_receptance_sweep(&t, 10.0, 5000.0, 5, 0.275, 0.275, f, re, im), RW_OK);
	assert_true(f[0] == 10.0 && f[4] == 5000.0);
	for (int i = 0; i < 5; i++) {
		assert_close(f[i], 10.0 * pow(500.0, i / 4.0), 1e-12 * f[i]);
		double complex a = alpha(&t, f[i], 0.275, 0.275);
		assert_true(creal(a) == re[i] && cimag(a) == im[i]);
	}
	assert_int_equal(rw_receptance_sweep(&t, 10.0, 10.0, 1, 0.0, 0.0, f, re, im), RW_OK);
	assert_int_equal(rw_receptance_sweep(&t, 10.0, 10.0, 2, 0.0, 0.0, f, re, im), RW_ERR_RANGE);
	assert_int_equal(rw_receptance_sweep(&t, 0.0, 10.0, 2, 0.0, 0.0, f, re, im), RW_ERR_RANGE);
	assert_int_equal(rw_receptance_sweep(&t, 1.0, 10.0, 0, 0.0, 0.0, f, re, im), RW_ERR_RANGE);
}

static void receptance_refuses_what_it_cannot_give(void **state)
{
	(void)state;
	double re, im;
	rw_track_def d = rw_track_default_def();
	d.joints.spacing = 25.0;
	rw_track t = track_of(&d);
	assert_int_equal(rw_receptance(&t, 100.0, 0.0, 0.0, &re, &im), RW_ERR_NOT_UNIFORM);
	d = rw_track_default_def();
	d.support.law = RW_SUPPORT_TENSIONLESS;
	t = track_of(&d);
	assert_int_equal(rw_receptance(&t, 100.0, 0.0, 0.0, &re, &im), RW_ERR_NONLINEAR);
	t = uniform_track(24e6, 0.1);
	assert_int_equal(rw_receptance(&t, -1.0, 0.0, 0.0, &re, &im), RW_ERR_RANGE);
	assert_non_null(strstr(rw_status_why(RW_ERR_RANGE), "frequency -1 Hz"));
	assert_int_equal(rw_receptance(&t, 3e4, 0.0, 0.0, &re, &im), RW_ERR_RANGE);
	assert_int_equal(rw_receptance(&t, 10.0, NAN, 0.0, &re, &im), RW_ERR_RANGE);
	rw_track_def l = layered_def(RW_SLEEPERS_SMEARED);
	t = track_of(&l);
	assert_int_equal(rw_p2_frequency_track(&t, 1e9, 0.0, 1000.0, 1e9, &re), RW_ERR_RANGE);
	assert_int_equal(rw_p2_frequency_track(&t, 24e6, 0.0, -1.0, 1e9, &re), RW_ERR_RANGE);
}

/* Nothing of the frequency domain takes memory (the sweep fills the
 * caller's arrays), so none of it can fail for it: every allocation
 * through the hook is refused and counted, and none is asked for. */
static void frequency_domain_allocates_nothing(void **state)
{
	(void)state;
	rw_track_def d = layered_def(RW_SLEEPERS_DISCRETE);
	d.rail_model = RW_RAIL_TIMOSHENKO;
	rw_track disc = track_of(&d);
	d.layers.sleepers = RW_SLEEPERS_SMEARED;
	rw_track smeared = track_of(&d);
	rw_set_allocator(oom_alloc, NULL);
	atomic_store(&oom.calls, 0);
	atomic_store(&oom.fail_at, 1);
	oom_arm();
	double f[50], re[50], im[50], v;
	assert_int_equal(rw_receptance_sweep(&disc, 10.0, 5000.0, 50, 0.0, 0.0, f, re, im), RW_OK);
	assert_int_equal(rw_receptance_sweep(&smeared, 10.0, 5000.0, 50, 0.0, 0.3, f, re, im), RW_OK);
	rw_resonance r[RW_MAX_RESONANCES];
	int n;
	assert_int_equal(rw_track_resonances(&disc, r, &n), RW_OK);
	assert_int_equal(rw_track_critical_speed(&d, d.modulus, &v), RW_OK);
	assert_int_equal(rw_p2_frequency_track(&disc, d.modulus, 0.0, 1000.0, 1.4e9, &v), RW_OK);
	rw_steady st;
	assert_int_equal(rw_steady_init_track(&st, &smeared, 100.0), RW_OK);
	rw_loads l = single_wheel();
	rw_metrics m;
	assert_int_equal(rw_steady_metrics(&st, &smeared.def, &l, &m), RW_OK);
	oom_disarm();
	assert_int_equal(atomic_load(&oom.calls), 0);
	rw_set_allocator(NULL, NULL);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(static_receptance_of_the_paper_track_is_zimmermanns),
	    cmocka_unit_test(harmonic_receptance_of_the_paper_track_is_zimmermanns_with_complex_beta),
	    cmocka_unit_test(discrete_static_deflection_converges_to_winklers_at_order_four),
	    cmocka_unit_test(timoshenko_tends_to_euler_bernoulli_at_order_one_in_the_shear_flexibility),
	    cmocka_unit_test(discrete_receptance_is_reciprocal),
	    cmocka_unit_test(undamped_receptance_is_the_limit_of_vanishing_damping),
	    cmocka_unit_test(loss_factor_is_the_equivalent_dashpot_at_its_frequency),
	    cmocka_unit_test(pinned_pinned_frequency_is_where_the_mid_span_peaks),
	    cmocka_unit_test(winkler_resonance_is_where_the_support_stiffness_is_least),
	    cmocka_unit_test(resonances_are_the_extrema_they_name),
	    cmocka_unit_test(critical_speed_with_a_pasternak_layer_is_the_closed_form),
	    cmocka_unit_test(p2_on_a_vanishing_sleeper_tends_to_the_papers),
	    cmocka_unit_test(sweep_is_log_spaced_and_pointwise),
	    cmocka_unit_test(receptance_refuses_what_it_cannot_give),
	    cmocka_unit_test(frequency_domain_allocates_nothing),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
