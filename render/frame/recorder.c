/* railwave renderer: background recording of a live solver for the
 * explorer. The explorer's thread only copies snapshots into a bounded
 * queue; a worker thread owns its OSMesa context, renders, and hands the
 * frames to an encoder (a third thread), so recording never blocks the
 * explorer. */
#include "render.h"

#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define RECORDER_SLOTS 6

struct render_recorder {
	char dir[4096];
	render_def def;
	int frames;
	/* the pushing thread's clock */
	bool t0_set;
	double t0;
	int next_frame;
	/* the queue of snapshots */
	render_snapshot *slots;
	int ready[RECORDER_SLOTS], ready_head, ready_count;
	int free_list[RECORDER_SLOTS], free_count;
	int queued, written, dropped;
	bool abandon, done, closed;
	bool worker_ready; /* the worker has its context: the clock may start */
	render_status status;
	char error[RENDER_ERROR_CAP];
	pthread_mutex_t mu;
	pthread_cond_t cv;
	pthread_t thread;
	bool started;
};

static void rec_fail(render_recorder *rec, render_status st, const char *msg)
{
	pthread_mutex_lock(&rec->mu);
	if (rec->status == RENDER_OK) {
		rec->status = st;
		snprintf(rec->error, sizeof rec->error, "%s", msg);
	}
	pthread_mutex_unlock(&rec->mu);
}

static void *rec_worker(void *arg)
{
	render_recorder *rec = arg;
	char err[RENDER_ERROR_CAP] = "";
	render_renderer *r = NULL;
	render_encoder *enc = NULL;
	render_status st = render_renderer_create(&r, &rec->def, err, sizeof err);
	if (st == RENDER_OK) {
		render_encoder_def ed = {.dir = rec->dir,
		                         .width = rec->def.width,
		                         .height = rec->def.height,
		                         .frames = rec->frames,
		                         .fps = rec->def.fps,
		                         .depth = 3};
		st = render_encoder_create(&enc, &ed, err, sizeof err);
	}
	if (st != RENDER_OK)
		rec_fail(rec, st, err[0] ? err : render_status_message(st));
	pthread_mutex_lock(&rec->mu);
	rec->worker_ready = st == RENDER_OK;
	for (;;) {
		while (rec->ready_count == 0 && !rec->closed && !rec->abandon &&
		       rec->status == RENDER_OK)
			pthread_cond_wait(&rec->cv, &rec->mu);
		if (rec->abandon || rec->status != RENDER_OK || rec->ready_count == 0)
			break;
		int slot = rec->ready[rec->ready_head];
		pthread_mutex_unlock(&rec->mu);
		render_image *img = render_encoder_acquire(enc);
		if (img) {
			st = render_renderer_draw(r, &rec->slots[slot], img, NULL);
			if (st == RENDER_OK)
				render_encoder_submit(enc, img);
			else
				render_encoder_release(enc, img);
		} else {
			st = RENDER_ERR_IO;
		}
		int written = render_encoder_done(enc);
		pthread_mutex_lock(&rec->mu);
		rec->ready_head = (rec->ready_head + 1) % RECORDER_SLOTS;
		rec->ready_count--;
		rec->free_list[rec->free_count++] = slot;
		rec->written = written;
		if (st != RENDER_OK && rec->status == RENDER_OK) {
			rec->status = st;
			snprintf(rec->error, sizeof rec->error, "%s", render_status_message(st));
		}
	}
	pthread_mutex_unlock(&rec->mu);
	if (enc) {
		st = render_encoder_finish(enc, err, sizeof err);
		if (st != RENDER_OK)
			rec_fail(rec, st, err);
		int written = render_encoder_done(enc);
		pthread_mutex_lock(&rec->mu);
		rec->written = written;
		pthread_mutex_unlock(&rec->mu);
	}
	render_encoder_destroy(enc);
	render_renderer_destroy(r);
	pthread_mutex_lock(&rec->mu);
	rec->done = true;
	pthread_cond_broadcast(&rec->cv);
	pthread_mutex_unlock(&rec->mu);
	return NULL;
}

