/* railwave explorer: the clock against the wall and the hint bar's message. */
#include "tui/ui.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>

#define TUI_OWED_MAX 1e9 /* steps: far more than a frame's share of time runs */

void tui_ui_hint(tui_ui *ui, bool warn, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(ui->hint, sizeof ui->hint, fmt, ap);
	va_end(ap);
	ui->hint_warn = warn;
	ui->hint_until = ui->wall + TUI_HINT_S;
}

void tui_ui_say(tui_ui *ui, const tui_note *note)
{
	if (note->text[0])
		tui_ui_hint(ui, note->warn, "%s", note->text);
}

void tui_clock_reset(tui_clock *c)
{
	c->rate = 1.0;
	c->paused = false;
	c->debt = 0.0;
	c->rt_factor = 1.0;
	c->behind = false;
}

long tui_clock_owed(tui_clock *c, double wall_dt, double dt)
{
	if (c->paused)
		return 0;
	c->debt += c->rate * fmin(wall_dt, 0.25);
	/* --dt 1e-40 owes 1e37 steps a frame: more than a long holds, and more
	 * than the frame's time share runs anyway (tui_model_advance caps it) */
	const double owed = c->debt / dt;
	return !(owed > 0.0) ? 0 : owed < TUI_OWED_MAX ? (long)owed : (long)TUI_OWED_MAX;
}

void tui_clock_ran(tui_clock *c, long done, double dt, double wall_dt, bool capped)
{
	c->debt -= (double)done * dt;
	if (capped)
		c->debt = 0.0; /* the machine cannot keep up: run slower than asked */
	if (wall_dt > 0.0) {
		double a = 1.0 - exp(-wall_dt / 1.0);
		c->rt_factor += a * ((double)done * dt / wall_dt - c->rt_factor);
	}
	c->behind = c->rt_factor < 0.9 * c->rate;
}

bool tui_clock_rate_step(tui_clock *c, int dir, tui_note *note)
{
	double r = dir > 0 ? c->rate * TUI_RATE_STEP : c->rate / TUI_RATE_STEP;
	if (r > TUI_RATE_MAX * 1.0001 || r < TUI_RATE_MIN * 0.9999) {
		tui_note_set(note, true, "simulation rate stops at %g x real time (range 1/%g to %g)",
		             c->rate, 1.0 / TUI_RATE_MIN, TUI_RATE_MAX);
		return false;
	}
	c->rate = r;
	c->rt_factor = r;
	c->debt = 0.0;
	return true;
}

void tui_clock_pause_toggle(tui_clock *c, tui_note *note)
{
	c->paused = !c->paused;
	c->rt_factor = c->rate;
	c->debt = 0.0;
	tui_note_set(note, false, c->paused ? "paused: . steps once, space runs" : "running");
}
