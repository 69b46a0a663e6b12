/* The Timoshenko rail behind the window's rail table (beam/structure.h):
 * shear deformation and rotary inertia, on the interdependent
 * interpolation element (IIE), free of shear locking.
 *
 * With g = EI / (kappa G A) and phi = 12 g / h^2, the element's w is a
 * cubic and its rotation psi a quadratic whose coefficients depend on
 * each other so that together they solve the homogeneous static
 * equations (Q = kappa G A (w' - psi) constant, M = -EI psi' linear)
 * exactly: the stiffness from their energy is the exact one
 * (Przemieniecki's), whatever phi, and tends to the Hermite element's as
 * phi -> 0 (no locking: no constraint w' = psi is enforced on too few
 * modes). The mass is consistent: the integral of m N N + rho I P P
 * (N the shapes of w, P of psi; rho I = m_rail I / A,
 * rw_track_timoshenko), by 4-point Gauss-Legendre, exact for these
 * polynomials. Inside an element gamma = w' - psi is constant, so w'' =
 * psi' there. */
#include "beam/structure.h"

#include "numeric/element.h"

#include <string.h>

static const double gauss_x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                  0.8611363115940526};
static const double gauss_w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                  0.3478548451374538};

/* EI / kappa G A, m^2: the length scale of the shear. */
static double shear_length2(const rw_track_def *d)
{
	double kga, rhoi;
	rw_track_timoshenko(d, &kga, &rhoi);
	return d->rail.ei / kga;
}

/* The shapes of w (n) and of psi (p), and their s-derivatives up to the
 * third (w) and second (psi), of an element of length h with phi; written
 * over 1 + phi so that they are exactly 0 or 1 at the nodes. */
typedef struct iie_shapes {
	double n[4][4]; /* n[order][a] */
	double p[3][4];
} iie_shapes;

static void iie(double phi, double s, double h, iie_shapes *o)
{
	const double den = 1.0 + phi, s2 = s * s, s3 = s2 * s, hp = 0.5 * phi;
	const double r = 1.0 / den, rh = h / den, rinvh = 1.0 / (h * den);
	o->n[0][0] = (1.0 - 3.0 * s2 + 2.0 * s3 + phi * (1.0 - s)) / den;
	o->n[0][1] = h * (s - 2.0 * s2 + s3 + hp * (s - s2)) / den;
	o->n[0][2] = (3.0 * s2 - 2.0 * s3 + phi * s) / den;
	o->n[0][3] = h * (s3 - s2 - hp * (s - s2)) / den;
	o->n[1][0] = r * (-6.0 * s + 6.0 * s2 - phi);
	o->n[1][1] = rh * (1.0 - 4.0 * s + 3.0 * s2 + hp * (1.0 - 2.0 * s));
	o->n[1][2] = r * (6.0 * s - 6.0 * s2 + phi);
	o->n[1][3] = rh * (-2.0 * s + 3.0 * s2 - hp * (1.0 - 2.0 * s));
	o->n[2][0] = r * (-6.0 + 12.0 * s);
	o->n[2][1] = rh * (-4.0 + 6.0 * s - phi);
	o->n[2][2] = r * (6.0 - 12.0 * s);
	o->n[2][3] = rh * (-2.0 + 6.0 * s + phi);
	o->n[3][0] = 12.0 * r;
	o->n[3][1] = 6.0 * rh;
	o->n[3][2] = -12.0 * r;
	o->n[3][3] = 6.0 * rh;
	o->p[0][0] = 6.0 * (s2 - s) * rinvh;
	o->p[0][1] = (1.0 - 4.0 * s + 3.0 * s2 + phi * (1.0 - s)) / den;
	o->p[0][2] = 6.0 * (s - s2) * rinvh;
	o->p[0][3] = (-2.0 * s + 3.0 * s2 + phi * s) / den;
	o->p[1][0] = 6.0 * (2.0 * s - 1.0) * rinvh;
	o->p[1][1] = r * (-4.0 + 6.0 * s - phi);
	o->p[1][2] = 6.0 * (1.0 - 2.0 * s) * rinvh;
	o->p[1][3] = r * (-2.0 + 6.0 * s + phi);
	o->p[2][0] = 12.0 * rinvh;
	o->p[2][1] = 6.0 * r;
	o->p[2][2] = -12.0 * rinvh;
	o->p[2][3] = 6.0 * r;
}

/* The field of degrees of freedom q at s, as eval's out, added into out. */
static void iie_add(double phi, double h, const double q[4], double s, double out[RW_EVAL_COUNT])
{
	iie_shapes o;
	iie(phi, s, h, &o);
	double dx = 1.0; /* (d/dx)^order = (1/h)^order (d/ds)^order */
	for (int k = 0; k < 4; k++) {
		double v = 0.0;
		for (int a = 0; a < 4; a++)
			v += o.n[k][a] * q[a];
		out[RW_EVAL_W + k] += v * dx;
		if (k < 3) {
			double t = 0.0;
			for (int a = 0; a < 4; a++)
				t += o.p[k][a] * q[a];
			out[RW_EVAL_PSI + k] += t * dx;
		}
		dx /= h;
	}
}

static double phi_of(const rw_track_def *d, double h) { return 12.0 * shear_length2(d) / (h * h); }

/* Przemieniecki's exact stiffness of a Timoshenko element of length h:
 * EI / (h (h^2 + 12 g)) times the Hermite pattern with (4 + phi) h^2 and
 * (2 - phi) h^2 on the rotations. */
