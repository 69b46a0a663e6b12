/* railwave analysis: excitations, modes, P2 and where they meet. */
#include "analysis/resonance.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

bool resonance_same_frequency(double a, double b) { return fabs(a - b) <= RESONANCE_SAME * b; }

/* strcmp with digit runs compared as numbers: "bogie 2" before "bogie 10". */
static int resonance_name_cmp(const char *a, const char *b)
{
	while (*a && *b) {
		if (*a >= '0' && *a <= '9' && *b >= '0' && *b <= '9') {
			char *ea, *eb;
			long x = strtol(a, &ea, 10), y = strtol(b, &eb, 10);
			if (x != y)
				return x < y ? -1 : 1;
			a = ea;
			b = eb;
			continue;
		}
		if (*a != *b)
			return (unsigned char)*a - (unsigned char)*b;
		a++;
		b++;
	}
	return (unsigned char)*a - (unsigned char)*b;
}

static int resonance_mode_name_cmp(const void *a, const void *b)
{
	return resonance_name_cmp(((const rw_mode *)a)->name, ((const rw_mode *)b)->name);
}

void resonance_order_ties(rw_mode *modes, int count)
{
	for (int i = 0; i < count;) {
		int j = i + 1;
		while (j < count &&
		       resonance_same_frequency(modes[j].frequency, modes[i].frequency))
			j++;
		qsort(modes + i, (size_t)(j - i), sizeof modes[0], resonance_mode_name_cmp);
		i = j;
	}
}

int resonance_groups(const rw_mode *modes, int count, resonance_group *out)
{
	int n = 0;
	for (int m = 0; m < count;) {
		int last = m;
		while (last + 1 < count &&
		       resonance_same_frequency(modes[last + 1].frequency, modes[m].frequency))
			last++;
		if (strncmp(modes[m].name, "wheelset", 8) != 0)
			out[n++] = (resonance_group){m, last};
		m = last + 1;
	}
	return n;
}

void resonance_wheel_list(uint64_t mask, char *buf, size_t cap)
{
	size_t len = 0;
	buf[0] = '\0';
	for (int j = 0; j < RW_MAX_WHEELS && len < cap; j++) {
		if (!(mask >> j & 1u))
			continue;
		int k = j;
		while (k + 1 < RW_MAX_WHEELS && (mask >> (k + 1) & 1u))
			k++;
		int n =
		    k > j ? snprintf(buf + len, cap - len, "%s%d-%d", len ? ", " : "", j + 1, k + 1)
		          : snprintf(buf + len, cap - len, "%s%d", len ? ", " : "", j + 1);
		if (n < 0)
			break;
		len += (size_t)n;
		j = k;
	}
}

/* "bogie 3 pitch" into its part ("bogie"), number (3) and motion ("pitch");
 * false for any other form. */
static bool resonance_numbered(const char *name, char *part, size_t cap, int *number,
                               const char **motion)
{
	const char *sp = strchr(name, ' ');
	if (!sp || (size_t)(sp - name) >= cap || sp[1] < '0' || sp[1] > '9')
		return false;
	char *end;
	long n = strtol(sp + 1, &end, 10);
	if (*end != ' ' || n < 1 || n > RW_MAX_WHEELS)
		return false;
	snprintf(part, cap, "%.*s", (int)(sp - name), name);
	*number = (int)n;
	*motion = end + 1;
	return true;
}

