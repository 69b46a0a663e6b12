/* railwave app: the shared option table and the one option loop. */
#include "cli/options.h"

#include "cli/diag.h"
#include "railwave/limits.h"

#include <assert.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* The shared physical options; the help text below lists them in the same
 * order. */
static const struct option phys_options[] = {
    {"track", required_argument, NULL, OPT_TRACK},
    {"rail", required_argument, NULL, OPT_RAIL},
    {"ei", required_argument, NULL, OPT_EI},
    {"rail-mass", required_argument, NULL, OPT_RAIL_MASS},
    {"w-foot", required_argument, NULL, OPT_W_FOOT},
    {"w-head", required_argument, NULL, OPT_W_HEAD},
    {"added-mass", required_argument, NULL, OPT_ADDED_MASS},
    {"season", required_argument, NULL, OPT_SEASON},
    {"modulus", required_argument, NULL, OPT_MODULUS},
    {"damping", required_argument, NULL, OPT_DAMPING},
    {"sleeper-spacing", required_argument, NULL, OPT_SLEEPER},
    {"vehicle", required_argument, NULL, OPT_VEHICLE},
    {"axle-load", required_argument, NULL, OPT_AXLE_LOAD},
    {"loads", required_argument, NULL, OPT_LOADS},
    {"speed", required_argument, NULL, OPT_SPEED},
    {"element", required_argument, NULL, OPT_ELEMENT},
    {"dt", required_argument, NULL, OPT_DT},
    {NULL, 0, NULL, 0},
};

void phys_opts_init(phys_opts *o) { memset(o, 0, sizeof *o); }

const struct option *phys_option_table(void) { return phys_options; }

bool phys_is_option(int code) { return code >= OPT_RAIL && code < OPT_PHYS_END; }

/* The long name of a shared option, for messages. */
static const char *phys_name(int code)
{
	for (const struct option *p = phys_options; p->name; p++)
		if (p->val == code)
			return p->name;
	return "?";
}

/* A string option must not be empty: an empty preset or file name is
 * always a mistake (often an unset shell variable). */
static int phys_string(const char *name, const char *arg, const char *expected, const char **out,
                       diag *d)
{
	if (arg[0] == '\0')
		return diag_usage(d, "--%s '': empty value (expected %s)", name, expected);
	*out = arg;
	return EXIT_OK;
}

/* Stores a number option with its range. */
static int phys_number(const char *name, const char *arg, const num_spec *spec, bool *has,
                       double *out, diag *d)
{
	char what[64];
	snprintf(what, sizeof what, "--%s", name);
	int rc = opt_number(what, arg, spec, out, d);
	if (rc == EXIT_OK)
		*has = true;
	return rc;
}

int phys_handle(phys_opts *o, int code, const char *arg, diag *d)
{
	const char *name = phys_name(code);
	switch (code) {
	case OPT_TRACK:
		return phys_string(name, arg, "a track preset or an INI file", &o->track, d);
	case OPT_RAIL:
		return phys_string(name, arg, "R65 or UIC60", &o->rail, d);
	case OPT_SEASON:
		return phys_string(name, arg, "summer or winter", &o->season, d);
	case OPT_VEHICLE:
		return phys_string(name, arg, "a vehicle preset or an INI file", &o->vehicle, d);
	case OPT_LOADS:
		return phys_string(name, arg, "OFFSET_M:LOAD_KN,...", &o->loads, d);
	case OPT_EI:
		return phys_number(name, arg, &NUM_EI, &o->has_ei, &o->ei, d);
	case OPT_RAIL_MASS:
		return phys_number(name, arg, &NUM_RAIL_MASS, &o->has_rail_mass, &o->rail_mass, d);
	case OPT_W_FOOT:
		return phys_number(name, arg, &NUM_SECTION_MODULUS, &o->has_w_foot, &o->w_foot, d);
	case OPT_W_HEAD:
		return phys_number(name, arg, &NUM_SECTION_MODULUS, &o->has_w_head, &o->w_head, d);
	case OPT_ADDED_MASS:
		return phys_number(name, arg, &NUM_ADDED_MASS, &o->has_added_mass, &o->added_mass,
		                   d);
	case OPT_MODULUS:
		return phys_number(name, arg, &NUM_MODULUS, &o->has_modulus, &o->modulus, d);
	case OPT_DAMPING:
		return phys_number(name, arg, &NUM_DAMPING, &o->has_damping, &o->damping, d);
	case OPT_SLEEPER:
		return phys_number(name, arg, &NUM_SLEEPER, &o->has_sleeper, &o->sleeper, d);
	case OPT_AXLE_LOAD:
		return phys_number(name, arg, &NUM_AXLE_LOAD, &o->has_axle_load, &o->axle_load, d);
	case OPT_SPEED:
		return phys_number(name, arg, &NUM_SPEED, &o->has_speed, &o->speed, d);
	case OPT_ELEMENT:
		return phys_number(name, arg, &NUM_ELEMENT, &o->has_element, &o->element, d);
	case OPT_DT:
		return phys_number(name, arg, &NUM_DT, &o->has_dt, &o->dt, d);
	default:
		return diag_usage(d, "internal error: unknown option code %d", code);
	}
}

