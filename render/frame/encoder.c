/* railwave renderer: frames encoded and written on a worker thread while
 * the next one renders. The buffers are made once; the queue is a ring of
 * indices under one mutex. Every output of one frame (its PNG, the APNG,
 * the GIF, the MP4) is made in that thread, one after the other. */
#define _GNU_SOURCE /* dladdr */
#include "render.h"
#include "scene/scene.h"

#include <dlfcn.h>

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define ENCODER_MAX_DEPTH 16

struct render_encoder {
	char dir[4096];
	char apng_path[4096];
	bool has_dir, has_apng;
	int width, height, frames, depth;
	double fps;
	render_image imgs[ENCODER_MAX_DEPTH];
	int free_list[ENCODER_MAX_DEPTH], free_count;
	int ready[ENCODER_MAX_DEPTH], ready_head, ready_count;
	int submitted, written;
	bool stop, failed, started;
	render_status status;
	char error[RENDER_ERROR_CAP];
	render_png *png;
	render_apng *apng;
	render_gif *gif;              /* NULL: none */
	render_video *video;          /* NULL: none */
	const render_video_api *vapi; /* the video module's table, with video */
	pthread_mutex_t mu;
	pthread_cond_t cv;
	pthread_t thread;
};

static int enc_index_of(const render_encoder *e, const render_image *img)
{
	for (int i = 0; i < e->depth; i++)
		if (&e->imgs[i] == img)
			return i;
	return -1;
}

/* Encodes and writes frame `number` from buffer i (worker thread, no lock). */
static render_status enc_write(render_encoder *e, int i, int number, char *err, size_t cap)
{
	const uint8_t *data;
	size_t size;
	render_status st = RENDER_OK;
#ifdef RENDER_HAVE_GIF
	if (e->gif)
		st = render_gif_add(e->gif, &e->imgs[i], err, cap);
#endif
#ifdef RENDER_HAVE_VIDEO
	if (st == RENDER_OK && e->video)
		st = e->vapi->add(e->video, &e->imgs[i], err, cap);
#endif
	if (st != RENDER_OK || (!e->has_dir && !e->has_apng))
		return st; /* no PNG wanted: not encoded */
	st = render_png_encode(e->png, &e->imgs[i], &data, &size);
	if (st != RENDER_OK) {
		snprintf(err, cap, "encoding frame %d: %s", number, render_status_message(st));
		return st;
	}
	if (e->has_dir) {
		char path[4200];
		snprintf(path, sizeof path, "%s/frame_%05d.png", e->dir, number);
		st = render_file_write_atomic(path, data, size, err, cap);
		if (st != RENDER_OK)
			return st;
	}
	if (e->has_apng)
		st = render_apng_add(e->apng, data, size, err, cap);
	return st;
}

static void *enc_worker(void *arg)
{
	render_encoder *e = arg;
	pthread_mutex_lock(&e->mu);
	for (;;) {
		while (e->ready_count == 0 && !e->stop)
			pthread_cond_wait(&e->cv, &e->mu);
		if (e->ready_count == 0)
			break;
		int i = e->ready[e->ready_head];
		int number = e->written;
		bool failed = e->failed;
		pthread_mutex_unlock(&e->mu);
		char err[RENDER_ERROR_CAP] = "";
		render_status st = failed ? RENDER_OK : enc_write(e, i, number, err, sizeof err);
		pthread_mutex_lock(&e->mu);
		e->ready_head = (e->ready_head + 1) % ENCODER_MAX_DEPTH;
		e->ready_count--;
		e->free_list[e->free_count++] = i;
		if (st != RENDER_OK && !e->failed) {
			e->failed = true;
			e->status = st;
			snprintf(e->error, sizeof e->error, "%s", err);
		}
		if (!e->failed)
			e->written++;
		pthread_cond_broadcast(&e->cv);
	}
	pthread_mutex_unlock(&e->mu);
	return NULL;
}

#ifdef RENDER_HAVE_GIF
/* The colour map's colours, so that a GIF's palette holds the scale the
 * rails are read against (RENDER_GIF_MAX_FIXED samples of it, rounded as
 * the colour bar is drawn). */
