/* railwave render: off-screen frames of the deflection wave (OSMesa,
 * FreeType, libpng), PNG files, an animated PNG, a GIF or a video, from a
 * time-domain run (its options: commands/render_options.c). */
#include "app_config.h"
#include "cli/diag.h"
#include "cli/frames_dir.h"
#include "cli/output.h"
#include "cli/render_loader.h"
#include "cli/signals.h"
#include "commands/commands.h"
#include "commands/render_options.h"
#include "commands/report.h"
#include "config/scenario.h"
#include "config/scenario_run.h"
#include "monotonic.h"
#include "railwave/units.h"
#include "render.h"
#include "railwave/alloc.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* A stop signal (cli/signals.h): finish the frame being written, then stop. */
static volatile sig_atomic_t render_interrupted;

static void render_on_signal(int sig)
{
	(void)sig;
	render_interrupted = 1;
}

/* --out DIR (cli/frames_dir.h): what it refuses as bad input, checked
 * before anything is made: a file that is not a directory, or a directory
 * that holds anything without --force. Nothing is changed. */
static int render_check_dir(const char *dir, bool force, diag *d)
{
	frames_dir_state st = frames_dir_look(dir);
	if (st == FRAMES_DIR_NOT_DIR)
		return diag_usage(d, "--out '%s': exists and is not a directory", dir);
	if (st == FRAMES_DIR_FULL && !force)
		return diag_usage(d,
		                  "--out '%s': the directory is not empty (give --force to write "
		                  "into it)",
		                  dir);
	return EXIT_OK; /* a failure to make or read it is told by render_prepare_dir */
}

/* --out DIR made ready: created when missing, with --force the frames of
 * an earlier render removed, so the directory holds one animation. */
static int render_prepare_dir(const char *dir, bool force, diag *d)
{
	frames_dir_state st = frames_dir_look(dir);
	int e = errno;
	char name[512] = "";
	switch (st) {
	case FRAMES_DIR_UNKNOWN:
		return diag_fail(d, "--out '%s': %s", dir, strerror(e));
	case FRAMES_DIR_MISSING:
		e = frames_dir_make(dir);
		return e ? diag_fail(d, "--out '%s': cannot create the directory: %s", dir,
		                     strerror(e))
		         : EXIT_OK;
	case FRAMES_DIR_NOT_DIR:
		return diag_usage(d, "--out '%s': exists and is not a directory", dir);
	case FRAMES_DIR_UNREADABLE:
		return diag_fail(d, "--out '%s': cannot read the directory: %s", dir, strerror(e));
	case FRAMES_DIR_EMPTY:
		return EXIT_OK;
	case FRAMES_DIR_FULL:
		break;
	}
	if (!force)
		return render_check_dir(dir, force, d);
	e = frames_dir_clear(dir, name, sizeof name);
	if (e < 0)
		return diag_fail(d, "--out '%s': cannot read the directory: %s", dir,
		                 strerror(errno));
	if (e > 0)
		return diag_fail(d, "--out '%s': cannot remove '%s': %s", dir, name, strerror(e));
	return EXIT_OK;
}

/* Progress on standard error: a bar on a terminal, lines otherwise. */
typedef struct progress {
	bool tty;
	int total, last_pct;
	double t0; /* s, monotonic */
} progress;

static void progress_show(progress *p, int done)
{
	double s = monotonic_seconds() - p->t0;
	double fps = s > 0.0 ? done / s : 0.0;
	if (p->tty) {
		char bar[41];
		int fill = p->total ? 40 * done / p->total : 40;
		for (int i = 0; i < 40; i++)
			bar[i] = i < fill ? '#' : '-';
		bar[40] = '\0';
		fprintf(stderr, "\rrender [%s] %d/%d frames, %.1f fps", bar, done, p->total, fps);
		if (done == p->total)
			fputc('\n', stderr);
		fflush(stderr);
		return;
	}
	int pct = p->total ? 100 * done / p->total : 100;
	if (pct / 10 > p->last_pct / 10 || done == p->total) {
		fprintf(stderr, "render: %d/%d frames (%d %%), %.1f fps\n", done, p->total, pct,
		        fps);
		p->last_pct = pct;
	}
}

/* What the sidecar keeps of each frame; a coupled vehicle's forces and
 * motions in a block of their own (vehicle_values a frame). */
typedef struct frame_row {
	double t, x, speed;
	rw_metrics m;
	render_frame_info info;
	double *veh; /* forces (N), then body z, pitch, bogie z, pitch (m, rad) */
} frame_row;

/* How many numbers a frame keeps of the coupled vehicle the first
 * snapshot shows (0 under constant loads). */
