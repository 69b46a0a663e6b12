/* The track: foundation modulus k(x) and damping c(x) along the rail, made of
 * a base value, piecewise-constant segments, rail joints and a random field. */
#include "railwave/railwave.h"

#include "model/check.h"
#include "model/layers.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

rw_track_def rw_track_default_def(void)
{
	rw_track_def d;
	memset(&d, 0, sizeof d);
	d.rail = *rw_rail_find("R65");
	d.rail_model = RW_RAIL_EULER_BERNOULLI;
	d.shear_modulus = 81e9;    /* rail steel (PHYSICS.md section 5) */
	d.shear_coefficient = 0.4; /* a rail section: 0.34-0.5 are quoted */
	d.layers.enabled = false;  /* the Winkler layer; layers unused: 0 */
	d.pasternak = 0.0;
	d.modulus = rw_season_find("summer")->modulus;
	d.damping = 30e3; /* lower end of 0.3-1.0e5 N s/m^2 per rail (PHYSICS.md section 3) */
	d.added_mass = 0.0;
	d.sleeper_spacing = 0.55;
	/* Joint zone of paper Fig. 1 (2.55 m). The depth of the dip, the rise under
	 * the bars and the bar length are assumptions: the paper gives no values. */
	d.joints.spacing = 0.0;
	d.joints.offset = 0.0;
	d.joints.zone = 2.55;
	d.joints.dip = 0.6;
	d.joints.bar = 0.85;
	d.joints.bar_length = 0.8;
	d.random.enabled = false;
	d.random.lo = 55e6;  /* 30 kN/mm per support at 0.55 m (paper, section 2) */
	d.random.hi = 236e6; /* 130 kN/mm per support at 0.55 m */
	d.random.corr = 3.0;
	d.random.seed = 1;
	d.support.law = RW_SUPPORT_LINEAR; /* k0, w0 and friction unused: 0 */
	return d;
}

/* The smallest modulus the track reaches: the base's (it holds before the
 * first segment), the segments', the random field's lo instead of both,
 * times the joints' smallest factor (the zone falls from 1 to dip and
 * goes to bar under the joint bars, linearly). */
static double smallest_modulus(const rw_track_def *d)
{
	double k = d->random.enabled ? d->random.lo : d->modulus;
	for (int i = 0; i < d->segment_count && !d->random.enabled; i++)
		k = fmin(k, d->segments[i].modulus);
	if (d->joints.spacing > 0.0)
		k *= fmin(1.0, fmin(d->joints.dip, d->joints.bar));
	return k;
}

/* The largest modulus the track reaches, as smallest_modulus. */
static double largest_modulus(const rw_track_def *d)
{
	double k = d->random.enabled ? d->random.hi : d->modulus;
	for (int i = 0; i < d->segment_count && !d->random.enabled; i++)
		k = fmax(k, d->segments[i].modulus);
	if (d->joints.spacing > 0.0)
		k *= fmax(1.0, fmax(d->joints.dip, d->joints.bar));
	return k;
}

