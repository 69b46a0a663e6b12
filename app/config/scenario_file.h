/* railwave app: scenario files, the starting state of the explorer.
 *
 * A scenario file has one [scenario] section whose keys are the long
 * options of the command (track = soft, speed = 180, ...). Each entry
 * becomes the word "--key=value" placed before the command line's own, so
 * the command line wins and both go through the one option table and its
 * messages. A key must be an option's whole name (getopt_long would take
 * "sp" for speed), and each value is checked as it is read, so a bad one
 * is refused with the file and line it is on.
 */
#ifndef RAILWAVE_APP_SCENARIO_FILE_H
#define RAILWAVE_APP_SCENARIO_FILE_H

#include "cli/diag.h"
#include "cli/options.h"

#define SCENARIO_FILE_MAX_OPTIONS 64

/* The words of a scenario file, as command-line options. */
typedef struct scenario_words {
	int count;
	int line[SCENARIO_FILE_MAX_OPTIONS]; /* of each word in the file */
	char word[SCENARIO_FILE_MAX_OPTIONS][320];
} scenario_words;

/* Reads the scenario file path into w: the keys checked against the
 * shared physical options and the command's own (groups: rows of
 * cli/options.h, stored into each group's target), each value parsed as
 * an option on its own, and the physical ones resolved alone (so a vehicle
 * preset that does not exist is refused with its line). Returns 0 or
 * EXIT_USAGE with d naming the file and line ("--scenario 'F': line 3:
 * speed '1e9': ..."). */
int scenario_file_read_groups(const char *path, const char *command, const opt_group *groups,
                              int count, scenario_words *w, diag *d);

/* argv[0], the words of w, then argv[1..argc-1], and a NULL: the argument
 * vector of argc + w->count words to parse; free it (not the words) with
 * rw_free. NULL when memory runs out. */
char **scenario_file_argv(int argc, char **argv, scenario_words *w);

#endif
