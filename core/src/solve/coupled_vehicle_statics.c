/* The coupled vehicle's static equilibrium at the start
 * (solve/coupled_vehicle.h): masses and contacts on the rail's static
 * compliance at the wheels (vehicle/statics.c), the rail under the forces
 * found, and on a nonlinear support Newton's method on rail and vehicle
 * together (solve/README.md). */
#include "solve/coupled_vehicle.h"

#include "model/check.h"

#include "beam/window.h"
#include "solve/rail_state.h"
#include "vehicle/statics.h"

#include <string.h>

/* The rail's compliance at the wheels under the window's factor (K or the
 * static tangent): its inverse of each wheel's shape, read at the others'. */
static void static_compliance(rw_coupled_vehicle *cp, const rw_rail_state *rail)
{
	const int nw = cp->nw, n = rw_rail_state_window(rail)->n;
	double *x = cp->scratch;
	for (int k = 0; k < nw; k++) {
		for (int a = 0; a < 4; a++)
			x[cp->first[k] + a] = cp->shape[k][a];
		rw_rail_state_solve(rail, x);
		for (int j = 0; j < nw; j++)
			cp->s[j * nw + k] =
			    rw_shape_dot(cp->shape[j], x, cp->first[j]) +
			    rw_coupled_clamped(cp, rw_rail_state_window(rail), j, k);
		memset(x, 0, (size_t)n * sizeof *x);
	}
}

/* The vehicle's equilibrium on the rail as the compliance s and the free
 * rail w0 give it, from the forces in unk + nv (z then F into unk). */
static rw_status equilibrium(rw_coupled_vehicle *cp)
{
	double slack[RW_MAX_WHEELS];
	for (int j = 0; j < cp->nw; j++)
		slack[j] = cp->irr_now[j] - cp->w0[j];
	return rw_vehicle_equilibrium(cp->veh, cp->law, cp->s, slack, cp->unk, cp->unk + cp->nv);
}

/* The statics on a nonlinear support, from the linear ones: Newton's
 * method on rail and vehicle together. Each iteration factors the tangent
 * at the rail's field u, so the rail at the wheels is w = N'(u + y0) + S_t
 * F with y0 = K_t^-1 (-K u - Q(u)); the vehicle and contacts are solved on
 * that, then u += K_t^-1 (-K u - Q(u) + N F), until that changes no
 * deflection by more than RW_SUPPORT_TOL of the peak. */
static rw_status support_statics(rw_coupled_vehicle *cp, rw_rail_state *rail)
{
	const int nv = cp->nv, nw = cp->nw, n = rw_rail_state_window(rail)->n;
	double *b0 = cp->b0, *y = cp->y0;
	for (int it = 1; it <= rw_rail_state_max_iter(rail); it++) {
		rw_status st = rw_rail_state_linearise(rail, b0);
		if (st != RW_OK)
			return st;
		static_compliance(cp, rail);
		memcpy(y, b0, (size_t)n * sizeof *y);
		rw_rail_state_solve(rail, y);
		const double *u = rw_rail_state_field(rail);
		for (int j = 0; j < nw; j++)
			cp->w0[j] = rw_shape_dot(cp->shape[j], u, cp->first[j]) +
			            rw_shape_dot(cp->shape[j], y, cp->first[j]);
		/* the vehicle on the linearised rail, from the forces so far */
		if ((st = equilibrium(cp)) != RW_OK)
			return st;
		const double *f = cp->unk + nv;
		for (int k = 0; k < nw; k++)
			for (int a = 0; a < 4; a++)
				b0[cp->first[k] + a] += f[k] * cp->shape[k][a];
		rw_rail_state_solve(rail, b0);
		rw_rail_state_move(rail, b0);
		rw_rail_state_statics_count(rail, it);
		if (rw_rail_state_peak(rail, b0) <= RW_SUPPORT_TOL * rw_rail_state_peak(rail, u))
			return RW_OK;
	}
	return RW_ERR_NOT_CONVERGED;
}

rw_status rw_coupled_statics(rw_load_model *m, rw_rail_state *rail)
{
	rw_coupled_vehicle *cp = (rw_coupled_vehicle *)m;
	const rw_vehicle *v = cp->veh;
	const int nv = cp->nv, nw = cp->nw;
	const double x = rw_rail_state_position(rail);
	cp->roll0 = x; /* the wheels' irregularities roll from here */
	if (!rw_coupled_locate_wheels(cp, rail, x))
		return rw_range("a wheel at %g m lies outside the window's contact zone", x);
	rw_coupled_irregularities(cp, rail, x);
	static_compliance(cp, rail);
	for (int k = 0; k < nw; k++)
		cp->w0[k] = 0.0;
	double f[RW_MAX_WHEELS], *z = cp->z;
	for (int j = 0; j < nw; j++)
		cp->unk[nv + j] = v->static_load[j];
	rw_status st = equilibrium(cp);
	if (st != RW_OK)
		return st;
	/* the rail under the forces found */
	rw_nodal load = {.count = 0};
	for (int k = 0; k < nw; k++)
		for (int a = 0; a < 4; a++) {
			load.idx[load.count] = cp->first[k] + a;
			load.val[load.count++] = cp->unk[nv + k] * cp->shape[k][a];
		}
	rw_rail_state_rest(rail, &load);
	if (rw_rail_state_law_at_rest(rail) && (st = support_statics(cp, rail)) != RW_OK)
		return st;
	memcpy(z, cp->unk, (size_t)nv * sizeof *z);
	memcpy(f, cp->unk + nv, (size_t)nw * sizeof *f);
	memset(cp->zd, 0, (size_t)nv * sizeof *cp->zd);
	memset(cp->dz, 0, (size_t)nv * sizeof *cp->dz);
	for (int j = 0; j < nw; j++)
		cp->static_load[j] = f[j];
	rw_coupled_record(cp, rail, f, x);
	return RW_OK;
}
