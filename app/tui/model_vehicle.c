/* railwave explorer: the model's coupled vehicle. The keys that put the
 * vehicle's masses on the rail and excite them (the irregularities of the
 * command line, through its options' one conversion to SI: a wheel
 * harmonic of the paper's eq. 2, a flat on the leading wheel, joint dips,
 * an FRA random profile), and what the screen shows of it: every wheel's
 * contact, the dynamic factor, the bodies' and bogies' bounce and pitch,
 * the modes and P2 of the resonance view. rw_fe_set_coupling switches the
 * running solver, keeping its clock and speed, and refuses before
 * changing anything. */
#include "tui/model_parts.h"

#include "analysis/resonance.h"
#include "config/irregularity.h"
#include "config/scenario.h"
#include "railwave/units.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The amplitudes u/U step through, mm: a worn wheel's out-of-roundness is
 * tenths of a millimetre, 10 mm is the option's bound. */
const double tui_amplitude_steps_mm[TUI_AMPLITUDE_STEPS] = {0.05, 0.1, 0.2, 0.5,
                                                             1.0,  2.0, 5.0, 10.0};
/* The joint dips i/I step through, mrad (0: none); dipped joints measure a
 * few mrad, 50 is the option's bound. */
static const double dip_steps_mrad[] = {0.0, 1.0,  2.0,  3.0,  4.0,  5.0,
                                        7.0, 10.0, 15.0, 20.0, 30.0, 50.0};

#define N_OF(a) ((int)(sizeof(a) / sizeof((a)[0])))

static void applied_record(tui_model *m)
{
	m->applied.coupled = m->coupled;
	m->applied.irr = m->irr;
	m->applied.vehicle = m->vehicle;
	m->applied.axle_load = m->axle_load;
	m->pending = false;
}

void tui_coupled_defaults(tui_model *m)
{
	m->coupled = false;
	m->irr.harmonic = false;
	m->irr.order = 1;
	m->irr.amplitude_mm = 0.5;
	m->irr.flat = false;
	m->irr.flat_mm = TUI_FLAT_DEFAULT_MM;
	m->irr.dip_mrad = 0.0;
	m->irr.fra = 0;
	applied_record(m); /* the constant loads the model is built with */
}

void tui_model_law(const tui_model *m, rw_track_def *d)
{
	d->support = m->base_track.support;
	d->support.law = m->support;
	if (m->support == RW_SUPPORT_HARDENING) {
		/* below the lowest modulus anywhere on the track, as rw_support
		 * needs */
		d->support.k0 = TUI_HARDEN_K0_SHARE * scenario_min_modulus(d);
		d->support.w0 = rw_mm_to_m(TUI_HARDEN_W0_MM);
	}
}

/* The irregularities the keys set, as the command line's options would
 * give them (config/irregularity.h), into the core's definition. */
static rw_coupling_def coupling_def(const tui_model *m)
{
	static const char given[] = "the explorer's"; /* an option's text: given */
	const tui_irregular *r = &m->irr;
	irregularity_opts o;
	irregularity_opts_init(&o);
	if (r->harmonic) {
		o.wheel_harmonics = given;
		o.harmonic_count = 1;
		o.order[0] = r->order;
		o.amplitude_mm[0] = r->amplitude_mm;
		o.phase_deg[0] = 0.0;
	}
	if (r->flat) {
		o.wheel_flat = given;
		o.flat_wheel = 1; /* the leading wheel */
		o.flat_length_mm = r->flat_mm;
	}
	if (r->dip_mrad > 0.0 && m->track_def.joints.spacing > 0.0) {
		o.joint_dip = given;
		o.joint_dip_mrad = r->dip_mrad;
	}
	o.track_class = r->fra;
	o.seed = TUI_FRA_SEED;
	rw_coupling_def c = rw_coupling_default_def();
	irregularity_to_def(&o, &c.irregularity);
	return c;
}

/* The current vehicle's masses at the chosen axle load; false with why. */
static bool vehicle_def(const tui_model *m, rw_vehicle_def *out, char *why, size_t cap)
{
	const vehicle_desc *v = &m->vehicles[m->vehicle];
	switch (scenario_vehicle_masses(v, m->axle_load, out, NULL)) {
	case MASSES_OK:
		return true;
	case MASSES_NONE:
		vehicle_masses_missing(v, why, cap);
		return false;
	case MASSES_LIGHT:
		snprintf(why, cap, "its bogies and wheelsets alone weigh more than %.0f kN an axle",
		         rw_n_to_kn(m->axle_load));
		return false;
	}
	return false;
}

