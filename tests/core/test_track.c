/* Track and vehicle inputs: the random field's range, reproducibility and
 * correlation, the joint profile, the input checks and the status table. */
#include "testutil.h"

#include <string.h>

static rw_track random_track(uint64_t seed, double corr)
{
	rw_track_def d = rw_track_default_def();
	d.random.enabled = true;
	d.random.lo = 55e6;
	d.random.hi = 236e6;
	d.random.corr = corr;
	d.random.seed = seed;
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	return t;
}

static void random_field_stays_in_range_and_repeats_by_seed(void **state)
{
	(void)state;
	rw_track a = random_track(7, 3.0), b = random_track(7, 3.0), c = random_track(8, 3.0);
	double lo = HUGE_VAL, hi = -HUGE_VAL, mean = 0.0, differ = 0.0;
	const int n = 100000;
	for (int i = 0; i < n; i++) {
		double x = 0.1 * i, k = rw_track_modulus_at(&a, x);
		lo = fmin(lo, k);
		hi = fmax(hi, k);
		mean += k / n;
		assert_true(k == rw_track_modulus_at(&b, x));
		differ = fmax(differ, fabs(k - rw_track_modulus_at(&c, x)));
	}
	assert_true(lo >= 55e6 && hi <= 236e6);
	assert_true(hi - lo > 0.8 * (236e6 - 55e6)); /* the field uses its range */
	assert_true(differ > 50e6);                  /* another seed, another track */
	/* uniform marginal: the mean is mid-range, within the sampling scatter of
	 * a 10 km record with a 3 m correlation length */
	assert_close(mean, 0.5 * (55e6 + 236e6), 0.05 * (236e6 - 55e6));
}

/* Measured on the field itself: the Gaussian behind it has correlation
 * exp(-(r/corr)^2), e^-1 at r = corr, and mapped through its distribution
 * function to uniform values the correlation becomes (6/pi) asin(rho/2)
 * (the Gaussian copula), 0.3533 there. A 64-mode realisation scatters by
 * about 1/sqrt(128) = 0.09 around it, so the mean over 16 seeds of records
 * 2000 correlation lengths long scatters by 0.022: within 0.05 of the
 * target at r = corr (where the copula halves the scatter), and within 0.07
 * (three of it) of zero at r = 3 corr. */
static double field_correlation(uint64_t seed, double corr, double lag)
{
	rw_track t = random_track(seed, corr);
	const double lo = t.def.random.lo, span = t.def.random.hi - t.def.random.lo;
	const int n = 20000;
	const double dx = 2000.0 * corr / n;
	double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
	for (int i = 0; i < n; i++) {
		double a = (rw_track_modulus_at(&t, i * dx) - lo) / span;
		double b = (rw_track_modulus_at(&t, i * dx + lag) - lo) / span;
		sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b;
	}
	double cov = sab / n - sa / n * sb / n;
	return cov / sqrt((saa / n - sa * sa / n / n) * (sbb / n - sb * sb / n / n));
}

static void random_field_has_the_correlation_length_asked_for(void **state)
{
	(void)state;
	const double corr = 2.0;
	double at_corr = 0.0, far = 0.0;
	for (uint64_t seed = 1; seed <= 16; seed++) {
		at_corr += field_correlation(seed, corr, corr) / 16.0;
		far += field_correlation(seed, corr, 3.0 * corr) / 16.0;
	}
	assert_close(at_corr, 6.0 / M_PI * asin(exp(-1.0) / 2.0), 0.05);
	assert_close(far, 0.0, 0.07);
}

static void joint_profile_follows_the_zone(void **state)
{
	(void)state;
	rw_track_def d = rw_track_default_def();
	d.joints.spacing = 25.0;
	d.joints.offset = 5.0;
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	const double k = d.modulus;
	for (int j = -1; j <= 2; j++) {
		double c = 5.0 + 25.0 * j;
		assert_close(rw_track_modulus_at(&t, c), d.joints.bar * k, 1e-6 * k);
		assert_close(rw_track_modulus_at(&t, c + 0.4), d.joints.dip * k, 1e-6 * k);
		assert_close(rw_track_modulus_at(&t, c - 0.4), d.joints.dip * k, 1e-6 * k);
		assert_close(rw_track_modulus_at(&t, c + 1.275), k, 1e-6 * k);
		assert_close(rw_track_modulus_at(&t, c + 12.5), k, 1e-6 * k);
	}
	double br[16];
	int n = rw_track_breaks(&t, 0.0, 10.0, br, 16);
	assert_int_equal(n, 5);
	assert_close(br[0], 5.0 - 1.275, 1e-12);
	assert_close(br[2], 5.0, 1e-12);
	assert_close(br[4], 5.0 + 1.275, 1e-12);
}

