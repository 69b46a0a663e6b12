/* The irregularities that excite the coupled vehicle (railwave/irregular.h):
 * wheel harmonics and a flat in the distance rolled; on the rail a
 * harmonic, dipped joints, the FRA random profile (synthesised in chunks
 * as the vehicle reaches them) and a measured profile in track position.
 * Where the flat starts and why the profile is reproducible:
 * excite/README.md. */
#include "railwave/alloc.h"
#include "railwave/irregular.h"
#include "railwave/limits.h"
#include "railwave/random.h"
#include "railwave/loads.h"

#include "excite/fra.h"
#include "model/check.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The bounds of the wheel harmonics' order and of a measured profile's
 * gaps are railwave/limits.h's (RW_HARMONIC_ORDER_MAX: above order 50 the
 * wavelengths are under 8 cm on a 1.25 m wheel, shorter than the contact
 * patch filters and the rail's elements resolve; RW_PROFILE_GAP_MAX:
 * linear interpolation over a longer gap would invent a straight rail
 * where nothing was measured). */
/* m either side of a joint that its dip spans. */
#define JOINT_HALF_LENGTH 1.0

/* The FRA classes' A_v, cm^2 rad/m (class 1 to 6), and the shared k and
 * Omega_c; see rw_fra_psd for the source. */
static const double fra_av[6] = {1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339};
#define FRA_K       0.25
#define FRA_OMEGA_C 0.8245 /* rad/m */
#define CM2_TO_M2   1e-4

typedef struct fra_slot {
	int64_t chunk; /* grid indices chunk * RW_FRA_CHUNK - RW_FRA_BLOCK on */
	uint64_t used; /* clock at the last lookup; 0: empty */
	double *z;     /* RW_FRA_CHUNK + 2 RW_FRA_BLOCK values, m */
} fra_slot;

typedef struct fra_state {
	double *omega, *amplitude, *phase; /* the modes */
	double *step_cos, *step_sin;       /* rotation by one grid step */
	double *c, *s;                     /* scratch: amplitude cos, sin of each mode */
	fra_slot slot[RW_FRA_SLOTS];
	uint64_t clock;
	double *memory; /* everything above, one allocation */
} fra_state;

struct rw_irregularity {
	rw_irregularity_def def; /* profile_x, profile_z point at the copies below */
	double joint_spacing;    /* m; 0: no joints */
	double joint_offset;     /* m */
	double *profile;         /* x then z, profile_count each */
	fra_state fra;
};

rw_irregularity_def rw_irregularity_default_def(void)
{
	rw_irregularity_def d;
	memset(&d, 0, sizeof d);
	d.flat_wheel = -1;
	d.seed = 1; /* as the track's random field (rw_track_default_def) */
	return d;
}

bool rw_irregularity_any(const rw_irregularity_def *d)
{
	return d->harmonic_count > 0 || d->flat_wheel >= 0 || d->rail_amplitude != 0.0 ||
	       d->joint_dip != 0.0 || d->track_class != 0 || d->profile_count > 0;
}

double rw_fra_psd(int track_class, double omega)
{
	/* Hamid, Rasmussen, Baluja & Yang, "Analytical descriptions of track
	 * geometry variations" (an FRA report), as the vehicle-track literature
	 * quotes it: S_v(Omega) = k A_v Omega_c^2 / (Omega^2 (Omega^2 +
	 * Omega_c^2)) in cm^2/(rad/m) with A_v in cm^2 rad/m, k = 0.25 and
	 * Omega_c = 0.8245 rad/m; the classes' A_v as in fra_av. Found so in
	 * public train-track codes (a MATLAB and a Python irregularity generator
	 * with Av = 1.2107e-4 ... 0.0339e-4 m^2 rad/m, "0.25*Av*wc^2/(wn^2)/
	 * (wn^2+wc^2)", "unit m^2(rad/m)", amplitudes sqrt(2 dOmega S)). ROSE
	 * and STEM (Zhang et al. 2001) write another form, 2 pi A_v Omega_c^2 /
	 * (Omega^2 (Omega^2 + Omega_c^2)) with Omega_c = 0.8242 rad/m and
	 * amplitudes sqrt(4 S dOmega): not this one. */
	assert(track_class >= 0 && track_class <= RW_FRA_CLASS_MAX);
	assert(omega > 0.0);
	if (track_class == 0)
		return 0.0;
	double av = fra_av[track_class - 1] * CM2_TO_M2;
	double wc2 = FRA_OMEGA_C * FRA_OMEGA_C;
	return FRA_K * av * wc2 / (omega * omega * (omega * omega + wc2));
}

