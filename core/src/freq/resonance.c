/* The resonances of a track (railwave/receptance.h says what each is):
 * the extrema of the point receptance's magnitude at a sleeper on a
 * logarithmic grid, each refined by golden section in log f, named by
 * where they lie against the seat's own anti-resonance; the pinned-pinned
 * frequency from the bare rail. */
#include "railwave/railwave.h"

#include "freq/dispersion.h"
#include "freq/receptance.h"
#include "numeric/golden.h"

#include <math.h>

#define GRID 480
#define PP_GRID 60

typedef struct probe {
	const rw_local *l;
	double at; /* m: a sleeper, or anywhere on a smeared track */
} probe;

/* log |alpha| at f (Hz); -inf or nan where it cannot be had */
static double level(const probe *p, double f)
{
	double complex a;
	if (rw_local_receptance(p->l, f, p->at, p->at, &a) != RW_OK)
		return NAN;
	return log(cabs(a));
}

typedef struct signed_level {
	const probe *p;
	double sign;
} signed_level;

static double level_at(const void *ctx, double x)
{
	const signed_level *s = ctx;
	return s->sign * level(s->p, exp(x));
}

/* The extremum of sign * level inside [exp(a), exp(b)] (log f), to 1e-6
 * of the frequency. */
static double golden(const probe *p, double sign, double a, double b)
{
	const signed_level s = {p, sign};
	return exp(rw_golden_max(level_at, &s, a, b, 1e-7, NULL));
}

typedef struct extremum {
	double f;
	bool peak;
} extremum;

static void add(rw_resonance *out, int *count, const probe *p, rw_resonance_kind kind,
                double f)
{
	static const char *names[] = {"full-track resonance", "sleeper anti-resonance",
	                              "pad resonance", "pinned-pinned resonance",
	                              "pinned-pinned anti-resonance"};
	if (*count >= RW_MAX_RESONANCES)
		return;
	/* at f, or as its limit just below (an exact double wave at f_pp) */
	double complex a = 0.0;
	if (rw_local_receptance(p->l, f, p->at, p->at, &a) != RW_OK)
		(void)rw_local_receptance(p->l, f * (1.0 - 1e-9), p->at, p->at, &a);
	out[(*count)++] = (rw_resonance){kind, names[kind], f, creal(a), cimag(a)};
}

rw_status rw_track_resonances(const rw_track *t, rw_resonance *out, int *count)
{
	*count = 0;
	if (!rw_track_is_uniform(t))
		return RW_ERR_NOT_UNIFORM;
	if (!rw_track_is_linear(t))
		return RW_ERR_NONLINEAR;
	rw_local l;
	rw_local_at(t, 0.0, &l);
	const probe p = {&l, l.discrete ? l.offset : 0.0};
	const double fpp = l.discrete ? rw_local_pinned_pinned(&l) : 0.0;
	const double top = l.discrete ? fmin(RW_RESONANCE_TO, 0.8 * fpp) : RW_RESONANCE_TO;
	const double lo = log(RW_RESONANCE_FROM), h = (log(top) - lo) / (GRID - 1);

	/* the extrema on the grid, refined */
	extremum ext[GRID];
	int n = 0;
	double prev = level(&p, exp(lo)), cur = level(&p, exp(lo + h));
	for (int i = 1; i + 1 < GRID; i++) {
		const double x = lo + (double)i * h, next = level(&p, exp(x + h));
		if (cur > prev && cur >= next)
			ext[n++] = (extremum){golden(&p, 1.0, x - h, x + h), true};
		else if (cur < prev && cur <= next)
			ext[n++] = (extremum){golden(&p, -1.0, x - h, x + h), false};
		prev = cur;
		cur = next;
	}

	/* the sleeper anti-resonance: the dip nearest the seat's highest pole */
	double poles[4];
	const int np = rw_local_seat_poles(&l, poles, 4);
	int anti = -1;
	if (np > 0) {
		const double pole = poles[np - 1];
		for (int i = 0; i < n; i++)
			if (!ext[i].peak && fabs(log(ext[i].f / pole)) < log(2.0) &&
			    (anti < 0 || fabs(log(ext[i].f / pole)) < fabs(log(ext[anti].f / pole))))
				anti = i;
	}
	const double split = anti >= 0 ? ext[anti].f : np > 0 ? poles[np - 1] : HUGE_VAL;
	bool pad = false;
	for (int i = 0; i < n; i++) {
		if (ext[i].peak && ext[i].f < split)
			add(out, count, &p, RW_RESONANCE_FULL_TRACK, ext[i].f);
		else if (i == anti)
			add(out, count, &p, RW_RESONANCE_SLEEPER_ANTI, ext[i].f);
		else if (ext[i].peak && !pad && np > 0) {
			add(out, count, &p, RW_RESONANCE_PAD, ext[i].f);
			pad = true;
		}
	}
	if (l.discrete) {
		add(out, count, &p, RW_RESONANCE_PINNED_PINNED, fpp);
		/* the sleeper's dip, just above: a minimum inside [f_pp, 1.3 f_pp] */
		const double a = log(fpp), step = log(1.3) / (PP_GRID - 1);
		double prev_ = level(&p, fpp), cur_ = level(&p, exp(a + step));
		for (int i = 1; i + 1 < PP_GRID; i++) {
			const double x = a + (double)i * step, next = level(&p, exp(x + step));
			if (cur_ < prev_ && cur_ <= next) {
				add(out, count, &p, RW_RESONANCE_PINNED_ANTI,
				    golden(&p, -1.0, x - step, x + step));
				break;
			}
			prev_ = cur_;
			cur_ = next;
		}
	}
	return RW_OK;
}
