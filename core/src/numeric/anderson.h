/* Anderson mixing of a fixed-point iteration, internal to the core: the
 * nonlinear support's step iteration (solve/) mixes its corrections with
 * it. Nothing here knows what is iterated.
 *
 * The iteration guesses a quantity q, and each iteration gives the
 * correction f of the state that the guess leaves and the quantity g at
 * the corrected state. Mixing keeps the last `depth` changes df of f and
 * dq of g, and the corrections p it applied; the coefficients gamma make
 * |f - sum gamma df| least (least squares). When the correction is linear
 * in the guess, the guess g - sum gamma dq then leaves the correction
 * f - sum gamma (p + df): the mixed state follows without another solve.
 */
#ifndef RW_NUMERIC_ANDERSON_H
#define RW_NUMERIC_ANDERSON_H

#include <stddef.h>

#define RW_ANDERSON_MAX_DEPTH 2

typedef struct rw_anderson {
	int n, depth; /* vectors of n; 0 <= depth <= RW_ANDERSON_MAX_DEPTH */
	double *df[RW_ANDERSON_MAX_DEPTH], *dq[RW_ANDERSON_MAX_DEPTH], *p[RW_ANDERSON_MAX_DEPTH];
	double *f, *g; /* the last iteration's correction and quantity */
} rw_anderson;

/* The doubles rw_anderson_init takes. */
size_t rw_anderson_size(int n, int depth);
/* Points a's history into mem (rw_anderson_size doubles, the caller's). */
void rw_anderson_init(rw_anderson *a, int n, int depth, double *mem);

/* Keeps iteration it's correction f and quantity g, and from it = 1 on
 * their changes since the last, in slot (it - 1) % depth. */
void rw_anderson_record(rw_anderson *a, int it, const double *f, const double *g);
/* The coefficients gamma of the last m changes (m returned, at most
 * min(it, depth); slot[k] says where change k is, newest first) that fit
 * f in the least-squares sense, by the Cholesky factor of their Gram
 * matrix; the oldest is dropped while a pivot loses more than 1e-10 of
 * its diagonal (the changes are then nearly dependent). */
int rw_anderson_coefficients(const rw_anderson *a, int it, const double *f, double *gamma,
                             int *slot);
/* Entry i of the mixed quantity, from g_i, and of the mixed correction,
 * from f_i (both in place). */
static inline void rw_anderson_mix(const rw_anderson *a, int m, const double *gamma,
                                   const int *slot, int i, double *g_i, double *f_i)
{
	double q = *g_i, d = *f_i;
	/* (the bound lets the compiler unroll: m is at most that) */
	for (int k = 0; k < m && k < RW_ANDERSON_MAX_DEPTH; k++) {
		q -= gamma[k] * a->dq[slot[k]][i];
		d -= gamma[k] * (a->p[slot[k]][i] + a->df[slot[k]][i]);
	}
	*g_i = q;
	*f_i = d;
}
/* Keeps the correction iteration it applied. */
void rw_anderson_applied(rw_anderson *a, int it, const double *d);

#endif
