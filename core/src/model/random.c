/* splitmix64 (railwave/random.h): the core's one seeded generator. */
#include "railwave/random.h"

#define GOLDEN_GAMMA 0x9E3779B97F4A7C15u

uint64_t rw_splitmix64(uint64_t *state)
{
	uint64_t z = (*state += GOLDEN_GAMMA);
	z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
	z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
	return z ^ (z >> 31);
}

uint64_t rw_splitmix64_at(uint64_t seed, uint64_t i)
{
	uint64_t state = seed + i * GOLDEN_GAMMA;
	return rw_splitmix64(&state);
}
