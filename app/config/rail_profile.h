/* railwave app: a measured rail profile, the CSV file of --irregularity.
 *
 * A header "x_m,z_mm" (blanks around the names and a UTF-8 byte order
 * mark allowed), then one row "X_M,Z_MM" per point, sorted by x, at most
 * RW_PROFILE_GAP_MAX apart; blank lines skipped, at least two rows, at
 * most RAIL_PROFILE_MAX_BYTES. z is positive where the rail top is higher.
 */
#ifndef RAILWAVE_APP_RAIL_PROFILE_H
#define RAILWAVE_APP_RAIL_PROFILE_H

#include "config/ini_read.h"

#include <stddef.h>

/* The largest profile file read, bytes: 300 km at 0.1 m is some 48 MB. */
#define RAIL_PROFILE_MAX_BYTES (64L * 1024L * 1024L)

/* The points, SI; the arrays are the reader's (rail_profile_free). */
typedef struct rail_profile {
	double *x; /* m */
	double *z; /* m */
	int count;
} rail_profile;

/* Reads path into out; on failure err holds the reason with its line
 * ("line 7: x_m 3 is not after 4 on line 6 ...") and out is empty. */
config_status rail_profile_read(const char *path, rail_profile *out, char *err, size_t cap);
void rail_profile_free(rail_profile *p);

#endif