/* Puts the current vehicle's masses and irregularities on the running
 * solver (m->coupled) or its constant loads back; false with the core's
 * refusal in note, the solver unchanged. */
static bool coupled_apply(tui_model *m, tui_note *note)
{
	rw_status st;
	if (m->coupled) {
		rw_vehicle_def vd;
		char why[160];
		if (!vehicle_def(m, &vd, why, sizeof why)) {
			if (m->vehicles[m->vehicle].has_masses) /* the axle load is too light */
				tui_note_set(note, true, "axle load refused for the coupled %s: %s",
				             m->vehicle_names[m->vehicle], why);
			else
				tui_note_set(
				    note, true,
				    "vehicle %s cannot be coupled: %s (b: A, C, D, quarter "
				    "have masses)",
				    m->vehicle_names[m->vehicle], why);
			return false;
		}
		rw_coupling_def c = coupling_def(m);
		if ((st = rw_fe_set_coupling(m->fe, &vd, &c)) != RW_OK) {
			tui_note_set(note, true,
			             "refused by the solver: %s; the previous model runs on",
			             rw_status_why(st));
			return false;
		}
		m->vdef = vd;
		m->veh = *rw_fe_loads(m->fe); /* the masses' static loads on rigid track */
	} else {
		rw_loads v;
		tui_model_loaded_vehicle(m, &v);
		if (rw_fe_vehicle(m->fe) && (st = rw_fe_set_coupling(m->fe, NULL, NULL)) != RW_OK) {
			tui_note_set(note, true,
			             "refused by the solver: %s; the previous model runs on",
			             rw_status_why(st));
			return false;
		}
		/* the vehicle's own constant loads, not its masses' static ones
		 * (a three-axle bogie shares its load by its springs) */
		if ((st = rw_fe_set_loads(m->fe, &v)) != RW_OK) {
			m->veh = *rw_fe_loads(m->fe); /* constant loads still: the masses' */
			tui_note_set(note, true,
			             "the vehicle's loads refused: %s; its masses' static "
			             "loads run instead",
			             rw_status_why(st));
		} else {
			m->veh = v;
		}
	}
	m->steady_ok = false;
	if (m->wheel >= m->veh.wheel_count)
		m->wheel = 0;
	tui_model_changed(m);
	m->dof_count = 0;
	tui_coupled_read(m); /* the new wheels, also while paused */
	return true;
}

void tui_coupled_read(tui_model *m)
{
	const bool coupled = rw_fe_vehicle(m->fe) != NULL;
	double dyn = 0.0;
	for (int j = 0; j < m->veh.wheel_count; j++) {
		rw_wheel_state *w = &m->wstate[j];
		rw_fe_wheel_state(m->fe, j, w);
		m->force_max[j] = fmax(m->force_max[j], w->force);
		m->force_peak = fmax(m->force_peak, w->force);
		if (coupled && !(w->force > 0.0))
			m->lost_since[j] = true;
		if (w->static_load > 0.0)
			dyn = fmax(dyn, w->force / w->static_load);
	}
	m->dyn_now = dyn;
	m->dyn_max = fmax(m->dyn_max, dyn);
}

/* The modes on rigid track and P2 of the current vehicle, when its masses,
 * axle load or the track's modulus changed (the only allocation: a small
 * vehicle, at such a change). */
