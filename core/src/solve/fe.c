/* The time-domain solver (railwave/fe.h): it builds the rail's state on a
 * window laid out for the track, the loads and the speed, starts it in
 * static equilibrium with its load model (constant loads or the coupled
 * vehicle, solve/load_model.h), steps it through the model, and rebuilds
 * it all or nothing for another track, vehicle, loads or design speed.
 * Settling is settle.c, the read-outs fe_access.c; the method in full,
 * solve/README.md. */
#include "railwave/railwave.h"

#include "model/check.h"

#include "solve/fe_solver.h"
#include "solve/load_model.h"
#include "solve/rail_state.h"

#include "beam/support_law.h"
#include "beam/window.h"

#include <assert.h>
#include <math.h>
#include <string.h>

rw_fe_def rw_fe_default_def(void)
{
	rw_fe_def d = {
	    .element = 0.0, .dt = 0.0, .start = 0.0, .speed = 0.0, .max_speed = 0.0, .accel = 0.0};
	return d;
}

rw_coupling_def rw_coupling_default_def(void)
{
	rw_coupling_def d = {.contact = RW_CONTACT_HERTZ,
	                     .irregularity = rw_irregularity_default_def()};
	return d;
}

static rw_status check_def(const rw_fe_def *d)
{
	if (rw_need_nonnegative(d->element, "element, m") ||
	    rw_need_nonnegative(d->dt, "time step, s") ||
	    (!(fabs(d->start) <= RW_FE_MAX_START) &&
	     rw_range("start, m %g: must be within %g of 0 (the window's element indices)",
	              d->start, RW_FE_MAX_START)) ||
	    rw_need_nonnegative(d->speed, "speed, m/s") ||
	    rw_need_nonnegative(d->max_speed, "max speed, m/s") ||
	    rw_need_nonnegative(d->accel, "acceleration, m/s^2"))
		return RW_ERR_RANGE;
	return RW_OK;
}

/* What the time domain cannot take of a track's structure: a layer's loss
 * factor (hysteretic damping is the frequency domain's) and a nonlinear
 * support law on a layered support (the laws act on the Winkler layer). */
static rw_status check_structure(const rw_track_def *d)
{
	const rw_layers *l = &d->layers;
	if (!l->enabled)
		return RW_OK;
	const struct {
		const rw_layer *layer;
		const char *name;
	} layers[3] = {{&l->pad, "pad"}, {&l->ballast, "ballast"}, {&l->subgrade, "subgrade"}};
	for (int i = 0; i < (l->ballast_mass > 0.0 ? 3 : 2); i++)
		if (layers[i].layer->loss_factor > 0.0)
			return rw_range("%s loss factor %g: the time domain needs viscous damping (give "
			                "damping_kNs_per_m)",
			                layers[i].name, layers[i].layer->loss_factor);
	const rw_support *s = &d->support;
	if (s->law != RW_SUPPORT_LINEAR || s->friction > 0.0)
		return rw_range("support law %s%s on a layered track: the nonlinear laws act on the "
		                "Winkler layer only (a linear support, no friction)",
		                s->law == RW_SUPPORT_TENSIONLESS ? "tensionless"
		                : s->law == RW_SUPPORT_HARDENING ? "hardening"
		                                                 : "linear",
		                s->friction > 0.0 ? " with friction" : "");
	return RW_OK;
}

/* How far the steady response reaches at speed v, with at least 5 % of
 * critical damping assumed so an undamped design speed still gives a size. */
static void steady_reach(const rw_beam *weak, double v, rw_window_reach *r)
{
	rw_beam b = *weak;
	b.damping = fmax(b.damping, 0.05 * rw_beam_critical_damping(&b));
	rw_steady st;
	if (rw_steady_init(&st, &b, v) != RW_OK) {
		r->ahead = r->behind = 20.0 * rw_beam_char_length(&b);
		r->shortest_wave = rw_beam_char_length(&b);
		return;
	}
	rw_steady_decay(&st, 1e-4, &r->ahead, &r->behind);
	double kmax = 0.0;
	for (int i = 0; i < 4; i++)
		kmax = fmax(kmax, fabs(st.root_re[i]));
	r->shortest_wave = kmax > 0.0 ? 2.0 * M_PI * st.length / kmax : HUGE_VAL;
}

