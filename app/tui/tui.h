/* railwave explorer: `railwave tui`, and `railwave` alone on a terminal.
 *
 * Files: main.c (options, the frame loop), model.c (the physics: inputs,
 * the live solver, readings, histories), coupled.c (the coupled vehicle:
 * its switch, irregularities, support, wheel and body readings, modes),
 * ui.c (the user interface's state beside it: view, help, hints, clock),
 * keys.c (keys into model and ui), view.c, plot.c and resonance.c
 * (layout, panels, charts), braille_canvas.c (braille dots), term.c (the
 * terminal, colours, signals, restoration), record.c (`r`: recording to
 * PNG frames with the renderer module).
 *
 * May depend on: the core's public headers, config/ and cli/ (options,
 * diagnostics, scenarios), ncursesw; the renderer only in record.c,
 * through the module (cli/renderer.h).
 */
#ifndef RAILWAVE_APP_TUI_H
#define RAILWAVE_APP_TUI_H

#include <stdbool.h>

/* True when stdin and stdout are both terminals. */
bool tui_on_terminal(void);

#endif
