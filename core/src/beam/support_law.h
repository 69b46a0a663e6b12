/* The support's law (railwave/track.h's rw_support) on the rail's window,
 * internal to the core: the tensionless and hardening laws and the dry
 * friction, what they add to the linear foundation k w that the window's
 * matrices carry (the remainder), as consistent nodal forces and as a
 * tangent. The laws and the method: beam/README.md.
 */
#ifndef RW_BEAM_SUPPORT_LAW_H
#define RW_BEAM_SUPPORT_LAW_H

#include "railwave/railwave.h"

#include <stdbool.h>

/* Gauss points of one element: 4 on each piece between breaks, at most
 * RW_SUPPORT_MAX_PIECES pieces (further breaks inside one element are
 * ignored, as happens only with features far shorter than an element). */
#define RW_SUPPORT_MAX_PIECES 4
#define RW_SUPPORT_MAX_POINTS (4 * RW_SUPPORT_MAX_PIECES)

typedef struct rw_support_quad {
	int pieces;                         /* 4 points each */
	double kmax;                        /* N/m^2, the largest k at the points */
	double s[RW_SUPPORT_MAX_POINTS];    /* local coordinate in [0, 1] */
	double wt[RW_SUPPORT_MAX_POINTS];   /* weight, m (they sum to h) */
	double k[RW_SUPPORT_MAX_POINTS];    /* the modulus there, N/m^2 */
	double n[RW_SUPPORT_MAX_POINTS][4]; /* the rail's shape functions there */
} rw_support_quad;

/* The law's constants, from the track's definition. */
typedef struct rw_support_model {
	rw_support_law law;
	double k0, w0;   /* hardening */
	double friction; /* F, N/m */
	double weight;   /* m g, N/m */
	double shift;    /* c_f, N s/m^2: the friction's damping in the step matrix */
} rw_support_model;

struct rw_window;
struct rw_rail_ops;

rw_support_model rw_support_model_of(const rw_track_def *d);
/* True when the model adds nothing to the linear foundation. */
bool rw_support_is_linear(const rw_support_model *m);

/* The static law q(w) (N/m) at a place of modulus k; exactly k w when
 * linear. Friction, which needs the rate, is not part of it. */
double rw_support_pressure(const rw_support *s, double weight, double k, double w);

/* The Gauss points of the element [xa, xa + h] on track, with the rail's
 * shape functions there. */
void rw_support_quad_make(const rw_track *track, const struct rw_rail_ops *rail, double xa,
                          double h, rw_support_quad *q);

/* The remainder's consistent nodal forces (N) of the window's field u and
 * rates v (NULL: at rest) into out (the window's n entries, overwritten;
 * zero on the clamped front node). Returns false when they are all zero. */
bool rw_support_forces(const rw_support_model *m, const struct rw_window *w, const double *u,
                       const double *v, double *out);
/* The nodal forces of window element e alone (4, added into out). */
void rw_support_element_forces(const rw_support_model *m, const struct rw_window *w, int e,
                               const double *u, const double *v, double out[4]);
/* Adds the remainder's tangent, the integral of dr/dw N_a N_b, of the
 * field u at rest into band rows (numeric/band.h). */
void rw_support_add_tangent(const rw_support_model *m, const struct rw_window *w, const double *u,
                            double *rows);

#endif
