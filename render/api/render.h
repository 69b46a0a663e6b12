/* railwave renderer: off-screen frames of the deflection wave under a moving
 * locomotive, with OSMesa (no display, no GPU), FreeType and libpng.
 *
 * Built on the core's public header only. The layers, each usable alone:
 *   - render_image, the PNG and APNG writers (render_png_*, render_apng_*);
 *   - render_snapshot: what one frame shows, copied out of a running rw_fe,
 *     so drawing never touches the solver;
 *   - render_renderer: one OSMesa context, a font and the scene builder,
 *     turning a snapshot into an RGB image (3D scene, colour bar, markers,
 *     inset chart, title); the tests link the same renderer with a null
 *     backend in place of OSMesa (render/backend/backend.h);
 *   - render_encoder: a worker thread with a small bounded queue of frame
 *     buffers, allocated up front, that encodes and writes the frames
 *     while the next one renders;
 *   - render_recorder: all of the above behind four calls, for the
 *     explorer's "record the next N seconds" key;
 *   - render_plot_*: the figures of sweep --png (paper Fig. 4 and, for the
 *     coupled vehicle, the forces) and run --png (the time histories),
 *     with the same text and chart code.
 *
 * SI inside (m, s, N, Pa), like the core; the frames speak mm, km/h, kN and
 * MPa, converted in one place (railwave/units.h). w is positive downward and
 * is drawn downward. Every object made by X_create is freed by X_destroy.
 * Nothing here prints or exits: failures return a render_status, with a
 * one-line detail in the object's error text where the caller asks for it.
 */
#ifndef RAILWAVE_RENDER_H
#define RAILWAVE_RENDER_H

#include "railwave/railwave.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <strings.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- status */

/* DejaVu Sans, from Debian's fonts-dejavu-core. */
#define RENDER_DEFAULT_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"

/* X(code, message): every status with its one-line message, one list so
 * the enum and render_status_message cannot drift apart. */
#define RENDER_STATUS_LIST(X)                                                                      \
	X(RENDER_OK, "success")                                                                    \
	X(RENDER_ERR_NOMEM, "out of memory")                                                       \
	X(RENDER_ERR_RANGE, "a size, rate or count outside the supported range")                   \
	/* OSMesa could not create or bind a context */                                            \
	X(RENDER_ERR_GL, "OSMesa (off-screen OpenGL) failed")                                      \
	X(RENDER_ERR_FONT, "the font could not be loaded")                                         \
	/* a file could not be created or written (see errno text) */                              \
	X(RENDER_ERR_IO, "a file could not be written")                                            \
	X(RENDER_ERR_PNG, "the PNG encoder failed")                                                \
	X(RENDER_ERR_THREAD, "a worker thread could not be started")                               \
	X(RENDER_ERR_SOLVER, "the solver state is not finite")                                     \
	X(RENDER_ERR_ENCODE, "the GIF or video encoder failed")

typedef enum render_status {
#define RENDER_STATUS_ENUM_(code, message) code,
	RENDER_STATUS_LIST(RENDER_STATUS_ENUM_)
#undef RENDER_STATUS_ENUM_
	    RENDER_STATUS_COUNT
} render_status;

/* The status's message, one line in English, never NULL ("unknown status"
 * for a value outside the list). */
const char *render_status_message(render_status status);

#define RENDER_MAX_SIZE  8192 /* px, width or height */
#define RENDER_MIN_SIZE  64   /* px */
/* Pixels drawn a frame, width x height x supersample^2: 8K UHD supersampled
 * (7680 x 4320 x 4) fits. Memory grows about 12 bytes a drawn pixel
 * (OpenGL's colour and depth, the filtered frames in flight), so this
 * bounds a render near 2 GB. */
#define RENDER_MAX_PIXELS (1L << 27)
#define RENDER_ERROR_CAP 512  /* bytes of an error text */

/* ----------------------------------------------------------------- image */

/* 8-bit RGB, rows top to bottom, no padding between rows beyond stride. */
typedef struct render_image {
	int width;
	int height;
	size_t stride; /* bytes per row, >= 3 * width */
	uint8_t *px;
} render_image;

