/* The vehicle of masses and springs behind the load-model table
 * (solve/load_model.h): made from its definition and the coupling's,
 * attached to the rail's window, its wheels on the rail, the automatic
 * step its excitations need, and what it reads out. Its step and its
 * statics are coupled_vehicle_step.c and coupled_vehicle_statics.c. */
#include "solve/coupled_vehicle.h"

#include "model/check.h"

#include "beam/window.h"
#include "excite/fra.h"
#include "numeric/band.h"
#include "solve/rail_state.h"
#include "vehicle/contact.h"
#include "vehicle/multibody.h"

#include <math.h>
#include <string.h>

/* ------------------------------------------------- the wheels on the rail */

bool rw_coupled_locate_wheels(rw_coupled_vehicle *cp, const rw_rail_state *rail, double x)
{
	const rw_window *w = rw_rail_state_window(rail);
	const rw_loads *loads = rw_rail_state_loads(rail);
	for (int j = 0; j < cp->nw; j++) {
		int e;
		double s;
		if (!rw_window_locate(w, x + loads->wheels[j].offset, &e, &s) ||
		    e >= w->elems - 1 || 2 * e < cp->zone[j] || 2 * e + 4 > cp->zone[j] + cp->zone_len)
			return false;
		cp->first[j] = 2 * e;
		cp->at[j] = s * w->h;
		rw_window_shape(w, s, cp->shape[j]);
	}
	return true;
}

void rw_coupled_irregularities(rw_coupled_vehicle *cp, const rw_rail_state *rail, double x)
{
	const rw_loads *loads = rw_rail_state_loads(rail);
	for (int j = 0; j < cp->nw; j++) {
		double xj = x + loads->wheels[j].offset;
		cp->rail_irr[j] = cp->irr ? rw_irregularity_rail(cp->irr, xj) : 0.0;
		cp->wheel_irr[j] = cp->irr ? rw_irregularity_wheel(cp->irr, j, x - cp->roll0,
		                                                   cp->veh->wheel_radius)
		                           : 0.0;
		cp->irr_now[j] = cp->rail_irr[j] + cp->wheel_irr[j];
	}
}

void rw_coupled_record(rw_coupled_vehicle *cp, rw_rail_state *rail, const double *f, double x)
{
	const rw_vehicle *v = cp->veh;
	for (int j = 0; j < cp->nw; j++) {
		cp->force[j] = f[j];
		double d = cp->z[v->wheel_dof[j]] - cp->w0[j] + cp->irr_now[j];
		for (int k = 0; k < cp->nw; k++)
			d -= cp->s[j * cp->nw + k] * f[k];
		cp->comp[j] = d;
		cp->rail_w[j] = cp->z[v->wheel_dof[j]] + cp->irr_now[j] - d;
	}
	rw_rail_state_set_loads(rail, f, x);
}

/* -------------------------------------------------------------- attach */

static void free_columns(rw_coupled_vehicle *cp)
{
	rw_free(cp->col_mem);
	rw_free(cp->cols);
	rw_free(cp->slot_of);
	rw_free(cp->scratch_mem);
	cp->cols = NULL;
	cp->col_mem = NULL;
	cp->slot_of = NULL;
	cp->scratch_mem = cp->scratch = cp->b0 = cp->y0 = NULL;
	cp->slots = cp->slot_of_n = 0;
}

static rw_status attach(rw_load_model *m, const rw_rail_state *rail)
{
	rw_coupled_vehicle *cp = (rw_coupled_vehicle *)m;
	const rw_window *win = rw_rail_state_window(rail);
	const rw_loads *loads = rw_rail_state_loads(rail);
	/* all or nothing: a failure leaves cp attached as it was */
	/* the stride's elements and one more a wheel between shifts (two
	 * elements when the window moves one at a time) */
	const int n = win->n, zone = RW_ZONE(win->stride), slots = 2 * (win->stride + 2) * cp->nw + 8;
	const size_t vec = (size_t)n + 2 * RW_BAND_PAD;
	rw_column *cols = rw_alloc_zero((size_t)slots, sizeof *cols);
	double *col_mem = rw_alloc_array((size_t)slots * (size_t)zone * (size_t)cp->nw, sizeof *col_mem);
	int *slot_of = rw_alloc_array((size_t)n, sizeof *slot_of);
	double *scratch = rw_alloc_zero(3 * vec, sizeof *scratch);
	if (!cols || !col_mem || !slot_of || !scratch) {
		rw_free(cols);
		rw_free(col_mem);
		rw_free(slot_of);
		rw_free(scratch);
		return RW_ERR_NOMEM;
	}
	free_columns(cp);
	cp->zone_len = zone;
	cp->slots = slots;
	cp->cols = cols;
	cp->col_mem = col_mem;
	cp->slot_of = slot_of;
	for (int i = 0; i < cp->slots; i++)
		cp->cols[i].val = cp->col_mem + (size_t)i * (size_t)zone * (size_t)cp->nw;
	for (int j = 0; j < cp->nw; j++) {
		int e = (int)floor((win->lead_at + loads->wheels[j].offset) / win->h);
		cp->zone[j] = 2 * (e - 2);
	}
	cp->scratch_mem = scratch;
	cp->scratch = scratch + RW_BAND_PAD;
	cp->b0 = scratch + vec + RW_BAND_PAD;
	cp->y0 = scratch + 2 * vec + RW_BAND_PAD;
	cp->slot_of_n = n;
	for (int i = 0; i < cp->slots; i++)
		cp->cols[i].dof = -1;
	for (int i = 0; i < cp->slot_of_n; i++)
		cp->slot_of[i] = -1;
	cp->version = win->version;
	cp->dt = 0.0; /* the step matrix is rebuilt for the window's dt */
	return RW_OK;
}

