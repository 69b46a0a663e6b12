/* The Euler-Bernoulli rail behind the window's rail table
 * (beam/structure.h): the Hermite cubic element of numeric/element.c,
 * with the bending stiffness EI and the mass of rail and participating
 * track. The section's rotation is w'. */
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

/* psi = w' and its derivatives */
static void rotation_is_slope(double out[RW_EVAL_COUNT])
{
	out[RW_EVAL_PSI] = out[RW_EVAL_DW];
	out[RW_EVAL_DPSI] = out[RW_EVAL_D2W];
	out[RW_EVAL_D2PSI] = out[RW_EVAL_D3W];
}

static void eval(const rw_track_def *d, const double q[4], double s, double h,
                 double out[RW_EVAL_COUNT])
{
	(void)d;
	rw_element_eval(q, s, h, out);
	rotation_is_slope(out);
}

static void load_inside(const rw_track_def *d, double h, double a, double p, double x,
                        double out[RW_EVAL_COUNT])
{
	rw_element_clamped_load(d->rail.ei, h, a, p, x, out);
	rotation_is_slope(out);
}

static double deflection_inside(const rw_track_def *d, double h, double a, double p, double x)
{
	double acc[4] = {0.0, 0.0, 0.0, 0.0};
	rw_element_clamped_load(d->rail.ei, h, a, p, x, acc);
	return acc[0];
}

const rw_rail_ops rw_euler_bernoulli = {
    .name = "Euler-Bernoulli",
    .matrices = matrices,
    .w_gram = NULL,
    .shape = shape,
    .eval = eval,
    .load_inside = load_inside,
    .deflection_inside = deflection_inside,
};