static void modes_update(tui_model *m)
{
	tui_modes *md = &m->modes;
	double key[3] = {(double)m->vehicle, m->axle_load, m->track_def.modulus};
	if (memcmp(key, md->key, sizeof key) == 0)
		return;
	memcpy(md->key, key, sizeof key);
	md->ok = false;
	md->count = 0;
	rw_vehicle_def vd;
	if (!vehicle_def(m, &vd, md->why, sizeof md->why))
		return;
	rw_vehicle *veh = NULL;
	rw_status st = rw_vehicle_create(&veh, &vd);
	if (st != RW_OK) {
		snprintf(md->why, sizeof md->why, "%s", rw_status_why(st));
		return;
	}
	md->count = rw_vehicle_modes(veh, md->mode, RW_MAX_VEHICLE_DOFS);
	if (md->count == 0) { /* out of memory (railwave/vehicle.h) */
		snprintf(md->why, sizeof md->why, "%s", rw_status_message(RW_ERR_NOMEM));
		rw_vehicle_destroy(veh);
		return;
	}
	rw_loads loads;
	rw_vehicle_static_loads(veh, &loads);
	rw_vehicle_destroy(veh);
	/* P2 as `railwave modes` gives it, on the nominal track: the leading
	 * wheelset's */
	const rw_track_def *t = &m->track_def;
	rw_beam b = {t->rail.ei, t->rail.mass + t->added_mass, t->modulus, t->damping};
	resonance_p2 p2[RW_MAX_WHEELS];
	resonance_p2s(&b, &vd, &loads, p2);
	md->p2 = p2[0].frequency;
	md->radius = vd.wheel_radius;
	md->ok = true;
}

void tui_coupled_observe(tui_model *m)
{
	const rw_vehicle *veh = rw_fe_vehicle(m->fe);
	m->dof_count = 0;
	if (veh) {
		m->dof_count = rw_fe_vehicle_state(m->fe, m->dof_z, NULL, RW_MAX_VEHICLE_DOFS);
		for (int i = 0; i < m->dof_count; i++)
			m->dof[i] = rw_vehicle_dof(veh, i);
	}
	modes_update(m);
}

const char *tui_model_name(const tui_model *m)
{
	return m->coupled ? "coupled vehicle" : "constant loads";
}

void tui_coupled_request(tui_model *m) { m->pending = true; }

bool tui_model_commit(tui_model *m, tui_note *note)
{
	if (!m->pending)
		return false;
	m->pending = false;
	const bool was = m->applied.coupled;
	if (!coupled_apply(m, note)) {
		m->coupled = m->applied.coupled;
		m->irr = m->applied.irr;
		m->vehicle = m->applied.vehicle;
		m->axle_load = m->applied.axle_load;
		return false;
	}
	applied_record(m);
	if (m->coupled && !was)
		tui_note_set(note, false,
		             "coupled vehicle %s: bodies, bogies and wheelsets on springs, Hertz "
		             "contact, from static equilibrium (m: constant loads)",
		             m->vehicle_names[m->vehicle]);
	else if (!m->coupled && was)
		tui_note_set(note, false, "constant wheel loads (m: the coupled vehicle)");
	return true;
}

/* An irregularity changed: live on the coupled model (at the next commit),
 * kept for later under constant loads. */
static bool irr_changed(tui_model *m, tui_note *note)
{
	if (!m->coupled) {
		size_t len = strlen(note->text);
		snprintf(note->text + len, sizeof note->text - len,
		         "%s(felt by the coupled vehicle: m)", len ? "; " : "");
		return true;
	}
	tui_coupled_request(m);
	return true;
}

bool tui_model_coupled_toggle(tui_model *m, tui_note *note)
{
	m->coupled = !m->coupled;
	tui_coupled_request(m); /* the commit says what runs, or why not */
	tui_note_set(note, false, "%s", m->coupled ? "coupling the vehicle" : "constant loads");
	return true;
}

bool tui_model_harmonic_toggle(tui_model *m, tui_note *note)
{
	m->irr.harmonic = !m->irr.harmonic;
	if (m->irr.harmonic)
		tui_note_set(note, false, "wheel harmonic k = %d, %.2f mm on every wheel (eq. 2)",
		             m->irr.order, m->irr.amplitude_mm);
	else
		tui_note_set(note, false, "wheel harmonic off");
	return irr_changed(m, note);
}

bool tui_model_harmonic_order(tui_model *m, int dir, tui_note *note)
{
	int k = m->irr.order + dir;
	if (k < 1 || k > TUI_HARMONIC_MAX_ORDER) {
		tui_note_set(note, true, "harmonic order stops at %d: the range is 1-%d",
		             m->irr.order, TUI_HARMONIC_MAX_ORDER);
		return false;
	}
	m->irr.order = k;
	m->irr.harmonic = true;
	if (m->modes.ok) /* the modes know the wheel's radius */
		tui_note_set(note, false, "wheel harmonic k = %d, %.2f mm: %.1f Hz at this speed",
		             k, m->irr.amplitude_mm,
		             k * rw_fe_speed(m->fe) / (2.0 * M_PI * m->modes.radius));
	else
		tui_note_set(note, false, "wheel harmonic k = %d, %.2f mm", k, m->irr.amplitude_mm);
	return irr_changed(m, note);
}

