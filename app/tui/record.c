/* railwave explorer: recording the live state with the renderer. */
#include "tui/record.h"
#include "railwave/alloc.h"

#include "cli/diag.h"
#include "cli/frames_dir.h"
#include "cli/options.h"
#include "cli/render_loader.h"
#include "render.h"
#include "tui/model.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static const num_spec NUM_RECORD_SECONDS = {"s", 0.0, TUI_RECORD_MAX_SECONDS, true};
static const num_spec NUM_RECORD_PX = {"px", RENDER_MIN_SIZE, RENDER_MAX_SIZE, false};

void tui_record_opts_default(tui_record_opts *o)
{
	memset(o, 0, sizeof *o);
	o->seconds = TUI_RECORD_SECONDS;
	o->width = TUI_RECORD_WIDTH;
	o->height = TUI_RECORD_HEIGHT;
}

int tui_record_seconds_option(tui_record_opts *o, const char *arg, diag *d)
{
	return opt_number("--record-seconds", arg, &NUM_RECORD_SECONDS, &o->seconds, d);
}

/* One side of WxH: a whole number of pixels. */
static int size_side(const char *arg, const char *side, const char *text, int *out, diag *d)
{
	double v;
	num_result r = num_parse(text, &NUM_RECORD_PX, &v);
	if (r == NUM_OK && v != floor(v))
		return diag_usage(d, "--record-size '%s': the %s must be a whole number of pixels",
		                  arg, side);
	if (r != NUM_OK) {
		char why[160];
		num_explain(r, &NUM_RECORD_PX, why, sizeof why);
		return diag_usage(d, "--record-size '%s': %s %s", arg, side, why);
	}
	*out = (int)v;
	return EXIT_OK;
}

int tui_record_size_option(tui_record_opts *o, const char *arg, diag *d)
{
	char buf[64];
	char *f[3];
	char *x = strpbrk(arg, "X");
	if (x && strlen(arg) < sizeof buf) { /* 1280X720 as render --size takes it */
		snprintf(buf, sizeof buf, "%s", arg);
		buf[x - arg] = 'x';
		arg = buf;
	}
	char split[64];
	if (text_split(arg, 'x', split, sizeof split, f, 3) != 2)
		return diag_usage(
		    d, "--record-size '%s': expected WIDTHxHEIGHT in pixels, e.g. 1280x720", arg);
	int w, h;
	int rc = size_side(arg, "width", f[0], &w, d);
	if (!rc)
		rc = size_side(arg, "height", f[1], &h, d);
	if (!rc) {
		o->width = w;
		o->height = h;
	}
	return rc;
}

int tui_record_dir_option(tui_record_opts *o, const char *arg, diag *d)
{
	if (!arg[0])
		return diag_usage(d, "--record-dir '': empty directory name");
	if (strlen(arg) >= sizeof o->dir)
		return diag_usage(d, "--record-dir: the name is longer than %zu bytes",
		                  sizeof o->dir - 1);
	snprintf(o->dir, sizeof o->dir, "%s", arg);
	return EXIT_OK;
}

int tui_record_check_dir(const tui_record_opts *o, diag *d)
{
	if (!o->dir[0])
		return EXIT_OK;
	frames_dir_state st = frames_dir_look(o->dir);
	int e = errno;
	switch (st) {
	case FRAMES_DIR_MISSING: /* r creates it */
	case FRAMES_DIR_EMPTY:
		return EXIT_OK;
	case FRAMES_DIR_UNKNOWN:
		return diag_usage(d, "--record-dir '%s': %s", o->dir, strerror(e));
	case FRAMES_DIR_NOT_DIR:
		return diag_usage(d, "--record-dir '%s': exists and is not a directory", o->dir);
	case FRAMES_DIR_UNREADABLE:
		return diag_usage(d, "--record-dir '%s': cannot read the directory: %s", o->dir,
		                  strerror(e));
	case FRAMES_DIR_FULL:
		break;
	}
	return diag_usage(d,
	                  "--record-dir '%s': the directory is not empty (a recording would mix "
	                  "with what is there)",
	                  o->dir);
}

typedef enum record_state {
	RECORD_IDLE,
	RECORD_RUNNING,  /* taking frames */
	RECORD_STOPPING, /* r pressed again: the queued frames are being written */
} record_state;

