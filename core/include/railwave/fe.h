/* railwave core: the time-domain finite-element solver on a window that
 * follows the vehicle along a track whose support may vary. */
#ifndef RAILWAVE_FE_H
#define RAILWAVE_FE_H

#include "railwave/field.h"
#include "railwave/irregular.h"
#include "railwave/vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rw_fe_def {
	double element;   /* m; 0: automatic (accurate to well under 1 % of the peak) */
	double dt;        /* s; 0: automatic */
	double start;     /* m, leading wheel position at t = 0, |start| <= RW_FE_MAX_START */
	double speed;     /* m/s at t = 0 */
	double max_speed; /* m/s the moving window is sized for; 0: the start speed */
	double accel;     /* m/s^2 at which set_speed ramps; 0: jumps at once */
} rw_fe_def;

/* m: the window's element indices (a long) and the random profile's grid
 * points (int64_t) of any place within reach of this fit their types. */
#define RW_FE_MAX_START 1e12

RW_API rw_fe_def rw_fe_default_def(void);

typedef struct rw_fe rw_fe;

/* A window of beam elements, fixed on the track, that follows the vehicle
 * by whole elements; damping layers at both ends absorb waves. The rail is
 * the track's: Euler-Bernoulli on Hermite cubics, or Timoshenko on
 * interdependent interpolation elements (free of shear locking). The
 * support is the Winkler layer (with a Pasternak layer over it when the
 * track has one), or the track's rail seats (pads, sleepers, ballast and a
 * ballast mass on the subgrade; smeared over the spacing or at each
 * sleeper), the seats' masses moving on their own. Newmark average
 * acceleration; the banded LDL^T factorisation is reused until the
 * matrices change. The track and vehicle are copied. A layered track whose
 * layers have a loss factor (hysteretic damping, for the frequency domain)
 * is refused (RW_ERR_RANGE naming the layer), and so is a nonlinear
 * support law or a friction on a layered track: the laws act on the
 * Winkler layer. */
RW_API rw_status rw_fe_create(rw_fe **out, const rw_track *track, const rw_loads *vehicle,
                              const rw_fe_def *def);
RW_API void rw_fe_destroy(rw_fe *fe);

/* The coarsest element (m) and time step (s) that keep the FE within its
 * accuracy on this track at speeds up to max_speed (m/s): h at most L/4
 * (L of the softest support; the clamped-element correction inside a loaded
 * element assumes h << L), half the random field's correlation length and,
 * on discrete sleepers, the sleeper spacing; dt at most 1/8 of the
 * foundation's natural period (on a layered support, of the highest
 * natural frequency of a sleeper bay's rail on its seat: the pads'
 * resonance) and no longer than the wheels take to cross one element of
 * length h. rw_fe_create refuses an explicit element or step beyond them
 * with RW_ERR_COARSE. On discrete sleepers an automatic element divides
 * the spacing (the sleepers then lie on nodes), and so does a given one
 * within 1e-9 of doing so (it is made to exactly: rw_fe_element). */
RW_API void rw_fe_limits(const rw_track *track, double max_speed, double h, double *h_max,
                         double *dt_max);

/* Advance n time steps; RW_ERR_NONFINITE stops it. No allocation. A step
 * that fails (non-finite, not converged) is left half taken: every later
 * call returns the same status until rw_fe_set_coupling starts afresh (or
 * the solver is destroyed). A coupled step that would carry the wheels
 * over more than an element (RW_ERR_COARSE) is refused before anything
 * moves, and the solver stays usable. */
RW_API rw_status rw_fe_step(rw_fe *fe, int n);
/* Run at constant speed until the field under the vehicle no longer changes:
 * the state a steady-state profile is read from. A coupled vehicle runs at
 * least eight e-foldings of its least damped rigid-track mode too (its
 * start's transient down to e^-8); with irregularities nothing settles and
 * it stops at four times that. */
