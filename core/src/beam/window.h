/* The rail's moving window of finite elements, internal to the core: a
 * window of the track's rail on its foundation (beam/structure.h) that
 * follows the vehicle by whole elements, with damping layers at its ends,
 * and owns the matrices and the factor of a Newmark step. How it works:
 * beam/README.md.
 */
#ifndef RW_BEAM_WINDOW_H
#define RW_BEAM_WINDOW_H

#include "railwave/railwave.h"

#include "beam/seats.h"
#include "beam/structure.h"
#include "beam/support_law.h"
#include "numeric/band.h"

#include <stdbool.h>

/* Most point loads on the window at once, and their consistent nodal
 * forces (four per load). */
#define RW_WINDOW_MAX_LOADS RW_MAX_WHEELS
#define RW_WINDOW_MAX_DOFS  (4 * RW_WINDOW_MAX_LOADS)

/* A window of at most this many elements (about 1 kB each): beyond it the
 * response reaches too far (light damping near or above the critical speed)
 * for a time-domain run to be worth it. */
#define RW_WINDOW_MAX_ELEMENTS 50000

typedef struct rw_window {
	const rw_track *track;               /* the owner's copy; must outlive the window */
	const rw_rail_ops *rail;             /* the track's rail and foundation */
	const rw_foundation_ops *foundation; /* (beam/structure.h) */
	bool uniform;                        /* k and c the same everywhere: the factor is kept */

	double h;  /* element length, m */
	double dt; /* s */
	int elems;
	int n;               /* degrees of freedom = 2 (elems + 1) */
	long base;           /* global index of the first node: x0 = origin + base h */
	double origin;       /* m: the mesh's node i is at origin + i h (0 but on discrete
	                        sleepers, which a mesh that divides their spacing has on nodes) */
	int stride;          /* elements a shift moves the window: 1, or on such a mesh one
	                        sleeper bay, so that the window looks the same after it */
	long sleeper_node;   /* on such a mesh a global node with a sleeper on it, else -1 */
	bool invariant;      /* the matrices are the same after a shift: the factor is kept */
	double lead_at;      /* m from x0 where the leading load sits after a shift */
	double sponge_back;  /* m */
	double sponge_front; /* m */
	double sponge_c;     /* N s/m^2 added at the outer ends */
	double design_speed; /* m/s the window was sized for */
	long version;        /* factorisations so far */

	double *mem;
	double *krow, *mrow;     /* -2 K and 4/dt M, band rows */
	double *keff;            /* band rows, for assembly */
	rw_twisted tw;           /* factor of K_eff (or of K for a static solve) */
	double *elem_k, *elem_c; /* per element (ring by global index), 16 each */
	double *elem_s;          /* damping layers, per window element, 16 each */

	/* A nonlinear support (beam/support_law.h): the Gauss points of the track
	 * elements (ring as elem_k; NULL when linear), and the friction's
	 * damping the step matrix carries, N s/m^2 (0 without friction). */
	rw_support_quad *quad;
	double extra_damping;

	/* A layered support's rail seats (beam/seats.h); off on the Winkler
	 * layer. */
	rw_seats seats;
} rw_window;

/* Consistent nodal forces of point loads on the window. */
typedef struct rw_nodal {
	int count;
	int idx[RW_WINDOW_MAX_DOFS];
	double val[RW_WINDOW_MAX_DOFS];
} rw_nodal;

/* The softest, least damped beam the track offers: it sets the reach of
 * the response and so the window, the element and the step. On a layered
 * support, its equivalent Winkler beam (rw_seats_equivalent_beam) at the
 * softest modulus. */
rw_beam rw_window_weakest_beam(const rw_track_def *d);
/* The shortest natural period of the track at the longest wave, s: what
 * the time step resolves (on the Winkler layer, of the weakest beam's
 * rail on its foundation, 2 pi sqrt(m / k); on a layered support, of the
 * highest mode of a sleeper bay's rail on its seat at the stiffest
 * modulus, rw_seats_top_frequency). */
double rw_window_track_period(const rw_track_def *d);

/* How far the response to a load reaches (m, to where it has decayed to
 * what the window may cut off) ahead and behind, at every speed up to the
 * design speed, and its shortest wave at the design speed (m): what sizes
 * the window and its automatic element. The solver that lays the window
 * out finds them (solve/, from the exact steady state of the weakest
 * beam). */
