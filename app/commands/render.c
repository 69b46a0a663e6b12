/* railwave render: off-screen frames of the deflection wave (OSMesa,
 * FreeType, libpng), PNG files and an animated PNG. */
#include "app_config.h"
#include "cli/diag.h"
#include "cli/frames_dir.h"
#include "cli/options.h"
#include "commands/commands.h"
#include "config/scenario_run.h"
#include "cli/output.h"
#include "cli/signals.h"
#include "cli/renderer.h"
#include "render.h"
#include "commands/report.h"
#include "config/scenario.h"
#include "monotonic.h"
#include "railwave/alloc.h"
#include "railwave/units.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define RENDER_DEFAULT_DURATION_S 2.0
#define RENDER_MAX_FRAMES         99999

static const num_spec NUM_RDURATION = {"s", 0.0, 3600.0, false};
static const num_spec NUM_RFRAMES = {"frames", 1.0, RENDER_MAX_FRAMES, false};
static const num_spec NUM_FPS = {"frames per second", 1.0, 240.0, false};
static const num_spec NUM_EXAGGERATION = {"times", 0.0, 1e7, true};
static const num_spec NUM_SUPERSAMPLE = {"(1 or 2)", 1.0, 2.0, false};
/* Slower than real time only: an impact lasts milliseconds, a frame 33. */
static const num_spec NUM_SLOW_MOTION = {"a slow-down factor", 1.0, 1e4, false};

typedef struct render_opts {
	scenario_opts scn;
	double start; /* m */
	const char *out, *apng, *font;
	bool has_duration, has_frames, force;
	double duration; /* s */
	double frames;
	double fps;
	int width, height;
	double exaggeration; /* 0: automatic */
	double supersample;
	render_camera camera;
	double slow_motion;          /* >= 1 */
	int frame_count;             /* the frames made ... */
	double run_duration;         /* ... over this run, s */
	double vehicle_exaggeration; /* 0: automatic */
	const char *gif, *mp4;
} render_opts;

static void render_help(FILE *f)
{
	fputs("Usage: railwave render --out DIR [OPTIONS]\n"
	      "Renders the time-domain run of railwave run off-screen (OSMesa; no display or\n"
	      "GPU needed) as DIR/frame_00000.png, frame_00001.png, ... one frame every 1/FPS s\n"
	      "(1/(FPS F) with --slow-motion F) of simulated time from t = 0, and\n"
	      "DIR/frames.json: per frame the time, the\n"
	      "metrics and where the deepest point and the markers were drawn, in pixels.\n"
	      "Each frame shows both rails bent by the deflection times the exaggeration\n"
	      "(printed on the frame) and coloured by it, the sleepers, the ballast and the\n"
	      "vehicle; the uplift ahead of the leading wheel and the deepest point with its\n"
	      "lag behind its wheel; an inset chart of w(xi) with the exact steady state.\n\n"
	      "  --out DIR              directory of the frames (created; refused when it is\n"
	      "                         not empty, unless --force)\n"
	      "  --apng FILE            also (or only) one animated PNG of all the frames\n"
	      "  --gif FILE             also (or only) an animated GIF (256 colours, dithered;\n"
	      "                         --fps 50 at most), for presentation programs\n"
	      "  --mp4 FILE             also (or only) an H.264 video (yuv420p: even width and\n"
	      "                         height), for browsers and presentation programs\n"
	      "  --force                write into a non-empty DIR (old frame_*.png removed)\n"
	      "  --duration S           simulated seconds; default 2 (frames: S * FPS * F + 1\n"
	      "                         with --slow-motion F)\n"
	      "  --frames N             number of frames instead of --duration\n"
	      "  --fps FPS              frames per second of the animation; default 30 (per\n"
	      "                         simulated second without --slow-motion)\n"
	      "  --size WxH             frame size in pixels, 64 to 8192 a side; default\n"
	      "                         1920x1080; at most 134 million pixels drawn a frame\n"
	      "                         (W x H x supersample^2; about 2 GB of memory)\n"
	      "  --exaggeration X       vertical scale of the deflection; default automatic\n"
	      "                         (the first peak spans 5 % of the frame height)\n"
	      "  --camera side|perspective|follow  side: orthographic elevation moving with\n"
	      "                         the vehicle (default); perspective: a fixed trackside\n"
	      "                         camera the vehicle passes; follow: a 3/4 view from\n"
	      "                         ahead and above moving with the vehicle\n"
	      "  --supersample 1|2      render at twice the size and filter down (2, default)\n"
	      "  --font FILE            a TrueType font for the text; default DejaVu Sans\n"
	      "  --start X              leading wheel position at t = 0, m; default 0\n"
	      "  --modulus-profile, --joints, --random-stiffness  a track whose support\n"
	      "                         varies, as for railwave run (see railwave run --help)\n"
	      "  --slow-motion F        F times slower than real time: a frame every\n"
	      "                         1/(FPS F) s of simulated time (F >= 1; default 1), so\n"
	      "                         an impact can be watched; the frames say so\n"
	      "  --vehicle-exaggeration X  with --model vehicle: the vertical scale of the\n"
	      "                         irregularities and of the contacts' and springs'\n"
	      "                         compression; default automatic (the first frame's\n"
	      "                         rail irregularity spans 2 % of the frame height, a\n"
	      "                         wheel's 12 cm; none: the rail's exaggeration)\n"
	      "  -h, --help             this help\n\n"
	      "With --model vehicle the frames show the coupled vehicle: bodies and bogies\n"
	      "on springs drawn compressed, wheels rolling with their irregularities, each\n"
	      "wheel's contact force as an arrow (its length at the static load marked,\n"
	      "blue below it, red at twice it), a burst where a wheel leaves the rail, the\n"
	      "rail irregularity on the rail top, and an inset of the contact forces over\n"
	      "the last second; frames.json gains the forces and the body motions.\n\n",
	      f);
	model_help(f);
	fputc('\n', f);
	phys_help(f);
}

