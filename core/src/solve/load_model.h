/* What the wheels do to the rail in a time-domain run, internal to the
 * core: one interface, two implementations. Constant loads
 * (solve/constant_loads.c) put given loads on the rail; the coupled
 * vehicle (solve/coupled_vehicle*.c) finds them each step from its masses,
 * springs and contacts. The solver (solve/fe.c) holds one and calls it
 * through its table alone; a model drives the rail through
 * solve/rail_state.h alone and knows nothing of the solver.
 */
#ifndef RW_SOLVE_LOAD_MODEL_H
#define RW_SOLVE_LOAD_MODEL_H

#include "railwave/railwave.h"

#include "solve/rail_state.h"

#include <stdbool.h>

typedef struct rw_load_model rw_load_model;

typedef struct rw_load_model_ops {
	const char *name;
	/* True when the loads are the caller's to set (rw_fe_set_loads,
	 * _update_loads); false when they follow from the model's motion
	 * (those are then RW_ERR_COUPLED). */
	bool loads_given;
	/* The largest time step that resolves what the model excites at speeds
	 * up to vmax on track (HUGE_VAL: none of its own), for an automatic
	 * step. */
	double (*dt_limit)(const rw_load_model *m, const rw_track *track, double vmax);
	/* Sizes what depends on the rail's window, after every change of the
	 * window: all or nothing (a failure leaves it attached as it was). */
	rw_status (*attach)(rw_load_model *m, const rw_rail_state *rail);
	/* The static equilibrium of the model and the rail at the rail's place,
	 * the window's static factor (K) in place: the rail's field, the
	 * model's state and the loads on the rail. */
	rw_status (*statics)(rw_load_model *m, rw_rail_state *rail);
	/* Advances `steps` time steps. RW_ERR_COARSE only for a step refused
	 * before anything moved (the run stays usable); any other failure may
	 * leave a step half taken. */
	rw_status (*step)(rw_load_model *m, rw_rail_state *rail, int steps);
	/* Another track: what the model derives from the track (a vehicle's
	 * irregularities follow its joints) made for it, the old kept until
	 * retrack_end commits (true: dropped) or puts it back (false). */
	rw_status (*retrack)(rw_load_model *m, const rw_track *track);
	void (*retrack_end)(rw_load_model *m, bool commit);
	void (*destroy)(rw_load_model *m);

	/* What the public accessors read (railwave/fe.h): the vehicle (NULL
	 * for constant loads), a wheel's contact, the vehicle's degrees of
	 * freedom, its irregularities, the distance its wheels have rolled
	 * with the leading one at x, and its own counts into out. */
	const rw_vehicle *(*vehicle)(const rw_load_model *m);
	void (*wheel_state)(const rw_load_model *m, const rw_rail_state *rail, int wheel,
	                    rw_wheel_state *out);
	int (*vehicle_state)(const rw_load_model *m, double *z, double *zdot, int cap);
	rw_irregularity *(*irregularity)(const rw_load_model *m);
	double (*rolled)(const rw_load_model *m, double x);
	void (*stats)(const rw_load_model *m, rw_fe_stats *out);
} rw_load_model_ops;

struct rw_load_model {
	const rw_load_model_ops *ops;
};

/* Constant loads: the rail's loads as given. No state, nothing allocated. */
rw_load_model *rw_constant_loads(void);
/* The coupled vehicle for track, and its static loads on rigid track
 * (the wheels' offsets and the loads the rail starts from): built from
 * vdef, or a copy of built (vdef NULL) that its caller built once. */
rw_status rw_coupled_vehicle_create(rw_load_model **out, const rw_vehicle_def *vdef,
                                    const rw_vehicle *built, const rw_coupling_def *coupling,
                                    const rw_track *track, rw_loads *static_loads);

#endif