static rw_status check_def(const rw_track_def *d)
{
	if (rw_need_positive(d->rail.ei, "rail EI, N*m^2") ||
	    rw_need_positive(d->rail.mass, "rail mass, kg/m") ||
	    rw_need_positive(d->rail.w_foot, "rail foot section modulus, m^3") ||
	    rw_need_positive(d->rail.w_head, "rail head section modulus, m^3"))
		return RW_ERR_RANGE;
	if (rw_need_positive(d->modulus, "foundation modulus, N/m^2") ||
	    rw_need_nonnegative(d->damping, "damping, N*s/m^2") ||
	    rw_need_nonnegative(d->added_mass, "added track mass, kg/m") ||
	    rw_need_positive(d->sleeper_spacing, "sleeper spacing, m"))
		return RW_ERR_RANGE;
	if (d->segment_count < 0 || d->segment_count > RW_MAX_SEGMENTS)
		return RW_ERR_TOO_MANY;
	for (int i = 0; i < d->segment_count; i++) {
		const rw_segment *s = &d->segments[i];
		if (!isfinite(s->x) || !rw_positive(s->modulus) || !isfinite(s->damping))
			return rw_range("segment %d at %g m: modulus %g N/m^2, damping %g N*s/m^2: "
			                "a finite start, a positive modulus, a finite damping",
			                i + 1, s->x, s->modulus, s->damping);
		if (i > 0 && !(s->x > d->segments[i - 1].x))
			return rw_range("segment %d starts at %g m, not after segment %d's %g m",
			                i + 1, s->x, i, d->segments[i - 1].x);
	}
	const rw_joints *j = &d->joints;
	if (rw_need_nonnegative(j->spacing, "joint spacing, m") ||
	    rw_need_finite(j->offset, "joint offset, m"))
		return RW_ERR_RANGE;
	if (j->spacing > 0.0) {
		if (rw_need_positive(j->zone, "joint zone, m") ||
		    rw_need_positive(j->dip, "joint modulus factor") ||
		    rw_need_positive(j->bar, "joint bar factor") ||
		    rw_need_nonnegative(j->bar_length, "joint bar length, m"))
			return RW_ERR_RANGE;
		if (j->zone > j->spacing)
			return rw_range("joint zone %g m: at most the joint spacing %g m", j->zone,
			                j->spacing);
		if (j->bar_length >= j->zone)
			return rw_range("joint bar length %g m: less than the joint zone %g m",
			                j->bar_length, j->zone);
	}
	const rw_random *r = &d->random;
	if (r->enabled) {
		if (rw_need_positive(r->lo, "random modulus low, N/m^2") ||
		    rw_need_finite(r->hi, "random modulus high, N/m^2") ||
		    rw_need_positive(r->corr, "random correlation length, m"))
			return RW_ERR_RANGE;
		if (r->hi < r->lo)
			return rw_range("random modulus high %g N/m^2: at least the low %g N/m^2",
			                r->hi, r->lo);
	}
	rw_status st = rw_rail_model_check(d);
	if (!st)
		st = rw_layers_check(&d->layers, d->sleeper_spacing, largest_modulus(d));
	if (st)
		return st;
	const rw_support *s = &d->support;
	if (s->law != RW_SUPPORT_LINEAR && s->law != RW_SUPPORT_TENSIONLESS &&
	    s->law != RW_SUPPORT_HARDENING)
		return rw_range("support law %d: not one of linear, tensionless, hardening",
		                (int)s->law);
	if (rw_need_nonnegative(s->friction, "support friction, N/m"))
		return RW_ERR_RANGE;
	if (s->law == RW_SUPPORT_HARDENING) {
		if (rw_need_positive(s->k0, "hardening k0, N/m^2") ||
		    rw_need_positive(s->w0, "hardening w0, m"))
			return RW_ERR_RANGE;
		if (!(s->k0 < smallest_modulus(d)))
			return rw_range("hardening k0 %g N/m^2: must be below the smallest modulus "
			                "%g N/m^2",
			                s->k0, smallest_modulus(d));
	}
	return RW_OK;
}

/* splitmix64 (railwave/random.h): its output is the same on every
 * platform, so a seed names one track everywhere. */
static double uniform01(uint64_t *s) { return ((double)(rw_splitmix64(s) >> 11) + 0.5) * 0x1p-53; }

rw_status rw_track_init(rw_track *t, const rw_track_def *def)
{
	rw_status st = check_def(def);
	if (st != RW_OK)
		return st;
	const rw_track_def copy = *def; /* def may be &t->def */
	memset(t, 0, sizeof *t);
	t->def = copy;
	def = &t->def;
	/* Spectral representation: wavenumbers drawn from the spectrum of
	 * exp(-(r/corr)^2), a normal law of standard deviation sqrt(2)/corr. */
	uint64_t s = def->random.seed;
	const double sigma = sqrt(2.0) / (def->random.corr > 0.0 ? def->random.corr : 1.0);
	for (int i = 0; i < RW_RANDOM_MODES; i++) {
		double u1 = uniform01(&s), u2 = uniform01(&s);
		t->mode_k[i] = sigma * sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
		t->mode_phase[i] = 2.0 * M_PI * uniform01(&s);
	}
	return RW_OK;
}

static int segment_index(const rw_track_def *d, double x)
{
	int lo = 0, hi = d->segment_count; /* first segment with seg.x > x */
	while (lo < hi) {
		int mid = (lo + hi) / 2;
		if (d->segments[mid].x <= x)
			lo = mid + 1;
		else
			hi = mid;
	}
	return lo - 1; /* -1: before every segment */
}

/* Multiplier of the modulus near a joint: piecewise linear in the distance d
 * to the nearest joint, 1 outside the zone. */
