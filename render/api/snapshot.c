/* railwave renderer: what a frame shows, copied out of the solver. */
#include "render.h"

#include <math.h>
#include <string.h>

void render_snapshot_span(const rw_loads *vehicle, double *from, double *to)
{
	*from = -(rw_loads_length(vehicle) + 7.0);
	*to = 9.0;
}

/* The coupled vehicle: its degrees of freedom sorted by what they move,
 * the wheels' contacts, and the irregularities along the samples and
 * around the wheels, read from the solver's own object. */
static void snapshot_vehicle(render_snapshot *snap, const rw_fe *fe, const rw_vehicle *veh)
{
	render_vehicle *v = &snap->vehicle;
	const rw_vehicle_def *vd = rw_vehicle_get_def(veh);
	v->coupled = true;
	v->sections = vd->formula.sections;
	v->bogies = vd->formula.bogies;
	v->axles = vd->formula.axles;
	v->wheels = snap->loads.wheel_count;
	v->wheel_radius = vd->wheel_radius;
	v->rolled = rw_fe_rolled(fe);
	double z[RW_MAX_VEHICLE_DOFS];
	int n = rw_fe_vehicle_state(fe, z, NULL, RW_MAX_VEHICLE_DOFS);
	memset(v->body_pitch, 0, sizeof v->body_pitch);
	memset(v->bogie_pitch, 0, sizeof v->bogie_pitch);
	for (int i = 0; i < n && i < RW_MAX_VEHICLE_DOFS; i++) {
		rw_dof d = rw_vehicle_dof(veh, i);
		bool body = d.kind == RW_DOF_BODY_BOUNCE || d.kind == RW_DOF_BODY_PITCH;
		int cap = body ? RENDER_MAX_SECTIONS : RW_MAX_WHEELS;
		if (d.index < 0 || d.index >= cap)
			continue;
		switch (d.kind) {
		case RW_DOF_BODY_BOUNCE:
			v->body_z[d.index] = z[i];
			break;
		case RW_DOF_BODY_PITCH:
			v->body_pitch[d.index] = z[i];
			break;
		case RW_DOF_BOGIE_BOUNCE:
			v->bogie_z[d.index] = z[i];
			break;
		case RW_DOF_BOGIE_PITCH:
			v->bogie_pitch[d.index] = z[i];
			break;
		case RW_DOF_WHEELSET:
			break; /* in the wheel's state */
		}
	}
	for (int j = 0; j < v->wheels; j++)
		rw_fe_wheel_state(fe, j, &v->wheel[j]);
	rw_irregularity *irr = rw_fe_irregularity(fe);
	v->has_rail_irregularity = v->has_wheel_irregularity = false;
	double dx = (snap->to - snap->from) / (snap->count - 1);
	for (int i = 0; i < snap->count; i++) {
		v->r[i] =
		    irr ? rw_irregularity_rail(irr, snap->position + snap->from + i * dx) : 0.0;
		v->has_rail_irregularity |= v->r[i] != 0.0;
	}
	double turn = 2.0 * M_PI * v->wheel_radius / RENDER_TYRE_SAMPLES;
	for (int j = 0; j < v->wheels; j++)
		for (int k = 0; k < RENDER_TYRE_SAMPLES; k++) {
			double eta = irr ? rw_irregularity_wheel(irr, j, v->rolled + k * turn,
			                                         v->wheel_radius)
			                 : 0.0;
			v->tyre[j][k] = (float)eta;
			v->has_wheel_irregularity |= eta != 0.0;
		}
}

render_status render_snapshot_take(render_snapshot *snap, const rw_fe *fe)
{
	const rw_loads *vehicle = rw_fe_loads(fe);
	snap->time = rw_fe_time(fe);
	snap->position = rw_fe_position(fe);
	snap->speed = rw_fe_speed(fe);
	snap->loads = *vehicle;
	render_snapshot_span(vehicle, &snap->from, &snap->to);
	snap->count = RENDER_SAMPLES;
	snap->beam = rw_track_beam_at(rw_fe_track(fe), snap->position);
	snap->sleeper_spacing = rw_fe_track(fe)->def.sleeper_spacing;
	rw_steady steady;
	snap->has_ref = rw_steady_init(&steady, &snap->beam, snap->speed) == RW_OK;
	/* a coupled vehicle's reference is the steady state of its static
	 * loads: what the forces of this moment vary about */
	const rw_vehicle *veh = rw_fe_vehicle(fe);
	rw_loads statics = *vehicle;
	for (int j = 0; veh && j < statics.wheel_count; j++) {
		rw_wheel_state ws;
		rw_fe_wheel_state(fe, j, &ws);
		statics.wheels[j].load = ws.static_load;
	}
	double dx = (snap->to - snap->from) / (snap->count - 1);
	for (int i = 0; i < snap->count; i++) {
		double xi = snap->from + i * dx;
		rw_point p;
		rw_fe_eval(fe, snap->position + xi, &p);
		if (!isfinite(p.w))
			return RENDER_ERR_SOLVER;
		snap->w[i] = p.w;
		if (snap->has_ref) {
			rw_steady_eval(&steady, &statics, xi, &p);
			snap->w_ref[i] = p.w;
		} else {
			snap->w_ref[i] = (double)NAN;
		}
	}
	if (rw_fe_metrics(fe, &snap->metrics) != RW_OK || !isfinite(snap->metrics.max_deflection))
		return RENDER_ERR_SOLVER;
	snap->vehicle.coupled = false;
	if (veh)
		snapshot_vehicle(snap, fe, veh);
	return RENDER_OK;
}
