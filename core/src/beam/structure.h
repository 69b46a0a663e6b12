/* The track's structure as the window assembles it, internal to the core:
 * a rail and the foundation under it, each behind a table of functions.
 *
 * The window (beam/window.c) knows neither: it asks the rail for an
 * element's stiffness and mass, the shape of its deflection (the nodal
 * forces of a point load, the foundation's integrals, the wheels' contact)
 * and the field at a point, and the foundation for what it adds to an
 * element, and it assembles, factors, shifts and evaluates with them.
 * Each element has two nodes of two degrees of freedom, w and a rotation
 * (w' for Euler-Bernoulli, the section's rotation psi for Timoshenko), so
 * the matrices are 4 x 4, row-major, in the order (w, r) at the left node,
 * then at the right. A new rail or foundation is a new table (see beam/README.md); the choice of table is
 * the track definition's (rw_rail_of, rw_foundation_of).
 */
#ifndef RW_BEAM_STRUCTURE_H
#define RW_BEAM_STRUCTURE_H

#include "railwave/railwave.h"

#include "numeric/element.h"

/* What a rail's evaluation gives at a point: w and its first three
 * derivatives, then the section's rotation psi and its first two (on an
 * Euler-Bernoulli rail psi = w'; the moment is -EI psi'). */
enum { RW_EVAL_W, RW_EVAL_DW, RW_EVAL_D2W, RW_EVAL_D3W, RW_EVAL_PSI, RW_EVAL_DPSI, RW_EVAL_D2PSI,
       RW_EVAL_COUNT };

/* A rail: what one element of it is. Uniform along the track; everything
 * it needs is in the track's definition d (SI). */
typedef struct rw_rail_ops {
	const char *name;
	/* Stiffness and consistent mass of an element of length h. */
	void (*matrices)(const rw_track_def *d, double h, double k[16], double m[16]);
	/* The integral of N_a N_b over an element of length h, the shapes of w
	 * alone: the pattern of a damping that acts on w (the support's
	 * friction's, beam/support_law.h). NULL: the mass matrix over the
	 * mass per metre, which is that pattern when the mass matrix has no
	 * rotary inertia (Euler-Bernoulli). */
	void (*w_gram)(const rw_track_def *d, double h, double g[16]);
	/* The shape functions of w at s in [0, 1] (ctx: the track's
	 * definition). */
	rw_shape_fn shape;
	/* The field at s (RW_EVAL_COUNT values, as the enum above) from the
	 * element's degrees of freedom q. */
	void (*eval)(const rw_track_def *d, const double q[4], double s, double h,
	             double out[RW_EVAL_COUNT]);
	/* Adds to out (as eval's) at x, m from the element's left end, what a
	 * point load p (N) at a inside the element adds beyond the nodes'
	 * interpolation, so that the moment keeps its cusp under a wheel (0
	 * when the interpolation holds it all). */
	void (*load_inside)(const rw_track_def *d, double h, double a, double p, double x,
	                    double out[RW_EVAL_COUNT]);
	/* Its deflection alone (what the wheels' contact reads, each step). */
	double (*deflection_inside)(const rw_track_def *d, double h, double a, double p, double x);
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
/* The Timoshenko rail on interdependent interpolation elements
 * (beam/timoshenko.c). */
extern const rw_rail_ops rw_timoshenko;
/* The Winkler layer k(x) w + c(x) w' (beam/winkler.c); its nonlinear laws
 * are beam/support_law.h's. */
extern const rw_foundation_ops rw_winkler;
/* The Winkler layer with a Pasternak shear layer G_p over it, and a
 * layered support's continuous part: the shear layer alone (or nothing),
 * the rail seats being the window's (beam/pasternak.c, beam/seats.h). */
extern const rw_foundation_ops rw_winkler_pasternak;
extern const rw_foundation_ops rw_seated;

/* The rail and the foundation the track's definition asks for. */
const rw_rail_ops *rw_rail_of(const rw_track_def *d);
const rw_foundation_ops *rw_foundation_of(const rw_track_def *d);

#endif
