/* Benchmarks of the solvers. They print figures and assert nothing: speed
 * targets live here, not in the tests.
 *   1. time-domain steps per second and real-time factor on the standard case
 *      (R65, U = 24 MPa, locomotive A at 100 km/h, element 0.1 m, dt 0.5 ms,
 *      200 m of track);
 *   2. one step against one banded solve plus one banded matrix-vector
 *      product of the same size (the floor of an implicit step);
 *   3. the exact solver on a 4000-point profile under an 8-axle vehicle;
 *   4. the coupled vehicle: locomotive D's masses at 100 km/h on the same
 *      track with an FRA class 4 profile, Hertz contact, element 0.1 m, the
 *      automatic dt, 200 m: coupled steps per second and real-time factor. */
#include "numeric/band.h"
#include "railwave/railwave.h"
#include "config/vehicle_ini.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_MONOTONIC, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static rw_loads preset(const char *name)
{
	vehicle_desc d;
	char err[256];
	if (vehicle_load(name, &d, err, sizeof err) != CONFIG_OK) {
		fprintf(stderr, "bench: vehicle %s: %s\n", name, err);
		exit(1);
	}
	return d.loads;
}

/* The coupled vehicle: best of three 200 m runs. */
static void coupled_case(void)
{
	rw_track_def d = rw_track_default_def();
	rw_track t;
	rw_track_init(&t, &d);
	vehicle_desc v;
	char err[256];
	if (vehicle_load("D", &v, err, sizeof err) != CONFIG_OK || !v.has_masses) {
		fprintf(stderr, "bench: vehicle D: %s\n", v.has_masses ? err : "no masses");
		exit(1);
	}
	rw_coupling_def c = rw_coupling_default_def();
	c.irregularity.track_class = 4;
	c.irregularity.seed = 1;
	rw_fe_def fd = rw_fe_default_def();
	fd.speed = 100 / 3.6;
	fd.element = 0.1;
	double best = 1e30, dt = 0.0;
	int steps = 0, nodes = 0;
	for (int r = 0; r < 3; r++) {
		rw_fe *fe;
		if (rw_fe_create_coupled(&fe, &t, &v.body_def, &c, &fd) != RW_OK)
			exit(1);
		dt = rw_fe_dt(fe);
		steps = (int)(200.0 / fd.speed / dt);
		double t0 = now();
		for (int done = 0; done < steps; done += 1000)
			if (rw_fe_step(fe, steps - done < 1000 ? steps - done : 1000) != RW_OK)
				exit(1);
		double per = (now() - t0) / steps;
		best = per < best ? per : best;
		rw_fe_view view;
		rw_fe_view_get(fe, &view);
		nodes = view.nodes;
		rw_fe_destroy(fe);
	}
	printf("coupled case: locomotive D's masses (8 wheelsets, 20 degrees of freedom), FRA4 "
	       "profile, Hertz contact, same track, 100 km/h, element 0.1 m, automatic dt %.3g "
	       "ms, 200 m (%d steps, %d nodes)\n",
	       1e3 * dt, steps, nodes);
	printf("  coupled steps per second:     %.0f\n", 1.0 / best);
	printf("  real-time factor (one core):  %.1f (target 30)\n", dt / best);
}

/* Best of three 200 m runs; returns the step time in seconds. */
static double standard_case(int *nodes)
{
	rw_track_def d = rw_track_default_def(); /* R65, 24 MPa, 30 kN s/m^2 */
	rw_track t;
	rw_track_init(&t, &d);
	rw_loads v = preset("A");
	rw_fe_def fd = rw_fe_default_def();
	fd.speed = 100 / 3.6;
	fd.element = 0.1;
	fd.dt = 5e-4;
	double best = 1e30;
	int steps = (int)(200.0 / fd.speed / fd.dt);
	for (int r = 0; r < 3; r++) {
		rw_fe *fe;
		if (rw_fe_create(&fe, &t, &v, &fd) != RW_OK)
			exit(1);
		double t0 = now();
		for (int done = 0; done < steps; done += 1000)
			if (rw_fe_step(fe, steps - done < 1000 ? steps - done : 1000) != RW_OK)
				exit(1);
		double dt = (now() - t0) / steps;
		best = dt < best ? dt : best;
		rw_fe_view view;
		rw_fe_view_get(fe, &view);
		*nodes = view.nodes;
		rw_fe_destroy(fe);
	}
	printf("standard case: R65, U 24 MPa, c 30 kN s/m^2, locomotive A, 100 km/h, "
	       "element 0.1 m, dt 0.5 ms, 200 m (%d steps, %d nodes, %d unknowns)\n",
	       steps, *nodes, 2 * *nodes);
	printf("  time-domain steps per second: %.0f\n", 1.0 / best);
	printf("  real-time factor (one core):  %.1f\n", fd.dt / best);
	return best;
}

