/* The Hermite cubic beam element, internal to the core. An element of length
 * h has degrees of freedom (w, w') at each end; matrices are 4 x 4,
 * row-major, in that order. */
#ifndef RW_ELEMENT_H
#define RW_ELEMENT_H

/* Most kinks a track may have inside one element (more are ignored). */
#define RW_ELEMENT_MAX_BREAKS 64

/* Shape functions at s in [0, 1] (x = s h from the left end). */
void rw_element_shape(double s, double h, double n[4]);
/* Their first, second and third derivatives with respect to x. */
void rw_element_derivs(double s, double h, double d1[4], double d2[4], double d3[4]);
/* w, w', w'', w''' at s from the element's degrees of freedom q. */
void rw_element_eval(const double q[4], double s, double h, double out[4]);
/* Bending stiffness EI/h^3 [...] and consistent mass m h/420 [...]. */
void rw_element_bending(double ei, double h, double e[16]);
void rw_element_mass(double m, double h, double e[16]);

typedef double (*rw_density_fn)(const void *ctx, double x);
/* Four shape functions at s of an element of length h (rw_element_shape's
 * form, with a context for shapes that depend on more than h). */
typedef void (*rw_shape_fn)(const void *ctx, double s, double h, double n[4]);
/* e = integral of g(x) N_a N_b over [xa, xa + h], the shapes N of shape
 * (with shape_ctx), by 4-point Gauss-Legendre on each piece between the
 * sorted breaks (kinks or jumps of g) inside it: exact for cubic shapes
 * and a g that is linear on each piece. */
void rw_element_integrate(rw_density_fn g, const void *ctx, rw_shape_fn shape,
                          const void *shape_ctx, const double *breaks, int nbreaks, double xa,
                          double h, double e[16]);
/* Adds to out (w, w', w'', w''') at x the deflection of a clamped-clamped
 * element under a point load p at a from its left end. */
void rw_element_clamped_load(double ei, double h, double a, double p, double x, double out[4]);

#endif
