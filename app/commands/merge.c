/* railwave merge: the shards of a sweep (sweep --shard I/N) put back
 * together into exactly the bytes of the sweep run whole.
 *
 * Each shard's CSV starts with "# railwave sweep shard I/N of FP; units U":
 * the files must be the N shards of one sweep (one fingerprint FP, one N,
 * one U, one header), each once, each whole (the rows of its units and no
 * more, every one of the header's shape). Unit u is row u / N of shard
 * u mod N. Anything else is refused, naming the file and what is wrong,
 * and nothing is written.
 */
#include "cli/diag.h"
#include "cli/options.h"
#include "cli/output.h"
#include "commands/commands.h"
#include "commands/merge.h"
#include "commands/sweep.h"
#include "railwave/alloc.h"

#include <errno.h>
#include <getopt.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MERGE_MAX_FILES 1000000           /* sweep --shard's largest N */
#define MERGE_MAX_UNITS 200000L           /* sweep's most units (SWEEP_MAX_CASES) */
#define MERGE_MAX_BYTES ((size_t)4 << 30) /* a shard file, read whole */

typedef struct shard_file {
	const char *path;
	char *data;
	size_t len;
	long index, count, units;
	char fingerprint[17];
	const char *header; /* the CSV header line, with its line break */
	size_t header_len;
	char **rows; /* start of each row (ending in '\n') */
	long row_count;
} shard_file;

static void merge_help(FILE *f)
{
	fputs("Usage: railwave merge [--out FILE] SHARD.csv...\n"
	      "Puts the shards of one sweep (railwave sweep --shard I/N, I = 0..N-1) back\n"
	      "together: writes the CSV of the whole sweep, byte for byte what the same\n"
	      "sweep without --shard writes. Refuses (exit 2, naming the file) a shard given\n"
	      "twice or missing, a file of another sweep (its first line names the sweep's\n"
	      "fingerprint: the command line less --out, --shard, --resume, --progress,\n"
	      "--png, --stats and --threads), and a shard with rows missing, extra or of\n"
	      "another shape.\n\n"
	      "  --out FILE             write to FILE (whole or not at all) instead of\n"
	      "                         standard output\n"
	      "  --stats FILE           a Monte Carlo sweep's (--realisations) statistics\n"
	      "                         per case, as sweep --stats writes them\n"
	      "  -h, --help             this help\n",
	      f);
}

static int read_file(shard_file *s, diag *d)
{
	FILE *f = fopen(s->path, "rb");
	if (!f)
		return diag_set(d, errno == ENOMEM ? EXIT_RUNTIME : EXIT_USAGE,
		                "merge: cannot open '%s': %s", s->path, strerror(errno));
	size_t cap = 1 << 16;
	s->data = rw_alloc_array(cap + 1, 1);
	s->len = 0;
	for (;;) {
		if (!s->data) {
			fclose(f);
			return diag_fail(d, "merge: out of memory reading '%s'", s->path);
		}
		size_t r = fread(s->data + s->len, 1, cap - s->len, f);
		s->len += r;
		if (r == 0)
			break;
		if (s->len == cap) {
			if (cap >= MERGE_MAX_BYTES) {
				fclose(f);
				return diag_usage(d, "merge: '%s' is larger than %zu GiB", s->path,
				                  MERGE_MAX_BYTES >> 30);
			}
			char *p = rw_realloc_array(s->data, 2 * cap + 1, 1);
			if (!p)
				rw_free(s->data);
			s->data = p;
			cap *= 2;
		}
	}
	int e = ferror(f) ? errno : 0;
	fclose(f);
	if (e)
		return diag_usage(d, "merge: cannot read '%s': %s", s->path, strerror(e));
	s->data[s->len] = '\0';
	return EXIT_OK;
}