/* "WxH", each RENDER_MIN_SIZE..RENDER_MAX_SIZE px. */
static int render_size_option(const char *arg, render_opts *o, diag *d)
{
	char *end;
	errno = 0;
	/* digits only: strtol would also take blanks and signs before them */
	long w = isdigit((unsigned char)arg[0]) ? strtol(arg, &end, 10) : 0;
	if (!isdigit((unsigned char)arg[0]) || (*end != 'x' && *end != 'X') || errno ||
	    !isdigit((unsigned char)end[1]))
		return diag_usage(d, "--size '%s': expected WIDTHxHEIGHT in pixels, e.g. 1280x720",
		                  arg);
	const char *hs = end + 1;
	long h = strtol(hs, &end, 10);
	if (end == hs || *end != '\0' || errno || arg[0] == '-' || hs[0] == '-' || hs[0] == '+')
		return diag_usage(d, "--size '%s': expected WIDTHxHEIGHT in pixels, e.g. 1280x720",
		                  arg);
	if (w < RENDER_MIN_SIZE || h < RENDER_MIN_SIZE || w > RENDER_MAX_SIZE ||
	    h > RENDER_MAX_SIZE)
		return diag_usage(d, "--size '%s': width and height must be %d to %d pixels", arg,
		                  RENDER_MIN_SIZE, RENDER_MAX_SIZE);
	o->width = (int)w;
	o->height = (int)h;
	return EXIT_OK;
}

static int render_size_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                             diag *d)
{
	(void)s;
	(void)w;
	return render_size_option(arg, t, d);
}

static int render_out_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                            diag *d)
{
	(void)s;
	(void)w;
	render_opts *o = t;
	o->out = arg;
	return arg[0] ? EXIT_OK : diag_usage(d, "--out '': empty directory name");
}

/* FreeType would say "error 2" of each of these; a FIFO would block the
 * open. */
static int render_font_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                             diag *d)
{
	(void)s;
	(void)w;
	render_opts *o = t;
	o->font = arg;
	struct stat st;
	if (!arg[0] || stat(arg, &st) != 0)
		return diag_usage(d, "--font '%s': cannot open: %s", arg,
		                  arg[0] ? strerror(errno) : "empty file name");
	if (!S_ISREG(st.st_mode))
		return diag_usage(d, "--font '%s': %s (expected a TrueType or OpenType font file)",
		                  arg, S_ISDIR(st.st_mode) ? "a directory" : "not a regular file");
	if (st.st_size == 0)
		return diag_usage(
		    d,
		    "--font '%s': an empty file (expected a TrueType or OpenType font "
		    "file)",
		    arg);
	FILE *f = fopen(arg, "rb");
	if (!f)
		return diag_usage(d, "--font '%s': cannot open: %s", arg, strerror(errno));
	fclose(f);
	return EXIT_OK;
}

