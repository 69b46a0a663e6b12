/* railwave presets: the rails, seasons, tracks and vehicles with their numbers. */
#include "config/assets.h"
#include "cli/diag.h"
#include "commands/commands.h"
#include "cli/options.h"
#include "cli/output.h"
#include "commands/report.h"
#include "config/track_ini.h"
#include "railwave/units.h"
#include "config/vehicle_ini.h"

#include <stdlib.h>
#include <string.h>

static void presets_help(FILE *f)
{
	fputs("Usage: railwave presets\n"
	      "Lists the built-in rails, seasons, tracks and vehicles with their numbers.\n"
	      "The tracks and vehicles are the files of assets/, compiled in; copy one and\n"
	      "pass it with --track FILE or --vehicle FILE to change it.\n",
	      f);
}

static void presets_rails(textbuf *tb)
{
	textbuf_printf(tb, "Rails\n  %-8s %12s %12s %13s %13s\n", "name", "EI MN*m^2", "mass kg/m",
	               "W foot cm^3", "W head cm^3");
	for (int i = 0; i < rw_rail_preset_count(); i++) {
		const rw_rail *r = rw_rail_preset(i);
		textbuf_printf(tb, "  %-8s %12.4g %12.5g %13.4g %13.4g\n", r->name,
		               rw_nm2_to_mnm2(r->ei), r->mass, rw_m3_to_cm3(r->w_foot),
		               rw_m3_to_cm3(r->w_head));
	}
}

static void presets_seasons(textbuf *tb)
{
	textbuf_printf(tb,
	               "\nSeasons (foundation modulus per rail, paper Table 1)\n"
	               "  %-8s %16s %12s\n",
	               "name", "range MPa", "default MPa");
	for (int i = 0; i < rw_season_count(); i++) {
		const rw_season *s = rw_season_preset(i);
		char range[40];
		snprintf(range, sizeof range, "%g - %g", rw_pa_to_mpa(s->modulus_lo),
		         rw_pa_to_mpa(s->modulus_hi));
		textbuf_printf(tb, "  %-8s %16s %12g\n", s->name, range, rw_pa_to_mpa(s->modulus));
	}
}

/* A track's structure under its row: the Timoshenko rail's numbers, the
 * shear layer, the layers per rail seat as the file gives them. */
static void presets_structure(textbuf *tb, const rw_track_def *t)
{
	if (t->rail_model == RW_RAIL_TIMOSHENKO)
		textbuf_printf(
		    tb,
		    "      rail: Timoshenko, shear modulus %g GPa, shear coefficient %g, "
		    "area %g cm^2\n",
		    track_pa_to_gpa(t->shear_modulus), t->shear_coefficient,
		    track_m2_to_cm2(t->rail.area));
	if (t->pasternak > 0.0)
		textbuf_printf(tb, "      shear layer (Pasternak): %g MN\n",
		               track_n_to_mn(t->pasternak));
	const rw_layers *l = &t->layers;
	if (!l->enabled)
		return;
	textbuf_printf(tb,
	               "      layers per rail seat, %s: pad %g MN/m, %g kN*s/m; sleeper %g kg; "
	               "ballast %g MN/m, %g kN*s/m",
	               l->sleepers == RW_SLEEPERS_DISCRETE ? "at discrete sleepers" : "smeared",
	               track_n_to_mn(l->pad.stiffness), rw_ns_to_kns(l->pad.damping),
	               l->sleeper_mass, track_n_to_mn(l->ballast.stiffness),
	               rw_ns_to_kns(l->ballast.damping));
	if (l->ballast_mass > 0.0)
		textbuf_printf(tb, ", mass %g kg; subgrade %g MN/m, %g kN*s/m", l->ballast_mass,
		               track_n_to_mn(l->subgrade.stiffness),
		               rw_ns_to_kns(l->subgrade.damping));
	textbuf_printf(tb, "; static modulus %.4g MPa at %g m\n",
	               rw_pa_to_mpa(rw_layers_modulus(l, t->sleeper_spacing)), t->sleeper_spacing);
}

static int presets_tracks(textbuf *tb, diag *d)
{
	textbuf_printf(tb,
	               "\nTracks (--track NAME; k modulus, c damping, m+ added mass, v_cr critical "
	               "speed at x = 0)\n"
	               "  %-11s %-6s %8s %10s %10s %9s %8s  %s\n",
	               "name", "rail", "k MPa", "c kNs/m^2", "m+ kg/m", "v_cr km/h", "uniform",
	               "description");
	for (int i = 0; i < assets_count(); i++) {
		const asset *a = assets_get(i);
		if (strcmp(a->kind, "tracks") != 0)
			continue;
		track_desc t;
		char err[320];
		if (track_load(a->name, &t, err, sizeof err) != CONFIG_OK)
			return diag_fail(d, "built-in track '%s': %s", a->name, err);
		rw_track track;
		rw_status st = rw_track_init(&track, &t.def);
		if (st != RW_OK)
			return diag_fail(d, "built-in track '%s': %s", a->name, rw_status_why(st));
		rw_beam beam = rw_track_beam_at(&track, 0.0);
		/* a name longer than its column on a line of its own, as the helps
		 * put a long option */
		if (strlen(a->name) > 11)
			textbuf_printf(tb, "  %s\n", a->name);
		textbuf_printf(tb, "  %-11s %-6s %8.4g", strlen(a->name) > 11 ? "" : a->name,
		               t.def.rail.name, rw_pa_to_mpa(t.def.modulus));
		/* a layered track's damping is its layers'; v_cr is that of the
		 * Euler-Bernoulli beam on the Winkler layer only */
		if (t.def.layers.enabled)
			textbuf_printf(tb, " %10s", "layers");
		else
			textbuf_printf(tb, " %10g", rw_ns_to_kns(t.def.damping));
		textbuf_printf(tb, " %10g", t.def.added_mass);
		if (report_track_plain(&t.def))
			textbuf_printf(tb, " %9.1f", rw_ms_to_kmh(rw_beam_critical_speed(&beam)));
		else
			textbuf_printf(tb, " %9s", "-");
		textbuf_printf(tb, " %8s  %s\n", rw_track_is_uniform(&track) ? "yes" : "no",
		               t.description);
		presets_structure(tb, &t.def);
	}
	return EXIT_OK;
}