/* RW_ERR_RANGE, and rw_status_why naming the parameter, its value and
 * what is allowed. */
#define assert_refused(call, why)                                                                  \
	do {                                                                                       \
		assert_int_equal((call), RW_ERR_RANGE);                                            \
		assert_string_equal(rw_status_why(RW_ERR_RANGE),                                   \
		                    "a parameter is outside its physical range: " why);            \
	} while (0)

static void bad_track_inputs_are_refused(void **state)
{
	(void)state;
	rw_track t;
	rw_track_def d = rw_track_default_def();
	d.modulus = -1.0;
	assert_refused(rw_track_init(&t, &d),
	               "foundation modulus, N/m^2 -1: must be positive and finite");
	d = rw_track_default_def();
	d.modulus = (double)NAN;
	assert_refused(rw_track_init(&t, &d),
	               "foundation modulus, N/m^2 nan: must be positive and finite");
	d = rw_track_default_def();
	d.segment_count = 2;
	d.segments[0] = (rw_segment){10.0, 50e6, -1};
	d.segments[1] = (rw_segment){5.0, 50e6, -1}; /* not sorted */
	assert_refused(rw_track_init(&t, &d),
	               "segment 2 starts at 5 m, not after segment 1's 10 m");
	d = rw_track_default_def();
	d.random.enabled = true;
	d.random.lo = 100e6;
	d.random.hi = 50e6; /* inverted */
	assert_refused(rw_track_init(&t, &d),
	               "random modulus high 5e+07 N/m^2: at least the low 1e+08 N/m^2");
	d = rw_track_default_def();
	d.joints.spacing = 2.0; /* shorter than the joint zone */
	assert_refused(rw_track_init(&t, &d), "joint zone 2.55 m: at most the joint spacing 2 m");
	rw_loads v;
	assert_int_equal(rw_loads_from_wheels(&v, "none", NULL, 0), RW_ERR_NO_WHEELS);
	rw_wheel w = {0.0, -5.0};
	assert_refused(rw_loads_from_wheels(&v, "neg", &w, 1),
	               "wheel 1: offset 0 m, load -5 N: the offset must be finite, the load zero "
	               "or positive and finite");
	/* another status says only its message: the reason belongs to the
	 * refusal it was recorded for */
	assert_string_equal(rw_status_why(RW_ERR_NO_WHEELS), rw_status_message(RW_ERR_NO_WHEELS));
	rw_formula f = {1, 2, 3, 4.6, 4.0, 0.0, 230e3}; /* bogies overlap */
	assert_refused(rw_loads_from_formula(&v, "X", &f),
	               "bogie centres 4 m: must exceed the bogie base 4.6 m");
	rw_fe *fe;
	rw_track ok = uniform_track(24e6, 0.1);
	rw_loads one = single_wheel();
	rw_fe_def fd = rw_fe_default_def();
	fd.element = -0.1;
	assert_refused(rw_fe_create(&fe, &ok, &one, &fd),
	               "element, m -0.1: must be zero or positive and finite");
	assert_null(fe);
	fd.element = 1e-4; /* 20 m of window in 200 000 elements: refused, not allocated */
	assert_int_equal(rw_fe_create(&fe, &ok, &one, &fd), RW_ERR_TOO_LARGE);
	assert_null(fe);
}

/* splitmix64 is Vigna's reference generator: from the state 1234567 its
 * first five outputs are those of his splitmix64.c (recomputed from the
 * definition in Python, an independent implementation), and output i of
 * a stream read directly is the (i + 1)-th of stepping through it, for i
 * up to 1000 and across the wrap of the 64-bit state. */
static void splitmix64_gives_the_reference_sequence(void **state)
{
	(void)state;
	const uint64_t ref[5] = {6457827717110365317u, 3203168211198807973u, 9817491932198370423u,
	                         4593380528125082431u, 16408922859458223821u};
	uint64_t s = 1234567;
	for (int i = 0; i < 5; i++)
		assert_true(rw_splitmix64(&s) == ref[i]);
	const uint64_t seeds[2] = {42, UINT64_MAX - 5};
	for (int k = 0; k < 2; k++) {
		s = seeds[k];
		for (uint64_t i = 0; i <= 1000; i++)
			assert_true(rw_splitmix64(&s) == rw_splitmix64_at(seeds[k], i));
	}
}

