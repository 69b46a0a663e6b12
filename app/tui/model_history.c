/* railwave explorer: the model's histories, what the second view draws:
 * the curves of max deflection against speed (FE and the exact steady
 * state), one per set of inputs, and w, the contact force and the
 * irregularity under the chosen wheel against time. */
#include "tui/model_parts.h"

#include "railwave/units.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* One sample of w under the chosen wheel, into the ring. */
void tui_model_record_time(tui_model *m)
{
	double t = rw_fe_time(m->fe);
	if (m->last_sample >= 0.0 && t - m->last_sample < 0.999 * TUI_SAMPLE_DT)
		return;
	rw_point p;
	rw_fe_eval(m->fe, rw_fe_position(m->fe) + m->veh.wheels[m->wheel].offset, &p);
	m->samp_t[m->time_head] = (float)t;
	m->samp_w[m->time_head] = (float)p.w;
	if (rw_fe_vehicle(m->fe)) { /* its state read after this batch */
		const rw_wheel_state *ws = &m->wstate[m->wheel];
		m->samp_f[m->time_head] = (float)ws->force;
		m->samp_r[m->time_head] = (float)(ws->rail_irregularity + ws->wheel_irregularity);
	} else {
		m->samp_f[m->time_head] = (float)m->veh.wheels[m->wheel].load;
		m->samp_r[m->time_head] = 0.0f;
	}
	m->time_head = (m->time_head + 1) % TUI_TIME_SAMPLES;
	if (m->time_count < TUI_TIME_SAMPLES)
		m->time_count++;
	m->last_sample = t;
}

/* The curve of the current inputs, made when they are new; the oldest one
 * gives way when all are in use. */
tui_series *tui_model_series(tui_model *m)
{
	tui_config c;
	memset(&c, 0, sizeof c); /* compared with memcmp: no stray padding bytes */
	c.vehicle = m->vehicle;
	c.axle_load = m->axle_load;
	c.modulus = m->track_def.modulus;
	c.damping = m->track_def.damping;
	c.joints = m->joints;
	c.random = m->random;
	c.coupled = m->coupled;
	c.support = (int)m->support;
	if (m->coupled) { /* the irregularities make another curve of the coupled model only */
		c.order = m->irr.harmonic ? m->irr.order : 0;
		c.amplitude = m->irr.harmonic ? m->irr.amplitude_mm : 0.0;
		c.flat = m->irr.flat ? m->irr.flat_mm : 0.0;
		c.dip = m->joints ? m->irr.dip_mrad : 0.0;
		c.fra = m->irr.fra;
	}
	m->stamp++;
	if (m->series_now >= 0 && memcmp(&m->series[m->series_now].config, &c, sizeof c) == 0) {
		m->series[m->series_now].stamp = m->stamp;
		return &m->series[m->series_now];
	}
	int pick = -1;
	for (int i = 0; i < TUI_SERIES; i++)
		if (m->series[i].used && memcmp(&m->series[i].config, &c, sizeof c) == 0)
			pick = i;
	if (pick < 0) {
		pick = 0;
		for (int i = 0; i < TUI_SERIES; i++) {
			if (!m->series[i].used) {
				pick = i;
				break;
			}
			if (m->series[i].stamp < m->series[pick].stamp)
				pick = i;
		}
		tui_series *s = &m->series[pick];
		memset(s, 0, sizeof *s);
		s->used = true;
		s->config = c;
		s->vmax = tui_model_vmax(m);
		for (int i = 0; i < TUI_SPEED_BINS; i++)
			s->fe[i] = s->exact[i] = s->force[i] = NAN;
		char name[sizeof m->vehicle_names[0]];
		memcpy(name, m->vehicle_names[m->vehicle], sizeof name);
		char irr[64] = "";
		int n = 0;
		if (c.order)
			n += snprintf(irr + n, sizeof irr - (size_t)n, ", k%d %.2g mm", c.order,
			              c.amplitude);
		if (c.flat > 0.0 && n >= 0 && (size_t)n < sizeof irr)
			n += snprintf(irr + n, sizeof irr - (size_t)n, ", flat %.0f", c.flat);
		if (c.dip > 0.0 && n >= 0 && (size_t)n < sizeof irr)
			n += snprintf(irr + n, sizeof irr - (size_t)n, ", dip %.0f", c.dip);
		if (c.fra && n >= 0 && (size_t)n < sizeof irr)
			snprintf(irr + n, sizeof irr - (size_t)n, ", FRA%d", c.fra);
		snprintf(s->label, sizeof s->label, "%s%s %.0f kN, %s %.0f MPa, c %.0f%s%s%s%s",
		         name, c.coupled ? " coupled" : "", rw_n_to_kn(m->axle_load),
		         tui_season_name(m->season), rw_pa_to_mpa(m->track_def.modulus),
		         rw_ns_to_kns(m->track_def.damping), m->joints ? ", joints" : "",
		         m->random ? ", random k" : "",
		         m->support == RW_SUPPORT_LINEAR        ? ""
		         : m->support == RW_SUPPORT_TENSIONLESS ? ", tensionless"
		                                                : ", hardening",
		         irr);
	}
	m->series_now = pick;
	m->series[pick].stamp = m->stamp;
	return &m->series[pick];
}

/* More points of the exact curve of s (the uniform nominal track): at least
 * one, then until the clock passes deadline (a point costs 0.6 ms below the
 * critical speed and up to 8 ms far above it). */
void tui_model_series_exact(tui_model *m, tui_series *s, double deadline, double (*now_fn)(void))
{
	rw_beam b = tui_model_nominal_beam(&m->track_def);
	for (bool first = true; s->exact_next < TUI_SPEED_BINS && (first || now_fn() < deadline);
	     first = false, s->exact_next++) {
		double v = (s->exact_next + 0.5) / TUI_SPEED_BINS * s->vmax;
		rw_steady st;
		rw_metrics mt;
		if (rw_steady_init(&st, &b, v) == RW_OK &&
		    rw_steady_metrics(&st, &m->track_def, &m->veh, &mt) == RW_OK)
			s->exact[s->exact_next] = (float)mt.max_deflection;
	}
}
