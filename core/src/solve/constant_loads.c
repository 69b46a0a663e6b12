/* Constant loads behind the load-model table (solve/load_model.h): the
 * wheels' loads are the caller's, and the rail carries them as given. */
#include "solve/load_model.h"

#include "solve/rail_state.h"

#include <math.h>

static double dt_limit(const rw_load_model *m, const rw_track *track, double vmax)
{
	(void)m, (void)track, (void)vmax;
	return HUGE_VAL;
}

static rw_status attach(rw_load_model *m, const rw_rail_state *rail)
{
	(void)m, (void)rail;
	return RW_OK;
}

static rw_status statics(rw_load_model *m, rw_rail_state *rail)
{
	(void)m;
	return rw_rail_state_statics(rail);
}

static rw_status step(rw_load_model *m, rw_rail_state *rail, int steps)
{
	(void)m;
	return rw_rail_state_step(rail, steps);
}

static rw_status retrack(rw_load_model *m, const rw_track *track)
{
	(void)m, (void)track;
	return RW_OK;
}

static void retrack_end(rw_load_model *m, bool commit) { (void)m, (void)commit; }

static void destroy(rw_load_model *m) { (void)m; }

static const rw_vehicle *vehicle(const rw_load_model *m)
{
	(void)m;
	return NULL;
}

/* The force is the constant load, the wheel rides on the rail. */
static void wheel_state(const rw_load_model *m, const rw_rail_state *rail, int wheel,
                        rw_wheel_state *out)
{
	(void)m;
	const rw_loads *l = rw_rail_state_loads(rail);
	out->force = out->static_load = l->wheels[wheel].load;
	rw_point p;
	rw_rail_state_eval(rail, rw_rail_state_position(rail) + l->wheels[wheel].offset, &p);
	out->rail_w = out->wheel_z = p.w;
}

static int vehicle_state(const rw_load_model *m, double *z, double *zdot, int cap)
{
	(void)m, (void)z, (void)zdot, (void)cap;
	return 0;
}

static rw_irregularity *irregularity(const rw_load_model *m)
{
	(void)m;
	return NULL;
}

static double rolled(const rw_load_model *m, double x)
{
	(void)m, (void)x;
	return 0.0;
}

static void stats(const rw_load_model *m, rw_fe_stats *out) { (void)m, (void)out; }

static const rw_load_model_ops ops = {
    .name = "constant loads",
    .loads_given = true,
    .dt_limit = dt_limit,
    .attach = attach,
    .statics = statics,
    .step = step,
    .retrack = retrack,
    .retrack_end = retrack_end,
    .destroy = destroy,
    .vehicle = vehicle,
    .wheel_state = wheel_state,
    .vehicle_state = vehicle_state,
    .irregularity = irregularity,
    .rolled = rolled,
    .stats = stats,
};

/* The one instance: it holds nothing but its table, never written. */
static rw_load_model constant = {&ops};

rw_load_model *rw_constant_loads(void) { return &constant; }
