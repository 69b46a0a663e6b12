/* railwave renderer: the whole scene of one frame, rebuilt into the one
 * vertex array made at creation: no allocation, and a backend can draw it
 * in two calls (opaque, then translucent). */
#include "scene/mesh.h"

#include <math.h>

/* The span of track the camera sees, relative to the leading wheel: the
 * samples in the side view; from above, straight track on to the horizon
 * beyond them and beyond the trackside camera. */
static void scene_span(const render_def *def, const render_snapshot *snap, double *a, double *b)
{
	if (def->camera == RENDER_CAMERA_SIDE) {
		*a = snap->from;
		*b = snap->to;
	} else {
		double c =
		    def->camera == RENDER_CAMERA_PERSPECTIVE ? def->camera_x - snap->position : 0.0;
		*a = fmin(snap->from, c) - SCENE_FAR_TRACK;
		*b = fmax(snap->to, c) + SCENE_FAR_TRACK;
	}
}

/* Sized for the worst case of every builder, so the buffer is made once:
 * both rails and the ballast on every sample; sleepers at the densest
 * spacing drawn (5 cm) over the far track on both sides plus 200 m for the
 * samples and the trackside camera's distance from them; the most wheels,
 * coupled or not. */
size_t scene_vertex_capacity(const render_def *def)
{
	(void)def;
	size_t segs = RENDER_SAMPLES + 2;
	size_t rails = 2 * segs * (2 * 5 + 1) * 6;
	size_t ballast = segs * 3 * 6 + 6;
	size_t sleepers = (size_t)((2.0 * SCENE_FAR_TRACK + 200.0) / 0.05) * 5 * 6;
	size_t wheels =
	    (size_t)RW_MAX_WHEELS * 2 * SCENE_WHEEL_SEGS * 4 * 6 + RW_MAX_WHEELS * 2 * 30;
	size_t vehicle = (size_t)RW_MAX_WHEELS * (3 * 30 + 40 * 6 + 200);
	/* a coupled vehicle's profiled tyres (two quads a sample, both wheels
	 * of an axle) and its springs (six a wheel at most: two primary, and
	 * a bogie's four secondary; eight boxes each) */
	size_t coupled =
	    (size_t)RW_MAX_WHEELS * (2 * (RENDER_TYRE_SAMPLES + 2) * 2 * 6 + 6 * 8 * 30);
	return rails + ballast + sleepers + wheels + vehicle + coupled + 1024;
}

/* Track first, then the vehicle with its bodies last: the views from above
 * draw the bodies translucent (alpha 150 of 255) over the bogies and rails
 * they would hide; the side view keeps them opaque. */
void scene_build(scene_mesh *mesh, const render_def *def, const scene_scales *scales,
                 const render_snapshot *snap)
{
	builder b = {mesh->v, 0, mesh->cap, def, scales, snap};
	double a, e;
	scene_span(def, snap, &a, &e);
	scene_track_build(&b, a, e);
	size_t body_first = 0;
	scene_vehicle_build(&b, &body_first);
	mesh->count = b.n;
	bool see_through = def->camera != RENDER_CAMERA_SIDE;
	if (see_through)
		for (size_t i = body_first; i < b.n; i++)
			mesh->v[i].c[3] = 150;
	mesh->opaque = see_through ? body_first : b.n;
}
