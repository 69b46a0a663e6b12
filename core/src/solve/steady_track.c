/* The exact steady state of a smeared track of any structure: a Timoshenko
 * rail, the rail seat's layers (pad, sleeper, ballast, ballast mass,
 * subgrade) spread over the spacing, a Pasternak layer. In the moving frame
 * the dispersion relation cleared of its denominators is the polynomial p
 * of freq/dispersion.h in s = kappa L; per unit load
 *   W = (4 / k0) nw / p,  Psi = i kappa (4 / k0) npsi / p,  q = 4 nq / p,
 * and closing the inverse transform in the upper half plane for xi > 0 (the
 * lower for xi < 0), as steady.c does on the Winkler layer,
 *   w(xi) = (4 / (k0 L)) (+-i) sum nw(s_r) / p'(s_r) e^(i s_r xi / L)
 * and alike for psi and the pads' force. Each quotient is taken through the
 * reversed polynomials (numeric/poly.c), so a far root of a slow load (a
 * sleeper's, of size 1 / v) costs no overflow. */
#include "railwave/railwave.h"

#include "model/check.h"

#include "freq/dispersion.h"
#include "numeric/poly.h"
#include "solve/steady_local.h"

#include <complex.h>
#include <math.h>

/* I is a float complex; J keeps every product in double. */
#define J ((double complex)I)

/* A root this close to the real axis (relative to its size) is taken as
 * real, and placed by the limit of vanishing damping. */
#define REAL_ROOT 1e-8
/* Roots closer than this (relative) are not separated. */
#define SEPARATION 1e-7

/* Which half plane a root belongs to. A small dashpot c on the rail adds
 * i omega c = -i c v kappa to D = (k0 / 4) p / nw, which moves a root by
 * i c v kappa nw / p' (times a positive factor): upward when
 * Re(s nw(s) / p'(s)) > 0. An undamped track's real roots go there, as its
 * waves would with the least damping (behind the load the slower ones). */
static bool upper(const rw_moving *md, const rw_poly *dp, double complex s)
{
	if (fabs(cimag(s)) > REAL_ROOT * cabs(s))
		return cimag(s) > 0.0;
	return creal(s * rw_poly_quotient(&md->nw, dp, s)) > 0.0;
}

/* s times a */
static rw_poly times_s(const rw_poly *a)
{
	rw_poly s = rw_poly_linear(0.0, 1.0);
	return rw_poly_mul(&s, a);
}

rw_status rw_steady_init_local(rw_steady *st, const rw_local *l, const rw_beam *beam,
                               double speed)
{
	if (rw_need_nonnegative(speed, "speed, m/s"))
		return RW_ERR_RANGE;
	if (l->discrete)
		return rw_range("sleepers discrete at %g m: a discrete track has no steady state "
		                "in the moving frame (the exact solver needs smeared sleepers)",
		                l->spacing);
	rw_status status = rw_local_viscous(l, "the moving-load steady state");
	if (status)
		return status;
	const double limit = rw_local_wave_speed_limit(l);
	if (!(speed < limit))
		return rw_range("speed %g m/s: a Timoshenko rail's steady state needs a speed below "
		                "its shear and bar wave speeds, %g m/s",
		                speed, limit);
	const double vcr = rw_local_critical_speed(l);
	const bool undamped = rw_local_undamped(l);
	if (undamped && speed >= vcr)
		return RW_ERR_UNDAMPED_CRITICAL;

	rw_moving md;
	rw_moving_dispersion(l, speed, &md);
	md.p.n = rw_poly_degree(&md.p); /* at v = 0 the speed's terms are exactly 0 */
	const int n = md.p.n;
	double complex r[RW_POLY_MAX_DEGREE];
	if (n > RW_STEADY_MAX_ROOTS || rw_poly_roots(&md.p, r) != RW_OK)
		return RW_ERR_ROOTS;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < i; j++)
			if (!(cabs(r[i] - r[j]) > SEPARATION * fmax(1.0, fmax(cabs(r[i]), cabs(r[j])))))
				return undamped ? RW_ERR_UNDAMPED_CRITICAL : RW_ERR_ROOTS;
	const rw_poly dp = rw_poly_derivative(&md.p);
	const rw_poly spsi = times_s(&md.npsi);

	st->beam = *beam;
	st->speed = speed;
	st->length = md.length;
	st->roots = n;
	st->structured = true;
	st->timoshenko = l->timoshenko;
	st->layered = l->layered;
	st->critical_speed = vcr;
	const double inv_l = 1.0 / md.length;
	const double scale = 4.0 / (md.modulus * md.length);
	/* upper half plane first */
	int k = 0;
	for (int pass = 0; pass < 2; pass++) {
		for (int i = 0; i < n; i++) {
			const bool up = upper(&md, &dp, r[i]);
			if (up != (pass == 0))
				continue;
			const double complex side = up ? J : -J;
			const double complex s = r[i];
			const double complex cw = side * scale * rw_poly_quotient(&md.nw, &dp, s);
			const double complex cpsi =
			    side * scale * J * inv_l * rw_poly_quotient(&spsi, &dp, s);
			const double complex cq = side * 4.0 * inv_l * rw_poly_quotient(&md.nq, &dp, s);
			if (!isfinite(creal(cw)) || !isfinite(cimag(cw)))
				return RW_ERR_ROOTS;
			st->root_re[k] = creal(s);
			st->root_im[k] = cimag(s);
			st->res_re[k] = creal(cw);
			st->res_im[k] = cimag(cw);
			st->psi_re[k] = creal(cpsi);
			st->psi_im[k] = cimag(cpsi);
			st->reaction_re[k] = creal(cq);
			st->reaction_im[k] = cimag(cq);
			k++;
		}
		if (pass == 0)
			st->up = k;
	}
	return RW_OK;
}

