/* The exact steady state of a uniform beam on a viscoelastic foundation under
 * loads moving at constant speed. In the moving frame xi = x - v t,
 *   EI w'''' + m v^2 w'' - c v w' + k w = P delta(xi),
 * whose Fourier transform gives D(kappa) = EI kappa^4 - m v^2 kappa^2
 * - i c v kappa + k. In units of L = (4EI/k)^(1/4), with s = kappa L,
 *   D = (k/4) Q(s),  Q(s) = s^4 - 4 a^2 s^2 - 8 i a z s + 4,
 * a = v / v_cr and z = c / c_cr. Closing the inverse transform in the upper
 * half plane for xi > 0 and the lower one for xi < 0 gives
 *   w(xi) = (4 P / (k L)) * (+-i) * sum e^(i s_r xi/L) / Q'(s_r).
 *
 * Any other smeared track (a Timoshenko rail, the rail seat's layers, a
 * Pasternak layer) goes the same way through the roots of its dispersion
 * polynomial (freq/dispersion.h), of degree up to 8: `structured` below. */
#include "railwave/railwave.h"

#include "model/check.h"

#include "freq/dispersion.h"
#include "numeric/poly.h"
#include "solve/steady_local.h"

#include "vehicle/contact.h"
#include "vehicle/multibody.h"
#include "vehicle/statics.h"

#include <assert.h>
#include <complex.h>
#include <math.h>
#include <stdlib.h>

/* I is a float complex; J keeps every product in double. */
#define J ((double complex)I)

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
	st->roots = 4;
	st->up = 2;
	st->structured = st->timoshenko = st->layered = false;
	st->critical_speed = vcr;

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
	if (st->structured) {
		rw_steady_eval_structured(st, v, xi, out);
		return;
	}
	double acc[4] = {0.0, 0.0, 0.0, 0.0};
	for (int j = 0; j < v->wheel_count; j++)
		add_load(st, xi - v->wheels[j].offset, v->wheels[j].load, acc);
	out->w = acc[0];
	out->dw = acc[1];
	out->d2w = acc[2];
	out->d3w = acc[3];
	out->rotation = acc[1]; /* Euler-Bernoulli: psi = w' */
	out->curvature = acc[2];
	out->dcurvature = acc[3];
	out->reaction = 0.0;
	out->modulus = st->beam.modulus;
}

void rw_steady_decay(const rw_steady *st, double ratio, double *ahead, double *behind)
{
	if (st->structured) {
		rw_steady_decay_structured(st, ratio, ahead, behind);
		return;
	}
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

/* The rail's steady compliance at the wheels, moving together, and the
 * vehicle's equilibrium on it (vehicle/statics.c). */
rw_status rw_steady_vehicle_loads(const rw_steady *steady, const rw_vehicle_def *def,
                                  rw_contact_law contact, rw_loads *out)
{
	rw_vehicle *v;
	rw_status st = rw_vehicle_create(&v, def);
	if (st != RW_OK)
		return st;
	const int nw = v->wheels;
	double s[RW_MAX_WHEELS * RW_MAX_WHEELS], free_[RW_MAX_WHEELS], f[RW_MAX_WHEELS];
	rw_contact law[RW_MAX_WHEELS];
	double *z = rw_alloc_zero((size_t)v->n, sizeof *z);
	if (!z) {
		rw_vehicle_destroy(v);
		return RW_ERR_NOMEM;
	}
	/* the steady rail's compliance: wheel j's deflection under a unit load
	 * at wheel k, all moving together */
	for (int k = 0; k < nw; k++) {
		f[k] = v->static_load[k];
		rw_loads unit;
		rw_wheel w = {v->wheel_offset[k], 1.0};
		rw_loads_from_wheels(&unit, "unit", &w, 1);
		unit.wheels[0].offset = v->wheel_offset[k]; /* not moved to 0 */
		for (int j = 0; j < nw; j++) {
			rw_point p;
			rw_steady_eval(steady, &unit, v->wheel_offset[j], &p);
			s[j * nw + k] = p.w;
		}
		free_[k] = 0.0;
		law[k] = rw_contact_make(contact, v->hertz, v->static_load[k]);
	}
	st = rw_vehicle_equilibrium(v, law, s, free_, z, f);
	if (st == RW_OK) {
		rw_wheel w[RW_MAX_WHEELS];
		for (int j = 0; j < nw; j++)
			w[j] = (rw_wheel){v->wheel_offset[j], f[j]};
		st = rw_loads_from_wheels(out, def->name, w, nw);
	}
	rw_free(z);
	rw_vehicle_destroy(v);
	return st;
}