struct tui_record {
	tui_record_opts opts;
	const render_api *rm; /* the renderer module, loaded at the first r */
	/* the recording */
	record_state state;
	render_recorder *rec; /* while RUNNING */
	char dir[TUI_RECORD_PATH];
	bool made_dir;                     /* dir was created for this recording */
	int frames;                        /* of the recording, for the message at quitting */
	render_snapshot *snap;             /* the due frame, taken in the explorer's thread */
	render_recorder_progress progress; /* as of the last poll, for the view */
	/* STOPPING: r->rm->recorder_finish(closing) runs in `closer` */
	render_recorder *closing;
	pthread_t closer;
	bool closer_started;
	bool quiet_end; /* the stop's caller told the user: no message at the end */
	/* how the last recording ended, shown until said_until (wall s) */
	char said[TUI_RECORD_PATH + RENDER_ERROR_CAP];
	bool said_warn;
	double said_for, said_until; /* wall s */
	atomic_bool closed;
	render_status close_status;
	char close_error[RENDER_ERROR_CAP];
};

int tui_record_create(tui_record **out, const tui_record_opts *o, diag *d)
{
	tui_record *r = rw_alloc_zero(1, sizeof *r);
	*out = r;
	if (r && !(r->snap = rw_alloc_array(1, sizeof *r->snap))) {
		rw_free(r);
		*out = r = NULL;
	}
	if (!r)
		return diag_fail(d, "out of memory");
	r->opts = *o;
	atomic_init(&r->closed, false);
	return EXIT_OK;
}

const char *tui_record_dir(const tui_record *r) { return r->dir; }

bool tui_record_shown(const tui_record *r)
{
	return r->state != RECORD_IDLE || r->said_until > 0.0;
}

void tui_record_info_get(const tui_record *r, tui_record_info *out)
{
	const render_recorder_progress *p = &r->progress;
	out->busy = r->state != RECORD_IDLE;
	out->stopping = r->state == RECORD_STOPPING;
	out->dir = r->dir;
	out->frames = p->frames;
	out->written = p->written;
	out->dropped = p->dropped;
	out->error = out->busy && p->status != RENDER_OK ? p->error : NULL;
	out->said = r->said;
	out->said_warn = r->said_warn;
	out->said_until = r->said_until;
}

/* The directory of a new recording: --record-dir (created when missing,
 * refused unless empty), or the first free railwave-rec-NNN here. mkdir
 * itself decides what is free, so two explorers never share one. */
static bool make_dir(tui_record *r, char *err, size_t cap)
{
	r->made_dir = false;
	if (r->opts.dir[0]) {
		snprintf(r->dir, sizeof r->dir, "%s", r->opts.dir);
		int e = frames_dir_make(r->dir);
		if (e == 0) {
			r->made_dir = true;
			return true;
		}
		if (e != EEXIST) {
			snprintf(err, cap, "cannot create %s: %s", r->dir, strerror(e));
			return false;
		}
		frames_dir_state st = frames_dir_look(r->dir);
		if (st != FRAMES_DIR_EMPTY) {
			snprintf(err, cap,
			         st == FRAMES_DIR_FULL
			             ? "%s is not empty (one recording per --record-dir; "
			               "without it each r makes a new railwave-rec-NNN)"
			             : "%s: cannot read the directory",
			         r->dir);
			return false;
		}
		return true;
	}
	int e =
	    frames_dir_make_numbered("railwave-rec", TUI_RECORD_AUTO_MAX, r->dir, sizeof r->dir);
	if (e == 0) {
		r->made_dir = true;
		return true;
	}
	if (e == EEXIST)
		snprintf(err, cap, "railwave-rec-001 to -%03d all exist here", TUI_RECORD_AUTO_MAX);
	else
		snprintf(err, cap, "cannot create %s: %s", r->dir, strerror(e));
	return false;
}

/* After a recording: a directory made for it and left empty goes. */
static int record_ended(tui_record *r)
{
	int n = frames_dir_count(r->dir);
	if (n == 0 && r->made_dir)
		frames_dir_drop_if_empty(r->dir);
	r->state = RECORD_IDLE;
	return n;
}

