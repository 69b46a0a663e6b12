/* railwave core: the vehicle in the vertical plane on one rail, as masses
 * on springs (the paper's "extended scheme").
 *
 * Per section a car body with bounce and pitch; each bogie frame with
 * bounce and pitch; each wheelset with bounce. A section on one bogie has
 * no body pitch and a bogie with one axle no bogie pitch, so a quarter car
 * (1 x 1 x 1) is a vehicle. Secondary suspension between the body at each
 * bogie centre and the bogie; primary between the bogie at each axle and
 * the wheelset; a spring, a viscous damper and, in the secondary, an
 * optional friction damper. z is positive downward like w; pitch positive
 * nose-down (a point ahead of a centre moves down).
 *
 * The definition holds whole-vehicle values (both rails, as a vehicle's
 * data sheet gives them); the model on one rail takes half of every mass,
 * inertia, stiffness, damping and friction. SI units.
 */
#ifndef RAILWAVE_VEHICLE_H
#define RAILWAVE_VEHICLE_H

#include "railwave/loads.h"
#include "railwave/status.h"
#include "railwave/track.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Degrees of freedom: 2 per section, 2 per bogie, 1 per wheelset. */
#define RW_MAX_VEHICLE_DOFS (2 * 8 + 3 * RW_MAX_WHEELS)

/* The friction damper's force is F tanh(v / RW_FRICTION_VREF) of the
 * relative velocity v: the sign function made smooth over a few mm/s, so an
 * implicit step (which needs the force's derivative) stays smooth. */
#define RW_FRICTION_VREF 0.005 /* m/s */

/* Standard gravity, m/s^2. */
#define RW_GRAVITY 9.80665

typedef struct rw_vehicle_def {
	char name[32];
	rw_formula formula;         /* geometry; its axle_load is not used: the masses give it */
	double body_mass;           /* kg, one car body (one per section) */
	double body_pitch_inertia;  /* kg m^2, about its centre */
	double bogie_mass;          /* kg, one bogie frame */
	double bogie_pitch_inertia; /* kg m^2 */
	double wheelset_mass;       /* kg, unsprung, per wheelset */
	double wheel_radius;        /* m, on the running circle */
	double motor_mass;          /* kg per axle: a nose-suspended traction motor; 0: none
	                               (or already in the masses above) */
	double motor_axle_share;    /* 0..1: the share of motor_mass the axle carries
	                               (unsprung); the rest the bogie frame carries */
	double primary_stiffness;   /* N/m per wheelset, both sides together */
	double primary_damping;     /* N s/m per wheelset */
	double secondary_stiffness; /* N/m per bogie, both sides together */
	double secondary_damping;   /* N s/m per bogie */
	double secondary_friction;  /* N per bogie: a friction damper's force; 0: none */
	double hertz;               /* C_H, N/m^1.5 per wheel; 0: from the radius (rw_hertz_constant) */
} rw_vehicle_def;

/* Zhai's constant for a worn-profile wheel of radius R on a rail:
 * G = 4.57e-8 R^-0.149 m/N^(2/3), C_H = G^-1.5 (about 9e10 N/m^1.5 at
 * R = 0.625 m). */
RW_API double rw_hertz_constant(double radius);
/* Hertz linearised at the static wheel load P0 (N): 1.5 C_H^(2/3) P0^(1/3). */
RW_API double rw_hertz_linear_stiffness(double hertz, double load);

/* The P2 frequency, Hz: a wheelset's unsprung mass (kg, on one rail)
 * bouncing on the rail through the contact spring k_contact (N/m; 0: rigid
 * contact), the rail an undamped infinite beam on its foundation whose
 * receptance at the load is 1 / (8 EI beta^3), beta^4 = (k - m w^2) / 4EI:
 * the root of mass w^2 = (1 / (8 EI beta^3) + 1 / k_contact)^-1 below the
 * foundation's own frequency sqrt(k/m). */