/* A concrete-sleeper rail seat (PHYSICS.md section 5's example): pad 150
 * MN/m, ballast 60 MN/m, 0.55 m. */
static rw_layers example_layers(void)
{
	rw_layers l;
	memset(&l, 0, sizeof l);
	l.enabled = true;
	l.pad = (rw_layer){150e6, 30e3, 0.0};
	l.sleeper_mass = 135.0;
	l.ballast = (rw_layer){60e6, 50e3, 0.0};
	return l;
}

static void layers_static_modulus_is_pads_and_ballast_in_series(void **state)
{
	(void)state;
	rw_layers l = example_layers();
	/* PHYSICS.md: 150 and 60 MN/m in series over 0.55 m give 78 MPa */
	assert_close(rw_layers_modulus(&l, 0.55), 150e6 * 60e6 / 210e6 / 0.55, 1e-6);
	assert_close(rw_layers_modulus(&l, 0.55), 78e6, 0.1e6);
	/* with a ballast mass on a subgrade, the subgrade joins the series */
	l.ballast_mass = 500.0;
	l.subgrade = (rw_layer){80e6, 30e3, 0.0};
	double below = 60e6 * 80e6 / 140e6;
	assert_close(rw_layers_modulus(&l, 0.6), 150e6 * below / (150e6 + below) / 0.6, 1e-6);
	/* the dynamic stiffness at omega 0 is the static one, and the masses
	 * make it fall with frequency below the pad resonance */
	double re, im;
	rw_layers_stiffness(&l, 0.0, &re, &im);
	assert_close(re, rw_layers_modulus(&l, 0.6) * 0.6, 1e-6);
	assert_true(im == 0.0);
}

static void layers_scaled_to_a_modulus_scale_the_ballast_alone(void **state)
{
	(void)state;
	rw_layers l = example_layers(), s;
	/* the paper's summer 24 MPa with a 150 MN/m pad needs about 15 MN/m of
	 * ballast (PHYSICS.md): 1 / k_b = 1 / (U d) - 1 / k_p */
	assert_int_equal(rw_layers_scaled(&l, 0.55, 24e6, &s), RW_OK);
	assert_close(s.ballast.stiffness, 1.0 / (1.0 / (24e6 * 0.55) - 1.0 / 150e6), 1e-6);
	assert_close(rw_layers_modulus(&s, 0.55), 24e6, 1e-6);
	assert_true(s.pad.stiffness == l.pad.stiffness && s.sleeper_mass == l.sleeper_mass &&
	            s.ballast.damping == l.ballast.damping);
	/* its own modulus gives an exact copy */
	assert_int_equal(rw_layers_scaled(&l, 0.55, rw_layers_modulus(&l, 0.55), &s), RW_OK);
	assert_true(memcmp(&s, &l, sizeof s) == 0);
	/* pads of 150 MN/m cannot give 300 MPa at 0.55 m (165 MN/m a seat) */
	assert_int_equal(rw_layers_scaled(&l, 0.55, 300e6, &s), RW_ERR_RANGE);
	assert_non_null(strstr(rw_status_why(RW_ERR_RANGE), "pads alone"));
}

static void layered_track_follows_its_modulus_place_by_place(void **state)
{
	(void)state;
	rw_track_def d = rw_track_default_def();
	d.layers = example_layers();
	d.modulus = 40e6;
	d.segment_count = 1;
	d.segments[0] = (rw_segment){10.0, 90e6, -1.0};
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	rw_layers a = rw_track_layers_at(&t, 0.0), b = rw_track_layers_at(&t, 20.0);
	assert_close(rw_layers_modulus(&a, 0.55), 40e6, 1e-6);
	assert_close(rw_layers_modulus(&b, 0.55), 90e6, 1e-6);
	/* a track whose modulus the pads cannot reach is refused at once */
	d.segments[0].modulus = 400e6;
	assert_int_equal(rw_track_init(&t, &d), RW_ERR_RANGE);
	assert_non_null(strstr(rw_status_why(RW_ERR_RANGE), "pad stiffness"));
}