/* The window's reach on the weakest beam of the track: the farther of at
 * rest and at vmax, the shortest wave at vmax. */
static rw_window_reach window_reach(const rw_track *track, double vmax)
{
	const rw_beam weak = rw_window_weakest_beam(&track->def);
	rw_window_reach r0, r1;
	steady_reach(&weak, 0.0, &r0);
	steady_reach(&weak, vmax, &r1);
	rw_window_reach r = {fmax(r0.ahead, r1.ahead), fmax(r0.behind, r1.behind),
	                     r1.shortest_wave};
	return r;
}

/* Lays the window out for the loads (and the model's excitations, whose
 * automatic step may be shorter than the rail's). */
static rw_status lay_out(rw_fe *fe, const rw_fe_def *def, double vmax)
{
	rw_rail_state *r = &fe->rail;
	const double length = rw_loads_length(&r->loads);
	const rw_window_reach reach = window_reach(&fe->track, vmax);
	rw_status st = rw_window_lay_out(&r->win, &fe->track, &reach, length, vmax, def->element,
	                                 def->dt, r->x);
	if (st != RW_OK || def->dt > 0.0)
		return st;
	const double limit = fe->model->ops->dt_limit(fe->model, &fe->track, vmax);
	if (r->win.dt <= limit)
		return RW_OK;
	return rw_window_lay_out(&r->win, &fe->track, &reach, length, vmax, def->element, limit,
	                         r->x);
}

/* Frees fe and its rail; its model only when it is fe's own. */
static void destroy(rw_fe *fe, bool with_model)
{
	if (!fe)
		return;
	rw_rail_state_free(&fe->rail);
	if (with_model && fe->model)
		fe->model->ops->destroy(fe->model);
	rw_free(fe);
}

/* Builds fe for track and loads at the time, place and speed of `old`, or
 * at rest in static equilibrium at def->start when old is NULL, with the
 * load model m (whose static loads `loads` are): fe owns m from the start
 * when old is NULL (and destroys it on failure), else old keeps it unless
 * this succeeds. */
static rw_status build(rw_fe **out, const rw_track *track, const rw_loads *loads,
                       const rw_fe_def *def, const rw_fe *old, rw_load_model *m)
{
	rw_status st = loads->wheel_count <= 0 ? RW_ERR_NO_WHEELS : check_def(def);
	if (st == RW_OK)
		st = check_structure(&track->def);
	rw_fe *fe = st == RW_OK ? rw_alloc_zero(1, sizeof *fe) : NULL;
	if (st == RW_OK && !fe)
		st = RW_ERR_NOMEM;
	if (st != RW_OK) {
		if (!old)
			m->ops->destroy(m); /* fe would have owned it */
		return st;
	}
	fe->track = *track;
	fe->def = *def;
	fe->model = m;
	fe->failed = old ? old->failed : RW_OK;
	rw_rail_state *r = &fe->rail;
	rw_rail_state_init(r, track, loads, old ? old->rail.x : def->start,
	                   old ? old->rail.v : def->speed, old ? old->rail.target : def->speed,
	                   old ? old->rail.accel : def->accel);
	r->t = old ? old->rail.t : 0.0;
	/* hardening needs a softer start than the track's softest modulus
	 * (rw_track_init checks it too; the copy here may have been changed) */
	if (r->nl.law == RW_SUPPORT_HARDENING &&
	    !(r->nl.k0 < rw_window_weakest_beam(&track->def).modulus)) {
		st = rw_range("hardening k0 %g N/m^2: must be below the smallest modulus %g N/m^2",
		              r->nl.k0, rw_window_weakest_beam(&track->def).modulus);
		goto fail;
	}
	const double vmax = fmax(def->max_speed, fmax(def->speed, r->target));
	/* a new model is attached to the window now, for its statics; old's
	 * only once nothing else can fail (attaching is all or nothing), so
	 * that a failed rebuild leaves it on old's window */
	if ((st = lay_out(fe, def, vmax)) != RW_OK || (st = rw_rail_state_alloc(r)) != RW_OK ||
	    (!old && (st = m->ops->attach(m, r)) != RW_OK))
		goto fail;
	if (old)
		rw_rail_state_transfer(r, &old->rail);
	else if ((st = rw_window_assemble(&r->win, true)) != RW_OK ||
	         (st = m->ops->statics(m, r)) != RW_OK)
		goto fail;
	if ((st = rw_window_assemble(&r->win, false)) != RW_OK ||
	    (old && (st = m->ops->attach(m, r)) != RW_OK))
		goto fail;
	rw_rail_state_begin(r);
	*out = fe;
	return RW_OK;
fail:
	destroy(fe, !old); /* old's model stays old's */
	return st;
}