static bool record_start(tui_record *r, const tui_model *m, tui_note *note)
{
	if (!r->rm) {
		diag d;
		diag_init(&d);
		r->rm = render_loader_open("r", &d);
		if (!r->rm) {
			/* "r: ..." as the other refusals of r */
			tui_note_set(note, true, "%s", d.msg);
			return false;
		}
	}
	char err[RENDER_ERROR_CAP + TUI_RECORD_PATH] = "";
	if (!make_dir(r, err, sizeof err)) {
		tui_note_set(note, true, "r: %s", err);
		return false;
	}
	render_def def = render_default_def();
	def.width = r->opts.width;
	def.height = r->opts.height;
	def.camera = RENDER_CAMERA_SIDE;
	const vehicle_desc *vd = &m->vehicles[m->vehicle];
	def.sections = vd->has_formula ? vd->formula.sections : 0;
	snprintf(def.vehicle_label, sizeof def.vehicle_label, "%s",
	         m->veh.name[0] ? m->veh.name : m->vehicle_names[m->vehicle]);
	snprintf(def.season_label, sizeof def.season_label, "%s", tui_season_name(m->season));
	snprintf(def.track_label, sizeof def.track_label, "%s", m->start.scn.track_name);
	render_status st =
	    r->rm->recorder_create(&r->rec, r->dir, &def, r->opts.seconds, err, sizeof err);
	if (st != RENDER_OK) {
		r->rec = NULL;
		record_ended(r);
		tui_note_set(note, true, "r: cannot record: %s",
		             err[0] ? err : r->rm->status_message(st));
		return false;
	}
	r->state = RECORD_RUNNING;
	r->frames = (int)(floor(r->opts.seconds * def.fps + 1e-9) + 1.0);
	r->rm->recorder_progress_get(r->rec, &r->progress);
	r->said_until = 0.0; /* the progress tells from here on */
	return true;
}

static void *record_closer(void *arg)
{
	tui_record *r = arg;
	r->close_error[0] = '\0';
	r->close_status =
	    r->rm->recorder_finish(r->closing, false, r->close_error, sizeof r->close_error);
	r->closing = NULL;
	atomic_store(&r->closed, true);
	return NULL;
}

bool tui_record_stop(tui_record *r, bool quiet)
{
	if (r->state != RECORD_RUNNING)
		return false;
	r->closing = r->rec;
	r->rec = NULL;
	r->state = RECORD_STOPPING;
	atomic_store(&r->closed, false);
	r->closer_started = pthread_create(&r->closer, NULL, record_closer, r) == 0;
	if (!r->closer_started)
		record_closer(r); /* no thread to spare: wait for the queue here */
	r->quiet_end = quiet;
	return true;
}

bool tui_record_toggle(tui_record *r, const tui_model *m, tui_note *note)
{
	switch (r->state) {
	case RECORD_IDLE:
		return record_start(r, m, note);
	case RECORD_RUNNING:
		return tui_record_stop(r, false);
	case RECORD_STOPPING:
		tui_note_set(note, true, "r: the last recording's frames are still being written");
		return false;
	}
	return false;
}

/* After each batch of solver steps, from the thread that steps fe: a due
 * frame's snapshot is taken here and queued. */
static void record_push(void *ctx, const rw_fe *fe)
{
	tui_record *r = ctx;
	if (r->state != RECORD_RUNNING || !r->rm->recorder_wants(r->rec, rw_fe_time(fe)))
		return;
	if (render_snapshot_take(r->snap, fe) == RENDER_OK)
		r->rm->recorder_push(r->rec, r->snap);
}

/* At most n solver steps (n >= 1), fewer when the next frame falls
 * before them, so frames are taken at their time and not up to a chunk
 * after it. */
static long record_steps(const void *ctx, const rw_fe *fe, long n)
{
	const tui_record *r = ctx;
	if (r->state != RECORD_RUNNING)
		return n;
	double next = r->rm->recorder_next_time(r->rec);
	if (isnan(next))
		return n;
	double s = ceil((next - rw_fe_time(fe)) / rw_fe_dt(fe) - 1e-6);
	return s < 1.0 ? 1 : s < (double)n ? (long)s : n;
}

tui_watch tui_record_watch(tui_record *r)
{
	tui_watch w = {record_steps, record_push, r};
	return w;
}

static bool progress_differs(const render_recorder_progress *a, const render_recorder_progress *b)
{
	return a->frames != b->frames || a->queued != b->queued || a->written != b->written ||
	       a->dropped != b->dropped || a->done != b->done || a->status != b->status;
}

/* The end of a recording, shown in the hint bar for a while (failures
 * longer), apart from the keys' hints: an answer to a key comes first
 * and the end waits for it. */
