/* railwave app: the scenario's option tables. */
#include "config/scenario_options.h"

#include "cli/numbers.h"
#include "config/track_structure.h"
#include "railwave/limits.h"

#include <string.h>

void phys_opts_init(phys_opts *o) { memset(o, 0, sizeof *o); }

void scenario_opts_init(scenario_opts *o)
{
	memset(o, 0, sizeof *o);
	model_opts_init(&o->model);
	irregularity_opts_init(&o->irr);
}

static int rail_model_store(void *target, const opt_spec *s, const char *arg, const opt_words *w,
                            diag *d)
{
	(void)s;
	(void)w;
	phys_opts *o = target;
	if (!track_rail_model_find(arg, &o->rail_model))
		return diag_usage(d, "--rail-model '%s': unknown rail model (expected %s or %s)",
		                  arg, track_rail_model_name(RW_RAIL_EULER_BERNOULLI),
		                  track_rail_model_name(RW_RAIL_TIMOSHENKO));
	o->has_rail_model = true;
	return EXIT_OK;
}

static int sleepers_store(void *target, const opt_spec *s, const char *arg, const opt_words *w,
                          diag *d)
{
	(void)s;
	(void)w;
	phys_opts *o = target;
	if (!track_sleepers_find(arg, &o->sleepers))
		return diag_usage(d, "--sleepers '%s': unknown placing (expected %s or %s)", arg,
		                  track_sleepers_name(RW_SLEEPERS_SMEARED),
		                  track_sleepers_name(RW_SLEEPERS_DISCRETE));
	o->has_sleepers = true;
	return EXIT_OK;
}

/* The order of phys_help. */
const opt_spec PHYS_OPTIONS[] = {
    OPT_TEXT("track", phys_opts, track, "a track preset or an INI file"),
    OPT_TEXT("rail", phys_opts, rail, "R65 or UIC60"),
    OPT_CUSTOM("rail-model", rail_model_store),
    OPT_NUMBER("ei", phys_opts, ei, has_ei, &NUM_EI),
    OPT_NUMBER("rail-mass", phys_opts, rail_mass, has_rail_mass, &NUM_RAIL_MASS),
    OPT_NUMBER("w-foot", phys_opts, w_foot, has_w_foot, &NUM_SECTION_MODULUS),
    OPT_NUMBER("w-head", phys_opts, w_head, has_w_head, &NUM_SECTION_MODULUS),
    OPT_NUMBER("added-mass", phys_opts, added_mass, has_added_mass, &NUM_ADDED_MASS),
    OPT_TEXT("season", phys_opts, season, "summer or winter"),
    OPT_NUMBER("modulus", phys_opts, modulus, has_modulus, &NUM_MODULUS),
    OPT_NUMBER("damping", phys_opts, damping, has_damping, &NUM_DAMPING),
    OPT_NUMBER("sleeper-spacing", phys_opts, sleeper, has_sleeper, &NUM_SLEEPER),
    OPT_CUSTOM("sleepers", sleepers_store),
    OPT_TEXT("vehicle", phys_opts, vehicle, "a vehicle preset or an INI file"),
    OPT_NUMBER("axle-load", phys_opts, axle_load, has_axle_load, &NUM_AXLE_LOAD),
    OPT_TEXT("loads", phys_opts, loads, "OFFSET_M:LOAD_KN,..."),
    OPT_NUMBER("speed", phys_opts, speed, has_speed, &NUM_SPEED),
    OPT_NUMBER("element", phys_opts, element, has_element, &NUM_ELEMENT),
    OPT_NUMBER("dt", phys_opts, dt, has_dt, &NUM_DT),
    OPT_END,
};

const opt_spec VARIATION_OPTIONS[] = {
    OPT_TEXT("modulus-profile", variation_opts, modulus_profile, NULL),
    OPT_NUMBER("joints", variation_opts, joint_spacing, has_joints, &NUM_JOINT_SPACING),
    OPT_TEXT("random-stiffness", variation_opts, random, NULL),
    OPT_END,
};

int scenario_opt_groups(scenario_opts *o, opt_group out[4])
{
	out[0] = (opt_group){PHYS_OPTIONS, &o->phys, NULL};
	out[1] = (opt_group){VARIATION_OPTIONS, &o->var, NULL};
	out[2] = (opt_group){MODEL_OPTIONS, &o->model, NULL};
	out[3] = (opt_group){IRREGULARITY_OPTIONS, &o->irr, NULL};
	return 4;
}

void phys_help(FILE *f)
{
	fputs("Track and rail:\n"
	      "  --track NAME|FILE      track preset (default, soft, transition, jointed,\n"
	      "                         concrete, concrete-timoshenko, zhai) or an INI file;\n"
	      "                         default: default\n"
	      "  --rail R65|UIC60       rail preset; default: the track's (R65)\n"
	      "  --rail-model euler-bernoulli|timoshenko\n"
	      "                         the rail as a beam: bending only, or with shear and\n"
	      "                         rotary inertia (the track's [rail] shear_modulus_GPa,\n"
	      "                         default 81, shear_coefficient, default 0.4, and\n"
	      "                         area_cm2, default the rail's); default: the track's\n"
	      "                         (euler-bernoulli)\n"
	      "  --ei MN*m^2            rail bending stiffness (overrides the rail's)\n"
	      "  --rail-mass KG/M       rail mass per metre (overrides the rail's)\n"
	      "  --w-foot CM^3          section modulus to the foot edge (overrides the rail's)\n"
	      "  --w-head CM^3          section modulus to the head edge (overrides the rail's)\n"
	      "  --added-mass KG/M      participating track mass added to the rail's; default 0\n"
	      "  --season summer|winter foundation modulus of paper Table 1; alone it gives\n"
	      "                         the season's default (the lower end of its range)\n"
	      "  --modulus MPA          foundation modulus per rail; with --season it must lie\n"
	      "                         in the season's range, alone it is a custom value;\n"
	      "                         on a layered track (pads, sleepers, ballast) the\n"
	      "                         static modulus, default the layers' own, which a\n"
	      "                         season or a modulus sets by scaling the ballast\n"
	      "  --damping KN*S/M^2     viscous damping per metre of rail; default 30 (not on\n"
	      "                         a layered track: the layers' damping acts)\n"
	      "  --sleeper-spacing M    for the load on one rail seat; default 0.55\n"
	      "  --sleepers smeared|discrete\n"
	      "                         a layered track's rail seats spread over the sleeper\n"
	      "                         spacing, or one at each sleeper; default: the track's\n"
	      "                         (smeared)\n"
	      "Vehicle and speed:\n"
	      "  --vehicle A|C|D|single|FILE  vehicle preset or INI file; default A\n"
	      "  --axle-load KN         sets every axle of the vehicle to this load\n"
	      "  --loads \"OFFSET:KN,...\" explicit wheel loads on this rail instead of a vehicle\n"
	      "                         (offset in m from the leading wheel, negative behind)\n",
	      f);
	fprintf(f, "  --speed KM/H           vehicle speed, 0 to %g; default %g\n",
	        RW_SPEED_MAX * NUM_KMH_PER_MS, SCENARIO_DEFAULT_SPEED_KMH);
	fputs("Finite elements:\n"
	      "  --element M            element length; default: automatic (core)\n"
	      "  --dt S                 time step; default: automatic (core)\n",
	      f);
}
