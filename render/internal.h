/* railwave renderer: the renderer's parts, shared by its files only.
 *
 * The layout of render/, and what each folder may depend on:
 *   image/    CPU raster on render_image: canvas (shapes), text (FreeType),
 *             chart, png (libpng, APNG), plot (the sweep figure); no GL
 *   scene/    the 3D scene as plain data: matrices, cameras, light and sky,
 *             the colour map, the geometry builders (scene/scene.h); libc,
 *             libm and the core's public header only, no GL
 *   backend/  what draws the scene: osmesa.c (the program's), null.c (the
 *             tests', sky only), resolve.c (the box filter both share); the
 *             only place with GL (backend/backend.h)
 *   frame/    snapshot, renderer (creation, scales, the draw call),
 *             overlay (the flat layers over the scene), encoder and
 *             recorder (threads); image/, scene/ and the backend interface
 *
 * A frame: renderer.c fixes the scales at the first snapshot, scene/ makes
 * the camera and rebuilds the vertices, the backend draws them and
 * resolves into the image, the overlay draws over it.
 */
#ifndef RAILWAVE_RENDER_INTERNAL_H
#define RAILWAVE_RENDER_INTERNAL_H

#include "render.h"
#include "backend/backend.h"
#include "image/text.h"
#include "scene/scene.h"

#include <stddef.h>

/* Font size indices (text_font sizes). */
enum { FONT_TITLE, FONT_LABEL, FONT_SMALL, FONT_TICK, FONT_SIZES };

/* Frames of contact force history kept: 3.4 s at 30 fps in slow motion x20,
 * more than the inset's last second shows at any rate offered. */
#define FORCE_HISTORY 2048

/* The frame's scales, fixed at the first frame so an animation keeps them. */
typedef struct frame_scales {
	bool set;
	scene_scales scene;                    /* exaggeration, colour bar range */
	double chart_lo, chart_hi, chart_step; /* mm, the inset's w axis */
} frame_scales;

struct render_renderer {
	render_def def;
	int rw, rh; /* render size: output size times supersample */
	backend *be;
	text_font *font;
	char gl_info[192];
	frame_scales scales;
	scene_mesh mesh; /* the vertex buffer, made once */
	scene_camera cam;
	scene_look look;
	double scratch[2 * RENDER_SAMPLES + 64];
	double xi[RENDER_SAMPLES];
	double wmm[RENDER_SAMPLES];
	double wref_mm[RENDER_SAMPLES];
	/* the coupled vehicle's contact forces of the frames drawn so far (a
	 * ring of FORCE_HISTORY frames), for the inset's F(t) */
	int hist_count, hist_next;
	double hist_t[FORCE_HISTORY];
	float hist_f[FORCE_HISTORY][RW_MAX_WHEELS]; /* N */
	double hist_max;                            /* N, the largest force drawn so far */
	double hx[FORCE_HISTORY], hy[FORCE_HISTORY];
	double hscratch[2 * FORCE_HISTORY + 64];
};

/* ---- frame/overlay.c */
/* The flat layers over the resolved scene; fills info with where the
 * markers were put. */
void overlay_draw(render_renderer *r, const render_snapshot *snap, render_image *img,
                  render_frame_info *info);

#endif
