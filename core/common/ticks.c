/* railwave common: nice axis numbers. */
#include "ticks.h"

#include <math.h>
#include <stddef.h>

double ticks_floor125(double v)
{
	double e = pow(10.0, floor(log10(v)));
	double m = v / e;
	return (m >= 5.0 ? 5.0 : m >= 2.0 ? 2.0 : 1.0) * e;
}

double ticks_ceil125(double v)
{
	double e = pow(10.0, floor(log10(v)));
	double f = v / e;
	return (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * e;
}

double ticks_ceil_fine(double x)
{
	static const double steps[] = {1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0};
	if (!(x > 0.0) || !isfinite(x))
		return 1.0;
	double e = pow(10.0, floor(log10(x)));
	for (size_t i = 0; i < sizeof steps / sizeof steps[0]; i++)
		if (steps[i] * e >= x * (1.0 - 1e-12))
			return steps[i] * e;
	return 10.0 * e;
}

void ticks_range(double lo, double hi, int ticks, double *nlo, double *nhi, double *step)
{
	if (!(hi > lo)) {
		double d = fabs(lo) > 0.0 ? fabs(lo) * 0.1 : 1.0;
		lo -= d;
		hi += d;
	}
	double raw = (hi - lo) / (ticks > 0 ? ticks : 1);
	double s = ticks_floor125(raw);
	if ((hi - lo) / s > 1.5 * ticks)
		s = ticks_floor125(raw * 2.01);
	*step = s;
	*nlo = floor(lo / s + 1e-9) * s;
	*nhi = ceil(hi / s - 1e-9) * s;
}

int ticks_decimals(double step, int max)
{
	int d = (int)ceil(-log10(step) - 1e-9);
	return d < 0 ? 0 : d > max ? max : d;
}