/* Each field of the structure out of range alone is refused, naming it. */
static void bad_structures_are_refused(void **state)
{
	(void)state;
	static const char *const names[] = {
	    "pad stiffness",  "ballast stiffness", "sleeper mass",    "pad damping",
	    "subgrade",       "ballast mass",      "pad loss factor", "rail area",
	    "shear modulus",  "shear coefficient", "Pasternak",       "Pasternak shear",
	};
	for (int c = 0; c < (int)(sizeof names / sizeof names[0]); c++) {
		rw_track_def d = rw_track_default_def();
		d.layers = example_layers();
		d.modulus = 40e6;
		switch (c) {
		case 0: d.layers.pad.stiffness = 0.0; break;
		case 1: d.layers.ballast.stiffness = -1.0; break;
		case 2: d.layers.sleeper_mass = 0.0; break;
		case 3: d.layers.pad.damping = NAN; break;
		case 4: d.layers.subgrade.stiffness = 50e6; break; /* without a ballast mass */
		case 5: d.layers.ballast_mass = -3.0; break;
		case 6: d.layers.pad.loss_factor = 3.0; break;
		case 7: d.rail_model = RW_RAIL_TIMOSHENKO; d.rail.area = 0.0; break;
		case 8: d.rail_model = RW_RAIL_TIMOSHENKO; d.shear_modulus = 0.0; break;
		case 9: d.rail_model = RW_RAIL_TIMOSHENKO; d.shear_coefficient = 1.5; break;
		case 10: d.pasternak = -1.0; break;
		default: /* a shear layer needs a continuous support */
			d.pasternak = 1e6;
			d.layers.sleepers = RW_SLEEPERS_DISCRETE;
			break;
		}
		rw_track t;
		assert_int_equal(rw_track_init(&t, &d), RW_ERR_RANGE);
		if (!strstr(rw_status_why(RW_ERR_RANGE), names[c]))
			fail_msg("case %d: '%s' does not name %s", c, rw_status_why(RW_ERR_RANGE),
			         names[c]);
	}
	/* and a Timoshenko R65 with the defaults, on the example seats, passes */
	rw_track_def d = rw_track_default_def();
	d.layers = example_layers();
	d.rail_model = RW_RAIL_TIMOSHENKO;
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	double kga, rhoi;
	rw_track_timoshenko(&d, &kga, &rhoi);
	assert_close(kga, 0.4 * 81e9 * 82.65e-4, 1e-9);
	assert_close(rhoi, 64.72 * 3540e-8 / 82.65e-4, 1e-9);
}

static void every_status_has_its_own_message(void **state)
{
	(void)state;
	for (int i = 0; i < RW_STATUS_COUNT; i++) {
		const char *m = rw_status_message((rw_status)i);
		assert_non_null(m);
		assert_true(strlen(m) > 5);
		for (int j = 0; j < i; j++)
			assert_string_not_equal(m, rw_status_message((rw_status)j));
	}
	assert_string_equal(rw_status_message(RW_STATUS_COUNT), "unknown status");
	/* what the program's exit status is made of: the failures of a run are
	 * the allocation, a non-finite solution, a run that did not settle and
	 * a step that did not converge; every other failure says the inputs
	 * cannot be solved */
	for (int i = 0; i < RW_STATUS_COUNT; i++) {
		bool runtime = i == RW_OK || i == RW_ERR_NOMEM || i == RW_ERR_NONFINITE ||
		               i == RW_ERR_NOT_SETTLED || i == RW_ERR_NOT_CONVERGED;
		assert_int_equal(rw_status_is_input((rw_status)i), !runtime);
	}
	assert_false(rw_status_is_input(RW_STATUS_COUNT));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(random_field_stays_in_range_and_repeats_by_seed),
	    cmocka_unit_test(random_field_has_the_correlation_length_asked_for),
	    cmocka_unit_test(joint_profile_follows_the_zone),
	    cmocka_unit_test(bad_track_inputs_are_refused),
	    cmocka_unit_test(splitmix64_gives_the_reference_sequence),
	    cmocka_unit_test(layers_static_modulus_is_pads_and_ballast_in_series),
	    cmocka_unit_test(layers_scaled_to_a_modulus_scale_the_ballast_alone),
	    cmocka_unit_test(layered_track_follows_its_modulus_place_by_place),
	    cmocka_unit_test(bad_structures_are_refused),
	    cmocka_unit_test(every_status_has_its_own_message),
	};
	return cmocka_run_group_tests_name("track and vehicle inputs", tests, NULL, NULL);
}