static double joint_factor(const rw_joints *j, double x)
{
	if (j->spacing <= 0.0)
		return 1.0;
	double d = fabs(remainder(x - j->offset, j->spacing));
	double half_zone = 0.5 * j->zone, half_bar = 0.5 * j->bar_length;
	if (d >= half_zone)
		return 1.0;
	if (d >= half_bar)
		return j->dip + (1.0 - j->dip) * (d - half_bar) / (half_zone - half_bar);
	return j->bar + (j->dip - j->bar) * (half_bar > 0.0 ? d / half_bar : 1.0);
}

static double random_modulus(const rw_track *t, double x)
{
	double g = 0.0;
	for (int i = 0; i < RW_RANDOM_MODES; i++)
		g += cos(t->mode_k[i] * x + t->mode_phase[i]);
	g *= sqrt(2.0 / RW_RANDOM_MODES);
	double u = 0.5 * erfc(-g / sqrt(2.0));
	return t->def.random.lo + (t->def.random.hi - t->def.random.lo) * u;
}

double rw_track_modulus_at(const rw_track *t, double x)
{
	const rw_track_def *d = &t->def;
	double k;
	if (d->random.enabled) {
		k = random_modulus(t, x);
	} else {
		int i = segment_index(d, x);
		k = i >= 0 ? d->segments[i].modulus : d->modulus;
	}
	return k * joint_factor(&d->joints, x);
}

rw_layers rw_track_layers_at(const rw_track *t, double x)
{
	rw_layers l;
	rw_status st =
	    rw_layers_scaled(&t->def.layers, t->def.sleeper_spacing, rw_track_modulus_at(t, x), &l);
	assert(st == RW_OK && "rw_track_init checks that the pads allow every modulus");
	(void)st;
	return l;
}

void rw_track_timoshenko(const rw_track_def *d, double *kga, double *rhoi)
{
	*kga = d->shear_coefficient * d->shear_modulus * d->rail.area;
	*rhoi = d->rail.area > 0.0 ? d->rail.mass * (d->rail.ei / RW_RAIL_YOUNG) / d->rail.area : 0.0;
}

double rw_track_damping_at(const rw_track *t, double x)
{
	const rw_track_def *d = &t->def;
	int i = segment_index(d, x);
	return i >= 0 && d->segments[i].damping >= 0.0 ? d->segments[i].damping : d->damping;
}

bool rw_track_is_linear(const rw_track *t)
{
	return t->def.support.law == RW_SUPPORT_LINEAR && t->def.support.friction == 0.0;
}

bool rw_track_is_uniform(const rw_track *t)
{
	const rw_track_def *d = &t->def;
	if (d->random.enabled || d->joints.spacing > 0.0)
		return false;
	for (int i = 0; i < d->segment_count; i++)
		if (d->segments[i].modulus != d->modulus ||
		    (d->segments[i].damping >= 0.0 && d->segments[i].damping != d->damping))
			return false;
	return true;
}

rw_beam rw_track_beam_at(const rw_track *t, double x)
{
	rw_beam b = {
	    .ei = t->def.rail.ei,
	    .mass = t->def.rail.mass + t->def.added_mass,
	    .modulus = rw_track_modulus_at(t, x),
	    .damping = rw_track_damping_at(t, x),
	};
	return b;
}

static void push(double *out, int cap, int *n, double a, double b, double x)
{
	if (x > a && x < b) {
		if (*n < cap)
			out[*n] = x;
		(*n)++;
	}
}

static int cmp_double(const void *pa, const void *pb)
{
	double a = *(const double *)pa, b = *(const double *)pb;
	return (a > b) - (a < b);
}

int rw_track_breaks(const rw_track *t, double a, double b, double *out, int cap)
{
	const rw_track_def *d = &t->def;
	int n = 0;
	for (int i = 0; i < d->segment_count; i++)
		push(out, cap, &n, a, b, d->segments[i].x);
	const rw_joints *j = &d->joints;
	if (j->spacing > 0.0) {
		double first =
		    j->offset + j->spacing * floor((a - 0.5 * j->zone - j->offset) / j->spacing);
		for (double c = first; c - 0.5 * j->zone < b; c += j->spacing) {
			const double off[5] = {-0.5 * j->zone, -0.5 * j->bar_length, 0.0,
			                       0.5 * j->bar_length, 0.5 * j->zone};
			for (int k = 0; k < 5; k++)
				push(out, cap, &n, a, b, c + off[k]);
		}
	}
	int m = n < cap ? n : cap;
	qsort(out, (size_t)m, sizeof *out, cmp_double);
	return n;
}
