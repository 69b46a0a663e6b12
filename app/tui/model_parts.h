/* railwave explorer: what the files of the model share (not for the
 * view): model.c (the inputs every model has, the solver, the readings),
 * model_vehicle.c (the masses on the rail, their irregularities, the
 * support's law, the wheels' and bodies' readings, the modes) and
 * model_history.c (the second view's curves and w(t)). */
#ifndef RAILWAVE_APP_TUI_COUPLED_H
#define RAILWAVE_APP_TUI_COUPLED_H

#include "tui/model.h"

/* model.c */
/* A change but of speed: the transient it sets off is left out of the
 * curves, the histories and the maxima start again. */
void tui_model_changed(tui_model *m);
/* The current vehicle's constant loads at the chosen axle load. */
void tui_model_loaded_vehicle(const tui_model *m, rw_loads *out);
/* The uniform beam of the nominal track of d. */
rw_beam tui_model_nominal_beam(const rw_track_def *d);

/* model_history.c */
/* One sample of w under the chosen wheel, into the ring (every
 * TUI_SAMPLE_DT of simulated time at most). */
void tui_model_record_time(tui_model *m);
/* The curve of the current inputs, made when they are new; the oldest one
 * gives way when all are in use. */
tui_series *tui_model_series(tui_model *m);
/* More points of the exact curve of s: at least one, then until the clock
 * passes deadline (s, from now_fn). */
void tui_model_series_exact(tui_model *m, tui_series *s, double deadline, double (*now_fn)(void));

/* model_vehicle.c */
/* The irregularities' starting values (all off). */
void tui_coupled_defaults(tui_model *m);
/* The foundation's law of the inputs into d (hardening's k0 from its moduli). */
void tui_model_law(const tui_model *m, rw_track_def *d);
/* Asks for the current inputs of the coupled vehicle (m->coupled, irr,
 * vehicle, axle load) to be put on the solver at the next commit. */
void tui_coupled_request(tui_model *m);
/* After each batch of steps: the wheels' states and their maxima. */
void tui_coupled_read(tui_model *m);
/* Once a frame: the vehicle's bounce and pitch, the modes. */
void tui_coupled_observe(tui_model *m);

#endif
