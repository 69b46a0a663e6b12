/* railwave app: a scenario, everything a computation needs, in SI.
 *
 * scenario_build turns one set of options (config/scenario_options.h) and
 * the files they name into a track, a vehicle, a speed, the model and its
 * irregularities, for every command and the explorer; the scenario owns
 * what it holds (the measured profile its irregularities point into, the
 * coupled vehicle built from the masses) until scenario_free. Precedence,
 * from weakest to strongest: the core's defaults, the track file or
 * preset, the rail preset, then the single options (--ei, --rail-mass,
 * --season/--modulus, --damping, ...). A time-domain run of a scenario is
 * opened by config/scenario_run.h.
 */
#ifndef RAILWAVE_APP_SCENARIO_H
#define RAILWAVE_APP_SCENARIO_H

#include "cli/diag.h"
#include "config/model_options.h"
#include "config/rail_profile.h"
#include "config/scenario_options.h"
#include "config/track_structure.h"
#include "config/vehicle_ini.h"
#include "railwave/railwave.h"

#include <stdbool.h>

typedef enum scenario_method { METHOD_EXACT, METHOD_FE } scenario_method;

typedef struct scenario {
	rw_track_def track;
	char track_name[64]; /* preset name or file */
	char season[16];     /* "summer", "winter" or "custom" */
	track_lines track_lines; /* where the track file gave what a refusal names */
	vehicle_desc vehicle;
	char vehicle_spec[64]; /* the preset name or file the vehicle came from, or "loads" */
	double speed;          /* m/s */
	double element;        /* m; 0: the core's automatic choice */
	double dt;             /* s; 0: automatic */
	/* the model (MODEL_LOADS unless --model vehicle) */
	scenario_model model;
	rw_vehicle_def vehicle_def; /* MODEL_VEHICLE: the masses (body scaled by --axle-load) */
	rw_vehicle *coupled;        /* MODEL_VEHICLE: built from them once (static loads, modes) */
	rw_coupling_def coupling;   /* MODEL_VEHICLE: contact, irregularities */
	rail_profile profile;       /* the measured profile coupling points into */
	const char *profile_file;   /* --irregularity FILE, for messages; NULL: none */
} scenario;

/* The scenario of the options: resolved, the track varied, the model and
 * the irregularities applied. Returns 0, EXIT_USAGE with d holding one
 * line naming the offending option and value, or EXIT_RUNTIME. s is
 * always initialised: free it with scenario_free, also after a failure. */
int scenario_build(const scenario_opts *o, scenario *s, diag *d);
void scenario_free(scenario *s);

/* The physical options alone (the explorer): scenario_build's first step,
 * for the time domain (a layer's loss factor refused). s holds nothing to
 * free. */
int scenario_resolve(const phys_opts *o, scenario *s, diag *d);
/* Each value of the physical options applied, without what only their
 * combination refuses (--sleepers on the Winkler layer, --damping on a
 * layered track, ...): a scenario file's values checked one by one. */
int scenario_resolve_values(const phys_opts *o, scenario *s, diag *d);

/* What only a combination of the physical options and the track refuses,
 * each naming the option and the file's key and line: --sleepers on the
 * Winkler layer, --damping on a layered track, --sleepers discrete under a
 * shear layer, an --element longer than a bay of discrete sleepers; and,
 * unless frequency_domain, a layer's loss factor (the time domain and the
 * moving steady state need viscous damping). */
int scenario_check_structure(const phys_opts *o, const scenario *s, bool frequency_domain, diag *d);
/* A layered track's pads against every modulus the track reaches (the
 * option's or file's that set it, then the segments', joints' and random
 * field's): scenario_check_pads for each. */
int scenario_check_modulus(const phys_opts *o, const scenario *s, diag *d);

/* A layered track's pads against a static modulus (Pa) the track is to
 * have: refused (exit 2) when a rail seat's static stiffness, modulus
 * times the spacing, is not below the pads', naming what (the option or
 * item that asks for the modulus) and the pads' key and line. */
int scenario_check_pads(const scenario *s, double modulus, const char *what, diag *d);
/* True when t is a layered track with some damping in its layers (viscous
 * or hysteretic): its Winkler damping is 0 and does not act. */
bool scenario_layers_damped(const rw_track_def *t);

/* Loads a vehicle for --vehicle/--vehicles (what names the option) and
 * applies --axle-load when has_axle_load. */
int scenario_load_vehicle(const char *what, const char *spec, bool has_axle_load,
                          double axle_load_kn, vehicle_desc *out, diag *d);

/* Why a vehicle's masses cannot be had at an axle load (N; 0: its own). */
typedef enum scenario_masses {
	MASSES_OK,
	MASSES_NONE,  /* no [formula], or explicit --loads (vehicle_masses_missing says why) */
	MASSES_LIGHT, /* the bogies and wheelsets alone weigh more than the axle load */
} scenario_masses;
/* v's masses into out, the body scaled to axle_load; *bare (may be NULL):
 * the axle load of the bogies and wheelsets alone, N. */
scenario_masses scenario_vehicle_masses(const vehicle_desc *v, double axle_load,
                                        rw_vehicle_def *out, double *bare);
/* The command line's refusal of a scenario_masses for what needs them:
 * the coupled model (--model vehicle) or `railwave modes`. */
typedef enum scenario_masses_for { MASSES_FOR_COUPLING, MASSES_FOR_MODES } scenario_masses_for;
int scenario_masses_error(scenario_masses m, scenario_masses_for purpose, const char *spec,
                          const vehicle_desc *v, double axle_load_kn, double bare, diag *d);
/* The model of the masses, built (its owner destroys it): refused as bad
 * input naming --vehicle spec, or out of memory. */
int scenario_build_vehicle(const char *spec, const rw_vehicle_def *def, rw_vehicle **out, diag *d);

/* The coupled model's vehicle of v (loaded from spec), for --model vehicle
 * and each vehicle of sweep --vehicles: refused with what is missing,
 * --axle-load applied as a scaled body mass, built once into *built (its
 * owner destroys it), v's loads set to the masses' own on rigid track, a
 * wheel flat checked against it. */
int scenario_couple_vehicle(const char *spec, const scenario_opts *o, vehicle_desc *v,
                            rw_vehicle_def *out, rw_vehicle **built, diag *d);

/* The smallest modulus anywhere on the track, Pa: hardening starts below
 * it (--support-k0; the explorer's share of it). */
double scenario_min_modulus(const rw_track_def *t);
/* The largest, likewise (a layered track's pads must allow it). */
double scenario_max_modulus(const rw_track_def *t);

/* "exact" | "fe" */
int scenario_parse_method(const char *what, const char *arg, scenario_method *out, diag *d);
const char *scenario_method_name(scenario_method m);

#endif
