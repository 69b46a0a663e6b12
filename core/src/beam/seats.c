/* The rail seats of a layered support on the rail's window
 * (beam/seats.h): a seat's coefficients at rest and in a step, where the
 * seats stand in the window and how they move with it, what they add to
 * the step matrix, and the track's equivalent beam and highest frequency
 * at the longest wave. */
#include "beam/seats.h"

#include "beam/window.h"
#include "numeric/band.h"

#include <math.h>
#include <string.h>

rw_seat_coef rw_seat_coef_of(const rw_layers *l)
{
	rw_seat_coef c;
	memset(&c, 0, sizeof c);
	c.kp = l->pad.stiffness;
	c.cp = l->pad.damping;
	c.ms = l->sleeper_mass;
	c.kb = l->ballast.stiffness;
	c.cb = l->ballast.damping;
	if (l->ballast_mass > 0.0) {
		c.mb = l->ballast_mass;
		c.kf = l->subgrade.stiffness;
		c.cf = l->subgrade.damping;
	}
	const double below = c.mb > 0.0 ? c.kb * c.kf / (c.kb + c.kf) : c.kb;
	c.stat = c.kp * below / (c.kp + below);
	c.rs = c.kp / (c.kp + below);
	c.rb = c.mb > 0.0 ? c.rs * c.kb / (c.kb + c.kf) : 0.0;
	return c;
}

void rw_seat_coef_step(rw_seat_coef *c, double dt)
{
	const double c2 = 2.0 / dt, m4 = 4.0 / (dt * dt);
	const double ab = c->kb + c2 * c->cb, ms = m4 * c->ms;
	c->ap = c->kp + c2 * c->cp;
	c->c4ms = 2.0 * c2 * c->ms;
	c->c4mb = 2.0 * c2 * c->mb;
	double rest; /* what the seat puts behind the pad in a step */
	if (c->mb > 0.0) {
		const double a22 = ab + c->kf + c2 * c->cf + m4 * c->mb;
		const double a11 = c->ap + ab + ms, det = a11 * a22 - ab * ab;
		c->g11 = a22 / det;
		c->g12 = ab / det;
		c->g22 = a11 / det;
		rest = ab + ms - ab * ab / a22;
	} else {
		c->g11 = 1.0 / (c->ap + ab + ms);
		c->g12 = c->g22 = 0.0;
		rest = ab + ms;
	}
	/* ap - ap^2 g11, the Schur complement, without its cancellation */
	c->step = c->ap * rest / (c->ap + rest);
}

rw_beam rw_seats_equivalent_beam(const rw_track_def *d, double modulus)
{
	rw_layers l;
	rw_layers_scaled(&d->layers, d->sleeper_spacing, modulus, &l);
	const rw_seat_coef c = rw_seat_coef_of(&l);
	const double sp = d->sleeper_spacing;
	/* the chain's compliance at low frequency: sum 1/(k_i + i omega c_i)
	 * = 1/k_s - i omega sum c_i / k_i^2, so c = k_s^2 sum c_i / k_i^2 */
	double soft = c.cp / (c.kp * c.kp) + c.cb / (c.kb * c.kb);
	if (c.mb > 0.0)
		soft += c.cf / (c.kf * c.kf);
	rw_beam b = {d->rail.ei, d->rail.mass + d->added_mass + (c.ms + c.mb) / sp, modulus,
	             c.stat * c.stat * soft / sp};
	return b;
}