render_status render_image_alloc(render_image *img, int width, int height);
void render_image_free(render_image *img);

/* ------------------------------------------------------------ PNG, APNG */

/* A reusable PNG encoder: libpng with a fixed zlib configuration (level 2,
 * filter SUB, no time chunk), so identical images give identical bytes.
 * Its memory (libpng's and zlib's state and the output buffer) comes from
 * arenas allocated once by render_png_create for images up to the given
 * size: encoding allocates nothing. Not shared between threads. */
typedef struct render_png render_png;

render_status render_png_create(render_png **out, int max_width, int max_height);
void render_png_destroy(render_png *png);
/* Encodes img into the encoder's buffer; *data / *size stay valid until
 * the next encode. */
render_status render_png_encode(render_png *png, const render_image *img, const uint8_t **data,
                                size_t *size);
/* Writes `size` bytes to `path` through a temporary name in the same
 * directory and a rename, so `path` is whole or absent. On failure the
 * temporary file is removed and err (cap bytes) says why. */
render_status render_file_write_atomic(const char *path, const uint8_t *data, size_t size,
                                       char *err, size_t cap);
/* Encodes and writes in one call (the sweep plot). */
render_status render_png_write(const char *path, const render_image *img, char *err, size_t cap);

/* An animated PNG written frame by frame: the first frame is also the
 * default image (IDAT), the others fdAT; one shared sequence number for
 * fcTL and fdAT; loops forever. The file is written to a temporary name
 * and renamed by render_apng_finish; render_apng_destroy without finish
 * removes it. */
typedef struct render_apng render_apng;

render_status render_apng_create(render_apng **out, const char *path, int frames, double fps,
                                 char *err, size_t cap);
/* png/size: a whole PNG as render_png_encode makes it. */
render_status render_apng_add(render_apng *apng, const uint8_t *png, size_t size, char *err,
                              size_t cap);
render_status render_apng_finish(render_apng *apng, char *err, size_t cap);
void render_apng_destroy(render_apng *apng);

/* ------------------------------------------------------------ GIF, video */

/* Built only with the meson features gif and video (RENDER_HAVE_GIF,
 * RENDER_HAVE_VIDEO); the limits are header-only, for the program's checks
 * before it renders. */

/* A GIF's delay is in hundredths of a second, and browsers and
 * presentation programs play a delay under 0.02 s as 0.1 s: above 50 fps a
 * GIF would play slower than asked. */
#define RENDER_GIF_MAX_FPS   50.0
#define RENDER_GIF_MAX_FIXED 32 /* colours that must be in the palette */

/* An animated GIF written frame by frame, looping forever, each frame
 * shown for its share of 1/fps rounded to the GIF's 0.01 s so that the
 * whole lasts frames/fps. A 256-colour palette (libimagequant) made from
 * the first frame with the `fixed` colours in it and kept from frame to
 * frame (refined to each, a new one made when a frame's colours are not
 * in it; image/gif.c); every frame is dithered to it. Temporary file
 * renamed by finish, removed by destroy without finish. Buffers are
 * allocated by create. */
typedef struct render_gif render_gif;

render_status render_gif_create(render_gif **out, const char *path, int width, int height,
                                int frames, double fps, const uint8_t (*fixed)[3], int nfixed,
                                char *err, size_t cap);
render_status render_gif_add(render_gif *gif, const render_image *img, char *err, size_t cap);
render_status render_gif_finish(render_gif *gif, char *err, size_t cap);
void render_gif_destroy(render_gif *gif);

/* An MP4 of H.264 in yuv420p (libx264 through libavcodec; BT.709, limited
 * range, tagged so), the frame rate fps, every frame 1/fps long: what
 * browsers and presentation programs play. yuv420p halves the colour
 * resolution, so width and height must be even (RENDER_ERR_RANGE). Same
 * file rules as the GIF; a target that cannot seek (a pipe) gets a
 * fragmented MP4. */
typedef struct render_video render_video;

