/* railwave app: the model options. */
#include "config/model_options.h"

#include "cli/numbers.h"

#include <string.h>
#include <strings.h>

/* The support's stiffness at no load is a fraction of a loaded track's
 * 10-200 MPa; it reaches the modulus within a few millimetres; the dry
 * friction of ballast is a few kN per metre at most. */
static const num_spec NUM_SUPPORT_K0 = {"MPa", 0.0, 1000.0, true};
static const num_spec NUM_SUPPORT_W0 = {"mm", 0.0, 50.0, true};
static const num_spec NUM_SUPPORT_FRICTION = {"kN/m", 0.0, 100.0, false};

static const char *const MODEL_NAMES[] = {"loads", "vehicle"};
static const char *const CONTACT_NAMES[] = {"hertz", "linear"};
static const char *const LAW_NAMES[] = {"linear", "tensionless", "hardening"};

void model_opts_init(model_opts *o)
{
	memset(o, 0, sizeof *o);
	o->model = MODEL_LOADS;
	o->contact = RW_CONTACT_HERTZ;
	o->law = RW_SUPPORT_LINEAR;
}

static int pick(const char *what, const char *arg, const char *const *names, int count, int *out,
                const char *expected, diag *d)
{
	for (int i = 0; i < count; i++)
		if (strcasecmp(arg, names[i]) == 0) {
			*out = i;
			return EXIT_OK;
		}
	return diag_usage(d, "%s '%s': unknown value (expected %s)", what, arg, expected);
}

static int model_store(void *target, const opt_spec *s, const char *arg, const opt_words *w,
                       diag *d)
{
	(void)s;
	(void)w;
	model_opts *o = target;
	int v = 0;
	o->has_model = true;
	int rc = pick("--model", arg, MODEL_NAMES, 2, &v, "loads or vehicle", d);
	o->model = (scenario_model)v;
	return rc;
}

static int contact_store(void *target, const opt_spec *s, const char *arg, const opt_words *w,
                         diag *d)
{
	(void)s;
	(void)w;
	model_opts *o = target;
	int v = 0;
	o->has_contact = true;
	int rc = pick("--contact", arg, CONTACT_NAMES, 2, &v, "hertz or linear", d);
	o->contact = (rw_contact_law)v;
	return rc;
}

static int law_store(void *target, const opt_spec *s, const char *arg, const opt_words *w, diag *d)
{
	(void)s;
	(void)w;
	model_opts *o = target;
	int v = 0;
	o->has_law = true;
	int rc = pick("--support", arg, LAW_NAMES, 3, &v, "linear, tensionless or hardening", d);
	o->law = (rw_support_law)v;
	return rc;
}

const opt_spec MODEL_OPTIONS[] = {
    OPT_CUSTOM("model", model_store),
    OPT_CUSTOM("contact", contact_store),
    OPT_CUSTOM("support", law_store),
    OPT_NUMBER("support-k0", model_opts, k0_mpa, has_k0, &NUM_SUPPORT_K0),
    OPT_NUMBER("support-w0", model_opts, w0_mm, has_w0, &NUM_SUPPORT_W0),
    OPT_NUMBER("support-friction", model_opts, friction_kn_per_m, has_friction,
               &NUM_SUPPORT_FRICTION),
    OPT_END,
};

void model_help(FILE *f)
{
	fputs("The model:\n"
	      "  --model loads|vehicle  loads (default): constant wheel loads; vehicle: the\n"
	      "                         vehicle file's masses and springs (body bounce and\n"
	      "                         pitch, bogies, wheelsets) coupled to the rail through\n"
	      "                         the wheel-rail contact, starting at rest in static\n"
	      "                         equilibrium; needs a vehicle with [body], [bogie],\n"
	      "                         [wheelset], [primary] and [secondary] (presets A, C,\n"
	      "                         D, quarter)\n"
	      "  --contact hertz|linear with --model vehicle: Hertz F = C_H d^1.5 (default;\n"
	      "                         the wheel may leave the rail) or its tangent at the\n"
	      "                         static load (never separates)\n"
	      "  --support linear|tensionless|hardening\n"
	      "                         the foundation's law, for either model: linear\n"
	      "                         (default); tensionless: no reaction where the\n"
	      "                         sleepers lift off (once the rail rises above its sag\n"
	      "                         under the track's own weight); hardening: a tangent\n"
	      "                         modulus rising smoothly from --support-k0 MPA at no\n"
	      "                         load to the track's modulus from --support-w0 MM on\n"
	      "  --support-k0 MPA       hardening: the modulus at no load (below the track's)\n"
	      "  --support-w0 MM        hardening: the deflection where it reaches the modulus\n"
	      "  --support-friction KN_PER_M\n"
	      "                         a dry friction of the support per metre of rail,\n"
	      "                         independent of the load (smoothed over 5 mm/s)\n",
	      f);
	irregularity_help(f);
}

const char *model_coupled_option(const model_opts *o, const irregularity_opts *i)
{
	if (o->has_contact)
		return "--contact";
	if (i->harmonic_count > 0)
		return "--wheel-harmonics";
	if (i->wheel_flat)
		return "--wheel-flat";
	if (i->rail_harmonic)
		return "--rail-harmonic";
	if (i->joint_dip)
		return "--joint-dip";
	if (i->track_class)
		return "--track-class";
	if (i->seed_text)
		return "--seed";
	if (i->profile)
		return "--irregularity";
	return NULL;
}

const char *model_name(scenario_model m) { return MODEL_NAMES[m]; }
const char *model_contact_name(rw_contact_law c) { return CONTACT_NAMES[c]; }
const char *model_law_name(rw_support_law law) { return LAW_NAMES[law]; }
