/* railwave app: the scenario's checks of the track's structure (layers,
 * sleepers, rail model) against the options given with it. */
#include "config/scenario.h"

#include "railwave/units.h"

#include <stdio.h>

/* "--track 'FILE'" when the option named the track, else "track 'NAME'". */
static const char *scenario_track_what(const phys_opts *o, const scenario *s, char *buf, size_t cap)
{
	snprintf(buf, cap, "%strack '%s'", o->track ? "--" : "", s->track_name);
	return buf;
}

static int scenario_check_sleepers(const phys_opts *o, const scenario *s, diag *d)
{
	const rw_track_def *t = &s->track;
	if (!o->has_sleepers)
		return EXIT_OK;
	if (!t->layers.enabled)
		return diag_usage(d,
		                  "--sleepers %s: track '%s' has no rail seats to place, only the "
		                  "Winkler layer (give a layered track: [pad], [sleeper] and "
		                  "[ballast] in its file, or --track concrete)",
		                  track_sleepers_name(o->sleepers), s->track_name);
	if (o->sleepers == RW_SLEEPERS_DISCRETE && t->pasternak > 0.0)
		return diag_usage(d,
		                  "--sleepers discrete with [pasternak] shear_MN (line %d of track "
		                  "'%s'): a shear layer needs a continuous support (smeared "
		                  "sleepers or the Winkler layer)",
		                  s->track_lines.pasternak, s->track_name);
	return EXIT_OK;
}

/* A layer's loss factor, a hysteretic stiffness k (1 + i eta), has no
 * meaning in the time domain nor in the moving frame's steady state. */
static int scenario_check_viscous(const phys_opts *o, const scenario *s, diag *d)
{
	const rw_layers *l = &s->track.layers;
	if (!l->enabled)
		return EXIT_OK;
	const rw_layer *layer[3] = {&l->pad, &l->ballast, &l->subgrade};
	for (int i = 0; i < 3; i++) {
		if (!(layer[i]->loss_factor > 0.0))
			continue;
		char what[96];
		return diag_usage(d,
		                  "%s: line %d: loss_factor in [%s]: works in the frequency domain "
		                  "only (railwave receptance); give damping_kNs_per_m",
		                  scenario_track_what(o, s, what, sizeof what),
		                  s->track_lines.loss[i], TRACK_LOSS_SECTIONS[i]);
	}
	return EXIT_OK;
}

int scenario_check_structure(const phys_opts *o, const scenario *s, bool frequency_domain, diag *d)
{
	const rw_track_def *t = &s->track;
	int rc = scenario_check_sleepers(o, s, d);
	if (rc)
		return rc;
	if (o->has_damping && t->layers.enabled)
		return diag_usage(d,
		                  "--damping %g with track '%s' (pads, sleepers and ballast): the "
		                  "layers' damping acts: give damping_kNs_per_m in [pad] and "
		                  "[ballast]",
		                  o->damping, s->track_name);
	if (t->layers.enabled && t->layers.sleepers == RW_SLEEPERS_DISCRETE && o->has_element &&
	    o->element > t->sleeper_spacing)
		return diag_usage(d,
		                  "--element %g with discrete sleepers every %g m: an element "
		                  "longer than a bay cannot hold every sleeper (expected m, "
		                  "greater than 0 up to %g)",
		                  o->element, t->sleeper_spacing, t->sleeper_spacing);
	return frequency_domain ? EXIT_OK : scenario_check_viscous(o, s, d);
}

int scenario_check_pads(const scenario *s, double modulus, const char *what, diag *d)
{
	const rw_layers *l = &s->track.layers;
	const double spacing = s->track.sleeper_spacing;
	if (!l->enabled || modulus * spacing < l->pad.stiffness)
		return EXIT_OK;
	return diag_usage(d,
	                  "%s: static modulus %g MPa, %g MN/m a rail seat at %g m spacing, more "
	                  "than pads of %g MN/m can give (stiffness_MN_per_m in [pad], line %d of "
	                  "track '%s'; expected a modulus below %.4g MPa, or stiffer pads)",
	                  what, rw_pa_to_mpa(modulus), track_n_to_mn(modulus * spacing), spacing,
	                  track_n_to_mn(l->pad.stiffness), s->track_lines.pad, s->track_name,
	                  rw_pa_to_mpa(l->pad.stiffness / spacing));
}

int scenario_check_modulus(const phys_opts *o, const scenario *s, diag *d)
{
	const rw_track_def *t = &s->track;
	if (!t->layers.enabled)
		return EXIT_OK;
	/* what set the modulus (the layers' own is below what the pads give:
	 * they are in series with the ballast) */
	char what[160] = "";
	if (o->has_modulus)
		snprintf(what, sizeof what, "--modulus %g", o->modulus);
	else if (o->season)
		snprintf(what, sizeof what, "--season %s", o->season);
	else if (s->track_lines.modulus)
		snprintf(what, sizeof what, "track '%s': line %d", s->track_name,
		         s->track_lines.modulus);
	int rc = what[0] ? scenario_check_pads(s, t->modulus, what, d) : EXIT_OK;
	if (rc)
		return rc;
	snprintf(what, sizeof what,
	         "track '%s': its largest modulus (segments, joints or a random field)",
	         s->track_name);
	return scenario_check_pads(s, scenario_max_modulus(t), what, d);
}

bool scenario_layers_damped(const rw_track_def *t)
{
	const rw_layers *l = &t->layers;
	if (!l->enabled)
		return false;
	const rw_layer *layer[3] = {&l->pad, &l->ballast, &l->subgrade};
	for (int i = 0; i < 3; i++)
		if (layer[i]->damping > 0.0 || layer[i]->loss_factor > 0.0)
			return true;
	return false;
}
