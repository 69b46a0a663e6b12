/* railwave render: its options, its help, and what they refuse before
 * anything is made. */
#include "commands/render_options.h"

#include "cli/diag.h"
#include "cli/options.h"
#include "commands/commands.h"
#include "config/scenario.h"
#include "railwave/alloc.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define RENDER_DEFAULT_DURATION_S 2.0
#define RENDER_MAX_FRAMES         99999

static const num_spec NUM_RDURATION = {"s", 0.0, 3600.0, false};
static const num_spec NUM_RFRAMES = {"frames", 1.0, RENDER_MAX_FRAMES, false};
static const num_spec NUM_FPS = {"frames per second", 1.0, 240.0, false};
static const num_spec NUM_EXAGGERATION = {"times", 0.0, 1e7, true};
static const num_spec NUM_SUPERSAMPLE = {"(1 or 2)", 1.0, 2.0, false};
/* Slower than real time only: an impact lasts milliseconds, a frame 33. */
static const num_spec NUM_SLOW_MOTION = {"a slow-down factor", 1.0, 1e4, false};

void render_help(FILE *f)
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

int render_parse(int argc, char **argv, render_opts *o, bool *help, diag *d)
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
