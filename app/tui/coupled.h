/* railwave explorer: the coupled vehicle inside the model, shared by
 * model.c (the inputs every model has) and coupled.c (the masses on the
 * rail, their irregularities, support and readings). Not for the view. */
#ifndef RAILWAVE_APP_TUI_COUPLED_H
#define RAILWAVE_APP_TUI_COUPLED_H

#include "tui/model.h"

/* model.c */
/* A change but of speed: the transient it sets off is left out of the
 * curves, the histories and the maxima start again. */
void tui_model_changed(tui_model *m);
/* The current vehicle's constant loads at the chosen axle load. */
void tui_model_loaded_vehicle(const tui_model *m, rw_loads *out);

/* coupled.c */
/* The irregularities' starting values (all off). */
void tui_coupled_defaults(tui_model *m);
/* The support's law of the inputs into d (k0 of hardening from its moduli). */
void tui_coupled_support(const tui_model *m, rw_track_def *d);
/* Asks for the current inputs of the coupled vehicle (m->coupled, irr,
 * vehicle, axle load) to be put on the solver at the next commit. */
void tui_coupled_request(tui_model *m);
/* After each batch of steps: the wheels' states and their maxima. */
void tui_coupled_read(tui_model *m);
/* Once a frame: the vehicle's bounce and pitch, the modes. */
void tui_coupled_observe(tui_model *m);

#endif