RW_API double rw_p2_frequency(const rw_beam *beam, double mass, double k_contact);
/* The P2 frequency on the track's structure, Hz, into *frequency: a
 * wheelset's unsprung mass (kg, on one rail) on the contact spring
 * k_contact (N/m; 0: rigid) on the track's point receptance alpha, where
 * the wheel's response to a harmonic force on it,
 *   z / F = 1 / (1 / (alpha + 1 / k_contact) - mass Omega^2),
 * has its peak (the lowest peak of |z / F| from 1 to RW_P2_TO Hz, refined
 * by golden section to 1e-6 of its frequency; the damping of the track
 * included). The track is track's def with its static modulus set to
 * `modulus` (N/m^2, the layers' ballast scaled to it); on a discrete track
 * the wheel stands `over` metres past a sleeper (0: over it, half the
 * spacing: at mid-span). On the Winkler layer under an Euler-Bernoulli
 * rail without a Pasternak layer it is rw_p2_frequency's figure exactly
 * (the undamped beam's). RW_ERR_RANGE for a modulus the pads cannot give,
 * a mass or spring out of range, or no peak (an overdamped wheel). */
#define RW_P2_TO 2000.0
RW_API rw_status rw_p2_frequency_track(const rw_track *track, double modulus, double over,
                                       double mass, double k_contact, double *frequency);

/* Checks every mass, inertia, stiffness and the radius positive (damping,
 * friction and the motor zero or more, the share in 0..1) and the formula. */
RW_API rw_status rw_vehicle_def_check(const rw_vehicle_def *def);
/* The static axle load the masses give, N: the vehicle's weight over its
 * axles. */
RW_API double rw_vehicle_def_axle_load(const rw_vehicle_def *def);
/* Scales the body mass (and its pitch inertia with it) so that the static
 * axle load is axle_load (N); RW_ERR_RANGE when the bogies and wheelsets
 * alone weigh more. */
RW_API rw_status rw_vehicle_def_set_axle_load(rw_vehicle_def *def, double axle_load);

typedef enum rw_dof_kind {
	RW_DOF_BODY_BOUNCE,
	RW_DOF_BODY_PITCH,
	RW_DOF_BOGIE_BOUNCE,
	RW_DOF_BOGIE_PITCH,
	RW_DOF_WHEELSET,
} rw_dof_kind;

/* One degree of freedom: what moves, and which body, bogie or wheelset
 * (from 0, leading first). Bounce in m, pitch in rad. */
typedef struct rw_dof {
	rw_dof_kind kind;
	int index;
} rw_dof;

/* The model on one rail: its degrees of freedom, mass, damping and
 * stiffness matrices (constant), and where the wheelsets are. */
typedef struct rw_vehicle rw_vehicle;

RW_API rw_status rw_vehicle_create(rw_vehicle **out, const rw_vehicle_def *def);
RW_API void rw_vehicle_destroy(rw_vehicle *v);
/* A copy of v, its own to destroy (what a solver keeps of a vehicle built
 * once by its caller). */
RW_API rw_status rw_vehicle_copy(rw_vehicle **out, const rw_vehicle *v);
RW_API const rw_vehicle_def *rw_vehicle_get_def(const rw_vehicle *v);
RW_API int rw_vehicle_dof_count(const rw_vehicle *v);
RW_API rw_dof rw_vehicle_dof(const rw_vehicle *v, int i);
RW_API int rw_vehicle_bogie_count(const rw_vehicle *v);
RW_API int rw_vehicle_section_count(const rw_vehicle *v);
/* The wheels' offsets (leading first, from the leading wheel, m) and their
 * static loads on one rail on rigid track (N), from gravity and the
 * statics of the springs: the constant loads the vehicle stands for. */
RW_API void rw_vehicle_static_loads(const rw_vehicle *v, rw_loads *out);

/* A natural mode on rigid track (the wheelsets on the contact springs
 * linearised at their static loads). */
typedef struct rw_mode {
	double frequency;     /* Hz, undamped */
	double damping_ratio; /* of the mode, from the viscous dampers (phi' C phi / 2 w phi' M phi) */
	char name[48];        /* "body bounce", "bogie 2 pitch", "wheelset 3 bounce", ... */
} rw_mode;

/* The modes in ascending frequency; returns how many (the DOF count),
 * writing at most cap, or 0 when out of memory (a vehicle has at least one
 * degree of freedom). */
RW_API int rw_vehicle_modes(const rw_vehicle *v, rw_mode *out, int cap);

#ifdef __cplusplus
}
#endif
#endif
