/* railwave common: the monotonic clock, read in one place (libc only;
 * not part of librailwave's API). What measures elapsed time (a sweep's
 * and a render's progress, the explorer's frames) or wants bits that
 * change (a temporary file's name) reads it here. */
#ifndef RAILWAVE_SUPPORT_MONOTONIC_H
#define RAILWAVE_SUPPORT_MONOTONIC_H

#include <stdint.h>

/* Seconds since a fixed, arbitrary point (CLOCK_MONOTONIC): differences
 * are elapsed time, unaffected by changes of the system's clock. */
double monotonic_seconds(void);
/* The same, in whole nanoseconds. */
uint64_t monotonic_ns(void);

#endif