void phys_help(FILE *f)
{
	fputs("Track and rail:\n"
	      "  --track NAME|FILE      track preset (default, soft, transition, jointed) or\n"
	      "                         an INI file; default: default\n"
	      "  --rail R65|UIC60       rail preset; default: the track's (R65)\n"
	      "  --ei MN*m^2            rail bending stiffness (overrides the rail's)\n"
	      "  --rail-mass KG/M       rail mass per metre (overrides the rail's)\n"
	      "  --w-foot CM^3          section modulus to the foot edge (overrides the rail's)\n"
	      "  --w-head CM^3          section modulus to the head edge (overrides the rail's)\n"
	      "  --added-mass KG/M      participating track mass added to the rail's; default 0\n"
	      "  --season summer|winter foundation modulus of paper Table 1; alone it gives\n"
	      "                         the season's default (the lower end of its range)\n"
	      "  --modulus MPA          foundation modulus per rail; with --season it must lie\n"
	      "                         in the season's range, alone it is a custom value\n"
	      "  --damping KN*S/M^2     viscous damping per metre of rail; default 30\n"
	      "  --sleeper-spacing M    for the load on one rail seat; default 0.55\n"
	      "Vehicle and speed:\n"
	      "  --vehicle A|C|D|single|FILE  vehicle preset or INI file; default A\n"
	      "  --axle-load KN         sets every axle of the vehicle to this load\n"
	      "  --loads \"OFFSET:KN,...\" explicit wheel loads on this rail instead of a vehicle\n"
	      "                         (offset in m from the leading wheel, negative behind)\n",
	      f);
	fprintf(f, "  --speed KM/H           vehicle speed, 0 to %g; default 100\n",
	        RW_SPEED_MAX * NUM_KMH_PER_MS);
	fputs("Finite elements:\n"
	      "  --element M            element length; default: automatic (core)\n"
	      "  --dt S                 time step; default: automatic (core)\n",
	      f);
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
	char *where = n >= 0 ? malloc((size_t)n + 1) : NULL;
	if (!where)
		return diag_usage(d, "'%.40s': %s", text, why);
	va_start(ap, fmt);
	vsnprintf(where, (size_t)n + 1, fmt, ap);
	va_end(ap);
	/* a value of hundreds of digits is shown by its start: one line */
	int shown = strlen(text) > 40 ? 40 : (int)strlen(text);
	int rc = diag_usage(d, "%s '%.*s%s': %s", where, shown, text,
	                    shown < (int)strlen(text) ? "..." : "", why);
	free(where);
	return rc;
}

void options_join(struct option *out, size_t cap, const struct option *a, const struct option *b)
{
	size_t n = 0;
	for (const struct option *p = a; p->name; p++) {
		assert(n + 1 < cap && "option table too small");
		out[n++] = *p;
	}
	for (const struct option *p = b; p->name; p++) {
		assert(n + 1 < cap && "option table too small");
		out[n++] = *p;
	}
	out[n] = (struct option){NULL, 0, NULL, 0};
}

/* The getopt_long table: the shared options (with_phys), extra, --help. */
static size_t options_merge(struct option *out, size_t cap, bool with_phys,
                            const struct option *extra)
{
	size_t n = 0;
	for (const struct option *p = phys_options; with_phys && p->name; p++) {
		assert(n + 2 < cap && "option table too small");
		out[n++] = *p;
	}
	for (const struct option *p = extra; p && p->name; p++) {
		assert(n + 2 < cap && "option table too small");
		out[n++] = *p;
	}
	out[n++] = (struct option){"help", no_argument, NULL, 'h'};
	out[n] = (struct option){NULL, 0, NULL, 0};
	return n;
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
	if (optopt && optopt < 256 && word[0] == '-' && word[1] != '-')
		return diag_usage(d, "%s: unknown option '-%c' (see railwave %s --help)", command,
		                  optopt, command);
	return diag_usage(d, "%s: unknown or ambiguous option '%s' (see railwave %s --help)",
	                  command, word, command);
}

int options_parse(const char *command, int argc, char **argv, phys_opts *phys,
                  const struct option *extra, option_fn fn, void *ctx, bool *help, diag *d)
{
	struct option longopts[64];
	options_merge(longopts, sizeof longopts / sizeof longopts[0], phys != NULL, extra);
	if (phys)
		phys_opts_init(phys);
	*help = false;
	opterr = 0; /* errors are reported here, as one line */
	optind = 0; /* 0, not 1: glibc then starts afresh on a new argv (the Python module parses
	               many) */
	int c, idx = 0;
	while ((c = getopt_long(argc, argv, ":h", longopts, &idx)) != -1) {
		int rc;
		if (c == '?' || c == ':')
			return options_getopt_error(command, c, argv, d);
		if (c == 'h') {
			*help = true;
			return EXIT_OK;
		}
		if (phys && phys_is_option(c))
			rc = phys_handle(phys, c, optarg, d);
		else if (fn)
			rc = fn(ctx, c, optarg, argc, argv, d);
		else
			rc = diag_usage(d, "internal error: option %d without a handler", c);
		if (rc)
			return rc;
	}
	if (optind < argc)
		return diag_usage(
		    d, "%s: unexpected argument '%s' (options only; see railwave %s --help)",
		    command, argv[optind], command);
	return EXIT_OK;
}
