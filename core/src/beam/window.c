/* The rail's moving window of elements: its size, the assembly of the
 * rail's and the foundation's element matrices (beam/structure.h) and
 * their factorisation, the shift by one element, and the loads on it. */
#include "beam/window.h"
#include "model/check.h"

#include "railwave/alloc.h"

#include "beam/structure.h"
#include "numeric/element.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct sponge_ctx {
	double back_end, front_start; /* m, window coordinates */
	double back_len, front_len, c;
} sponge_ctx;

/* Damping layers: zero inside, rising as the square of the depth into the
 * layer, so waves enter without reflecting from an abrupt change. */
static double sponge(const void *ctx, double x)
{
	const sponge_ctx *s = ctx;
	if (x < s->back_end) {
		double d = (s->back_end - x) / s->back_len;
		return s->c * d * d;
	}
	if (x > s->front_start) {
		double d = (x - s->front_start) / s->front_len;
		return s->c * d * d;
	}
	return 0.0;
}

/* ------------------------------------------------------------------ ring */

/* Track element matrices live in a ring indexed by the global element
 * number, so a shift computes one new element and moves nothing. */
static double *slot_k(const rw_window *w, long g) { return w->elem_k + 16 * rw_window_slot(w, g); }
static double *slot_c(const rw_window *w, long g) { return w->elem_c + 16 * rw_window_slot(w, g); }

static void compute_track_element(rw_window *w, long global_elem)
{
	double xa = w->origin + (double)global_elem * w->h;
	w->foundation->element(w->track, w->rail, xa, w->h, slot_k(w, global_elem),
	                       slot_c(w, global_elem));
	if (w->quad)
		rw_support_quad_make(w->track, w->rail, xa, w->h,
		                     w->quad + rw_window_slot(w, global_elem));
}

/* The front node is clamped at zero: the element added ahead at a shift
 * then joins two nodes at rest and brings no energy with it. (A free front
 * end whose new node starts at zero pumps energy into the mesh's shortest
 * waves at every shift, which grows without bound.) */
static void clamp_front(const rw_window *w, double *rows)
{
	const int n = w->n;
	for (int i = n - 2; i < n; i++)
		for (int dd = -RW_BAND_HALF; dd <= RW_BAND_HALF; dd++) {
			if (i + dd < 0 || i + dd >= n)
				continue;
			rows[i * RW_BAND_ROW + RW_BAND_HALF + dd] = 0.0;
			rows[(i + dd) * RW_BAND_ROW + RW_BAND_HALF - dd] = 0.0;
		}
}

rw_status rw_window_assemble(rw_window *w, bool static_only)
{
	const int n = w->n;
	const double a0 = 4.0 / (w->dt * w->dt), a1 = 2.0 / w->dt;
	const rw_track_def *d = &w->track->def;
	double kb[16], me[16], gram[16];
	w->rail->matrices(d, w->h, kb, me);
	/* a uniform damping (the support's friction's, beam/support_law.h) in
	 * the step matrix alone: the integral of N_a N_b of w's shapes, scaled;
	 * the consistent mass of rail and track over its mass per metre for a
	 * rail whose mass matrix is m times that (no rotary inertia) */
	const double *pattern = me;
	double extra = w->extra_damping / (d->rail.mass + d->added_mass);
	if (w->rail->w_gram && extra > 0.0) {
		w->rail->w_gram(d, w->h, gram);
		pattern = gram;
		extra = w->extra_damping;
	}
	memset(w->krow, 0, (size_t)n * RW_BAND_ROW * sizeof(double));
	memset(w->mrow, 0, (size_t)n * RW_BAND_ROW * sizeof(double));
	memset(w->keff, 0, (size_t)n * RW_BAND_ROW * sizeof(double));
	for (int e = 0; e < w->elems; e++) {
		const double *ke = slot_k(w, w->base + e), *ce = slot_c(w, w->base + e);
		const double *se = w->elem_s + 16 * e;
		double k[16], eff[16];
		for (int a = 0; a < 16; a++) {
			k[a] = kb[a] + ke[a];
			eff[a] = static_only ? k[a] : k[a] + a0 * me[a] + a1 * (ce[a] + se[a]);
		}
		if (extra > 0.0 && !static_only)
			for (int a = 0; a < 16; a++)
				eff[a] += a1 * extra * pattern[a];
		rw_band_add_element(w->krow, 2 * e, k, -2.0);
		rw_band_add_element(w->mrow, 2 * e, me, 4.0 / w->dt);
		rw_band_add_element(w->keff, 2 * e, eff, 1.0);
	}
	if (w->seats.on)
		rw_seats_assemble(w, static_only, w->keff, w->krow);
	clamp_front(w, w->krow);
	clamp_front(w, w->mrow);
	clamp_front(w, w->keff);
	w->keff[(n - 2) * RW_BAND_ROW + RW_BAND_HALF] = 1.0;
	w->keff[(n - 1) * RW_BAND_ROW + RW_BAND_HALF] = 1.0;
	w->version++;
	return rw_twisted_factor(&w->tw, w->keff) < 0
	           ? RW_OK
	           : rw_range("the window's matrix has a zero or negative pivot (element %g m, "
	                      "time step %g s)",
	                      w->h, w->dt);
}

