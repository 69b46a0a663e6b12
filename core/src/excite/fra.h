/* The FRA random profile's synthesis (internal): its grid, its line
 * spectrum and its phases, declared here so that the core's tests can check
 * the synthesis against the PSD it stands for, not only the profile it
 * gives. Why a logarithmic grid: excite/README.md.
 */
#ifndef RW_EXCITE_FRA_H
#define RW_EXCITE_FRA_H

#include <stdint.h>

/* Cosines in the sum: bins 0.43 % wide; the closest pair beats over 19 km. */
#define RW_FRA_MODES 1024
/* m between the grid points the profile is synthesised at: 20 per shortest
 * wavelength, where the cubic interpolation between them is within 2.3e-4
 * of the cosine it samples. */
#define RW_FRA_STEP 0.05
/* Grid intervals per chunk (204.8 m) and per block: each block starts its
 * rotation from an exact cosine at a grid index that is a multiple of
 * RW_FRA_BLOCK, so every grid value is a function of its index alone,
 * whichever chunk computes it. */
#define RW_FRA_CHUNK 4096
#define RW_FRA_BLOCK 128
/* Chunks kept: a vehicle spans two at most, forwards or backwards. */
#define RW_FRA_SLOTS 4

/* Edge i (0..RW_FRA_MODES) of the wavenumber bins, rad/m, from
 * 2 pi / RW_FRA_LAMBDA_MAX up to 2 pi / RW_FRA_LAMBDA_MIN. */
double rw_fra_edge(int i);
/* The line spectrum of FRA class 1..6: each mode's wavenumber (rad/m, the
 * geometric centre of its bin) and amplitude (m, sqrt(2 x the PSD's
 * integral over the bin)). */
void rw_fra_lines(int track_class, double *omega, double *amplitude);
/* Each mode's phase (rad, uniform in [0, 2 pi)) from seed. */
void rw_fra_phases(uint64_t seed, double *phase);

#endif
