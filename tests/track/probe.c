/* The core's frequency domain and exact steady state for the Python tests
 * of tests/track/ (track_test.py), which compare it with reference.py.
 *
 *   probe COMMAND key=value ...
 *
 * The track: rail=R65|UIC60, model=eb|timoshenko, modulus (N/m^2; with
 * layers and no modulus: the layers' own), damping (N s/m^2), added_mass,
 * pasternak (N), spacing, shear_modulus, shear_coefficient, area (m^2);
 * layers: sleepers=smeared|discrete, offset, kp cp etap ms kb cb etab mb kf cf
 * etaf (N/m, N s/m, -, kg). Commands, one result a line, %.17g:
 *   receptance f=F1,F2.. xf=X xr=X1,X2..   f xr re im
 *   steady v=V xi=X1,X2..                  xi w dw d2w d3w psi psi' psi'' reaction
 *   critical                               v_cr (m/s)
 *   resonances                             name f re im
 *   pinned                                 f_pp
 *   p2 mass=M kc=K over=X                  f (Hz)
 * Exit 0, or 1 with the status's message on stderr. */
#include "railwave/railwave.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_LIST 256

static const char *value(int argc, char **argv, const char *key)
{
	size_t n = strlen(key);
	for (int i = 2; i < argc; i++)
		if (strncmp(argv[i], key, n) == 0 && argv[i][n] == '=')
			return argv[i] + n + 1;
	return NULL;
}

static double number(int argc, char **argv, const char *key, double fallback)
{
	const char *v = value(argc, argv, key);
	return v ? strtod(v, NULL) : fallback;
}

static int list(int argc, char **argv, const char *key, double *out)
{
	const char *v = value(argc, argv, key);
	int n = 0;
	while (v && *v && n < MAX_LIST) {
		char *end;
		out[n++] = strtod(v, &end);
		v = *end == ',' ? end + 1 : NULL;
	}
	return n;
}

static int fail(rw_status st)
{
	fprintf(stderr, "probe: %s\n", rw_status_why(st));
	return 1;
}

static rw_status build(int argc, char **argv, rw_track *t)
{
	rw_track_def d = rw_track_default_def();
	const char *rail = value(argc, argv, "rail");
	if (rail)
		d.rail = *rw_rail_find(rail);
	d.rail.area = number(argc, argv, "area", d.rail.area);
	const char *model = value(argc, argv, "model");
	d.rail_model = model && strcmp(model, "timoshenko") == 0 ? RW_RAIL_TIMOSHENKO
	                                                          : RW_RAIL_EULER_BERNOULLI;
	d.shear_modulus = number(argc, argv, "shear_modulus", d.shear_modulus);
	d.shear_coefficient = number(argc, argv, "shear_coefficient", d.shear_coefficient);
	d.damping = number(argc, argv, "damping", d.damping);
	d.added_mass = number(argc, argv, "added_mass", 0.0);
	d.pasternak = number(argc, argv, "pasternak", 0.0);
	d.sleeper_spacing = number(argc, argv, "spacing", d.sleeper_spacing);
	const char *sleepers = value(argc, argv, "sleepers");
	if (sleepers) {
		rw_layers *l = &d.layers;
		l->enabled = true;
		l->sleepers = strcmp(sleepers, "discrete") == 0 ? RW_SLEEPERS_DISCRETE
		                                                : RW_SLEEPERS_SMEARED;
		l->sleeper_offset = number(argc, argv, "offset", 0.0);
		l->pad = (rw_layer){number(argc, argv, "kp", 0), number(argc, argv, "cp", 0),
		                    number(argc, argv, "etap", 0)};
		l->sleeper_mass = number(argc, argv, "ms", 0);
		l->ballast = (rw_layer){number(argc, argv, "kb", 0), number(argc, argv, "cb", 0),
		                        number(argc, argv, "etab", 0)};
		l->ballast_mass = number(argc, argv, "mb", 0);
		l->subgrade = (rw_layer){number(argc, argv, "kf", 0), number(argc, argv, "cf", 0),
		                         number(argc, argv, "etaf", 0)};
		d.modulus = rw_layers_modulus(l, d.sleeper_spacing);
	}
	d.modulus = number(argc, argv, "modulus", d.modulus);
	return rw_track_init(t, &d);
}

int main(int argc, char **argv)
{
	if (argc < 2) {
		fprintf(stderr, "usage: probe COMMAND key=value ...\n");
		return 2;
	}
	static rw_track t;
	rw_status st = build(argc, argv, &t);
	if (st)
		return fail(st);
	const char *cmd = argv[1];
	double a[MAX_LIST], b[MAX_LIST];
	if (strcmp(cmd, "receptance") == 0) {
		int nf = list(argc, argv, "f", a), nx = list(argc, argv, "xr", b);
		double xf = number(argc, argv, "xf", 0.0);
		for (int i = 0; i < nf; i++)
			for (int j = 0; j < nx; j++) {
				double re, im;
				if ((st = rw_receptance(&t, a[i], xf, b[j], &re, &im)))
					return fail(st);
				printf("%.17g %.17g %.17g %.17g\n", a[i], b[j], re, im);
			}
	} else if (strcmp(cmd, "steady") == 0) {
		rw_steady s;
		if ((st = rw_steady_init_track(&s, &t, number(argc, argv, "v", 0.0))))
			return fail(st);
		rw_wheel w = {0.0, 1.0};
		rw_loads unit;
		rw_loads_from_wheels(&unit, "unit", &w, 1);
		int n = list(argc, argv, "xi", a);
		for (int i = 0; i < n; i++) {
			rw_point p;
			rw_steady_eval(&s, &unit, a[i], &p);
			printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", a[i], p.w, p.dw,
			       p.d2w, p.d3w, p.rotation, p.curvature, p.dcurvature, p.reaction);
		}
	} else if (strcmp(cmd, "critical") == 0) {
		double v;
		if ((st = rw_track_critical_speed(&t.def, t.def.modulus, &v)))
			return fail(st);
		printf("%.17g\n", v);
	} else if (strcmp(cmd, "resonances") == 0) {
		rw_resonance r[RW_MAX_RESONANCES];
		int n;
		if ((st = rw_track_resonances(&t, r, &n)))
			return fail(st);
		for (int i = 0; i < n; i++)
			printf("%s|%.17g %.17g %.17g\n", r[i].name, r[i].frequency, r[i].re, r[i].im);
	} else if (strcmp(cmd, "pinned") == 0) {
		printf("%.17g\n", rw_track_pinned_pinned(&t));
	} else if (strcmp(cmd, "p2") == 0) {
		double f;
		if ((st = rw_p2_frequency_track(&t, t.def.modulus, number(argc, argv, "over", 0.0),
		                                number(argc, argv, "mass", 0.0),
		                                number(argc, argv, "kc", 0.0), &f)))
			return fail(st);
		printf("%.17g\n", f);
	} else {
		fprintf(stderr, "probe: unknown command %s\n", cmd);
		return 2;
	}
	return 0;
}
