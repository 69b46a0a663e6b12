/* The rail seat's layers (pad, sleeper, ballast, ballast mass, subgrade):
 * their checks, their static modulus, their scaling to a modulus and their
 * dynamic stiffness; and the Timoshenko rail's checks. */
#include "railwave/railwave.h"

#include "model/check.h"
#include "model/layers.h"

#include <complex.h>
#include <math.h>

/* I is a float complex; J keeps every product in double. */
#define J ((double complex)I)

/* A layer's spring in series with another: 1 / (1/a + 1/b). */
static double series(double a, double b) { return a * b / (a + b); }

static double below_sleeper(const rw_layers *l)
{
	double k = l->ballast.stiffness;
	return l->ballast_mass > 0.0 ? series(k, l->subgrade.stiffness) : k;
}

double rw_layers_modulus(const rw_layers *l, double spacing)
{
	return series(l->pad.stiffness, below_sleeper(l)) / spacing;
}

rw_status rw_layers_scaled(const rw_layers *l, double spacing, double modulus, rw_layers *out)
{
	*out = *l;
	if (!l->enabled)
		return RW_OK;
	const double own = rw_layers_modulus(l, spacing);
	if (modulus == own)
		return RW_OK;
	/* 1 / (modulus spacing) = 1 / k_p + 1 / (f k_below): f scales the ballast
	 * and the subgrade alike */
	const double rest = 1.0 / (modulus * spacing) - 1.0 / l->pad.stiffness;
	if (!(rest > 0.0) || !isfinite(rest))
		return rw_range("static modulus %g N/m^2 at %g m sleeper spacing: below what the "
		                "pads alone give, %g N/m^2 (pad stiffness %g N/m over the spacing)",
		                modulus, spacing, l->pad.stiffness / spacing, l->pad.stiffness);
	const double f = 1.0 / (rest * below_sleeper(l));
	out->ballast.stiffness *= f;
	out->subgrade.stiffness *= f;
	return RW_OK;
}

/* k + i omega c, or k (1 + i eta sign omega): the layer's dynamic stiffness. */
static double complex layer_stiffness(const rw_layer *y, double omega)
{
	if (y->loss_factor > 0.0)
		return y->stiffness * (1.0 + J * y->loss_factor * (omega > 0.0   ? 1.0
		                                                   : omega < 0.0 ? -1.0
		                                                                 : 0.0));
	return y->stiffness + J * omega * y->damping;
}

double complex rw_layers_dynamic(const rw_layers *l, double omega)
{
	double complex below = layer_stiffness(&l->ballast, omega);
	if (l->ballast_mass > 0.0) {
		double complex sub =
		    layer_stiffness(&l->subgrade, omega) - l->ballast_mass * omega * omega;
		below = below * sub / (below + sub);
	}
	const double complex sleeper = below - l->sleeper_mass * omega * omega;
	const double complex pad = layer_stiffness(&l->pad, omega);
	return pad * sleeper / (pad + sleeper);
}

void rw_layers_stiffness(const rw_layers *l, double omega, double *re, double *im)
{
	double complex k = rw_layers_dynamic(l, omega);
	*re = creal(k);
	*im = cimag(k);
}

static rw_status check_layer(const rw_layer *y, const char *name, bool required)
{
	if (required ? !rw_positive(y->stiffness) : !rw_nonnegative(y->stiffness))
		return rw_range("%s stiffness %g N/m: must be %s and finite", name, y->stiffness,
		                required ? "positive" : "0 or more");
	if (!rw_nonnegative(y->damping))
		return rw_range("%s damping %g N*s/m: must be 0 or more and finite", name,
		                y->damping);
	if (!(y->loss_factor >= 0.0 && y->loss_factor <= 2.0))
		return rw_range("%s loss factor %g: must be 0 to 2", name, y->loss_factor);
	return RW_OK;
}

rw_status rw_layers_check(const rw_layers *l, double spacing, double largest_modulus)
{
	if (!l->enabled)
		return RW_OK;
	rw_status st = check_layer(&l->pad, "pad", true);
	if (!st)
		st = check_layer(&l->ballast, "ballast", true);
	if (!st)
		st = check_layer(&l->subgrade, "subgrade", l->ballast_mass > 0.0);
	if (st)
		return st;
	if (!rw_positive(l->sleeper_mass))
		return rw_range("sleeper mass %g kg per rail seat: must be positive and finite",
		                l->sleeper_mass);
	if (!rw_nonnegative(l->ballast_mass))
		return rw_range("ballast mass %g kg per rail seat: must be 0 or more and finite",
		                l->ballast_mass);
	if (l->ballast_mass == 0.0 && l->subgrade.stiffness > 0.0)
		return rw_range("subgrade stiffness %g N/m without a ballast mass: the subgrade "
		                "carries the ballast mass (give one)",
		                l->subgrade.stiffness);
	if (l->sleepers != RW_SLEEPERS_SMEARED && l->sleepers != RW_SLEEPERS_DISCRETE)
		return rw_range("sleepers %d: smeared or discrete", (int)l->sleepers);
	if (!isfinite(l->sleeper_offset))
		return rw_range("sleeper offset %g m: must be finite", l->sleeper_offset);
	if (!(largest_modulus * spacing < l->pad.stiffness))
		return rw_range("pad stiffness %g N/m: the track's static modulus reaches %g N/m^2, "
		                "%g N/m a rail seat at %g m spacing, which pads this soft cannot "
		                "give (the pads must be stiffer than a seat's static stiffness)",
		                l->pad.stiffness, largest_modulus, largest_modulus * spacing,
		                spacing);
	return RW_OK;
}

rw_status rw_rail_model_check(const rw_track_def *d)
{
	if (d->rail_model != RW_RAIL_EULER_BERNOULLI && d->rail_model != RW_RAIL_TIMOSHENKO)
		return rw_range("rail model %d: euler-bernoulli or timoshenko", (int)d->rail_model);
	if (!rw_nonnegative(d->pasternak))
		return rw_range("Pasternak shear %g N: must be 0 or more and finite", d->pasternak);
	if (d->pasternak > 0.0 && d->layers.enabled && d->layers.sleepers == RW_SLEEPERS_DISCRETE)
		return rw_range("Pasternak shear %g N on discrete sleepers: a shear layer needs a "
		                "continuous support (smeared sleepers or the Winkler layer)",
		                d->pasternak);
	if (d->rail_model != RW_RAIL_TIMOSHENKO)
		return RW_OK;
	if (!rw_positive(d->rail.area))
		return rw_range("rail area %g m^2: a Timoshenko rail needs its cross-section "
		                "(positive)",
		                d->rail.area);
	if (!rw_positive(d->shear_modulus))
		return rw_range("shear modulus %g Pa: must be positive and finite", d->shear_modulus);
	if (!(d->shear_coefficient > 0.0 && d->shear_coefficient <= 1.0))
		return rw_range("shear coefficient %g: must be above 0 up to 1",
		                d->shear_coefficient);
	return RW_OK;
}
