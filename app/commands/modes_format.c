/* railwave modes: its result as text, CSV or JSON. */
#include "analysis/resonance.h"
#include "cli/output.h"
#include "commands/modes.h"
#include "commands/report.h"
#include "railwave/units.h"

#include <stdio.h>
#include <string.h>

/* The header line shared by the text: vehicle, track and its modulus. */
static void modes_text_header(textbuf *tb, const modes_result *r)
{
	const scenario *s = r->scn;
	textbuf_printf(tb, "Vehicle %s (axle load %.1f kN) on track %s: %s, %s, modulus %g MPa\n",
	               s->vehicle_spec, rw_n_to_kn(rw_vehicle_def_axle_load(&r->vehicle)),
	               s->track_name, s->track.rail.name, s->season, rw_pa_to_mpa(r->beam.modulus));
	textbuf_printf(tb, "(on one rail: half of every whole-vehicle mass, spring and damper)\n");
}

static void modes_text_rigid(textbuf *tb, const modes_result *r)
{
	textbuf_printf(tb,
	               "\nRigid track (the wheelsets on the contact springs linearised at the "
	               "static wheel load)\n  %-30s %12s %14s\n",
	               "mode", "frequency Hz", "damping ratio");
	for (int m = 0; m < r->mode_count; m++)
		textbuf_printf(tb, "  %-30s %12.4g %14.3f\n", r->modes[m].name,
		               r->modes[m].frequency, r->modes[m].damping_ratio);
}

static void modes_text_p2(textbuf *tb, const modes_result *r)
{
	textbuf_printf(tb,
	               "\nP2: the wheelset on the track (EI %g MN*m^2, %g kg/m, modulus %g MPa)\n"
	               "  %-12s %12s %14s %13s %13s\n",
	               rw_nm2_to_mnm2(r->beam.ei), r->beam.mass, rw_pa_to_mpa(r->beam.modulus),
	               "wheelsets", "unsprung kg", "wheel load kN", "contact MN/m", "frequency Hz");
	for (int g = 0; g < r->p2_count; g++) {
		char list[200];
		resonance_wheel_list(r->p2[g].wheels, list, sizeof list);
		textbuf_printf(tb, "  %-12s %12.4g %14.4g %13.4g %13.4g\n", list, r->p2[g].mass,
		               rw_n_to_kn(r->p2[g].load), r->p2[g].k_contact * 1e-6,
		               r->p2[g].frequency);
	}
	if (r->modulus_varies)
		textbuf_printf(
		    tb,
		    "  the track's modulus varies from %g to %g MPa: P2 from %.4g to %.4g "
		    "Hz;\n  this P2, and the coincidences with it, at %g MPa\n",
		    rw_pa_to_mpa(r->k_lo), rw_pa_to_mpa(r->k_hi), r->p2_lo, r->p2_hi,
		    rw_pa_to_mpa(r->beam.modulus));
}

static void modes_text_excitations(textbuf *tb, const modes_result *r)
{
	char lo[32], hi[32];
	snprintf(lo, sizeof lo, "Hz at %g km/h", rw_ms_to_kmh(r->vmin));
	snprintf(hi, sizeof hi, "Hz at %g km/h", rw_ms_to_kmh(r->vmax));
	textbuf_printf(tb,
	               "\nExcitations (frequency = speed / wavelength)\n  %-24s %12s %16s %16s\n",
	               "excitation", "wavelength m", lo, hi);
	for (int e = 0; e < r->excitation_count; e++) {
		const modes_excitation *x = &r->excitations[e];
		textbuf_printf(tb, "  %-24s %12.4g %16.4g %16.4g\n", x->name, x->x.wavelength,
		               r->vmin / x->x.wavelength, r->vmax / x->x.wavelength);
	}
	if (!(r->joint_spacing > 0.0))
		textbuf_printf(tb,
		               "  no joint passing: welded rail (--joints SPACING gives joints)\n");
}

static void modes_text_hits(textbuf *tb, const modes_result *r)
{
	textbuf_printf(tb,
	               "\nCoincidences within %g-%g km/h (an excitation's frequency on a mode's)\n",
	               rw_ms_to_kmh(r->vmin), rw_ms_to_kmh(r->vmax));
	if (r->hit_count == 0) {
		textbuf_printf(tb, "  none\n");
		return;
	}
	textbuf_printf(tb, "  %10s  %-21s  %-36s %12s %13s\n", "speed km/h", "excitation", "mode",
	               "frequency Hz", "damping ratio");
	for (int i = 0; i < r->hit_count; i++) {
		const resonance_hit *h = &r->hits[i];
		const modes_target *t = &r->targets[h->target];
		textbuf_printf(tb, "  %10.1f  %-21s  %-36s %12.4g", rw_ms_to_kmh(h->speed),
		               r->excitations[h->excitation].name, t->name, t->frequency);
		if (t->has_damping)
			textbuf_printf(tb, " %13.3f\n", t->damping_ratio);
		else
			textbuf_printf(tb, " %13s\n", "-");
	}
}

