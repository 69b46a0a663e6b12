/* The track's structure as the window assembles it, internal to the core:
 * a rail and the foundation under it, each behind a table of functions.
 *
 * The window (beam/window.c) knows neither: it asks the rail for an
 * element's stiffness and mass, the shape of its deflection (the nodal
 * forces of a point load, the foundation's integrals, the wheels' contact)
 * and the field at a point, and the foundation for what it adds to an
 * element, and it assembles, factors, shifts and evaluates with them.
 * Each element has two nodes of two degrees of freedom, w and a rotation
 * (w' for Euler-Bernoulli), so the matrices are 4 x 4, row-major, in the
 * order (w, r) at the left node, then at the right. A new rail or
 * foundation is a new table (see beam/README.md); the choice of table is
 * the track definition's (rw_rail_of, rw_foundation_of).
 */
#ifndef RW_BEAM_STRUCTURE_H
#define RW_BEAM_STRUCTURE_H

#include "railwave/railwave.h"

#include "numeric/element.h"

/* A rail: what one element of it is. Uniform along the track; everything
 * it needs is in the track's definition d (SI). */
typedef struct rw_rail_ops {
	const char *name;
	/* Stiffness and consistent mass of an element of length h. */
	void (*matrices)(const rw_track_def *d, double h, double k[16], double m[16]);
	/* The shape functions of w at s in [0, 1] (ctx: the track's
	 * definition). */
	rw_shape_fn shape;
	/* w, w', the curvature that gives the moment -EI out[2], and its
	 * derivative, at s from the element's degrees of freedom q. */
	void (*eval)(const rw_track_def *d, const double q[4], double s, double h, double out[4]);
	/* Adds to out (as eval's) at x, m from the element's left end, what a
	 * point load p (N) at a inside the element adds beyond the nodes'
	 * interpolation, so that the moment keeps its cusp under a wheel (0
	 * when the interpolation holds it all). */
	void (*load_inside)(const rw_track_def *d, double h, double a, double p, double x,
	                    double out[4]);
} rw_rail_ops;

/* A foundation: what it adds to one element [xa, xa + h] of the track,
 * against the rail's shape functions. */
typedef struct rw_foundation_ops {
	const char *name;
	/* Its stiffness k (in K, static and dynamic) and viscous damping c
	 * (in the step matrix). */
	void (*element)(const rw_track *track, const rw_rail_ops *rail, double xa, double h,
	                double k[16], double c[16]);
} rw_foundation_ops;

/* The Euler-Bernoulli rail on Hermite cubics (beam/euler_bernoulli.c). */
extern const rw_rail_ops rw_euler_bernoulli;
/* The Winkler layer k(x) w + c(x) w' (beam/winkler.c); its nonlinear laws
 * are beam/support_law.h's. */
extern const rw_foundation_ops rw_winkler;

/* The rail and the foundation the track's definition asks for. */
const rw_rail_ops *rw_rail_of(const rw_track_def *d);
const rw_foundation_ops *rw_foundation_of(const rw_track_def *d);

#endif
