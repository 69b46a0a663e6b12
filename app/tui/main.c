/* railwave tui: the options, the terminal's lifetime and the frame loop.
 *
 * The loop paces frames at 30 per second and blocks in poll() between
 * them (and, while paused, until a key arrives), so an idle explorer
 * costs little CPU. Simulated time advances at rate x wall time, in as
 * many solver steps as fit in a share of the frame; when they do not fit,
 * the run falls behind real time and the screen says so.
 */
#include "tui/tui.h"

#include "commands/commands.h"

#include "cli/diag.h"
#include "cli/options.h"
#include "config/scenario.h"
#include "config/scenario_options.h"
#include "config/scenario_file.h"
#include "tui/keys.h"
#include "tui/model.h"
#include "tui/record.h"
#include "tui/term.h"
#include "tui/ui.h"
#include "tui/view.h"
#include "railwave/units.h"

#include "monotonic.h"

#include <curses.h>
#include <locale.h>
#include <math.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define TUI_FPS           30.0
#define TUI_STEP_SHARE    0.6  /* of a frame's time, at most, for the solver */
#define TUI_OBSERVE_SHARE 0.75 /* ... and with the exact curve of Fig. 4 */

#define TUI_RECORD_POLL_S 0.1 /* progress refresh of a recording while paused */

static const num_spec NUM_ACCEL = {"m/s^2", 0.0, 100.0, false};

typedef struct tui_opts {
	phys_opts phys;
	const char *scenario;
	double accel; /* m/s^2 */
	tui_record_opts record;
} tui_opts;

static int store_record_seconds(void *target, const opt_spec *s, const char *arg,
                                const opt_words *w, diag *d)
{
	(void)s;
	(void)w;
	return tui_record_seconds_option(&((tui_opts *)target)->record, arg, d);
}

static int store_record_dir(void *target, const opt_spec *s, const char *arg, const opt_words *w,
                            diag *d)
{
	(void)s;
	(void)w;
	return tui_record_dir_option(&((tui_opts *)target)->record, arg, d);
}

static int store_record_size(void *target, const opt_spec *s, const char *arg, const opt_words *w,
                             diag *d)
{
	(void)s;
	(void)w;
	return tui_record_size_option(&((tui_opts *)target)->record, arg, d);
}

/* The explorer's own options, beside the physical ones. */
static const opt_spec TUI_OPTIONS[] = {
    OPT_FILE("scenario", tui_opts, scenario),
    OPT_NUMBER_ONLY("accel", tui_opts, accel, &NUM_ACCEL),
    OPT_CUSTOM("record-seconds", store_record_seconds),
    OPT_CUSTOM("record-dir", store_record_dir),
    OPT_CUSTOM("record-size", store_record_size),
    OPT_END,
};

bool tui_on_terminal(void) { return isatty(STDIN_FILENO) && isatty(STDOUT_FILENO); }

static void tui_help(FILE *f)
{
	fputs("Usage: railwave tui [OPTIONS]\n"
	      "The terminal explorer: the rail's deflection under the moving locomotive,\n"
	      "computed live by the finite-element solver, with the exact steady state of\n"
	      "the local uniform beam as a faint reference. Change speed, season, axle\n"
	      "load, vehicle, damping, joints and random stiffness while it runs; m puts\n"
	      "the vehicle's masses and springs on the rail (the coupled model) and other\n"
	      "keys add its irregularities (a wheel harmonic, a flat, joint dips, an FRA\n"
	      "profile) and change the support's law; v shows Fig. 4 live, w(t) under a\n"
	      "wheel and the resonance view; ? shows the keys. `railwave` with no\n"
	      "subcommand opens it on a terminal.\n"
	      "On the default track the critical speed is about 2300 km/h: try --track soft\n"
	      "(about 234 km/h) to see the lag and the wave ahead grow.\n\n"
	      "  --scenario FILE        starting state from an INI file: a [scenario]\n"
	      "                         section whose keys are the long options below\n"
	      "                         (track = soft, speed = 180, ...); options on the\n"
	      "                         command line override it\n"
	      "  --accel M/S2           how fast the speed ramps to a new set value;\n"
	      "                         default 2 (lively; a real train: about 0.5)\n"
	      "  --record-seconds S     r records the next S s of simulated time in the\n"
	      "                         background as PNG frames drawn as by railwave\n"
	      "                         render, 30 per simulated second; default 5\n"
	      "  --record-dir DIR       where r writes DIR/frame_00000.png ... (created; it\n"
	      "                         must be empty); default a new railwave-rec-NNN in\n"
	      "                         the current directory for each recording\n"
	      "  --record-size WxH      frame size in pixels; default 1280x720\n"
	      "  -h, --help             this help\n\n",
	      f);
	phys_help(f);
}

