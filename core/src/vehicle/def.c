/* The vehicle's definition: its checks, its weight and the Hertz constant;
 * the P2 frequency on the paper's track and on any track's structure. */
#include "railwave/railwave.h"
#include "railwave/vehicle.h"

#include "freq/receptance.h"
#include "model/check.h"
#include "numeric/golden.h"

#include <complex.h>
#include <math.h>

double rw_hertz_constant(double radius)
{
	double g = 4.57e-8 * pow(radius, -0.149); /* m / N^(2/3), Zhai */
	return pow(g, -1.5);
}

double rw_hertz_linear_stiffness(double hertz, double load)
{
	return 1.5 * pow(hertz, 2.0 / 3.0) * cbrt(load);
}

double rw_p2_frequency(const rw_beam *b, double mass, double k_contact)
{
	/* mass w^2 rises from 0 and the track's stiffness falls to 0 at the
	 * foundation's frequency: one root between, by bisection */
	double lo = 0.0, hi = sqrt(b->modulus / b->mass);
	for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; i++) {
		double w = 0.5 * (lo + hi);
		double beta = pow((b->modulus - b->mass * w * w) / (4.0 * b->ei), 0.25);
		double k = 8.0 * b->ei * beta * beta * beta;
		if (k_contact > 0.0)
			k = 1.0 / (1.0 / k + 1.0 / k_contact);
		if (mass * w * w < k)
			lo = w;
		else
			hi = w;
	}
	return 0.5 * (lo + hi) / (2.0 * M_PI);
}

typedef struct wheel_on_track {
	const rw_local *l;
	double over;   /* m, the force's place */
	double mass;   /* kg */
	double spring; /* 1 / k_contact, m/N */
} wheel_on_track;

/* log |z / F| of the wheel at f Hz */
static double wheel_level(const wheel_on_track *w, double f)
{
	double complex a;
	const double x = w->l->offset + w->over;
	if (rw_local_receptance(w->l, f, x, x, &a) != RW_OK)
		return NAN;
	const double omega = 2.0 * M_PI * f;
	return -log(cabs(1.0 / (a + w->spring) - w->mass * omega * omega));
}

static double wheel_at(const void *ctx, double x) { return wheel_level(ctx, exp(x)); }

#define P2_FROM 1.0
#define P2_GRID 400

rw_status rw_p2_frequency_track(const rw_track *t, double modulus, double over, double mass,
                                double k_contact, double *frequency)
{
	const rw_track_def *d = &t->def;
	if (rw_need_positive(mass, "unsprung mass, kg") ||
	    rw_need_nonnegative(k_contact, "contact stiffness, N/m") ||
	    rw_need_finite(over, "wheel position past a sleeper, m"))
		return RW_ERR_RANGE;
	if (d->rail_model == RW_RAIL_EULER_BERNOULLI && !d->layers.enabled && d->pasternak == 0.0) {
		if (rw_need_positive(modulus, "static modulus, N/m^2"))
			return RW_ERR_RANGE;
		rw_beam b = {d->rail.ei, d->rail.mass + d->added_mass, modulus, d->damping};
		*frequency = rw_p2_frequency(&b, mass, k_contact);
		return RW_OK;
	}
	rw_local l;
	rw_status st = rw_local_from_def(d, modulus, d->damping, &l);
	if (st)
		return st;
	const wheel_on_track w = {&l, over, mass, k_contact > 0.0 ? 1.0 / k_contact : 0.0};
	const double lo = log(P2_FROM), h = (log(RW_P2_TO) - lo) / (P2_GRID - 1);
	double prev = wheel_level(&w, P2_FROM), cur = wheel_level(&w, exp(lo + h));
	for (int i = 1; i + 1 < P2_GRID; i++) {
		const double x = lo + (double)i * h, next = wheel_level(&w, exp(x + h));
		if (cur > prev && cur >= next) {
			*frequency = exp(rw_golden_max(wheel_at, &w, x - h, x + h, 1e-7, NULL));
			return RW_OK;
		}
		prev = cur;
		cur = next;
	}
	return rw_range("unsprung mass %g kg on this track: the wheel's response has no peak "
	                "from %g to %g Hz (overdamped)",
	                mass, P2_FROM, RW_P2_TO);
}

