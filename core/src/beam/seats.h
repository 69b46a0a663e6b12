/* The rail seats of a layered support on the rail's window, internal to
 * the core: pads, sleepers, ballast (a ballast mass and the subgrade) as
 * masses on springs and dashpots, one chain a seat, under the rail.
 *
 *   rail -- pad (kp, cp) -- sleeper ms -- ballast (kb, cb) [-- mb -- subgrade (kf, cf)] -- ground
 *
 * Discrete, a seat at each sleeper x_n = sleeper_offset + n d, on a node
 * when the element divides the spacing (the window then lays its mesh out
 * so), else inside an element through the rail's shapes, its pad in series
 * with the element's own compliance there (which the nodes' field does not
 * hold: so the static field is exact, as on a node); smeared, a seat
 * at every node standing for h / d of a seat (h the element, d the
 * spacing), so that the support per metre is the seat's over the
 * spacing. The seat's layers at x are rw_track_layers_at(track, x).
 *
 * A seat's masses are degrees of freedom of their own, coupled to the
 * rail only through the rail's deflection at the seat, w = N u. In a
 * Newmark step they are condensed into the rail's step matrix: the seat
 * adds wt * ap * rest / (ap + rest) N N' (ap = kp + 2 cp / dt, rest what
 * the seat's own step matrix puts behind the pad), the Schur complement
 * of its own degrees of freedom, exactly; before the rail's step it puts
 * its share of the right-hand side on the rail (rw_seats_before), after
 * it its own increment follows from the rail's (rw_seats_after). So the
 * rail's band, its twisted factor and the fused step stay as they are.
 * How and why: beam/README.md. */
#ifndef RW_BEAM_SEATS_H
#define RW_BEAM_SEATS_H

#include "railwave/railwave.h"

#include <stdbool.h>

/* One whole rail seat's layers and what they are in a Newmark step of dt
 * (rw_seat_coef_step) and at rest. */
typedef struct rw_seat_coef {
	double kp, cp, ms, kb, cb, mb, kf, cf; /* N/m, N s/m, kg; mb 0: no ballast mass */
	/* a step of dt */
	double ap;            /* kp + 2 cp / dt, N/m */
	double g11, g12, g22; /* the inverse of the seat's own step matrix, m/N */
	double c4ms, c4mb;    /* 4/dt ms, 4/dt mb, N s/m */
	double step;          /* what the seat adds to the rail's step matrix, N/m */
	/* at rest */
	double stat;   /* its static stiffness, the layers in series, N/m */
	double rs, rb; /* the sleeper's and the ballast mass's deflection per unit rail deflection */
} rw_seat_coef;

typedef struct rw_seat {
	long id;     /* the global node it stands on, or (inside an element) the sleeper's number */
	int first;   /* the rail's first degree of freedom of the seat's element (2 e) */
	int coef;    /* its layers: index into rw_seats.coef */
	double n[4]; /* the rail's shapes at the seat */
	double wt;   /* the share of a whole seat: 1 discrete, h / d smeared */
	double x;    /* m, on the track */
	double comp; /* m/N: inside an element, the clamped element's own compliance at the
	                seat (the rail's deflection there is N u - comp F under the pad's
	                force F), which its pad has in series; 0 on a node */
} rw_seat;

/* A seat's state, and what its step keeps between the rail's solve and
 * its own update. */
typedef struct rw_seat_state {
	double zs, vs; /* the sleeper: m (downward), m/s */
	double zb, vb; /* the ballast mass (0 without one) */
	double w0;     /* the rail's deflection at the seat before the step */
	double y1, y2; /* the seat's increment with the rail held */
	double pad;    /* unused: keeps the struct 64 bytes */
} rw_seat_state;

typedef struct rw_seats {
	bool on;       /* a layered support */
	bool discrete; /* else smeared */
	bool on_nodes; /* every seat on a node (smeared, or sleepers on a mesh dividing
	                  their spacing): its shapes 1, 0, 0, 0 */
	bool two;      /* a ballast mass: two masses a seat */
	int count;     /* seats in the window, in its order */
	int cap;
	rw_seat *seat;
	bool shared;        /* one set of layers for all (uniform track), else one a seat */
	rw_seat_coef *coef; /* 1 or cap, parallel to seat */
} rw_seats;