void modes_text(textbuf *tb, const modes_result *r)
{
	modes_text_header(tb, r);
	modes_text_rigid(tb, r);
	modes_text_p2(tb, r);
	modes_text_excitations(tb, r);
	modes_text_hits(tb, r);
}

/* One CSV row; names hold no commas or quotes (the core's mode names and
 * this file's excitations). */
static void modes_csv_row(textbuf *tb, const char *table, const char *mode, double f,
                          const double *zeta, const char *excitation, double wavelength,
                          double speed)
{
	textbuf_printf(tb, "%s,%s,", table, mode ? mode : "");
	if (f >= 0.0)
		report_number(tb, f);
	textbuf_putc(tb, ',');
	if (zeta)
		report_number(tb, *zeta);
	textbuf_printf(tb, ",%s,", excitation ? excitation : "");
	if (wavelength > 0.0)
		report_number(tb, wavelength);
	textbuf_putc(tb, ',');
	if (speed >= 0.0)
		report_number(tb, speed);
	textbuf_putc(tb, '\n');
}

void modes_csv(textbuf *tb, const modes_result *r)
{
	textbuf_printf(tb, "table,mode,frequency_Hz,damping_ratio,excitation,wavelength_m,"
	                   "speed_kmh\n");
	for (int m = 0; m < r->mode_count; m++)
		modes_csv_row(tb, "rigid_track", r->modes[m].name, r->modes[m].frequency,
		              &r->modes[m].damping_ratio, NULL, 0.0, -1.0);
	for (int t = 0; t < r->target_count; t++)
		if (!r->targets[t].has_damping)
			modes_csv_row(tb, "p2", r->targets[t].name, r->targets[t].frequency, NULL,
			              NULL, 0.0, -1.0);
	for (int e = 0; e < r->excitation_count; e++)
		modes_csv_row(tb, "excitation", NULL, -1.0, NULL, r->excitations[e].name,
		              r->excitations[e].x.wavelength, -1.0);
	for (int i = 0; i < r->hit_count; i++) {
		const resonance_hit *h = &r->hits[i];
		const modes_target *t = &r->targets[h->target];
		modes_csv_row(tb, "coincidence", t->name, t->frequency,
		              t->has_damping ? &t->damping_ratio : NULL,
		              r->excitations[h->excitation].name,
		              r->excitations[h->excitation].x.wavelength, rw_ms_to_kmh(h->speed));
	}
}

static void modes_json_key(textbuf *tb, const char *indent, const char *key, double v,
                           const char *end)
{
	textbuf_printf(tb, "%s\"%s\": ", indent, key);
	report_number(tb, v);
	textbuf_printf(tb, "%s", end);
}

static void modes_json_inputs(textbuf *tb, const modes_result *r)
{
	const scenario *s = r->scn;
	textbuf_printf(tb, "  \"vehicle\": ");
	textbuf_json_string(tb, s->vehicle_spec);
	textbuf_printf(tb, ",\n");
	modes_json_key(tb, "  ", "axle_load_kN", rw_n_to_kn(rw_vehicle_def_axle_load(&r->vehicle)),
	               ",\n");
	modes_json_key(tb, "  ", "wheel_radius_m", r->vehicle.wheel_radius, ",\n");
	textbuf_printf(tb, "  \"track\": {\n    \"name\": ");
	textbuf_json_string(tb, s->track_name);
	textbuf_printf(tb, ",\n    \"rail\": ");
	textbuf_json_string(tb, s->track.rail.name);
	textbuf_printf(tb, ",\n    \"season\": ");
	textbuf_json_string(tb, s->season);
	textbuf_printf(tb, ",\n");
	modes_json_key(tb, "    ", "ei_MNm2", rw_nm2_to_mnm2(r->beam.ei), ",\n");
	modes_json_key(tb, "    ", "mass_kg_per_m", r->beam.mass, ",\n");
	modes_json_key(tb, "    ", "modulus_MPa", rw_pa_to_mpa(r->beam.modulus), ",\n");
	textbuf_printf(tb, "    \"modulus_varies\": %s,\n", r->modulus_varies ? "true" : "false");
	modes_json_key(tb, "    ", "sleeper_spacing_m", s->track.sleeper_spacing, ",\n");
	if (r->joint_spacing > 0.0)
		modes_json_key(tb, "    ", "joint_spacing_m", r->joint_spacing, "\n");
	else
		textbuf_printf(tb, "    \"joint_spacing_m\": null\n");
	textbuf_printf(tb, "  },\n  \"speed_range_kmh\": [");
	report_number(tb, rw_ms_to_kmh(r->vmin));
	textbuf_printf(tb, ", ");
	report_number(tb, rw_ms_to_kmh(r->vmax));
	textbuf_printf(tb, "],\n  \"wheel_harmonics\": %d,\n", r->harmonics);
}

