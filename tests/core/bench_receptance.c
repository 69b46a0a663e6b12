/* The frequency domain's speed: prints figures, asserts nothing (issue 17's
 * target: the receptance of 400 frequencies in under 50 ms). Each case is
 * the default sweep of `railwave receptance`, 400 frequencies log-spaced
 * from 10 to 5000 Hz, the best of 20; then the resonances, P2 and an exact
 * steady state of a structured track.
 *   meson test -C build --benchmark 'frequency domain' --verbose */
#include "railwave/railwave.h"

#include "layered.h"

#include <stdio.h>
#include <time.h>

#define N 400

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static void sweep_case(const char *name, const rw_track_def *d, double x)
{
	rw_track t;
	if (rw_track_init(&t, d) != RW_OK)
		return;
	static double f[N], re[N], im[N];
	double best = 1e30;
	for (int rep = 0; rep < 20; rep++) {
		double t0 = now();
		if (rw_receptance_sweep(&t, 10.0, 5000.0, N, x, x, f, re, im) != RW_OK) {
			printf("%s: failed\n", name);
			return;
		}
		double dt = now() - t0;
		best = dt < best ? dt : best;
	}
	char what[96];
	snprintf(what, sizeof what, "receptance, %d frequencies, %s", N, name);
	printf("%-68s %8.3f ms\n", what, 1e3 * best);
}

int main(void)
{
	rw_track_def w = rw_track_default_def();
	sweep_case("Winkler layer (the paper's track)", &w, 0.0);
	rw_track_def s = layered_track_def(RW_SLEEPERS_SMEARED, RW_RAIL_TIMOSHENKO);
	sweep_case("smeared layers, Timoshenko", &s, 0.0);
	rw_track_def e = layered_track_def(RW_SLEEPERS_DISCRETE, RW_RAIL_EULER_BERNOULLI);
	sweep_case("discrete, Euler-Bernoulli, at a sleeper", &e, 0.0);
	sweep_case("discrete, Euler-Bernoulli, at mid-span", &e, 0.275);
	rw_track_def t = layered_track_def(RW_SLEEPERS_DISCRETE, RW_RAIL_TIMOSHENKO);
	sweep_case("discrete, Timoshenko, at a sleeper", &t, 0.0);
	sweep_case("discrete, Timoshenko, at mid-span", &t, 0.275);

	rw_track tr;
	rw_track_init(&tr, &t);
	double t0 = now();
	rw_resonance r[RW_MAX_RESONANCES];
	int n;
	rw_track_resonances(&tr, r, &n);
	printf("%-68s %8.3f ms\n", "resonances, discrete Timoshenko track", 1e3 * (now() - t0));
	t0 = now();
	double p2;
	rw_p2_frequency_track(&tr, t.modulus, 0.0, 1000.0, 1.4e9, &p2);
	printf("%-68s %8.3f ms\n", "P2 on it", 1e3 * (now() - t0));
	rw_track sm;
	rw_track_init(&sm, &s);
	t0 = now();
	rw_steady st;
	rw_steady_init_track(&st, &sm, 30.0);
	printf("%-68s %8.3f ms\n", "exact steady state, smeared Timoshenko layers (its v_cr too)",
	       1e3 * (now() - t0));
	return 0;
}