struct rw_window;

/* The layers of l as a seat's coefficients at rest (the step's follow
 * from rw_seat_coef_step). */
rw_seat_coef rw_seat_coef_of(const rw_layers *l);
/* Its step coefficients for a Newmark step of dt. */
void rw_seat_coef_step(rw_seat_coef *c, double dt);

/* The equivalent Winkler beam of a layered track at static modulus k:
 * the rail's EI, the rail and the seats' masses per metre (rail, added,
 * sleeper and ballast mass over the spacing: what moves with the rail
 * below the pad's resonance), k, and the damping per metre the layers
 * give at low frequency (pads and ballast in series: k_s^2 sum c_i / k_i^2
 * over the spacing). What sizes the window, its reach and its settling. */
rw_beam rw_seats_equivalent_beam(const rw_track_def *d, double modulus);
/* The highest natural frequency of the track at the longest wave (rad/s):
 * a sleeper bay of rail (m d) on its seat, the chain of masses on
 * springs, at the stiffest modulus k. On the Winkler layer it is
 * sqrt(k / m). What a time step must resolve. */
double rw_seats_top_frequency(const rw_track_def *d, double modulus);

/* The most seats a window of `elems` elements of h can hold. */
int rw_seats_capacity(const rw_track *track, int elems, double h);
/* The seats of window w where it stands now (its memory allocated, cap
 * entries), their layers for w's track. */
void rw_seats_fill(struct rw_window *w);
/* The seats behind the first `elems` elements (those a shift by them
 * drops). */
int rw_seats_behind(const rw_seats *s, int elems);
/* After the window moved `stride` elements ahead: the seats dropped, those
 * kept moved over, the new ones ahead (the pattern is the same when the
 * window is invariant: then nothing is recomputed). */
void rw_seats_shift(struct rw_window *w, int stride, bool invariant);
/* Adds the seats to the window's step matrix (keff: their condensed step
 * stiffness for dt; their static stiffness when static_only) and their
 * pads' rail side to -2 K (krow). */
void rw_seats_assemble(struct rw_window *w, bool static_only, double *keff, double *krow);

/* The rail's deflection and rate at seat s of the field u and rates v. */
static inline double rw_seat_w(const rw_seat *s, const double *u)
{
	const double *q = u + s->first;
	return s->n[0] * q[0] + s->n[1] * q[1] + s->n[2] * q[2] + s->n[3] * q[3];
}

/* A seat's increment with the rail at w held, and its share of the
 * rail's right-hand side (over its weight). */
static inline double rw_seat_before(const rw_seat_coef *c, rw_seat_state *q, double w)
{
	const double b1 = -2.0 * (c->kp * (q->zs - w) + c->kb * (q->zs - q->zb)) + c->c4ms * q->vs;
	const double b2 = -2.0 * (c->kb * (q->zb - q->zs) + c->kf * q->zb) + c->c4mb * q->vb;
	q->w0 = w;
	q->y1 = c->g11 * b1 + c->g12 * b2;
	q->y2 = c->g12 * b1 + c->g22 * b2;
	return 2.0 * c->kp * q->zs + c->ap * q->y1;
}

/* A seat's increment after the rail's, now at w; c2 = 2 / dt. */
static inline void rw_seat_after(const rw_seat_coef *c, rw_seat_state *q, double w, double c2)
{
	const double dw = c->ap * (w - q->w0);
	const double d1 = q->y1 + c->g11 * dw, d2 = q->y2 + c->g12 * dw;
	q->zs += d1;
	q->vs = c2 * d1 - q->vs;
	q->zb += d2;
	q->vb = c2 * d2 - q->vb;
}

/* The common seats, one mass each on nodes with the same layers (uniform
 * track): the layers read once, in registers for the loop. */