static inline bool render_video_size_ok(int width, int height)
{
	return width % 2 == 0 && height % 2 == 0;
}

render_status render_video_create(render_video **out, const char *path, int width, int height,
                                  int frames, double fps, char *err, size_t cap);
render_status render_video_add(render_video *video, const render_image *img, char *err, size_t cap);
render_status render_video_finish(render_video *video, char *err, size_t cap);
void render_video_destroy(render_video *video);

/* The video writer is a module of its own, railwave-video.so beside the
 * renderer's, which the encoder loads only for a video: libavcodec and
 * libavformat bring some 120 libraries, which loading the renderer for
 * PNG frames, a GIF or the sweep's plot must not pay for. Its one exported
 * symbol is this table, checked for version and size. */
#define RENDER_VIDEO_MODULE_FILE   "railwave-video.so"
#define RENDER_VIDEO_MODULE_SYMBOL "railwave_video_module"
#define RENDER_VIDEO_ABI           1

typedef struct render_video_api {
	int abi;     /* RENDER_VIDEO_ABI */
	size_t size; /* sizeof(render_video_api) */
	render_status (*create)(render_video **out, const char *path, int width, int height,
	                        int frames, double fps, char *err, size_t cap);
	render_status (*add)(render_video *video, const render_image *img, char *err, size_t cap);
	render_status (*finish)(render_video *video, char *err, size_t cap);
	void (*destroy)(render_video *video);
} render_video_api;

__attribute__((visibility("default"))) const render_video_api *railwave_video_module(void);

/* -------------------------------------------------------------- snapshot */

#define RENDER_SAMPLES 1024 /* deflection samples along the visible track */

/* Samples of a wheel's irregularity around its circumference. */
#define RENDER_TYRE_SAMPLES 180
#define RENDER_MAX_SECTIONS 8 /* car bodies of a coupled vehicle */

/* The coupled vehicle's state (rw_fe_create_coupled), copied with the
 * field; coupled false under constant loads, and nothing else is set. The
 * vehicle is rw_vehicle's: wheel j on bogie j / axles, bogie g under body
 * g / bogies; z downward from the unloaded springs, pitch nose-down. */
typedef struct render_vehicle {
	bool coupled;
	int sections, bogies, axles; /* bodies; bogies per body; axles per bogie */
	int wheels;
	double wheel_radius; /* m */
	double rolled;       /* m, since the wheels started: the s of eta(s) */
	double body_z[RENDER_MAX_SECTIONS], body_pitch[RENDER_MAX_SECTIONS]; /* m, rad */
	double bogie_z[RW_MAX_WHEELS], bogie_pitch[RW_MAX_WHEELS];           /* m, rad */
	rw_wheel_state wheel[RW_MAX_WHEELS]; /* force, compression, static load... */
	bool has_rail_irregularity;          /* r below is not all zero */
	bool has_wheel_irregularity;         /* tyre below is not all zero */
	double r[RENDER_SAMPLES];            /* m, r(x) at the field's samples */
	/* m, eta of wheel j at the point that meets the rail after rolling on
	 * k / RENDER_TYRE_SAMPLES of a turn (k = 0: the contact now) */
	float tyre[RW_MAX_WHEELS][RENDER_TYRE_SAMPLES];
} render_vehicle;

/* Everything one frame shows, copied from the solver. */
typedef struct render_snapshot {
	double time;                  /* s, simulated */
	double position;              /* m, leading wheel on the track */
	double speed;                 /* m/s */
	double from, to;              /* m, sampled span relative to the leading wheel */
	int count;                    /* samples, uniformly from `from` to `to` */
	double w[RENDER_SAMPLES];     /* m, the FE field, downward positive */
	double w_ref[RENDER_SAMPLES]; /* m, exact steady state on the local uniform beam */
	bool has_ref;                 /* false when the steady state does not exist */
	rw_metrics metrics;           /* of the FE field */
	rw_beam beam;                 /* the track under the leading wheel */
	double sleeper_spacing;       /* m, of the track */
	rw_loads loads;               /* wheels and loads at that moment */
	/* the coupled vehicle, when the solver has one */
	render_vehicle vehicle;
} render_snapshot;

