/* railwave explorer: `railwave tui`, and `railwave` alone on a terminal.
 * Its files and what they may depend on: app/tui/README.md. */
#ifndef RAILWAVE_APP_TUI_H
#define RAILWAVE_APP_TUI_H

#include <stdbool.h>

/* True when stdin and stdout are both terminals. */
bool tui_on_terminal(void);

#endif
