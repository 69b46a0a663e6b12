/* railwave: how a rail bends under a moving multi-axle locomotive.
 *
 * The command line: the table of subcommands, --help and --version. The
 * one place that prints a failure and chooses the exit status: every
 * command returns its status with the message in a diag (cli/diag.h).
 */
#include "app_config.h"
#include "cli/diag.h"
#include "commands/commands.h"
#include "commands/sweep.h"
#include "railwave/railwave.h"
#include "tui/tui.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>

#if !RAILWAVE_HAVE_TUI
/* Built without the explorer (-Dtui=disabled, or no ncursesw): the
 * subcommand is still known, and says why it is not there. */
int cmd_tui(int argc, char **argv, diag *d)
{
	(void)argc;
	(void)argv;
	return diag_fail(d, "tui: this railwave was built without the terminal explorer (it "
	                    "needs ncursesw: meson setup -Dtui=enabled)");
}

bool tui_on_terminal(void) { return false; }
#endif

static int tui_run(const command_env *env, int argc, char **argv, diag *d)
{
	(void)env;
	return cmd_tui(argc, argv, d);
}

static const command_steps tui_command = {.run = tui_run};

/* The subcommands: railwave NAME runs its steps (commands/commands.h);
 * the help lists them in this order, and so do the messages for a name
 * that is none of them. */
typedef struct command {
	const char *name;
	const char *summary;
	const command_steps *steps;
} command;

static const command commands[] = {
    {"profile", "steady-state profile under the vehicle (CSV or JSON)", &profile_command},
    {"run", "time-domain run along a track whose support varies (CSV)", &run_command},
    {"sweep", "metrics over vehicles x seasons x speeds, on all cores (CSV)", &sweep_command},
    {"merge", "the shards of a sweep (--shard I/N) put together (CSV)", &merge_command},
    {"presets", "the built-in rails, seasons, tracks and vehicles", &presets_command},
    {"modes", "natural frequencies, P2 and the speeds excitations meet them", &modes_command},
    {"tui", "the terminal explorer (also: railwave alone, on a terminal)", &tui_command},
    {"render", "off-screen frames and animated PNG of the deflection wave", &render_command},
};

#define COMMAND_COUNT (sizeof commands / sizeof commands[0])

static void usage(FILE *f)
{
	fputs("Usage: railwave SUBCOMMAND [OPTIONS]\n"
	      "How a rail (an Euler-Bernoulli beam on a viscoelastic Winkler foundation)\n"
	      "bends under a moving multi-axle locomotive.\n\n"
	      "Subcommands:\n",
	      f);
	for (size_t i = 0; i < COMMAND_COUNT; i++)
		fprintf(f, "  %-9s %s\n", commands[i].name, commands[i].summary);
	fputs("\nrailwave SUBCOMMAND --help lists its options. Units: km/h, kN, MPa, mm, m,\n"
	      "kN*s/m^2, MN*m^2, kg/m; w is positive downward, xi positive ahead of the\n"
	      "leading wheel. Exit status: 0 success, 1 runtime failure, 2 bad input.\n"
	      "  -h, --help      this help\n"
	      "  --version       the version\n",
	      f);
}

/* The subcommands' names, "profile, run, ..., render", the last after
 * `last` (", " or " or "). */
static void command_names(char *buf, size_t cap, const char *last)
{
	size_t n = 0;
	buf[0] = '\0';
	for (size_t i = 0; i < COMMAND_COUNT && n < cap; i++) {
		const char *sep = i == 0 ? "" : i + 1 == COMMAND_COUNT ? last : ", ";
		int k = snprintf(buf + n, cap - n, "%s%s", sep, commands[i].name);
		if (k < 0)
			break;
		n += (size_t)k;
	}
}

/* How a sweep spreads its units over processes: MPI in a program built
 * with it (-Dmpi=enabled), else threads only. */
static const sweep_parallel *parallel_runner(void)
{
#ifdef RAILWAVE_MPI
	return &sweep_mpi_runner;
#else
	return NULL;
#endif
}

/* The subcommand named by argv[1], or the top-level options. */
static int dispatch(int argc, char **argv, diag *d)
{
	const command_env env = {.parallel = parallel_runner()};
	if (argc < 2) {
		if (tui_on_terminal())
			return cmd_tui(argc, argv, d);
		usage(stdout);
		return EXIT_OK;
	}
	const char *name = argv[1];
	if (strcmp(name, "-h") == 0 || strcmp(name, "--help") == 0 || strcmp(name, "help") == 0) {
		usage(stdout);
		return EXIT_OK;
	}
	if (strcmp(name, "--version") == 0) {
		printf("railwave %s\n", rw_version());
		return EXIT_OK;
	}
	for (size_t i = 0; i < COMMAND_COUNT; i++)
		if (strcmp(name, commands[i].name) == 0)
			return command_run(commands[i].steps, &env, argc - 1, argv + 1, d);
	char names[160];
	if (name[0] == '-') {
		command_names(names, sizeof names, ", ");
		return diag_usage(
		    d, "unknown option '%s' (expected a subcommand: %s; see railwave --help)", name,
		    names);
	}
	command_names(names, sizeof names, " or ");
	return diag_usage(d, "unknown subcommand '%s' (expected %s; see railwave --help)", name,
	                  names);
}

int main(int argc, char **argv)
{
	/* a file-size limit (or a full disk) must fail the write with EFBIG, to
	 * be reported and the partial file removed, not kill the process */
	signal(SIGXFSZ, SIG_IGN);
	diag d;
	diag_init(&d);
	int rc = dispatch(argc, argv, &d);
	/* what went through stdio (help texts, the version) may still be in
	 * its buffer: a full disk or a closed pipe shows only when flushed */
	errno = 0;
	if (fflush(stdout) != 0 || ferror(stdout)) {
		int e = errno ? errno : EIO;
		if (!rc)
			rc = diag_fail(&d, "cannot write to standard output: %s", strerror(e));
	}
	diag_print(&d, stderr);
	return rc;
}
