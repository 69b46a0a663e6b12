/* The exact steady state of a structured smeared track (steady_track.c),
 * behind rw_steady_init_track, rw_steady_eval and rw_steady_decay
 * (internal; the tests reach rw_steady_init_local to put the Winkler layer
 * through it). */
#ifndef RW_SOLVE_STEADY_LOCAL_H
#define RW_SOLVE_STEADY_LOCAL_H

#include "railwave/steady.h"

#include "freq/local.h"

/* The steady state of the structure l at speed (m/s) through the general
 * dispersion polynomial, whatever the structure (the Winkler layer too);
 * beam is what st->beam reports. Refusals as rw_steady_init_track's but
 * for the track's. */
rw_status rw_steady_init_local(rw_steady *st, const rw_local *l, const rw_beam *beam,
                               double speed);
/* rw_steady_eval's and rw_steady_decay's structured parts. */
void rw_steady_eval_structured(const rw_steady *st, const rw_loads *v, double xi, rw_point *out);
void rw_steady_decay_structured(const rw_steady *st, double ratio, double *ahead,
                                double *behind);

#endif
