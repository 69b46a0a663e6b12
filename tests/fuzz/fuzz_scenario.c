/* Fuzz target: a scenario INI file (app/config/scenario_file.c), read as
 * railwave tui --scenario FILE reads it, with the shared options and one
 * number option of the explorer's own, then parsed with the command line
 * as the explorer parses it. */
#include "fuzz.h"

#include "cli/options.h"
#include "config/scenario_file.h"
#include "config/scenario_options.h"

#include <stdlib.h>

enum { FUZZ_OPT_ACCEL = OPT_COMMAND_FIRST };

static const struct option fuzz_extra[] = {
    {"accel", required_argument, NULL, FUZZ_OPT_ACCEL},
    {NULL, 0, NULL, 0},
};

static int fuzz_option(void *ctx, int code, const char *arg, int argc, char **argv, diag *d)
{
	static const num_spec accel = {"m/s^2", 0.0, 100.0, false};
	(void)argc;
	(void)argv;
	if (code != FUZZ_OPT_ACCEL)
		return diag_usage(d, "internal error: option %d", code);
	return opt_number("--accel", arg, &accel, ctx, d);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *path = fuzz_file("scenario.ini", data, size);
	static scenario_words w;
	static diag d;
	diag_init(&d);
	double accel = 0.0;
	if (scenario_file_read(path, "tui", fuzz_extra, fuzz_option, &accel, &w, &d))
		return 0;
	char *argv[] = {"tui", "--speed=120", NULL};
	char **all = scenario_file_argv(2, argv, &w);
	if (!all)
		return 0;
	phys_opts phys;
	bool help;
	options_parse("tui", 2 + w.count, all, &phys, fuzz_extra, fuzz_option, &accel, &help, &d);
	free(all);
	return 0;
}