void resonance_group_name(const rw_mode *modes, resonance_group g, char *out, size_t cap)
{
	const int first = g.first, last = g.last;
	const char *name = modes[first].name;
	if (first == last) {
		snprintf(out, cap, "%s", name);
		return;
	}
	char part[16], part_i[16];
	const char *motion, *motion_i;
	int n;
	uint64_t numbers = 0;
	bool numbered = resonance_numbered(name, part, sizeof part, &n, &motion);
	bool same = true;
	for (int i = first; i <= last; i++) {
		const char *ni = modes[i].name;
		same = same && strcmp(ni, name) == 0;
		if (numbered && resonance_numbered(ni, part_i, sizeof part_i, &n, &motion_i) &&
		    strcmp(part_i, part) == 0 && strcmp(motion_i, motion) == 0 &&
		    !(numbers >> (n - 1) & 1u))
			numbers |= (uint64_t)1 << (n - 1);
		else
			numbered = false;
	}
	if (numbered) {
		char list[48];
		resonance_wheel_list(numbers, list, sizeof list);
		const char *plural = strcmp(part, "body") == 0 ? "bodies" : NULL;
		if (plural)
			snprintf(out, cap, "%s %s %s", plural, list, motion);
		else
			snprintf(out, cap, "%ss %s %s", part, list, motion);
	} else if (same)
		snprintf(out, cap, "%s (%d modes)", name, last - first + 1);
	else {
		size_t len = 0;
		out[0] = '\0';
		for (int i = first; i <= last && len < cap; i++) {
			int k = snprintf(out + len, cap - len, "%s%s", i > first ? " / " : "",
			                 modes[i].name);
			if (k < 0)
				break;
			len += (size_t)k;
		}
	}
}

int resonance_p2s(const rw_beam *beam, const rw_vehicle_def *def, const rw_loads *loads,
                  resonance_p2 *out)
{
	const double hertz = def->hertz > 0.0 ? def->hertz : rw_hertz_constant(def->wheel_radius);
	const double mass = 0.5 * (def->wheelset_mass + def->motor_axle_share * def->motor_mass);
	int count = 0;
	for (int j = 0; j < loads->wheel_count; j++) {
		double load = loads->wheels[j].load;
		double k = rw_hertz_linear_stiffness(hertz, load);
		double f = rw_p2_frequency(beam, mass, k);
		int g = 0;
		while (g < count && fabs(out[g].frequency - f) > RESONANCE_SAME * f)
			g++;
		if (g == count)
			out[count++] = (resonance_p2){0, mass, load, k, f};
		out[g].wheels |= (uint64_t)1 << j;
	}
	return count;
}

int resonance_excitations(double radius, int harmonics, int extra, double joint_spacing,
                          double sleeper_spacing, const rw_formula *formula,
                          resonance_excitation *out)
{
	const double turn = 2.0 * M_PI * radius;
	int n = 0;
	for (int k = 1; radius > 0.0 && k <= harmonics; k++)
		out[n++] = (resonance_excitation){RESONANCE_HARMONIC, k, turn / k};
	if (radius > 0.0 && extra > harmonics)
		out[n++] = (resonance_excitation){RESONANCE_HARMONIC, extra, turn / extra};
	if (joint_spacing > 0.0)
		out[n++] = (resonance_excitation){RESONANCE_JOINTS, 0, joint_spacing};
	out[n++] = (resonance_excitation){RESONANCE_SLEEPERS, 0, sleeper_spacing};
	if (!formula)
		return n;
	if (formula->axles > 1)
		out[n++] = (resonance_excitation){RESONANCE_BOGIE_BASE, 0, formula->bogie_base};
	if (formula->axles > 2)
		out[n++] = (resonance_excitation){RESONANCE_AXLE_SPACING, 0,
		                                  formula->bogie_base / (formula->axles - 1)};
	if (formula->bogies > 1)
		out[n++] =
		    (resonance_excitation){RESONANCE_BOGIE_CENTRES, 0, formula->bogie_centres};
	return n;
}

double resonance_speed(const resonance_excitation *e, double f) { return f * e->wavelength; }

static int resonance_hit_cmp(const void *a, const void *b)
{
	const resonance_hit *x = a, *y = b;
	if (x->speed != y->speed)
		return x->speed < y->speed ? -1 : 1;
	if (x->excitation != y->excitation)
		return x->excitation - y->excitation;
	return x->target - y->target;
}

int resonance_hits(const resonance_excitation *x, int nx, const double *f, int nt, double vmin,
                   double vmax, resonance_hit *out)
{
	const double tol = 1e-12 * vmax; /* a range's own ends count */
	int n = 0;
	for (int e = 0; e < nx; e++)
		for (int t = 0; t < nt; t++) {
			double v = resonance_speed(&x[e], f[t]);
			if (v >= vmin - tol && v <= vmax + tol)
				out[n++] = (resonance_hit){e, t, v};
		}
	qsort(out, (size_t)n, sizeof *out, resonance_hit_cmp);
	return n;
}