double rw_seats_top_frequency(const rw_track_def *d, double modulus)
{
	const double m = d->rail.mass + d->added_mass;
	if (!d->layers.enabled)
		return sqrt(modulus / m);
	rw_layers l;
	rw_layers_scaled(&d->layers, d->sleeper_spacing, modulus, &l);
	const rw_seat_coef c = rw_seat_coef_of(&l);
	/* the chain rail bay - pad - sleeper - ballast [- mass - subgrade]:
	 * K and M tridiagonal; the largest eigenvalue of M^-1/2 K M^-1/2 by
	 * bisection on the Sturm count of the symmetric tridiagonal */
	const int n = c.mb > 0.0 ? 3 : 2;
	const double mass[3] = {m * d->sleeper_spacing, c.ms, c.mb};
	const double kd[3] = {c.kp, c.kp + c.kb, c.kb + c.kf}, ko[2] = {-c.kp, -c.kb};
	double a[3], b[2], hi = 0.0;
	for (int i = 0; i < n; i++)
		a[i] = kd[i] / mass[i];
	for (int i = 0; i + 1 < n; i++)
		b[i] = ko[i] / sqrt(mass[i] * mass[i + 1]);
	for (int i = 0; i < n; i++) /* Gershgorin */
		hi = fmax(hi, a[i] + (i > 0 ? fabs(b[i - 1]) : 0.0) + (i + 1 < n ? fabs(b[i]) : 0.0));
	double lo = 0.0;
	for (int it = 0; it < 200 && hi - lo > 1e-14 * hi; it++) {
		const double x = 0.5 * (lo + hi);
		int below = 0; /* eigenvalues below x */
		double q = a[0] - x;
		below += q < 0.0;
		for (int i = 1; i < n; i++) {
			q = a[i] - x - b[i - 1] * b[i - 1] / (q != 0.0 ? q : 1e-300);
			below += q < 0.0;
		}
		if (below == n)
			hi = x;
		else
			lo = x;
	}
	return sqrt(0.5 * (lo + hi));
}

/* ------------------------------------------------------------ placement */

int rw_seats_capacity(const rw_track *track, int elems, double h)
{
	const rw_layers *l = &track->def.layers;
	if (!l->enabled)
		return 0;
	if (l->sleepers == RW_SLEEPERS_SMEARED)
		return elems;
	/* at most one sleeper in each spacing of the window's length, and one
	 * more at each end */
	return (int)fmin((double)elems, ceil(elems * h / track->def.sleeper_spacing) + 2.0);
}

/* Appends a seat at local coordinate s of element e with id. */
static void add_seat(rw_window *w, long id, int e, double s, double wt, bool uniform)
{
	rw_seats *ss = &w->seats;
	rw_seat *seat = &ss->seat[ss->count];
	seat->id = id;
	seat->first = 2 * e;
	seat->wt = wt;
	seat->x = rw_window_x0(w) + (e + s) * w->h;
	seat->comp = 0.0;
	if (s == 0.0) {
		seat->n[0] = 1.0;
		seat->n[1] = seat->n[2] = seat->n[3] = 0.0;
	} else {
		rw_window_shape(w, s, seat->n);
		seat->comp = w->rail->deflection_inside(&w->track->def, w->h, s * w->h, 1.0, s * w->h);
	}
	if (uniform) {
		seat->coef = 0;
	} else {
		seat->coef = ss->count;
		rw_layers l = rw_track_layers_at(w->track, seat->x);
		/* the pad in series with the rail's compliance inside the
		 * element: exactly so at rest, its damping to first order in the
		 * frequency (a spring k in series with k_p + i omega c_p is
		 * k_p' + i omega c_p (k_p' / k_p)^2 + O(omega^2)) */
		const double f = 1.0 / (1.0 + l.pad.stiffness * seat->comp);
		l.pad.stiffness *= f;
		l.pad.damping *= f * f;
		ss->coef[ss->count] = rw_seat_coef_of(&l);
		rw_seat_coef_step(&ss->coef[ss->count], w->dt);
	}
	ss->count++;
}

/* Appends the seats beyond the last one (all when there is none) up to
 * the last node but the clamped front one. */
