/* The Pasternak shear layer, -G_p w'' in the rail's equation: its
 * element stiffness G_p times the integral of N_a' N_b' (N the rail's
 * shapes of w, their slopes from the rail's own evaluation), by 4-point
 * Gauss-Legendre, exact for the quadratic slopes of both rails; and the
 * foundations that carry it: over the Winkler layer, and alone under a
 * layered support, whose rail seats are the window's (beam/seats.h). */
#include "beam/structure.h"

#include "numeric/element.h"

#include <string.h>

static const double gauss_x[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                  0.8611363115940526};
static const double gauss_w[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                  0.3478548451374538};

/* Adds G_p times the integral of N_a' N_b' over an element of length h. */
static void add_shear_layer(const rw_track_def *d, const rw_rail_ops *rail, double h,
                            double k[16])
{
	if (!(d->pasternak > 0.0))
		return;
	for (int q = 0; q < 4; q++) {
		const double s = 0.5 + 0.5 * gauss_x[q], wq = 0.5 * h * gauss_w[q] * d->pasternak;
		double slope[4];
		for (int a = 0; a < 4; a++) {
			double unit[4] = {0.0, 0.0, 0.0, 0.0}, out[RW_EVAL_COUNT];
			unit[a] = 1.0;
			rail->eval(d, unit, s, h, out);
			slope[a] = out[RW_EVAL_DW];
		}
		for (int a = 0; a < 4; a++)
			for (int b = 0; b < 4; b++)
				k[4 * a + b] += wq * slope[a] * slope[b];
	}
}

static void over_winkler(const rw_track *track, const rw_rail_ops *rail, double xa, double h,
                         double k[16], double c[16])
{
	rw_winkler.element(track, rail, xa, h, k, c);
	add_shear_layer(&track->def, rail, h, k);
}

static void under_seats(const rw_track *track, const rw_rail_ops *rail, double xa, double h,
                        double k[16], double c[16])
{
	(void)xa;
	memset(k, 0, 16 * sizeof *k);
	memset(c, 0, 16 * sizeof *c);
	add_shear_layer(&track->def, rail, h, k);
}

const rw_foundation_ops rw_winkler_pasternak = {.name = "Winkler and Pasternak",
                                                .element = over_winkler};
const rw_foundation_ops rw_seated = {.name = "rail seats (and Pasternak)",
                                     .element = under_seats};