render_status render_recorder_create(render_recorder **out, const char *dir, const render_def *def,
                                     double seconds, char *err, size_t cap)
{
	*out = NULL;
	double frames = floor(seconds * def->fps + 1e-9) + 1.0;
	if (!(def->fps > 0.0) || !(seconds >= 0.0) || frames > 99999.0) {
		snprintf(err, cap, "cannot record %g s at %g frames per second", seconds, def->fps);
		return RENDER_ERR_RANGE;
	}
	render_recorder *rec = calloc(1, sizeof *rec);
	if (!rec)
		return RENDER_ERR_NOMEM;
	rec->slots = malloc(RECORDER_SLOTS * sizeof *rec->slots);
	if (!rec->slots) {
		free(rec);
		return RENDER_ERR_NOMEM;
	}
	snprintf(rec->dir, sizeof rec->dir, "%s", dir);
	rec->def = *def;
	rec->def.font_path = NULL;
	rec->frames = (int)frames;
	for (int i = 0; i < RECORDER_SLOTS; i++)
		rec->free_list[rec->free_count++] = i;
	pthread_mutex_init(&rec->mu, NULL);
	pthread_cond_init(&rec->cv, NULL);
	if (pthread_create(&rec->thread, NULL, rec_worker, rec) != 0) {
		pthread_mutex_destroy(&rec->mu);
		pthread_cond_destroy(&rec->cv);
		free(rec->slots);
		free(rec);
		snprintf(err, cap, "cannot start the recording thread");
		return RENDER_ERR_THREAD;
	}
	rec->started = true;
	*out = rec;
	return RENDER_OK;
}

/* The clock starts at the first frame asked for after the worker has made
 * its context and font, so the queue does not fill while llvmpipe starts
 * up: no frame is lost to the start of a recording. */
bool render_recorder_wants(render_recorder *rec, double t)
{
	if (rec->next_frame >= rec->frames)
		return false;
	if (!rec->t0_set) {
		pthread_mutex_lock(&rec->mu);
		bool ready = rec->worker_ready;
		pthread_mutex_unlock(&rec->mu);
		if (!ready)
			return false;
		rec->t0 = t;
		rec->t0_set = true;
	}
	return t + 1e-9 >= rec->t0 + rec->next_frame / rec->def.fps;
}

double render_recorder_next_time(const render_recorder *rec)
{
	if (!rec->t0_set || rec->next_frame >= rec->frames)
		return (double)NAN;
	return rec->t0 + rec->next_frame / rec->def.fps;
}

bool render_recorder_push(render_recorder *rec, const render_snapshot *snap)
{
	if (rec->next_frame >= rec->frames)
		return false;
	pthread_mutex_lock(&rec->mu);
	bool stop = rec->status != RENDER_OK || rec->done;
	if (!stop) {
		if (rec->free_count > 0) {
			int slot = rec->free_list[--rec->free_count];
			rec->slots[slot] = *snap;
			rec->ready[(rec->ready_head + rec->ready_count) % RECORDER_SLOTS] = slot;
			rec->ready_count++;
			rec->queued++;
		} else {
			rec->dropped++; /* the worker is behind: never wait for it */
		}
		rec->next_frame++;
		if (rec->next_frame >= rec->frames)
			rec->closed = true;
		pthread_cond_broadcast(&rec->cv);
	}
	pthread_mutex_unlock(&rec->mu);
	return !stop && rec->next_frame < rec->frames;
}

void render_recorder_progress_get(render_recorder *rec, render_recorder_progress *out)
{
	pthread_mutex_lock(&rec->mu);
	out->frames = rec->frames;
	out->queued = rec->queued;
	out->written = rec->written;
	out->dropped = rec->dropped;
	out->done = rec->done;
	out->status = rec->status;
	snprintf(out->error, sizeof out->error, "%s", rec->error);
	pthread_mutex_unlock(&rec->mu);
}

render_status render_recorder_finish(render_recorder *rec, bool abandon, char *err, size_t cap)
{
	if (!rec)
		return RENDER_OK;
	pthread_mutex_lock(&rec->mu);
	rec->closed = true;
	rec->abandon = abandon;
	pthread_cond_broadcast(&rec->cv);
	pthread_mutex_unlock(&rec->mu);
	if (rec->started)
		pthread_join(rec->thread, NULL);
	render_status st = rec->status;
	if (st != RENDER_OK)
		snprintf(err, cap, "%s", rec->error);
	pthread_mutex_destroy(&rec->mu);
	pthread_cond_destroy(&rec->cv);
	free(rec->slots);
	free(rec);
	return st;
}
