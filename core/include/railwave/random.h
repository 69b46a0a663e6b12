/* railwave core: splitmix64, the seeded generator behind every random
 * input (the track's random modulus field, the random rail profile's
 * phases), for a program that wants the same numbers (a Monte Carlo
 * sweep's seed of each realisation). Its output is the same on every
 * platform, so a seed names one sequence everywhere.
 */
#ifndef RAILWAVE_RANDOM_H
#define RAILWAVE_RANDOM_H

#include "railwave/status.h"

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* The next output of the stream whose state is *state, which it advances
 * (Steele, Lea & Flood 2014, in Vigna's public-domain form: the state
 * steps by the golden gamma 0x9e3779b97f4a7c15, the output mixes it). */
RW_API uint64_t rw_splitmix64(uint64_t *state);
/* Output i (from 0) of the stream whose state starts at seed: what the
 * (i + 1)-th rw_splitmix64 from that state returns, without stepping
 * through the others. */
RW_API uint64_t rw_splitmix64_at(uint64_t seed, uint64_t i);

#ifdef __cplusplus
}
#endif
#endif
