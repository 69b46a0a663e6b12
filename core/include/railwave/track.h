/* railwave core: the rail, the seasons' foundation moduli, the local uniform
 * beam and its formulas, and the track: the foundation modulus k(x) and
 * damping c(x) along the rail (segments, joints, a random field). SI units. */
#ifndef RAILWAVE_TRACK_H
#define RAILWAVE_TRACK_H

#include "railwave/status.h"
#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct rw_rail {
	char name[16];
	double ei;     /* bending stiffness, N m^2 */
	double mass;   /* mass per metre of rail, kg/m */
	double w_foot; /* section modulus to the foot edge, m^3 */
	double w_head; /* section modulus to the head edge, m^3 */
	double area;   /* cross-section, m^2 (a Timoshenko rail's shear area and rotary inertia) */
} rw_rail;

/* The rail's Young's modulus, Pa: the second moment of area of a rail of
 * bending stiffness EI is EI / RW_RAIL_YOUNG (a Timoshenko rail's rotary
 * inertia m I / A). */
#define RW_RAIL_YOUNG 2.1e11

/* The rail as a beam: Euler-Bernoulli (bending only), or Timoshenko (shear
 * deformation and rotary inertia too; the section's rotation psi is a
 * degree of freedom of its own). */
typedef enum rw_rail_model { RW_RAIL_EULER_BERNOULLI, RW_RAIL_TIMOSHENKO } rw_rail_model;

RW_API int rw_rail_preset_count(void);
/* Preset i (0 <= i < count): R65, UIC60. */
RW_API const rw_rail *rw_rail_preset(int i);
/* Case-insensitive lookup by name; NULL when unknown. */
RW_API const rw_rail *rw_rail_find(const char *name);

/* Seasons */

typedef struct rw_season {
	const char *name;  /* "summer", "winter" */
	double modulus_lo; /* N/m^2, paper Table 1 */
	double modulus_hi; /* N/m^2 */
	double modulus;    /* the default inside the range: its lower end */
} rw_season;

RW_API int rw_season_count(void);
RW_API const rw_season *rw_season_preset(int i);
RW_API const rw_season *rw_season_find(const char *name);

/* The uniform beam */

/* Uniform properties of the beam and foundation at one place. */
typedef struct rw_beam {
	double ei;      /* N m^2 */
	double mass;    /* kg/m, rail plus participating track mass */
	double modulus; /* foundation modulus k, N/m^2 */
	double damping; /* c, N s/m^2 */
} rw_beam;

/* L = (4 EI / k)^(1/4), m */
RW_API double rw_beam_char_length(const rw_beam *beam);
/* v_cr = (4 k EI / m^2)^(1/4), m/s */
RW_API double rw_beam_critical_speed(const rw_beam *beam);
/* c_cr = 2 sqrt(k m), N s/m^2 */
RW_API double rw_beam_critical_damping(const rw_beam *beam);
/* RW_OK when every field is finite and positive (damping may be zero). */
RW_API rw_status rw_beam_check(const rw_beam *beam);

/* The track */

#define RW_MAX_SEGMENTS 256
#define RW_RANDOM_MODES 64

/* A piecewise-constant stretch of track, from x on (until the next segment). */
typedef struct rw_segment {
	double x;       /* m */
	double modulus; /* N/m^2 */
	double damping; /* N s/m^2; negative: the track's default damping */
} rw_segment;

/* Rail joints (paper Fig. 1): the modulus is multiplied by a factor that falls
 * linearly from 1 at the edge of the zone to `dip` near the joint, and rises
 * to `bar` over the length of the joint bars, centred on the joint. */
typedef struct rw_joints {
	double spacing;    /* m between joints; 0: continuously welded rail */
	double offset;     /* m, position of one joint */
	double zone;       /* m, whole length of the disturbed zone (paper: 2.55) */
	double dip;        /* factor at the edge of the joint bars (< 1) */
	double bar;        /* factor at the joint centre, under the joint bars */
	double bar_length; /* m, length of the joint bars */
} rw_joints;

/* A stationary random modulus field: k(x) = lo + (hi - lo) Phi(g(x)), where g
 * is a zero-mean unit-variance Gaussian field with correlation
 * exp(-(r / corr)^2), built from RW_RANDOM_MODES random cosines drawn from
 * `seed`. Every value lies in [lo, hi]; the same seed gives the same track. */