static int vehicle_values(const render_vehicle *v)
{
	return v->coupled ? v->wheels + 2 * v->sections + 2 * v->sections * v->bogies : 0;
}

static void vehicle_row(const render_vehicle *v, double *out)
{
	int n = 0, nb = v->sections * v->bogies;
	for (int j = 0; j < v->wheels; j++)
		out[n++] = v->wheel[j].force;
	for (int i = 0; i < v->sections; i++)
		out[n++] = v->body_z[i];
	for (int i = 0; i < v->sections; i++)
		out[n++] = v->body_pitch[i];
	for (int i = 0; i < nb; i++)
		out[n++] = v->bogie_z[i];
	for (int i = 0; i < nb; i++)
		out[n++] = v->bogie_pitch[i];
}

/* "key": [a, b, ...] of count values times scale. */
static void json_list(textbuf *tb, const char *key, const double *v, int count, double scale)
{
	textbuf_printf(tb, ", \"%s\": [", key);
	for (int i = 0; i < count; i++)
		textbuf_printf(tb, "%s%.9g", i ? ", " : "", v[i] * scale);
	textbuf_printf(tb, "]");
}

static void render_sidecar(textbuf *tb, const render_opts *o, const scenario *s, int frames,
                           const frame_row *rows, const render_vehicle *veh, const char *gl_info)
{
	char model[REPORT_MODEL_TEXT_CAP];
	textbuf_printf(tb, "{\n  \"model\": ");
	textbuf_json_string(tb, report_model_text(s, model, sizeof model));
	if (veh->coupled) {
		char irr[256];
		report_irregularity_text(s, irr, sizeof irr);
		textbuf_printf(tb, ",\n  \"irregularities\": ");
		textbuf_json_string(tb, irr);
	}
	textbuf_printf(tb, ",\n  \"renderer\": ");
	textbuf_json_string(tb, gl_info);
	textbuf_printf(
	    tb,
	    ",\n  \"width\": %d,\n  \"height\": %d,\n  \"fps\": %.9g,\n  \"frames\": %d,\n"
	    "  \"camera\": \"%s\",\n  \"vehicle\": ",
	    o->width, o->height, o->fps, frames, render_camera_name(o->camera));
	textbuf_json_string(tb, s->vehicle.loads.name);
	textbuf_printf(tb, ",\n  \"season\": ");
	textbuf_json_string(tb, s->season);
	/* the track's structure, for a layered or Timoshenko track only */
	textbuf_printf(tb, ",\n");
	report_structure_json(tb, s, "  ");
	textbuf_printf(tb,
	               "  \"exaggeration\": %.9g,\n  \"px_per_m\": %.9g,\n"
	               "  \"rail_rest_y_px\": %.9g,\n  \"slow_motion\": %.9g,\n"
	               "  \"frame_interval_s\": %.9g,\n",
	               frames ? rows[0].info.exaggeration : 0.0,
	               frames ? rows[0].info.px_per_m : 0.0,
	               frames ? rows[0].info.rail_rest_y : 0.0, o->slow_motion,
	               1.0 / (o->fps * o->slow_motion));
	int nv = vehicle_values(veh), nw = veh->wheels, ns = veh->sections;
	int nb = veh->sections * veh->bogies;
	if (nv > 0) {
		double st[RW_MAX_WHEELS];
		for (int j = 0; j < nw; j++)
			st[j] = veh->wheel[j].static_load;
		textbuf_printf(tb, "  \"vehicle_exaggeration\": %.9g",
		               rows[0].info.vehicle_exaggeration);
		json_list(tb, "static_load_kN", st, nw, 1e-3);
		textbuf_printf(tb, ",\n");
	}
	textbuf_printf(tb, "  \"frame_list\": [\n");
	for (int i = 0; i < frames; i++) {
		const frame_row *r = &rows[i];
		textbuf_printf(
		    tb,
		    "    {\"index\": %d, \"file\": \"frame_%05d.png\", \"t_s\": %.9g, "
		    "\"lead_x_m\": %.9g, \"speed_kmh\": %.9g, \"max_deflection_mm\": %.9g, "
		    "\"max_deflection_xi_m\": %.9g, \"lag_m\": %.9g, \"lag_wheel\": %d, "
		    "\"max_uplift_mm\": %.9g, \"max_uplift_xi_m\": %.9g, "
		    "\"deepest_px\": [%.4f, %.4f], \"lag_marker_x_px\": %.4f, "
		    "\"uplift_marker_x_px\": %.4f, \"lead_x_px\": %.4f, \"body_px\": [",
		    i, i, r->t, r->x, rw_ms_to_kmh(r->speed), rw_m_to_mm(r->m.max_deflection),
		    r->m.max_deflection_xi, r->m.lag, r->m.lag_wheel, rw_m_to_mm(r->m.max_uplift),
		    r->m.max_uplift_xi, r->info.deepest_px[0], r->info.deepest_px[1],
		    r->info.lag_marker_x, r->info.uplift_marker_x, r->info.lead_x);
		for (int b = 0; b < r->info.bodies; b++)
			textbuf_printf(tb, "%s[%.4f, %.4f]", b ? ", " : "", r->info.body_px[b][0],
			               r->info.body_px[b][1]);
		textbuf_printf(tb, "]");
		if (nv > 0 && r->veh) {
			const double *v = r->veh;
			json_list(tb, "contact_force_kN", v, nw, 1e-3);
			textbuf_printf(tb, ", \"wheels_off_rail\": %d", r->info.lifted);
			json_list(tb, "body_z_mm", v + nw, ns, 1e3);
			json_list(tb, "body_pitch_mrad", v + nw + ns, ns, 1e3);
			json_list(tb, "bogie_z_mm", v + nw + 2 * ns, nb, 1e3);
			json_list(tb, "bogie_pitch_mrad", v + nw + 2 * ns + nb, nb, 1e3);
		}
		textbuf_printf(tb, "}%s\n", i + 1 < frames ? "," : "");
	}
	textbuf_printf(tb, "  ]\n}\n");
}

