/* Which rail and which foundation a track is (beam/structure.h): the
 * paper's Euler-Bernoulli rail or a Timoshenko one; the Winkler layer,
 * with a Pasternak shear layer over it, or rail seats (pads, sleepers,
 * ballast: beam/seats.h) with the shear layer only where they are
 * smeared. */
#include "beam/structure.h"

const rw_rail_ops *rw_rail_of(const rw_track_def *d)
{
	return d->rail_model == RW_RAIL_TIMOSHENKO ? &rw_timoshenko : &rw_euler_bernoulli;
}

const rw_foundation_ops *rw_foundation_of(const rw_track_def *d)
{
	if (d->layers.enabled)
		return &rw_seated;
	return d->pasternak > 0.0 ? &rw_winkler_pasternak : &rw_winkler;
}
