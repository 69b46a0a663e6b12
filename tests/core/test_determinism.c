/* The stored determinism check: two standard runs hashed bit for bit and
 * compared with the hashes kept in tests/data/determinism.txt.
 *
 * Any change to the numerics (an operation reordered, a constant, a new
 * default) changes a hash, and the commit that makes it must update the
 * file and say why, as Box2D keeps its own. The core is built at -O3 in
 * every build and x86-64 has no fused multiply-add by default, so the
 * optimised and the sanitizer builds compute the same bits.
 *
 * Runs: constant loads of locomotive A at 100 km/h over a random (seed 42),
 * jointed (25 m) track; the coupled locomotive D with a 60 mm flat on its
 * leading wheel over FRA class 4 rail at 100 km/h. Each hashes, every 10
 * steps, w under the leading wheel (and the contact forces), and at the end
 * the whole window. */
#include "testutil.h"

#include <inttypes.h>
#include <stdio.h>
#include <string.h>

static const char *stored_path; /* argv[1] */

/* FNV-1a, 64 bits, over the bytes of the doubles. */
typedef struct hash {
	uint64_t h;
} hash;

static void hash_doubles(hash *s, const double *v, size_t n)
{
	const unsigned char *b = (const unsigned char *)v;
	for (size_t i = 0; i < n * sizeof *v; i++) {
		s->h ^= b[i];
		s->h *= 0x100000001b3ULL;
	}
}

/* The hash stored for name, or fails the test. */
static uint64_t stored(const char *name)
{
	FILE *f = fopen(stored_path, "r");
	if (!f)
		fail_msg("cannot read %s", stored_path);
	char line[256], key[64];
	uint64_t h = 0;
	bool found = false;
	while (!found && fgets(line, sizeof line, f))
		found = line[0] != '#' && sscanf(line, "%63s %" SCNx64, key, &h) == 2 &&
		        strcmp(key, name) == 0;
	fclose(f);
	if (!found)
		fail_msg("%s holds no hash for %s", stored_path, name);
	return h;
}

static void check(const char *name, const hash *s)
{
	uint64_t want = stored(name);
	if (s->h != want)
		fail_msg("%s: the run hashes to %016" PRIx64 ", %s holds %016" PRIx64
		         ": the numerics changed. If that is intended, store the new hash "
		         "and say in the commit what changed and why",
		         name, s->h, stored_path, want);
}

static void run_and_hash(rw_fe *fe, int chunks, hash *s)
{
	const int nw = rw_fe_loads(fe)->wheel_count;
	for (int i = 0; i < chunks; i++) {
		assert_int_equal(rw_fe_step(fe, 10), RW_OK);
		rw_point p;
		rw_fe_eval(fe, rw_fe_position(fe), &p);
		hash_doubles(s, &p.w, 1);
		if (rw_fe_vehicle(fe)) {
			const rw_loads *l = rw_fe_loads(fe);
			for (int j = 0; j < nw; j++)
				hash_doubles(s, &l->wheels[j].load, 1);
		}
	}
	rw_fe_view view;
	rw_fe_view_get(fe, &view);
	hash_doubles(s, view.dof, 2 * (size_t)view.nodes);
}

static void constant_loads_on_a_random_jointed_track(void **state)
{
	(void)state;
	rw_track_def d = rw_track_default_def();
	d.random.enabled = true;
	d.random.seed = 42;
	d.joints.spacing = 25.0;
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	rw_formula f = {1, 2, 3, 4.6, 10.4, 0.0, 230e3};
	rw_loads v;
	assert_int_equal(rw_loads_from_formula(&v, "A", &f), RW_OK);
	rw_fe_def fd = rw_fe_default_def();
	fd.speed = 100 / 3.6;
	rw_fe *fe;
	assert_int_equal(rw_fe_create(&fe, &t, &v, &fd), RW_OK);
	hash s = {0xcbf29ce484222325ULL};
	run_and_hash(fe, 300, &s);
	rw_fe_destroy(fe);
	check("fe-random-jointed", &s);
}

static void coupled_vehicle_with_a_flat_on_rough_rail(void **state)
{
	(void)state;
	rw_track_def d = rw_track_default_def();
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	rw_vehicle_def v = vehicle_d();
	rw_coupling_def c = rw_coupling_default_def();
	c.irregularity.track_class = 4;
	c.irregularity.seed = 7;
	c.irregularity.flat_wheel = 0;
	c.irregularity.flat_length = 0.06;
	rw_fe_def fd = rw_fe_default_def();
	fd.speed = 100 / 3.6;
	rw_fe *fe;
	assert_int_equal(rw_fe_create_coupled(&fe, &t, &v, &c, &fd), RW_OK);
	hash s = {0xcbf29ce484222325ULL};
	run_and_hash(fe, 300, &s);
	double z[RW_MAX_VEHICLE_DOFS], zdot[RW_MAX_VEHICLE_DOFS];
	int n = rw_fe_vehicle_state(fe, z, zdot, RW_MAX_VEHICLE_DOFS);
	assert_true(n > 0);
	hash_doubles(&s, z, (size_t)n);
	hash_doubles(&s, zdot, (size_t)n);
	rw_fe_destroy(fe);
	check("coupled-flat-fra4", &s);
}

int main(int argc, char **argv)
{
	if (argc != 2) {
		fprintf(stderr, "usage: %s tests/data/determinism.txt\n", argv[0]);
		return 2;
	}
	stored_path = argv[1];
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(constant_loads_on_a_random_jointed_track),
	    cmocka_unit_test(coupled_vehicle_with_a_flat_on_rough_rail),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
