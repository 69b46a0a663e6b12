/* railwave core: the bounds of the inputs, written once.
 *
 * The core's checks, the program's options and files, the explorer's keys
 * and their help, and every message that states a range read them from
 * here. SI, like every public header; the comment gives each in the units
 * the user sees (railwave/units.h converts them exactly).
 */
#ifndef RAILWAVE_LIMITS_H
#define RAILWAVE_LIMITS_H

/* Wheel harmonics of the paper's eq. 2: orders 1 to this (k of the
 * circumference). */
#define RW_HARMONIC_ORDER_MAX 50

/* A measured rail profile: at most this far between two rows, m (1 m). */
#define RW_PROFILE_GAP_MAX 1.0

/* A wheel flat: at most this long, m (500 mm). */
#define RW_FLAT_LENGTH_MAX 0.5

/* A dipped joint: a half angle up to this, rad (50 mrad). */
#define RW_JOINT_DIP_MAX 0.05

/* The FRA track classes of a random rail profile: 1 (the worst) to this
 * (the best). */
#define RW_FRA_CLASS_MAX 6

/* The vehicle's speed, m/s: 0 to 10 000 km/h. */
#define RW_SPEED_MAX (1e4 / 3.6)

/* An axle load, N: above 0 up to 10 000 kN (--axle-load; a wheel's load
 * of --loads alike). */
#define RW_AXLE_LOAD_MAX 1e7

/* The axle loads a locomotive has, N: 20 kN (lighter than any locomotive
 * axle) to 350 kN (the heaviest freight axles, about 35 t). The
 * explorer's a/A keys stay within them. */
#define RW_AXLE_LOAD_TYPICAL_MIN 20e3
#define RW_AXLE_LOAD_TYPICAL_MAX 350e3

#endif