bool tui_model_harmonic_amplitude(tui_model *m, int dir, tui_note *note)
{
	int i = 0;
	while (i + 1 < N_OF(tui_amplitude_steps_mm) &&
	       tui_amplitude_steps_mm[i] < m->irr.amplitude_mm - 1e-9)
		i++;
	int next = i + dir;
	if (next < 0 || next >= N_OF(tui_amplitude_steps_mm)) {
		tui_note_set(note, true,
		             "harmonic amplitude stops at %.2f mm: the range is %.2f-%.0f mm",
		             m->irr.amplitude_mm, tui_amplitude_steps_mm[0],
		             tui_amplitude_steps_mm[N_OF(tui_amplitude_steps_mm) - 1]);
		return false;
	}
	m->irr.amplitude_mm = tui_amplitude_steps_mm[next];
	m->irr.harmonic = true;
	tui_note_set(note, false, "wheel harmonic k = %d, %.2f mm", m->irr.order,
	             m->irr.amplitude_mm);
	return irr_changed(m, note);
}

bool tui_model_flat_toggle(tui_model *m, tui_note *note)
{
	m->irr.flat = !m->irr.flat;
	if (m->irr.flat)
		tui_note_set(note, false, "a %.0f mm flat on the leading wheel", m->irr.flat_mm);
	else
		tui_note_set(note, false, "wheel flat off");
	return irr_changed(m, note);
}

bool tui_model_flat_length(tui_model *m, int dir, tui_note *note)
{
	double mm = m->irr.flat_mm + dir * TUI_FLAT_STEP_MM;
	if (mm < TUI_FLAT_MIN_MM - 1e-9 || mm > TUI_FLAT_MAX_MM + 1e-9) {
		tui_note_set(note, true, "flat length stops at %.0f mm: the range is %.0f-%.0f mm",
		             m->irr.flat_mm, TUI_FLAT_MIN_MM, TUI_FLAT_MAX_MM);
		return false;
	}
	m->irr.flat_mm = mm;
	m->irr.flat = true;
	tui_note_set(note, false, "a %.0f mm flat on the leading wheel", mm);
	return irr_changed(m, note);
}

bool tui_model_dip_step(tui_model *m, int dir, tui_note *note)
{
	int i = 0;
	while (i + 1 < N_OF(dip_steps_mrad) && dip_steps_mrad[i] < m->irr.dip_mrad - 1e-9)
		i++;
	int next = i + dir;
	if (next < 0 || next >= N_OF(dip_steps_mrad)) {
		tui_note_set(note, true, "joint dip stops at %.0f mrad: the range is 0 (none)-%.0f",
		             m->irr.dip_mrad, TUI_DIP_MAX_MRAD);
		return false;
	}
	if (dip_steps_mrad[next] > 0.0 && !m->joints) {
		tui_note_set(note, true, "a joint dip needs joints: j turns them on");
		return false;
	}
	m->irr.dip_mrad = dip_steps_mrad[next];
	if (m->irr.dip_mrad > 0.0)
		tui_note_set(note, false, "joint dip: a V of 2 x %.0f mrad at every joint",
		             m->irr.dip_mrad);
	else
		tui_note_set(note, false, "joint dip off");
	return irr_changed(m, note);
}

bool tui_model_fra_step(tui_model *m, int dir, tui_note *note)
{
	/* none, then from the best class to the worst: 0, 6, 5, ..., 1 */
	const int n = RW_FRA_CLASS_MAX + 1;
	int pos = m->irr.fra == 0 ? 0 : n - m->irr.fra;
	pos = ((pos + dir) % n + n) % n;
	m->irr.fra = pos == 0 ? 0 : n - pos;
	if (m->irr.fra)
		tui_note_set(note, false,
		             "random rail profile of FRA class %d (%d best, 1 worst), seed %d",
		             m->irr.fra, RW_FRA_CLASS_MAX, TUI_FRA_SEED);
	else
		tui_note_set(note, false, "no random rail profile");
	return irr_changed(m, note);
}
