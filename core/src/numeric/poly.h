/* Polynomials with complex coefficients, c[0] + c[1] z + ... + c[n] z^n:
 * arithmetic, evaluation that neither overflows nor underflows for large
 * |z|, and all the roots (internal). */
#ifndef RW_NUMERIC_POLY_H
#define RW_NUMERIC_POLY_H

#include "railwave/status.h"

#include <complex.h>

#define RW_POLY_MAX_DEGREE 16

/* A polynomial of degree n (c[n] may be 0 while it is being built). */
typedef struct rw_poly {
	int n;
	double complex c[RW_POLY_MAX_DEGREE + 1];
} rw_poly;

rw_poly rw_poly_const(double complex a);
/* a + b z */
rw_poly rw_poly_linear(double complex a, double complex b);
rw_poly rw_poly_add(const rw_poly *a, const rw_poly *b);
rw_poly rw_poly_scale(const rw_poly *a, double complex s);
/* The product; asserts that its degree fits. */
rw_poly rw_poly_mul(const rw_poly *a, const rw_poly *b);
rw_poly rw_poly_derivative(const rw_poly *a);
/* The degree without the leading coefficients that are exactly zero. */
int rw_poly_degree(const rw_poly *a);

double complex rw_poly_eval(const rw_poly *a, double complex z);
/* num(z) / den(z), through the reversed polynomials in 1/z when |z| > 1, so
 * that no power of a large root is formed. */
double complex rw_poly_quotient(const rw_poly *num, const rw_poly *den, double complex z);

/* The n roots of a polynomial of degree n >= 1 (c[n] != 0), into z[0..n-1]:
 * Aberth-Ehrlich's simultaneous iteration from starting points on the
 * circles of the Newton polygon (Bini 1996), each root kept once its
 * residual is within the rounding of its evaluation, then a Newton step of
 * polishing. RW_ERR_ROOTS when some root has not converged in
 * RW_POLY_MAX_SWEEPS sweeps (z then holds the last approximations). */
#define RW_POLY_MAX_SWEEPS 500
rw_status rw_poly_roots(const rw_poly *p, double complex *z);

#endif