rw_status rw_fe_create(rw_fe **out, const rw_track *track, const rw_loads *loads,
                       const rw_fe_def *def)
{
	*out = NULL;
	return build(out, track, loads, def, NULL, rw_constant_loads());
}

static rw_status create_coupled(rw_fe **out, const rw_track *track, const rw_vehicle_def *vdef,
                                const rw_vehicle *built, const rw_coupling_def *coupling,
                                const rw_fe_def *def)
{
	*out = NULL;
	rw_load_model *m;
	rw_loads loads;
	rw_status st = rw_coupled_vehicle_create(&m, vdef, built, coupling, track, &loads);
	if (st != RW_OK)
		return st;
	return build(out, track, &loads, def, NULL, m); /* fe owns m, even on failure */
}

rw_status rw_fe_create_coupled(rw_fe **out, const rw_track *track, const rw_vehicle_def *vehicle,
                               const rw_coupling_def *coupling, const rw_fe_def *def)
{
	return create_coupled(out, track, vehicle, NULL, coupling, def);
}

rw_status rw_fe_create_coupled_vehicle(rw_fe **out, const rw_track *track,
                                       const rw_vehicle *vehicle, const rw_coupling_def *coupling,
                                       const rw_fe_def *def)
{
	return create_coupled(out, track, NULL, vehicle, coupling, def);
}

/* Puts next in fe's place (fe's rail freed, its model too unless next
 * carries it on), keeping the counts of fe's steps and, when next did not
 * start again in static equilibrium, of fe's statics. */
static void replace(rw_fe *fe, rw_fe *next, bool new_statics)
{
	rw_rail_state *r = &next->rail;
	r->steps = fe->rail.steps;
	r->nl_steps = fe->rail.nl_steps;
	r->nl_iters = fe->rail.nl_iters;
	r->nl_most = fe->rail.nl_most;
	if (!new_statics)
		r->nl_statics = fe->rail.nl_statics;
	rw_rail_state_free(&fe->rail);
	if (fe->model != next->model)
		fe->model->ops->destroy(fe->model);
	*fe = *next;
	fe->rail.win.track = &fe->track; /* the copy's own */
	rw_free(next);
}

static rw_status set_coupling(rw_fe *fe, const rw_vehicle_def *vdef, const rw_vehicle *built,
                              const rw_coupling_def *coupling)
{
	rw_load_model *m = rw_constant_loads();
	rw_loads loads;
	rw_status st;
	if (vdef || built) {
		if ((st = rw_coupled_vehicle_create(&m, vdef, built, coupling, &fe->track, &loads)) !=
		    RW_OK)
			return st;
	} else if (fe->model->ops->vehicle(fe->model)) {
		rw_vehicle_static_loads(fe->model->ops->vehicle(fe->model), &loads);
	} else {
		loads = fe->rail.loads;
	}
	rw_fe_def def = fe->def;
	def.start = fe->rail.x;
	def.max_speed = fmax(def.max_speed, fe->rail.win.design_speed);
	rw_fe *next;
	if ((st = build(&next, &fe->track, &loads, &def, NULL, m)) != RW_OK)
		return st; /* build destroyed m */
	next->rail.t = fe->rail.t;
	next->rail.v = fe->rail.v;
	next->rail.target = fe->rail.target;
	next->rail.accel = fe->rail.accel;
	next->def = fe->def;
	replace(fe, next, true);
	return RW_OK;
}

