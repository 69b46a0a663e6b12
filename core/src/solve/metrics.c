/* Engineering quantities of a deflection field in the moving frame. The
 * field is scanned on a grid only to bracket extrema and crossings; each is
 * then located by root finding on the field's own derivatives, so the
 * metrics carry the solver's accuracy rather than the grid's. */
#include "railwave/railwave.h"

#include "model/check.h"

#include "beam/support_law.h"
#include "numeric/golden.h"

#include <math.h>

/* The steady field's metrics look no further than this from the loads, m. */
#define STEADY_REACH 2000.0

/* A track whose field carries what the Euler-Bernoulli rail on the Winkler
 * layer does not: the section's own rotation (Timoshenko) or the pads'
 * force (layers). Only such a track reads rw_point's curvature and
 * reaction, so the paper's track keeps its arithmetic to the bit. */
static bool structured(const rw_track_def *t)
{
	return t->rail_model == RW_RAIL_TIMOSHENKO || t->layers.enabled;
}

/* The foundation's reaction per metre at a point: the support's static
 * law q(w) at the local modulus (k w on a linear support, exactly); on
 * layers the pads' force the field carries. A field holds no rates, so a
 * dry friction is not in it. */
static double pressure(const rw_track_def *t, const rw_point *p)
{
	if (t->layers.enabled)
		return p->reaction;
	return rw_support_pressure(&t->support, (t->rail.mass + t->added_mass) * RW_GRAVITY,
	                           p->modulus, p->w);
}

/* The curvature the moment is -EI times: w'' on the paper's track, psi'. */
static double curvature(const rw_track_def *t, const rw_point *p)
{
	return structured(t) ? p->curvature : p->d2w;
}

rw_quantities rw_quantities_at(const rw_track_def *t, const rw_point *p)
{
	rw_quantities q;
	q.w = p->w;
	q.moment = -t->rail.ei * curvature(t, p);
	q.foot_stress = q.moment / t->rail.w_foot;
	q.head_stress = -q.moment / t->rail.w_head;
	q.pressure = pressure(t, p);
	q.seat_load = q.pressure * t->sleeper_spacing;
	return q;
}

/* The fields a probe reads; each one's derivative follows it. */
enum which { W, DW, D2W, D3W, CURV, DCURV };

typedef struct probe {
	rw_field_fn field;
	const void *ctx;
	enum which which;
	double sign;  /* +1 or -1 */
	double shift; /* value subtracted */
} probe;

static double probe_at(const probe *p, double xi)
{
	rw_point pt;
	p->field(p->ctx, xi, &pt);
	double v = p->which == W      ? pt.w
	           : p->which == DW   ? pt.dw
	           : p->which == D2W  ? pt.d2w
	           : p->which == D3W  ? pt.d3w
	           : p->which == CURV ? pt.curvature
	                              : pt.dcurvature;
	return p->sign * (v - p->shift);
}

/* Illinois false position on a bracket [a, b] with f(a) f(b) <= 0: it keeps
 * the bracket (so a jump, as w''' has under a load, is found as the jump). */
static double bracket_root(const probe *p, double a, double b, double fa, double fb)
{
	if (fa == 0.0)
		return a;
	if (fb == 0.0)
		return b;
	int side = 0;
	for (int it = 0; it < 200 && fabs(b - a) > 1e-10; it++) {
		double c = (a * fb - b * fa) / (fb - fa);
		if (!(c > fmin(a, b) && c < fmax(a, b)))
			c = 0.5 * (a + b);
		double fc = probe_at(p, c);
		if (fc == 0.0)
			return c;
		if ((fc > 0.0) == (fb > 0.0)) {
			b = c;
			fb = fc;
			if (side == -1)
				fa *= 0.5;
			side = -1;
		} else {
			a = c;
			fa = fc;
			if (side == 1)
				fb *= 0.5;
			side = 1;
		}
	}
	return 0.5 * (a + b);
}

/* The extremum of quantity q near grid point x (a local max of sign * q),
 * located where its derivative changes sign between x - h and x + h. */
static double refine_extremum(rw_field_fn f, const void *ctx, enum which q, double sign, double x,
                              double h, double lo, double hi)
{
	probe d = {f, ctx, (enum which)(q + 1), sign, 0.0};
	double a = fmax(lo, x - h), b = fmin(hi, x + h);
	double fa = probe_at(&d, a), fb = probe_at(&d, b);
	if (!(fa >= 0.0 && fb <= 0.0))
		return x; /* at the edge of the range: the grid point stands */
	return bracket_root(&d, a, b, fa, fb);
}