/* -------------------------------------------------------- irregularities */

/* The irregularities of cp's definition for track's joints (NULL: none). */
static rw_status make_irregularity(const rw_coupled_vehicle *cp, const rw_track *track,
                                   rw_irregularity **out)
{
	*out = NULL;
	if (!rw_irregularity_any(&cp->def.irregularity))
		return RW_OK;
	return rw_irregularity_create(out, &cp->def.irregularity, &track->def.joints);
}

static rw_status retrack(rw_load_model *m, const rw_track *track)
{
	rw_coupled_vehicle *cp = (rw_coupled_vehicle *)m;
	rw_irregularity *irr;
	rw_status st = make_irregularity(cp, track, &irr);
	if (st != RW_OK)
		return st;
	cp->replaced = cp->irr;
	cp->irr = irr;
	return RW_OK;
}

static void retrack_end(rw_load_model *m, bool commit)
{
	rw_coupled_vehicle *cp = (rw_coupled_vehicle *)m;
	if (!commit) {
		rw_irregularity *made = cp->irr;
		cp->irr = cp->replaced;
		cp->replaced = made;
	}
	rw_irregularity_destroy(cp->replaced);
	cp->replaced = NULL;
}

/* ------------------------------------------------------------ the step */

/* The stiffest beam the track offers: it sets the highest P2 frequency. */
static rw_beam stiffest_beam(const rw_track_def *d)
{
	double k = d->random.enabled ? d->random.hi : d->modulus;
	for (int i = 0; i < d->segment_count && !d->random.enabled; i++)
		k = fmax(k, d->segments[i].modulus);
	if (d->joints.spacing > 0.0)
		k *= fmax(1.0, d->joints.bar);
	rw_beam b = {d->rail.ei, d->rail.mass + d->added_mass, k, d->damping};
	return b;
}

/* The largest step that resolves what excites the vehicle at speed vmax:
 * 20 steps a period of the wheelsets' P2 bounce on the stiffest track, of
 * each wheel harmonic, of the rail's wave and of the shortest random
 * wavelength; for an impact 1e-4 s and at most a twentieth of the time a
 * flat takes to pass; ten steps over a measured profile's shortest
 * interval. The rigid-track modes of the
 * wheelsets on the contact springs are not among them: on the rail they
 * become the P2 bounce, and the stiffer P1 of wheel and rail masses on the
 * contact spring matters only in an impact. */
static double dt_limit(const rw_load_model *m, const rw_track *track, double vmax)
{
	const rw_coupled_vehicle *cp = (const rw_coupled_vehicle *)m;
	const rw_irregularity_def *d = &cp->def.irregularity;
	const rw_vehicle *v = cp->veh;
	const rw_beam stiff = stiffest_beam(&track->def);
	double top = 0.0; /* Hz */
	for (int j = 0; j < v->wheels; j++) {
		double k_contact = rw_hertz_linear_stiffness(v->hertz, v->static_load[j]);
		top = fmax(top, rw_p2_frequency(&stiff, v->mass[v->wheel_dof[j]], k_contact));
	}
	const double roll = vmax / (2.0 * M_PI * v->wheel_radius); /* Hz per order */
	for (int i = 0; i < d->harmonic_count; i++)
		top = fmax(top, d->harmonics[i].order * roll);
	if (d->rail_amplitude != 0.0 && d->rail_wavelength > 0.0)
		top = fmax(top, vmax / d->rail_wavelength);
	if (d->track_class > 0)
		top = fmax(top, vmax / RW_FRA_LAMBDA_MIN);
	double dt = 1.0 / (20.0 * top);
	if (d->flat_wheel >= 0 || d->joint_dip != 0.0)
		dt = fmin(dt, 1e-4);
	/* a flat's impact lasts the time the wheel takes to roll over it */
	if (d->flat_wheel >= 0 && vmax > 0.0)
		dt = fmin(dt, d->flat_length / (20.0 * vmax));
	/* a measured profile bends at every sample: ten steps over the
	 * shortest interval */
	for (int i = 1; i < d->profile_count && vmax > 0.0; i++)
		dt = fmin(dt, (d->profile_x[i] - d->profile_x[i - 1]) / (10.0 * vmax));
	return dt;
}