double rw_fra_edge(int i)
{
	assert(i >= 0 && i <= RW_FRA_MODES);
	const double lo = 2.0 * M_PI / RW_FRA_LAMBDA_MAX, hi = 2.0 * M_PI / RW_FRA_LAMBDA_MIN;
	if (i == RW_FRA_MODES)
		return hi;
	return lo * pow(hi / lo, (double)i / RW_FRA_MODES);
}

/* The PSD's integral over a bin from a to b, m^2: the PSD is
 * k A_v (1/Omega^2 - 1/(Omega^2 + Omega_c^2)), and each term's difference
 * across the bin is written from b - a (exact for a bin) so that it keeps
 * its digits; the two terms then cancel by (Omega^2 + Omega_c^2) /
 * Omega_c^2, at most 59 at the band's top. */
static double fra_band_variance(int track_class, double a, double b)
{
	double av = fra_av[track_class - 1] * CM2_TO_M2;
	double p = a / FRA_OMEGA_C, q = b / FRA_OMEGA_C, width = b - a; /* exact: a, b close */
	double inverse = width / (a * b);
	double arctan = atan(width / FRA_OMEGA_C / (1.0 + p * q)) / FRA_OMEGA_C;
	return FRA_K * av * (inverse - arctan);
}

void rw_fra_lines(int track_class, double *omega, double *amplitude)
{
	assert(track_class >= 1 && track_class <= RW_FRA_CLASS_MAX);
	double a = rw_fra_edge(0);
	for (int i = 0; i < RW_FRA_MODES; i++) {
		double b = rw_fra_edge(i + 1);
		omega[i] = sqrt(a * b);
		amplitude[i] = sqrt(2.0 * fra_band_variance(track_class, a, b));
		a = b;
	}
}

void rw_fra_phases(uint64_t seed, double *phase)
{
	/* splitmix64 (railwave/random.h), so that a seed names one profile
	 * everywhere; another stream than the track's random field of the
	 * same seed */
	uint64_t s = seed ^ 0x6672612070726f66u;
	for (int i = 0; i < RW_FRA_MODES; i++)
		phase[i] = 2.0 * M_PI * ((double)(rw_splitmix64(&s) >> 11) * 0x1p-53);
}

static rw_status fra_init(fra_state *f, int track_class, uint64_t seed)
{
	const size_t n = RW_FRA_MODES, chunk = RW_FRA_CHUNK + 2 * RW_FRA_BLOCK;
	f->memory = rw_alloc_array(7 * n + RW_FRA_SLOTS * chunk, sizeof(double));
	if (!f->memory)
		return RW_ERR_NOMEM;
	double *p = f->memory;
	f->omega = p, p += n;
	f->amplitude = p, p += n;
	f->phase = p, p += n;
	f->step_cos = p, p += n;
	f->step_sin = p, p += n;
	f->c = p, p += n;
	f->s = p, p += n;
	for (int i = 0; i < RW_FRA_SLOTS; i++)
		f->slot[i] = (fra_slot){.chunk = 0, .used = 0, .z = p + (size_t)i * chunk};
	f->clock = 0;
	rw_fra_lines(track_class, f->omega, f->amplitude);
	rw_fra_phases(seed, f->phase);
	for (size_t i = 0; i < n; i++) {
		f->step_cos[i] = cos(f->omega[i] * RW_FRA_STEP);
		f->step_sin[i] = sin(f->omega[i] * RW_FRA_STEP);
	}
	return RW_OK;
}