/* The fields of a CSV line (a quoted field may hold commas). */
static long csv_fields(const char *line, const char *end)
{
	long n = 1;
	bool quoted = false;
	for (const char *p = line; p < end; p++) {
		if (*p == '"')
			quoted = !quoted;
		else if (*p == ',' && !quoted)
			n++;
	}
	return n;
}

/* The first line, the header and the rows of one shard. */
static int parse_shard(shard_file *s, diag *d)
{
	int rc = read_file(s, d);
	if (rc)
		return rc;
	if (memchr(s->data, '\0', s->len))
		return diag_usage(d, "merge: '%s' holds a NUL byte: not a sweep's CSV", s->path);
	char fp[17];
	int used = 0;
	if (sscanf(s->data, "# railwave sweep shard %ld/%ld of %16[0-9a-f]; units %ld\n%n",
	           &s->index, &s->count, fp, &s->units, &used) != 4 ||
	    used == 0 || strlen(fp) != 16 || s->count < 1 || s->index < 0 || s->index >= s->count ||
	    s->units < 0)
		return diag_usage(d,
		                  "merge: '%s' does not start with '# railwave sweep shard I/N of "
		                  "FINGERPRINT; units U' (written by railwave sweep --shard)",
		                  s->path);
	/* the sweep's own limits: a file claiming more is not one of its shards */
	if (s->units > MERGE_MAX_UNITS || s->count > MERGE_MAX_FILES)
		return diag_usage(d,
		                  "merge: '%s' claims %ld units in %ld shards (a sweep has at most "
		                  "%ld units and %d shards)",
		                  s->path, s->units, s->count, MERGE_MAX_UNITS, MERGE_MAX_FILES);
	memcpy(s->fingerprint, fp, sizeof fp);
	s->header = s->data + used;
	const char *nl = strchr(s->header, '\n');
	if (!nl)
		return diag_usage(d, "merge: '%s' has no CSV header line", s->path);
	s->header_len = (size_t)(nl - s->header) + 1;
	long expected = s->index < s->units ? (s->units - 1 - s->index) / s->count + 1 : 0;
	/* room for the rows the file has, not for what it claims */
	long lines = 0;
	for (const char *p = nl + 1; (p = memchr(p, '\n', (size_t)(s->data + s->len - p))); p++)
		lines++;
	s->rows =
	    rw_alloc_array((size_t)((lines < expected ? lines : expected) + 1), sizeof *s->rows);
	if (!s->rows)
		return diag_fail(d, "merge: out of memory");
	long fields = csv_fields(s->header, nl);
	s->row_count = 0;
	for (char *p = (char *)nl + 1; p < s->data + s->len;) {
		char *e = memchr(p, '\n', (size_t)(s->data + s->len - p));
		if (!e)
			return diag_usage(d,
			                  "merge: '%s': its last line is cut off (a shard that did "
			                  "not finish?)",
			                  s->path);
		if (s->row_count == expected || s->row_count == lines)
			return diag_usage(d,
			                  "merge: '%s' (shard %ld/%ld) has more than its %ld rows: "
			                  "duplicated or foreign rows",
			                  s->path, s->index, s->count, expected);
		if (csv_fields(p, e) != fields)
			return diag_usage(d,
			                  "merge: '%s' line %ld has %ld fields, its header %ld: a "
			                  "foreign row",
			                  s->path, s->row_count + 3, csv_fields(p, e), fields);
		s->rows[s->row_count++] = p;
		p = e + 1;
	}
	if (s->row_count != expected)
		return diag_usage(d,
		                  "merge: '%s' (shard %ld/%ld) has %ld rows, expected %ld: rows "
		                  "missing (a shard that did not finish?)",
		                  s->path, s->index, s->count, s->row_count, expected);
	return EXIT_OK;
}

/* All files of one sweep, each shard once, none missing; by_index gets
 * the file of each shard (it has room for the first file's count). */
