/* railwave: how a rail bends under a moving multi-axle locomotive.
 *
 * The command line: dispatch to the subcommands, --help and --version. This
 * is the one place that prints a failure and chooses the exit status: every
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

typedef struct command {
	const char *name;
	int (*run)(int argc, char **argv, diag *d);
	const char *summary;
} command;

static const command commands[] = {
    {"profile", cmd_profile, "steady-state profile under the vehicle (CSV or JSON)"},
    {"run", cmd_run, "time-domain run along a track whose support varies (CSV)"},
    {"sweep", cmd_sweep, "metrics over vehicles x seasons x speeds, on all cores (CSV)"},
    {"merge", cmd_merge, "the shards of a sweep (--shard I/N) put together (CSV)"},
    {"presets", cmd_presets, "the built-in rails, seasons, tracks and vehicles"},
    {"modes", cmd_modes, "natural frequencies, P2 and the speeds excitations meet them"},
    {"tui", cmd_tui, "the terminal explorer (also: railwave alone, on a terminal)"},
    {"render", cmd_render, "off-screen frames and animated PNG of the deflection wave"},
};

static void usage(FILE *f)
{
	fputs("Usage: railwave SUBCOMMAND [OPTIONS]\n"
	      "How a rail (an Euler-Bernoulli beam on a viscoelastic Winkler foundation)\n"
	      "bends under a moving multi-axle locomotive.\n\n"
	      "Subcommands:\n",
	      f);
	for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
		fprintf(f, "  %-9s %s\n", commands[i].name, commands[i].summary);
	fputs("\nrailwave SUBCOMMAND --help lists its options. Units: km/h, kN, MPa, mm, m,\n"
	      "kN*s/m^2, MN*m^2, kg/m; w is positive downward, xi positive ahead of the\n"
	      "leading wheel. Exit status: 0 success, 1 runtime failure, 2 bad input.\n"
	      "  -h, --help      this help\n"
	      "  --version       the version\n",
	      f);
}

/* The subcommand named by argv[1], or the top-level options. */
static int dispatch(int argc, char **argv, diag *d)
{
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
	for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
		if (strcmp(name, commands[i].name) == 0)
			return commands[i].run(argc - 1, argv + 1, d);
	if (name[0] == '-')
		return diag_usage(
		    d,
		    "unknown option '%s' (expected a subcommand: profile, run, sweep, "
		    "merge, presets, modes, tui, render; see railwave --help)",
		    name);
	return diag_usage(d,
	                  "unknown subcommand '%s' (expected profile, run, sweep, merge, presets, "
	                  "modes, tui or render; see railwave --help)",
	                  name);
}

int main(int argc, char **argv)
{
	/* a file-size limit (or a full disk) must fail the write with EFBIG, to
	 * be reported and the partial file removed, not kill the process */
	signal(SIGXFSZ, SIG_IGN);
#ifdef RAILWAVE_MPI
	sweep_parallel_runner = &sweep_mpi_runner;
#endif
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
