/* railwave renderer: the module the program loads when it renders.
 *
 * The renderer links OSMesa and with it LLVM, some 27 libraries and tens of
 * megabytes, which a command that only computes must not pay for at
 * start-up. So it is built as a module, railwave-render.so, that exports one
 * symbol: a table of the functions of render.h the program calls. The
 * program opens it with dlopen when a command needs it (render, sweep
 * --png, the explorer's r) and calls through the table; everything else in
 * render.h that the program uses before that (the defaults, the camera
 * names, the limits) is header-only.
 *
 * Only plain data crosses: snapshots of the solver are taken in the program
 * (api/snapshot.c), so the module never touches the program's objects, and
 * its own copy of the few pure core functions it uses cannot disagree with
 * them. The table carries the ABI version, the core's version and the sizes
 * of the table and of the structures it passes, so a module built from
 * other headers is refused, not crashed into.
 */
#ifndef RAILWAVE_RENDER_MODULE_H
#define RAILWAVE_RENDER_MODULE_H

#include "render.h"

#define RENDER_MODULE_ABI    3 /* 3: render_encoder_def grew the GIF and the video */
#define RENDER_MODULE_FILE   "railwave-render.so"
#define RENDER_MODULE_SYMBOL "railwave_render_module"

typedef struct render_api {
	int abi;             /* RENDER_MODULE_ABI */
	size_t sizes[8];     /* RENDER_API_SIZES: of the table and what it passes */
	const char *version; /* of the module's librailwave headers, RW_VERSION_STRING */

	const char *(*status_message)(render_status status);

	render_status (*renderer_create)(render_renderer **out, const render_def *def, char *err,
	                                 size_t cap);
	void (*renderer_destroy)(render_renderer *r);
	const char *(*renderer_gl_info)(const render_renderer *r);
	render_status (*renderer_draw)(render_renderer *r, const render_snapshot *snap,
	                               render_image *img, render_frame_info *info);

	render_status (*encoder_create)(render_encoder **out, const render_encoder_def *def,
	                                char *err, size_t cap);
	render_image *(*encoder_acquire)(render_encoder *enc);
	void (*encoder_submit)(render_encoder *enc, render_image *img);
	void (*encoder_release)(render_encoder *enc, render_image *img);
	int (*encoder_done)(render_encoder *enc);
	render_status (*encoder_finish)(render_encoder *enc, char *err, size_t cap);
	void (*encoder_destroy)(render_encoder *enc);

	render_status (*recorder_create)(render_recorder **out, const char *dir,
	                                 const render_def *def, double seconds, char *err,
	                                 size_t cap);
	bool (*recorder_wants)(render_recorder *rec, double t);
	double (*recorder_next_time)(const render_recorder *rec);
	bool (*recorder_push)(render_recorder *rec, const render_snapshot *snap);
	void (*recorder_progress_get)(render_recorder *rec, render_recorder_progress *out);
	render_status (*recorder_finish)(render_recorder *rec, bool abandon, char *err, size_t cap);

	render_status (*plot_write)(const char *path, const render_plot_def *def, char *err,
	                            size_t cap);
} render_api;

/* The sizes a caller compiled with, to compare with api->sizes. */
#define RENDER_API_SIZES                                                                           \
	{                                                                                          \
		sizeof(render_api), sizeof(render_def), sizeof(render_snapshot),                   \
		    sizeof(render_image), sizeof(render_series), sizeof(render_recorder_progress), \
		    sizeof(render_panel), sizeof(render_plot_def)                                  \
	}

typedef const render_api *(*render_module_fn)(void);

/* The module's one exported symbol. */
__attribute__((visibility("default"))) const render_api *railwave_render_module(void);

#endif