/* Everything one render needs, made before the first frame. */
typedef struct render_job {
	const render_api *rm; /* the renderer module */
	const render_opts *o;
	const scenario *s;
	int frames;
	rw_fe *fe;
	render_renderer *r;
	scenario_run run; /* its solver: fe */
	render_encoder *enc;
	render_snapshot *snap;
	frame_row *rows;
	double *veh;              /* the rows' vehicle values, vehicle_values a frame */
	int nv;                   /* vehicle_values of the first snapshot */
	render_vehicle *vehicle0; /* the first frame's vehicle, for the sidecar */
	bool interrupted;         /* by a stop signal, before the last frame */
} render_job;

/* The frame loop: step the solver to each frame's time, snapshot, draw
 * into a free buffer, hand it to the encoder. No allocation. */
static int render_loop(render_job *j, const rw_beam *beam, progress *shown, diag *d)
{
	progress p = {isatty(STDERR_FILENO) != 0, j->frames, -1, monotonic_seconds()};
	double dt = rw_fe_dt(j->fe);
	long done = 0;
	for (int i = 0; i < j->frames; i++) {
		if (render_interrupted) {
			/* render_execute says so, once what is queued is on disk */
			j->interrupted = true;
			return EXIT_RUNTIME;
		}
		long target = lround((double)i / (j->o->fps * j->o->slow_motion) / dt);
		if (target > done) {
			rw_status st = scenario_fe_step(j->fe, target - done);
			if (st != RW_OK)
				return scenario_solver_error(j->s, beam, st, d);
			done = target;
		}
		if (render_snapshot_take(j->snap, j->fe) != RENDER_OK)
			return diag_fail(d, "the solution became non-finite at t = %g s",
			                 rw_fe_time(j->fe));
		render_image *img = j->rm->encoder_acquire(j->enc);
		if (!img)
			break; /* the encoder failed: finish reports it */
		frame_row *row = &j->rows[i];
		if (i == 0 && j->vehicle0)
			*j->vehicle0 = j->snap->vehicle;
		render_status rs = j->rm->renderer_draw(j->r, j->snap, img, &row->info);
		if (rs != RENDER_OK) {
			j->rm->encoder_release(j->enc, img);
			return diag_fail(d, "drawing frame %d: %s", i, j->rm->status_message(rs));
		}
		j->rm->encoder_submit(j->enc, img);
		row->t = j->snap->time;
		row->x = j->snap->position;
		row->speed = j->snap->speed;
		row->m = j->snap->metrics;
		if (j->nv > 0 && vehicle_values(&j->snap->vehicle) == j->nv) {
			row->veh = j->veh + (size_t)i * (size_t)j->nv;
			vehicle_row(&j->snap->vehicle, row->veh);
		}
		progress_show(&p, j->rm->encoder_done(j->enc));
	}
	*shown = p;
	return EXIT_OK;
}

/* After a stop signal: the frames the encoder had been given are on disk
 * (the directory's count is taken after it finished); an animation file
 * of fewer frames than it declares is never kept. */
