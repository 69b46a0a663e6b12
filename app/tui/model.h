/* railwave explorer: the model, the physics the screen shows and nothing of
 * how it is drawn or of the user interface's state (tui/ui.h): the inputs
 * the keys change, the live solver the scenario layer builds from them,
 * what is read off it, the exact steady state as a reference, and the
 * second view's histories. Buffers are fixed-size members, so the frame
 * loop allocates nothing.
 */
#ifndef RAILWAVE_APP_TUI_MODEL_H
#define RAILWAVE_APP_TUI_MODEL_H

#include "cli/diag.h"
#include "railwave/limits.h"
#include "railwave/railwave.h"
#include "config/scenario.h"
#include "config/vehicle_ini.h"

#include <stdbool.h>

/* The documented steps and ranges of the inputs (user units). */
#define TUI_AXLE_LOAD_MIN_KN (RW_AXLE_LOAD_TYPICAL_MIN / 1e3) /* railwave/limits.h, kN */
#define TUI_AXLE_LOAD_MAX_KN (RW_AXLE_LOAD_TYPICAL_MAX / 1e3)
#define TUI_AXLE_LOAD_STEP   5.0 /* kN per a/A */
#define TUI_SPEED_MAX_RATIO  1.5 /* top speed / critical speed */
#define TUI_CUSTOM_MIN_MPA   2.0 /* custom season: modulus range */
#define TUI_CUSTOM_MAX_MPA   300.0
#define TUI_SUMMER_STEP_MPA  2.0 /* [ ] steps of the modulus inside a season */
#define TUI_WINTER_STEP_MPA  1.0
/* The damping values d steps through, kN s/m^2, and the wheel harmonic's
 * amplitudes u/U steps through, mm (the help lists them). */
#define TUI_DAMPING_STEPS   6
#define TUI_AMPLITUDE_STEPS 8
extern const double tui_damping_steps_kns[TUI_DAMPING_STEPS];
extern const double tui_amplitude_steps_mm[TUI_AMPLITUDE_STEPS];
#define TUI_JOINT_SPACING    25.0 /* m: a standard R65 rail length */
#define TUI_RANDOM_SPREAD    0.4  /* random k within (1 -/+ 0.4) x modulus */
#define TUI_RANDOM_CORR      3.0  /* m, correlation length of random k */
#define TUI_ACCEL_DEFAULT    2.0  /* m/s^2: a lively ramp (a train: about 0.5) */
#define TUI_WINDOW_MARGIN    1.25 /* window sized for 1.25 x the target speed, */
#define TUI_WINDOW_MIN_EXTRA 50.0 /* and at least this many km/h above it */

#define TUI_MAX_VEHICLES 6
#define TUI_SERIES       4    /* max-deflection curves kept in the second view */
#define TUI_SPEED_BINS   400  /* per curve, over 0 to 1.5 v_cr */
#define TUI_TIME_SAMPLES 4096 /* ring of w under the chosen wheel */
#define TUI_TIME_SPAN    4.0  /* s of simulated time shown */
#define TUI_SAMPLE_DT    2e-3 /* s of simulated time between samples */
#define TUI_CHUNK_MAX    256  /* steps between two looks at the clock, at most */
#define TUI_SETTLE_S     1.0  /* s after a change before the speed curve records */

/* The coupled vehicle's inputs (tui/model_vehicle.c): steps and ranges, user
 * units; the bounds are the command line's, railwave/limits.h. */
#define TUI_HARMONIC_MAX_ORDER RW_HARMONIC_ORDER_MAX
#define TUI_FLAT_MIN_MM        10.0 /* a flat's length: 10 mm steps up to */
#define TUI_FLAT_MAX_MM        (RW_FLAT_LENGTH_MAX * 1e3)
#define TUI_FLAT_STEP_MM       10.0
#define TUI_FLAT_DEFAULT_MM    60.0 /* a flat that lifts the wheel at 100 km/h */
#define TUI_DIP_MAX_MRAD       (RW_JOINT_DIP_MAX * 1e3)
#define TUI_HARDEN_K0_SHARE    (1.0 / 3.0) /* hardening: k0 of the track's lowest k */
#define TUI_HARDEN_W0_MM       1.0         /* ... reaching the modulus from 1 mm */
#define TUI_FRA_SEED           1           /* the random profile's seed (the option's default) */
#define TUI_MODES_HARMONICS    10          /* wheel harmonics drawn in the resonance view */

typedef enum tui_season { TUI_SUMMER, TUI_WINTER, TUI_CUSTOM } tui_season;

/* What makes one curve of max deflection against speed: a change of any of
 * these starts (or returns to) another curve. */
