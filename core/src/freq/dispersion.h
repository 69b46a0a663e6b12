/* The dispersion relation of a smeared track (design17.md):
 *   D(kappa, Omega) = R(kappa, omega) + G_p kappa^2 + s(omega),
 * cleared of its denominators, as polynomials (internal). Lengths in units
 * of L = (4 EI / k0)^(1/4), the Winkler length of the static modulus k0,
 * stiffnesses per metre in units of k0 / 4: the coefficients are of order
 * one on the paper's tracks. */
#ifndef RW_FREQ_DISPERSION_H
#define RW_FREQ_DISPERSION_H

#include "freq/local.h"
#include "numeric/poly.h"

/* Constant loads moving at v, in the moving frame (omega = -v kappa), in
 * s = kappa L: 4 D / k0 = p(s) / nw(s). Per unit load the transforms are
 *   W = (4 / k0) nw / p,  Psi = i kappa (4 / k0) npsi / p,
 *   reaction = 4 nq / p  (a layered support's force per metre),
 * which decay as kappa^-4 (kappa^-2 on a Timoshenko rail: w has a kink
 * under a load), kappa^-3, and kappa^-3 (kappa^-1 on a Timoshenko rail:
 * the dashpots' force follows w', which jumps). Degree of p: 4 on the Winkler
 * layer, 6 with pad, sleeper and ballast, 8 with a ballast mass and
 * subgrade, on either rail (at v = 0 the terms of the speed vanish and the
 * degree is 4). */
typedef struct rw_moving {
	double length;  /* L, m */
	double modulus; /* k0, N/m^2 */
	rw_poly p, nw, npsi, nq;
} rw_moving;

void rw_moving_dispersion(const rw_local *l, double speed, rw_moving *out);

/* A Timoshenko rail's steady state exists below its shear wave speed
 * sqrt((kGA + G_p) / m) and its bar speed sqrt(EI / rho I), where the
 * leading coefficient of p vanishes: the smaller, m/s (infinite on an
 * Euler-Bernoulli rail). */
double rw_local_wave_speed_limit(const rw_local *l);

/* The critical speed of the undamped smeared track, m/s: the lowest phase
 * speed omega / kappa at which a free wave's phase speed is stationary in
 * kappa (its group speed equal to it), where the moving-frame polynomial p
 * has a double real root and an undamped steady state grows without bound.
 * Found on every branch omega_j(kappa) (the roots in omega^2 of the free
 * waves' polynomial at each real kappa), as the least of the local minima of
 * omega_j / kappa on a logarithmic grid of kappa L from 1e-2 to 1e3,
 * refined by golden section. The branches of the sleepers' and the ballast
 * mass's motion flatten to their own frequency as kappa grows, their phase
 * speed falling to 0 without a minimum: a load at any speed excites their
 * waves, which the steady state carries behind it (undamped: by the limit of
 * vanishing damping). On the Winkler layer and an Euler-Bernoulli rail it is
 * (4 k EI / m^2)^(1/4); with a Pasternak layer sqrt((2 sqrt(k EI) + G_p) /
 * m). A Timoshenko rail's is at most rw_local_wave_speed_limit. */
double rw_local_critical_speed(const rw_local *l);

/* The frequencies (Hz, ascending) at which the undamped rail seat's point
 * stiffness is infinite: the chain below the pad resonating against it
 * (the sleeper anti-resonance, and a ballast mass's below it). Writes at
 * most cap, returns how many (0 on the Winkler layer). */
int rw_local_seat_poles(const rw_local *l, double *f, int cap);

#endif