__attribute__((format(printf, 4, 5))) static void record_say(tui_record *r, double wall, bool warn,
                                                             const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(r->said, sizeof r->said, fmt, ap);
	va_end(ap);
	r->said_warn = warn;
	r->said_for = warn ? 2.0 * TUI_RECORD_SAY_S : TUI_RECORD_SAY_S;
	r->said_until = wall + r->said_for;
}

static void say_finished(tui_record *r, double wall, render_status st, const char *err)
{
	const render_recorder_progress *p = &r->progress;
	int n = record_ended(r);
	if (st != RENDER_OK && n == 0)
		record_say(r, wall, true, "recording failed before its first frame: %s",
		           err[0] ? err : r->rm->status_message(st));
	else if (st != RENDER_OK)
		record_say(r, wall, true, "recording failed after %d frames in %s: %s", n, r->dir,
		           err[0] ? err : r->rm->status_message(st));
	else if (p->dropped > 0)
		record_say(r, wall, true,
		           "recorded %d of %d frames to %s: %d dropped, the renderer fell behind "
		           "(- lowers the rate)",
		           n, p->frames, r->dir, p->dropped);
	else
		record_say(r, wall, false, "recorded %d frames to %s", n, r->dir);
}

bool tui_record_poll(tui_record *r, double wall, double hint_until, bool hint_warn)
{
	char err[RENDER_ERROR_CAP] = "";
	switch (r->state) {
	case RECORD_IDLE:
		if (r->said_until <= 0.0)
			return false;
		if (tui_record_said_waits(r->said_warn, wall < hint_until, hint_warn)) {
			if (r->said_until < hint_until + r->said_for)
				r->said_until = hint_until + r->said_for;
			return false;
		}
		if (wall >= r->said_until) {
			r->said_until = 0.0; /* the last recording's message goes */
			return true;
		}
		return false;
	case RECORD_RUNNING: {
		render_recorder_progress p;
		r->rm->recorder_progress_get(r->rec, &p);
		bool changed = progress_differs(&p, &r->progress);
		r->progress = p;
		if (!p.done)
			return changed;
		render_status st = r->rm->recorder_finish(r->rec, false, err, sizeof err);
		r->rec = NULL;
		if (st == RENDER_OK && p.status != RENDER_OK) {
			st = p.status;
			snprintf(err, sizeof err, "%s", p.error);
		}
		say_finished(r, wall, st, err);
		return true;
	}
	case RECORD_STOPPING:
		if (!atomic_load(&r->closed))
			return false;
		if (r->closer_started)
			pthread_join(r->closer, NULL);
		r->closer_started = false;
		if (r->close_status != RENDER_OK) {
			say_finished(r, wall, r->close_status, r->close_error);
		} else {
			int n = record_ended(r);
			if (!r->quiet_end) /* else the caller's hint told */
				record_say(r, wall, false,
				           "recording stopped early: %d frames in %s", n, r->dir);
		}
		return true;
	}
	return false;
}

/* Ends whatever runs and says what was kept (d NULL: nothing); a failed
 * recording is a failure of the run. tui_record_quit without the free. */
static void record_finish_quietly(tui_record *r, diag *d)
{
	char err[RENDER_ERROR_CAP] = "";
	render_status st = RENDER_OK;
	int frames = r->frames;
	switch (r->state) {
	case RECORD_IDLE:
		return;
	case RECORD_RUNNING:
		st = r->rm->recorder_finish(r->rec, true, err, sizeof err);
		r->rec = NULL;
		break;
	case RECORD_STOPPING:
		if (r->closer_started)
			pthread_join(r->closer, NULL);
		r->closer_started = false;
		st = r->close_status;
		snprintf(err, sizeof err, "%s", r->close_error);
		break;
	}
	int n = record_ended(r);
	if (!d)
		return;
	if (st != RENDER_OK)
		diag_fail(d, "the recording to %s failed after %d frames: %s", r->dir, n,
		          err[0] ? err : r->rm->status_message(st));
	else if (n == 0 && r->made_dir)
		diag_note(d, "railwave tui: quit before the recording's first frame; %s removed",
		          r->dir);
	else
		diag_note(d, "railwave tui: recording cut short by quitting: %d of %d frames in %s",
		          n, frames, r->dir);
}

void tui_record_quit(tui_record *r, diag *d)
{
	if (!r)
		return;
	record_finish_quietly(r, d);
	rw_free(r->snap);
	rw_free(r);
}
