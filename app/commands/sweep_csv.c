/* railwave sweep: the rows of its CSV, its fingerprint, the lines of its
 * journal read back, and --stats. */
#include "cli/output.h"
#include "commands/report.h"
#include "commands/sweep_internal.h"
#include "railwave/units.h"
#include "railwave/alloc.h"

#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A CSV field: quoted when it holds a comma, quote or line break. */
static void sweep_csv_text(textbuf *tb, const char *s)
{
	if (!strpbrk(s, ",\"\n\r")) {
		textbuf_printf(tb, "%s", s);
		return;
	}
	textbuf_printf(tb, "\"");
	for (; *s; s++)
		textbuf_printf(tb, *s == '"' ? "\"\"" : "%c", *s);
	textbuf_printf(tb, "\"");
}

static void sweep_csv_header(textbuf *tb, const sweep_grid *g)
{
	textbuf_printf(tb, "vehicle,season,modulus_MPa,speed_kmh%s",
	               g->monte_carlo ? ",realisation,seed" : "");
	for (int i = 0; i < report_metric_count(); i++)
		textbuf_printf(tb, ",%s", report_metric_key(i));
	if (g->base->model == MODEL_VEHICLE)
		textbuf_printf(tb, ",max_force_kN,min_force_kN,dynamic_factor,contact_loss_s");
	textbuf_putc(tb, '\n');
}

void sweep_csv_row(textbuf *tb, const sweep_grid *g, long u)
{
	const sweep_case *c = &g->cases[u];
	const sweep_foundation *f = &g->foundations[c->foundation];
	sweep_csv_text(tb, g->vehicles[c->vehicle].loads.name);
	textbuf_printf(tb, ",%s,", f->season);
	report_number(tb, rw_pa_to_mpa(f->modulus));
	textbuf_putc(tb, ',');
	report_number(tb, rw_ms_to_kmh(g->speeds[c->speed]));
	if (g->monte_carlo)
		textbuf_printf(tb, ",%ld,%" PRIu64, c->realisation, c->seed);
	for (int i = 0; i < report_metric_count(); i++) {
		textbuf_putc(tb, ',');
		report_number(tb, report_metric_value(&c->metrics, i));
	}
	if (g->base->model == MODEL_VEHICLE) {
		const double v[4] = {rw_n_to_kn(c->ext.max_force), rw_n_to_kn(c->ext.min_force),
		                     c->ext.dynamic_factor, c->ext.contact_loss};
		for (int i = 0; i < 4; i++) {
			textbuf_putc(tb, ',');
			report_number(tb, v[i]);
		}
	}
	textbuf_putc(tb, '\n');
}

/* The first line of a shard's CSV. */
void sweep_shard_line(textbuf *tb, const sweep_grid *g, const char *fingerprint)
{
	textbuf_printf(tb, "# railwave sweep shard %ld/%ld of %s; units %ld\n", g->shard, g->shards,
	               fingerprint, g->unit_count);
}

void sweep_csv(textbuf *tb, const sweep_grid *g)
{
	sweep_csv_header(tb, g);
	for (long u = g->shard; u < g->unit_count; u += g->shards) {
		if (g->row[u]) {
			textbuf_printf(tb, "%s\n", g->row[u]);
		} else {
			sweep_csv_row(tb, g, u);
		}
	}
}

void sweep_fingerprint(const sweep_opts *o, char out[17])
{
	/* FNV-1a, 64 bits, over the version and the words, each ended by a 0 */
	uint64_t h = 0xcbf29ce484222325u;
	const char *version = rw_version();
	for (const char *p = version;; p++) {
		h = (h ^ (unsigned char)*p) * 0x100000001b3u;
		if (!*p)
			break;
	}
	for (int i = 0; i < o->argc; i++) {
		bool skip = false;
		for (int k = 0; k < o->skip_count; k++)
			skip |= o->skip[k] == i;
		if (skip)
			continue;
		for (const char *p = o->argv[i];; p++) {
			h = (h ^ (unsigned char)*p) * 0x100000001b3u;
			if (!*p)
				break;
		}
	}
	snprintf(out, 17, "%016" PRIx64, h);
}

/* The number of fields of a CSV row (a quoted field may hold commas). */
static int sweep_row_fields(const char *row, size_t len)
{
	int n = 1;
	bool quoted = false;
	for (size_t i = 0; i < len; i++) {
		if (row[i] == '"')
			quoted = !quoted;
		else if (row[i] == ',' && !quoted)
			n++;
		else if (row[i] == '\n' || row[i] == '\r')
			return -1;
	}
	return quoted ? -1 : n;
}

static int sweep_field_count(const sweep_grid *g)
{
	return 4 + (g->monte_carlo ? 2 : 0) + report_metric_count() +
	       (g->base->model == MODEL_VEHICLE ? 4 : 0);
}

/* A journal line of an interrupted run: a unit of this shard not seen
 * yet, with a row of this sweep's shape. */
bool sweep_restore(void *ctx, long u, const char *row, size_t len)
{
	sweep_grid *g = ctx;
	if (u >= g->unit_count || u % g->shards != g->shard || g->row[u] ||
	    sweep_row_fields(row, len) != sweep_field_count(g))
		return false;
	g->row[u] = text_dup(row, len);
	if (!g->row[u])
		return false;
	g->restored[u] = 1;
	return true;
}

/* The numbers of a row after its first `skip` fields (the case's words);
 * returns how many, at most cap. *text_end: where field `skip` starts. */
