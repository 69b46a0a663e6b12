/* railwave commands: metric names and units, JSON of metrics and inputs. */
#include "commands/report.h"

#include "railwave/units.h"

#include <math.h>
#include <stddef.h>

typedef enum report_unit { U_MM, U_M, U_KNM, U_MPA, U_KMH, U_KNPM, U_KN, U_ONE } report_unit;

typedef struct report_metric {
	const char *key;
	size_t offset; /* of the SI double in rw_metrics */
	report_unit unit;
} report_metric;

/* The first six are the keys the issue fixes; the rest follow. */
static const report_metric metrics[] = {
    {"max_deflection_mm", offsetof(rw_metrics, max_deflection), U_MM},
    {"max_uplift_mm", offsetof(rw_metrics, max_uplift), U_MM},
    {"lag_m", offsetof(rw_metrics, lag), U_M},
    {"critical_speed_kmh", offsetof(rw_metrics, critical_speed), U_KMH},
    {"max_moment_kNm", offsetof(rw_metrics, max_moment), U_KNM},
    {"max_foot_stress_MPa", offsetof(rw_metrics, max_foot_stress), U_MPA},
    {"speed_ratio", offsetof(rw_metrics, speed_ratio), U_ONE},
    {"involved_length_m", offsetof(rw_metrics, involved_length), U_M},
    {"min_moment_kNm", offsetof(rw_metrics, min_moment), U_KNM},
    {"max_head_stress_MPa", offsetof(rw_metrics, max_head_stress), U_MPA},
    {"max_pressure_kN_per_m", offsetof(rw_metrics, max_pressure), U_KNPM},
    {"max_seat_load_kN", offsetof(rw_metrics, max_seat_load), U_KN},
    {"max_deflection_xi_m", offsetof(rw_metrics, max_deflection_xi), U_M},
    {"max_uplift_xi_m", offsetof(rw_metrics, max_uplift_xi), U_M},
};

int report_metric_count(void) { return (int)(sizeof metrics / sizeof metrics[0]); }

const char *report_metric_key(int i) { return metrics[i].key; }

static double report_convert(double si, report_unit unit)
{
	switch (unit) {
	case U_MM:
		return rw_m_to_mm(si);
	case U_KNM:
		return rw_nm_to_knm(si);
	case U_MPA:
		return rw_pa_to_mpa(si);
	case U_KMH:
		return rw_ms_to_kmh(si);
	case U_KNPM:
		return rw_npm_to_knpm(si);
	case U_KN:
		return rw_n_to_kn(si);
	case U_M:
	case U_ONE:
	default:
		return si;
	}
}

double report_metric_value(const rw_metrics *m, int i)
{
	const double *si = (const double *)(const void *)((const char *)m + metrics[i].offset);
	return report_convert(*si, metrics[i].unit);
}

bool report_metrics_finite(const rw_metrics *m)
{
	for (int i = 0; i < report_metric_count(); i++)
		if (!isfinite(report_metric_value(m, i)))
			return false;
	return true;
}

void report_number(textbuf *tb, double v)
{
	if (v == 0.0)
		v = 0.0; /* no "-0" */
	textbuf_printf(tb, "%.6g", v);
}

void report_metrics_json(textbuf *tb, const rw_metrics *m, const char *indent)
{
	for (int i = 0; i < report_metric_count(); i++) {
		textbuf_printf(tb, "%s\"%s\": ", indent, metrics[i].key);
		report_number(tb, report_metric_value(m, i));
		textbuf_printf(tb, ",\n");
	}
	textbuf_printf(tb, "%s\"lag_wheel\": %d,\n", indent, m->lag_wheel);
}

void report_key_number(textbuf *tb, const char *indent, const char *key, double v)
{
	textbuf_printf(tb, "%s\"%s\": ", indent, key);
	report_number(tb, v);
	textbuf_printf(tb, ",\n");
}

void report_key_string(textbuf *tb, const char *indent, const char *key, const char *v)
{
	textbuf_printf(tb, "%s\"%s\": ", indent, key);
	textbuf_json_string(tb, v);
	textbuf_printf(tb, ",\n");
}