rw_status rw_window_factor_tangent(rw_window *w, const rw_support_model *m, const double *u)
{
	const int n = w->n;
	for (int i = 0; i < n * RW_BAND_ROW; i++)
		w->keff[i] = -0.5 * w->krow[i]; /* K, exactly: krow is -2 K */
	rw_support_add_tangent(m, w, u, w->keff);
	clamp_front(w, w->keff);
	w->keff[(n - 2) * RW_BAND_ROW + RW_BAND_HALF] = 1.0;
	w->keff[(n - 1) * RW_BAND_ROW + RW_BAND_HALF] = 1.0;
	w->version++;
	return rw_twisted_factor(&w->tw, w->keff) < 0
	           ? RW_OK
	           : rw_range("the window's matrix has a zero or negative pivot (element %g m, "
	                      "time step %g s)",
	                      w->h, w->dt);
}

/* ------------------------------------------------------------ sizing */

rw_beam rw_window_weakest_beam(const rw_track_def *d)
{
	double k = d->random.enabled ? d->random.lo : d->modulus;
	double c = d->damping;
	for (int i = 0; i < d->segment_count; i++) {
		if (!d->random.enabled)
			k = fmin(k, d->segments[i].modulus);
		if (d->segments[i].damping >= 0.0)
			c = fmin(c, d->segments[i].damping);
	}
	if (d->joints.spacing > 0.0)
		k *= fmin(1.0, fmin(d->joints.dip, d->joints.bar));
	if (d->layers.enabled) /* the layers' own damping, not the Winkler layer's */
		return rw_seats_equivalent_beam(d, k);
	rw_beam b = {d->rail.ei, d->rail.mass + d->added_mass, k, c};
	return b;
}

/* The largest modulus the track reaches (as rw_window_weakest_beam the
 * smallest). */
static double stiffest_modulus(const rw_track_def *d)
{
	double k = d->random.enabled ? d->random.hi : d->modulus;
	for (int i = 0; i < d->segment_count && !d->random.enabled; i++)
		k = fmax(k, d->segments[i].modulus);
	if (d->joints.spacing > 0.0)
		k *= fmax(1.0, fmax(d->joints.dip, d->joints.bar));
	return k;
}

double rw_window_track_period(const rw_track_def *d)
{
	if (!d->layers.enabled) {
		const rw_beam weak = rw_window_weakest_beam(d);
		return 2.0 * M_PI * sqrt(weak.mass / weak.modulus);
	}
	return 2.0 * M_PI / rw_seats_top_frequency(d, stiffest_modulus(d));
}

static bool discrete_sleepers(const rw_track_def *d)
{
	return d->layers.enabled && d->layers.sleepers == RW_SLEEPERS_DISCRETE;
}

void rw_fe_limits(const rw_track *track, double max_speed, double h, double *h_max, double *dt_max)
{
	const rw_beam weak = rw_window_weakest_beam(&track->def);
	double hm = 0.25 * rw_beam_char_length(&weak);
	if (track->def.random.enabled)
		hm = fmin(hm, 0.5 * track->def.random.corr);
	if (discrete_sleepers(&track->def)) /* a sleeper an element at most */
		hm = fmin(hm, track->def.sleeper_spacing);
	double dm = rw_window_track_period(&track->def) / 8.0;
	double hh = h > 0.0 ? h : hm;
	if (max_speed > 0.0)
		dm = fmin(dm, hh / max_speed);
	*h_max = hm;
	*dt_max = dm;
}

/* On discrete sleepers: an automatic element made to divide the spacing
 * d (k elements a bay, h no longer than asked), a given one when it does
 * within 1e-9 (made exact); then the mesh has the sleepers on its nodes
 * (its origin within an element of 0) and moves a bay at a time. A given
 * element that does not divide the spacing keeps origin 0: the sleepers
 * fall inside elements, a different place in each after a shift. */
