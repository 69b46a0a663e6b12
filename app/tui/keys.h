/* railwave explorer: the keys. One table says which key does what and
 * what the help says of it; an action changes the model and the user
 * interface's state and returns what the screen must do; it never draws.
 */
#ifndef RAILWAVE_APP_TUI_KEYS_H
#define RAILWAVE_APP_TUI_KEYS_H

#include "tui/model.h"
#include "tui/ui.h"

enum tui_action {
	TUI_NONE = 0,
	TUI_REDRAW = 1 << 0,   /* something shown changed */
	TUI_RELAYOUT = 1 << 1, /* the terminal size changed */
	TUI_QUIT = 1 << 2,
	TUI_STEP = 1 << 3, /* one time step while paused */
};

/* One key (ncurses code) into the model and ui; returns a set of
 * tui_action. */
unsigned tui_key(tui_model *m, tui_ui *ui, int key);

/* The help overlay's text, from the key table and the model's limits. */
void tui_help_build(tui_help_overlay *h);
/* How many of its lines a page holds on a terminal of rows lines, and how
 * many pages they take. */
int tui_help_page_lines(int rows);
int tui_help_pages(const tui_help_overlay *h, int rows);
/* The hint bar's keys, most wanted first (NULL-terminated). */
extern const char *const tui_hint_keys[];

#endif
