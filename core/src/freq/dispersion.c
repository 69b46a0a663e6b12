/* The smeared track's dispersion relation as polynomials, and its critical
 * speed.
 *
 * Both the moving frame and the free waves are the same expression in two
 * polynomials of one variable: lam for m omega^2 / k0 and iom for i omega
 * (the dashpots'), with s^2 for (kappa L)^2. In the moving frame the
 * variable is s, lam = a^2 s^2 (a = v / v_cr of the Winkler layer k0) and
 * iom = -i (v / L) s; for the free waves at a real kappa the variable is
 * lam itself and s^2 a number. Then, with g = kGA L^2 / EI,
 * r = rho I k0 L^2 / (EI m) and p = 4 G_p / (k0 L^2),
 *   4 R / k0 + p s^2 = Rn / Rd,
 *   Rn = s^2 (s^2 - r lam) + (p s^2 - 4 lam) Rd,  Rd = 1 + (s^2 - r lam) / g
 * (Rd = 1, Rn = s^4 + p s^2 - 4 lam on an Euler-Bernoulli rail), and the
 * support per metre over k0 is Ns / Ds: the seat's chain of layers, each
 * (k + c iom) / K and each mass -(m_x / (m d)) lam, over K = k0 d. */
#include "railwave/railwave.h"

#include "freq/dispersion.h"

#include "model/check.h"
#include "numeric/golden.h"

#include <math.h>

/* I is a float complex; J keeps every product in double. */
#define J ((double complex)I)

typedef struct vars {
	rw_poly lam; /* m omega^2 / k0 */
	rw_poly iom; /* i omega, 1/s */
	bool damped; /* with the dashpots (iom); else undamped */
	rw_poly s2;  /* (kappa L)^2 */
} vars;

/* (k + c i omega) / K */
static rw_poly layer(const rw_layer *y, const vars *v, double unit)
{
	rw_poly p = rw_poly_const(y->stiffness / unit);
	if (v->damped) {
		rw_poly c = rw_poly_scale(&v->iom, y->damping / unit);
		p = rw_poly_add(&p, &c);
	}
	return p;
}

/* -m omega^2 / K for a mass m_x: -(m_x / (m d)) lam */
static rw_poly mass_term(double mx, const rw_local *l, const vars *v)
{
	return rw_poly_scale(&v->lam, -mx / (l->mass * l->spacing));
}

/* The support per metre over k0 as ns / ds. */
static void support(const rw_local *l, const vars *v, rw_poly *ns, rw_poly *ds)
{
	if (!l->layered) {
		rw_layer winkler = {l->modulus, l->damping, 0.0};
		*ns = layer(&winkler, v, l->modulus);
		*ds = rw_poly_const(1.0);
		return;
	}
	const rw_layers *y = &l->layers;
	const double unit = l->modulus * l->spacing;
	/* below the sleeper: the ballast, or the ballast on its mass on the
	 * subgrade, as nb / db */
	rw_poly nb = layer(&y->ballast, v, unit), db = rw_poly_const(1.0);
	if (y->ballast_mass > 0.0) {
		rw_poly sub = layer(&y->subgrade, v, unit);
		rw_poly mb = mass_term(y->ballast_mass, l, v);
		sub = rw_poly_add(&sub, &mb);
		db = rw_poly_add(&nb, &sub);
		nb = rw_poly_mul(&nb, &sub);
	}
	/* the sleeper: nb / db - m_s omega^2 */
	rw_poly ms = mass_term(y->sleeper_mass, l, v);
	ms = rw_poly_mul(&ms, &db);
	rw_poly nsl = rw_poly_add(&nb, &ms);
	/* the pad in series: pad nsl / (pad db + nsl) */
	rw_poly pad = layer(&y->pad, v, unit);
	*ns = rw_poly_mul(&pad, &nsl);
	rw_poly pd = rw_poly_mul(&pad, &db);
	*ds = rw_poly_add(&pd, &nsl);
}

typedef struct scales {
	double length, g, r, p; /* L, and as in the head */
} scales;