static void append_seats(rw_window *w)
{
	rw_seats *ss = &w->seats;
	const rw_track_def *d = &w->track->def;
	const bool uniform = ss->shared;
	const int last = w->elems - 1; /* the last node a seat may stand on */
	if (w->sleeper_node >= 0 || !ss->discrete) {
		/* seats on nodes: every node, or every stride-th from sleeper_node */
		const int step = ss->discrete ? w->stride : 1;
		long node = ss->count > 0 ? ss->seat[ss->count - 1].id + step : w->base;
		if (ss->discrete) {
			long r = (node - w->sleeper_node) % step;
			if (r < 0)
				r += step;
			if (r != 0)
				node += step - r;
		}
		const double wt = ss->discrete ? 1.0 : w->h / d->sleeper_spacing;
		for (; node - w->base <= last && ss->count < ss->cap; node += step)
			add_seat(w, node, (int)(node - w->base), 0.0, wt, uniform);
		return;
	}
	/* sleepers inside elements: x_n = offset + n d */
	const double sp = d->sleeper_spacing, off = d->layers.sleeper_offset, x0 = rw_window_x0(w);
	long n = ss->count > 0 ? ss->seat[ss->count - 1].id + 1 : (long)ceil((x0 - off) / sp);
	for (; ss->count < ss->cap; n++) {
		const double local = (off + (double)n * sp - x0) / w->h;
		if (local < 0.0)
			continue;
		if (local > last)
			break;
		int e = (int)floor(local);
		double s = local - e;
		if (e >= last) { /* on the last free node (or rounding past it) */
			e = last;
			s = 0.0;
		}
		add_seat(w, n, e, s, 1.0, uniform);
	}
}

void rw_seats_fill(rw_window *w)
{
	rw_seats *ss = &w->seats;
	ss->count = 0;
	if (!ss->on)
		return;
	if (ss->shared) {
		rw_layers l = rw_track_layers_at(w->track, rw_window_x0(w));
		ss->coef[0] = rw_seat_coef_of(&l);
		rw_seat_coef_step(&ss->coef[0], w->dt);
	}
	append_seats(w);
}

int rw_seats_behind(const rw_seats *s, int elems)
{
	int k = 0;
	while (k < s->count && s->seat[k].first < 2 * elems)
		k++;
	return k;
}

void rw_seats_shift(rw_window *w, int stride, bool invariant)
{
	rw_seats *ss = &w->seats;
	if (!ss->on)
		return;
	if (invariant) { /* the same pattern on nodes, one stride on */
		for (int j = 0; j < ss->count; j++) {
			ss->seat[j].id += stride;
			ss->seat[j].x = rw_window_x0(w) + (ss->seat[j].first / 2) * w->h;
		}
		return;
	}
	const int drop = rw_seats_behind(ss, stride), keep = ss->count - drop;
	memmove(ss->seat, ss->seat + drop, (size_t)keep * sizeof *ss->seat);
	if (!ss->shared)
		memmove(ss->coef, ss->coef + drop, (size_t)keep * sizeof *ss->coef);
	for (int j = 0; j < keep; j++) {
		ss->seat[j].first -= 2 * stride;
		if (!ss->shared)
			ss->seat[j].coef = j;
	}
	ss->count = keep;
	append_seats(w);
}

void rw_seats_assemble(rw_window *w, bool static_only, double *keff, double *krow)
{
	rw_seats *ss = &w->seats;
	for (int i = 0; i < (ss->shared ? 1 : ss->count); i++)
		rw_seat_coef_step(&ss->coef[i], w->dt);
	for (int j = 0; j < ss->count; j++) {
		const rw_seat *s = &ss->seat[j];
		const rw_seat_coef *c = &ss->coef[s->coef];
		const double k = s->wt * (static_only ? c->stat : c->step);
		double e[16];
		for (int a = 0; a < 4; a++)
			for (int b = 0; b < 4; b++)
				e[4 * a + b] = s->n[a] * s->n[b];
		rw_band_add_element(keff, s->first, e, k);
		rw_band_add_element(krow, s->first, e, -2.0 * s->wt * c->kp);
	}
}

void rw_seats_rest(const rw_seats *s, const double *u, rw_seat_state *st)
{
	for (int j = 0; j < s->count; j++) {
		const rw_seat_coef *c = &s->coef[s->seat[j].coef];
		const double w = rw_seat_w(&s->seat[j], u);
		memset(&st[j], 0, sizeof st[j]);
		st[j].zs = c->rs * w;
		st[j].zb = c->rb * w;
	}
}

double rw_seats_pad_force(const rw_seats *s, int j, const rw_seat_state *st, const double *u,
                          const double *v)
{
	const rw_seat *seat = &s->seat[j];
	const rw_seat_coef *c = &s->coef[seat->coef];
	return c->kp * (rw_seat_w(seat, u) - st[j].zs) + c->cp * (rw_seat_w(seat, v) - st[j].vs);
}
