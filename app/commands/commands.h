/* railwave commands: one file per subcommand, each with one entry point.
 *
 * argc/argv start at the subcommand's name. A command writes its result to
 * standard output or to the files it was asked for, and returns its exit
 * status; on failure d holds the one line main prints. Helpers that more
 * than one command needs live in commands/common.c.
 */
#ifndef RAILWAVE_APP_COMMANDS_H
#define RAILWAVE_APP_COMMANDS_H

#include "cli/diag.h"

int cmd_profile(int argc, char **argv, diag *d);
int cmd_run(int argc, char **argv, diag *d);
int cmd_sweep(int argc, char **argv, diag *d);
int cmd_merge(int argc, char **argv, diag *d);
int cmd_presets(int argc, char **argv, diag *d);
int cmd_modes(int argc, char **argv, diag *d);
int cmd_render(int argc, char **argv, diag *d);
/* render's command line read and checked as cmd_render does before its
 * first frame (the scenario resolved too), nothing made: for the fuzzer. */
int render_check_args(int argc, char **argv, diag *d);
/* The terminal explorer, app/tui/main.c. */
int cmd_tui(int argc, char **argv, diag *d);

#endif