static int render_interrupted_note(const render_opts *o, int frames, int written, diag *d)
{
	char files[3 * 4200] = "";
	const char *file[3] = {o->apng, o->gif, o->mp4};
	for (int i = 0; i < 3; i++)
		if (file[i])
			snprintf(files + strlen(files), sizeof files - strlen(files), "%s'%s'",
			         files[0] ? ", " : "", file[i]);
	if (o->out && files[0])
		return diag_fail(d,
		                 "interrupted: %d of %d frames are in '%s', each whole (no "
		                 "frames.json); nothing was written to %s",
		                 written, frames, o->out, files);
	if (o->out)
		return diag_fail(d,
		                 "interrupted: %d of %d frames are in '%s', each whole (no "
		                 "frames.json)",
		                 written, frames, o->out);
	return diag_fail(d, "interrupted after %d of %d frames: nothing was written to %s", written,
	                 frames, files);
}

static render_def render_make_def(const render_opts *o, const scenario *s, double duration)
{
	render_def d = render_default_def();
	d.width = o->width;
	d.height = o->height;
	d.fps = o->fps;
	d.camera = o->camera;
	d.exaggeration = o->exaggeration;
	d.vehicle_exaggeration = o->vehicle_exaggeration;
	d.slow_motion = o->slow_motion;
	d.supersample = (int)o->supersample;
	d.font_path = o->font;
	d.sections = s->vehicle.has_formula ? s->vehicle.formula.sections : 0;
	/* the trackside camera stands where the vehicle's middle is at mid-run */
	d.camera_x =
	    o->start + s->speed * 0.5 * duration - 0.5 * rw_loads_length(&s->vehicle.loads) + 6.0;
	snprintf(d.vehicle_label, sizeof d.vehicle_label, "%s", s->vehicle.loads.name);
	snprintf(d.season_label, sizeof d.season_label, "%s", s->season);
	snprintf(d.track_label, sizeof d.track_label, "%s", s->track_name);
	/* the model in the report's words; its first letter up, it opens the line */
	char text[REPORT_MODEL_TEXT_CAP], irr[256] = "";
	const char *model = report_model_text(s, text, sizeof text);
	if (s->model == MODEL_VEHICLE)
		report_irregularity_text(s, irr, sizeof irr);
	snprintf(d.model_label, sizeof d.model_label, "%c%s%s%s",
	         model[0] >= 'a' && model[0] <= 'z' ? model[0] - 'a' + 'A' : model[0], model + 1,
	         irr[0] ? "; " : "", irr);
	return d;
}

/* --out DIR, checked with the run before its solver is made. */
static int render_check_out(const void *ctx, diag *d)
{
	const render_opts *o = ctx;
	return o->out ? render_check_dir(o->out, o->force, d) : EXIT_OK;
}

/* Once the run is known to be possible: the writers the build has, the
 * module, the renderer and the font, then the directory made (or
 * emptied). */
static int render_start(render_job *j, double duration, diag *d)
{
	const render_opts *o = j->o;
	char err[RENDER_ERROR_CAP] = "";
	/* a renderer without the writer asked for: said once the input is good */
	if (RAILWAVE_HAVE_RENDER && !RAILWAVE_HAVE_GIF && o->gif)
		return diag_fail(d, "--gif: this railwave was built without GIF output (it needs "
		                    "giflib and libimagequant: meson setup -Dgif=enabled)");
	if (RAILWAVE_HAVE_RENDER && !RAILWAVE_HAVE_VIDEO && o->mp4)
		return diag_fail(d, "--mp4: this railwave was built without video output (it "
		                    "needs libavcodec, libavformat and libswscale: meson setup "
		                    "-Dvideo=enabled)");
	if (!(j->rm = render_loader_open("render", d)))
		return EXIT_RUNTIME;
	render_def def = render_make_def(o, j->s, duration);
	render_status rs = j->rm->renderer_create(&j->r, &def, err, sizeof err);
	/* a font the user named that FreeType cannot read is bad input; the
	 * default one missing is the installation's failure */
	if (rs != RENDER_OK)
		return diag_set(d, rs == RENDER_ERR_FONT && o->font ? EXIT_USAGE : EXIT_RUNTIME,
		                "render: %s", err[0] ? err : j->rm->status_message(rs));
	return o->out ? render_prepare_dir(o->out, o->force, d) : EXIT_OK;
}

