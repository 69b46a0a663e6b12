/* The Hermite cubic beam element: shape functions, element matrices,
 * quadrature of a varying density, and the part of the exact solution inside
 * an element that carries a point load. */
#include "numeric/element.h"

#include <stdbool.h>
#include <string.h>

static const double gauss_x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                  0.8611363115940526};
static const double gauss_w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                  0.3478548451374538};

/* Hermite shape functions and their x-derivatives at s in [0, 1]. */
void rw_element_shape(double s, double h, double n[4])
{
	double s2 = s * s, s3 = s2 * s;
	n[0] = 1.0 - 3.0 * s2 + 2.0 * s3;
	n[1] = h * (s - 2.0 * s2 + s3);
	n[2] = 3.0 * s2 - 2.0 * s3;
	n[3] = h * (s3 - s2);
}

void rw_element_derivs(double s, double h, double d1[4], double d2[4], double d3[4])
{
	double s2 = s * s;
	d1[0] = (6.0 * s2 - 6.0 * s) / h;
	d1[1] = 1.0 - 4.0 * s + 3.0 * s2;
	d1[2] = (6.0 * s - 6.0 * s2) / h;
	d1[3] = 3.0 * s2 - 2.0 * s;
	d2[0] = (12.0 * s - 6.0) / (h * h);
	d2[1] = (6.0 * s - 4.0) / h;
	d2[2] = (6.0 - 12.0 * s) / (h * h);
	d2[3] = (6.0 * s - 2.0) / h;
	d3[0] = 12.0 / (h * h * h);
	d3[1] = 6.0 / (h * h);
	d3[2] = -12.0 / (h * h * h);
	d3[3] = 6.0 / (h * h);
}

void rw_element_eval(const double q[4], double s, double h, double out[4])
{
	double n[4], d1[4], d2[4], d3[4];
	rw_element_shape(s, h, n);
	rw_element_derivs(s, h, d1, d2, d3);
	out[0] = out[1] = out[2] = out[3] = 0.0;
	for (int a = 0; a < 4; a++) {
		out[0] += n[a] * q[a];
		out[1] += d1[a] * q[a];
		out[2] += d2[a] * q[a];
		out[3] += d3[a] * q[a];
	}
}

void rw_element_bending(double ei, double h, double e[16])
{
	const double c = ei / (h * h * h), h2 = h * h;
	const double k[4][4] = {{12, 6 * h, -12, 6 * h},
	                        {6 * h, 4 * h2, -6 * h, 2 * h2},
	                        {-12, -6 * h, 12, -6 * h},
	                        {6 * h, 2 * h2, -6 * h, 4 * h2}};
	for (int a = 0; a < 4; a++)
		for (int b = 0; b < 4; b++)
			e[4 * a + b] = c * k[a][b];
}

void rw_element_mass(double m, double h, double e[16])
{
	const double c = m * h / 420.0, h2 = h * h;
	const double k[4][4] = {{156, 22 * h, 54, -13 * h},
	                        {22 * h, 4 * h2, 13 * h, -3 * h2},
	                        {54, 13 * h, 156, -22 * h},
	                        {-13 * h, -3 * h2, -22 * h, 4 * h2}};
	for (int a = 0; a < 4; a++)
		for (int b = 0; b < 4; b++)
			e[4 * a + b] = c * k[a][b];
}

/* integral of g(x) N_a N_b over [xa, xa + h], split at the breaks of g. */
void rw_element_integrate(rw_density_fn g, const void *ctx, rw_shape_fn shape,
                          const void *shape_ctx, const double *breaks, int nbreaks, double xa,
                          double h, double e[16])
{
	memset(e, 0, 16 * sizeof(double));
	double cut[RW_ELEMENT_MAX_BREAKS + 2];
	int nc = 0;
	cut[nc++] = xa;
	for (int i = 0; i < nbreaks && nc < RW_ELEMENT_MAX_BREAKS + 1; i++)
		cut[nc++] = breaks[i];
	cut[nc++] = xa + h;
	for (int p = 0; p + 1 < nc; p++) {
		double a = cut[p], b = cut[p + 1];
		if (!(b > a))
			continue;
		for (int q = 0; q < 4; q++) {
			double x = 0.5 * (a + b) + 0.5 * (b - a) * gauss_x[q];
			double wq = 0.5 * (b - a) * gauss_w[q] * g(ctx, x);
			double n[4];
			shape(shape_ctx, (x - xa) / h, h, n);
			for (int i = 0; i < 4; i++)
				for (int j = 0; j < 4; j++)
					e[4 * i + j] += wq * n[i] * n[j];
		}
	}
}

/* Adds the deflection of a clamped-clamped element of length h under a point
 * load P at a from its left end, at x from that end: the part of the exact
 * solution inside an element that its cubic cannot hold. With it the moment
 * under a wheel keeps its cusp instead of being smoothed over an element. */
void rw_element_clamped_load(double ei, double h, double a, double p, double x, double out[4])
{
	bool left = x <= a;
	double xx = left ? x : h - x;   /* distance from the end on this side */
	double near = left ? a : h - a; /* load's distance from that end */
	double far = h - near;
	double c = p * far * far / (6.0 * ei * h * h * h);
	double A = 3.0 * near * h, B = 3.0 * near + far;
	double sign = left ? 1.0 : -1.0; /* odd derivatives flip with x -> h - x */
	out[0] += c * xx * xx * (A - B * xx);
	out[1] += sign * c * (2.0 * A * xx - 3.0 * B * xx * xx);
	out[2] += c * (2.0 * A - 6.0 * B * xx);
	out[3] += sign * c * (-6.0 * B);
}
