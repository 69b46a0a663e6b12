/* railwave app: which model computes a figure, and the foundation's law.
 *
 * --model loads (the default: constant wheel loads, the behaviour before
 * the coupled model existed, byte for byte) or vehicle (the masses and
 * springs of the vehicle file on the rail, through Hertz or linear
 * contact, excited by the irregularities of config/irregularity.h). The
 * foundation's law (--support linear|tensionless|hardening, its k0, w0
 * and dry friction) applies to both models. The rows of MODEL_OPTIONS
 * store into a model_opts; the scenario (config/scenario.h) checks the
 * combination and turns it into SI.
 */
#ifndef RAILWAVE_APP_CONFIG_MODEL_OPTIONS_H
#define RAILWAVE_APP_CONFIG_MODEL_OPTIONS_H

#include "cli/diag.h"
#include "cli/options.h"
#include "config/irregularity.h"
#include "railwave/railwave.h"

#include <stdbool.h>
#include <stdio.h>

typedef enum scenario_model { MODEL_LOADS, MODEL_VEHICLE } scenario_model;

/* The options as given, in the user's units; has_*: given. */
typedef struct model_opts {
	bool has_model, has_contact, has_law, has_k0, has_w0, has_friction;
	scenario_model model;
	rw_contact_law contact;
	rw_support_law law; /* --support: the foundation's law */
	double k0_mpa, w0_mm, friction_kn_per_m;
} model_opts;

void model_opts_init(model_opts *o);
/* --model, --contact, --support, --support-k0, --support-w0,
 * --support-friction. */
extern const opt_spec MODEL_OPTIONS[];
/* The help lines of them and of the irregularities. */
void model_help(FILE *f);

/* The first option given that only the coupled model takes (for a refusal
 * without --model vehicle), or NULL. */
const char *model_coupled_option(const model_opts *o, const irregularity_opts *irr);

/* "loads" | "vehicle", "hertz" | "linear", "linear" | "tensionless" |
 * "hardening" */
const char *model_name(scenario_model m);
const char *model_contact_name(rw_contact_law c);
const char *model_law_name(rw_support_law law);

#endif