/* ------------------------------------------------------------ read-outs */

static const rw_vehicle *vehicle(const rw_load_model *m)
{
	return ((const rw_coupled_vehicle *)m)->veh;
}

static void wheel_state(const rw_load_model *m, const rw_rail_state *rail, int j,
                        rw_wheel_state *out)
{
	(void)rail;
	const rw_coupled_vehicle *cp = (const rw_coupled_vehicle *)m;
	out->force = cp->force[j];
	out->compression = cp->comp[j];
	out->wheel_z = cp->z[cp->veh->wheel_dof[j]];
	out->rail_w = cp->rail_w[j];
	out->rail_irregularity = cp->rail_irr[j];
	out->wheel_irregularity = cp->wheel_irr[j];
	out->static_load = cp->static_load[j];
}

static int vehicle_state(const rw_load_model *m, double *z, double *zd, int cap)
{
	const rw_coupled_vehicle *cp = (const rw_coupled_vehicle *)m;
	for (int i = 0; i < cp->nv && i < cap; i++) {
		if (z)
			z[i] = cp->z[i];
		if (zd)
			zd[i] = cp->zd[i];
	}
	return cp->nv;
}

static rw_irregularity *irregularity(const rw_load_model *m)
{
	return ((const rw_coupled_vehicle *)m)->irr;
}

/* The s the wheel irregularities are evaluated at (rw_coupled_irregularities). */
static double rolled(const rw_load_model *m, double x)
{
	return x - ((const rw_coupled_vehicle *)m)->roll0;
}

static void stats(const rw_load_model *m, rw_fe_stats *out)
{
	const rw_coupled_vehicle *cp = (const rw_coupled_vehicle *)m;
	out->contact_solves = cp->contact_solves;
	out->contact_iters = cp->contact_iters;
	out->contact_most = cp->contact_most;
}

/* --------------------------------------------------------- create, destroy */

static void destroy(rw_load_model *m)
{
	rw_coupled_vehicle *cp = (rw_coupled_vehicle *)m;
	if (!cp)
		return;
	free_columns(cp);
	rw_irregularity_destroy(cp->irr);
	rw_irregularity_destroy(cp->replaced);
	rw_vehicle_destroy(cp->veh);
	rw_free(cp->prof);
	rw_free(cp->mem);
	rw_free(cp->piv);
	rw_free(cp->av_piv);
	rw_free(cp);
}

