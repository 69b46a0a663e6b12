/* A maximum by golden section. */
#include "numeric/golden.h"

#include <math.h>

double rw_golden_max(rw_scalar_fn f, const void *ctx, double a, double b, double tol,
                     double *value)
{
	const double r = 0.5 * (sqrt(5.0) - 1.0);
	double x1 = b - r * (b - a), x2 = a + r * (b - a);
	double f1 = f(ctx, x1), f2 = f(ctx, x2);
	for (int it = 0; it < 400 && b - a > tol; it++) {
		if (f1 > f2) {
			b = x2;
			x2 = x1;
			f2 = f1;
			x1 = b - r * (b - a);
			f1 = f(ctx, x1);
		} else {
			a = x1;
			x1 = x2;
			f1 = f2;
			x2 = a + r * (b - a);
			f2 = f(ctx, x2);
		}
	}
	if (value)
		*value = f1 > f2 ? f1 : f2;
	return f1 > f2 ? x1 : x2;
}