/* The vehicle: its name, its formula when it has one, and its wheels. */
static void report_vehicle_json(textbuf *tb, const scenario *s, const char *in)
{
	const vehicle_desc *v = &s->vehicle;
	report_key_string(tb, in, "vehicle", v->loads.name);
	report_key_string(tb, in, "vehicle_spec", s->vehicle_spec);
	if (v->has_formula) {
		const rw_formula *f = &v->formula;
		textbuf_printf(tb,
		               "%s\"formula\": {\"sections\": %d, \"bogies_per_section\": %d, "
		               "\"axles_per_bogie\": %d, \"bogie_base_m\": ",
		               in, f->sections, f->bogies, f->axles);
		report_number(tb, f->bogie_base);
		textbuf_printf(tb, ", \"bogie_centres_m\": ");
		report_number(tb, f->bogie_centres);
		textbuf_printf(tb, ", \"section_pitch_m\": ");
		report_number(tb, f->section_pitch);
		textbuf_printf(tb, ", \"axle_load_kN\": ");
		report_number(tb, rw_n_to_kn(f->axle_load));
		textbuf_printf(tb, "},\n");
	}
	textbuf_printf(tb, "%s\"wheels\": [", in);
	for (int i = 0; i < v->loads.wheel_count; i++) {
		textbuf_printf(tb, "%s{\"offset_m\": ", i ? ", " : "");
		report_number(tb, v->loads.wheels[i].offset);
		textbuf_printf(tb, ", \"load_kN\": ");
		report_number(tb, rw_n_to_kn(v->loads.wheels[i].load));
		textbuf_printf(tb, "}");
	}
	textbuf_printf(tb, "],\n");
}

bool report_track_plain(const rw_track_def *t)
{
	return t->rail_model == RW_RAIL_EULER_BERNOULLI && !t->layers.enabled &&
	       !(t->pasternak > 0.0);
}

/* What the rail rests on: "viscoelastic Winkler foundation" (the words of
 * the model before the track's structure), "... Pasternak foundation"
 * under a shear layer, or the layers and where the seats are. */
static void report_support_text(const rw_track_def *t, char *text, size_t cap)
{
	const rw_support *sp = &t->support;
	const rw_layers *l = &t->layers;
	const char *friction = sp->friction > 0.0 ? " with dry friction" : "";
	if (!l->enabled) {
		snprintf(text, cap, "%s%s %s foundation%s",
		         sp->law == RW_SUPPORT_LINEAR ? "viscoelastic" : model_law_name(sp->law),
		         sp->law == RW_SUPPORT_LINEAR ? "" : " viscoelastic",
		         t->pasternak > 0.0 ? "Pasternak" : "Winkler", friction);
		return;
	}
	/* the layers are spring-dampers: only a law other than linear is named
	 * (a subgrade always carries a ballast mass) */
	snprintf(text, cap, "%s%s%s layered support (pads, sleepers, ballast%s)%s%s",
	         sp->law == RW_SUPPORT_LINEAR ? "" : model_law_name(sp->law),
	         sp->law == RW_SUPPORT_LINEAR ? "" : " ",
	         l->sleepers == RW_SLEEPERS_DISCRETE ? "discrete" : "smeared",
	         l->ballast_mass > 0.0 ? ", subgrade" : "",
	         t->pasternak > 0.0 ? " with a shear layer" : "", friction);
}

const char *report_model_text(const scenario *s, char *text, size_t cap)
{
	const rw_track_def *t = &s->track;
	if (s->model == MODEL_LOADS && t->support.law == RW_SUPPORT_LINEAR &&
	    t->support.friction == 0.0 && report_track_plain(t))
		return REPORT_MODEL; /* as before the coupled model, byte for byte */
	char support[128];
	report_support_text(t, support, sizeof support);
	snprintf(text, cap, "%s on %s beam on %s",
	         s->model == MODEL_VEHICLE
	             ? (s->coupling.contact == RW_CONTACT_HERTZ
	                    ? "coupled vehicle (masses and springs) with Hertz contact"
	                    : "coupled vehicle (masses and springs) with linearised contact")
	             : "constant moving loads",
	         t->rail_model == RW_RAIL_TIMOSHENKO ? "Timoshenko" : "Euler-Bernoulli", support);
	return text;
}

void report_irregularity_text(const scenario *s, char *text, size_t cap)
{
	const rw_irregularity_def *ir = &s->coupling.irregularity;
	size_t n = 0;
	text[0] = '\0';
#define ADD(...)                                                                                   \
	do {                                                                                       \
		if (n < cap)                                                                       \
			n += (size_t)snprintf(text + n, cap - n, "%s", n ? ", " : "");             \
		if (n < cap)                                                                       \
			n += (size_t)snprintf(text + n, cap - n, __VA_ARGS__);                     \
	} while (0)
	if (ir->harmonic_count > 0)
		ADD("%d wheel harmonic%s", ir->harmonic_count, ir->harmonic_count > 1 ? "s" : "");
	if (ir->flat_wheel >= 0)
		ADD("a %g mm flat on wheel %d", rw_m_to_mm(ir->flat_length), ir->flat_wheel + 1);
	if (ir->rail_amplitude != 0.0)
		ADD("a %g m rail wave of %g mm", ir->rail_wavelength,
		    rw_m_to_mm(ir->rail_amplitude));
	if (ir->joint_dip != 0.0)
		ADD("joints every %g m dipped %g mrad", s->track.joints.spacing,
		    ir->joint_dip * 1e3);
	else if (s->track.joints.spacing > 0.0)
		ADD("joints every %g m", s->track.joints.spacing);
	if (ir->track_class > 0)
		ADD("FRA class %d profile (seed %llu)", ir->track_class,
		    (unsigned long long)ir->seed);
	if (ir->profile_count > 0)
		ADD("a measured rail profile");
#undef ADD
	if (n == 0)
		snprintf(text, cap, "smooth track and wheels");
}