/* The grid values of one block from grid index first on: each mode's
 * cosine rotated one step at a time from its exact value at the block's
 * start (the rotation's error after RW_FRA_BLOCK steps is some 1e-14 of the
 * amplitude). */
static void fra_block(fra_state *f, int64_t first, double *z)
{
	const double x0 = (double)first * RW_FRA_STEP;
	for (int i = 0; i < RW_FRA_MODES; i++) {
		double arg = f->omega[i] * x0 + f->phase[i];
		f->c[i] = f->amplitude[i] * cos(arg);
		f->s[i] = f->amplitude[i] * sin(arg);
	}
	for (int k = 0; k < RW_FRA_BLOCK; k++) {
		double sum = 0.0;
		for (int i = 0; i < RW_FRA_MODES; i++) {
			double c = f->c[i], s = f->s[i];
			sum += c;
			f->c[i] = c * f->step_cos[i] - s * f->step_sin[i];
			f->s[i] = s * f->step_cos[i] + c * f->step_sin[i];
		}
		z[k] = sum;
	}
}

/* The slot holding chunk c, synthesised into the least recently used slot
 * when none does. A chunk holds one block more on each side, for the
 * interpolation's neighbours. */
static const double *fra_chunk(fra_state *f, int64_t c)
{
	fra_slot *victim = &f->slot[0];
	f->clock++;
	for (int i = 0; i < RW_FRA_SLOTS; i++) {
		fra_slot *sl = &f->slot[i];
		if (sl->used && sl->chunk == c) {
			sl->used = f->clock;
			return sl->z;
		}
		if (sl->used < victim->used)
			victim = sl;
	}
	const int64_t first = c * RW_FRA_CHUNK - RW_FRA_BLOCK;
	for (int b = 0; b < RW_FRA_CHUNK / RW_FRA_BLOCK + 2; b++)
		fra_block(f, first + (int64_t)b * RW_FRA_BLOCK, victim->z + b * RW_FRA_BLOCK);
	victim->chunk = c;
	victim->used = f->clock;
	return victim->z;
}

static int64_t floor_div(int64_t a, int64_t b)
{
	int64_t q = a / b;
	return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

/* The random profile at x: Catmull-Rom between grid points, so value and
 * slope are continuous everywhere (the slope at a grid point is the central
 * difference of its neighbours). */
static double fra_at(fra_state *f, double x)
{
	double u = x / RW_FRA_STEP, gu = floor(u);
	assert(fabs(gu) < 0x1p60);
	int64_t g = (int64_t)gu;
	double t = u - gu;
	int64_t c = floor_div(g, RW_FRA_CHUNK);
	const double *p = fra_chunk(f, c) + (g - (c * RW_FRA_CHUNK - RW_FRA_BLOCK)) - 1;
	double p0 = p[0], p1 = p[1], p2 = p[2], p3 = p[3];
	return p1 +
	       0.5 * t *
	           (p2 - p0 +
	            t * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + t * (3.0 * (p1 - p2) + p3 - p0)));
}

static double profile_at(const rw_irregularity *ir, double x)
{
	const int n = ir->def.profile_count;
	const double *px = ir->def.profile_x, *pz = ir->def.profile_z;
	if (!(x >= px[0] && x <= px[n - 1]))
		return 0.0;
	int lo = 0, hi = n - 1; /* px[lo] <= x <= px[hi] */
	while (hi - lo > 1) {
		int mid = lo + (hi - lo) / 2;
		if (px[mid] <= x)
			lo = mid;
		else
			hi = mid;
	}
	double t = (x - px[lo]) / (px[hi] - px[lo]);
	return pz[lo] + t * (pz[hi] - pz[lo]);
}