static scales scales_of(const rw_local *l)
{
	scales s;
	s.length = pow(4.0 * l->ei / l->modulus, 0.25);
	const double l2 = s.length * s.length;
	s.g = l->timoshenko ? l->kga * l2 / l->ei : HUGE_VAL;
	s.r = l->timoshenko ? l->rhoi * l->modulus * l2 / (l->ei * l->mass) : 0.0;
	s.p = 4.0 * l->pasternak / (l->modulus * l2);
	return s;
}

/* The rail's and the Pasternak layer's 4 R / k0 + p s^2 as rn / rd. */
static void rail(const rw_local *l, const scales *sc, const vars *v, rw_poly *rn, rw_poly *rd)
{
	rw_poly ps2 = rw_poly_scale(&v->s2, sc->p);
	rw_poly m4 = rw_poly_scale(&v->lam, -4.0);
	rw_poly shear = rw_poly_add(&ps2, &m4); /* p s^2 - 4 lam */
	if (!l->timoshenko) {
		*rn = rw_poly_mul(&v->s2, &v->s2);
		*rn = rw_poly_add(rn, &shear);
		*rd = rw_poly_const(1.0);
		return;
	}
	rw_poly rl = rw_poly_scale(&v->lam, -sc->r);
	rw_poly bend = rw_poly_add(&v->s2, &rl); /* s^2 - r lam */
	rw_poly one = rw_poly_const(1.0), b = rw_poly_scale(&bend, 1.0 / sc->g);
	*rd = rw_poly_add(&one, &b);
	rw_poly first = rw_poly_mul(&v->s2, &bend), second = rw_poly_mul(&shear, rd);
	*rn = rw_poly_add(&first, &second);
}

void rw_moving_dispersion(const rw_local *l, double speed, rw_moving *out)
{
	const scales sc = scales_of(l);
	out->length = sc.length;
	out->modulus = l->modulus;
	vars v;
	v.s2 = (rw_poly){2, {0.0, 0.0, 1.0}};
	v.lam = (rw_poly){2, {0.0, 0.0, l->mass * speed * speed / (l->modulus * sc.length * sc.length)}};
	v.iom = rw_poly_linear(0.0, -J * speed / sc.length);
	v.damped = true;
	rw_poly rn, rd, ns, ds;
	rail(l, &sc, &v, &rn, &rd);
	support(l, &v, &ns, &ds);
	rw_poly a = rw_poly_mul(&rn, &ds), b = rw_poly_mul(&ns, &rd);
	b = rw_poly_scale(&b, 4.0);
	out->p = rw_poly_add(&a, &b);
	out->nw = rw_poly_mul(&rd, &ds);
	out->npsi = ds;
	out->nq = rw_poly_mul(&ns, &rd);
}

double rw_local_wave_speed_limit(const rw_local *l)
{
	if (!l->timoshenko)
		return HUGE_VAL;
	return fmin(sqrt((l->kga + l->pasternak) / l->mass), sqrt(l->ei / l->rhoi));
}

/* The free waves' phase speeds at s = kappa L, in units of the Winkler
 * critical speed, ascending: sqrt(lam_j) / s for the roots lam_j of the
 * undamped relation (real and positive: a conservative system's
 * eigenvalues; rounding's imaginary parts dropped). Returns how many. */
static int phase_speeds(const rw_local *l, const scales *sc, double s, double *c)
{
	vars v;
	v.s2 = rw_poly_const(s * s);
	v.lam = rw_poly_linear(0.0, 1.0);
	v.iom = rw_poly_const(0.0);
	v.damped = false;
	rw_poly rn, rd, ns, ds;
	rail(l, sc, &v, &rn, &rd);
	support(l, &v, &ns, &ds);
	rw_poly a = rw_poly_mul(&rn, &ds), b = rw_poly_mul(&ns, &rd);
	b = rw_poly_scale(&b, 4.0);
	rw_poly p = rw_poly_add(&a, &b);
	p.n = rw_poly_degree(&p);
	double complex z[RW_POLY_MAX_DEGREE];
	(void)rw_poly_roots(&p, z);
	for (int j = 0; j < p.n; j++) {
		double lam = fmax(0.0, creal(z[j]));
		double cj = sqrt(lam) / s;
		int k = j;
		for (; k > 0 && c[k - 1] > cj; k--)
			c[k] = c[k - 1];
		c[k] = cj;
	}
	return p.n;
}

