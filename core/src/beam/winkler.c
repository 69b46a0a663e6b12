/* The Winkler layer behind the window's foundation table
 * (beam/structure.h): the track's k(x) and c(x) integrated against the
 * rail's shapes by Gauss quadrature split at the track's kinks and jumps.
 * What its nonlinear laws add over k w is beam/support_law.c. */
#include "beam/structure.h"

#include "numeric/element.h"

static double track_k(const void *t, double x) { return rw_track_modulus_at(t, x); }
static double track_c(const void *t, double x) { return rw_track_damping_at(t, x); }

static void element(const rw_track *track, const rw_rail_ops *rail, double xa, double h,
                    double k[16], double c[16])
{
	double br[RW_ELEMENT_MAX_BREAKS];
	int nb = rw_track_breaks(track, xa, xa + h, br, RW_ELEMENT_MAX_BREAKS);
	if (nb > RW_ELEMENT_MAX_BREAKS)
		nb = RW_ELEMENT_MAX_BREAKS;
	rw_element_integrate(track_k, track, rail->shape, &track->def, br, nb, xa, h, k);
	rw_element_integrate(track_c, track, rail->shape, &track->def, br, nb, xa, h, c);
}

const rw_foundation_ops rw_winkler = {.name = "Winkler", .element = element};