static rw_status check_profile(const rw_irregularity_def *d)
{
	if (d->profile_count == 0)
		return RW_OK;
	if (d->profile_count < 2 || !d->profile_x || !d->profile_z)
		return rw_range("measured profile of %d points: at least 2", d->profile_count);
	for (int i = 0; i < d->profile_count; i++) {
		if (!isfinite(d->profile_x[i]) || !isfinite(d->profile_z[i]))
			return rw_range("measured profile point %d (%g m, %g m): must be finite",
			                i + 1, d->profile_x[i], d->profile_z[i]);
		if (i > 0) {
			double gap = d->profile_x[i] - d->profile_x[i - 1];
			if (!(gap > 0.0 && gap <= RW_PROFILE_GAP_MAX))
				return rw_range("measured profile points %d and %d are %g m apart: "
				                "increasing, at most %g m apart",
				                i, i + 1, gap, RW_PROFILE_GAP_MAX);
		}
	}
	return RW_OK;
}

static rw_status check_def(const rw_irregularity_def *d, const rw_joints *j)
{
	if (d->harmonic_count < 0 || d->harmonic_count > RW_MAX_HARMONICS)
		return rw_range("%d wheel harmonics: 0 to %d", d->harmonic_count, RW_MAX_HARMONICS);
	for (int i = 0; i < d->harmonic_count; i++) {
		const rw_harmonic *h = &d->harmonics[i];
		if (h->order < 1 || h->order > RW_HARMONIC_ORDER_MAX)
			return rw_range("wheel harmonic %d of order %d: 1 to %d", i + 1, h->order,
			                RW_HARMONIC_ORDER_MAX);
		if (rw_need_finite(h->amplitude, "wheel harmonic amplitude, m") ||
		    rw_need_finite(h->phase, "wheel harmonic phase, rad"))
			return RW_ERR_RANGE;
	}
	if (d->flat_wheel < -1 || d->flat_wheel >= RW_MAX_WHEELS)
		return rw_range("flat on wheel %d: 1 to %d", d->flat_wheel + 1, RW_MAX_WHEELS);
	if (d->flat_wheel >= 0 && rw_need_positive(d->flat_length, "flat length, m"))
		return RW_ERR_RANGE;
	if (rw_need_finite(d->flat_length, "flat length, m") ||
	    rw_need_finite(d->rail_amplitude, "rail irregularity amplitude, m") ||
	    rw_need_finite(d->rail_wavelength, "rail irregularity wavelength, m"))
		return RW_ERR_RANGE;
	if (d->rail_amplitude != 0.0 &&
	    rw_need_positive(d->rail_wavelength, "rail irregularity wavelength, m"))
		return RW_ERR_RANGE;
	if (rw_need_nonnegative(d->joint_dip, "joint dip, m"))
		return RW_ERR_RANGE;
	if (j && (rw_need_nonnegative(j->spacing, "joint spacing, m") ||
	          rw_need_finite(j->offset, "joint offset, m")))
		return RW_ERR_RANGE;
	/* the dips of neighbouring joints must not overlap */
	if (j && d->joint_dip > 0.0 && j->spacing > 0.0 && j->spacing < 2.0 * JOINT_HALF_LENGTH)
		return rw_range("joint spacing %g m with joint dips: at least %g m (the dips of "
		                "neighbouring joints would overlap)",
		                j->spacing, 2.0 * JOINT_HALF_LENGTH);
	if (d->track_class < 0 || d->track_class > RW_FRA_CLASS_MAX)
		return rw_range("FRA track class %d: 1 to %d, or 0 for none", d->track_class,
		                RW_FRA_CLASS_MAX);
	return check_profile(d);
}