static void stiffness(double ei, double g, double h, double k[16])
{
	const double c = ei / (h * (h * h + 12.0 * g)), h2 = h * h;
	const double e[4][4] = {{12, 6 * h, -12, 6 * h},
	                        {6 * h, 4 * h2 + 12 * g, -6 * h, 2 * h2 - 12 * g},
	                        {-12, -6 * h, 12, -6 * h},
	                        {6 * h, 2 * h2 - 12 * g, -6 * h, 4 * h2 + 12 * g}};
	for (int a = 0; a < 4; a++)
		for (int b = 0; b < 4; b++)
			k[4 * a + b] = c * e[a][b];
}

static void matrices(const rw_track_def *d, double h, double k[16], double m[16])
{
	double kga, rhoi;
	rw_track_timoshenko(d, &kga, &rhoi);
	const double g = d->rail.ei / kga, phi = 12.0 * g / (h * h);
	stiffness(d->rail.ei, g, h, k);
	const double mass = d->rail.mass + d->added_mass;
	memset(m, 0, 16 * sizeof *m);
	for (int q = 0; q < 4; q++) {
		iie_shapes o;
		iie(phi, 0.5 + 0.5 * gauss_x[q], h, &o);
		const double wq = 0.5 * h * gauss_w[q];
		for (int a = 0; a < 4; a++)
			for (int b = 0; b < 4; b++)
				m[4 * a + b] +=
				    wq * (mass * o.n[0][a] * o.n[0][b] + rhoi * o.p[0][a] * o.p[0][b]);
	}
}

static void w_gram(const rw_track_def *d, double h, double gram[16])
{
	const double phi = phi_of(d, h);
	memset(gram, 0, 16 * sizeof *gram);
	for (int q = 0; q < 4; q++) {
		iie_shapes o;
		iie(phi, 0.5 + 0.5 * gauss_x[q], h, &o);
		const double wq = 0.5 * h * gauss_w[q];
		for (int a = 0; a < 4; a++)
			for (int b = 0; b < 4; b++)
				gram[4 * a + b] += wq * o.n[0][a] * o.n[0][b];
	}
}

static void shape(const void *ctx, double s, double h, double n[4])
{
	const double phi = phi_of(ctx, h), den = 1.0 + phi, hp = 0.5 * phi;
	const double s2 = s * s, s3 = s2 * s;
	n[0] = (1.0 - 3.0 * s2 + 2.0 * s3 + phi * (1.0 - s)) / den;
	n[1] = h * (s - 2.0 * s2 + s3 + hp * (s - s2)) / den;
	n[2] = (3.0 * s2 - 2.0 * s3 + phi * s) / den;
	n[3] = h * (s3 - s2 - hp * (s - s2)) / den;
}

static void eval(const rw_track_def *d, const double q[4], double s, double h,
                 double out[RW_EVAL_COUNT])
{
	memset(out, 0, RW_EVAL_COUNT * sizeof *out);
	iie_add(phi_of(d, h), h, q, s, out);
}

/* A point load p at a inside a clamped element [0, h]: the element cut at
 * a into two, each exact (the IIE solves the unloaded static equations),
 * their common node (w_a, psi_a) solved from its two equations (the left
 * part's right node and the right part's left node of Przemieniecki's
 * stiffness); false for a load at a node, which adds nothing. */
static bool inside_node(const rw_track_def *d, double h, double a, double p, double *wa,
                        double *psia)
{
	const double b = h - a;
	if (!(a > 0.0 && b > 0.0))
		return false;
	const double ei = d->rail.ei, g = shear_length2(d);
	const double c1 = ei / (a * (a * a + 12.0 * g)), c2 = ei / (b * (b * b + 12.0 * g));
	const double k11 = 12.0 * (c1 + c2), k12 = 6.0 * (b * c2 - a * c1);
	const double k22 = c1 * (4.0 * a * a + 12.0 * g) + c2 * (4.0 * b * b + 12.0 * g);
	const double det = k11 * k22 - k12 * k12;
	*wa = p * k22 / det;
	*psia = -p * k12 / det;
	return true;
}

/* The field of the part x lies in. */
static void load_inside(const rw_track_def *d, double h, double a, double p, double x,
                        double out[RW_EVAL_COUNT])
{
	double wa, psia;
	if (!inside_node(d, h, a, p, &wa, &psia))
		return;
	const double g = shear_length2(d), b = h - a;
	if (x <= a) {
		const double q[4] = {0.0, 0.0, wa, psia};
		iie_add(12.0 * g / (a * a), a, q, x / a, out);
	} else {
		const double q[4] = {wa, psia, 0.0, 0.0};
		iie_add(12.0 * g / (b * b), b, q, (x - a) / b, out);
	}
}

/* Its deflection alone: the w shapes of the part x lies in. */
static double deflection_inside(const rw_track_def *d, double h, double a, double p, double x)
{
	double wa, psia, n[4];
	if (!inside_node(d, h, a, p, &wa, &psia))
		return 0.0;
	if (x <= a) {
		shape(d, x / a, a, n);
		return n[2] * wa + n[3] * psia;
	}
	shape(d, (x - a) / (h - a), h - a, n);
	return n[0] * wa + n[1] * psia;
}

const rw_rail_ops rw_timoshenko = {
    .name = "Timoshenko",
    .matrices = matrices,
    .w_gram = w_gram,
    .shape = shape,
    .eval = eval,
    .load_inside = load_inside,
    .deflection_inside = deflection_inside,
};