/* What only the coupled model or a nonlinear support adds to the inputs:
 * nothing for constant loads on a linear support. */
static void report_model_json(textbuf *tb, const scenario *s, const char *in)
{
	const rw_support *sp = &s->track.support;
	if (sp->law != RW_SUPPORT_LINEAR || sp->friction > 0.0) {
		report_key_string(tb, in, "support", model_law_name(sp->law));
		if (sp->law == RW_SUPPORT_HARDENING) {
			report_key_number(tb, in, "support_k0_MPa", rw_pa_to_mpa(sp->k0));
			report_key_number(tb, in, "support_w0_mm", rw_m_to_mm(sp->w0));
		}
		report_key_number(tb, in, "support_friction_kN_per_m", rw_n_to_kn(sp->friction));
	}
	if (s->model != MODEL_VEHICLE)
		return;
	const rw_vehicle_def *v = &s->vehicle_def;
	const rw_irregularity_def *ir = &s->coupling.irregularity;
	report_key_string(tb, in, "model", model_name(s->model));
	report_key_string(tb, in, "contact", model_contact_name(s->coupling.contact));
	report_key_number(tb, in, "body_mass_t", v->body_mass * 1e-3);
	report_key_number(tb, in, "body_pitch_inertia_tm2", v->body_pitch_inertia * 1e-3);
	report_key_number(tb, in, "bogie_mass_t", v->bogie_mass * 1e-3);
	report_key_number(tb, in, "wheelset_mass_t", v->wheelset_mass * 1e-3);
	report_key_number(tb, in, "wheel_radius_m", v->wheel_radius);
	report_key_number(tb, in, "hertz_GN_per_m1_5",
	                  (v->hertz > 0.0 ? v->hertz : rw_hertz_constant(v->wheel_radius)) * 1e-9);
	textbuf_printf(tb, "%s\"wheel_harmonics\": [", in);
	for (int i = 0; i < ir->harmonic_count; i++) {
		textbuf_printf(tb, "%s{\"order\": %d, \"amplitude_mm\": ", i ? ", " : "",
		               ir->harmonics[i].order);
		report_number(tb, rw_m_to_mm(ir->harmonics[i].amplitude));
		textbuf_printf(tb, ", \"phase_deg\": ");
		report_number(tb, ir->harmonics[i].phase * 180.0 / M_PI);
		textbuf_printf(tb, "}");
	}
	textbuf_printf(tb, "],\n");
	if (ir->flat_wheel >= 0) {
		textbuf_printf(tb, "%s\"wheel_flat\": {\"wheel\": %d, \"length_mm\": ", in,
		               ir->flat_wheel + 1);
		report_number(tb, rw_m_to_mm(ir->flat_length));
		textbuf_printf(tb, "},\n");
	}
	if (ir->rail_amplitude != 0.0) {
		textbuf_printf(tb, "%s\"rail_harmonic\": {\"wavelength_m\": ", in);
		report_number(tb, ir->rail_wavelength);
		textbuf_printf(tb, ", \"amplitude_mm\": ");
		report_number(tb, rw_m_to_mm(ir->rail_amplitude));
		textbuf_printf(tb, "},\n");
	}
	if (ir->joint_dip != 0.0)
		report_key_number(tb, in, "joint_dip_mrad", ir->joint_dip * 1e3);
	if (ir->track_class > 0) {
		textbuf_printf(tb, "%s\"track_class\": \"FRA%d\",\n", in, ir->track_class);
		textbuf_printf(tb, "%s\"seed\": %llu,\n", in, (unsigned long long)ir->seed);
	}
	if (ir->profile_count > 0)
		textbuf_printf(tb, "%s\"irregularity_points\": %d,\n", in, ir->profile_count);
}

/* One layer of a rail seat as used: NAME_stiffness_MN_per_m and its damping
 * (NAME_damping_kNs_per_m, or NAME_loss_factor where it has one). */
