/* railwave renderer: creation, the frame's scales and the draw call. */
#include "internal.h"

#include "railwave/units.h"

#include "image/chart.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* The peak of the first frame spans this fraction of the frame height
 * (side view) when the exaggeration is automatic. */
#define AUTO_PEAK_FRACTION 0.05

static const char *const status_messages[RENDER_STATUS_COUNT] = {
#define RENDER_STATUS_MESSAGE_(code, message) [code] = message,
    RENDER_STATUS_LIST(RENDER_STATUS_MESSAGE_)
#undef RENDER_STATUS_MESSAGE_
};

/* The messages come from the list in render.h, so a status never lacks one. */
const char *render_status_message(render_status status)
{
	if ((int)status < 0 || status >= RENDER_STATUS_COUNT)
		return "unknown status";
	return status_messages[status];
}

/* Everything a frame needs is made here, once: the vertex buffer, the
 * glyphs and the backend, so drawing allocates nothing. */
render_status render_renderer_create(render_renderer **out, const render_def *def, char *err,
                                     size_t cap)
{
	*out = NULL;
	int ss = def->supersample == 1 ? 1 : 2;
	if (def->width < RENDER_MIN_SIZE || def->height < RENDER_MIN_SIZE ||
	    def->width > RENDER_MAX_SIZE || def->height > RENDER_MAX_SIZE) {
		snprintf(err, cap, "frame size %d x %d outside %d..%d px", def->width, def->height,
		         RENDER_MIN_SIZE, RENDER_MAX_SIZE);
		return RENDER_ERR_RANGE;
	}
	if ((long)def->width * def->height * ss * ss > RENDER_MAX_PIXELS) {
		snprintf(err, cap, "frame size %d x %d x supersample %d above %ld px", def->width,
		         def->height, ss, RENDER_MAX_PIXELS);
		return RENDER_ERR_RANGE;
	}
	render_renderer *r = calloc(1, sizeof *r);
	if (!r)
		return RENDER_ERR_NOMEM;
	r->def = *def;
	r->def.supersample = ss;
	r->def.font_path = NULL; /* not kept: the caller's string */
	r->rw = def->width * ss;
	r->rh = def->height * ss;
	scene_look_make(&r->look, r->def.camera);
	r->mesh.cap = scene_vertex_capacity(def);
	r->mesh.v = malloc(r->mesh.cap * sizeof *r->mesh.v);
	if (!r->mesh.v) {
		free(r);
		return RENDER_ERR_NOMEM;
	}
	/* text sizes from the frame height, legible from 360 px up */
	double h = def->height;
	int sizes[FONT_SIZES] = {
	    (int)lround(fmax(9.0, h * 0.027)), (int)lround(fmax(8.0, h * 0.021)),
	    (int)lround(fmax(8.0, h * 0.0175)), (int)lround(fmax(7.0, h * 0.016))};
	const char *font = def->font_path ? def->font_path : RENDER_DEFAULT_FONT;
	render_status st = text_font_create(&r->font, font, sizes, FONT_SIZES, err, cap);
	if (st == RENDER_OK)
		st = backend_create(&r->be, r->rw, r->rh, r->gl_info, sizeof r->gl_info, err, cap);
	if (st != RENDER_OK) {
		render_renderer_destroy(r);
		return st;
	}
	*out = r;
	return RENDER_OK;
}

/* Also undoes a half-made renderer (create's failure path). */
void render_renderer_destroy(render_renderer *r)
{
	if (!r)
		return;
	backend_destroy(r->be);
	text_font_destroy(r->font);
	free(r->mesh.v);
	free(r);
}

const char *render_renderer_gl_info(const render_renderer *r) { return r->gl_info; }

/* A rail irregularity's peak spans at most this fraction of the frame
 * height, a wheel's at most this much of the radius, when the exaggeration
 * is automatic: the one scale of the scene must keep them in the picture. */
#define AUTO_RAIL_FRACTION 0.02
#define AUTO_TYRE_M        0.12

/* The coupled vehicle, from the first frame: the reference its motion is
 * drawn from; an automatic exaggeration no larger than its irregularities
 * allow (they are its only scale known then: the motion they cause is
 * still to come); the bodies' and bogies' own, the scene's unless given. */
