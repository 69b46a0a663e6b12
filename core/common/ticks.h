/* railwave common: "nice" numbers for axes, shared by the explorer's
 * charts and the renderer's (libc and libm only; not part of librailwave's
 * API). Steps are 1, 2 or 5 x 10^n; limits may also take the finer ladder
 * 1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6, 8 x 10^n, so an axis is not much longer
 * than its data.
 */
#ifndef RAILWAVE_SUPPORT_TICKS_H
#define RAILWAVE_SUPPORT_TICKS_H

/* The largest 1, 2 or 5 x 10^n at most v (v > 0). */
double ticks_floor125(double v);
/* The smallest 1, 2, 5 or 10 x 10^n at least v (v > 0): the step that
 * gives at most n ticks over span is ticks_ceil125(span / n). */
double ticks_ceil125(double v);
/* The smallest of the finer ladder at least x; 1 for x <= 0 or not finite. */
double ticks_ceil_fine(double x);
/* An axis over [lo, hi] with about `ticks` ticks: the step (1, 2 or 5 x
 * 10^n, at most 1.5 ticks too many) and the limits rounded out to it. */
void ticks_range(double lo, double hi, int ticks, double *nlo, double *nhi, double *step);
/* The decimals a tick label at this step needs (0 for steps of 1 and
 * more), at most max. */
int ticks_decimals(double step, int max);

#endif
