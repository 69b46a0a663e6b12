/* railwave renderer, scene/: the 3D scene as plain data, with no GL.
 *
 * What lives here: the matrices (mat.h), the cameras (camera.c: the
 * projection and view of each render_camera, the side view's scale and
 * projecting a world point to output pixels), the light and the sky
 * (look.c), the colour map of the deflection (colormap.c), and the
 * geometry: one array of scene_vertex rebuilt every frame by the track
 * (track.c) and vehicle (vehicle.c) builders on the primitives of mesh.h,
 * ordered by geometry.c.
 *
 * What it may depend on: libc, libm, the core's public header and the
 * plain types of render.h; never GL, FreeType or libpng, so all of it is
 * tested without a display or OSMesa (tests/render/test_scene.c). The
 * backends (backend/) draw what it describes; the overlay (frame/) marks
 * the points it projects.
 *
 * World coordinates: metres relative to the leading wheel (so floats keep
 * millimetres anywhere on a long run); x along the track, + ahead; y up,
 * 0 at the rail foot at rest; z across the track, + towards the side
 * camera. The deflection w is positive downward and is drawn downward.
 */
#ifndef RAILWAVE_RENDER_SCENE_H
#define RAILWAVE_RENDER_SCENE_H

#include "render.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* World dimensions the overlay and the tests share with the builders, m. */
#define SCENE_RAIL_Z  0.80  /* rail centres at +-0.80 (1520 mm gauge + head) */
#define SCENE_RAIL_H  0.18  /* R65 rail height */
#define SCENE_HEAD_W  0.075 /* rail head width */
#define SCENE_WHEEL_R 0.625 /* 1250 mm wheels */

/* One vertex of the scene: position, normal, colour (28 bytes, the layout
 * the backend's vertex arrays read). */
typedef struct scene_vertex {
	float p[3];
	float n[3];
	uint8_t c[4];
} scene_vertex;

/* The scales the geometry is drawn at, fixed at the first frame so an
 * animation keeps them. */
typedef struct scene_scales {
	double exaggeration; /* displayed w = exaggeration * w */
	double w_lo, w_hi;   /* m, the ends of the colour map */
	/* coupled vehicle: the irregularities, the wheels and every contact
	 * are drawn at exaggeration like w; the bodies' and bogies' own motion
	 * since the reference at vehicle_exaggeration (0: exaggeration), their
	 * springs between them */
	double vehicle_exaggeration;
	bool has_ref; /* the reference below is set (scene_vehicle_reference) */
	double ref_contact[RW_MAX_WHEELS];     /* m, each wheel's contact compression */
	double ref_wheel_z[RW_MAX_WHEELS];     /* m, each wheelset's displacement */
	double ref_bogie_z[RW_MAX_WHEELS];     /* m, each bogie's bounce */
	double ref_bogie_pitch[RW_MAX_WHEELS]; /* rad */
	double ref_secondary[RW_MAX_WHEELS];   /* m, each bogie's secondary spring's */
} scene_scales;

/* Where the vehicle is drawn (world m, relative to the leading wheel). */
typedef struct scene_pose {
	int wheels, bogies, bodies;
	double wheel_x[RW_MAX_WHEELS], wheel_y[RW_MAX_WHEELS];          /* centres */
	int bogie_first[RW_MAX_WHEELS], bogie_last[RW_MAX_WHEELS];      /* its wheels */
	double bogie_front[RW_MAX_WHEELS], bogie_back[RW_MAX_WHEELS];   /* frame line at
	                                                                   its end wheels */
	double body_front_x[RW_MAX_WHEELS], body_back_x[RW_MAX_WHEELS]; /* ends */
	double body_front_y[RW_MAX_WHEELS], body_back_y[RW_MAX_WHEELS]; /* base line */
	int body_first[RW_MAX_WHEELS], body_last[RW_MAX_WHEELS];        /* its bogies */
	double body_height;                                             /* m, base to roof */
} scene_pose;

/* One frame's camera. */
typedef struct scene_camera {
	double proj[16], view[16]; /* column-major (mat.h) */
	double mvp[16];            /* proj view: world to clip */
	double px_per_m;           /* side camera: px per m on both axes; 0 otherwise */
	int width, height;         /* px of the output frame */
} scene_camera;

/* How the scene is lit and what lies behind it. */
typedef struct scene_look {
	float light_dir[4];            /* world, w = 0: a directional light */
	float ambient[4], diffuse[4];  /* of the light; no specular, no global ambient */
	float sky_low[3], sky_high[3]; /* the sky at the frame's bottom and top edges */
	bool haze;                     /* fog the far track into the horizon */
	float haze_colour[4];
	float haze_start, haze_end; /* m from the eye, linear */
} scene_look;

/* The frame's vertices, in a buffer made once. */
typedef struct scene_mesh {
	scene_vertex *v;
	size_t cap;    /* vertices v holds: scene_vertex_capacity */
	size_t count;  /* this frame's */
	size_t opaque; /* v[0, opaque) are opaque; v[opaque, count) are the car
	                  bodies of the views from above, translucent, drawn last */
} scene_mesh;

/* ---- camera.c */
/* The camera of def.camera for this snapshot. */
void scene_camera_make(scene_camera *cam, const render_def *def, const render_snapshot *snap);
/* Projects a world point to output pixels (origin top left, y down). */
void scene_project(const scene_camera *cam, double x, double y, double z, double out[2]);

/* ---- look.c */
void scene_look_make(scene_look *look, render_camera camera);

/* ---- colormap.c */
/* The colour map of the deflection: t in 0..1 (clamped), "turbo"
 * (A. Mikhailov, Google, 2019; polynomial fit), saturated throughout. */
void scene_colormap(double t, double rgb[3]);

/* ---- track.c */
/* The deflection at xi from the snapshot (linear between samples, 0 outside). */
double scene_w_at(const render_snapshot *snap, double xi);
/* The displayed height of the rails' head top at xi (m, world). */
double scene_rail_top(const scene_scales *scales, const render_snapshot *snap, double xi);

/* ---- vehicle.c */
/* The exaggeration the bodies' and bogies' motion is drawn at. */
double scene_vehicle_exaggeration(const scene_scales *scales);
/* The coupled vehicle's state in snap becomes the reference its motion is
 * drawn from (the first frame: static equilibrium at a run's start). */
void scene_vehicle_reference(scene_scales *scales, const render_snapshot *snap);
/* The vehicle's pose as the builder draws it. */
void scene_vehicle_pose(const render_def *def, const scene_scales *scales,
                        const render_snapshot *snap, scene_pose *pose);
/* The displayed rail irregularity at xi (0 under constant loads). */
double scene_r_at(const render_snapshot *snap, double xi);

/* ---- geometry.c */
/* The most vertices any scene needs (the vertex buffer is made once). */
size_t scene_vertex_capacity(const render_def *def);
/* Rebuilds mesh (count, opaque, the vertices) for this frame. No allocation. */
void scene_build(scene_mesh *mesh, const render_def *def, const scene_scales *scales,
                 const render_snapshot *snap);

#endif
