/* The receptance of a track's uniform structure (internal: the public
 * calls of railwave/receptance.h, the resonances and the P2 peak of
 * vehicle/def.c go through it). */
#ifndef RW_FREQ_RECEPTANCE_H
#define RW_FREQ_RECEPTANCE_H

#include "freq/local.h"

/* The rail's displacement at x_response per unit harmonic force at
 * x_force (m, along the track; a discrete track's sleepers at offset + n
 * spacing), at frequency f (Hz, >= 0; 0: the static flexibility), m/N
 * complex, with the e^(i Omega t) convention: a dashpot's force leads.
 * RW_ERR_NONFINITE at an exact resonance of an undamped structure. */
rw_status rw_local_receptance(const rw_local *l, double f, double x_force, double x_response,
                              double complex *alpha);

/* The frequency of the pinned-pinned mode of a discrete track, Hz: the bare
 * rail's free wave of wavenumber pi / spacing (nodes at the sleepers,
 * which then do not move): Euler-Bernoulli (pi / d)^2 sqrt(EI / m) / 2 pi,
 * Timoshenko the lower root of its two-branch relation at that wavenumber. */
double rw_local_pinned_pinned(const rw_local *l);

#endif