RW_API rw_status rw_fe_settle(rw_fe *fe);
/* What rw_fe_settle needs from the present state, known before it steps:
 * the least simulated time t_min (s) before the field may be taken as
 * settled, the time steps to it, and the step budget (about 10 s of
 * computing, fewer steps for a larger window). RW_ERR_SETTLE_BUDGET when
 * steps > budget: rw_fe_settle returns that at once, having done nothing
 * (a larger time step or more damping is needed). */
RW_API rw_status rw_fe_settle_need(const rw_fe *fe, double *t_min, double *steps,
                                   double *budget);
/* Settling on discrete sleepers, where no steady state exists in the
 * moving frame (the support passes under the wheels with period d / v):
 * rw_fe_settle's least time, then steps of d / (v N), N a bay, so that the
 * state repeats from bay to bay, one shorter step first putting the
 * leading wheel's places through the asked one; it stops with the leading
 * wheel at `fraction` of its bay (a share of the spacing past a sleeper,
 * 0 <= fraction < 1: 0 over a sleeper, 0.5 at mid-span) once the peak
 * under the wheels there changes by no more than 1e-6 of itself from one
 * bay to the next (with irregularities it never does: at 3 times the
 * least time past it), and the step is the window's again. At rest the
 * wheel stays where it started: RW_OK when that is the place asked,
 * RW_ERR_RANGE otherwise. On other tracks, rw_fe_settle (the field does
 * not depend on where the wheel is). RW_ERR_RANGE for a fraction outside
 * [0, 1). */
RW_API rw_status rw_fe_settle_over(rw_fe *fe, double fraction);
/* What rw_fe_settle_over needs, as rw_fe_settle_need: its least time
 * includes the two bays it compares. */
RW_API rw_status rw_fe_settle_over_need(const rw_fe *fe, double fraction, double *t_min,
                                        double *steps, double *budget);

RW_API void rw_fe_set_speed(rw_fe *fe, double target); /* m/s, ramps at def.accel */
RW_API void rw_fe_set_accel(rw_fe *fe, double accel);  /* m/s^2 */
/* Same wheel offsets, new loads: no refactorisation. */
RW_API rw_status rw_fe_update_loads(rw_fe *fe, const rw_loads *vehicle);
/* Another vehicle or track: the window may be resized (allocates) and the
 * matrices are refactored; the current field is kept where it overlaps.
 * The loads of a coupled solver (rw_fe_create_coupled) follow from its
 * vehicle's motion: setting them is RW_ERR_COUPLED (rw_fe_set_coupling
 * changes the vehicle). */
RW_API rw_status rw_fe_set_loads(rw_fe *fe, const rw_loads *vehicle);
RW_API rw_status rw_fe_set_track(rw_fe *fe, const rw_track *track);
/* Resizes the window (and the automatic element and step) for speeds up to
 * max_speed, m/s, keeping the field: call it before ramping far beyond the
 * speed the window was made for. Allocates and refactors. */
RW_API rw_status rw_fe_set_max_speed(rw_fe *fe, double max_speed);
/* The speed the window is sized for, m/s. */
RW_API double rw_fe_max_speed(const rw_fe *fe);

RW_API double rw_fe_time(const rw_fe *fe);         /* s */
RW_API double rw_fe_position(const rw_fe *fe);     /* m, leading wheel */
RW_API double rw_fe_speed(const rw_fe *fe);        /* m/s, current (ramping) */
RW_API double rw_fe_target_speed(const rw_fe *fe); /* m/s */
RW_API double rw_fe_dt(const rw_fe *fe);           /* s */
RW_API double rw_fe_element(const rw_fe *fe);      /* m */
RW_API const rw_track *rw_fe_track(const rw_fe *fe);
RW_API const rw_loads *rw_fe_loads(const rw_fe *fe);

/* ------------------------------------------------ the coupled vehicle */

/* The wheel-rail contact, per wheel: Hertz, F = C_H delta^1.5 for a
 * compression delta > 0 and 0 otherwise (the wheel may leave the rail and
 * land again); or linear, the Hertz stiffness at the static load, which
 * never separates (F may go negative): the form linear theory uses. */
