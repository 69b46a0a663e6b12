/* The track's structure at one place, uniform, as the frequency domain
 * and the exact steady state see it: the rail (Euler-Bernoulli or
 * Timoshenko), a Pasternak layer, and the support (the Winkler layer, or
 * the rail seat's layers smeared or at the sleepers) (internal). */
#ifndef RW_FREQ_LOCAL_H
#define RW_FREQ_LOCAL_H

#include "railwave/track.h"

#include <complex.h>

typedef struct rw_local {
	bool timoshenko;
	double ei;        /* N m^2 */
	double mass;      /* kg/m: the rail's and the added mass */
	double kga;       /* N, Timoshenko: kappa G A */
	double rhoi;      /* kg m, Timoshenko: the rail's rotary inertia m I / A */
	double pasternak; /* G_p, N */
	bool layered;     /* the rail seat's layers; else the Winkler layer */
	bool discrete;    /* layered, at the sleepers */
	rw_layers layers; /* scaled to the static modulus */
	double spacing;   /* m, the sleepers' */
	double offset;    /* m, where a sleeper lies (discrete) */
	double modulus;   /* the static modulus, N/m^2 */
	double damping;   /* the Winkler layer's, N s/m^2 (not layered) */
} rw_local;

/* The structure of def with the static modulus `modulus` (the layers'
 * ballast and subgrade scaled to it) and the Winkler damping `damping`.
 * RW_ERR_RANGE when the pads cannot give that modulus or it is not
 * positive. */
rw_status rw_local_from_def(const rw_track_def *def, double modulus, double damping,
                            rw_local *out);
/* The structure of the track at x. */
void rw_local_at(const rw_track *track, double x, rw_local *out);

/* A continuous support's dynamic stiffness per metre of rail at angular
 * frequency omega (rad/s), N/m^2: k + i omega c, or a smeared seat's over
 * the spacing. */
double complex rw_local_support(const rw_local *l, double omega);
/* A rail seat's point dynamic stiffness, N/m (layered). */
double complex rw_local_seat(const rw_local *l, double omega);
/* True when nothing dissipates: no damping, no loss factor. */
bool rw_local_undamped(const rw_local *l);
/* RW_OK, or the refusal (rw_range) of the first layer with a loss factor,
 * for what needs viscous damping; `what` names it ("the moving-load
 * steady state"). */
rw_status rw_local_viscous(const rw_local *l, const char *what);

#endif
