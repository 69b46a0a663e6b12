/* The coupled vehicle as a load model, internal to solve/coupled_vehicle*.c:
 * its state and what its three files share. The model in outline (the
 * step's equations, the statics, the support's corrections): solve/README.md.
 *   coupled_vehicle.c          create, attach, the wheels on the rail, read-outs
 *   coupled_vehicle_step.c     a time step: contacts, compliance, corrections
 *   coupled_vehicle_statics.c  the static equilibrium at the start
 */
#ifndef RW_SOLVE_COUPLED_VEHICLE_H
#define RW_SOLVE_COUPLED_VEHICLE_H

#include "railwave/railwave.h"

#include "beam/window.h"
#include "numeric/newton.h"
#include "solve/load_model.h"
#include "solve/rail_state.h"
#include "vehicle/contact.h"
#include "vehicle/multibody.h"

#include <stdbool.h>

/* For what a time step's loop does only on a nonlinear support: out of
 * the loop's function and on its unlikely side, so that the compiler lays
 * the linear step out as it does without it (else the coupled loop's
 * fused step took 0.6 to 3 % more instructions, callgrind). */
#if defined(__GNUC__)
#define RW_NOINLINE  __attribute__((noinline))
#define RW_LIKELY(x) __builtin_expect(!!(x), 1)
#else
#define RW_NOINLINE
#define RW_LIKELY(x) (x)
#endif

/* Newton's iterations for the contacts before RW_ERR_NOT_CONVERGED. */
#define RW_CONTACT_MAX_ITER 60

/* A cached column of the rail's step matrix inverse, kept only where the
 * wheels can read it: ZONE entries around each wheel (its zone). */
typedef struct rw_column {
	int dof;     /* local degree of freedom; -1: empty */
	long used;   /* for the least recently used slot */
	double *val; /* zone_len per wheel */
} rw_column;

/* A wheel's zone: the degrees of freedom of the elements it can stand on
 * between two shifts of the window (and one more each side), fixed in the
 * window's coordinates since the window keeps the leading wheel within a
 * stride of the same place. Elements E - 2 .. E + stride + 1 of the
 * element E it stands on after a shift: RW_ZONE(stride) degrees of
 * freedom (12 when the window moves an element at a time). */
#define RW_ZONE(stride) (2 * ((stride) + 5))

typedef struct rw_coupled_vehicle {
	rw_load_model model; /* first: the table */
	rw_vehicle *veh;
	rw_coupling_def def; /* the profile arrays point at prof */
	double *prof;
	rw_irregularity *irr;
	rw_irregularity *replaced; /* while a retrack is pending */
	int nv, nw;
	rw_contact law[RW_MAX_WHEELS];
	double mean_load; /* N, of the rigid-track statics: the scale of the tolerances */
	double mean_comp; /* m, its Hertz compression */
	double roll0;     /* m: the position where the wheels started rolling */

	/* vehicle: state and step matrix */
	double *mem;
	double *av;     /* nv x nv: K + 4/dt^2 M + 2/dt C */
	double *z, *zd; /* m, rad and their rates */
	double *dz;     /* the last step's increment: the next guess */
	double *b;      /* scratch: the vehicle's right-hand side */
	double *jac;    /* (nv + nw)^2 */
	double *res, *step, *trial, *unk;
	int *piv;
	double dt;     /* what av was built for */
	bool friction; /* a friction damper: the step solves the whole system */
	/* without friction the vehicle is eliminated: */
	double *av_lu; /* nv x nv, with av_piv */
	int *av_piv;
	double *hcol; /* nw columns of nv: A_v^-1 at each wheelset's bounce */
	double *h;    /* nw x nw: the vehicle's compliance at the wheels */
	double *t;    /* nw x nw scratch: rail and vehicle compliance */
	double *yv;   /* nv scratch: the vehicle's step under F(n) alone */
	/* Newton on the whole system (nv + nw unknowns) and on the contacts
	 * alone (nw), on the scratch above; what they iterated */
	rw_newton nt_system, nt_contacts;
	long contact_solves, contact_iters;
	int contact_most;

	/* contact */
	double force[RW_MAX_WHEELS];
	double static_load[RW_MAX_WHEELS];
	double comp[RW_MAX_WHEELS], rail_w[RW_MAX_WHEELS];
	double rail_irr[RW_MAX_WHEELS], wheel_irr[RW_MAX_WHEELS];
	double s[RW_MAX_WHEELS * RW_MAX_WHEELS]; /* the rail's compliance at the wheels, m/N */
	double w0[RW_MAX_WHEELS], irr_now[RW_MAX_WHEELS];
	double held[RW_MAX_WHEELS]; /* a step's forces the rail holds so far (nonlinear support) */
	double shape[RW_MAX_WHEELS][4];
	int first[RW_MAX_WHEELS]; /* the wheel's element's first degree of freedom */
	double at[RW_MAX_WHEELS]; /* m: where in that element it stands */

	/* the columns of A_r^-1, and scratch of the window's n */
	int zone_len; /* RW_ZONE of the window's stride */
	int slots;
	rw_column *cols;
	double *col_mem;
	int zone[RW_MAX_WHEELS]; /* the first degree of freedom of wheel j's zone */
	int *slot_of;            /* per local degree of freedom, or -1 */
	int slot_of_n;
	long version, tick;
	double *scratch; /* padded, zero between uses */
	double *b0, *y0; /* padded: the statics' right-hand side and free rail */
	double *scratch_mem;
} rw_coupled_vehicle;

/* The wheels on the rail (coupled_vehicle.c). Their elements and shapes
 * with the leading wheel at x; false when a wheel is outside its zone (a
 * step carried it over more than an element: too coarse for the speed). */
bool rw_coupled_locate_wheels(rw_coupled_vehicle *cp, const rw_rail_state *rail, double x);
/* The deflection at wheel j under a unit load at wheel k inside their
 * element, clamped at its nodes (what the window's evaluation adds to the
 * nodal field for every load in the element); 0 in different elements. */
static inline double rw_coupled_clamped(const rw_coupled_vehicle *cp, const rw_window *w, int j,
                                        int k)
{
	if (cp->first[j] != cp->first[k])
		return 0.0;
	return w->rail->deflection_inside(&w->track->def, w->h, cp->at[k], 1.0, cp->at[j]);
}
/* The irregularities under the wheels with the leading one at x. */
void rw_coupled_irregularities(rw_coupled_vehicle *cp, const rw_rail_state *rail, double x);
/* After a solve: the forces f into the rail's loads (what evaluation,
 * metrics and snapshots read, and the next step's F(n)), and what each
 * contact is doing, with the leading wheel at x. */
void rw_coupled_record(rw_coupled_vehicle *cp, rw_rail_state *rail, const double *f, double x);

static inline double rw_shape_dot(const double n[4], const double *u, int first)
{
	return n[0] * u[first] + n[1] * u[first + 1] + n[2] * u[first + 2] + n[3] * u[first + 3];
}

/* The table's statics and step (coupled_vehicle_statics.c, _step.c). */
rw_status rw_coupled_statics(rw_load_model *m, rw_rail_state *rail);
rw_status rw_coupled_step(rw_load_model *m, rw_rail_state *rail, int steps);

#endif
