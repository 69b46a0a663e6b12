/* railwave app: strict parsing of numbers and the allowed ranges.
 *
 * Shared by the command-line options and the INI files, so that both accept
 * exactly the same values and explain a refusal in the same words. Nothing
 * here prints: callers put the explanation into their own message. Used
 * without the rest of the program by the benchmarks (see app/meson.build,
 * app_presets_src).
 */
#ifndef RAILWAVE_APP_NUMBERS_H
#define RAILWAVE_APP_NUMBERS_H

#include <stdbool.h>
#include <stddef.h>

/* The allowed range of a number, in the unit the user types. */
typedef struct num_spec {
	const char *unit;
	double lo;
	double hi;
	bool lo_open; /* lo itself is not allowed ("greater than 0") */
} num_spec;

/* The user's units per SI unit, for ranges written as constants from the
 * limits of railwave/limits.h (railwave/units.h converts values; these
 * are its factors, which a static initialiser cannot call). */
#define NUM_KMH_PER_MS   3.6
#define NUM_KN_PER_N     1e-3
#define NUM_MM_PER_M     1e3
#define NUM_MRAD_PER_RAD 1e3

/* Ranges shared by options and files, so both accept the same values. */
extern const num_spec NUM_EI, NUM_RAIL_MASS, NUM_SECTION_MODULUS, NUM_ADDED_MASS, NUM_MODULUS,
    NUM_DAMPING, NUM_SLEEPER, NUM_AXLE_LOAD, NUM_WHEEL_LOAD, NUM_OFFSET, NUM_SPEED, NUM_ELEMENT,
    NUM_DT, NUM_POSITION, NUM_JOINT_SPACING, NUM_CORR, NUM_FACTOR;

/* NUM_TOO_SMALL: a number so close to 0 that a double cannot hold it
 * (1e-400), which strtod would silently make 0 or a denormal. */
typedef enum num_result {
	NUM_OK,
	NUM_NOT_A_NUMBER,
	NUM_NOT_FINITE,
	NUM_TOO_SMALL,
	NUM_OUT_OF_RANGE
} num_result;

/* Parses the whole of text as a finite number inside spec (no spaces
 * around it, no trailing characters). */
num_result num_parse(const char *text, const num_spec *spec, double *out);
/* "not a number (expected km/h, 0 to 10000)" and the like, into buf. */
void num_explain(num_result r, const num_spec *spec, char *buf, size_t cap);
/* What spec allows, "km/h, 0 to 10000" (or "MN/m, greater than 0 up to
 * 10000"): the words of num_explain's parentheses, for a message about a
 * value that is missing or too large for what else was given. */
void num_range(const num_spec *spec, char *buf, size_t cap);
/* Splits text at sep into at most cap fields, in place in buf (a copy).
 * Returns the number of fields, or -1 when there are more than cap or
 * text is longer than the buffer. Empty fields are kept (and rejected by
 * whoever parses them). */
int text_split(const char *text, char sep, char *buf, size_t buf_cap, char **fields, int cap);
/* s without the blanks (spaces, tabs) around it, in place: users put them
 * after commas and around colons ("1:0.1, 3:0.05"). */
char *text_trim(char *s);
/* The first n bytes of s as a string of its own (strndup through the
 * allocation hook: free it with rw_free); NULL when out of memory. */
char *text_dup(const char *s, size_t n);

#endif
