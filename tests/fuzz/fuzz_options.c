/* Fuzz target: the command line of profile, run, sweep, modes and render,
 * through the parsing the program uses (options_parse and each command's
 * table and handlers), then the scenario resolved from the options as the command
 * resolves it before computing (files and presets loaded, variations and
 * the model applied; sweep builds its grid of constant loads; render checks
 * its frames, sizes and outputs). Nothing is solved or written.
 *
 * The input is the words of argv, split at NUL bytes or line breaks; the
 * first word names the command (profile when it names none). */
#include "fuzz.h"

#include "commands/commands.h"
#include "commands/modes.h"
#include "commands/profile.h"
#include "commands/run.h"
#include "commands/sweep.h"
#include "config/irregularity.h"
#include "config/scenario.h"

#include <stdlib.h>
#include <string.h>

#define FUZZ_MAX_WORDS 64

static void fuzz_profile(int argc, char **argv)
{
	static profile_opts o;
	static diag d;
	static scenario s;
	diag_init(&d);
	bool help;
	if (profile_parse(argc, argv, &o, &help, &d) || help)
		return;
	scenario_build(&o.scn, &s, &d);
	scenario_free(&s);
}

static void fuzz_run(int argc, char **argv)
{
	static run_opts o;
	static diag d;
	static scenario s;
	diag_init(&d);
	bool help;
	if (run_parse(argc, argv, &o, &help, &d) || help)
		return;
	scenario_build(&o.scn, &s, &d);
	scenario_free(&s);
}

static void fuzz_sweep(int argc, char **argv)
{
	static sweep_opts o;
	static diag d;
	diag_init(&d);
	bool help;
	if (sweep_parse(argc, argv, &o, &help, &d) || help)
		return;
	if (o.scn.model.model == MODEL_VEHICLE) {
		/* the grid's check builds the coupled solver of every vehicle and
		 * foundation (its rail profile too): 0.1 s of work optimised,
		 * seconds under the sanitizers, and no parsing; the first run
		 * found it as a slow unit */
		static scenario s;
		scenario_build(&o.scn, &s, &d);
		scenario_free(&s);
		return;
	}
	sweep_result res;
	sweep_prepare(&o, &res, &d);
	sweep_result_free(&res);
}

static void fuzz_modes(int argc, char **argv)
{
	static modes_opts o;
	static diag d;
	diag_init(&d);
	bool help;
	modes_parse(argc, argv, &o, &help, &d);
}

/* render's own options, checked up to its first frame (no file made) */
static void fuzz_render(int argc, char **argv)
{
	static diag d;
	diag_init(&d);
	render_check_args(argc, argv, &d);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static const struct {
		const char *name;
		void (*parse)(int argc, char **argv);
	} commands[] = {
	    {"profile", fuzz_profile}, {"run", fuzz_run},       {"sweep", fuzz_sweep},
	    {"modes", fuzz_modes},     {"render", fuzz_render},
	};
	char *text = malloc(size + 1);
	if (!text)
		return 0;
	memcpy(text, data, size);
	text[size] = '\0';
	char *words[FUZZ_MAX_WORDS + 2];
	int n = 0;
	for (size_t i = 0, start = 0; i <= size && n < FUZZ_MAX_WORDS; i++)
		if (i == size || text[i] == '\0' || text[i] == '\n') {
			text[i] = '\0';
			if (i > start || i < size) /* an empty word is a word too ("") */
				words[1 + n++] = text + start;
			start = i + 1;
		}
	size_t which = 0, first = 1;
	for (size_t c = 0; n > 0 && c < sizeof commands / sizeof commands[0]; c++)
		if (strcmp(words[1], commands[c].name) == 0) {
			which = c;
			first = 2;
		}
	/* argv starts at the command's name, as main hands it over */
	char **argv = words + first - 1;
	int argc = n + 1 - (int)(first - 1);
	argv[0] = (char *)commands[which].name;
	argv[argc] = NULL;
	commands[which].parse(argc, argv);
	free(text);
	return 0;
}