static const rw_load_model_ops ops = {
    .name = "coupled vehicle",
    .loads_given = false,
    .dt_limit = dt_limit,
    .attach = attach,
    .statics = rw_coupled_statics,
    .step = rw_coupled_step,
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

static rw_status copy_profile(rw_coupled_vehicle *cp)
{
	rw_irregularity_def *d = &cp->def.irregularity;
	if (d->profile_count <= 0) {
		d->profile_count = 0;
		d->profile_x = d->profile_z = NULL;
		return RW_OK;
	}
	if (!d->profile_x || !d->profile_z)
		return rw_range("measured profile of %d points without its points",
		                d->profile_count);
	const size_t n = (size_t)d->profile_count;
	cp->prof = rw_alloc_array(2 * n, sizeof *cp->prof);
	if (!cp->prof)
		return RW_ERR_NOMEM;
	memcpy(cp->prof, d->profile_x, n * sizeof *cp->prof);
	memcpy(cp->prof + n, d->profile_z, n * sizeof *cp->prof);
	d->profile_x = cp->prof;
	d->profile_z = cp->prof + n;
	return RW_OK;
}

/* A flat on a wheel the vehicle has, shorter than its circumference; a
 * positive mean static load. */
static rw_status check_vehicle(const rw_coupled_vehicle *cp)
{
	const rw_vehicle *v = cp->veh;
	const rw_irregularity_def *ir = &cp->def.irregularity;
	if (ir->flat_wheel >= cp->nw)
		return rw_range("flat on wheel %d of a vehicle of %d", ir->flat_wheel + 1, cp->nw);
	if (ir->flat_wheel >= 0 && !(ir->flat_length < 2.0 * M_PI * v->wheel_radius))
		return rw_range("flat length %g m: shorter than the wheel's circumference %g m",
		                ir->flat_length, 2.0 * M_PI * v->wheel_radius);
	if (!(cp->mean_load > 0.0))
		return rw_range("the wheels' mean static load %g N: must be positive",
		                cp->mean_load);
	return RW_OK;
}

/* The vehicle's matrices and scratch, one block, and Newton's problems
 * on it. */
static rw_status alloc_vehicle(rw_coupled_vehicle *cp)
{
	const size_t nv = (size_t)cp->nv, nw = (size_t)cp->nw, ld = nv + nw;
	cp->mem = rw_alloc_zero(2 * nv * nv + 5 * nv + ld * ld + 4 * ld + nv * nw + 2 * nw * nw,
	                        sizeof(double));
	cp->piv = rw_alloc_zero(ld, sizeof *cp->piv);
	cp->av_piv = rw_alloc_zero(nv, sizeof *cp->av_piv);
	if (!cp->mem || !cp->piv || !cp->av_piv)
		return RW_ERR_NOMEM;
	double *p = cp->mem;
	cp->av = p, p += nv * nv;
	cp->z = p, p += nv;
	cp->zd = p, p += nv;
	cp->dz = p, p += nv;
	cp->b = p, p += nv;
	cp->jac = p, p += ld * ld;
	cp->res = p, p += ld;
	cp->step = p, p += ld;
	cp->trial = p, p += ld;
	cp->unk = p, p += ld;
	cp->av_lu = p, p += nv * nv;
	cp->hcol = p, p += nv * nw;
	cp->h = p, p += nw * nw;
	cp->t = p, p += nw * nw;
	cp->yv = p;
	/* done when a full step changes no displacement by more than
	 * RW_CONTACT_TOL of the mean static compression and no force by more
	 * than that share of the mean static load */
	rw_newton nt = {.n = cp->nv + cp->nw,
	                .nx = cp->nv,
	                .tol_x = RW_CONTACT_TOL * cp->mean_comp,
	                .tol_f = RW_CONTACT_TOL * cp->mean_load,
	                .max_iter = RW_CONTACT_MAX_ITER,
	                .jac = cp->jac,
	                .res = cp->res,
	                .step = cp->step,
	                .trial = cp->trial,
	                .piv = cp->piv};
	cp->nt_system = nt;
	nt.n = cp->nw;
	nt.nx = 0;
	cp->nt_contacts = nt;
	return RW_OK;
}

rw_status rw_coupled_vehicle_create(rw_load_model **out, const rw_vehicle_def *vdef,
                                    const rw_vehicle *built, const rw_coupling_def *cdef,
                                    const rw_track *track, rw_loads *static_loads)
{
	*out = NULL;
	if (cdef->contact != RW_CONTACT_HERTZ && cdef->contact != RW_CONTACT_LINEAR)
		return rw_range("contact law %d: Hertz or linear", (int)cdef->contact);
	rw_coupled_vehicle *cp = rw_alloc_zero(1, sizeof *cp);
	if (!cp)
		return RW_ERR_NOMEM;
	cp->model.ops = &ops;
	cp->def = *cdef;
	rw_status st = vdef ? rw_vehicle_create(&cp->veh, vdef) : rw_vehicle_copy(&cp->veh, built);
	if (st == RW_OK)
		st = copy_profile(cp);
	if (st == RW_OK)
		st = make_irregularity(cp, track, &cp->irr);
	if (st != RW_OK) {
		destroy(&cp->model);
		return st;
	}
	const rw_vehicle *v = cp->veh;
	cp->nv = v->n;
	cp->nw = v->wheels;
	double sum = 0.0;
	for (int j = 0; j < cp->nw; j++) {
		cp->law[j] = rw_contact_make(cdef->contact, v->hertz, v->static_load[j]);
		sum += v->static_load[j];
	}
	cp->mean_load = sum / cp->nw;
	cp->mean_comp = rw_hertz_compression(v->hertz, cp->mean_load);
	if ((st = check_vehicle(cp)) != RW_OK || (st = alloc_vehicle(cp)) != RW_OK) {
		destroy(&cp->model);
		return st;
	}
	for (int i = 0; i < v->spring_count; i++)
		cp->friction = cp->friction || v->springs[i].friction > 0.0;
	for (int j = 0; j < cp->nw; j++)
		cp->force[j] = cp->static_load[j] = v->static_load[j];
	rw_vehicle_static_loads(v, static_loads);
	*out = &cp->model;
	return RW_OK;
}
