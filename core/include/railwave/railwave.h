/* railwave core: a rail as an Euler-Bernoulli beam on a viscoelastic Winkler
 * foundation under the moving wheels of a multi-axle locomotive.
 *
 *   EI w'''' + m w_tt + c w_t + k(x) w = sum_j P_j delta(x - x_j(t))
 *
 * Everything in these headers is SI: m, s, kg, N, Pa (N/m^2 for a foundation
 * modulus per metre of rail), N s/m^2 for damping per metre of rail.
 * w is positive downward; x grows in the direction of travel; xi = x - x_lead
 * is the moving coordinate, positive ahead of the leading wheel.
 *
 * The core depends on libc and libm only. It never prints, reads files or
 * exits: recoverable failures return an rw_status, programmer errors assert.
 *
 *   railwave/status.h   status codes and messages
 *   railwave/alloc.h    the allocation hook every allocation goes through
 *   railwave/track.h    rail, seasons, the uniform beam, the track
 *   railwave/loads.h     constant wheel loads from an axle formula or a list
 *   railwave/vehicle.h   the vehicle as masses on springs (the coupled model)
 *   railwave/irregular.h wheel and rail irregularities
 *   railwave/field.h    a field's quantities and metrics
 *   railwave/steady.h   the exact steady state on uniform track
 *   railwave/receptance.h the track's receptance, resonances, critical speed
 *   railwave/fe.h       the time-domain finite-element solver
 *   railwave/units.h    user units <-> SI (header only)
 *   railwave/limits.h   the bounds of the inputs (header only)
 *   railwave/random.h   splitmix64, the seeded generator of the random inputs
 */
#ifndef RAILWAVE_H
#define RAILWAVE_H

#include "railwave/alloc.h"
#include "railwave/fe.h"
#include "railwave/field.h"
#include "railwave/irregular.h"
#include "railwave/limits.h"
#include "railwave/random.h"
#include "railwave/receptance.h"
#include "railwave/status.h"
#include "railwave/steady.h"
#include "railwave/track.h"
#include "railwave/loads.h"
#include "railwave/vehicle.h"
#include "railwave/version.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The library's version, "MAJOR.MINOR.PATCH": that of the code linked,
 * which may differ from RW_VERSION_STRING of the headers compiled with. */
RW_API const char *rw_version(void);

#ifdef __cplusplus
}
#endif
#endif
