/* railwave app: the measured rail profile's CSV reader. */
#include "config/rail_profile.h"

#include "cli/numbers.h"
#include "railwave/alloc.h"
#include "railwave/limits.h"
#include "railwave/units.h"

#include <errno.h>
#include <stdbool.h>
#include <stdio.h>
#include <string.h>
#include <sys/types.h>

static const num_spec NUM_PROFILE_Z = {"mm", -1000.0, 1000.0, false};

/* The profile read so far. */
typedef struct profile_rows {
	double *x, *z; /* m */
	size_t count, cap;
	int last_line; /* of the last row */
} profile_rows;

static bool rows_push(profile_rows *r, double x, double z)
{
	if (r->count == r->cap) {
		size_t cap = r->cap ? 2 * r->cap : 1024;
		double *nx = rw_realloc_array(r->x, cap, sizeof *nx);
		if (nx)
			r->x = nx;
		double *nz = nx ? rw_realloc_array(r->z, cap, sizeof *nz) : NULL;
		if (!nz)
			return false;
		r->z = nz;
		r->cap = cap;
	}
	r->x[r->count] = x;
	r->z[r->count] = z;
	r->count++;
	return true;
}

/* One data row "X_M,Z_MM" of line `line`. */
static config_status profile_row(profile_rows *r, char *text, int line, char *err, size_t cap)
{
	char *comma = strchr(text, ',');
	if (!comma || strchr(comma + 1, ',')) {
		snprintf(err, cap, "line %d: '%.60s': expected X_M,Z_MM", line, text);
		return CONFIG_BAD;
	}
	*comma = '\0';
	const char *names[2] = {"x_m", "z_mm"};
	const num_spec *specs[2] = {&NUM_POSITION, &NUM_PROFILE_Z};
	char *fields[2] = {text_trim(text), text_trim(comma + 1)};
	double v[2];
	for (int i = 0; i < 2; i++) {
		num_result res = num_parse(fields[i], specs[i], &v[i]);
		if (res != NUM_OK) {
			char why[160];
			num_explain(res, specs[i], why, sizeof why);
			snprintf(err, cap, "line %d: %s '%.60s': %s", line, names[i], fields[i],
			         why);
			return CONFIG_BAD;
		}
	}
	if (r->count > 0) {
		double prev = r->x[r->count - 1];
		if (!(v[0] > prev)) {
			snprintf(
			    err, cap,
			    "line %d: x_m %g is not after %g on line %d (expected rows sorted by "
			    "x, each further along)",
			    line, v[0], prev, r->last_line);
			return CONFIG_BAD;
		}
		if (v[0] - prev > RW_PROFILE_GAP_MAX) {
			snprintf(
			    err, cap,
			    "line %d: x_m %g is %g m after %g on line %d (expected at most %g m "
			    "between rows)",
			    line, v[0], v[0] - prev, prev, r->last_line, RW_PROFILE_GAP_MAX);
			return CONFIG_BAD;
		}
	}
	if (!rows_push(r, v[0], rw_mm_to_m(v[1])))
		return config_nomem(err, cap);
	r->last_line = line;
	return CONFIG_OK;
}

/* The header: "x_m,z_mm" (blanks around the names, a UTF-8 byte order
 * mark before them allowed). */
static config_status profile_header(char *text, char *err, size_t cap)
{
	char *s = strncmp(text, "\xEF\xBB\xBF", 3) == 0 ? text + 3 : text;
	char copy[128], *f[3];
	int n = text_split(s, ',', copy, sizeof copy, f, 3);
	if (n == 2 && strcmp(text_trim(f[0]), "x_m") == 0 && strcmp(text_trim(f[1]), "z_mm") == 0)
		return CONFIG_OK;
	snprintf(err, cap, "line 1: expected the header 'x_m,z_mm', got '%.60s'", text);
	return CONFIG_BAD;
}

/* getline through the allocation hook (so that running out of memory is
 * told from the end of the file, which getline's -1 does not say): the
 * line with its '\n' in *buf, its length counting any NUL bytes; -1 at the
 * end of the file or on a read error, -2 when out of memory. */
static ssize_t profile_getline(char **buf, size_t *cap, FILE *f)
{
	size_t len = 0;
	int c;
	while ((c = getc_unlocked(f)) != EOF) {
		if (len + 2 > *cap) {
			size_t grown = *cap ? 2 * *cap : 256;
			char *p = rw_realloc_array(*buf, grown, 1);
			if (!p)
				return -2;
			*buf = p;
			*cap = grown;
		}
		(*buf)[len++] = (char)c;
		if (c == '\n')
			break;
	}
	if (len == 0)
		return -1;
	(*buf)[len] = '\0';
	return (ssize_t)len;
}

/* The lines of f into r, up to the first refusal. */
static config_status profile_lines(FILE *f, profile_rows *r, int *lines, char *err, size_t cap)
{
	char *text = NULL;
	size_t text_cap = 0;
	long bytes = 0;
	config_status st = CONFIG_OK;
	int line = 0;
	ssize_t len = 0;
	while (st == CONFIG_OK && (len = profile_getline(&text, &text_cap, f)) >= 0) {
		line++;
		bytes += (long)len;
		if (bytes > RAIL_PROFILE_MAX_BYTES) {
			snprintf(err, cap,
			         "cannot read: larger than 64 MiB, too large for a profile");
			st = CONFIG_BAD;
			break;
		}
		while (len > 0 && (text[len - 1] == '\n' || text[len - 1] == '\r'))
			text[--len] = '\0';
		if ((size_t)len != strlen(text)) {
			snprintf(err, cap, "line %d: a NUL byte (expected text)", line);
			st = CONFIG_BAD;
		} else if (line == 1) {
			st = profile_header(text, err, cap);
		} else if (text_trim(text)[0] != '\0') { /* blank lines are skipped */
			st = profile_row(r, text, line, err, cap);
		}
	}
	if (st == CONFIG_OK && len == -2)
		st = config_nomem(err, cap);
	rw_free(text);
	*lines = line;
	return st;
}

config_status rail_profile_read(const char *path, rail_profile *out, char *err, size_t cap)
{
	memset(out, 0, sizeof *out);
	config_status st;
	FILE *f = config_open_regular(path, RAIL_PROFILE_MAX_BYTES,
	                              "larger than 64 MiB, too large for a profile", &st, err, cap);
	if (!f)
		return st;
	profile_rows r = {0};
	int lines = 0;
	st = profile_lines(f, &r, &lines, err, cap);
	int read_errno = ferror(f) ? errno : 0;
	fclose(f);
	if (st == CONFIG_OK && read_errno) {
		snprintf(err, cap, "cannot read: %s", strerror(read_errno));
		st = CONFIG_BAD;
	}
	if (st == CONFIG_OK && lines == 0) {
		snprintf(err, cap, "empty (expected the header 'x_m,z_mm' and rows)");
		st = CONFIG_BAD;
	}
	if (st == CONFIG_OK && r.count < 2) {
		snprintf(err, cap, "%zu row%s (a profile needs two or more)", r.count,
		         r.count == 1 ? "" : "s");
		st = CONFIG_BAD;
	}
	if (st != CONFIG_OK) {
		rw_free(r.x);
		rw_free(r.z);
		return st;
	}
	out->x = r.x;
	out->z = r.z;
	out->count = (int)r.count;
	return CONFIG_OK;
}

void rail_profile_free(rail_profile *p)
{
	rw_free(p->x);
	rw_free(p->z);
	memset(p, 0, sizeof *p);
}