/* The span a renderer for this vehicle samples, relative to the leading
 * wheel (m): from the last wheel 7 m behind to 9 m ahead. */
void render_snapshot_span(const rw_loads *vehicle, double *from, double *to);
/* Copies the solver's state (allocates nothing; about a millisecond),
 * the coupled vehicle's with it when the solver has one. RENDER_ERR_SOLVER
 * when the field is not finite. */
render_status render_snapshot_take(render_snapshot *snap, const rw_fe *fe);

/* -------------------------------------------------------------- renderer */

typedef enum render_camera {
	RENDER_CAMERA_SIDE,        /* orthographic side elevation moving with the vehicle */
	RENDER_CAMERA_PERSPECTIVE, /* fixed trackside camera the vehicle drives past */
	RENDER_CAMERA_FOLLOW,      /* 3/4 view from ahead and above, moving with the vehicle */
	RENDER_CAMERA_COUNT
} render_camera;

/* The cameras' names, the defaults and the limits are header-only: the
 * program uses them before it loads the renderer module (render/module.h). */
static inline const char *render_camera_name(render_camera camera)
{
	static const char *const names[RENDER_CAMERA_COUNT] = {"side", "perspective", "follow"};
	return (int)camera >= 0 && camera < RENDER_CAMERA_COUNT ? names[camera] : "?";
}

/* By name ("side", "perspective", "follow", any case); false when unknown. */
static inline bool render_camera_parse(const char *name, render_camera *out)
{
	for (int i = 0; i < RENDER_CAMERA_COUNT; i++)
		if (strcasecmp(name, render_camera_name((render_camera)i)) == 0) {
			*out = (render_camera)i;
			return true;
		}
	return false;
}

typedef struct render_def {
	int width, height;      /* px of the output frames; default 1920 x 1080 */
	double fps;             /* frames per simulated second; default 30 */
	render_camera camera;   /* default side */
	double exaggeration;    /* vertical scale of w; 0: automatic, chosen from the
	                           first frame so its peak spans at most 5 % of the
	                           frame height (side view), rounded down to 1, 2 or
	                           5 x 10^n */
	int supersample;        /* 1 or 2: render at this multiple, box-filter down;
	                           default 2 (antialiasing) */
	int sections;           /* car bodies the bogies are shared among; 0: one */
	double camera_x;        /* m, where the perspective camera stands on the track */
	const char *font_path;  /* NULL: RENDER_DEFAULT_FONT */
	char vehicle_label[64]; /* title: the vehicle's name */
	char season_label[32];  /* title: "summer", "winter", "custom" */
	char track_label[64];   /* title: the track's name */
	/* coupled vehicle: the vertical scale of the bodies' and bogies' own
	 * motion; 0: the exaggeration, at which the rail, its irregularity,
	 * the wheels and their contacts are drawn (automatic, it is also no
	 * larger than keeps the first frame's rail irregularity within 2 % of
	 * the frame height and a wheel's within 12 cm) */
	double vehicle_exaggeration;
	/* simulated time per frame is 1 / (fps slow_motion); 0 or 1: real
	 * time (the title says "slow motion xF" otherwise) */
	double slow_motion;
	/* subtitle: the model that produced the frames; "": the snapshot's
	 * (constant loads or a coupled vehicle) in general words */
	char model_label[200];
} render_def;

static inline render_def render_default_def(void)
{
	render_def d;
	memset(&d, 0, sizeof d);
	d.width = 1920;
	d.height = 1080;
	d.fps = 30.0;
	d.camera = RENDER_CAMERA_SIDE;
	d.exaggeration = 0.0;
	d.supersample = 2;
	d.sections = 0;
	d.font_path = NULL;
	return d;
}

/* What the renderer drew where, for the sidecar and the tests. Pixel
 * coordinates of the output frame, origin top left, y down. */
