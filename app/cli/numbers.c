/* railwave app: strict number parsing and the allowed ranges. */
#include "cli/numbers.h"

#include "railwave/alloc.h"
#include "railwave/limits.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const num_spec NUM_EI = {"MN m^2", 0.0, 1e3, true};
const num_spec NUM_RAIL_MASS = {"kg/m", 0.0, 1e4, true};
const num_spec NUM_SECTION_MODULUS = {"cm^3", 0.0, 1e5, true};
const num_spec NUM_ADDED_MASS = {"kg/m", 0.0, 1e6, false};
const num_spec NUM_MODULUS = {"MPa", 0.0, 1e4, true};
const num_spec NUM_DAMPING = {"kN s/m^2", 0.0, 1e5, false};
const num_spec NUM_SLEEPER = {"m", 0.0, 5.0, true};
const num_spec NUM_AXLE_LOAD = {"kN", 0.0, (RW_AXLE_LOAD_MAX * NUM_KN_PER_N), true};
const num_spec NUM_WHEEL_LOAD = {"kN", 0.0, (RW_AXLE_LOAD_MAX * NUM_KN_PER_N), true};
const num_spec NUM_OFFSET = {"m", -1e3, 1e3, false};
const num_spec NUM_SPEED = {"km/h", 0.0, (RW_SPEED_MAX * NUM_KMH_PER_MS), false};
const num_spec NUM_ELEMENT = {"m", 0.0, 10.0, true};
const num_spec NUM_DT = {"s", 0.0, 1.0, true};
const num_spec NUM_POSITION = {"m", -1e7, 1e7, false};
const num_spec NUM_JOINT_SPACING = {"m", 0.0, 1e4, true};
/* The window's element follows a quarter of it: a correlation length of
 * 1e-300 m asked for 1e300 elements. Below a tenth of a sleeper spacing
 * the field is no ballast's. */
const num_spec NUM_CORR = {"m", 0.05, 1e4, false};
const num_spec NUM_FACTOR = {"a factor", 0.0, 100.0, true};

num_result num_parse(const char *text, const num_spec *spec, double *out)
{
	/* strtod skips leading blanks, reads hexadecimal ("0x1p4") and accepts
	 * "nan" and "inf": reject the first two by hand (a decimal number is
	 * what every option documents) and the last with isfinite. */
	if (text[0] == '\0' || isspace((unsigned char)text[0]))
		return NUM_NOT_A_NUMBER;
	const char *digits = text + (text[0] == '+' || text[0] == '-');
	if (digits[0] == '0' && (digits[1] == 'x' || digits[1] == 'X'))
		return NUM_NOT_A_NUMBER;
	char *end = NULL;
	errno = 0;
	double v = strtod(text, &end);
	if (end == text || *end != '\0')
		return NUM_NOT_A_NUMBER;
	if (!isfinite(v))
		return NUM_NOT_FINITE;
	if (errno == ERANGE)
		return fabs(v) > 1.0 ? NUM_NOT_FINITE : NUM_TOO_SMALL;
	if (spec) {
		if (v < spec->lo || v > spec->hi || (spec->lo_open && v <= spec->lo))
			return NUM_OUT_OF_RANGE;
	}
	*out = v;
	return NUM_OK;
}

void num_explain(num_result r, const num_spec *spec, char *buf, size_t cap)
{
	const char *why = r == NUM_NOT_A_NUMBER   ? "not a number"
	                  : r == NUM_NOT_FINITE   ? "not a finite number"
	                  : r == NUM_TOO_SMALL    ? "too close to 0 to be represented (write 0)"
	                  : r == NUM_OUT_OF_RANGE ? "out of range"
	                                          : "ok";
	if (!spec) {
		snprintf(buf, cap, "%s", why);
		return;
	}
	char range[96];
	num_range(spec, range, sizeof range);
	snprintf(buf, cap, "%s (expected %s)", why, range);
}

void num_range(const num_spec *spec, char *buf, size_t cap)
{
	if (spec->lo_open)
		snprintf(buf, cap, "%s, greater than %g up to %g", spec->unit, spec->lo, spec->hi);
	else
		snprintf(buf, cap, "%s, %g to %g", spec->unit, spec->lo, spec->hi);
}

int text_split(const char *text, char sep, char *buf, size_t buf_cap, char **fields, int cap)
{
	size_t len = strlen(text);
	if (len + 1 > buf_cap)
		return -1;
	memcpy(buf, text, len + 1);
	int n = 0;
	char *p = buf;
	for (;;) {
		if (n == cap)
			return -1;
		fields[n++] = p;
		char *s = strchr(p, sep);
		if (!s)
			break;
		*s = '\0';
		p = s + 1;
	}
	return n;
}

char *text_trim(char *s)
{
	while (*s == ' ' || *s == '\t')
		s++;
	size_t len = strlen(s);
	while (len && (s[len - 1] == ' ' || s[len - 1] == '\t'))
		s[--len] = '\0';
	return s;
}

char *text_dup(const char *s, size_t n)
{
	char *p = rw_alloc_array(n + 1, 1);
	if (p) {
		memcpy(p, s, n);
		p[n] = '\0';
	}
	return p;
}