static void report_layer_json(textbuf *tb, const char *in, const char *name, const rw_layer *y)
{
	char key[48];
	snprintf(key, sizeof key, "%s_stiffness_MN_per_m", name);
	report_key_number(tb, in, key, track_n_to_mn(y->stiffness));
	if (y->loss_factor > 0.0) {
		snprintf(key, sizeof key, "%s_loss_factor", name);
		report_key_number(tb, in, key, y->loss_factor);
	} else {
		snprintf(key, sizeof key, "%s_damping_kNs_per_m", name);
		report_key_number(tb, in, key, rw_ns_to_kns(y->damping));
	}
}

void report_structure_json(textbuf *tb, const scenario *s, const char *in)
{
	const rw_track_def *t = &s->track;
	if (t->rail_model == RW_RAIL_TIMOSHENKO) {
		report_key_string(tb, in, "rail_model", track_rail_model_name(t->rail_model));
		report_key_number(tb, in, "shear_modulus_GPa", track_pa_to_gpa(t->shear_modulus));
		report_key_number(tb, in, "shear_coefficient", t->shear_coefficient);
		report_key_number(tb, in, "rail_area_cm2", track_m2_to_cm2(t->rail.area));
	}
	if (t->pasternak > 0.0)
		report_key_number(tb, in, "pasternak_shear_MN", track_n_to_mn(t->pasternak));
	const rw_layers *l = &t->layers;
	if (!l->enabled)
		return;
	/* the layers as the track uses them at its modulus: the ballast (and
	 * subgrade) scaled to it; the scenario has checked that the pads allow it */
	rw_layers used;
	if (rw_layers_scaled(l, t->sleeper_spacing, t->modulus, &used) != RW_OK)
		used = *l;
	report_key_string(tb, in, "sleepers", track_sleepers_name(l->sleepers));
	if (l->sleepers == RW_SLEEPERS_DISCRETE)
		report_key_number(tb, in, "sleeper_offset_m", l->sleeper_offset);
	report_layer_json(tb, in, "pad", &used.pad);
	report_key_number(tb, in, "sleeper_mass_kg", used.sleeper_mass);
	report_layer_json(tb, in, "ballast", &used.ballast);
	if (l->ballast_mass > 0.0) {
		report_key_number(tb, in, "ballast_mass_kg", used.ballast_mass);
		report_layer_json(tb, in, "subgrade", &used.subgrade);
	}
	report_key_number(tb, in, "layers_modulus_MPa",
	                  rw_pa_to_mpa(rw_layers_modulus(l, t->sleeper_spacing)));
	if (used.ballast.stiffness != l->ballast.stiffness) {
		report_key_number(tb, in, "ballast_scaled_from_MN_per_m",
		                  track_n_to_mn(l->ballast.stiffness));
		if (l->ballast_mass > 0.0)
			report_key_number(tb, in, "subgrade_scaled_from_MN_per_m",
			                  track_n_to_mn(l->subgrade.stiffness));
	}
}

void report_inputs_json(textbuf *tb, const scenario *s, scenario_method method, double element,
                        double dt, const char *indent)
{
	char in[32];
	snprintf(in, sizeof in, "%s  ", indent);
	const rw_track_def *t = &s->track;
	textbuf_printf(tb, "%s\"inputs\": {\n", indent);
	report_key_string(tb, in, "track", s->track_name);
	report_key_string(tb, in, "rail", t->rail.name);
	report_key_number(tb, in, "ei_MNm2", rw_nm2_to_mnm2(t->rail.ei));
	report_key_number(tb, in, "rail_mass_kg_per_m", t->rail.mass);
	report_key_number(tb, in, "added_mass_kg_per_m", t->added_mass);
	report_key_number(tb, in, "w_foot_cm3", rw_m3_to_cm3(t->rail.w_foot));
	report_key_number(tb, in, "w_head_cm3", rw_m3_to_cm3(t->rail.w_head));
	report_key_string(tb, in, "season", s->season);
	report_key_number(tb, in, "modulus_MPa", rw_pa_to_mpa(t->modulus));
	report_key_number(tb, in, "damping_kNs_per_m2", rw_ns_to_kns(t->damping));
	report_key_number(tb, in, "sleeper_spacing_m", t->sleeper_spacing);
	report_structure_json(tb, s, in);
	report_vehicle_json(tb, s, in);
	report_model_json(tb, s, in);
	report_key_number(tb, in, "speed_kmh", rw_ms_to_kmh(s->speed));
	if (method == METHOD_FE) {
		report_key_number(tb, in, "element_m", element);
		report_key_number(tb, in, "dt_s", dt);
	}
	textbuf_printf(tb, "%s\"method\": \"%s\"\n", in, scenario_method_name(method));
	textbuf_printf(tb, "%s}", indent);
}