typedef struct tui_config {
	int vehicle;
	double axle_load, modulus, damping; /* N, Pa, N s/m^2 */
	bool joints, random;
	bool coupled;
	int support;      /* rw_support_law */
	int order;        /* wheel harmonic's order; 0: none */
	double amplitude; /* mm */
	double flat;      /* mm; 0: none */
	double dip;       /* mrad; 0: none */
	int fra;          /* 0: none */
} tui_config;

typedef struct tui_series {
	bool used;
	tui_config config;
	char label[192];
	double vmax;                 /* m/s, right end of the bins: 1.5 v_cr */
	float fe[TUI_SPEED_BINS];    /* m, latest FE max deflection per bin; NAN: none */
	float exact[TUI_SPEED_BINS]; /* m, exact steady state; NAN: not yet */
	float force[TUI_SPEED_BINS]; /* N, coupled: the largest contact force seen; NAN: none */
	int exact_next;              /* next bin of the exact curve to compute */
	long stamp;                  /* last use, to replace the oldest */
} tui_series;

/* A model's answer to an input change, for the user: what it set, or why a
 * value stopped at an edge (warn). Empty: nothing to say. */
typedef struct tui_note {
	char text[200];
	bool warn;
} tui_note;

void tui_note_set(tui_note *n, bool warn, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Who watches the solver step (the recorder), so the model steps no
 * further than it wants at once and tells it after each batch. */
typedef struct tui_watch {
	long (*steps)(const void *ctx, const rw_fe *fe, long n); /* 1..n steps may run now */
	void (*stepped)(void *ctx, const rw_fe *fe);
	void *ctx;
} tui_watch;

/* The starting state, kept for `0`. */
typedef struct tui_start {
	scenario scn;
	double accel; /* m/s^2 */
} tui_start;

/* The irregularities the keys set (user units), kept while they are off
 * so that turning one on again restores its value. */
typedef struct tui_irregular {
	bool harmonic;       /* the paper's eq. 2, one harmonic on every wheel */
	int order;           /* k */
	double amplitude_mm; /* of the harmonic */
	bool flat;           /* on the leading wheel */
	double flat_mm;      /* its length */
	double dip_mrad;     /* joint dip's half angle; 0: none */
	int fra;             /* FRA class 1..6 of a random profile; 0: none */
} tui_irregular;

/* The resonance view's data for the current vehicle and track: its modes on
 * rigid track and P2, recomputed when what they depend on changes. */
typedef struct tui_modes {
	bool ok; /* false: the vehicle has no masses (why says so) */
	char why[160];
	double key[3]; /* vehicle, axle load, modulus they are for */
	int count;
	rw_mode mode[RW_MAX_VEHICLE_DOFS];
	double p2;     /* Hz, the leading wheelset's */
	double radius; /* m, the wheel's */
} tui_modes;

/* What the coupled vehicle runs with: the keys' requests are applied once
 * a frame (tui_model_commit), so a burst of them rebuilds once, and a
 * refusal puts the inputs back to this. */
typedef struct tui_applied {
	bool coupled;
	tui_irregular irr;
	int vehicle;
	double axle_load; /* N */
} tui_applied;

typedef struct tui_model {
	tui_start start;
	/* inputs */
	vehicle_desc vehicles[TUI_MAX_VEHICLES];
	char vehicle_names[TUI_MAX_VEHICLES][32];
	int vehicle_count, vehicle;
	double axle_load; /* N */
	tui_season season;
	rw_track_def base_track; /* the scenario's track, before toggles */
	rw_track_def track_def;  /* what runs now */
	bool joints, random;
	double target; /* m/s */
	double accel;  /* m/s^2 */
	bool coupled;  /* the vehicle's masses on the rail; else constant loads */
	rw_support_law support;
	tui_irregular irr;
	rw_vehicle_def vdef; /* coupled: the current vehicle's masses at axle_load */
	bool pending;        /* the keys asked the coupled vehicle for a change */
	tui_applied applied;
	/* solver */
	rw_track track;
	rw_loads veh; /* the vehicle with the current loads */
	rw_fe *fe;
	/* readings */
	rw_metrics metrics;
	bool metrics_ok;
	rw_beam local;    /* uniform beam under the leading wheel */
	rw_steady steady; /* exact steady state on it at the current speed */
	bool steady_ok;
	rw_metrics steady_metrics;
	double steady_key[3]; /* speed, modulus, damping the steady state is for */
	/* the coupled vehicle's readings (constant loads: the loads, and 0) */
	rw_wheel_state wstate[RW_MAX_WHEELS];
	double force_max[RW_MAX_WHEELS]; /* N, since the last change */
	double dyn_now, dyn_max;         /* max force / static load: now, since the change */
	double force_peak;               /* N, largest force since the last observe */
	bool lost_since[RW_MAX_WHEELS];  /* the wheel left the rail since the last change */
	int dof_count;
	rw_dof dof[RW_MAX_VEHICLE_DOFS];
	double dof_z[RW_MAX_VEHICLE_DOFS]; /* m, rad */
	tui_modes modes;
	/* running */
	double last_sample; /* simulated time of the last history sample */
	double changed_at;  /* simulated time of the last change but speed */
	/* second view */
	tui_series series[TUI_SERIES];
	int series_now;
	long stamp;
	int wheel;                      /* chosen wheel for w(t) */
	float samp_t[TUI_TIME_SAMPLES]; /* s */
	float samp_w[TUI_TIME_SAMPLES]; /* m */
	float samp_f[TUI_TIME_SAMPLES]; /* N, the wheel's contact force */
	float samp_r[TUI_TIME_SAMPLES]; /* m, rail + wheel irregularity under it */
	int time_head, time_count;
} tui_model;

/* Builds the model from a resolved scenario; a vehicle that is not a
 * preset (a file, --loads) joins the cycle of `b`. accel in m/s^2. On
 * failure fills d (before the screen opens) and returns the
 * exit status. */
int tui_model_init(tui_model *m, const scenario *scn, double accel, diag *d);
void tui_model_free(tui_model *m);

/* Input changes. Each returns true when it changed something and may say
 * so in note; at an edge the note says why the value stopped. A solver
 * failure while rebuilding is told in the note and the previous state
 * kept. */
bool tui_model_speed_step(tui_model *m, double kmh, tui_note *note);
bool tui_model_season_next(tui_model *m, tui_note *note);
bool tui_model_modulus_step(tui_model *m, int dir, tui_note *note);
bool tui_model_axle_step(tui_model *m, int dir, tui_note *note);
bool tui_model_vehicle_next(tui_model *m, tui_note *note);
bool tui_model_damping_next(tui_model *m, tui_note *note);
bool tui_model_joints_toggle(tui_model *m, tui_note *note);
bool tui_model_random_toggle(tui_model *m, tui_note *note);
bool tui_model_wheel_next(tui_model *m, int dir, tui_note *note);
bool tui_model_reset(tui_model *m, tui_note *note);

/* The coupled vehicle's keys (tui/model_vehicle.c). Each switches live: a
 * refusal from the core is told in the note and the previous model keeps
 * running. */
bool tui_model_coupled_toggle(tui_model *m, tui_note *note);
bool tui_model_harmonic_toggle(tui_model *m, tui_note *note);
bool tui_model_harmonic_order(tui_model *m, int dir, tui_note *note);
bool tui_model_harmonic_amplitude(tui_model *m, int dir, tui_note *note);
bool tui_model_flat_toggle(tui_model *m, tui_note *note);
bool tui_model_flat_length(tui_model *m, int dir, tui_note *note);
bool tui_model_dip_step(tui_model *m, int dir, tui_note *note);
bool tui_model_fra_step(tui_model *m, int dir, tui_note *note);
bool tui_model_support_next(tui_model *m, tui_note *note);
/* Applies what the keys asked of the coupled vehicle since the last call,
 * once (call it every frame before stepping); returns true when it changed
 * something. A refusal is told in note and puts the inputs back. */
bool tui_model_commit(tui_model *m, tui_note *note);
/* "constant loads" or "coupled vehicle (Hertz contact)": what runs. */
const char *tui_model_name(const tui_model *m);

/* Takes up to `want` solver steps, stopping once the clock passes deadline
 * (s, from now_fn; *capped then); watch (may be NULL) sees every batch.
 * Returns the steps taken, or -1 after a solver failure (the note says
 * so). How many are wanted is the user interface's clock's business
 * (tui/ui.h). */
long tui_model_advance(tui_model *m, long want, double deadline, double (*now_fn)(void),
                       const tui_watch *watch, bool *capped, tui_note *note);
/* Reads the metrics and the steady reference off the solver, records the
 * history and computes more of the exact curve until deadline (s, from
 * now_fn). */
void tui_model_observe(tui_model *m, double deadline, double (*now_fn)(void));

/* Derived values for the screen. */
double tui_model_vcr(const tui_model *m);  /* m/s, nominal track */
double tui_model_vmax(const tui_model *m); /* m/s, top of the speed range */
const char *tui_season_name(tui_season s);
/* Modulus range of the current season, Pa. */
void tui_model_modulus_range(const tui_model *m, double *lo, double *hi);

#endif
