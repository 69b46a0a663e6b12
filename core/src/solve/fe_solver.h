/* The time-domain solver's object (railwave/fe.h's rw_fe), internal to
 * solve/fe.c, fe_access.c and settle.c (and the core's tests): the track,
 * the rail's state on its window, and the load model that drives it. */
#ifndef RW_SOLVE_FE_SOLVER_H
#define RW_SOLVE_FE_SOLVER_H

#include "railwave/railwave.h"

#include "solve/load_model.h"
#include "solve/rail_state.h"

struct rw_fe {
	rw_track track;
	rw_fe_def def;
	rw_rail_state rail;   /* its window's track points to `track` */
	rw_load_model *model; /* constant loads or the coupled vehicle; the solver's own */
	rw_status failed;     /* a step that failed half taken: every later one returns it */
};

#endif
