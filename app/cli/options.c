/* railwave app: option tables and the one option loop. */
#include "cli/options.h"
#include "railwave/alloc.h"

#include "cli/diag.h"

#include <assert.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* The most options a command takes (render's 49, and --help). */
#define OPT_MAX 80
/* getopt_long's val of entry i: above any short option's character, so
 * that an error's optopt is never taken for one. */
#define OPT_VAL_BASE 256

const char *opt_dashed(const opt_spec *s, char *buf, size_t cap)
{
	snprintf(buf, cap, "--%s", s->name);
	return buf;
}

static void opt_mark_given(void *target, const opt_spec *s)
{
	if (s->given != OPT_NONE)
		*(bool *)opt_field(target, s->given) = true;
}

int opt_store_number(void *target, const opt_spec *s, const char *arg, const opt_words *w, diag *d)
{
	(void)w;
	char what[64];
	int rc = opt_number(opt_dashed(s, what, sizeof what), arg, s->range,
	                    (double *)opt_field(target, s->at), d);
	if (rc == EXIT_OK)
		opt_mark_given(target, s);
	return rc;
}

/* A string option must not be empty: an empty preset or file name is
 * always a mistake (often an unset shell variable). */
int opt_store_text(void *target, const opt_spec *s, const char *arg, const opt_words *w, diag *d)
{
	(void)w;
	if (arg[0] == '\0') {
		if (s->expected)
			return diag_usage(d, "--%s '': empty value (expected %s)", s->name,
			                  s->expected);
		return diag_usage(d, "--%s '': empty value", s->name);
	}
	*(const char **)opt_field(target, s->at) = arg;
	opt_mark_given(target, s);
	return EXIT_OK;
}

int opt_store_file(void *target, const opt_spec *s, const char *arg, const opt_words *w, diag *d)
{
	(void)w;
	char what[64];
	return opt_file(opt_dashed(s, what, sizeof what), arg,
	                (const char **)opt_field(target, s->at), d);
}

int opt_store_out_file(void *target, const opt_spec *s, const char *arg, const opt_words *w,
                       diag *d)
{
	(void)w;
	char what[64];
	return opt_out_file(opt_dashed(s, what, sizeof what), arg,
	                    (const char **)opt_field(target, s->at), d);
}

int opt_store_flag(void *target, const opt_spec *s, const char *arg, const opt_words *w, diag *d)
{
	(void)arg;
	(void)w;
	(void)d;
	*(bool *)opt_field(target, s->at) = true;
	return EXIT_OK;
}

bool opt_table_has_value(const opt_spec *specs, const char *name)
{
	for (const opt_spec *p = specs; p && p->name; p++)
		if (strcmp(p->name, name) == 0)
			return !p->flag;
	return false;
}

/* What getopt_long's val of an option stands for: a row and its target,
 * or an option of a legacy table. */
typedef struct opt_entry {
	const opt_spec *spec;
	void *target;
} opt_entry;

typedef struct opt_table {
	struct option longopts[OPT_MAX + 2];
	opt_entry entry[OPT_MAX];
	int count;
} opt_table;

static bool opt_taken(const opt_group *g, const char *name)
{
	if (!g->only)
		return true;
	for (const char *const *p = g->only; *p; p++)
		if (strcmp(*p, name) == 0)
			return true;
	return false;
}

static void opt_table_add(opt_table *t, const char *name, bool flag, opt_entry e)
{
	assert(t->count < OPT_MAX && "more options than OPT_MAX");
	t->longopts[t->count] = (struct option){name, flag ? no_argument : required_argument, NULL,
	                                        OPT_VAL_BASE + t->count};
	t->entry[t->count++] = e;
}

/* The getopt_long table of the groups and --help. */
static void opt_table_build(opt_table *t, const opt_group *groups, int count)
{
	t->count = 0;
	for (int i = 0; i < count; i++)
		for (const opt_spec *s = groups[i].specs; s->name; s++)
			if (opt_taken(&groups[i], s->name))
				opt_table_add(t, s->name, s->flag, (opt_entry){s, groups[i].target});
	t->longopts[t->count] = (struct option){"help", no_argument, NULL, 'h'};
	t->longopts[t->count + 1] = (struct option){NULL, 0, NULL, 0};
}

