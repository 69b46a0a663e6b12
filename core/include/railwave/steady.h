/* railwave core: the exact steady state of a uniform track under loads moving
 * at constant speed (below and above the critical speed, with damping). */
#ifndef RAILWAVE_STEADY_H
#define RAILWAVE_STEADY_H

#include "railwave/field.h"
#include "railwave/fe.h"
#include "railwave/vehicle.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The closed-form steady state of a uniform track under loads moving at
 * constant speed, through the roots of its dispersion relation in the
 * moving frame: on the Winkler layer under an Euler-Bernoulli rail the four
 * roots of
 *   D(kappa) = EI kappa^4 - m v^2 kappa^2 - i c v kappa + k,
 * on a smeared track of other structure (a Timoshenko rail, the rail
 * seat's layers, a Pasternak layer) the roots of D cleared of its
 * denominators, a polynomial of degree up to RW_STEADY_MAX_ROOTS (core/src/
 * freq/dispersion.h). */
#define RW_STEADY_MAX_ROOTS 8
typedef struct rw_steady {
	rw_beam beam;      /* the track's local beam (a layered track's static modulus) */
	double speed;      /* m/s */
	double length;     /* L = (4 EI / k)^(1/4), m */
	int roots;         /* how many: 4 on the Winkler layer and an Euler-Bernoulli rail */
	int up;            /* the first `up` lie in the upper half plane (ahead of a load) */
	bool structured;   /* a Timoshenko rail or layers: psi and the reaction below */
	bool timoshenko;   /* psi is not w' */
	bool layered;      /* the reaction is the pads' */
	double critical_speed; /* m/s, of the undamped track (rw_track_critical_speed) */
	double root_re[RW_STEADY_MAX_ROOTS]; /* roots of D in units of 1/L, upper half plane first */
	double root_im[RW_STEADY_MAX_ROOTS];
	double res_re[RW_STEADY_MAX_ROOTS]; /* weights of each root's exponential in w, m per N */
	double res_im[RW_STEADY_MAX_ROOTS];
	double psi_re[RW_STEADY_MAX_ROOTS]; /* in psi, 1 per N (structured) */
	double psi_im[RW_STEADY_MAX_ROOTS];
	double reaction_re[RW_STEADY_MAX_ROOTS]; /* in the pads' force, 1/m (layered) */
	double reaction_im[RW_STEADY_MAX_ROOTS];
} rw_steady;

/* The Winkler layer under an Euler-Bernoulli rail. RW_ERR_UNDAMPED_CRITICAL
 * when c = 0 and v >= v_cr. */
RW_API rw_status rw_steady_init(rw_steady *steady, const rw_beam *beam, double speed);
/* The uniform, smeared track's own: on the Winkler layer under an
 * Euler-Bernoulli rail without a Pasternak layer exactly rw_steady_init of
 * its beam (rw_track_beam_at), else the roots of the general relation,
 * found as numeric/poly.h says and classified by the half plane they lie
 * in (a real root of an undamped track by the limit of vanishing damping:
 * it goes where a small dashpot would move it). Refuses with
 * RW_ERR_NOT_UNIFORM a track that is not uniform, with RW_ERR_RANGE
 * discrete sleepers (a discrete track has no steady state in the moving
 * frame), a loss factor (the moving load needs viscous damping) and, on a
 * Timoshenko rail, a speed at or above rw_local_wave_speed_limit (its
 * shear or bar wave speed), with RW_ERR_UNDAMPED_CRITICAL an undamped track
 * at or above its critical speed (rw_track_critical_speed), and with
 * RW_ERR_ROOTS roots that cannot be separated. */
RW_API rw_status rw_steady_init_track(rw_steady *steady, const rw_track *track, double speed);
/* The response at xi to the vehicle's wheels (superposed): w and its
 * derivatives, psi and its (w' and its on an Euler-Bernoulli rail), and a
 * layered support's reaction (0 on the Winkler layer). */
RW_API void rw_steady_eval(const rw_steady *steady, const rw_loads *vehicle, double xi,
                           rw_point *out);
/* Distances over which the response decays by `ratio` (e.g. 1e-4) ahead of
 * and behind a load, m: of the slowest root on each side on the Winkler
 * layer under an Euler-Bernoulli rail; structured, where the envelope of a
 * side's terms, sum |c_i| e^(-|Im kappa_i| d), which bounds |w|, falls to
 * ratio times w under the load (so a root of negligible weight, a far
 * sleeper wave, does not count; an undamped wave that weighs more makes it
 * infinite). */
RW_API void rw_steady_decay(const rw_steady *steady, double ratio, double *ahead, double *behind);

/* The context rw_steady_field expects. */
typedef struct rw_steady_view {
	const rw_steady *steady;
	const rw_loads *vehicle;
} rw_steady_view;
RW_API void rw_steady_field(const void *view, double xi, rw_point *out);

/* The metrics of the steady field; RW_ERR_NONLINEAR when track's support
 * is not linear (the closed form is a linear support's). */
RW_API rw_status rw_steady_metrics(const rw_steady *steady, const rw_track_def *track,
                                   const rw_loads *vehicle, rw_metrics *out);

/* The coupled vehicle's steady state on the uniform, smooth track: its
 * masses in equilibrium on the contacts (law as rw_coupling_def's) over the
 * rail's steady deflection, which the wheels' forces make. The forces it
 * finds, as loads (offsets as rw_vehicle_static_loads); with them
 * rw_steady_eval gives the rail. A statically determinate vehicle (bogies
 * of two axles, bodies on two bogies) has its rigid-track loads; three
 * axles on a bogie share theirs as the rail lets them. */
RW_API rw_status rw_steady_vehicle_loads(const rw_steady *steady, const rw_vehicle_def *vehicle,
                                         rw_contact_law contact, rw_loads *out);

#ifdef __cplusplus
}
#endif
#endif
