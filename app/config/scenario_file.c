/* railwave app: scenario files (parsed by inih through ini_read). */
#include "config/scenario_file.h"
#include "railwave/alloc.h"

#include "config/ini_read.h"
#include "config/scenario.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The command's own options (rows) beside the physical ones. */
typedef struct scenario_read {
	const opt_group *groups;
	int count;
	scenario_words *words;
} scenario_read;

/* True when name is the whole name of one of the command's options that
 * takes a value. */
static bool scenario_takes(const scenario_read *r, const char *name)
{
	if (opt_table_has_value(PHYS_OPTIONS, name))
		return true;
	for (int i = 0; i < r->count; i++)
		if (opt_table_has_value(r->groups[i].specs, name))
			return true;
	return false;
}

/* One "key = value" of a scenario file: the option --key=value. */
static bool scenario_entry(ini_doc *doc, void *user, const char *section, const char *name,
                           const char *value)
{
	scenario_read *r = user;
	scenario_words *w = r->words;
	if (strcmp(section, "scenario") != 0)
		return ini_doc_error(doc, "[%s]: expected the section [scenario]", section);
	if (strcmp(name, "scenario") == 0)
		return ini_doc_error(doc, "scenario: a scenario file cannot name another");
	if (!scenario_takes(r, name))
		return ini_doc_error(
		    doc,
		    "'%s': not an option of the explorer (expected an option's whole "
		    "name, such as speed or track; see railwave tui --help)",
		    name);
	if (w->count >= SCENARIO_FILE_MAX_OPTIONS)
		return ini_doc_error(doc, "more than %d options", SCENARIO_FILE_MAX_OPTIONS);
	int n = snprintf(w->word[w->count], sizeof w->word[0], "--%s=%s", name, value);
	if (n < 0 || (size_t)n >= sizeof w->word[0])
		return ini_doc_error(doc, "%s: value too long", name);
	w->line[w->count++] = doc->line;
	return true;
}

static int scenario_file_words(const char *path, const char *command, const scenario_read *r,
                               diag *d)
{
	char err[320];
	scenario_words *w = r->words;
	w->count = 0;
	config_status st = ini_read_file(path, scenario_entry, (void *)r, err, sizeof err);
	if (st != CONFIG_OK)
		return diag_set(d, config_exit(st), "--scenario '%s': %s", path, err);
	/* each value on its own, so a refusal can name its line: read as an
	 * option, then resolved (a preset's name, a file, a list of loads);
	 * what only a combination of options refuses is refused later,
	 * naming the options */
	for (int i = 0; i < w->count; i++) {
		char *one[] = {(char *)command, w->word[i], NULL};
		phys_opts phys;
		phys_opts_init(&phys);
		opt_group groups[8] = {{PHYS_OPTIONS, &phys, NULL}};
		for (int g = 0; g < r->count && g + 1 < 8; g++)
			groups[g + 1] = r->groups[g];
		bool help = false;
		diag e;
		diag_init(&e);
		int rc = opt_parse(command, 2, one, groups, 1 + (r->count < 7 ? r->count : 7), &help,
		                   &e);
		if (!rc) {
			scenario alone;
			rc = scenario_resolve_values(&phys, &alone, &e);
		}
		if (rc) {
			/* "--speed '1e9': ..." names the option: here it is a key */
			const char *msg = strncmp(e.msg, "--", 2) == 0 ? e.msg + 2 : e.msg;
			return diag_set(d, rc, "--scenario '%s': line %d: %s", path, w->line[i],
			                msg);
		}
	}
	return EXIT_OK;
}

int scenario_file_read_groups(const char *path, const char *command, const opt_group *groups,
                              int count, scenario_words *w, diag *d)
{
	const scenario_read r = {groups, count, w};
	return scenario_file_words(path, command, &r, d);
}

char **scenario_file_argv(int argc, char **argv, scenario_words *w)
{
	char **all = rw_alloc_zero((size_t)(argc + w->count + 1), sizeof *all);
	if (!all)
		return NULL;
	all[0] = argv[0];
	for (int i = 0; i < w->count; i++)
		all[1 + i] = w->word[i];
	for (int i = 1; i < argc; i++)
		all[w->count + i] = argv[i];
	return all;
}