typedef struct rw_random {
	bool enabled;
	double lo;   /* N/m^2 */
	double hi;   /* N/m^2 */
	double corr; /* correlation length, m */
	uint64_t seed;
} rw_random;

/* The support's law (paper section 3): how the foundation's reaction per
 * metre q depends on the deflection w, on top of the viscous c w' and with
 * the modulus k(x) above as its stiffness at load. w is measured from the
 * track's equilibrium under its own weight, as everywhere. */
typedef enum rw_support_law {
	RW_SUPPORT_LINEAR,      /* q = k w */
	RW_SUPPORT_TENSIONLESS, /* no reaction where the sleepers lift off the ballast:
	                           q = k max(w, -w_g), w_g = (rail + added mass) g / k the
	                           sag under the track's weight (which holds a lifted rail
	                           down), the corner rounded over w_g / 10 centred on it:
	                           q = k w exactly for w >= -0.95 w_g, q = -k w_g for
	                           w <= -1.05 w_g, and between them the quadratic
	                           -k w_g + k (w + 1.05 w_g)^2 / (0.2 w_g), whose tangent
	                           rises linearly from 0 to k */
	RW_SUPPORT_HARDENING,   /* the tangent k_t(w) rises smoothly (a cubic smoothstep)
	                           from k0 at w <= 0 to k at w >= w0:
	                           k_t = k0 + (k - k0) (3 s^2 - 2 s^3), s = w / w0 in [0, 1],
	                           q its integral from q(0) = 0: k0 w for w <= 0,
	                           k w - (k - k0) w0 / 2 for w >= w0 */
} rw_support_law;

/* The dry friction's sign made smooth: F tanh(w' / RW_SUPPORT_VREF). */
#define RW_SUPPORT_VREF 0.005 /* m/s */

/* The time-domain solvers iterate a step on a nonlinear support until an
 * iteration changes no deflection by more than this share of the peak
 * deflection in the window (RW_ERR_NOT_CONVERGED if it does not); their
 * static equilibrium at the start to the same. */
#define RW_SUPPORT_TOL 1e-9

typedef struct rw_support {
	rw_support_law law;
	double k0;       /* N/m^2, hardening: the tangent at no load, 0 < k0 < k everywhere
	                    (below the smallest of the moduli, the segments', the random
	                    field's lo, times the joints' dip and bar factors) */
	double w0;       /* m, hardening: the deflection from which the tangent is k (> 0) */
	double friction; /* N/m of rail: a load-independent dry friction; 0: none */
} rw_support;

/* One spring-damper layer of a rail seat (one rail, half a sleeper). */
typedef struct rw_layer {
	double stiffness;   /* N/m */
	double damping;     /* N s/m, viscous */
	double loss_factor; /* eta: a hysteretic stiffness k (1 + i eta sign(omega)), for the
	                       frequency domain only (the time domain refuses it); 0: none */
} rw_layer;

/* Where the rail seats are: spread over the sleeper spacing (a continuous,
 * frequency-dependent support) or at each sleeper, x = sleeper_offset + n
 * sleeper_spacing. */
typedef enum rw_sleepers { RW_SLEEPERS_SMEARED, RW_SLEEPERS_DISCRETE } rw_sleepers;

/* The support as the track is built (PHYSICS.md section 5), per rail seat:
 *   rail -- pad -- sleeper -- ballast [-- ballast mass -- subgrade] -- ground.
 * When `enabled` it replaces the Winkler layer of rw_track_def's modulus
 * and damping: the damping is the layers' own, and the modulus (of the
 * track, a segment, a joint's factor, the random field) is the static
 * modulus the layers give, pads and ballast (and subgrade) in series per
 * metre over the spacing, the ballast's (and subgrade's) stiffness scaled
 * to it place by place (rw_layers_scaled). */
typedef struct rw_layers {
	bool enabled;        /* false: the Winkler layer */
	rw_layer pad;        /* rail to sleeper */
	double sleeper_mass; /* kg per rail seat (> 0) */
	rw_layer ballast;    /* sleeper to the ballast mass, or to the ground without one */
	double ballast_mass; /* kg per rail seat; 0: none (then no subgrade) */
	rw_layer subgrade;   /* ballast mass to the ground (with a ballast mass) */
	rw_sleepers sleepers;
	double sleeper_offset; /* m, where a sleeper lies (discrete) */
} rw_layers;

