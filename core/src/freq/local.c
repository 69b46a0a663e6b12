/* The track's uniform structure at one place. */
#include "freq/local.h"

#include "model/check.h"
#include "model/layers.h"

#include <math.h>

rw_status rw_local_from_def(const rw_track_def *d, double modulus, double damping, rw_local *out)
{
	if (rw_need_positive(modulus, "static modulus, N/m^2") ||
	    rw_need_nonnegative(damping, "damping, N*s/m^2"))
		return RW_ERR_RANGE;
	out->timoshenko = d->rail_model == RW_RAIL_TIMOSHENKO;
	out->ei = d->rail.ei;
	out->mass = d->rail.mass + d->added_mass;
	out->kga = 0.0;
	out->rhoi = 0.0;
	if (out->timoshenko)
		rw_track_timoshenko(d, &out->kga, &out->rhoi);
	out->pasternak = d->pasternak;
	out->layered = d->layers.enabled;
	out->discrete = out->layered && d->layers.sleepers == RW_SLEEPERS_DISCRETE;
	out->spacing = d->sleeper_spacing;
	out->offset = d->layers.sleeper_offset;
	out->modulus = modulus;
	out->damping = damping;
	return rw_layers_scaled(&d->layers, d->sleeper_spacing, modulus, &out->layers);
}

void rw_local_at(const rw_track *t, double x, rw_local *out)
{
	rw_status st =
	    rw_local_from_def(&t->def, rw_track_modulus_at(t, x), rw_track_damping_at(t, x), out);
	(void)st; /* rw_track_init has checked every modulus the track reaches */
}

double complex rw_local_seat(const rw_local *l, double omega)
{
	return rw_layers_dynamic(&l->layers, omega);
}

double complex rw_local_support(const rw_local *l, double omega)
{
	if (l->layered)
		return rw_layers_dynamic(&l->layers, omega) / l->spacing;
	return l->modulus + (double complex)I * omega * l->damping;
}

static bool layer_undamped(const rw_layer *y) { return y->damping == 0.0 && y->loss_factor == 0.0; }

bool rw_local_undamped(const rw_local *l)
{
	if (!l->layered)
		return l->damping == 0.0;
	const rw_layers *y = &l->layers;
	return layer_undamped(&y->pad) && layer_undamped(&y->ballast) &&
	       (y->ballast_mass == 0.0 || layer_undamped(&y->subgrade));
}

rw_status rw_local_viscous(const rw_local *l, const char *what)
{
	if (!l->layered)
		return RW_OK;
	const rw_layer *y[3] = {&l->layers.pad, &l->layers.ballast, &l->layers.subgrade};
	const char *names[3] = {"pad", "ballast", "subgrade"};
	for (int i = 0; i < 3; i++)
		if (y[i]->loss_factor > 0.0)
			return rw_range("%s loss factor %g: %s needs viscous damping (give the %s a "
			                "damping in N*s/m instead)",
			                names[i], y[i]->loss_factor, what, names[i]);
	return RW_OK;
}
