/* The exact steady state of a uniform beam on a viscoelastic foundation under
 * loads moving at constant speed. In the moving frame xi = x - v t,
 *   EI w'''' + m v^2 w'' - c v w' + k w = P delta(xi),
 * whose Fourier transform gives D(kappa) = EI kappa^4 - m v^2 kappa^2
 * - i c v kappa + k. In units of L = (4EI/k)^(1/4), with s = kappa L,
 *   D = (k/4) Q(s),  Q(s) = s^4 - 4 a^2 s^2 - 8 i a z s + 4,
 * a = v / v_cr and z = c / c_cr. Closing the inverse transform in the upper
 * half plane for xi > 0 and the lower one for xi < 0 gives
 *   w(xi) = (4 P / (k L)) * (+-i) * sum e^(i s_r xi/L) / Q'(s_r). */
#include "railwave/railwave.h"

#include "model/check.h"

#include <assert.h>
#include <complex.h>
#include <math.h>

/* I is a float complex; J keeps every product in double. */
#define J ((double complex)I)

#define STEADY_REACH 2000.0 /* m */

/* Durand-Kerner on the monic quartic z^4 + c[3] z^3 + ... + c[0], then Newton
 * polishing. Degree four and roots of order one (in units of L) keep it well
 * conditioned; the iteration converges from any non-symmetric start. */
static void quartic_roots(const double complex c[4], double complex z[4])
{
	double radius = 1.0;
	for (int i = 0; i < 4; i++)
		radius = fmax(radius, 1.0 + cabs(c[i]));
	const double complex seed = 0.4 + 0.9 * J;
	double complex p = 1.0;
	for (int i = 0; i < 4; i++) {
		z[i] = radius * p / cabs(p) * (1.0 - 0.1 * i);
		p *= seed;
	}
	for (int it = 0; it < 2000; it++) {
		double change = 0.0;
		for (int i = 0; i < 4; i++) {
			double complex num =
			    (((z[i] + c[3]) * z[i] + c[2]) * z[i] + c[1]) * z[i] + c[0];
			double complex den = 1.0;
			for (int j = 0; j < 4; j++)
				if (j != i)
					den *= z[i] - z[j];
			double complex dz = num / den;
			z[i] -= dz;
			change = fmax(change, cabs(dz) / fmax(1.0, cabs(z[i])));
		}
		if (change < 1e-15)
			break;
	}
	for (int i = 0; i < 4; i++) {
		for (int it = 0; it < 3; it++) {
			double complex q =
			    (((z[i] + c[3]) * z[i] + c[2]) * z[i] + c[1]) * z[i] + c[0];
			double complex dq =
			    ((4.0 * z[i] + 3.0 * c[3]) * z[i] + 2.0 * c[2]) * z[i] + c[1];
			if (cabs(dq) == 0.0)
				break;
			z[i] -= q / dq;
		}
	}
}

rw_status rw_steady_init(rw_steady *st, const rw_beam *beam, double speed)
{
	if (rw_beam_check(beam) != RW_OK || rw_need_nonnegative(speed, "speed, m/s"))
		return RW_ERR_RANGE;
	const double vcr = rw_beam_critical_speed(beam);
	const double a = speed / vcr;
	const double z = beam->damping / rw_beam_critical_damping(beam);
	if (z == 0.0 && a >= 1.0)
		return RW_ERR_UNDAMPED_CRITICAL;
	st->beam = *beam;
	st->speed = speed;
	st->length = rw_beam_char_length(beam);

	const double complex c[4] = {4.0, -8.0 * J * a * z, -4.0 * a * a, 0.0};
	double complex r[4];
	quartic_roots(c, r);
	/* Order: upper half plane first. Damping or a sub-critical speed keeps
	 * the roots off the real axis, two on each side. */
	double complex up[4], down[4];
	int nu = 0, nd = 0;
	for (int i = 0; i < 4; i++) {
		if (cimag(r[i]) > 0.0)
			up[nu++] = r[i];
		else
			down[nd++] = r[i];
	}
	if (nu != 2 || nd != 2) /* roots on the real axis: only without damping */
		return z == 0.0 ? RW_ERR_UNDAMPED_CRITICAL : RW_ERR_ROOTS;
	const double scale = 4.0 / (beam->modulus * st->length);
	for (int i = 0; i < 4; i++) {
		double complex s = i < 2 ? up[i] : down[i - 2];
		double complex dq = 4.0 * s * s * s - 8.0 * a * a * s - 8.0 * J * a * z;
		double complex res = (i < 2 ? J : -J) * scale / dq;
		st->root_re[i] = creal(s);
		st->root_im[i] = cimag(s);
		st->res_re[i] = creal(res);
		st->res_im[i] = cimag(res);
	}
	return RW_OK;
}

/* Adds the response at distance d (m, ahead positive) to one load P. */
static void add_load(const rw_steady *st, double d, double load, double out[4])
{
	const double inv_l = 1.0 / st->length;
	const int first = d >= 0.0 ? 0 : 2;
	for (int i = first; i < first + 2; i++) {
		double complex s = (st->root_re[i] + J * st->root_im[i]) * inv_l; /* 1/m */
		double complex e = cexp(J * s * d) * (st->res_re[i] + J * st->res_im[i]) * load;
		double complex is = J * s;
		out[0] += creal(e);
		e *= is;
		out[1] += creal(e);
		e *= is;
		out[2] += creal(e);
		e *= is;
		out[3] += creal(e);
	}
}

void rw_steady_eval(const rw_steady *st, const rw_loads *v, double xi, rw_point *out)
{
	double acc[4] = {0.0, 0.0, 0.0, 0.0};
	for (int j = 0; j < v->wheel_count; j++)
		add_load(st, xi - v->wheels[j].offset, v->wheels[j].load, acc);
	out->w = acc[0];
	out->dw = acc[1];
	out->d2w = acc[2];
	out->d3w = acc[3];
	out->modulus = st->beam.modulus;
}

void rw_steady_decay(const rw_steady *st, double ratio, double *ahead, double *behind)
{
	double ia = fmin(st->root_im[0], st->root_im[1]);
	double ib = fmin(-st->root_im[2], -st->root_im[3]);
	double n = log(1.0 / ratio);
	*ahead = n * st->length / ia;
	*behind = n * st->length / ib;
}

void rw_steady_field(const void *ctx, double xi, rw_point *out)
{
	const rw_steady_view *view = ctx;
	rw_steady_eval(view->steady, view->vehicle, xi, out);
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
	for (int i = 0; i < 4; i++)
		smax = fmax(smax, hypot(st->root_re[i], st->root_im[i]));
	const double sample = fmax(st->length / (16.0 * smax), (ahead + behind) / 2e5);
	rw_steady_view view = {st, v};
	return rw_metrics_compute(rw_steady_field, &view, track, v, &st->beam, st->speed,
	                          -rw_loads_length(v) - behind, ahead, sample, out);
}