typedef struct rw_window_reach {
	double ahead, behind;
	double shortest_wave;
} rw_window_reach;

/* Sizes the window for a vehicle `length` m long at speeds up to vmax
 * (m/s) on track, for the response's reach, with element h and step dt (0:
 * automatic), and places it with the leading load at x. On discrete
 * sleepers an automatic element divides the spacing, and so does a given
 * one within 1e-9 of doing so (it is then made to exactly): the mesh has
 * the sleepers on its nodes and moves a bay at a time. RW_ERR_COARSE
 * when h or dt are beyond rw_fe_limits, RW_ERR_TOO_LARGE when it would
 * have too many elements. */
rw_status rw_window_lay_out(rw_window *w, const rw_track *track, const rw_window_reach *reach,
                            double length, double vmax, double h, double dt, double x);
/* Allocates the matrices and fills the element ring and the damping layers
 * (after lay_out). */
rw_status rw_window_alloc(rw_window *w);
void rw_window_free(rw_window *w);
/* Assembles -2K, 4/dt M and K_eff and factors K_eff, or K alone when
 * static_only (for a static equilibrium); the rail seats condensed into
 * them (beam/seats.h). RW_ERR_RANGE when a pivot is not positive. */
rw_status rw_window_assemble(rw_window *w, bool static_only);
/* Factors the static tangent K + T(u) of the nonlinear support m at the
 * field u at rest in place of the static K (after an assemble). */
rw_status rw_window_factor_tangent(rw_window *w, const rw_support_model *m, const double *u);
/* Moves the window `stride` elements ahead (the owner moves its state
 * vectors by as many nodes, and its seats' states by the seats dropped,
 * rw_seats_behind); unless it is invariant, reassembles and refactors. */
rw_status rw_window_shift(rw_window *w);

static inline double rw_window_x0(const rw_window *w)
{
	return w->origin + (double)w->base * w->h;
}

/* The ring's slot of a global element: one slot for all on uniform track. */
static inline long rw_window_slot(const rw_window *w, long global_elem)
{
	if (w->uniform)
		return 0;
	long e = global_elem % w->elems;
	return e < 0 ? e + w->elems : e;
}

/* The Gauss points of window element e (a nonlinear support only). */
static inline const rw_support_quad *rw_window_quad(const rw_window *w, int e)
{
	return w->quad + rw_window_slot(w, w->base + e);
}
/* True when a load at the leading position x has passed the point where the
 * window must move ahead. */
static inline bool rw_window_due(const rw_window *w, double x)
{
	return x - rw_window_x0(w) > w->lead_at + w->stride * w->h;
}

/* The element holding track position x and the local coordinate s in it;
 * false outside the window. */
bool rw_window_locate(const rw_window *w, double x, int *e, double *s);
/* The rail's shape functions at s of an element. */
static inline void rw_window_shape(const rw_window *w, double s, double n[4])
{
	w->rail->shape(&w->track->def, s, w->h, n);
}
/* Adds to out (as the rail's eval, beam/structure.h) at x (m from an
 * element's left end) what a point load p at a inside that element adds
 * to the nodes' field. */
static inline void rw_window_load_inside(const rw_window *w, double a, double p, double x,
                                         double out[RW_EVAL_COUNT])
{
	w->rail->load_inside(&w->track->def, w->h, a, p, x, out);
}
/* The nodal field u alone at track position x (as the rail's eval);
 * false (out untouched) outside the window. */
bool rw_window_interpolate(const rw_window *w, const double *u, double x,
                           double out[RW_EVAL_COUNT]);
/* Nodal forces of `count` point loads p[i] (N, downward) at track positions
 * x[i]; loads outside the window are left out. */
void rw_window_point_loads(const rw_window *w, const double *x, const double *p, int count,
                           rw_nodal *out);
/* The field u (dof vector) at track position x, with the clamped-element
 * solution of the point loads inside that element added, so the moment
 * keeps its cusp under a load: w and its derivatives, the rotation and
 * its; the reaction is the caller's (0 here). Zero outside. */
void rw_window_eval(const rw_window *w, const double *u, const double *x, const double *p,
                    int count, double at, rw_point *out);

#endif