static inline bool rw_seats_plain(const rw_seats *s) { return s->on_nodes && s->shared && !s->two; }

static inline void rw_seats_before_plain(const rw_seats *s, const double *u, rw_seat_state *st,
                                         double *f)
{
	const double kp = s->coef[0].kp, kb = s->coef[0].kb, c4ms = s->coef[0].c4ms;
	const double g11 = s->coef[0].g11, ap = s->coef[0].ap;
	for (int j = 0; j < s->count; j++) {
		const int i = s->seat[j].first;
		rw_seat_state *q = &st[j];
		const double w = u[i];
		const double b1 = -2.0 * (kp * (q->zs - w) + kb * q->zs) + c4ms * q->vs;
		q->w0 = w;
		q->y1 = g11 * b1;
		f[i] += s->seat[j].wt * (2.0 * kp * q->zs + ap * q->y1);
	}
}

static inline void rw_seats_after_plain(const rw_seats *s, const double *u, rw_seat_state *st,
                                        double c2)
{
	const double g11ap = s->coef[0].g11 * s->coef[0].ap;
	for (int j = 0; j < s->count; j++) {
		rw_seat_state *q = &st[j];
		const double d1 = q->y1 + g11ap * (u[s->seat[j].first] - q->w0);
		q->zs += d1;
		q->vs = c2 * d1 - q->vs;
	}
}

/* Before the rail's step: each seat's increment with the rail held and
 * its share of the rail's right-hand side, added into f (the padded
 * vector of the loads); rw_seats_clear zeroes those entries again. Seats
 * on nodes read and load their node's w alone. */
static inline void rw_seats_before(const rw_seats *s, const double *u, rw_seat_state *st,
                                   double *f)
{
	if (rw_seats_plain(s)) {
		rw_seats_before_plain(s, u, st, f);
		return;
	}
	if (s->on_nodes) {
		for (int j = 0; j < s->count; j++) {
			const rw_seat *seat = &s->seat[j];
			const int i = seat->first;
			f[i] += seat->wt * rw_seat_before(&s->coef[seat->coef], &st[j], u[i]);
		}
		return;
	}
	for (int j = 0; j < s->count; j++) {
		const rw_seat *seat = &s->seat[j];
		const double g = seat->wt * rw_seat_before(&s->coef[seat->coef], &st[j], rw_seat_w(seat, u));
		double *fe = f + seat->first;
		for (int a = 0; a < 4; a++)
			fe[a] += g * seat->n[a];
	}
}

static inline void rw_seats_clear(const rw_seats *s, double *f)
{
	if (s->on_nodes) {
		for (int j = 0; j < s->count; j++)
			f[s->seat[j].first] = 0.0;
		return;
	}
	for (int j = 0; j < s->count; j++) {
		double *fe = f + s->seat[j].first;
		fe[0] = fe[1] = fe[2] = fe[3] = 0.0;
	}
}

/* After the rail's step (and whatever a load model added to it): each
 * seat's increment from the rail's at the seat; c2 = 2 / dt. */
static inline void rw_seats_after(const rw_seats *s, const double *u, rw_seat_state *st,
                                  double c2)
{
	if (rw_seats_plain(s)) {
		rw_seats_after_plain(s, u, st, c2);
		return;
	}
	if (s->on_nodes) {
		for (int j = 0; j < s->count; j++)
			rw_seat_after(&s->coef[s->seat[j].coef], &st[j], u[s->seat[j].first], c2);
		return;
	}
	for (int j = 0; j < s->count; j++)
		rw_seat_after(&s->coef[s->seat[j].coef], &st[j], rw_seat_w(&s->seat[j], u), c2);
}

/* The seats at rest under the rail's static field u. */
void rw_seats_rest(const rw_seats *s, const double *u, rw_seat_state *st);
/* The pad's force on the rail at seat j, N for a whole seat (positive
 * against a downward rail), from the rail's field u and rates v. */
double rw_seats_pad_force(const rw_seats *s, int j, const rw_seat_state *st, const double *u,
                          const double *v);

#endif
