/* railwave commands: each subcommand as the steps main runs.
 *
 * A command's steps take the command line (argv starts at the
 * subcommand's name) into its options, and the options into a result,
 * then write the result to standard output or the files it was asked
 * for; each returns its exit status, with the one line main prints in d
 * on failure. main's table (app/main.c) names each command and its steps;
 * command_run takes them in order.
 */
#ifndef RAILWAVE_APP_COMMANDS_H
#define RAILWAVE_APP_COMMANDS_H

#include "cli/diag.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

struct sweep_parallel;

/* What main hands every command. */
typedef struct command_env {
	/* how a sweep spreads its units over processes (commands/sweep_mpi.c,
	 * in a program built with -Dmpi=enabled); NULL: threads only */
	const struct sweep_parallel *parallel;
} command_env;

typedef struct command_steps {
	size_t opts_size, result_size; /* zeroed before parse */
	/* the options; *help set for --help */
	int (*parse)(int argc, char **argv, void *opts, bool *help, diag *d);
	void (*help)(FILE *f);
	/* the result, always initialised: free is called after a failure too */
	int (*compute)(const command_env *env, const void *opts, void *result, diag *d);
	/* NULL: compute wrote what the command writes (render's frames) */
	int (*write)(const void *opts, const void *result, diag *d);
	void (*free)(void *result);
	/* instead of the steps, the whole command: the explorer runs until q,
	 * a sweep brackets them with its MPI ranks */
	int (*run)(const command_env *env, int argc, char **argv, diag *d);
} command_steps;

/* parse; then help, or compute and write; then free. */
int command_run(const command_steps *c, const command_env *env, int argc, char **argv, diag *d);

extern const command_steps profile_command, run_command, sweep_command, merge_command,
    presets_command, modes_command, render_command;

/* render's command line read and checked as render does before its first
 * frame (the scenario built too), nothing made: for the fuzzer. */
int render_check_args(int argc, char **argv, diag *d);
/* The terminal explorer, app/tui/main.c. */
int cmd_tui(int argc, char **argv, diag *d);

#endif
