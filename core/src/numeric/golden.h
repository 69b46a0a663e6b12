/* A maximum of a function of one variable by golden section (internal). */
#ifndef RW_NUMERIC_GOLDEN_H
#define RW_NUMERIC_GOLDEN_H

typedef double (*rw_scalar_fn)(const void *ctx, double x);

/* Where f has its largest value in [a, b], which should hold one local
 * maximum, to within tol (the bracket's width); *value gets f there (the
 * better of the last two points). Unimodal f: golden section's linear
 * convergence, 0.618 a step, needs no derivative and never leaves the
 * bracket. */
double rw_golden_max(rw_scalar_fn f, const void *ctx, double a, double b, double tol,
                     double *value);

#endif