typedef enum rw_contact_law { RW_CONTACT_HERTZ, RW_CONTACT_LINEAR } rw_contact_law;

typedef struct rw_coupling_def {
	rw_contact_law contact;
	rw_irregularity_def irregularity; /* its profile arrays are copied */
} rw_coupling_def;

/* Hertz contact, no irregularity. */
RW_API rw_coupling_def rw_coupling_default_def(void);

/* The solver with the vehicle of masses and springs instead of constant
 * loads: the rail's window and the vehicle's equations advance together,
 * the contact forces solved each step to RW_CONTACT_TOL. It starts at rest
 * in the static equilibrium of vehicle and rail together under gravity
 * (with the irregularities where the wheels stand), at def->start, then
 * moves at def->speed. An automatic step (def->dt 0) also resolves the
 * excitations: 20 steps a period of a wheel harmonic, a rail harmonic and
 * the shortest random wavelength at the design speed, and 1e-4 s or less
 * with a flat or a dipped joint (an impact; for a flat also a twentieth of
 * the time it takes to pass), ten steps over a measured profile's shortest
 * interval. A flat must be on a wheel the vehicle has and shorter than its
 * circumference (RW_ERR_RANGE). */
RW_API rw_status rw_fe_create_coupled(rw_fe **out, const rw_track *track,
                                      const rw_vehicle_def *vehicle,
                                      const rw_coupling_def *coupling, const rw_fe_def *def);
/* Switches a running solver to the coupled vehicle (vehicle not NULL) or
 * back to constant loads (NULL: the loads are the vehicle's static ones):
 * it starts again in static equilibrium where the vehicle is now, keeping
 * the clock and the speed. */
RW_API rw_status rw_fe_set_coupling(rw_fe *fe, const rw_vehicle_def *vehicle,
                                    const rw_coupling_def *coupling);
/* The same two with a vehicle the caller has built (rw_vehicle_create, for
 * its static loads or its modes): the solver keeps a copy, not a second
 * build, and the caller may destroy its vehicle at once. */
RW_API rw_status rw_fe_create_coupled_vehicle(rw_fe **out, const rw_track *track,
                                              const rw_vehicle *vehicle,
                                              const rw_coupling_def *coupling,
                                              const rw_fe_def *def);
RW_API rw_status rw_fe_set_coupling_vehicle(rw_fe *fe, const rw_vehicle *vehicle,
                                            const rw_coupling_def *coupling);
/* The vehicle of a coupled solver; NULL under constant loads. */
RW_API const rw_vehicle *rw_fe_vehicle(const rw_fe *fe);

/* The contact forces' tolerance: a step's Newton iteration stops when no
 * force changes by more than this share of the mean static wheel load. */
#define RW_CONTACT_TOL 1e-9

/* What a wheel's contact is doing now. */
typedef struct rw_wheel_state {
	double force;              /* N, compressive */
	double compression;        /* m, delta (negative: off the rail) */
	double wheel_z;            /* m, the wheelset's displacement, downward */
	double rail_w;             /* m, the rail's under the wheel */
	double rail_irregularity;  /* m, r(x) under the wheel */
	double wheel_irregularity; /* m, eta(s) of the wheel */
	double static_load;        /* N, in the starting equilibrium */
} rw_wheel_state;

/* Wheel j (0: leading) of a coupled solver; under constant loads the force
 * is the constant load and the rest zero. */
RW_API void rw_fe_wheel_state(const rw_fe *fe, int wheel, rw_wheel_state *out);
/* The vehicle's degrees of freedom (m, rad; rw_vehicle_dof says which) and
 * their rates; returns how many (0 under constant loads), writing at most
 * cap of each (either may be NULL). */
RW_API int rw_fe_vehicle_state(const rw_fe *fe, double *z, double *zdot, int cap);
/* The irregularities of a coupled solver, for drawing them where the
 * wheels are not: the solver's own object (NULL under constant loads or
 * with none), to be read with rw_irregularity_rail and _wheel. Reading it
 * changes only its cache of the random profile, whose values depend on x
 * alone: not while another thread steps the solver. */