static void vehicle_scales(render_renderer *r, const render_snapshot *snap, double frame_m)
{
	scene_scales *sc = &r->scales.scene;
	const render_vehicle *v = &snap->vehicle;
	sc->vehicle_exaggeration = 0.0;
	if (!v->coupled)
		return;
	scene_vehicle_reference(sc, snap);
	if (!(r->def.exaggeration > 0.0)) {
		double rail = 0.0, tyre = 0.0, e = INFINITY;
		for (int i = 0; v->has_rail_irregularity && i < snap->count; i++)
			rail = fmax(rail, fabs(v->r[i]));
		for (int j = 0; v->has_wheel_irregularity && j < v->wheels; j++)
			for (int k = 0; k < RENDER_TYRE_SAMPLES; k++)
				tyre = fmax(tyre, fabs((double)v->tyre[j][k]));
		if (rail > 0.0)
			e = fmin(e, AUTO_RAIL_FRACTION * frame_m / rail);
		if (tyre > 0.0)
			e = fmin(e, AUTO_TYRE_M / tyre);
		if (e < sc->exaggeration)
			sc->exaggeration = fmax(1.0, ticks_floor125(e));
	}
	if (r->def.vehicle_exaggeration > 0.0)
		sc->vehicle_exaggeration = r->def.vehicle_exaggeration;
}

/* The contact forces of this frame join the history (a run that jumps
 * back in time starts it afresh). */
static void renderer_history(render_renderer *r, const render_snapshot *snap)
{
	const render_vehicle *v = &snap->vehicle;
	if (!v->coupled)
		return;
	int last = (r->hist_next + FORCE_HISTORY - 1) % FORCE_HISTORY;
	if (r->hist_count > 0 && !(snap->time > r->hist_t[last])) {
		if (snap->time == r->hist_t[last])
			return; /* the same frame drawn again */
		r->hist_count = 0;
		r->hist_next = 0;
	}
	r->hist_t[r->hist_next] = snap->time;
	for (int j = 0; j < v->wheels; j++) {
		r->hist_f[r->hist_next][j] = (float)v->wheel[j].force;
		r->hist_max = fmax(r->hist_max, v->wheel[j].force);
	}
	r->hist_next = (r->hist_next + 1) % FORCE_HISTORY;
	if (r->hist_count < FORCE_HISTORY)
		r->hist_count++;
}

/* The exaggeration and the colour and chart ranges, from the first frame. */
static void renderer_scales(render_renderer *r, const render_snapshot *snap)
{
	frame_scales *s = &r->scales;
	/* the larger of the first field and the steady state it tends to, so a
	 * run that starts from rest keeps its scales as the wave builds up */
	double peak = fmax(fabs(snap->metrics.max_deflection), 1e-7);
	double up = fmax(snap->metrics.max_uplift, 0.0);
	for (int i = 0; snap->has_ref && i < snap->count; i++) {
		peak = fmax(peak, snap->w_ref[i]);
		up = fmax(up, -snap->w_ref[i]);
	}
	double ppm = r->def.width / (snap->to - snap->from);
	double frame_m = r->def.height / ppm;
	if (r->def.exaggeration > 0.0)
		s->scene.exaggeration = r->def.exaggeration;
	else
		s->scene.exaggeration =
		    fmax(1.0, ticks_floor125(AUTO_PEAK_FRACTION * frame_m / peak));
	double lo, hi, step;
	ticks_range(rw_m_to_mm(-fmax(0.12 * peak, up)), rw_m_to_mm(peak), 5, &lo, &hi, &step);
	s->scene.w_lo = rw_mm_to_m(lo);
	s->scene.w_hi = rw_mm_to_m(hi);
	/* a coupled vehicle's forces vary about the first frame's: room for
	 * half as much again */
	double room = snap->vehicle.coupled ? 1.5 : 1.08;
	ticks_range(rw_m_to_mm(-fmax(0.15 * peak, 1.1 * up)), rw_m_to_mm(room * peak), 4,
	            &s->chart_lo, &s->chart_hi, &s->chart_step);
	vehicle_scales(r, snap, frame_m);
	s->set = true;
}

/* One frame: the scene's camera and vertices, drawn and resolved by the
 * backend, then the overlay on the image. */
render_status render_renderer_draw(render_renderer *r, const render_snapshot *snap,
                                   render_image *img, render_frame_info *info)
{
	if (img->width != r->def.width || img->height != r->def.height)
		return RENDER_ERR_RANGE;
	if (!backend_bind(r->be))
		return RENDER_ERR_GL;
	if (!r->scales.set)
		renderer_scales(r, snap);
	renderer_history(r, snap);
	scene_camera_make(&r->cam, &r->def, snap);
	scene_build(&r->mesh, &r->def, &r->scales.scene, snap);
	backend_draw(r->be, &r->mesh, &r->cam, &r->look);
	backend_resolve(r->be, r->def.supersample, img);
	render_frame_info local;
	overlay_draw(r, snap, img, info ? info : &local);
	return RENDER_OK;
}