rw_status rw_steady_init_track(rw_steady *st, const rw_track *track, double speed)
{
	if (!rw_track_is_uniform(track))
		return RW_ERR_NOT_UNIFORM;
	const rw_track_def *d = &track->def;
	const rw_beam beam = rw_track_beam_at(track, 0.0);
	if (d->rail_model == RW_RAIL_EULER_BERNOULLI && !d->layers.enabled && d->pasternak == 0.0)
		return rw_steady_init(st, &beam, speed);
	rw_local l;
	rw_local_at(track, 0.0, &l);
	return rw_steady_init_local(st, &l, &beam, speed);
}

/* Adds the response at distance d (m, ahead positive) to one load. */
static void add_load(const rw_steady *st, double d, double load, double acc[8])
{
	const double inv_l = 1.0 / st->length;
	const int from = d >= 0.0 ? 0 : st->up, to = d >= 0.0 ? st->up : st->roots;
	for (int i = from; i < to; i++) {
		const double complex s = (st->root_re[i] + J * st->root_im[i]) * inv_l;
		const double complex e = cexp(J * s * d) * load, is = J * s;
		double complex t = e * (st->res_re[i] + J * st->res_im[i]);
		for (int k = 0; k < 4; k++, t *= is)
			acc[k] += creal(t);
		if (st->timoshenko) {
			t = e * (st->psi_re[i] + J * st->psi_im[i]);
			for (int k = 4; k < 7; k++, t *= is)
				acc[k] += creal(t);
		}
		if (st->layered)
			acc[7] += creal(e * (st->reaction_re[i] + J * st->reaction_im[i]));
	}
}

void rw_steady_eval_structured(const rw_steady *st, const rw_loads *v, double xi, rw_point *out)
{
	double acc[8] = {0.0};
	for (int j = 0; j < v->wheel_count; j++)
		add_load(st, xi - v->wheels[j].offset, v->wheels[j].load, acc);
	out->w = acc[0];
	out->dw = acc[1];
	out->d2w = acc[2];
	out->d3w = acc[3];
	if (st->timoshenko) {
		out->rotation = acc[4];
		out->curvature = acc[5];
		out->dcurvature = acc[6];
	} else {
		out->rotation = acc[1];
		out->curvature = acc[2];
		out->dcurvature = acc[3];
	}
	out->reaction = acc[7];
	out->modulus = st->beam.modulus;
}

/* The envelope of one side's terms at distance d (m), minus ratio w0:
 * sum |c_i| e^(-|Im kappa_i| d) bounds |w(d)| per unit load. */
static double envelope(const rw_steady *st, int from, int to, double d, double level)
{
	double e = 0.0;
	for (int i = from; i < to; i++)
		e += hypot(st->res_re[i], st->res_im[i]) * exp(-fabs(st->root_im[i]) / st->length * d);
	return e - level;
}

/* Where a side's envelope falls to level, by bisection (it falls
 * monotonically); infinite when an undamped wave alone stays above it. */
static double reach(const rw_steady *st, int from, int to, double level)
{
	double hi = 0.0;
	const int n = to - from;
	for (int i = from; i < to; i++) {
		const double c = hypot(st->res_re[i], st->res_im[i]);
		if (!(c * n > level))
			continue;
		const double decay = fabs(st->root_im[i]) / st->length;
		if (!(decay > 0.0))
			return HUGE_VAL;
		hi = fmax(hi, log(c * n / level) / decay); /* each term below level / n */
	}
	double lo = 0.0;
	if (envelope(st, from, to, lo, level) <= 0.0)
		return 0.0;
	for (int it = 0; it < 100 && hi - lo > 1e-9 * hi; it++) {
		const double mid = 0.5 * (lo + hi);
		if (envelope(st, from, to, mid, level) > 0.0)
			lo = mid;
		else
			hi = mid;
	}
	return hi;
}

void rw_steady_decay_structured(const rw_steady *st, double ratio, double *ahead, double *behind)
{
	/* w at the load per unit load, the reference the ratio is of */
	double w0 = 0.0, total = 0.0;
	for (int i = 0; i < st->roots; i++) {
		if (i < st->up)
			w0 += st->res_re[i];
		total += hypot(st->res_re[i], st->res_im[i]);
	}
	const double level = ratio * (fabs(w0) > 0.0 ? fabs(w0) : total);
	*ahead = reach(st, 0, st->up, level);
	*behind = reach(st, st->up, st->roots, level);
}