/* getopt_long's '?' or ':' as one line. */
static int options_getopt_error(const char *command, int c, char **argv, diag *d)
{
	/* With opterr = 0 getopt_long leaves the offending word at
	 * argv[optind - 1]; optopt is set for short options only. */
	const char *word = optind > 0 ? argv[optind - 1] : "?";
	if (c == ':')
		return diag_usage(d, "%s: option '%s' needs a value (see railwave %s --help)",
		                  command, word, command);
	if (optopt && optopt < OPT_VAL_BASE && word[0] == '-' && word[1] != '-')
		return diag_usage(d, "%s: unknown option '-%c' (see railwave %s --help)", command,
		                  optopt, command);
	return diag_usage(d, "%s: unknown or ambiguous option '%s' (see railwave %s --help)",
	                  command, word, command);
}

int opt_parse(const char *command, int argc, char **argv, const opt_group *groups, int count,
              bool *help, diag *d)
{
	opt_table table, *t = &table;
	opt_table_build(t, groups, count);
	*help = false;
	opterr = 0; /* errors are reported here, as one line */
	optind = 0; /* 0, not 1: glibc then starts afresh on a new argv (the Python module parses
	               many) */
	const opt_words words = {argc, argv};
	int c, idx = 0, rc = EXIT_OK;
	while (!rc && (c = getopt_long(argc, argv, ":h", t->longopts, &idx)) != -1) {
		if (c == '?' || c == ':') {
			rc = options_getopt_error(command, c, argv, d);
		} else if (c == 'h') {
			*help = true;
			break;
		} else {
			const opt_entry *e = &t->entry[c - OPT_VAL_BASE];
			rc = e->spec->store(e->target, e->spec, optarg, &words, d);
		}
	}
	if (!rc && !*help && optind < argc)
		rc = diag_usage(
		    d, "%s: unexpected argument '%s' (options only; see railwave %s --help)",
		    command, argv[optind], command);
	return rc;
}

int opt_number(const char *what, const char *text, const num_spec *spec, double *out, diag *d)
{
	return opt_item_number(d, text, spec, out, "%s", what);
}

int opt_file(const char *what, const char *arg, const char **out, diag *d)
{
	*out = arg;
	return arg[0] ? EXIT_OK : diag_usage(d, "%s '': empty file name", what);
}

int opt_out_file(const char *what, const char *arg, const char **out, diag *d)
{
	int rc = opt_file(what, arg, out, d);
	if (rc)
		return rc;
	struct stat st;
	size_t len = strlen(arg);
	if ((stat(arg, &st) == 0 && S_ISDIR(st.st_mode)) || arg[len - 1] == '/')
		return diag_usage(d, "%s '%s': a directory (expected the name of a file)", what,
		                  arg);
	const char *slash = strrchr(arg, '/');
	if (!slash)
		return EXIT_OK;
	/* "/x": the root; "a/b/x": "a/b" */
	char dir[4096];
	int n = slash == arg ? 1 : (int)(slash - arg);
	if (n >= (int)sizeof dir)
		return diag_usage(d, "%s '%.40s...': a name of more than %zu bytes", what, arg,
		                  sizeof dir - 1);
	memcpy(dir, arg, (size_t)n);
	dir[n] = '\0';
	if (stat(dir, &st) != 0)
		return diag_usage(d, "%s '%s': its directory '%s' does not exist", what, arg, dir);
	if (!S_ISDIR(st.st_mode))
		return diag_usage(d, "%s '%s': '%s' is not a directory", what, arg, dir);
	return EXIT_OK;
}

int opt_item_number(diag *d, const char *text, const num_spec *spec, double *out, const char *fmt,
                    ...)
{
	num_result r = num_parse(text, spec, out);
	if (r == NUM_OK)
		return EXIT_OK;
	char why[160];
	num_explain(r, spec, why, sizeof why);
	va_list ap;
	va_start(ap, fmt);
	int n = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	char *where = n >= 0 ? rw_alloc_array((size_t)n + 1, 1) : NULL;
	if (!where)
		return diag_usage(d, "'%.40s': %s", text, why);
	va_start(ap, fmt);
	vsnprintf(where, (size_t)n + 1, fmt, ap);
	va_end(ap);
	/* a value of hundreds of digits is shown by its start: one line */
	int shown = strlen(text) > 40 ? 40 : (int)strlen(text);
	int rc = diag_usage(d, "%s '%.*s%s': %s", where, shown, text,
	                    shown < (int)strlen(text) ? "..." : "", why);
	rw_free(where);
	return rc;
}
