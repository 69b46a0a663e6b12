/* The support's law on the rail's window: the laws, their remainder over
 * the linear foundation, and its consistent nodal forces and tangent by
 * Gauss quadrature (see support_law.h). */
#include "beam/support_law.h"

#include "beam/window.h"
#include "numeric/band.h"
#include "numeric/element.h"

#include <math.h>
#include <string.h>

/* The points of numeric/element.c's rw_element_integrate, which integrates
 * k(x) into the window's matrices. On the same pieces they integrate
 * k(x) w N_a exactly where k is linear, as the matrices do, so that a
 * hardening rail that only lifts (q = k0 w) is exactly the linear
 * foundation k0. */
static const double gauss_x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                  0.8611363115940526};
static const double gauss_w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                  0.3478548451374538};

/* The tensionless corner's half width as a share of w_g. */
#define CORNER 0.05

/* The friction's damping moved into the step matrix, as a share of its
 * tangent at rest F / vref: half of it puts the remainder's tangent in
 * [-c_f, c_f] instead of [0, 2 c_f], which halves the contraction factor
 * of the step's iteration (solve/README.md). */
#define SHIFT_SHARE 0.5

rw_support_model rw_support_model_of(const rw_track_def *d)
{
	rw_support_model m = {
	    .law = d->support.law,
	    .k0 = d->support.k0,
	    .w0 = d->support.w0,
	    .friction = d->support.friction,
	    .weight = (d->rail.mass + d->added_mass) * RW_GRAVITY,
	    .shift = SHIFT_SHARE * d->support.friction / RW_SUPPORT_VREF,
	};
	return m;
}

bool rw_support_is_linear(const rw_support_model *m)
{
	return m->law == RW_SUPPORT_LINEAR && m->friction == 0.0;
}

/* tanh, with the cheap ends that cover most of a window: exactly +-1 in
 * double beyond |x| = 19.1 (1 - tanh x < 2^-54 there), and its series for
 * |x| < 1e-3, whose first term left out, 17 x^7 / 315, is below 1e-19 |x|:
 * the far field creeps far slower than the reference velocity. */
static inline double smooth_sign(double x)
{
	const double a = fabs(x);
	if (a >= 19.1)
		return x > 0.0 ? 1.0 : -1.0;
	if (a < 1e-3) {
		const double x2 = x * x;
		return x * (1.0 - x2 * (1.0 / 3.0 - x2 * (2.0 / 15.0)));
	}
	return tanh(x);
}

static inline double remainder_at(const rw_support_model *m, double k, double w, double wdot,
                                  double *dr)
{
	double r = 0.0, d = 0.0;
	if (m->law == RW_SUPPORT_TENSIONLESS) {
		/* in terms of the linear reaction k w: the corner is at -m g */
		const double kw = k * w, hi = -(1.0 - CORNER) * m->weight;
		if (kw < hi) {
			const double lo = -(1.0 + CORNER) * m->weight;
			if (kw <= lo) {
				r = -m->weight - kw;
				d = -k;
			} else {
				const double t = kw - lo, width = 2.0 * CORNER * m->weight;
				r = -m->weight + t * t / (2.0 * width) - kw;
				d = k * (t / width - 1.0);
			}
		}
	} else if (m->law == RW_SUPPORT_HARDENING) {
		const double soft = k - m->k0;
		if (w <= 0.0) {
			r = -soft * w;
			d = -soft;
		} else if (w >= m->w0) {
			r = -0.5 * soft * m->w0;
		} else {
			const double s = w / m->w0;
			r = soft * (m->w0 * s * s * s * (1.0 - 0.5 * s) - w);
			d = soft * (s * s * (3.0 - 2.0 * s) - 1.0);
		}
	}
	if (m->friction > 0.0)
		r += m->friction * smooth_sign(wdot / RW_SUPPORT_VREF) - m->shift * wdot;
	if (dr)
		*dr = d;
	return r;
}