/* The options, the scenario file's first so the command line wins: both
 * go through the one option table and its messages. */
static void tui_opts_default(tui_opts *o)
{
	memset(o, 0, sizeof *o);
	o->accel = TUI_ACCEL_DEFAULT;
	tui_record_opts_default(&o->record);
}

static int tui_parse(int argc, char **argv, tui_opts *o, scenario_words *words, bool *help, diag *d)
{
	tui_opts_default(o);
	const opt_group groups[] = {{PHYS_OPTIONS, &o->phys, NULL}, {TUI_OPTIONS, o, NULL}};
	int rc = opt_parse("tui", argc, argv, groups, 2, help, d);
	if (rc || *help || !o->scenario)
		return rc;
	const char *file = o->scenario;
	rc = scenario_file_read_groups(file, "tui", &groups[1], 1, words, d);
	if (rc)
		return rc;
	char **all = scenario_file_argv(argc, argv, words);
	if (!all)
		return diag_fail(d, "out of memory");
	tui_opts_default(o);
	rc = opt_parse("tui", argc + words->count, all, groups, 2, help, d);
	o->scenario = file;
	rw_free(all);
	return rc;
}

/* A wait of s seconds for poll(): never negative, so never "forever". */
static int wait_ms(double s)
{
	double ms = ceil(s * 1000.0);
	return ms <= 0.0 ? 0 : ms > 1e6 ? 1000000 : (int)ms;
}

/* Blocks until a key, a signal or timeout_ms (-1: no timeout). */
static void wait_input(int timeout_ms)
{
	struct pollfd p = {.fd = STDIN_FILENO, .events = POLLIN};
	int r = poll(&p, 1, timeout_ms);
	(void)r; /* EINTR: a signal (SIGWINCH, SIGTERM): the loop looks at it */
}

typedef struct tui_app {
	tui_term term;
	tui_model model; /* the physics */
	tui_ui ui;       /* the user interface's state and the recorder */
	tui_view view;   /* how it is drawn */
} tui_app;

