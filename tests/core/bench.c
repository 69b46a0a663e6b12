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
 *      automatic dt, 200 m: coupled steps per second and real-time factor;
 *   5. the same vehicle and profile on the track's structure (issue 17): R65
 *      on concrete sleepers (pads 150 MN/m and 30 kN s/m, 135 kg a rail seat,
 *      ballast 50 kN s/m and its stiffness scaled to the summer 24 MPa, 0.55
 *      m), smeared or discrete, Euler-Bernoulli or Timoshenko, against
 *      today's track: the step's cost, the automatic element and step and
 *      the real-time factor (target 20 on the discrete Timoshenko track);
 *   6. the alternative to condensing the rail seats into the rail's band:
 *      their degrees of freedom in it (a generic band solve of each width).
 * `bench --steps CASE` runs 2000 steps of a case alone, for callgrind
 * (solve/README.md): CASE is constant, coupled, tensionless-constant,
 * tensionless-coupled, timoshenko (coupled; today's track, element 0.1 m,
 * dt 0.5 ms) or smeared, smeared-timoshenko, discrete, discrete-timoshenko
 * (case 5's coupled runs, automatic element and step), discrete-inside,
 * discrete-timoshenko-inside (element 0.1 m, which does not divide the
 * spacing: sleepers inside elements, refactored at every shift). */
#include "numeric/band.h"
#include "railwave/railwave.h"
#include "config/vehicle_ini.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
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

static rw_vehicle_def locomotive_d(void)
{
	vehicle_desc v;
	char err[256];
	if (vehicle_load("D", &v, err, sizeof err) != CONFIG_OK || !v.has_masses) {
		fprintf(stderr, "bench: vehicle D: %s\n", v.has_masses ? err : "no masses");
		exit(1);
	}
	return v.body_def;
}

static rw_coupling_def fra4(void)
{
	rw_coupling_def c = rw_coupling_default_def();
	c.irregularity.track_class = 4;
	c.irregularity.seed = 1;
	return c;
}

/* A coupled run: best of three of 200 m at 100 km/h, from its start. */
typedef struct coupled_figures {
	double step, dt, h; /* s a step, s, m */
	int steps, nodes;
} coupled_figures;

static coupled_figures coupled_run(const rw_track *t, double element, double dt)
{
	const rw_vehicle_def v = locomotive_d();
	const rw_coupling_def c = fra4();
	rw_fe_def fd = rw_fe_default_def();
	fd.speed = 100 / 3.6;
	fd.element = element;
	fd.dt = dt;
	coupled_figures f = {1e30, 0.0, 0.0, 0, 0};
	for (int r = 0; r < 3; r++) {
		rw_fe *fe;
		rw_status st = rw_fe_create_coupled(&fe, t, &v, &c, &fd);
		if (st != RW_OK) {
			fprintf(stderr, "bench: %s\n", rw_status_why(st));
			exit(1);
		}
		f.dt = rw_fe_dt(fe);
		f.h = rw_fe_element(fe);
		f.steps = (int)(200.0 / fd.speed / f.dt);
		double t0 = now();
		for (int done = 0; done < f.steps; done += 1000)
			if (rw_fe_step(fe, f.steps - done < 1000 ? f.steps - done : 1000) != RW_OK)
				exit(1);
		double per = (now() - t0) / f.steps;
		f.step = per < f.step ? per : f.step;
		rw_fe_view view;
		rw_fe_view_get(fe, &view);
		f.nodes = view.nodes;
		rw_fe_destroy(fe);
	}
	return f;
}

/* The coupled vehicle: best of three 200 m runs. */
static void coupled_case(void)
{
	rw_track_def d = rw_track_default_def();
	rw_track t;
	rw_track_init(&t, &d);
	const coupled_figures f = coupled_run(&t, 0.1, 0.0);
	printf("coupled case: locomotive D's masses (8 wheelsets, 20 degrees of freedom), FRA4 "
	       "profile, Hertz contact, same track, 100 km/h, element 0.1 m, automatic dt %.3g "
	       "ms, 200 m (%d steps, %d nodes)\n",
	       1e3 * f.dt, f.steps, f.nodes);
	printf("  coupled steps per second:     %.0f\n", 1.0 / f.step);
	printf("  real-time factor (one core):  %.1f (target 30)\n", f.dt / f.step);
}

/* R65 on concrete sleepers (issue 17's preset): pads 150 MN/m, 135 kg a
 * rail seat, ballast scaled to the summer 24 MPa, 0.55 m. */
static rw_track concrete_sleepers(rw_sleepers kind, rw_rail_model rail)
{
	rw_track_def d = rw_track_default_def(); /* 24 MPa, 0.55 m */
	d.rail_model = rail;
	d.layers.enabled = true;
	d.layers.pad = (rw_layer){150e6, 30e3, 0.0};
	d.layers.sleeper_mass = 135.0;
	d.layers.ballast = (rw_layer){60e6, 50e3, 0.0}; /* scaled to d.modulus */
	d.layers.sleepers = kind;
	rw_track t;
	rw_status st = rw_track_init(&t, &d);
	if (st != RW_OK) {
		fprintf(stderr, "bench: %s\n", rw_status_why(st));
		exit(1);
	}
	return t;
}

/* The track's structure against today's track, locomotive D and FRA4 at
 * 100 km/h: each with its automatic element and step, and today's at the
 * layered tracks' step too (the step's cost at the same dt). */
static void structure_case(void)
{
	rw_track_def d = rw_track_default_def();
	rw_track today, timo;
	rw_track_init(&today, &d);
	d.rail_model = RW_RAIL_TIMOSHENKO;
	rw_track_init(&timo, &d);
	const struct {
		const char *name;
		rw_track track;
	} cases[] = {
	    {"today's: Euler-Bernoulli on Winkler", today},
	    {"Timoshenko on Winkler", timo},
	    {"Euler-Bernoulli on smeared sleepers",
	     concrete_sleepers(RW_SLEEPERS_SMEARED, RW_RAIL_EULER_BERNOULLI)},
	    {"Timoshenko on smeared sleepers", concrete_sleepers(RW_SLEEPERS_SMEARED, RW_RAIL_TIMOSHENKO)},
	    {"Euler-Bernoulli on discrete sleepers",
	     concrete_sleepers(RW_SLEEPERS_DISCRETE, RW_RAIL_EULER_BERNOULLI)},
	    {"Timoshenko on discrete sleepers",
	     concrete_sleepers(RW_SLEEPERS_DISCRETE, RW_RAIL_TIMOSHENKO)},
	};
	printf("track structure: locomotive D, FRA4, Hertz, 100 km/h, 200 m; R65 on concrete "
	       "sleepers (pads 150 MN/m, 135 kg a seat, ballast scaled to 24 MPa, 0.55 m); "
	       "automatic element and step\n");
	printf("  %-38s %8s %8s %6s %9s %6s\n", "track", "h (m)", "dt (ms)", "nodes", "step (us)",
	       "RTF");
	double layered_dt = 0.0, base = 0.0;
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		const coupled_figures f = coupled_run(&cases[i].track, 0.0, 0.0);
		if (i == 0)
			base = f.step;
		if (i == sizeof cases / sizeof cases[0] - 1)
			layered_dt = f.dt;
		printf("  %-38s %8.4f %8.3f %6d %9.2f %6.1f  (step x%.2f of today's)\n",
		       cases[i].name, f.h, 1e3 * f.dt, f.nodes, 1e6 * f.step, f.dt / f.step,
		       f.step / base);
	}
	const coupled_figures f = coupled_run(&today, 0.0, layered_dt);
	printf("  %-38s %8.4f %8.3f %6d %9.2f %6.1f  (today's track at the sleepers' step)\n",
	       "today's, at the same step", f.h, 1e3 * f.dt, f.nodes, 1e6 * f.step, f.dt / f.step);
	printf("  target: a real-time factor of at least 20 on discrete sleepers under a "
	       "Timoshenko rail\n");
}