double rw_support_pressure(const rw_support *s, double weight, double k, double w)
{
	if (s->law == RW_SUPPORT_LINEAR)
		return k * w;
	const rw_support_model m = {
	    .law = s->law, .k0 = s->k0, .w0 = s->w0, .friction = 0.0, .weight = weight};
	return k * w + remainder_at(&m, k, w, 0.0, NULL);
}

/* The local coordinates of the Gauss points of a whole element. */
static double plain_s(int g) { return 0.5 + 0.5 * gauss_x[g]; }

void rw_support_quad_make(const rw_track *track, const rw_rail_ops *rail, double xa, double h,
                          rw_support_quad *q)
{
	double br[RW_ELEMENT_MAX_BREAKS];
	int nb = rw_track_breaks(track, xa, xa + h, br, RW_ELEMENT_MAX_BREAKS);
	if (nb > RW_SUPPORT_MAX_PIECES - 1)
		nb = RW_SUPPORT_MAX_PIECES - 1;
	double cut[RW_SUPPORT_MAX_PIECES + 1];
	int nc = 0;
	cut[nc++] = xa;
	for (int i = 0; i < nb; i++)
		if (br[i] > cut[nc - 1] && br[i] < xa + h)
			cut[nc++] = br[i];
	cut[nc++] = xa + h;
	q->pieces = nc - 1;
	q->kmax = 0.0;
	for (int p = 0; p < q->pieces; p++) {
		const double a = cut[p], b = cut[p + 1];
		for (int g = 0; g < 4; g++) {
			const int i = 4 * p + g;
			q->s[i] = q->pieces == 1
			              ? plain_s(g)
			              : (0.5 * (a + b) + 0.5 * (b - a) * gauss_x[g] - xa) / h;
			q->wt[i] = 0.5 * (b - a) * gauss_w[g];
			q->k[i] = rw_track_modulus_at(track, xa + q->s[i] * h);
			q->kmax = fmax(q->kmax, q->k[i]);
			rail->shape(&track->def, q->s[i], h, q->n[i]);
		}
	}
}

/* The rail's shapes at the Gauss points of a whole element, which almost
 * every element is: taken once a sweep over the window, where the ring's
 * points of one element (q->n) would be one more stream to read. */
typedef struct plain_shapes {
	double n[4][4];
} plain_shapes;

static plain_shapes plain_shapes_of(const rw_window *w)
{
	plain_shapes t;
	for (int g = 0; g < 4; g++)
		rw_window_shape(w, plain_s(g), t.n[g]);
	return t;
}

/* The shapes at piece p's points. */
static const double (*piece_shapes(const rw_support_quad *q, int p, const plain_shapes *plain))[4]
{
	return q->pieces == 1 ? plain->n : (const double(*)[4])q->n[4 * p];
}

/* True when the remainder is zero at every point of the element, known
 * from its nodal values alone: a field and rate exactly zero, or a
 * tensionless rail (without friction) that cannot be lifted anywhere on
 * the element (a Hermite cubic stays within 4/27 h |w'| of its end
 * values' range). */
static bool element_is_quiet(const rw_support_model *m, const rw_support_quad *q, double h,
                             const double *ue, const double *ve)
{
	if (m->law == RW_SUPPORT_TENSIONLESS && m->friction == 0.0) {
		const double lowest =
		    fmin(ue[0], ue[2]) - 4.0 / 27.0 * h * (fabs(ue[1]) + fabs(ue[3]));
		return q->kmax * lowest >= -(1.0 - CORNER) * m->weight;
	}
	bool zero = ue[0] == 0.0 && ue[1] == 0.0 && ue[2] == 0.0 && ue[3] == 0.0;
	if (ve)
		zero = zero && ve[0] == 0.0 && ve[1] == 0.0 && ve[2] == 0.0 && ve[3] == 0.0;
	return zero;
}

