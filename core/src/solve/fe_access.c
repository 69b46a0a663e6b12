/* What the time-domain solver reads out (railwave/fe.h): its clock, place
 * and speed, the field and its metrics, the wheels and the vehicle
 * (through the load model's table), and the counts of its iterations. */
#include "railwave/railwave.h"

#include "solve/fe_solver.h"
#include "solve/load_model.h"
#include "solve/rail_state.h"

#include "beam/window.h"

#include <assert.h>
#include <math.h>
#include <string.h>

double rw_fe_time(const rw_fe *fe) { return fe->rail.t; }
double rw_fe_position(const rw_fe *fe) { return fe->rail.x; }
double rw_fe_speed(const rw_fe *fe) { return fe->rail.v; }
double rw_fe_target_speed(const rw_fe *fe) { return fe->rail.target; }
double rw_fe_dt(const rw_fe *fe) { return fe->rail.win.dt; }
double rw_fe_element(const rw_fe *fe) { return fe->rail.win.h; }
double rw_fe_max_speed(const rw_fe *fe) { return fe->rail.win.design_speed; }
const rw_track *rw_fe_track(const rw_fe *fe) { return &fe->track; }
const rw_loads *rw_fe_loads(const rw_fe *fe) { return &fe->rail.loads; }

void rw_fe_view_get(const rw_fe *fe, rw_fe_view *out)
{
	out->nodes = fe->rail.win.elems + 1;
	out->x0 = rw_window_x0(&fe->rail.win);
	out->h = fe->rail.win.h;
	out->dof = fe->rail.u;
}

void rw_fe_eval(const rw_fe *fe, double x, rw_point *out) { rw_rail_state_eval(&fe->rail, x, out); }

void rw_fe_field(const void *ctx, double xi, rw_point *out)
{
	const rw_fe *fe = ctx;
	rw_fe_eval(fe, fe->rail.x + xi, out);
}

void rw_fe_extent(const rw_fe *fe, double *from, double *to)
{
	const rw_window *w = &fe->rail.win;
	*from = rw_window_x0(w) + w->sponge_back - fe->rail.x;
	*to = rw_window_x0(w) + w->elems * w->h - w->sponge_front - fe->rail.x;
}

/* Discrete seat j as a sleeper. */
static void discrete_sleeper(const rw_fe *fe, int j, rw_fe_sleeper *out)
{
	const rw_rail_state *r = &fe->rail;
	const rw_seat *seat = &r->win.seats.seat[j];
	out->x = seat->x;
	out->pad_force = rw_rail_state_pad_force(r, j);
	out->rail_w = rw_seat_w(seat, r->u) - seat->comp * out->pad_force;
	out->sleeper_w = r->seat[j].zs;
	out->ballast_w = r->seat[j].zb;
}

/* The smeared seats' field at x, a whole seat's: their states linear
 * between the nodes around x. */
static void smeared_sleeper(const rw_fe *fe, double x, rw_fe_sleeper *out)
{
	const rw_rail_state *r = &fe->rail;
	const rw_window *w = &r->win;
	int e;
	double t, at[RW_EVAL_COUNT], rate[RW_EVAL_COUNT];
	memset(out, 0, sizeof *out);
	out->x = x;
	if (!rw_window_locate(w, x, &e, &t) || e >= w->seats.count)
		return;
	const rw_seat_state *a = &r->seat[e], *b = e + 1 < w->seats.count ? &r->seat[e + 1] : a;
	rw_window_interpolate(w, r->u, x, at);
	rw_window_interpolate(w, r->vel, x, rate);
	const rw_seat_coef *c = &w->seats.coef[w->seats.seat[e].coef];
	out->rail_w = at[RW_EVAL_W];
	out->sleeper_w = a->zs + t * (b->zs - a->zs);
	out->ballast_w = a->zb + t * (b->zb - a->zb);
	const double vs = a->vs + t * (b->vs - a->vs);
	out->pad_force = c->kp * (out->rail_w - out->sleeper_w) + c->cp * (rate[RW_EVAL_W] - vs);
}

int rw_fe_sleepers(const rw_fe *fe, rw_fe_sleeper *out, int cap)
{
	const rw_rail_state *r = &fe->rail;
	const rw_seats *s = &r->win.seats;
	if (!s->on)
		return 0;
	double from, to;
	rw_fe_extent(fe, &from, &to);
	from += r->x;
	to += r->x;
	int count = 0;
	if (s->discrete) {
		for (int j = 0; j < s->count; j++) {
			if (s->seat[j].x < from || s->seat[j].x > to)
				continue;
			if (count < cap)
				discrete_sleeper(fe, j, &out[count]);
			count++;
		}
		return count;
	}
	const rw_track_def *d = &fe->track.def;
	const double sp = d->sleeper_spacing, off = d->layers.sleeper_offset;
	for (double n = ceil((from - off) / sp); off + n * sp <= to; n++) {
		if (count < cap)
			smeared_sleeper(fe, off + n * sp, &out[count]);
		count++;
	}
	return count;
}

rw_status rw_fe_metrics(const rw_fe *fe, rw_metrics *out)
{
	double from, to;
	rw_fe_extent(fe, &from, &to);
	rw_beam beam = rw_track_beam_at(&fe->track, fe->rail.x);
	rw_status st = rw_metrics_compute(rw_fe_field, fe, &fe->track.def, &fe->rail.loads, &beam,
	                                  fe->rail.v, from, to, 0.25 * fe->rail.win.h, out);
	const rw_seats *s = &fe->rail.win.seats;
	if (st != RW_OK || !s->on || !s->discrete)
		return st;
	/* the seats' own loads, where the field has no pressure between them */
	double most = 0.0;
	for (int j = 0; j < s->count; j++) {
		const double x = s->seat[j].x - fe->rail.x;
		if (x >= from && x <= to)
			most = fmax(most, rw_rail_state_pad_force(&fe->rail, j));
	}
	out->max_seat_load = most;
	out->max_pressure = most / fe->track.def.sleeper_spacing;
	return RW_OK;
}

const rw_vehicle *rw_fe_vehicle(const rw_fe *fe) { return fe->model->ops->vehicle(fe->model); }

void rw_fe_wheel_state(const rw_fe *fe, int wheel, rw_wheel_state *out)
{
	assert(wheel >= 0 && wheel < fe->rail.loads.wheel_count);
	memset(out, 0, sizeof *out);
	fe->model->ops->wheel_state(fe->model, &fe->rail, wheel, out);
}

int rw_fe_vehicle_state(const rw_fe *fe, double *z, double *zdot, int cap)
{
	return fe->model->ops->vehicle_state(fe->model, z, zdot, cap);
}

rw_irregularity *rw_fe_irregularity(const rw_fe *fe)
{
	return fe->model->ops->irregularity(fe->model);
}

double rw_fe_rolled(const rw_fe *fe) { return fe->model->ops->rolled(fe->model, fe->rail.x); }

void rw_fe_stats_get(const rw_fe *fe, rw_fe_stats *out)
{
	memset(out, 0, sizeof *out);
	out->steps = fe->rail.steps;
	out->support_steps = fe->rail.nl_steps;
	out->support_iters = fe->rail.nl_iters;
	out->support_most = fe->rail.nl_most;
	out->statics_iters = fe->rail.nl_statics;
	fe->model->ops->stats(fe->model, out);
}