typedef struct render_frame_info {
	double exaggeration;    /* the factor printed on the frame */
	double px_per_m;        /* side camera: horizontal and vertical scale; 0 otherwise */
	double rail_rest_y;     /* px, top of the near rail's head where w = 0 (side) */
	double deepest_px[2];   /* px, the near rail's head top above the deepest point */
	double lag_marker_x;    /* px, where the deepest-point marker stands */
	double uplift_marker_x; /* px, where the uplift marker stands */
	double lead_x;          /* px, the leading wheel's contact point */
	/* the factor printed for the bodies' and bogies' motion (the
	 * exaggeration when there is none of their own) */
	double vehicle_exaggeration;
	/* px, the centre of each car body's near side, as drawn */
	double body_px[RENDER_MAX_SECTIONS][2];
	int bodies;
	/* coupled: wheels drawn off the rail (no force or an open contact) */
	int lifted;
} render_frame_info;

typedef struct render_renderer render_renderer;

/* Creates the OSMesa context (RGBA, 24-bit depth) and loads the font;
 * RENDER_ERR_GL or RENDER_ERR_FONT with a one-line reason in err. The
 * context is current in the creating thread only: draw from that thread. */
render_status render_renderer_create(render_renderer **out, const render_def *def, char *err,
                                     size_t cap);
void render_renderer_destroy(render_renderer *r);
/* "4.5 (Compatibility Profile) Mesa 22.3.6, llvmpipe (...)". */
const char *render_renderer_gl_info(const render_renderer *r);
/* Draws the snapshot into img (def.width x def.height). No allocation. */
render_status render_renderer_draw(render_renderer *r, const render_snapshot *snap,
                                   render_image *img, render_frame_info *info);

/* --------------------------------------------------------------- encoder */

/* Frames numbered from 0 are written as DIR/frame_00000.png ... each under
 * a temporary name and renamed, and optionally appended to an APNG, a GIF
 * and an MP4, all encoded in the worker thread. The
 * queue holds `depth` image buffers made up front: acquire one, draw into
 * it, submit it; acquire blocks while the worker is behind. */
typedef struct render_encoder render_encoder;

typedef struct render_encoder_def {
	const char *dir;  /* NULL: no PNG frames */
	const char *apng; /* NULL: no animated PNG */
	int width, height;
	int frames; /* how many will be submitted (the APNG declares it) */
	double fps;
	int depth;         /* buffers in the queue, 2..16; 0: 3 */
	const char *gif;   /* NULL: no animated GIF (RENDER_ERR_RANGE in a build without) */
	const char *video; /* NULL: no MP4 video (likewise) */
} render_encoder_def;

render_status render_encoder_create(render_encoder **out, const render_encoder_def *def, char *err,
                                    size_t cap);
/* NULL once the worker has failed (the error is kept for finish). */
render_image *render_encoder_acquire(render_encoder *enc);
void render_encoder_submit(render_encoder *enc, render_image *img);
/* Gives back an acquired buffer without encoding it: a frame whose drawing
 * failed is not written. */
void render_encoder_release(render_encoder *enc, render_image *img);
/* Frames written so far. */
int render_encoder_done(render_encoder *enc);
/* Waits for the queue, finishes the APNG, the GIF and the MP4, joins the
 * worker and reports the first failure (err: one line, with the file and
 * the system's reason). A
 * frame whose write failed leaves no file; frames written before it stay. */
render_status render_encoder_finish(render_encoder *enc, char *err, size_t cap);
/* Stops after the frame in progress; removes an unfinished APNG. */
void render_encoder_destroy(render_encoder *enc);

/* -------------------------------------------------------------- recorder */

/* For the explorer: records the next `seconds` of simulated time of a live
 * solver to DIR/frame_*.png in the background. After each of its solver
 * steps the explorer asks render_recorder_wants with the simulated time;
 * when a frame is due it takes a snapshot (render_snapshot_take, about a
 * millisecond, in the explorer's thread: only plain data crosses into the
 * renderer) and pushes it, which copies it into a bounded queue and
 * returns at once; a worker thread with its own OSMesa context renders and
 * encodes. When the worker is behind and the queue is full the frame is
 * dropped and counted, never waited for, so the explorer stays
 * responsive. */