static int sweep_row_numbers(const char *row, int skip, double *v, int cap, size_t *text_end)
{
	const char *p = row;
	int field = 0;
	bool quoted = false;
	for (; *p && field < skip; p++) {
		if (*p == '"')
			quoted = !quoted;
		else if (*p == ',' && !quoted)
			field++;
	}
	if (text_end)
		*text_end = (size_t)(p - row);
	int n = 0;
	while (n < cap && *p) {
		char *end;
		v[n++] = strtod(p, &end);
		if (*end != ',')
			break;
		p = end + 1;
	}
	return n;
}

/* The case's words: vehicle, season, modulus, speed (the realisation's
 * own two follow in a Monte Carlo sweep). */
#define SWEEP_CASE_FIELDS 4
#define SWEEP_MAX_VALUES  64

/* The numbers the plot draws of a unit restored from the journal, read
 * back from its row (which holds them to the CSV's precision). */
void sweep_case_from_row(const sweep_grid *g, long u)
{
	sweep_case *c = &g->cases[u];
	double v[SWEEP_MAX_VALUES];
	int n = sweep_row_numbers(g->row[u], SWEEP_CASE_FIELDS + (g->monte_carlo ? 2 : 0), v,
	                          SWEEP_MAX_VALUES, NULL);
	for (int i = 0; i < report_metric_count() && i < n; i++)
		if (strcmp(report_metric_key(i), "max_deflection_mm") == 0)
			c->metrics.max_deflection = rw_mm_to_m(v[i]);
	int k = report_metric_count();
	if (g->base->model == MODEL_VEHICLE && k + 2 < n) {
		c->ext.max_force = rw_kn_to_n(v[k]);
		c->ext.dynamic_factor = v[k + 2];
	}
	c->status = RW_OK;
}

/* --stats: per case, over its realisations, of every value its rows hold
 * (so a recomputation from the CSV gives the same): the mean, the sample
 * standard deviation, the extremes and the design value mean + 2.5 std,
 * the probable maximum of the Russian strength method. */
int sweep_stats_write(const char *path, char *const *rows, long cases, long R,
                      const char *const *keys, int m, diag *d)
{
	static const char *const stat[5] = {"mean", "std", "min", "max", "design"};
	if (m > SWEEP_MAX_VALUES)
		return diag_usage(d, "--stats: %d values a row, more than %d", m, SWEEP_MAX_VALUES);
	textbuf tb;
	textbuf_init(&tb);
	textbuf_printf(&tb, "vehicle,season,modulus_MPa,speed_kmh,realisations");
	for (int j = 0; j < m; j++)
		for (int q = 0; q < 5; q++)
			textbuf_printf(&tb, ",%s_%s", keys[j], stat[q]);
	textbuf_putc(&tb, '\n');
	for (long k = 0; k < cases; k++) {
		double sum[SWEEP_MAX_VALUES] = {0}, lo[SWEEP_MAX_VALUES], hi[SWEEP_MAX_VALUES];
		double v[SWEEP_MAX_VALUES], all[SWEEP_MAX_VALUES];
		size_t words = 0;
		for (long r = 0; r < R; r++) {
			int n =
			    sweep_row_numbers(rows[k * R + r], SWEEP_CASE_FIELDS + 2, v, m, NULL);
			for (int j = 0; j < m; j++) {
				double x = j < n ? v[j] : (double)NAN;
				sum[j] += x;
				lo[j] = r == 0 ? x : fmin(lo[j], x);
				hi[j] = r == 0 ? x : fmax(hi[j], x);
			}
		}
		/* two passes for the variance: no cancellation */
		double ss[SWEEP_MAX_VALUES] = {0};
		for (int j = 0; j < m; j++)
			all[j] = sum[j] / (double)R;
		for (long r = 0; r < R; r++) {
			int n =
			    sweep_row_numbers(rows[k * R + r], SWEEP_CASE_FIELDS + 2, v, m, NULL);
			for (int j = 0; j < m && j < n; j++)
				ss[j] += (v[j] - all[j]) * (v[j] - all[j]);
		}
		/* the case's words as its rows have them, less the trailing comma */
		sweep_row_numbers(rows[k * R], SWEEP_CASE_FIELDS, v, 0, &words);
		textbuf_printf(&tb, "%.*s,%ld", (int)(words > 0 ? words - 1 : 0), rows[k * R], R);
		for (int j = 0; j < m; j++) {
			double sd = sqrt(ss[j] / (double)(R - 1));
			const double out[5] = {all[j], sd, lo[j], hi[j], all[j] + 2.5 * sd};
			for (int q = 0; q < 5; q++) {
				textbuf_putc(&tb, ',');
				report_number(&tb, out[q]);
			}
		}
		textbuf_putc(&tb, '\n');
	}
	int rc = output_file(&tb, path, "--stats", d);
	textbuf_free(&tb);
	return rc;
}

/* --stats of a whole sweep: the metric keys (and the coupled vehicle's). */
int sweep_stats(const sweep_grid *g, const char *path, diag *d)
{
	const char *keys[SWEEP_MAX_VALUES];
	int m = 0;
	for (int i = 0; i < report_metric_count(); i++)
		keys[m++] = report_metric_key(i);
	static const char *const extra[4] = {"max_force_kN", "min_force_kN", "dynamic_factor",
	                                     "contact_loss_s"};
	for (int i = 0; g->base->model == MODEL_VEHICLE && i < 4; i++)
		keys[m++] = extra[i];
	return sweep_stats_write(path, g->row, g->case_count, g->realisations, keys, m, d);
}