/* The coupled model's masses and springs, in the units of the files; a
 * pitch inertia only where the body or the bogie pitches. */
static void presets_masses(textbuf *tb, const rw_vehicle_def *m)
{
	const rw_formula *f = &m->formula;
	textbuf_printf(tb, "      masses: body %g t", vehicle_kg_to_t(m->body_mass));
	if (f->bogies > 1)
		textbuf_printf(tb, ", pitch %g t*m^2", vehicle_kg_to_t(m->body_pitch_inertia));
	textbuf_printf(tb, "; bogie %g t", vehicle_kg_to_t(m->bogie_mass));
	if (f->axles > 1)
		textbuf_printf(tb, ", pitch %g t*m^2", vehicle_kg_to_t(m->bogie_pitch_inertia));
	textbuf_printf(tb, "; wheelset %g t, wheel radius %g m", vehicle_kg_to_t(m->wheelset_mass),
	               m->wheel_radius);
	if (m->motor_mass > 0.0)
		textbuf_printf(tb, "; motor %g t per axle, %g of it on the axle",
		               vehicle_kg_to_t(m->motor_mass), m->motor_axle_share);
	textbuf_printf(
	    tb,
	    "\n      suspension: primary %g kN/mm, %g kN*s/m per wheelset; secondary %g "
	    "kN/mm, %g kN*s/m, friction %g kN per bogie\n",
	    vehicle_npm_to_knpmm(m->primary_stiffness), vehicle_nspm_to_knspm(m->primary_damping),
	    vehicle_npm_to_knpmm(m->secondary_stiffness),
	    vehicle_nspm_to_knspm(m->secondary_damping), rw_n_to_kn(m->secondary_friction));
	bool zhai = !(m->hertz > 0.0);
	double hertz = zhai ? rw_hertz_constant(m->wheel_radius) : m->hertz;
	textbuf_printf(tb,
	               "      contact: Hertz %.3g GN/m^1.5%s; static axle load from the masses "
	               "%.1f kN\n",
	               vehicle_n_to_gn(hertz), zhai ? " (Zhai, from the wheel radius)" : "",
	               rw_n_to_kn(rw_vehicle_def_axle_load(m)));
}

static void presets_vehicle(textbuf *tb, const char *name, const vehicle_desc *v)
{
	textbuf_printf(tb, "  %s: %s\n", name, v->description);
	if (v->has_formula) {
		const rw_formula *f = &v->formula;
		textbuf_printf(
		    tb,
		    "      formula: %d section(s) x %d bogies x %d axles; bogie base %g m, "
		    "bogie centres %g m, section pitch %g m; axle load %g kN\n",
		    f->sections, f->bogies, f->axles, f->bogie_base, f->bogie_centres,
		    f->section_pitch, rw_n_to_kn(f->axle_load));
		if (v->has_masses)
			presets_masses(tb, &v->body_def);
	}
	/* + 0.0 turns the -0 of a single wheel's length and offset into 0 */
	textbuf_printf(tb, "      %d wheel%s on this rail, length %g m (offset m : load kN):",
	               v->loads.wheel_count, v->loads.wheel_count == 1 ? "" : "s",
	               rw_loads_length(&v->loads) + 0.0);
	for (int i = 0; i < v->loads.wheel_count; i++)
		textbuf_printf(tb, "%s %g:%g", i ? "," : "", v->loads.wheels[i].offset + 0.0,
		               rw_n_to_kn(v->loads.wheels[i].load));
	textbuf_printf(tb, "\n      source: %s\n", v->source);
}

static int presets_vehicles(textbuf *tb, diag *d)
{
	textbuf_printf(tb, "\nVehicles (--vehicle NAME)\n");
	for (int i = 0; i < assets_count(); i++) {
		const asset *a = assets_get(i);
		if (strcmp(a->kind, "vehicles") != 0)
			continue;
		vehicle_desc v;
		char err[320];
		if (vehicle_load(a->name, &v, err, sizeof err) != CONFIG_OK)
			return diag_fail(d, "built-in vehicle '%s': %s", a->name, err);
		presets_vehicle(tb, a->name, &v);
	}
	return EXIT_OK;
}

/* The command's steps (commands/commands.h): no options; the result is
 * the text. */
static int presets_parse(int argc, char **argv, void *o, bool *help, diag *d)
{
	(void)o;
	return opt_parse("presets", argc, argv, NULL, 0, help, d);
}

static int presets_compute(const command_env *env, const void *o, void *result, diag *d)
{
	(void)env;
	(void)o;
	textbuf *tb = result;
	textbuf_init(tb);
	presets_rails(tb);
	presets_seasons(tb);
	int rc = presets_tracks(tb, d);
	if (!rc)
		rc = presets_vehicles(tb, d);
	return rc;
}

static int presets_write(const void *o, const void *result, diag *d)
{
	(void)o;
	return output_stdout(result, d);
}

static void presets_free(void *result) { textbuf_free(result); }

const command_steps presets_command = {
    .result_size = sizeof(textbuf),
    .parse = presets_parse,
    .help = presets_help,
    .compute = presets_compute,
    .write = presets_write,
    .free = presets_free,
};