static int render_frames_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                               diag *d)
{
	render_opts *o = t;
	int rc = opt_store_number(t, s, arg, w, d);
	if (!rc && o->frames != floor(o->frames))
		rc = diag_usage(d, "--frames '%s': expected a whole number of frames", arg);
	return rc;
}

static int render_camera_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                               diag *d)
{
	(void)s;
	(void)w;
	render_opts *o = t;
	if (!render_camera_parse(arg, &o->camera))
		return diag_usage(
		    d, "--camera '%s': unknown camera (expected side, perspective or follow)", arg);
	return EXIT_OK;
}

static int render_supersample_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                                    diag *d)
{
	render_opts *o = t;
	int rc = opt_store_number(t, s, arg, w, d);
	if (!rc && o->supersample != floor(o->supersample))
		rc = diag_usage(d, "--supersample '%s': expected 1 or 2", arg);
	return rc;
}

static const opt_spec RENDER_OPTIONS[] = {
    OPT_NUMBER_ONLY("start", render_opts, start, &NUM_POSITION),
    OPT_CUSTOM("out", render_out_store),
    OPT_NUMBER("duration", render_opts, duration, has_duration, &NUM_RDURATION),
    {"frames", false, render_frames_store, offsetof(render_opts, frames),
     offsetof(render_opts, has_frames), &NUM_RFRAMES, NULL},
    OPT_NUMBER_ONLY("fps", render_opts, fps, &NUM_FPS),
    OPT_CUSTOM("size", render_size_store),
    OPT_NUMBER_ONLY("exaggeration", render_opts, exaggeration, &NUM_EXAGGERATION),
    OPT_CUSTOM("camera", render_camera_store),
    OPT_OUT_FILE("apng", render_opts, apng),
    OPT_FLAG("force", render_opts, force),
    {"supersample", false, render_supersample_store, offsetof(render_opts, supersample), OPT_NONE,
     &NUM_SUPERSAMPLE, NULL},
    OPT_CUSTOM("font", render_font_store),
    OPT_NUMBER_ONLY("slow-motion", render_opts, slow_motion, &NUM_SLOW_MOTION),
    OPT_NUMBER_ONLY("vehicle-exaggeration", render_opts, vehicle_exaggeration, &NUM_EXAGGERATION),
    OPT_OUT_FILE("gif", render_opts, gif),
    OPT_OUT_FILE("mp4", render_opts, mp4),
    OPT_END,
};

/* What the GIF and the MP4 cannot take, refused before anything is made:
 * one file named for two outputs, a GIF faster than its 0.01 s delays
 * play, an odd size in yuv420p. */
/* Measured with /usr/bin/time -f %M at 640x360 to 3840x2160, either
 * supersampling (within 10 %): a base, then bytes per frame pixel (the
 * frames in flight, the encoders) and per drawn pixel (OpenGL's buffers). */
static double render_memory_gb(int width, int height, long drawn)
{
	return 0.08 + (9.4 * width * height + 11.9 * (double)drawn) * 1e-9;
}

