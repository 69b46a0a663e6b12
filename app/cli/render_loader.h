/* railwave app: the renderer module, loaded when a command renders.
 *
 * Commands that only compute never load OSMesa: render, sweep --png and the
 * explorer's r call render_loader_open, which finds railwave-render.so (see
 * render/module.h) and returns its table of functions. The module stays
 * loaded until the process ends (OSMesa and LLVM are not made to be
 * unloaded), so a second call costs a lookup.
 *
 * Where it looks, in order: the file $RAILWAVE_RENDER_MODULE names (and
 * only it, when set); beside the file the loader is in (the program, or
 * the Python module); the build tree's render/ relative to it; the
 * install's module directory relative to the program (a relocated prefix)
 * and the one it was configured for.
 */
#ifndef RAILWAVE_APP_RENDER_LOADER_H
#define RAILWAVE_APP_RENDER_LOADER_H

#include "cli/diag.h"
#include "module.h"

/* The module's table, or NULL with d filled (EXIT_RUNTIME) naming `what`
 * (the command or option that renders) and why: not built, not found
 * (with the places looked in), or not loadable (the loader's reason). */
const render_api *render_loader_open(const char *what, diag *d);

#endif
