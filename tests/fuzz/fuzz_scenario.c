/* Fuzz target: a scenario INI file (app/config/scenario_file.c), read as
 * railwave tui --scenario FILE reads it, with the shared options and one
 * number option of the explorer's own, then parsed with the command line
 * as the explorer parses it. */
#include "fuzz.h"

#include "cli/options.h"
#include "config/scenario_file.h"
#include "config/scenario_options.h"

#include <stdlib.h>

typedef struct fuzz_opts {
	double accel; /* m/s^2 */
} fuzz_opts;

static const num_spec NUM_ACCEL = {"m/s^2", 0.0, 100.0, false};
static const opt_spec FUZZ_OPTIONS[] = {
    OPT_NUMBER_ONLY("accel", fuzz_opts, accel, &NUM_ACCEL),
    OPT_END,
};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *path = fuzz_file("scenario.ini", data, size);
	static scenario_words w;
	static diag d;
	diag_init(&d);
	phys_opts phys;
	phys_opts_init(&phys);
	fuzz_opts own = {0.0};
	const opt_group groups[] = {{PHYS_OPTIONS, &phys, NULL}, {FUZZ_OPTIONS, &own, NULL}};
	if (scenario_file_read_groups(path, "tui", &groups[1], 1, &w, &d))
		return 0;
	char *argv[] = {"tui", "--speed=120", NULL};
	char **all = scenario_file_argv(2, argv, &w);
	if (!all)
		return 0;
	bool help;
	opt_parse("tui", 2 + w.count, all, groups, 2, &help, &d);
	rw_free(all);
	return 0;
}