static int render_check_formats(const render_opts *o, diag *d)
{
	const char *names[3] = {"--apng", "--gif", "--mp4"};
	const char *files[3] = {o->apng, o->gif, o->mp4};
	for (int a = 0; a < 3; a++)
		for (int b = a + 1; b < 3; b++)
			if (files[a] && files[b] && strcmp(files[a], files[b]) == 0)
				return diag_usage(d,
				                  "%s '%s': the same file as %s; give each "
				                  "output its own file",
				                  names[b], files[b], names[a]);
	const long drawn = (long)o->width * o->height * (long)(o->supersample * o->supersample);
	if (drawn > RENDER_MAX_PIXELS)
		return diag_usage(
		    d,
		    "--size %dx%d with --supersample %g: %.3g million pixels to draw a frame "
		    "(about %.1f GB of memory); at most %.3g million (7680x4320 supersampled): "
		    "give --supersample 1 or a smaller --size",
		    o->width, o->height, o->supersample, (double)drawn * 1e-6,
		    render_memory_gb(o->width, o->height, drawn), (double)RENDER_MAX_PIXELS * 1e-6);
	if (o->gif && o->fps > RENDER_GIF_MAX_FPS)
		return diag_usage(d,
		                  "--gif with --fps %g: a GIF's frame delay is in hundredths of a "
		                  "second and players show delays under 0.02 s as 0.1 s; give "
		                  "--fps %g or less",
		                  o->fps, RENDER_GIF_MAX_FPS);
	if (o->mp4 && !render_video_size_ok(o->width, o->height))
		return diag_usage(
		    d,
		    "--mp4 with --size %dx%d: H.264 in yuv420p needs an even width and "
		    "height (e.g. --size %dx%d)",
		    o->width, o->height, o->width & ~1, o->height & ~1);
	return EXIT_OK;
}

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
	textbuf_printf(tb,
	               ",\n  \"exaggeration\": %.9g,\n  \"px_per_m\": %.9g,\n"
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
	if (rc && !j.run.fe)
		return rc;
	j.fe = j.run.fe;
	char err[RENDER_ERROR_CAP] = "";
	render_status rs = RENDER_OK;
	/* a renderer without the writer asked for: said once the input is good */
	if (!rc && RAILWAVE_HAVE_RENDER && !RAILWAVE_HAVE_GIF && o->gif)
		rc = diag_fail(d, "--gif: this railwave was built without GIF output (it needs "
		                  "giflib and libimagequant: meson setup -Dgif=enabled)");
	if (!rc && RAILWAVE_HAVE_RENDER && !RAILWAVE_HAVE_VIDEO && o->mp4)
		rc = diag_fail(d, "--mp4: this railwave was built without video output (it needs "
		                  "libavcodec, libavformat and libswscale: meson setup "
		                  "-Dvideo=enabled)");
	/* the module is loaded once the run is known to be possible */
	if (!rc && !(j.rm = renderer_open("render", d)))
		rc = EXIT_RUNTIME;
	if (!rc) {
		render_def def = render_make_def(o, s, duration);
		rs = j.rm->renderer_create(&j.r, &def, err, sizeof err);
		/* a font the user named that FreeType cannot read is bad input;
		 * the default one missing is the installation's failure */
		if (rs != RENDER_OK)
			rc = diag_set(d,
			              rs == RENDER_ERR_FONT && o->font ? EXIT_USAGE : EXIT_RUNTIME,
			              "render: %s", err[0] ? err : j.rm->status_message(rs));
	}
	/* the directory is made (or emptied) once the run is known to be
	 * possible and OpenGL and the font are there */
	if (!rc && o->out)
		rc = render_prepare_dir(o->out, o->force, d);
	if (rc) {
		if (j.rm)
			j.rm->renderer_destroy(j.r);
		rw_fe_destroy(j.fe);
		return rc;
	}
	render_encoder_def ed = {.dir = o->out,
	                         .apng = o->apng,
	                         .width = o->width,
	                         .height = o->height,
	                         .frames = frames,
	                         .fps = o->fps,
	                         .depth = 3,
	                         .gif = o->gif,
	                         .video = o->mp4};
	rs = j.rm->encoder_create(&j.enc, &ed, err, sizeof err);
	j.snap = malloc(sizeof *j.snap);
	j.rows = calloc((size_t)frames, sizeof *j.rows);
	j.vehicle0 = calloc(1, sizeof *j.vehicle0);
	const rw_vehicle *veh = rw_fe_vehicle(j.fe);
	if (veh) {
		const rw_formula *fm = &rw_vehicle_get_def(veh)->formula;
		render_vehicle shape = {.coupled = true,
		                        .sections = fm->sections,
		                        .bogies = fm->bogies,
		                        .wheels = rw_fe_loads(j.fe)->wheel_count};
		j.nv = vehicle_values(&shape);
		j.veh = calloc((size_t)frames * (size_t)j.nv, sizeof *j.veh);
	}
	if (rs != RENDER_OK) {
		rc = diag_fail(d, "render: %s", err[0] ? err : j.rm->status_message(rs));
		goto done;
	}
	if (!j.snap || !j.rows || !j.vehicle0 || (j.nv > 0 && !j.veh)) {
		rc = diag_fail(d, "out of memory");
		goto done;
	}
	progress p;
	memset(&p, 0, sizeof p);
	rc = render_loop(&j, &j.run.beam, &p, d);
	rs = j.rm->encoder_finish(j.enc, err, sizeof err);
	if (j.interrupted)
		rc = render_interrupted_note(o, frames, j.rm->encoder_done(j.enc), d);
	else if (!rc && rs != RENDER_OK)
		rc = diag_fail(d, "render: %s", err);
	if (!rc)
		progress_show(&p, frames);
	if (!rc && o->out) {
		textbuf tb;
		textbuf_init(&tb);
		render_sidecar(&tb, o, s, frames, j.rows, j.vehicle0, j.rm->renderer_gl_info(j.r));
		char path[4200];
		snprintf(path, sizeof path, "%s/frames.json", o->out);
		rc = output_file(&tb, path, "--out", d);
		textbuf_free(&tb);
	}
done:
	j.rm->encoder_destroy(j.enc);
	j.rm->renderer_destroy(j.r);
	rw_fe_destroy(j.fe);
	free(j.snap);
	free(j.rows);
	free(j.veh);
	free(j.vehicle0);
	return rc;
}

