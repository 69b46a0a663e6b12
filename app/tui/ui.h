/* railwave explorer: the user interface's state, beside the model.
 *
 * Which view is up, the help overlay, the hint bar's message and how long
 * it stays, the wall clock and the frame rate, and the recorder of `r`.
 * The model (tui/model.h) holds the physics only; keys change both, the
 * view reads both.
 */
#ifndef RAILWAVE_APP_TUI_UI_H
#define RAILWAVE_APP_TUI_UI_H

#include "tui/model.h"
#include "tui/record.h"

#include <stdbool.h>

#define TUI_HINT_S     5.0 /* wall s a message stays in the hint bar */
#define TUI_RATE_MIN   (1.0 / 64.0)
#define TUI_RATE_MAX   64.0
#define TUI_RATE_STEP  2.0 /* + doubles the rate, - halves it */
#define TUI_VIEWS      3   /* the field, the histories, the resonance (view.c's table) */
#define TUI_HELP_LINES 40  /* the help overlay's lines, at most */
#define TUI_HELP_COLS  100 /* bytes of one */

/* How fast the simulation runs against the wall clock: what the user set
 * (rate, pause) and what the machine achieves. */
typedef struct tui_clock {
	double rate; /* simulated seconds per wall second */
	bool paused;
	double debt;      /* s of simulated time owed to the clock */
	double rt_factor; /* achieved simulated / wall time, smoothed */
	bool behind;      /* the machine cannot keep up with the rate */
} tui_clock;

/* The help overlay: its text (tui/keys.c writes it from the key table
 * once) and whether it is up. */
typedef struct tui_help_overlay {
	bool shown;
	int page; /* from 0, when the help needs more than one screen */
	int count;
	char line[TUI_HELP_LINES][TUI_HELP_COLS];
} tui_help_overlay;

typedef struct tui_ui {
	tui_clock clock;
	int view; /* 0 .. TUI_VIEWS - 1: field, histories, resonance */
	tui_help_overlay help;
	char hint[200];
	bool hint_warn;
	double hint_until;  /* wall-clock s; the hint bar shows keys after */
	double wall;        /* wall-clock s of the last frame */
	double fps;         /* frames per second, smoothed */
	tui_record *record; /* `r`, owned */
} tui_ui;

/* Real time, running. */
void tui_clock_reset(tui_clock *c);
/* The solver steps of dt (s) owed after wall_dt (s) of wall time: none
 * while paused, and not more than a quarter second's worth at once. */
long tui_clock_owed(tui_clock *c, double wall_dt, double dt);
/* After `done` of them were taken (capped: the frame's share of time ran
 * out first, so the rest is forgiven and the run goes slower than asked). */
void tui_clock_ran(tui_clock *c, long done, double dt, double wall_dt, bool capped);
/* `+`/`-`: the rate doubled or halved within TUI_RATE_MIN..MAX. */
bool tui_clock_rate_step(tui_clock *c, int dir, tui_note *note);
/* space: pause or run on; the clock forgets what it owed. */
void tui_clock_pause_toggle(tui_clock *c, tui_note *note);

/* A message in the hint bar for TUI_HINT_S from ui->wall on. */
void tui_ui_hint(tui_ui *ui, bool warn, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* The model's answer, when it has one, as the hint. */
void tui_ui_say(tui_ui *ui, const tui_note *note);
/* True while a message is shown. */
static inline bool tui_ui_hint_fresh(const tui_ui *ui, double wall)
{
	return ui->hint[0] && wall < ui->hint_until;
}

#endif