/* Adds the forces of piece p, whose points' shapes are n. */
static inline void piece_forces(const rw_support_model *m, const rw_support_quad *q, int p,
                                const double (*n)[4], const double *ue, const double *ve,
                                double out[4])
{
	double r[4];
	for (int g = 0; g < 4; g++) {
		const double *ng = n[g];
		const double w = ng[0] * ue[0] + ng[1] * ue[1] + ng[2] * ue[2] + ng[3] * ue[3];
		const double wdot =
		    ve ? ng[0] * ve[0] + ng[1] * ve[1] + ng[2] * ve[2] + ng[3] * ve[3] : 0.0;
		r[g] = q->wt[4 * p + g] * remainder_at(m, q->k[4 * p + g], w, wdot, NULL);
	}
	for (int a = 0; a < 4; a++)
		out[a] += r[0] * n[0][a] + r[1] * n[1][a] + r[2] * n[2][a] + r[3] * n[3][a];
}

static void element_forces(const rw_support_model *m, const rw_support_quad *q,
                           const plain_shapes *plain, const double *ue, const double *ve,
                           double out[4])
{
	if (q->pieces == 1) {
		piece_forces(m, q, 0, plain->n, ue, ve, out);
		return;
	}
	for (int p = 0; p < q->pieces; p++)
		piece_forces(m, q, p, (const double(*)[4])q->n[4 * p], ue, ve, out);
}

void rw_support_element_forces(const rw_support_model *m, const rw_window *w, int e,
                               const double *u, const double *v, double out[4])
{
	const rw_support_quad *q = rw_window_quad(w, e);
	const double *ue = u + 2 * e, *ve = v ? v + 2 * e : NULL;
	if (element_is_quiet(m, q, w->h, ue, ve))
		return;
	const plain_shapes plain = plain_shapes_of(w);
	element_forces(m, q, &plain, ue, ve, out);
}

bool rw_support_forces(const rw_support_model *m, const rw_window *w, const double *u,
                       const double *v, double *out)
{
	const int n = w->n;
	const plain_shapes plain = plain_shapes_of(w);
	memset(out, 0, (size_t)n * sizeof *out);
	bool any = false;
	for (int e = 0; e < w->elems; e++) {
		const rw_support_quad *q = rw_window_quad(w, e);
		const double *ue = u + 2 * e, *ve = v ? v + 2 * e : NULL;
		if (element_is_quiet(m, q, w->h, ue, ve))
			continue;
		double f[4] = {0.0, 0.0, 0.0, 0.0};
		element_forces(m, q, &plain, ue, ve, f);
		any = any || f[0] != 0.0 || f[1] != 0.0 || f[2] != 0.0 || f[3] != 0.0;
		for (int a = 0; a < 4; a++)
			out[2 * e + a] += f[a];
	}
	out[n - 2] = out[n - 1] = 0.0; /* the clamped front node */
	return any;
}

void rw_support_add_tangent(const rw_support_model *m, const rw_window *w, const double *u,
                            double *rows)
{
	const double h = w->h;
	const plain_shapes plain = plain_shapes_of(w);
	for (int e = 0; e < w->elems; e++) {
		const rw_support_quad *q = rw_window_quad(w, e);
		const double *ue = u + 2 * e;
		if (element_is_quiet(m, q, h, ue, NULL))
			continue;
		double t[16] = {0.0};
		bool any = false;
		for (int p = 0; p < q->pieces; p++) {
			const double(*n)[4] = piece_shapes(q, p, &plain);
			for (int g = 0; g < 4; g++) {
				const double *ng = n[g];
				const double wp =
				    ng[0] * ue[0] + ng[1] * ue[1] + ng[2] * ue[2] + ng[3] * ue[3];
				double d;
				remainder_at(m, q->k[4 * p + g], wp, 0.0, &d);
				if (d == 0.0)
					continue;
				any = true;
				const double c = q->wt[4 * p + g] * d;
				for (int a = 0; a < 4; a++)
					for (int b = 0; b < 4; b++)
						t[4 * a + b] += c * ng[a] * ng[b];
			}
		}
		if (any)
			rw_band_add_element(rows, 2 * e, t, 1.0);
	}
}
