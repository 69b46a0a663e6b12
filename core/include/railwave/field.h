/* railwave core: a deflection field in the frame moving with the vehicle, the
 * engineering quantities at a point and the metrics of a whole field. SI. */
#ifndef RAILWAVE_FIELD_H
#define RAILWAVE_FIELD_H

#include "railwave/track.h"
#include "railwave/loads.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The deflection and its derivatives with respect to x at one place. */
typedef struct rw_point {
	double w;       /* m, downward */
	double dw;      /* w', 1 */
	double d2w;     /* w'', 1/m */
	double d3w;     /* w''', 1/m^2 */
	double modulus; /* k at that place, N/m^2 (the static modulus of a layered support) */
	/* The bending: psi, the section's rotation, and its derivatives. The
	 * moment is -EI psi'. On an Euler-Bernoulli rail psi is w' (so these
	 * are dw, d2w, d3w); a Timoshenko rail's shear makes them differ. */
	double rotation;   /* psi, 1 */
	double curvature;  /* psi', 1/m */
	double dcurvature; /* psi'', 1/m^2 */
	/* A layered support's force on the rail per metre of rail (the pads',
	 * their dashpots' included, positive against a downward w), N/m; 0 on
	 * the Winkler layer, whose reaction its law gives from w
	 * (rw_quantities_at). On smeared sleepers the smeared pads' force; on
	 * discrete ones the force of the rail seat whose bay (half a spacing
	 * either side of its sleeper) holds the point, over the spacing:
	 * piecewise constant, so that reaction times spacing is that seat's
	 * load. */
	double reaction;
} rw_point;

/* What an engineer reads off a point. */
typedef struct rw_quantities {
	double w;           /* m, downward */
	double moment;      /* M = -EI w'', N m, positive sagging */
	double foot_stress; /* M / W_foot, Pa, positive: tension in the foot */
	double head_stress; /* -M / W_head, Pa, negative: compression in the head */
	double pressure;    /* the foundation's reaction q(w), N per metre of rail: k w on a
	                       linear support, the law of track.h's rw_support otherwise
	                       (without the friction: a field carries no rates) */
	double seat_load;   /* q s, N on one rail seat at the sleeper spacing s */
} rw_quantities;

/* On the paper's track (an Euler-Bernoulli rail on the Winkler layer) the
 * moment is -EI w'' and the pressure the law's q(w); on a Timoshenko rail
 * the moment is -EI psi' (curvature); on layers the pressure is the
 * reaction. The seat load is the pressure times the spacing. */
RW_API rw_quantities rw_quantities_at(const rw_track_def *track, const rw_point *p);

typedef struct rw_metrics {
	double max_deflection;    /* m, the deepest point */
	double max_deflection_xi; /* m, where it is, relative to the leading wheel */
	double max_uplift;      /* m, largest upward deflection ahead of the leading wheel (>= 0) */
	double max_uplift_xi;   /* m */
	double lag;             /* m, deepest point behind its nearest wheel (positive: trailing) */
	int lag_wheel;          /* index of that wheel */
	double involved_length; /* m of track deflecting more than 1 % of the peak */
	double max_moment;      /* N m, largest sagging moment */
	double min_moment;      /* N m, largest hogging moment (<= 0) */
	double max_foot_stress; /* Pa, largest foot tension */
	double max_head_stress; /* Pa, largest head compression, as a magnitude */
	double max_pressure;    /* N/m */
	double max_seat_load;   /* N */
	double critical_speed;  /* m/s, of the track under the leading wheel */
	double speed_ratio;     /* v / v_cr */
} rw_metrics;

/* A deflection field in the moving frame, for the metrics and for drawing. */
typedef void (*rw_field_fn)(const void *ctx, double xi, rw_point *out);

/* Metrics of a field over [from, to] (xi, m), searched on a grid of `sample`
 * metres and refined to the solver's accuracy by root finding on w' and on
 * w - 1 % of the peak. speed in m/s, beam is the local track for v_cr.
 * RW_ERR_RANGE for a grid of more than RW_METRICS_MAX_SAMPLES points.
 *
 * What a field must fill: w to d3w and modulus always. On a Timoshenko rail
 * or layers (track's rail_model, layers.enabled) the metrics read the
 * moment from curvature and locate its extremes by root finding on
 * dcurvature (so both must be psi' and psi'', continuous but for a jump of
 * psi'' under a wheel), and the pressure from reaction (its largest by
 * golden section about the grid's; on discrete sleepers a sample finer
 * than the spacing finds every seat); the critical speed is then
 * rw_track_critical_speed's at beam's modulus. On the paper's track they
 * read w'', w''' and the law's q(w), as ever. */
#define RW_METRICS_MAX_SAMPLES 1e8
RW_API rw_status rw_metrics_compute(rw_field_fn field, const void *ctx, const rw_track_def *track,
                                    const rw_loads *vehicle, const rw_beam *beam, double speed,
                                    double from, double to, double sample, rw_metrics *out);

#ifdef __cplusplus
}
#endif
#endif
