/* Which rail and which foundation a track is (beam/structure.h): today
 * every track is the paper's, an Euler-Bernoulli rail on a Winkler layer;
 * a track definition that asks for another picks its table here. */
#include "beam/structure.h"

const rw_rail_ops *rw_rail_of(const rw_track_def *d)
{
	(void)d;
	return &rw_euler_bernoulli;
}

const rw_foundation_ops *rw_foundation_of(const rw_track_def *d)
{
	(void)d;
	return &rw_winkler;
}