typedef struct field_ref {
	rw_field_fn f;
	const void *ctx;
} field_ref;

static double reaction_at(const void *ctx, double x)
{
	const field_ref *r = ctx;
	rw_point p;
	r->f(r->ctx, x, &p);
	return p.reaction;
}

/* The largest reaction near grid point x, on [x - h, x + h] within
 * [lo, hi], to the metrics' 1e-10 m. */
static double refine_reaction(rw_field_fn f, const void *ctx, double x, double h, double lo,
                              double hi)
{
	const field_ref r = {f, ctx};
	double q;
	(void)rw_golden_max(reaction_at, &r, fmax(lo, x - h), fmin(hi, x + h), 1e-10, &q);
	return q;
}

rw_status rw_metrics_compute(rw_field_fn f, const void *ctx, const rw_track_def *track,
                             const rw_loads *v, const rw_beam *beam, double speed, double from,
                             double to, double sample, rw_metrics *out)
{
	if (v->wheel_count <= 0)
		return RW_ERR_NO_WHEELS;
	if (!(to > from) || !(sample > 0.0) || !isfinite(from) || !isfinite(to))
		return rw_range("metrics over %g to %g m every %g m: a finite range upward, a "
		                "positive step",
		                from, to, sample);
	/* the grid's size compared before it is converted: a tiny sample
	 * would overflow the long */
	if (!(ceil((to - from) / sample) < RW_METRICS_MAX_SAMPLES))
		return rw_range("metrics over %g to %g m every %g m: at most %g points", from, to,
		                sample, RW_METRICS_MAX_SAMPLES);
	const long n = (long)ceil((to - from) / sample) + 1;
	const double h = (to - from) / (double)(n - 1);
	/* the moment's field: w'' on the paper's track, psi' on a structured one */
	const enum which moment = structured(track) ? CURV : D2W;
	const bool layered = track->layers.enabled;

	/* Pass 1: bracket the extrema on the grid. */
	double wmax = -HUGE_VAL, xmax = from, wmin_ahead = HUGE_VAL, xmin_ahead = to;
	double mmax = -HUGE_VAL, xmmax = from, mmin = HUGE_VAL, xmmin = from, qmax = -HUGE_VAL;
	double xqmax = from;
	for (long i = 0; i < n; i++) {
		double x = from + (double)i * h;
		rw_point p;
		f(ctx, x, &p);
		if (!isfinite(p.w) || !isfinite(curvature(track, &p)))
			return RW_ERR_NONFINITE;
		if (p.w > wmax) {
			wmax = p.w;
			xmax = x;
		}
		if (x > 0.0 && p.w < wmin_ahead) {
			wmin_ahead = p.w;
			xmin_ahead = x;
		}
		double m = -curvature(track, &p);
		if (m > mmax) {
			mmax = m;
			xmmax = x;
		}
		if (m < mmin) {
			mmin = m;
			xmmin = x;
		}
		const double q = pressure(track, &p);
		if (layered && q > qmax)
			xqmax = x;
		qmax = fmax(qmax, q);
	}
	/* Sagging moments peak in a cusp under a wheel: try the wheels too. */
	for (int j = 0; j < v->wheel_count; j++) {
		rw_point p;
		f(ctx, v->wheels[j].offset, &p);
		if (-curvature(track, &p) > mmax) {
			mmax = -curvature(track, &p);
			xmmax = v->wheels[j].offset;
		}
	}

	/* Pass 2: refine. */
	rw_point p;
	double x = refine_extremum(f, ctx, W, 1.0, xmax, h, from, to);
	f(ctx, x, &p);
	if (p.w >= wmax) {
		wmax = p.w;
		xmax = x;
	}
	qmax = fmax(qmax, pressure(track, &p));
	out->max_deflection = wmax;
	out->max_deflection_xi = xmax;

	out->max_uplift = 0.0;
	out->max_uplift_xi = 0.0;
	if (wmin_ahead < 0.0) {
		x = refine_extremum(f, ctx, W, -1.0, xmin_ahead, h, 0.0, to);
		f(ctx, x, &p);
		if (p.w <= wmin_ahead) {
			wmin_ahead = p.w;
			xmin_ahead = x;
		}
		out->max_uplift = -wmin_ahead;
		out->max_uplift_xi = xmin_ahead;
	}

	int near = 0;
	for (int j = 1; j < v->wheel_count; j++)
		if (fabs(v->wheels[j].offset - xmax) < fabs(v->wheels[near].offset - xmax))
			near = j;
	out->lag_wheel = near;
	out->lag = v->wheels[near].offset - xmax;

	x = refine_extremum(f, ctx, moment, -1.0, xmmax, h, from, to);
	f(ctx, x, &p);
	mmax = fmax(mmax, -curvature(track, &p));
	x = refine_extremum(f, ctx, moment, 1.0, xmmin, h, from, to);
	f(ctx, x, &p);
	mmin = fmin(mmin, -curvature(track, &p));
	/* The pads' force peaks where no derivative of it is at hand (the
	 * dashpots move it off the deepest point): golden section there. */
	if (layered)
		qmax = fmax(qmax, refine_reaction(f, ctx, xqmax, h, from, to));
	out->max_moment = fmax(0.0, mmax) * track->rail.ei;
	out->min_moment = fmin(0.0, mmin) * track->rail.ei;
	out->max_foot_stress = out->max_moment / track->rail.w_foot;
	out->max_head_stress = out->max_moment / track->rail.w_head;
	out->max_pressure = fmax(0.0, qmax);
	out->max_seat_load = out->max_pressure * track->sleeper_spacing;

	/* Pass 3: the length deflecting more than 1 % of the peak, crossing by crossing. */
	probe lvl = {f, ctx, W, 1.0, 0.01 * wmax};
	double involved = 0.0, prev_x = from, prev_f = probe_at(&lvl, from), start = from;
	bool inside = prev_f > 0.0;
	for (long i = 1; i < n; i++) {
		double xi = from + (double)i * h;
		double fi = probe_at(&lvl, xi);
		if ((fi > 0.0) != (prev_f > 0.0)) {
			double c = bracket_root(&lvl, prev_x, xi, prev_f, fi);
			if (inside)
				involved += c - start;
			else
				start = c;
			inside = !inside;
		}
		prev_x = xi;
		prev_f = fi;
	}
	if (inside)
		involved += to - start;
	out->involved_length = involved;

	out->critical_speed = rw_beam_critical_speed(beam);
	if (structured(track) || track->pasternak > 0.0) {
		rw_status st = rw_track_critical_speed(track, beam->modulus, &out->critical_speed);
		if (st)
			return st;
	}
	out->speed_ratio = speed / out->critical_speed;
	return RW_OK;
}