static int check_set(shard_file *s, int n, shard_file **by_index, diag *d)
{
	const shard_file *a = &s[0];
	for (int i = 0; i < n; i++) {
		const shard_file *b = &s[i];
		if (strcmp(a->fingerprint, b->fingerprint) != 0 || a->count != b->count ||
		    a->units != b->units)
			return diag_usage(d,
			                  "merge: '%s' is shard %ld/%ld of sweep %s, '%s' of sweep "
			                  "%s (%ld/%ld): files of different sweeps",
			                  b->path, b->index, b->count, b->fingerprint, a->path,
			                  a->fingerprint, a->index, a->count);
		if (b->header_len != a->header_len || memcmp(a->header, b->header, a->header_len))
			return diag_usage(d, "merge: '%s' and '%s' have different CSV headers",
			                  a->path, b->path);
		if (by_index[b->index])
			return diag_usage(d, "merge: shard %ld/%ld given twice: '%s' and '%s'",
			                  b->index, b->count, by_index[b->index]->path, b->path);
		by_index[b->index] = &s[i];
	}
	for (long k = 0; k < a->count; k++)
		if (!by_index[k])
			return diag_usage(
			    d,
			    "merge: shard %ld/%ld of sweep %s is missing (%d of its %ld "
			    "files given)",
			    k, a->count, a->fingerprint, n, a->count);
	return EXIT_OK;
}

/* --stats: the merged rows of a Monte Carlo sweep, case by case: its
 * realisations are the rows whose realisation column counts 0, 1, ... R-1. */
static int merge_stats(const char *path, const shard_file *a, shard_file **by_index, diag *d)
{
	char header[8192];
	if (a->header_len >= sizeof header)
		return diag_usage(d, "merge --stats: the header of '%s' is too long", a->path);
	memcpy(header, a->header, a->header_len - 1);
	header[a->header_len - 1] = '\0';
	const char *keys[96];
	int n = 0;
	for (char *p = header, *save = NULL; n < 96 && (p = strtok_r(p, ",", &save)); p = NULL)
		keys[n++] = p;
	if (n < 7 || strcmp(keys[4], "realisation") != 0 || strcmp(keys[5], "seed") != 0)
		return diag_usage(d,
		                  "merge --stats: '%s' is not a Monte Carlo sweep (no realisation "
		                  "and seed columns: sweep --realisations N)",
		                  a->path);
	const long units = a->units;
	char **rows = rw_alloc_zero((size_t)units + 1, sizeof *rows);
	int rc = rows ? EXIT_OK : diag_fail(d, "merge: out of memory");
	long R = 0;
	for (long u = 0; !rc && u < units; u++) {
		const char *row = by_index[u % a->count]->rows[u / a->count];
		rows[u] = text_dup(row, (size_t)(strchr(row, '\n') - row));
		if (!rows[u]) {
			rc = diag_fail(d, "merge: out of memory");
			break;
		}
		/* the fifth field: the realisation */
		const char *p = rows[u];
		bool quoted = false;
		for (int field = 0; *p && field < 4; p++) {
			if (*p == '"')
				quoted = !quoted;
			else if (*p == ',' && !quoted)
				field++;
		}
		long r = strtol(p, NULL, 10);
		if (u > 0 && r == 0 && R == 0)
			R = u;
		if ((R > 0 && r != u % R) || (R == 0 && r != u))
			rc = diag_usage(d,
			                "merge --stats: row %ld of the sweep has realisation %ld, "
			                "expected %ld",
			                u + 1, r, R > 0 ? u % R : u);
	}
	if (!rc && R == 0)
		R = units;
	if (!rc && (R < 2 || units % R != 0))
		rc = diag_usage(
		    d, "merge --stats: %ld realisations a case: --stats needs 2 or more", R);
	if (!rc)
		rc = sweep_stats_write(path, rows, units / R, R, keys + 6, n - 6, d);
	for (long u = 0; rows && u < units; u++)
		rw_free(rows[u]);
	rw_free(rows);
	return rc;
}