/* The encoder of the outputs asked for, and the rows of frames.json. */
static int render_make_job(render_job *j, diag *d)
{
	const render_opts *o = j->o;
	char err[RENDER_ERROR_CAP] = "";
	render_encoder_def ed = {.dir = o->out,
	                         .apng = o->apng,
	                         .width = o->width,
	                         .height = o->height,
	                         .frames = j->frames,
	                         .fps = o->fps,
	                         .depth = 3,
	                         .gif = o->gif,
	                         .video = o->mp4};
	render_status rs = j->rm->encoder_create(&j->enc, &ed, err, sizeof err);
	j->snap = rw_alloc_array(1, sizeof *j->snap);
	j->rows = rw_alloc_zero((size_t)j->frames, sizeof *j->rows);
	j->vehicle0 = rw_alloc_zero(1, sizeof *j->vehicle0);
	const rw_vehicle *veh = rw_fe_vehicle(j->fe);
	if (veh) {
		const rw_formula *fm = &rw_vehicle_get_def(veh)->formula;
		render_vehicle shape = {.coupled = true,
		                        .sections = fm->sections,
		                        .bogies = fm->bogies,
		                        .wheels = rw_fe_loads(j->fe)->wheel_count};
		j->nv = vehicle_values(&shape);
		j->veh = rw_alloc_zero((size_t)j->frames * (size_t)j->nv, sizeof *j->veh);
	}
	if (rs != RENDER_OK)
		return diag_fail(d, "render: %s", err[0] ? err : j->rm->status_message(rs));
	if (!j->snap || !j->rows || !j->vehicle0 || (j->nv > 0 && !j->veh))
		return diag_fail(d, "out of memory");
	return EXIT_OK;
}

/* After the frame loop (rc): what the encoder finished, the count of an
 * interrupted render, the last progress line and frames.json. */
static int render_finish(render_job *j, progress *p, int rc, diag *d)
{
	const render_opts *o = j->o;
	char err[RENDER_ERROR_CAP] = "";
	render_status rs = j->rm->encoder_finish(j->enc, err, sizeof err);
	if (j->interrupted)
		rc = render_interrupted_note(o, j->frames, j->rm->encoder_done(j->enc), d);
	else if (!rc && rs != RENDER_OK)
		rc = diag_fail(d, "render: %s", err);
	if (!rc)
		progress_show(p, j->frames);
	if (!rc && o->out) {
		textbuf tb;
		textbuf_init(&tb);
		render_sidecar(&tb, o, j->s, j->frames, j->rows, j->vehicle0,
		               j->rm->renderer_gl_info(j->r));
		char path[4200];
		snprintf(path, sizeof path, "%s/frames.json", o->out);
		rc = output_file(&tb, path, "--out", d);
		textbuf_free(&tb);
	}
	return rc;
}

static int render_execute(const render_opts *o, const scenario *s, int frames, double duration,
                          diag *d)
{
	render_job j;
	memset(&j, 0, sizeof j);
	j.o = o;
	j.s = s;
	j.frames = frames;
	const scenario_span span = {.start = o->start,
	                            .by_duration = true,
	                            .duration = duration,
	                            .within = -1.0,
	                            .check = render_check_out,
	                            .ctx = o};
	int rc = scenario_run_open(s, &span, &j.run, d);
	j.fe = j.run.fe;
	if (!rc)
		rc = render_start(&j, duration, d);
	if (rc) {
		if (j.rm)
			j.rm->renderer_destroy(j.r);
		scenario_run_close(&j.run);
		return rc;
	}
	rc = render_make_job(&j, d);
	if (!rc) {
		progress p;
		memset(&p, 0, sizeof p);
		rc = render_loop(&j, &j.run.beam, &p, d);
		rc = render_finish(&j, &p, rc, d);
	}
	j.rm->encoder_destroy(j.enc);
	j.rm->renderer_destroy(j.r);
	scenario_run_close(&j.run);
	rw_free(j.snap);
	rw_free(j.rows);
	rw_free(j.veh);
	rw_free(j.vehicle0);
	return rc;
}

/* The command's steps (commands/commands.h): the result is the scenario
 * rendered; compute writes the frames. */
static int render_parse_step(int argc, char **argv, void *o, bool *help, diag *d)
{
	return render_parse(argc, argv, o, help, d);
}

static int render_compute(const command_env *env, const void *opts, void *result, diag *d)
{
	(void)env;
	const render_opts *o = opts;
	scenario *s = result;
	int rc = scenario_build(&o->scn, s, d);
	if (rc)
		return rc;
	/* SIGXFSZ is ignored in main: a file-size limit fails the write */
	stop_signals_catch(render_on_signal, NULL);
	return render_execute(o, s, o->frame_count, o->run_duration, d);
}

static void render_free(void *result) { scenario_free(result); }

const command_steps render_command = {
    .opts_size = sizeof(render_opts),
    .result_size = sizeof(scenario),
    .parse = render_parse_step,
    .help = render_help,
    .compute = render_compute,
    .free = render_free,
};