rw_status rw_steady_metrics(const rw_steady *st, const rw_track_def *track, const rw_loads *v,
                            rw_metrics *out)
{
	if (v->wheel_count <= 0)
		return RW_ERR_NO_WHEELS;
	/* the closed form is a linear support's: its field under a nonlinear
	 * one would be reported with the wrong pressure */
	if (track->support.law != RW_SUPPORT_LINEAR || track->support.friction != 0.0)
		return RW_ERR_NONLINEAR;
	double ahead, behind;
	rw_steady_decay(st, 1e-6, &ahead, &behind);
	/* Light damping near or above the critical speed lets the waves reach
	 * very far: the metrics look no further than STEADY_REACH (the involved
	 * length is then a lower bound). */
	ahead = fmin(ahead, STEADY_REACH);
	behind = fmin(behind, STEADY_REACH);
	double smax = 1.0;
	if (!st->structured) {
		for (int i = 0; i < 4; i++)
			smax = fmax(smax, hypot(st->root_re[i], st->root_im[i]));
	} else {
		/* the grid resolves every root that weighs in the curvature (a
		 * slow load's far sleeper roots hardly do) */
		double top = 0.0, weight[RW_STEADY_MAX_ROOTS];
		for (int i = 0; i < st->roots; i++) {
			double s = hypot(st->root_re[i], st->root_im[i]);
			weight[i] = hypot(st->res_re[i], st->res_im[i]) * s * s;
			top = fmax(top, weight[i]);
		}
		for (int i = 0; i < st->roots; i++)
			if (weight[i] >= 1e-6 * top)
				smax = fmax(smax, hypot(st->root_re[i], st->root_im[i]));
	}
	const double sample = fmax(st->length / (16.0 * smax), (ahead + behind) / 2e5);
	rw_steady_view view = {st, v};
	return rw_metrics_compute(rw_steady_field, &view, track, v, &st->beam, st->speed,
	                          -rw_loads_length(v) - behind, ahead, sample, out);
}