/* The options read and checked, and the frame count and run length: what
 * render knows from its command line alone. */
static int render_parse(int argc, char **argv, render_opts *o, bool *help, diag *d)
{
	memset(o, 0, sizeof *o);
	o->fps = 30.0;
	o->width = 1920;
	o->height = 1080;
	o->supersample = 2.0;
	o->camera = RENDER_CAMERA_SIDE;
	o->slow_motion = 1.0;
	scenario_opts_init(&o->scn);
	const opt_group groups[] = {
	    {PHYS_OPTIONS, &o->scn.phys, NULL},
	    {VARIATION_OPTIONS, &o->scn.var, NULL},
	    {RENDER_OPTIONS, o, NULL},
	    {MODEL_OPTIONS, &o->scn.model, NULL},
	    {IRREGULARITY_OPTIONS, &o->scn.irr, NULL},
	};
	int rc = opt_parse("render", argc, argv, groups, 5, help, d);
	if (rc || *help)
		return rc;
	if (o->has_duration && o->has_frames)
		return diag_usage(d, "--duration %g with --frames %g: give one of them",
		                  o->duration, o->frames);
	if (!o->out && !o->apng && !o->gif && !o->mp4)
		return diag_usage(d, "render: give --out DIR, --apng FILE, --gif FILE and/or --mp4 "
		                     "FILE (see railwave render --help)");
	rc = render_check_formats(o, d);
	if (rc)
		return rc;
	/* frames per simulated second */
	double rate = o->fps * o->slow_motion;
	double frames_d =
	    o->has_frames
	        ? o->frames
	        : floor((o->has_duration ? o->duration : RENDER_DEFAULT_DURATION_S) * rate + 1e-9) +
	              1.0;
	if (frames_d > RENDER_MAX_FRAMES)
		return diag_usage(d,
		                  "render: %.0f frames, more than %d (shorten --duration or "
		                  "lower --fps)",
		                  frames_d, RENDER_MAX_FRAMES);
	if (o->vehicle_exaggeration > 0.0 && o->scn.model.model != MODEL_VEHICLE)
		return diag_usage(d, "--vehicle-exaggeration %g: needs --model vehicle",
		                  o->vehicle_exaggeration);
	o->frame_count = (int)frames_d;
	o->run_duration = (o->frame_count - 1) / rate;
	return EXIT_OK;
}

int render_check_args(int argc, char **argv, diag *d)
{
	render_opts o;
	bool help;
	int rc = render_parse(argc, argv, &o, &help, d);
	if (rc || help)
		return rc;
	scenario *s = rw_alloc_zero(1, sizeof *s);
	if (!s)
		return diag_fail(d, "out of memory");
	rc = scenario_build(&o.scn, s, d);
	scenario_free(s);
	rw_free(s);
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