rw_status rw_irregularity_create(rw_irregularity **out, const rw_irregularity_def *def,
                                 const rw_joints *joints)
{
	assert(out && def);
	*out = NULL;
	rw_status st = check_def(def, joints);
	if (st != RW_OK)
		return st;
	rw_irregularity *ir = rw_alloc_zero(1, sizeof *ir);
	if (!ir)
		return RW_ERR_NOMEM;
	ir->def = *def;
	if (joints) {
		ir->joint_spacing = joints->spacing;
		ir->joint_offset = joints->offset;
	}
	const size_t n = (size_t)def->profile_count;
	if (n > 0) {
		ir->profile = rw_alloc_array(2 * n, sizeof *ir->profile);
		if (!ir->profile) {
			rw_free(ir);
			return RW_ERR_NOMEM;
		}
		memcpy(ir->profile, def->profile_x, n * sizeof *ir->profile);
		memcpy(ir->profile + n, def->profile_z, n * sizeof *ir->profile);
		ir->def.profile_x = ir->profile;
		ir->def.profile_z = ir->profile + n;
	} else {
		ir->def.profile_x = ir->def.profile_z = NULL;
	}
	if (def->track_class > 0) {
		st = fra_init(&ir->fra, def->track_class, def->seed);
		if (st != RW_OK) {
			rw_irregularity_destroy(ir);
			return st;
		}
	}
	*out = ir;
	return RW_OK;
}

void rw_irregularity_destroy(rw_irregularity *ir)
{
	if (!ir)
		return;
	rw_free(ir->fra.memory);
	rw_free(ir->profile);
	rw_free(ir);
}

double rw_irregularity_rail(rw_irregularity *ir, double x)
{
	assert(isfinite(x));
	const rw_irregularity_def *d = &ir->def;
	double r = 0.0;
	if (d->rail_amplitude != 0.0)
		r += d->rail_amplitude * cos(2.0 * M_PI * x / d->rail_wavelength);
	if (d->joint_dip > 0.0 && ir->joint_spacing > 0.0) {
		/* the nearest joint, placed as model/track.c places them */
		double dist = fabs(remainder(x - ir->joint_offset, ir->joint_spacing));
		if (dist < JOINT_HALF_LENGTH)
			r -= d->joint_dip * (JOINT_HALF_LENGTH - dist);
	}
	if (d->track_class > 0)
		r += fra_at(&ir->fra, x);
	if (d->profile_count > 0)
		r += profile_at(ir, x);
	return r;
}

double rw_irregularity_wheel(const rw_irregularity *ir, int wheel, double s, double radius)
{
	assert(wheel >= 0 && radius > 0.0 && isfinite(s));
	const rw_irregularity_def *d = &ir->def;
	double eta = 0.0;
	for (int i = 0; i < d->harmonic_count; i++) {
		const rw_harmonic *h = &d->harmonics[i];
		eta += h->amplitude * cos(h->order * s / radius + h->phase);
	}
	if (wheel == d->flat_wheel) {
		/* the caller checks the flat against the wheel (the command line
		 * does once it knows the vehicle): a longer one would overlap
		 * itself */
		const double turn = 2.0 * M_PI * radius, l = d->flat_length;
		assert(l < turn);
		double within = fmod(s - 0.5 * turn, turn);
		if (within < 0.0)
			within += turn;
		if (within < l) {
			/* a rounded (haversine) flat of length l; a fresh one, cut
			 * as a chord, would be l^2 / (8 R) deep */
			double depth = l * l / (16.0 * radius);
			eta -= 0.5 * depth * (1.0 - cos(2.0 * M_PI * within / l));
		}
	}
	return eta;
}

bool rw_irregularity_profile_range(const rw_irregularity *ir, double *from, double *to)
{
	if (ir->def.profile_count == 0)
		return false;
	*from = ir->def.profile_x[0];
	*to = ir->def.profile_x[ir->def.profile_count - 1];
	return true;
}