typedef struct rw_track_def {
	rw_rail rail;
	rw_rail_model rail_model;
	double shear_modulus;     /* G, Pa, of a Timoshenko rail; default 81e9 */
	double shear_coefficient; /* kappa of a Timoshenko rail; default 0.4 (a rail section) */
	rw_layers layers;         /* the support's structure; not enabled: the Winkler layer */
	double pasternak;         /* G_p, N: a shear layer, -G_p w'' in the rail's equation (a
	                             continuous support: Winkler or smeared); 0: none */
	double modulus;         /* N/m^2, where no segment or random field says otherwise */
	double damping;         /* N s/m^2 */
	double added_mass;      /* kg/m, participating track mass added to the rail's */
	double sleeper_spacing; /* m, for the load on one rail seat */
	int segment_count;
	rw_segment segments[RW_MAX_SEGMENTS]; /* sorted by x */
	rw_joints joints;
	rw_random random; /* when enabled it replaces modulus and segments' moduli */
	rw_support support;
} rw_track_def;

/* The static modulus of a rail seat's layers spread over the spacing (m),
 * N/m^2: pads and ballast (and subgrade) in series per metre. */
RW_API double rw_layers_modulus(const rw_layers *l, double spacing);
/* The layers with the ballast's and the subgrade's stiffness scaled by one
 * factor so that their static modulus over spacing is modulus (N/m^2); an
 * exact copy when it already is, or when not enabled. RW_ERR_RANGE when the
 * pads alone give less (modulus * spacing at least the pad's stiffness). */
RW_API rw_status rw_layers_scaled(const rw_layers *l, double spacing, double modulus,
                                  rw_layers *out);
/* The rail seat's point dynamic stiffness at angular frequency omega
 * (rad/s; its sign matters to a loss factor), N/m, as real and imaginary
 * parts: the pad in series with the sleeper on the ballast (on the ballast
 * mass on the subgrade); k + i omega c a layer, or k (1 + i eta sign omega). */
RW_API void rw_layers_stiffness(const rw_layers *l, double omega, double *re, double *im);

/* A Timoshenko rail's shear stiffness kappa G A (N) and rotary inertia per
 * metre rho I = m I / A (kg m, with I = EI / RW_RAIL_YOUNG and the rail's
 * own mass m, not the added mass). */
RW_API void rw_track_timoshenko(const rw_track_def *d, double *kga, double *rhoi);

/* R65 rail, summer default modulus, 30 kN s/m^2 damping, no added mass,
 * 0.55 m sleepers, welded rail, no random field. */
RW_API rw_track_def rw_track_default_def(void);

typedef struct rw_track {
	rw_track_def def;
	double mode_k[RW_RANDOM_MODES];     /* rad/m */
	double mode_phase[RW_RANDOM_MODES]; /* rad */
} rw_track;

/* Checks def and builds the track; segments must be sorted. */
RW_API rw_status rw_track_init(rw_track *track, const rw_track_def *def);
/* True when k and c are the same everywhere. */
RW_API bool rw_track_is_uniform(const rw_track *track);
/* True when the support is linear and has no friction. The exact steady
 * state needs a uniform and linear track. */
RW_API bool rw_track_is_linear(const rw_track *track);
RW_API double rw_track_modulus_at(const rw_track *track, double x);
RW_API double rw_track_damping_at(const rw_track *track, double x);
/* The layers at x, scaled to the static modulus there (rw_layers_scaled
 * with rw_track_modulus_at; rw_track_init has checked that the pads allow
 * every modulus the track reaches). */
RW_API rw_layers rw_track_layers_at(const rw_track *track, double x);
/* The local uniform beam at x. */
RW_API rw_beam rw_track_beam_at(const rw_track *track, double x);
/* Positions in (a, b) where k(x) or c(x) has a kink or a jump, sorted;
 * returns how many were found, writing at most cap of them. */
RW_API int rw_track_breaks(const rw_track *track, double a, double b, double *out, int cap);

#ifdef __cplusplus
}
#endif
#endif