static void align_to_sleepers(rw_window *w, const rw_track_def *d, bool given)
{
	const double sp = d->sleeper_spacing, ratio = sp / w->h;
	double k = given ? round(ratio) : ceil(ratio * (1.0 - 1e-12));
	if (k < 1.0 || (given && !(fabs(ratio - k) <= 1e-9 * k)) || !(k <= RW_WINDOW_MAX_ELEMENTS))
		return;
	w->h = sp / k;
	w->stride = (int)k;
	const double off = d->layers.sleeper_offset, cell = floor(off / w->h);
	w->origin = off - cell * w->h;
	if (!(w->origin >= 0.0 && w->origin < w->h)) /* rounding at the edge of a cell */
		w->origin = 0.0;
	w->sleeper_node = (long)round((off - w->origin) / w->h);
}

rw_status rw_window_lay_out(rw_window *w, const rw_track *track, const rw_window_reach *reach,
                            double length, double vmax, double element, double step, double x)
{
	memset(w, 0, sizeof *w);
	w->track = track;
	w->rail = rw_rail_of(&track->def);
	w->foundation = rw_foundation_of(&track->def);
	w->uniform = rw_track_is_uniform(track);
	const rw_beam weak = rw_window_weakest_beam(&track->def);
	const double len = rw_beam_char_length(&weak);
	w->design_speed = vmax;
	const double ahead = reach->ahead, behind = reach->behind;

	const rw_random *rnd = &track->def.random;
	double h = fmin(0.1, fmin(len / 10.0, reach->shortest_wave / 20.0));
	if (rnd->enabled)
		h = fmin(h, rnd->corr / 4.0);
	w->h = element > 0.0 ? element : h;
	w->stride = 1;
	w->sleeper_node = -1;
	if (discrete_sleepers(&track->def))
		align_to_sleepers(w, &track->def, element > 0.0);
	double dt = step;
	if (!(dt > 0.0)) {
		/* 20 steps a period of the rail (and sleepers) on the support; on
		 * layers at least the 8 of the limit of their highest mode, which
		 * the vehicle's excitations barely reach (beam/README.md) */
		dt = fmin(5e-4, 2.0 * M_PI * sqrt(weak.mass / weak.modulus) / 20.0);
		if (track->def.layers.enabled)
			dt = fmin(dt, rw_window_track_period(&track->def) / 8.0);
		if (vmax > 0.0)
			dt = fmin(dt, fmin(len / (40.0 * vmax), w->h / vmax));
	}
	w->dt = dt;
	double h_max, dt_max;
	rw_fe_limits(track, vmax, w->h, &h_max, &dt_max);
	if (w->h > h_max * (1.0 + 1e-12) || w->dt > dt_max * (1.0 + 1e-12))
		return RW_ERR_COARSE;
	w->sponge_back = w->sponge_front = fmax(2.0 * len, 1.0);
	w->sponge_c = 2.0 * rw_beam_critical_damping(&weak);
	w->extra_damping = rw_support_model_of(&track->def).shift;

	const double span = w->sponge_back + behind + length + ahead + w->sponge_front;
	/* compared before the conversion: a tiny element must not overflow it;
	 * the lead moves over a stride between shifts */
	const double elems = ceil(span / w->h) + 1.0 + w->stride;
	if (!(elems <= RW_WINDOW_MAX_ELEMENTS))
		return RW_ERR_TOO_LARGE;
	w->elems = (int)elems;
	w->n = 2 * (w->elems + 1);
	const double back = w->sponge_back + behind + length;
	w->base = (long)floor((x - back - w->origin) / w->h);
	w->lead_at = back + w->h; /* shift once the lead is a stride past this */
	w->seats.on = track->def.layers.enabled;
	w->seats.discrete = discrete_sleepers(&track->def);
	w->seats.on_nodes = !w->seats.discrete || w->sleeper_node >= 0;
	w->seats.two = track->def.layers.ballast_mass > 0.0;
	/* one set of layers for all on uniform track, but where the sleepers
	 * lie inside elements, each at its own place in its element */
	w->seats.shared = w->uniform && (!w->seats.discrete || w->sleeper_node >= 0);
	w->seats.cap = rw_seats_capacity(track, w->elems, w->h);
	/* the seats look the same after a shift on uniform track, smeared or
	 * on the nodes a bay apart */
	w->invariant = w->uniform && (!w->seats.discrete || w->sleeper_node >= 0);
	return RW_OK;
}

/* The damping layers, fixed in window coordinates. */
static void window_sponge(rw_window *w)
{
	const double total = w->elems * w->h;
	sponge_ctx s = {w->sponge_back, total - w->sponge_front, w->sponge_back, w->sponge_front,
	                w->sponge_c};
	for (int e = 0; e < w->elems; e++)
		rw_element_integrate(sponge, &s, w->rail->shape, &w->track->def, NULL, 0, e * w->h,
		                     w->h, w->elem_s + 16 * e);
}