static void modes_json_p2(textbuf *tb, const modes_result *r)
{
	modes_json_key(tb, "  ", "p2_frequency_Hz", r->p2[0].frequency, ",\n");
	textbuf_printf(tb, "  \"p2\": [\n");
	for (int g = 0; g < r->p2_count; g++) {
		const resonance_p2 *p = &r->p2[g];
		textbuf_printf(tb, "    {\"wheelsets\": [");
		for (int j = 0, n = 0; j < RW_MAX_WHEELS; j++)
			if (p->wheels >> j & 1u)
				textbuf_printf(tb, "%s%d", n++ ? ", " : "", j + 1);
		textbuf_printf(tb, "], ");
		modes_json_key(tb, "", "unsprung_mass_kg", p->mass, ", ");
		modes_json_key(tb, "", "wheel_load_kN", rw_n_to_kn(p->load), ", ");
		modes_json_key(tb, "", "contact_stiffness_MN_per_m", p->k_contact * 1e-6, ", ");
		modes_json_key(tb, "", "frequency_Hz", p->frequency, "");
		textbuf_printf(tb, "}%s\n", g + 1 < r->p2_count ? "," : "");
	}
	textbuf_printf(tb, "  ],\n");
	if (r->modulus_varies) {
		textbuf_printf(tb, "  \"p2_range_Hz\": [");
		report_number(tb, r->p2_lo);
		textbuf_printf(tb, ", ");
		report_number(tb, r->p2_hi);
		textbuf_printf(tb, "],\n");
	}
}

void modes_json(textbuf *tb, const modes_result *r)
{
	textbuf_printf(tb, "{\n");
	modes_json_inputs(tb, r);
	textbuf_printf(tb, "  \"rigid_track\": [\n");
	for (int m = 0; m < r->mode_count; m++) {
		textbuf_printf(tb, "    {\"name\": ");
		textbuf_json_string(tb, r->modes[m].name);
		modes_json_key(tb, ", ", "frequency_Hz", r->modes[m].frequency, "");
		modes_json_key(tb, ", ", "damping_ratio", r->modes[m].damping_ratio, "");
		textbuf_printf(tb, "}%s\n", m + 1 < r->mode_count ? "," : "");
	}
	textbuf_printf(tb, "  ],\n");
	modes_json_p2(tb, r);
	textbuf_printf(tb, "  \"excitations\": [\n");
	for (int e = 0; e < r->excitation_count; e++) {
		textbuf_printf(tb, "    {\"name\": ");
		textbuf_json_string(tb, r->excitations[e].name);
		modes_json_key(tb, ", ", "wavelength_m", r->excitations[e].x.wavelength, "");
		textbuf_printf(tb, "}%s\n", e + 1 < r->excitation_count ? "," : "");
	}
	textbuf_printf(tb, "  ],\n  \"coincidences\": [\n");
	for (int i = 0; i < r->hit_count; i++) {
		const resonance_hit *h = &r->hits[i];
		const modes_target *t = &r->targets[h->target];
		textbuf_printf(tb, "    {\"excitation\": ");
		textbuf_json_string(tb, r->excitations[h->excitation].name);
		textbuf_printf(tb, ", \"mode\": ");
		textbuf_json_string(tb, t->name);
		modes_json_key(tb, ", ", "speed_kmh", rw_ms_to_kmh(h->speed), "");
		modes_json_key(tb, ", ", "frequency_Hz", t->frequency, "");
		modes_json_key(tb, ", ", "wavelength_m", r->excitations[h->excitation].x.wavelength,
		               "");
		textbuf_printf(tb, "}%s\n", i + 1 < r->hit_count ? "," : "");
	}
	textbuf_printf(tb, "  ]\n}\n");
}