typedef struct render_recorder render_recorder;

typedef struct render_recorder_progress {
	int frames;  /* to record in all */
	int queued;  /* snapshots taken so far */
	int written; /* frames on disk */
	int dropped; /* snapshots skipped because the queue was full */
	bool done;   /* every frame written, or failed */
	render_status status;
	char error[RENDER_ERROR_CAP]; /* when status is not RENDER_OK */
} render_recorder_progress;

/* def: size, fps, camera, labels (render_default_def() then override);
 * dir must exist and is written without checks for other files. */
render_status render_recorder_create(render_recorder **out, const char *dir, const render_def *def,
                                     double seconds, char *err, size_t cap);
/* True when the frame at simulated time t (s) is due. The clock starts at
 * the first call after the worker has made its context: no frame is lost
 * to the renderer's start. From the pushing thread only. */
bool render_recorder_wants(render_recorder *rec, double t);
/* The simulated time of the next frame; NAN before the clock starts or
 * after the last frame. */
double render_recorder_next_time(const render_recorder *rec);
/* Queues a copy of the due frame's snapshot. True while the recorder
 * still wants frames. */
bool render_recorder_push(render_recorder *rec, const render_snapshot *snap);
void render_recorder_progress_get(render_recorder *rec, render_recorder_progress *out);
/* Waits for the queued frames (or abandons them when `abandon`), joins the
 * worker and frees everything; returns the first failure. */
render_status render_recorder_finish(render_recorder *rec, bool abandon, char *err, size_t cap);

/* ----------------------------------------------------------------- plots */

/* One line of a plot: data in the panel's units, a style, a legend text. */
typedef struct render_series {
	/* legend text, e.g. "A, summer 24 MPa" or "wheel 3": room for a vehicle
	 * name (31), a season (15) and any %g */
	char label[96];
	int count;
	const double *x;
	const double *y;
	int colour;  /* index into the plots' palette (RENDER_PLOT_COLOURS, cycled) */
	bool dashed; /* a dashed line */
	int marker;  /* -1: none; 0 disc, 1 square, 2 triangle, 3 diamond at every point */
	/* a band from band_lo[k] to band_hi[k] at x[k], shaded in the line's
	 * colour under it (mean +/- std); NULL: none */
	const double *band_lo, *band_hi;
} render_series;

#define RENDER_PLOT_COLOURS    12
#define RENDER_PLOT_MAX_PANELS 6

/* One chart of a figure: its axes' titles (with units) and its lines. The
 * y axis spans the data and, unless y_from_data, zero. */
typedef struct render_panel {
	const char *xlabel, *ylabel;
	const render_series *series;
	int count;
	bool y_from_data; /* the y range from the data alone (a force around its static value) */
} render_panel;

/* A figure of 1 to RENDER_PLOT_MAX_PANELS panels in `columns` columns,
 * under a title and a subtitle (may be NULL; the model and its fixed
 * inputs, broken into two lines after a "; " when too wide), with the
 * legend of the first panel's series (all panels' lines share it: series
 * i of every panel has its style) right of the panels. */
typedef struct render_plot_def {
	int width, height; /* px */
	const char *title, *subtitle;
	const char *legend_title; /* NULL: none */
	int columns;
	const render_panel *panels;
	int count;
} render_plot_def;

/* Where a panel was drawn: its plot area in px (origin top left, y down)
 * and the data range it spans, so a test can find a curve. */
typedef struct render_plot_box {
	double x0, y0, x1, y1;
	double xmin, xmax, ymin, ymax;
} render_plot_box;

/* Draws the figure into img (def->width x def->height, allocated by the
 * caller); boxes (may be NULL) receives def->count boxes. */
render_status render_plot_draw(render_image *img, const render_plot_def *def,
                               render_plot_box *boxes, char *err, size_t cap);
/* Draws and writes it to path (PNG), whole or not at all. */
render_status render_plot_write(const char *path, const render_plot_def *def, char *err,
                                size_t cap);

#ifdef __cplusplus
}
#endif
#endif