rw_status rw_window_alloc(rw_window *w)
{
	const size_t n = (size_t)w->n;
	const size_t band = n * RW_BAND_ROW, fac = rw_twisted_size(w->n);
	const size_t ecount = w->uniform ? 1 : (size_t)w->elems;
	const size_t total = 3 * band + fac + 2 * 16 * ecount + 16 * (size_t)w->elems;
	w->mem = rw_alloc_zero(total, sizeof(double));
	if (!w->mem)
		return RW_ERR_NOMEM;
	double *p = w->mem;
	w->krow = p;
	p += band;
	w->mrow = p;
	p += band;
	w->keff = p;
	p += band;
	rw_twisted_init(&w->tw, w->n, p);
	p += fac;
	w->elem_k = p;
	p += 16 * ecount;
	w->elem_c = p;
	p += 16 * ecount;
	w->elem_s = p;
	if (!rw_track_is_linear(w->track)) {
		w->quad = rw_alloc_zero(ecount, sizeof *w->quad);
		if (!w->quad)
			return RW_ERR_NOMEM;
	}
	if (w->seats.on) {
		const size_t cap = (size_t)w->seats.cap;
		w->seats.seat = rw_alloc_zero(cap, sizeof *w->seats.seat);
		w->seats.coef = rw_alloc_zero(w->seats.shared ? 1 : cap, sizeof *w->seats.coef);
		if (!w->seats.seat || !w->seats.coef)
			return RW_ERR_NOMEM;
	}
	window_sponge(w);
	if (w->uniform)
		compute_track_element(w, 0);
	else
		for (long e = w->base; e < w->base + w->elems; e++)
			compute_track_element(w, e);
	rw_seats_fill(w);
	return RW_OK;
}

void rw_window_free(rw_window *w)
{
	rw_free(w->mem);
	rw_free(w->quad);
	rw_free(w->seats.seat);
	rw_free(w->seats.coef);
	w->mem = NULL;
	w->quad = NULL;
	w->seats.seat = NULL;
	w->seats.coef = NULL;
}

rw_status rw_window_shift(rw_window *w)
{
	w->base += w->stride;
	rw_seats_shift(w, w->stride, w->invariant);
	if (w->invariant)
		return RW_OK;
	if (!w->uniform)
		for (int k = w->stride; k > 0; k--)
			compute_track_element(w, w->base + w->elems - k);
	return rw_window_assemble(w, false);
}

/* ------------------------------------------------------------- loads */

bool rw_window_locate(const rw_window *w, double x, int *e, double *s)
{
	double local = (x - rw_window_x0(w)) / w->h;
	if (!(local >= 0.0 && local <= w->elems))
		return false;
	*e = local >= w->elems ? w->elems - 1 : (int)floor(local);
	*s = local - *e;
	return true;
}

bool rw_window_interpolate(const rw_window *w, const double *u, double x,
                           double out[RW_EVAL_COUNT])
{
	int e;
	double s;
	if (!rw_window_locate(w, x, &e, &s))
		return false;
	w->rail->eval(&w->track->def, u + 2 * e, s, w->h, out);
	return true;
}

void rw_window_point_loads(const rw_window *w, const double *x, const double *p, int count,
                           rw_nodal *out)
{
	const double x0 = rw_window_x0(w);
	out->count = 0;
	for (int j = 0; j < count; j++) {
		double local = (x[j] - x0) / w->h;
		double e = floor(local);
		if (e < 0.0 || e >= w->elems)
			continue;
		double nshape[4];
		rw_window_shape(w, local - e, nshape);
		for (int a = 0; a < 4; a++) {
			out->idx[out->count] = 2 * (int)e + a;
			out->val[out->count] = p[j] * nshape[a];
			out->count++;
		}
	}
}

void rw_window_eval(const rw_window *w, const double *u, const double *x, const double *p,
                    int count, double at, rw_point *out)
{
	memset(out, 0, sizeof *out);
	out->modulus = rw_track_modulus_at(w->track, at);
	int e;
	double s, acc[RW_EVAL_COUNT];
	if (!rw_window_locate(w, at, &e, &s))
		return;
	w->rail->eval(&w->track->def, u + 2 * e, s, w->h, acc);
	const double xa = rw_window_x0(w) + e * w->h;
	for (int j = 0; j < count; j++) {
		double a = x[j] - xa;
		if (a >= 0.0 && a < w->h)
			rw_window_load_inside(w, a, p[j], at - xa, acc);
	}
	out->w = acc[RW_EVAL_W];
	out->dw = acc[RW_EVAL_DW];
	out->d2w = acc[RW_EVAL_D2W];
	out->d3w = acc[RW_EVAL_D3W];
	out->rotation = acc[RW_EVAL_PSI];
	out->curvature = acc[RW_EVAL_DPSI];
	out->dcurvature = acc[RW_EVAL_D2PSI];
	out->reaction = 0.0;
}