static void enc_colormap_samples(uint8_t (*out)[3], int n)
{
	for (int i = 0; i < n; i++) {
		double rgb[3];
		scene_colormap((i + 0.5) / n, rgb);
		for (int k = 0; k < 3; k++)
			out[i][k] = (uint8_t)lround(255.0 * rgb[k]);
	}
}
#endif

#ifdef RENDER_HAVE_VIDEO
/* The video module, railwave-video.so beside the file this code is in (the
 * renderer's module); loaded once and kept. NULL with err filled. */
static const render_video_api *enc_video_module(char *err, size_t cap)
{
	Dl_info info;
	char path[4200];
	if (!dladdr((void *)(uintptr_t)enc_video_module, &info) || !info.dli_fname) {
		snprintf(err, cap, "cannot find where the renderer module is");
		return NULL;
	}
	const char *slash = strrchr(info.dli_fname, '/');
	if (slash)
		snprintf(path, sizeof path, "%.*s/%s", (int)(slash - info.dli_fname),
		         info.dli_fname, RENDER_VIDEO_MODULE_FILE);
	else
		snprintf(path, sizeof path, "./%s", RENDER_VIDEO_MODULE_FILE);
	void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
	if (!h) {
		const char *why = dlerror();
		snprintf(err, cap, "cannot load the video writer: %s", why ? why : path);
		return NULL;
	}
	const render_video_api *(*fn)(void);
	*(void **)&fn = dlsym(h, RENDER_VIDEO_MODULE_SYMBOL);
	const render_video_api *api = fn ? fn() : NULL;
	if (!api || api->abi != RENDER_VIDEO_ABI || api->size != sizeof *api) {
		snprintf(err, cap,
		         "'%s' is not the video writer of this renderer (rebuild and "
		         "reinstall both)",
		         path);
		dlclose(h);
		return NULL;
	}
	return api;
}
#endif

/* The GIF and the MP4, when asked for and built. */
static render_status enc_create_formats(render_encoder *e, const render_encoder_def *def, char *err,
                                        size_t cap)
{
	render_status st = RENDER_OK;
	if (def->gif) {
#ifdef RENDER_HAVE_GIF
		uint8_t fixed[RENDER_GIF_MAX_FIXED][3];
		enc_colormap_samples(fixed, RENDER_GIF_MAX_FIXED);
		st = render_gif_create(&e->gif, def->gif, def->width, def->height, def->frames,
		                       def->fps, (const uint8_t(*)[3])fixed, RENDER_GIF_MAX_FIXED,
		                       err, cap);
#else
		snprintf(err, cap, "this renderer module was built without GIF output");
		st = RENDER_ERR_RANGE;
#endif
	}
	if (st == RENDER_OK && def->video) {
#ifdef RENDER_HAVE_VIDEO
		e->vapi = enc_video_module(err, cap);
		st = e->vapi ? e->vapi->create(&e->video, def->video, def->width, def->height,
		                               def->frames, def->fps, err, cap)
		             : RENDER_ERR_IO;
#else
		snprintf(err, cap, "this renderer module was built without video output");
		st = RENDER_ERR_RANGE;
#endif
	}
	return st;
}

render_status render_encoder_create(render_encoder **out, const render_encoder_def *def, char *err,
                                    size_t cap)
{
	*out = NULL;
	int depth = def->depth ? def->depth : 3;
	if (depth < 2 || depth > ENCODER_MAX_DEPTH || def->frames < 1) {
		snprintf(err, cap, "internal error: encoder depth %d, %d frames", depth,
		         def->frames);
		return RENDER_ERR_RANGE;
	}
	render_encoder *e = calloc(1, sizeof *e);
	if (!e)
		return RENDER_ERR_NOMEM;
	pthread_mutex_init(&e->mu, NULL);
	pthread_cond_init(&e->cv, NULL);
	e->has_dir = def->dir != NULL;
	e->has_apng = def->apng != NULL;
	snprintf(e->dir, sizeof e->dir, "%s", def->dir ? def->dir : "");
	snprintf(e->apng_path, sizeof e->apng_path, "%s", def->apng ? def->apng : "");
	e->width = def->width;
	e->height = def->height;
	e->frames = def->frames;
	e->fps = def->fps;
	e->depth = depth;
	render_status st = render_png_create(&e->png, def->width, def->height);
	for (int i = 0; st == RENDER_OK && i < depth; i++) {
		st = render_image_alloc(&e->imgs[i], def->width, def->height);
		e->free_list[e->free_count++] = i;
	}
	if (st != RENDER_OK)
		snprintf(err, cap, "frame buffers: %s", render_status_message(st));
	if (st == RENDER_OK && e->has_apng)
		st = render_apng_create(&e->apng, e->apng_path, def->frames, def->fps, err, cap);
	if (st == RENDER_OK)
		st = enc_create_formats(e, def, err, cap);
	if (st == RENDER_OK) {
		if (pthread_create(&e->thread, NULL, enc_worker, e) != 0) {
			snprintf(err, cap, "cannot start the encoder thread");
			st = RENDER_ERR_THREAD;
		} else {
			e->started = true;
		}
	}
	if (st != RENDER_OK) {
		render_encoder_destroy(e);
		return st;
	}
	*out = e;
	return RENDER_OK;
}