RW_API rw_irregularity *rw_fe_irregularity(const rw_fe *fe);
/* The distance the wheels have rolled since they started (m): the s of
 * their irregularities eta(s); 0 under constant loads. */
RW_API double rw_fe_rolled(const rw_fe *fe);

/* What a run's iterations did, counted since rw_fe_create (a rebuild
 * keeps the counts; rw_fe_set_coupling keeps the rail's and starts the new
 * vehicle's contacts afresh): what a user needs to trust a run on a
 * nonlinear support or with a coupled vehicle. */
typedef struct rw_fe_stats {
	long steps;         /* time steps taken (by rw_fe_step and rw_fe_settle) */
	long support_steps; /* of them, those that iterated a nonlinear support (0 on
	                       a linear one) */
	long support_iters; /* their iterations, each one evaluation of the support's
	                       law over the window and one solve, the last (within
	                       RW_SUPPORT_TOL) included */
	int support_most;   /* the most iterations one step took */
	int statics_iters;  /* Newton iterations of the latest static equilibrium on a
	                       nonlinear support (0 on a linear one or a friction
	                       alone) */
	long contact_solves; /* a coupled vehicle: Newton solves of its contact forces
	                        (one a step, more on a nonlinear support); 0 under
	                        constant loads */
	long contact_iters;  /* their iterations, each factoring the contacts'
	                        Jacobian once, the last (within RW_CONTACT_TOL)
	                        included */
	int contact_most;    /* the most iterations one solve took */
} rw_fe_stats;
RW_API void rw_fe_stats_get(const rw_fe *fe, rw_fe_stats *out);

/* The current field without copying: nodes at x0 + i h, i < nodes,
 * dof[2i] = w (m), dof[2i + 1] = the rotation (1): w' on an
 * Euler-Bernoulli rail, the section's rotation psi on a Timoshenko one.
 * Valid until the next step. */
typedef struct rw_fe_view {
	int nodes;
	double x0;
	double h;
	const double *dof;
} rw_fe_view;
RW_API void rw_fe_view_get(const rw_fe *fe, rw_fe_view *out);

/* The field at track position x (the elements' interpolation; zero
 * outside): on smeared rail seats the pads' force per metre (reaction);
 * on discrete ones the reaction is 0 and each sleeper's is
 * rw_fe_sleepers'. */
RW_API void rw_fe_eval(const rw_fe *fe, double x, rw_point *out);
/* rw_field_fn over an rw_fe: xi relative to the leading wheel. */
RW_API void rw_fe_field(const void *fe, double xi, rw_point *out);
/* The window's extent relative to the leading wheel, inside the damping layers. */
RW_API void rw_fe_extent(const rw_fe *fe, double *from, double *to);
/* The field's metrics (rw_metrics_compute over the extent); on discrete
 * sleepers the largest seat load is the largest of the sleepers' pad
 * forces inside the extent, and the largest pressure that over the
 * spacing. */
RW_API rw_status rw_fe_metrics(const rw_fe *fe, rw_metrics *out);

/* A sleeper under the rail (a rail seat: one rail, half a sleeper). */
typedef struct rw_fe_sleeper {
	double x;         /* m, on the track */
	double rail_w;    /* m, the rail's deflection over it, downward */
	double sleeper_w; /* m, the sleeper's */
	double ballast_w; /* m, the ballast mass's (0 without one) */
	double pad_force; /* N, the pad's force on the rail (positive against a downward rail):
	                     the seat's load */
} rw_fe_sleeper;
/* The sleepers of a layered track inside the window's extent
 * (rw_fe_extent), in order along the track: on discrete sleepers each
 * one's own state; on smeared ones the seats' field at the sleepers'
 * places (x = sleeper_offset + n * spacing), a whole seat's pad force.
 * Returns how many there are (0 on the Winkler layer), writing at most
 * cap of them. */
RW_API int rw_fe_sleepers(const rw_fe *fe, rw_fe_sleeper *out, int cap);

#ifdef __cplusplus
}
#endif
#endif
