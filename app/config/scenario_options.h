/* railwave app: the scenario's options, one set for every command.
 *
 * The physical options (track, rail, foundation, vehicle, speed, the FE
 * discretisation), those of a track whose support varies, the model's and
 * the irregularities', as the user gave them (user units; NULL / false:
 * not given). Each is a table of rows (cli/options.h) that a command takes
 * whole or in part beside its own; scenario_build (config/scenario.h)
 * turns the set into SI inputs for the core.
 */
#ifndef RAILWAVE_APP_SCENARIO_OPTIONS_H
#define RAILWAVE_APP_SCENARIO_OPTIONS_H

#include "cli/diag.h"
#include "cli/options.h"
#include "config/irregularity.h"
#include "config/model_options.h"
#include "railwave/railwave.h"

#include <stdbool.h>
#include <stdio.h>

/* What the physical options default to. */
#define SCENARIO_DEFAULT_VEHICLE   "A"
#define SCENARIO_DEFAULT_SPEED_KMH 100.0

typedef struct phys_opts {
	const char *track;   /* preset name or file */
	const char *rail;    /* R65 | UIC60 */
	const char *season;  /* summer | winter */
	const char *vehicle; /* A | C | D | single | file */
	const char *loads;   /* "OFFSET:KN,..." */
	bool has_ei, has_rail_mass, has_w_foot, has_w_head, has_added_mass, has_modulus,
	    has_damping;
	bool has_sleeper, has_axle_load, has_speed, has_element, has_dt;
	bool has_rail_model, has_sleepers;
	rw_rail_model rail_model; /* --rail-model */
	rw_sleepers sleepers;     /* --sleepers (a layered track's) */
	double ei;         /* MN m^2 */
	double rail_mass;  /* kg/m */
	double w_foot;     /* cm^3 */
	double w_head;     /* cm^3 */
	double added_mass; /* kg/m */
	double modulus;    /* MPa */
	double damping;    /* kN s/m^2 */
	double sleeper;    /* m */
	double axle_load;  /* kN */
	double speed;      /* km/h */
	double element;    /* m */
	double dt;         /* s */
} phys_opts;

/* A track whose support varies (run, render; sweep takes --joints and
 * --random-stiffness): on top of the resolved track. */
typedef struct variation_opts {
	const char *modulus_profile; /* "X:MPA,X:MPA,..." */
	bool has_joints;
	double joint_spacing; /* m */
	const char *random;   /* "LO:HI:CORR_M:SEED" (MPa, MPa, m, integer) */
} variation_opts;

/* The whole set. */
typedef struct scenario_opts {
	phys_opts phys;
	variation_opts var;
	model_opts model;
	irregularity_opts irr;
	/* not an option: set by a command of the frequency domain (modes, and
	 * receptance to come), which takes a layer's loss factor; every other
	 * command solves in the time domain or for the moving steady state,
	 * which refuse it */
	bool frequency_domain;
} scenario_opts;

void phys_opts_init(phys_opts *o);
void scenario_opts_init(scenario_opts *o);

/* --track, --rail, --rail-model, --ei, ... --dt, in the order of
 * phys_help. */
extern const opt_spec PHYS_OPTIONS[];
/* --modulus-profile, --joints, --random-stiffness. */
extern const opt_spec VARIATION_OPTIONS[];
/* The help lines of the physical options. */
void phys_help(FILE *f);

/* The groups of the whole set into out (4): the physical, variation,
 * model and irregularity options. */
int scenario_opt_groups(scenario_opts *o, opt_group out[4]);

#endif