/* The frame loop; returns when q is pressed or a quit signal arrives. */
static void tui_run(tui_app *app)
{
	tui_model *m = &app->model;
	tui_ui *ui = &app->ui;
	tui_view *v = &app->view;
	const tui_watch watch = tui_record_watch(ui->record);
	tui_note note = {"", false};
	const double period = 1.0 / TUI_FPS;
	double last = monotonic_seconds(), next = last, fps_from = last;
	int fps_frames = 0;
	bool was_paused = ui->clock.paused;
	unsigned flags = TUI_RELAYOUT | TUI_REDRAW;
	ui->wall = last;
	if (tui_model_vcr(m) > rw_kmh_to_ms(1000.0))
		tui_ui_hint(ui, false,
		            "? help. v_cr is %.0f km/h here: for effects at train speeds, "
		            "railwave tui --track soft",
		            rw_ms_to_kmh(tui_model_vcr(m)));
	else
		tui_ui_hint(ui, false, "? help. v_cr is %.0f km/h here: push the speed toward it",
		            rw_ms_to_kmh(tui_model_vcr(m)));
	while (!tui_quit_signal) {
		if (flags & TUI_RELAYOUT)
			tui_view_layout(v, COLS, LINES, ui->view, m->coupled);
		double t = monotonic_seconds();
		ui->wall = t;
		if (tui_record_poll(ui->record, t, ui->hint[0] ? ui->hint_until : 0.0,
		                    ui->hint_warn))
			flags |= TUI_REDRAW;
		bool due = !ui->clock.paused && t >= next;
		if (due || (ui->clock.paused && (flags & (TUI_REDRAW | TUI_STEP))) ||
		    (flags & TUI_RELAYOUT)) {
			double wall_dt = was_paused ? period : t - last;
			last = t;
			ui->wall = t;
			was_paused = ui->clock.paused;
			note.text[0] = '\0';
			/* the keys' requests of the coupled vehicle, in one rebuild */
			tui_model_commit(m, &note);
			const double dt = rw_fe_dt(m->fe);
			const bool one = (flags & TUI_STEP) != 0;
			long want = one ? 1 : tui_clock_owed(&ui->clock, wall_dt, dt);
			bool capped;
			long done =
			    tui_model_advance(m, want, t + (one ? 1.0 : TUI_STEP_SHARE) * period,
			                      monotonic_seconds, &watch, &capped, &note);
			if (done < 0)
				ui->clock.paused = true; /* the solver stopped: 0 resets */
			else if (!one)
				tui_clock_ran(&ui->clock, done, dt, wall_dt, capped);
			tui_ui_say(ui, &note);
			tui_model_observe(m, t + TUI_OBSERVE_SHARE * period, monotonic_seconds);
			tui_view_draw(v, m, ui);
			refresh();
			flags = 0;
			if (due) {
				fps_frames++;
				if (t - fps_from >= 1.0) {
					ui->fps = fps_frames / (t - fps_from);
					fps_from = t;
					fps_frames = 0;
				}
				next += period;
				if (next < t)
					next = t + period;
			} else {
				next = t + period;
				fps_from = t;
				fps_frames = 0;
			}
		}
		/* -1 blocks until a key; a late frame must not compute -1 */
		int timeout = -1;
		if (!ui->clock.paused)
			timeout = wait_ms(next - monotonic_seconds());
		else if (tui_record_shown(ui->record)) /* its progress, its end */
			timeout = wait_ms(TUI_RECORD_POLL_S);
		else if (ui->hint[0] && ui->hint_until > t) /* wake to put the keys back */
			timeout = wait_ms(ui->hint_until - t + 0.01);
		wait_input(timeout);
		ui->wall = monotonic_seconds(); /* a key's hint lasts from now, also after a long pause */
		for (int key; (key = getch()) != ERR;) {
			flags |= tui_key(m, ui, key);
			if (flags & TUI_QUIT)
				return;
		}
		if (ui->clock.paused && ui->hint_until > 0.0 && monotonic_seconds() >= ui->hint_until) {
			ui->hint_until = 0.0;
			flags |= TUI_REDRAW;
		}
	}
}

int cmd_tui(int argc, char **argv, diag *d)
{
	tui_opts o;
	bool help = false;
	scenario_words *words = malloc(sizeof *words);
	if (!words)
		return diag_fail(d, "out of memory");
	int rc = tui_parse(argc, argv, &o, words, &help, d);
	if (rc || help) {
		free(words);
		if (help)
			tui_help(stdout);
		return rc;
	}
	tui_app *app = calloc(1, sizeof *app);
	scenario *scn = malloc(sizeof *scn);
	if (!app || !scn) {
		free(words);
		free(app);
		free(scn);
		return diag_fail(d, "out of memory");
	}
	tui_clock_reset(&app->ui.clock);
	tui_help_build(&app->ui.help);
	rc = scenario_resolve(&o.phys, scn, d);
	if (!rc)
		rc = tui_model_init(&app->model, scn, o.accel, d);
	if (!rc) {
		rc = tui_record_check_dir(&o.record, d);
		if (!rc)
			rc = tui_record_create(&app->ui.record, &o.record, d);
	}
	free(scn);
	free(words);
	if (!rc && !tui_on_terminal())
		rc = diag_usage(d, "tui: needs a terminal on standard input and output");
	if (!rc) {
		/* the user's character set for braille; numbers stay in the C
		 * locale, as in every other output of railwave */
		setlocale(LC_ALL, "");
		setlocale(LC_NUMERIC, "C");
		tui_term_prepare();
		if (!tui_term_open(&app->term)) {
			const char *term = getenv("TERM");
			rc = diag_fail(d, "tui: cannot open the terminal (TERM=%s)",
			               term ? term : "");
		}
	}
	if (!rc) {
		tui_view_init(&app->view, &app->term);
		tui_run(app);
		tui_term_restore(&app->term);
		/* a recording still running is cut short; its frames written are whole */
		tui_record_quit(app->ui.record, d);
		app->ui.record = NULL;
		rc = d->code; /* a recording that failed */
		if (tui_quit_signal)
			rc = 128 + (int)tui_quit_signal; /* as the shell reports a signal */
	}
	tui_record_quit(app->ui.record, NULL);
	tui_model_free(&app->model);
	free(app);
	return rc;
}