render_image *render_encoder_acquire(render_encoder *e)
{
	pthread_mutex_lock(&e->mu);
	while (e->free_count == 0 && !e->failed)
		pthread_cond_wait(&e->cv, &e->mu);
	render_image *img = NULL;
	if (!e->failed)
		img = &e->imgs[e->free_list[--e->free_count]];
	pthread_mutex_unlock(&e->mu);
	return img;
}

void render_encoder_submit(render_encoder *e, render_image *img)
{
	int i = enc_index_of(e, img);
	if (i < 0)
		return;
	pthread_mutex_lock(&e->mu);
	e->ready[(e->ready_head + e->ready_count) % ENCODER_MAX_DEPTH] = i;
	e->ready_count++;
	e->submitted++;
	pthread_cond_broadcast(&e->cv);
	pthread_mutex_unlock(&e->mu);
}

void render_encoder_release(render_encoder *e, render_image *img)
{
	int i = enc_index_of(e, img);
	if (i < 0)
		return;
	pthread_mutex_lock(&e->mu);
	e->free_list[e->free_count++] = i;
	pthread_cond_broadcast(&e->cv);
	pthread_mutex_unlock(&e->mu);
}

int render_encoder_done(render_encoder *e)
{
	pthread_mutex_lock(&e->mu);
	int n = e->written;
	pthread_mutex_unlock(&e->mu);
	return n;
}

static void enc_join(render_encoder *e)
{
	if (!e->started)
		return;
	pthread_mutex_lock(&e->mu);
	e->stop = true;
	pthread_cond_broadcast(&e->cv);
	pthread_mutex_unlock(&e->mu);
	pthread_join(e->thread, NULL);
	e->started = false;
}

render_status render_encoder_finish(render_encoder *e, char *err, size_t cap)
{
	enc_join(e);
	if (e->failed) {
		snprintf(err, cap, "%s", e->error);
		return e->status;
	}
	render_status st = RENDER_OK;
	if (e->has_apng)
		st = render_apng_finish(e->apng, err, cap);
#ifdef RENDER_HAVE_GIF
	if (st == RENDER_OK && e->gif)
		st = render_gif_finish(e->gif, err, cap);
#endif
#ifdef RENDER_HAVE_VIDEO
	if (st == RENDER_OK && e->video)
		st = e->vapi->finish(e->video, err, cap);
#endif
	return st;
}

void render_encoder_destroy(render_encoder *e)
{
	if (!e)
		return;
	if (e->started) {
		pthread_mutex_lock(&e->mu);
		e->failed = true; /* drop what is queued */
		pthread_mutex_unlock(&e->mu);
		enc_join(e);
	}
	for (int i = 0; i < e->depth; i++)
		render_image_free(&e->imgs[i]);
	render_png_destroy(e->png);
	render_apng_destroy(e->apng);
#ifdef RENDER_HAVE_GIF
	render_gif_destroy(e->gif);
#endif
#ifdef RENDER_HAVE_VIDEO
	if (e->video)
		e->vapi->destroy(e->video);
#endif
	pthread_mutex_destroy(&e->mu);
	pthread_cond_destroy(&e->cv);
	free(e);
}