int merge_shards(int n, const char *const *paths, const char *stats, textbuf *tb, diag *d)
{
	if (n > MERGE_MAX_FILES)
		return diag_usage(d, "merge: %d files, more than %d", n, MERGE_MAX_FILES);
	shard_file *s = rw_alloc_zero((size_t)n, sizeof *s);
	shard_file **by_index = NULL;
	int rc = s ? EXIT_OK : diag_fail(d, "merge: out of memory");
	for (int i = 0; !rc && i < n; i++) {
		s[i].path = paths[i];
		rc = parse_shard(&s[i], d);
	}
	if (!rc && !(by_index = rw_alloc_zero((size_t)s[0].count, sizeof *by_index)))
		rc = diag_fail(d, "merge: out of memory");
	if (!rc)
		rc = check_set(s, n, by_index, d);
	if (!rc) {
		textbuf_printf(tb, "%.*s", (int)s[0].header_len, s[0].header);
		for (long u = 0; u < s[0].units; u++) {
			const shard_file *f = by_index[u % s[0].count];
			const char *row = f->rows[u / s[0].count];
			const char *e = strchr(row, '\n');
			textbuf_printf(tb, "%.*s", (int)(e - row + 1), row);
		}
		/* out of memory for the merged rows: the output says so, and no
		 * statistics are left without it */
		if (stats && !tb->failed)
			rc = merge_stats(stats, &s[0], by_index, d);
	}
	for (int i = 0; s && i < n; i++) {
		rw_free(s[i].data);
		rw_free(s[i].rows);
	}
	rw_free(s);
	rw_free(by_index);
	return rc;
}

/* The command's steps (commands/commands.h). */
typedef struct merge_opts {
	const char *out, *stats;
	int n;                    /* shard files */
	const char *const *paths; /* into argv */
} merge_opts;

/* The options and then the shard files: operands, which the one option
 * loop of the other commands refuses, so merge reads its own. */
static int merge_parse(int argc, char **argv, void *opts, bool *help, diag *d)
{
	static const struct option table[] = {
	    {"out", required_argument, NULL, 'o'},
	    {"stats", required_argument, NULL, 's'},
	    {"help", no_argument, NULL, 'h'},
	    {NULL, 0, NULL, 0},
	};
	merge_opts *o = opts;
	opterr = 0;
	optind = 0;
	int c;
	while ((c = getopt_long(argc, argv, ":h", table, NULL)) != -1) {
		if (c == 'h') {
			*help = true;
			return EXIT_OK;
		}
		if (c == 'o' || c == 's') {
			int rc = opt_out_file(c == 'o' ? "merge: --out" : "merge: --stats", optarg,
			                      c == 'o' ? &o->out : &o->stats, d);
			if (rc)
				return rc;
			continue;
		}
		return diag_usage(d, "merge: %s option '%s' (see railwave merge --help)",
		                  c == ':' ? "missing value for" : "unknown or ambiguous",
		                  argv[optind - 1]);
	}
	o->n = argc - optind;
	o->paths = (const char *const *)argv + optind;
	if (o->n < 1)
		return diag_usage(d, "merge: no shard files given (see railwave merge --help)");
	return EXIT_OK;
}

static int merge_compute(const command_env *env, const void *opts, void *result, diag *d)
{
	(void)env;
	const merge_opts *o = opts;
	textbuf_init(result);
	return merge_shards(o->n, o->paths, o->stats, result, d);
}

static int merge_write(const void *opts, const void *result, diag *d)
{
	const merge_opts *o = opts;
	return o->out ? output_file(result, o->out, "--out", d) : output_stdout(result, d);
}

static void merge_free(void *result) { textbuf_free(result); }

const command_steps merge_command = {
    .opts_size = sizeof(merge_opts),
    .result_size = sizeof(textbuf),
    .parse = merge_parse,
    .help = merge_help,
    .compute = merge_compute,
    .write = merge_write,
    .free = merge_free,
};