/* The alternative to condensing the seats: their degrees of freedom in the
 * rail's band. One generic banded L D L^T solve and product (as in
 * floor_time, but of any half-bandwidth b) on the discrete track's window
 * (561 nodes, 93 seats): the rail alone (b 3), a seat's sleeper after its
 * node (b 4: an element's w and the next node's rotation are 4 apart),
 * a ballast mass too (b 5); and smeared, a seat each node (510). */
static double band_time(int n, int b)
{
	const int w = b + 1;
	const size_t cells = (size_t)n * (size_t)w;
	double *a = calloc(cells, sizeof *a), *l = calloc(cells, sizeof *l);
	double *d = calloc((size_t)n, sizeof *d), *x = calloc((size_t)n, sizeof *x);
	double *y = calloc((size_t)n, sizeof *y);
	if (!a || !l || !d || !x || !y)
		exit(1);
	for (int i = 0; i < n; i++) { /* diagonally dominant, so positive definite */
		a[i * w] = 4.0 + b;
		for (int k = 1; k <= b && i - k >= 0; k++)
			a[i * w + k] = -1.0 / k;
	}
	for (int i = 0; i < n; i++) {
		double s = a[i * w];
		for (int k = 1; k <= b && i - k >= 0; k++) {
			double v = a[i * w + k];
			for (int m = k + 1; m <= b && i - m >= 0; m++)
				v -= l[i * w + m] * l[(i - k) * w + m - k] * d[i - m];
			l[i * w + k] = v / d[i - k];
			s -= l[i * w + k] * l[i * w + k] * d[i - k];
		}
		d[i] = s;
	}
	for (int i = 0; i < n; i++)
		x[i] = 1.0;
	const int reps = 20000;
	double best = 1e30;
	for (int r = 0; r < 3; r++) {
		double t0 = now();
		for (int rep = 0; rep < reps; rep++) {
			for (int i = 0; i < n; i++) {
				double s = a[i * w] * x[i];
				for (int k = 1; k <= b; k++) {
					if (i - k >= 0)
						s += a[i * w + k] * x[i - k];
					if (i + k < n)
						s += a[(i + k) * w + k] * x[i + k];
				}
				y[i] = s;
			}
			for (int i = 0; i < n; i++)
				for (int k = 1; k <= b && i - k >= 0; k++)
					y[i] -= l[i * w + k] * y[i - k];
			for (int i = 0; i < n; i++)
				y[i] /= d[i];
			for (int i = n - 1; i >= 0; i--)
				for (int k = 1; k <= b && i + k < n; k++)
					y[i] -= l[(i + k) * w + k] * y[i + k];
			x[0] += 1e-30 * y[0];
		}
		double t = (now() - t0) / reps;
		best = t < best ? t : best;
	}
	free(a);
	free(l);
	free(d);
	free(x);
	free(y);
	return best;
}

