/* Range checks shared by the core's input validation (internal).
 *
 * Every refusal of an input goes through rw_range, which keeps, for the
 * calling thread, which parameter it was and what is allowed, so that
 * rw_status_why can say more than RW_ERR_RANGE's message. */
#ifndef RW_CHECK_H
#define RW_CHECK_H

#include "railwave/loads.h"
#include "railwave/status.h"

#include <math.h>
#include <stdbool.h>

static inline bool rw_positive(double v) { return isfinite(v) && v > 0.0; }
static inline bool rw_nonnegative(double v) { return isfinite(v) && v >= 0.0; }

/* Records "fmt..." (the parameter, its value with its SI unit, what is
 * allowed) for rw_status_why and returns RW_ERR_RANGE. */
rw_status rw_range(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* rw_range unless v is positive and finite; name carries the unit
 * ("EI, N*m^2"). RW_OK is 0: checks chain with ||. */
rw_status rw_need_positive(double v, const char *name);
/* rw_range unless v is finite and not negative. */
rw_status rw_need_nonnegative(double v, const char *name);
/* rw_range unless v is finite. */
rw_status rw_need_finite(double v, const char *name);

/* The formula's bogie base, bogie centres and section pitch: finite, not
 * negative, and each longer than what it spans. */
rw_status rw_formula_geometry_check(const rw_formula *f);

#endif