rw_status rw_fe_set_coupling(rw_fe *fe, const rw_vehicle_def *vehicle,
                             const rw_coupling_def *coupling)
{
	return set_coupling(fe, vehicle, NULL, coupling);
}

rw_status rw_fe_set_coupling_vehicle(rw_fe *fe, const rw_vehicle *vehicle,
                                     const rw_coupling_def *coupling)
{
	return set_coupling(fe, NULL, vehicle, coupling);
}

void rw_fe_destroy(rw_fe *fe) { destroy(fe, true); }

/* Replaces fe's contents by a rebuild for another track or loads. */
static rw_status rebuild(rw_fe *fe, const rw_track *track, const rw_loads *loads)
{
	rw_fe *next;
	rw_fe_def def = fe->def;
	rw_status st = build(&next, track, loads, &def, fe, fe->model);
	if (st != RW_OK)
		return st;
	replace(fe, next, false);
	return RW_OK;
}

rw_status rw_fe_set_loads(rw_fe *fe, const rw_loads *loads)
{
	if (!fe->model->ops->loads_given)
		return RW_ERR_COUPLED;
	return rebuild(fe, &fe->track, loads);
}

rw_status rw_fe_set_track(rw_fe *fe, const rw_track *track)
{
	rw_loads l = fe->rail.loads;
	rw_status st = fe->model->ops->retrack(fe->model, track);
	if (st != RW_OK)
		return st;
	/* all or nothing: what the model had for the old track is kept until
	 * the rebuild has succeeded (making it again could fail for memory) */
	st = rebuild(fe, track, &l);
	fe->model->ops->retrack_end(fe->model, st == RW_OK);
	return st;
}

rw_status rw_fe_set_max_speed(rw_fe *fe, double max_speed)
{
	if (rw_need_nonnegative(max_speed, "max speed, m/s"))
		return RW_ERR_RANGE;
	fe->def.max_speed = max_speed;
	rw_loads l = fe->rail.loads;
	rw_track t = fe->track;
	return rebuild(fe, &t, &l);
}

rw_status rw_fe_update_loads(rw_fe *fe, const rw_loads *loads)
{
	rw_loads *now = &fe->rail.loads;
	if (!fe->model->ops->loads_given)
		return RW_ERR_COUPLED;
	if (loads->wheel_count != now->wheel_count)
		return rw_range("%d wheels for new loads on a vehicle of %d (rw_fe_set_loads "
		                "changes the vehicle)",
		                loads->wheel_count, now->wheel_count);
	for (int j = 0; j < loads->wheel_count; j++) {
		if (loads->wheels[j].offset != now->wheels[j].offset)
			return rw_range("wheel %d at %g m for new loads, not at the vehicle's %g m",
			                j + 1, loads->wheels[j].offset, now->wheels[j].offset);
		now->wheels[j].load = loads->wheels[j].load;
	}
	return RW_OK;
}

void rw_fe_set_speed(rw_fe *fe, double target)
{
	assert(isfinite(target) && target >= 0.0);
	fe->rail.target = target;
}

void rw_fe_set_accel(rw_fe *fe, double accel)
{
	assert(isfinite(accel) && accel >= 0.0);
	fe->rail.accel = accel;
}

rw_status rw_fe_step(rw_fe *fe, int steps)
{
	if (fe->failed != RW_OK)
		return fe->failed;
	rw_status st = fe->model->ops->step(fe->model, &fe->rail, steps);
	if (st == RW_OK && !rw_rail_state_finite(&fe->rail))
		st = RW_ERR_NONFINITE;
	/* a step too coarse for a vehicle's wheels is refused before anything
	 * moves; any other failure leaves a step half taken */
	if (st != RW_OK && st != RW_ERR_COARSE)
		fe->failed = st;
	return st;
}