static void band_alternative(void)
{
	const double rail = band_time(1122, 3), smeared = band_time(1020, 3);
	printf("the seats in the band instead (a generic band solve and product):\n");
	printf("  discrete, 561 nodes: rail alone %.2f us; a sleeper each seat %.2f us (x%.2f); "
	       "and a ballast mass %.2f us (x%.2f)\n",
	       1e6 * rail, 1e6 * band_time(1122 + 93, 4), band_time(1122 + 93, 4) / rail,
	       1e6 * band_time(1122 + 186, 5), band_time(1122 + 186, 5) / rail);
	printf("  smeared, 510 nodes: rail alone %.2f us; a sleeper each node %.2f us (x%.2f)\n",
	       1e6 * smeared, 1e6 * band_time(1020 + 510, 4), band_time(1020 + 510, 4) / smeared);
}

/* 2000 steps of a named case alone, for callgrind (--toggle-collect=rw_fe_step). */
static int steps_only(const char *name)
{
	rw_track_def d = rw_track_default_def();
	if (strncmp(name, "tensionless-", 12) == 0) {
		d.support.law = RW_SUPPORT_TENSIONLESS;
		name += 12;
	}
	rw_track t;
	rw_track_init(&t, &d);
	rw_fe_def fd = rw_fe_default_def();
	fd.speed = 100 / 3.6;
	fd.element = 0.1;
	fd.dt = 5e-4;
	rw_fe *fe = NULL;
	const rw_vehicle_def v = locomotive_d();
	const rw_coupling_def c = fra4();
	rw_status st;
	if (strcmp(name, "constant") == 0) {
		rw_loads l = preset("D");
		st = rw_fe_create(&fe, &t, &l, &fd);
	} else if (strcmp(name, "coupled") == 0) {
		st = rw_fe_create_coupled(&fe, &t, &v, &c, &fd);
	} else if (strcmp(name, "timoshenko") == 0) {
		t.def.rail_model = RW_RAIL_TIMOSHENKO;
		rw_track_init(&t, &t.def);
		st = rw_fe_create_coupled(&fe, &t, &v, &c, &fd);
	} else if (strncmp(name, "smeared", 7) == 0 || strncmp(name, "discrete", 8) == 0) {
		const rw_rail_model rail = strstr(name, "-timoshenko") ? RW_RAIL_TIMOSHENKO
		                                                       : RW_RAIL_EULER_BERNOULLI;
		rw_track s = concrete_sleepers(name[0] == 's' ? RW_SLEEPERS_SMEARED
		                                              : RW_SLEEPERS_DISCRETE,
		                               rail);
		fd.element = strstr(name, "-inside") ? 0.1 : 0.0; /* 0.1: sleepers inside elements */
		fd.dt = 0.0;
		st = rw_fe_create_coupled(&fe, &s, &v, &c, &fd);
	} else {
		fprintf(stderr, "bench: no case %s\n", name);
		return 2;
	}
	if (st != RW_OK || rw_fe_step(fe, 2000) != RW_OK) {
		fprintf(stderr, "bench: %s\n", rw_status_why(st));
		return 1;
	}
	rw_fe_destroy(fe);
	return 0;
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

int main(int argc, char **argv)
{
	if (argc == 3 && strcmp(argv[1], "--steps") == 0)
		return steps_only(argv[2]);
	int nodes = 0;
	double step = standard_case(&nodes);
	double twisted, plain = floor_time(2 * nodes, &twisted);
	printf("one step: %.2f us; one banded solve + one banded product, %d unknowns: %.2f us "
	       "with the twisted solve the step uses (ratio %.2f), %.2f us with a plain one "
	       "(ratio %.2f)\n",
	       1e6 * step, 2 * nodes, 1e6 * twisted, step / twisted, 1e6 * plain, step / plain);
	exact_profile();
	coupled_case();
	structure_case();
	band_alternative();
	return 0;
}
