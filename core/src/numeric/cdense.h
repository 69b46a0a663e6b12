/* Small dense matrices for the frequency domain (internal): a real
 * matrix's exponential and complex linear systems. Row-major, n x n,
 * n <= RW_CDENSE_MAX. */
#ifndef RW_NUMERIC_CDENSE_H
#define RW_NUMERIC_CDENSE_H

#include <complex.h>
#include <stdbool.h>

#define RW_CDENSE_MAX 8

/* out = exp(a), by scaling and squaring of the Taylor series: a is scaled
 * by 2^-s to a 1-norm of at most 1/4, where 18 terms leave a remainder
 * below 1e-27 of the norm, and the result squared s times. */
void rw_expm(int n, const double *a, double *out);

/* Solves a x = b in place (b of n, a destroyed) by Gaussian elimination
 * with partial pivoting; false when a pivot is exactly zero. */
bool rw_csolve(int n, double complex *a, double complex *b);

#endif