/* One banded solve plus one banded product on a beam system of n unknowns:
 * with the twisted solve the step uses (*twisted) and with the plain one. */
static double floor_time(int n, double *twisted)
{
	double *rows = calloc((size_t)n * RW_BAND_ROW, sizeof *rows);
	double *l = calloc(3 * (size_t)(n + 3), sizeof *l), *dinv = calloc((size_t)n, sizeof *dinv);
	double *x = calloc((size_t)n + 6, sizeof *x), *y = calloc((size_t)n + 6, sizeof *y);
	double *mem = calloc(rw_twisted_size(n), sizeof *mem);
	if (!rows || !l || !dinv || !x || !y || !mem)
		exit(1);
	const double h = 0.1,
	             e[16] = {12,  6 * h,  -12, 6 * h,  6 * h, 4 * h * h, -6 * h, 2 * h * h,
	                      -12, -6 * h, 12,  -6 * h, 6 * h, 2 * h * h, -6 * h, 4 * h * h};
	for (int el = 0; el + 1 < n / 2; el++)
		rw_band_add_element(rows, 2 * el, e, 1.0);
	for (int i = 0; i < n; i++)
		rows[i * RW_BAND_ROW + 3] += 1.0; /* a foundation: positive definite */
	rw_band_factor(n, rows, l, dinv);
	rw_twisted tw;
	rw_twisted_init(&tw, n, mem);
	rw_twisted_factor(&tw, rows);
	for (int i = 0; i < n; i++)
		x[3 + i] = 1.0;
	const int reps = 20000;
	double best[2] = {1e30, 1e30};
	for (int r = 0; r < 6; r++) {
		double t0 = now();
		for (int k = 0; k < reps; k++) {
			rw_band_matvec(n, rows, x + 3, y + 3);
			if (r % 2)
				rw_twisted_solve(&tw, y + 3);
			else
				rw_band_solve(n, l, dinv, y + 3);
			x[3] += 1e-30 * y[3]; /* keep the work observable */
		}
		double t = (now() - t0) / reps;
		best[r % 2] = t < best[r % 2] ? t : best[r % 2];
	}
	free(rows);
	free(l);
	free(dinv);
	free(x);
	free(y);
	free(mem);
	*twisted = best[1];
	return best[0];
}

static void exact_profile(void)
{
	rw_loads v = preset("D"); /* 2(2_0-2_0): 8 axles */
	rw_track_def d = rw_track_default_def();
	rw_track t;
	rw_track_init(&t, &d);
	rw_beam b = rw_track_beam_at(&t, 0.0);
	const int points = 4000, reps = 200;
	double sink = 0.0, t0 = now();
	for (int r = 0; r < reps; r++) {
		rw_steady st;
		rw_steady_init(&st, &b, 100 / 3.6);
		double from = -rw_loads_length(&v) - 15.0, to = 15.0;
		for (int i = 0; i < points; i++) {
			rw_point p;
			rw_steady_eval(&st, &v, from + (to - from) * i / (points - 1), &p);
			sink += p.w;
		}
	}
	double t_profile = (now() - t0) / reps;
	t0 = now();
	rw_metrics m;
	for (int r = 0; r < 20; r++) {
		rw_steady st;
		rw_steady_init(&st, &b, 100 / 3.6);
		rw_steady_metrics(&st, &d, &v, &m);
	}
	double t_metrics = (now() - t0) / 20;
	printf("exact solver, %d-point profile under locomotive D (%d wheels): %.2f ms "
	       "(metrics: %.2f ms)%s\n",
	       points, v.wheel_count, 1e3 * t_profile, 1e3 * t_metrics, sink == 0.0 ? " ?" : "");
}

int main(void)
{
	int nodes = 0;
	double step = standard_case(&nodes);
	double twisted, plain = floor_time(2 * nodes, &twisted);
	printf("one step: %.2f us; one banded solve + one banded product, %d unknowns: %.2f us "
	       "with the twisted solve the step uses (ratio %.2f), %.2f us with a plain one "
	       "(ratio %.2f)\n",
	       1e6 * step, 2 * nodes, 1e6 * twisted, step / twisted, 1e6 * plain, step / plain);
	exact_profile();
	coupled_case();
	return 0;
}
