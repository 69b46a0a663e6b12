/* The Euler-Bernoulli rail behind the window's rail table
 * (beam/structure.h): the Hermite cubic element of numeric/element.c,
 * with the bending stiffness EI and the mass of rail and participating
 * track. */
#include "beam/structure.h"

#include "numeric/element.h"

static void matrices(const rw_track_def *d, double h, double k[16], double m[16])
{
	rw_element_bending(d->rail.ei, h, k);
	rw_element_mass(d->rail.mass + d->added_mass, h, m);
}

static void shape(const void *ctx, double s, double h, double n[4])
{
	(void)ctx;
	rw_element_shape(s, h, n);
}

static void eval(const rw_track_def *d, const double q[4], double s, double h, double out[4])
{
	(void)d;
	rw_element_eval(q, s, h, out);
}

static void load_inside(const rw_track_def *d, double h, double a, double p, double x,
                        double out[4])
{
	rw_element_clamped_load(d->rail.ei, h, a, p, x, out);
}

const rw_rail_ops rw_euler_bernoulli = {
    .name = "Euler-Bernoulli",
    .matrices = matrices,
    .shape = shape,
    .eval = eval,
    .load_inside = load_inside,
};