typedef struct branch {
	const rw_local *l;
	const scales *sc;
	int j;
} branch;

/* minus branch j's phase speed at s = e^x */
static double branch_speed(const void *ctx, double x)
{
	const branch *b = ctx;
	double c[RW_POLY_MAX_DEGREE];
	int n = phase_speeds(b->l, b->sc, exp(x), c);
	return b->j < n ? -c[b->j] : -HUGE_VAL;
}

#define CRIT_GRID 500
#define CRIT_FROM 1e-2
#define CRIT_TO 1e3

double rw_local_critical_speed(const rw_local *l)
{
	const scales sc = scales_of(l);
	const double unit = pow(4.0 * l->modulus * l->ei / (l->mass * l->mass), 0.25);
	const double h = log(CRIT_TO / CRIT_FROM) / (CRIT_GRID - 1);
	double prev[RW_POLY_MAX_DEGREE], cur[RW_POLY_MAX_DEGREE], next[RW_POLY_MAX_DEGREE];
	int n = phase_speeds(l, &sc, CRIT_FROM, prev);
	(void)phase_speeds(l, &sc, CRIT_FROM * exp(h), cur);
	double best = HUGE_VAL;
	for (int i = 1; i + 1 < CRIT_GRID; i++) {
		const double x = log(CRIT_FROM) + (double)i * h;
		(void)phase_speeds(l, &sc, exp(x + h), next);
		for (int j = 0; j < n; j++)
			if (cur[j] < prev[j] && cur[j] <= next[j]) {
				const branch br = {l, &sc, j};
				double least;
				(void)rw_golden_max(branch_speed, &br, x - h, x + h, 1e-12, &least);
				best = fmin(best, -least);
			}
		for (int j = 0; j < n; j++) {
			prev[j] = cur[j];
			cur[j] = next[j];
		}
	}
	return fmin(best * unit, rw_local_wave_speed_limit(l));
}

int rw_local_seat_poles(const rw_local *l, double *f, int cap)
{
	if (!l->layered)
		return 0;
	vars v;
	v.s2 = rw_poly_const(0.0);
	v.lam = rw_poly_linear(0.0, 1.0);
	v.iom = rw_poly_const(0.0);
	v.damped = false;
	rw_poly ns, ds;
	support(l, &v, &ns, &ds);
	ds.n = rw_poly_degree(&ds);
	if (ds.n < 1)
		return 0;
	double complex z[RW_POLY_MAX_DEGREE];
	double w[RW_POLY_MAX_DEGREE];
	(void)rw_poly_roots(&ds, z);
	for (int j = 0; j < ds.n; j++) {
		/* lam = m omega^2 / k0 */
		double fj = sqrt(fmax(0.0, creal(z[j])) * l->modulus / l->mass) / (2.0 * M_PI);
		int k = j;
		for (; k > 0 && w[k - 1] > fj; k--)
			w[k] = w[k - 1];
		w[k] = fj;
	}
	const int n = ds.n < cap ? ds.n : cap;
	for (int j = 0; j < n; j++)
		f[j] = w[j];
	return n;
}

rw_status rw_track_critical_speed(const rw_track_def *d, double modulus, double *speed)
{
	if (d->rail_model == RW_RAIL_EULER_BERNOULLI && !d->layers.enabled && d->pasternak == 0.0) {
		rw_beam b = {d->rail.ei, d->rail.mass + d->added_mass, modulus, d->damping};
		if (rw_need_positive(modulus, "static modulus, N/m^2"))
			return RW_ERR_RANGE;
		*speed = rw_beam_critical_speed(&b);
		return RW_OK;
	}
	rw_local l;
	rw_status st = rw_local_from_def(d, modulus, 0.0, &l);
	if (st)
		return st;
	*speed = rw_local_critical_speed(&l);
	return RW_OK;
}