rw_status rw_vehicle_def_check(const rw_vehicle_def *d)
{
	const rw_formula *f = &d->formula;
	if (f->sections < 1 || f->bogies < 1 || f->axles < 1 || f->sections > 8)
		return rw_range("formula %d sections x %d bogies x %d axles: each at least 1, at "
		                "most 8 sections",
		                f->sections, f->bogies, f->axles);
	if (f->sections * f->bogies * f->axles > RW_MAX_WHEELS)
		return RW_ERR_TOO_MANY;
	if (rw_formula_geometry_check(f))
		return RW_ERR_RANGE;
	if (rw_need_positive(d->body_mass, "body mass, kg") ||
	    rw_need_positive(d->bogie_mass, "bogie mass, kg") ||
	    rw_need_positive(d->wheelset_mass, "wheelset mass, kg") ||
	    rw_need_positive(d->wheel_radius, "wheel radius, m") ||
	    rw_need_positive(d->primary_stiffness, "primary stiffness, N/m") ||
	    rw_need_positive(d->secondary_stiffness, "secondary stiffness, N/m"))
		return RW_ERR_RANGE;
	/* an inertia only where there is a pitch */
	if (rw_need_nonnegative(d->body_pitch_inertia, "body pitch inertia, kg*m^2") ||
	    rw_need_nonnegative(d->bogie_pitch_inertia, "bogie pitch inertia, kg*m^2") ||
	    (f->bogies > 1 &&
	     rw_need_positive(d->body_pitch_inertia,
	                      "body pitch inertia (two bogies or more), kg*m^2")) ||
	    (f->axles > 1 && rw_need_positive(d->bogie_pitch_inertia,
	                                      "bogie pitch inertia (two axles or more), kg*m^2")))
		return RW_ERR_RANGE;
	if (rw_need_nonnegative(d->primary_damping, "primary damping, N*s/m") ||
	    rw_need_nonnegative(d->secondary_damping, "secondary damping, N*s/m") ||
	    rw_need_nonnegative(d->secondary_friction, "secondary friction, N") ||
	    rw_need_nonnegative(d->motor_mass, "motor mass, kg") ||
	    rw_need_nonnegative(d->hertz, "Hertz constant, N/m^1.5"))
		return RW_ERR_RANGE;
	if (!(d->motor_axle_share >= 0.0 && d->motor_axle_share <= 1.0))
		return rw_range("motor axle share %g: 0 to 1", d->motor_axle_share);
	return RW_OK;
}

double rw_vehicle_def_axle_load(const rw_vehicle_def *d)
{
	const rw_formula *f = &d->formula;
	double axles = (double)(f->sections * f->bogies * f->axles);
	double mass = f->sections * d->body_mass + f->sections * f->bogies * d->bogie_mass +
	              axles * (d->wheelset_mass + d->motor_mass);
	return mass * RW_GRAVITY / axles;
}

rw_status rw_vehicle_def_set_axle_load(rw_vehicle_def *d, double axle_load)
{
	const rw_formula *f = &d->formula;
	double axles = (double)(f->sections * f->bogies * f->axles);
	double rest =
	    f->sections * f->bogies * d->bogie_mass + axles * (d->wheelset_mass + d->motor_mass);
	double body = (axle_load * axles / RW_GRAVITY - rest) / f->sections;
	if (rw_need_positive(axle_load, "axle load, N"))
		return RW_ERR_RANGE;
	if (!(body > 0.0))
		return rw_range("axle load %g N: less than the bogies' and wheelsets' own weight "
		                "shared per axle, %g N",
		                axle_load, rest * RW_GRAVITY / axles);
	double scale = body / d->body_mass;
	d->body_mass = body;
	d->body_pitch_inertia *= scale;
	return RW_OK;
}
