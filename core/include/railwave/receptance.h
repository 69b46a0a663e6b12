/* railwave core: the track in the frequency domain: its receptance (the
 * rail's displacement per unit harmonic force, what a track engineer
 * measures with an instrumented hammer), its resonances and its critical
 * speed. SI: Hz, m, m/N. The receptance is complex with the e^(i Omega t)
 * convention: |alpha| its magnitude, atan2(im, re) its phase (negative: the
 * displacement lags the force). Loss factors act here (the layers'
 * k (1 + i eta)). Nothing is allocated. */
#ifndef RAILWAVE_RECEPTANCE_H
#define RAILWAVE_RECEPTANCE_H

#include "railwave/track.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The highest frequency asked for, Hz: above it the discrete track's
 * decaying waves (e^(-beta d) per bay) lose more digits to rounding than a
 * plot can afford. */
#define RW_RECEPTANCE_MAX_FREQUENCY 2e4
/* The most frequencies in one sweep. */
#define RW_RECEPTANCE_MAX_POINTS 1000000

/* The receptance alpha = w(x_response) / F of a uniform, linear track under
 * a harmonic force F at x_force (m, along the track; a discrete track's
 * sleepers lie at sleeper_offset + n sleeper_spacing, so the force over a
 * sleeper is x_force = sleeper_offset, at mid-span half a spacing on),
 * at frequency (Hz, 0 to RW_RECEPTANCE_MAX_FREQUENCY; 0 gives the static
 * flexibility), m/N. x_response = x_force: the point receptance, else the
 * transfer receptance. Smeared (the Winkler layer too): the residues of the
 * wavenumber integral in closed form (D depends on kappa^2 alone); discrete:
 * periodic-structure theory (one bay's transfer matrix over the bare rail
 * and the seat's point stiffness, its Floquet waves); both in core/src/
 * freq/receptance.c. An undamped track's propagating waves are taken in the
 * limit of vanishing damping (outgoing). RW_ERR_NOT_UNIFORM, RW_ERR_NONLINEAR
 * (a support law other than linear, or friction), RW_ERR_RANGE (a
 * frequency or a position out of range), RW_ERR_NONFINITE (an undamped
 * track exactly at a resonance). */
RW_API rw_status rw_receptance(const rw_track *track, double frequency, double x_force,
                               double x_response, double *re, double *im);

/* rw_receptance at count frequencies log-spaced from `from` to `to` (Hz,
 * 0 < from <= to, from < to when count > 1; from alone when count is 1),
 * into the caller's arrays of count: frequency[i] = from (to/from)^(i /
 * (count - 1)), and alpha there. 1 <= count <= RW_RECEPTANCE_MAX_POINTS.
 * On a failure the arrays hold what was done before it. */
RW_API rw_status rw_receptance_sweep(const rw_track *track, double from, double to, int count,
                                     double x_force, double x_response, double *frequency,
                                     double *re, double *im);

/* What a resonance of a track is, each found on the point receptance at a
 * sleeper (smeared: under the force) over RW_RESONANCE_FROM to
 * RW_RESONANCE_TO Hz (on a discrete track to 0.8 of the pinned-pinned
 * frequency), each extremum of |alpha| refined by golden section to 1e-6
 * of its frequency:
 * - a full-track resonance: a peak of |alpha| below the sleeper
 *   anti-resonance, the rail and the sleepers (and a ballast mass) bouncing
 *   together on the ballast (and the subgrade); on the Winkler layer every
 *   peak, the rail bouncing on the foundation;
 * - the sleeper anti-resonance: the minimum of |alpha| nearest to (within a
 *   factor 2 of) the frequency where the undamped seat's stiffness is
 *   infinite (the sleeper on the ballast resonating against the pad,
 *   sqrt((k_pad + k_ballast) / m_sleeper) / 2 pi without a ballast mass):
 *   the sleeper holds the pad still, the rail sees a rigid seat;
 * - the pad resonance: the first peak above it, the rail bouncing on the
 *   pads' stiffness with the sleepers nearly still;
 * - the pinned-pinned resonance (discrete): the rail's bending wave of
 *   wavelength twice the spacing, with nodes at the sleepers, which then do
 *   not move (rw_track_pinned_pinned): the peak of the point |alpha| at
 *   mid-span, unbounded (no damping reaches the mode: the rail has none and
 *   the seats do not move); the receptance given is the sleeper's there,
 *   where it has a kink, falling still (Euler-Bernoulli R65 at 0.55 m
 *   1760 Hz, Timoshenko with shear coefficient 0.4 1250 Hz);
 * - the pinned-pinned anti-resonance (discrete): the sleeper's dip, the
 *   minimum of its |alpha| just above (within 1.3 times) the pinned-pinned
 *   frequency (on the tracks of the tests 1 to 3 % above it). */
#define RW_RESONANCE_FROM 1.0
#define RW_RESONANCE_TO 5000.0
typedef enum rw_resonance_kind {
	RW_RESONANCE_FULL_TRACK,
	RW_RESONANCE_SLEEPER_ANTI,
	RW_RESONANCE_PAD,
	RW_RESONANCE_PINNED_PINNED,
	RW_RESONANCE_PINNED_ANTI,
} rw_resonance_kind;

typedef struct rw_resonance {
	rw_resonance_kind kind;
	const char *name; /* "full-track resonance", "sleeper anti-resonance", "pad resonance",
	                     "pinned-pinned resonance", "pinned-pinned anti-resonance" */
	double frequency; /* Hz */
	double re, im;    /* the point receptance there, m/N */
} rw_resonance;

#define RW_MAX_RESONANCES 8
/* The track's resonances in order of frequency, into out (of
 * RW_MAX_RESONANCES), and how many; refusals as rw_receptance's. */
RW_API rw_status rw_track_resonances(const rw_track *track, rw_resonance *out, int *count);

/* A discrete track's pinned-pinned frequency, Hz (0 on a smeared one): the
 * bare rail's free wave of wavenumber pi / spacing, Euler-Bernoulli
 * (pi / d)^2 sqrt(EI / m) / 2 pi, Timoshenko the lower of its two. */
RW_API double rw_track_pinned_pinned(const rw_track *track);

/* The critical speed of the track def describes (checked by rw_track_init)
 * with its static modulus set to `modulus` (N/m^2; a layered track's
 * ballast scaled to it), m/s: the lowest speed at which a moving load meets
 * a free wave of the undamped track whose group speed equals its phase
 * speed (core/src/freq/dispersion.h says how it is found). On the Winkler
 * layer under an Euler-Bernoulli rail without a Pasternak layer,
 * rw_beam_critical_speed; a discrete track's is its smeared equivalent's.
 * RW_ERR_RANGE when the pads cannot give that modulus. */
RW_API rw_status rw_track_critical_speed(const rw_track_def *def, double modulus,
                                         double *speed);

#ifdef __cplusplus
}
#endif
#endif
