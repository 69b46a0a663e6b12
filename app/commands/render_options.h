/* railwave render: its options, read and checked (commands/render_options.c)
 * for the frames it makes (commands/render_frames.c). */
#ifndef RAILWAVE_APP_RENDER_OPTIONS_H
#define RAILWAVE_APP_RENDER_OPTIONS_H

#include "cli/diag.h"
#include "config/scenario_options.h"
#include "render.h"

#include <stdbool.h>
#include <stdio.h>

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

void render_help(FILE *f);
/* The options read and checked, and the frame count and run length: what
 * render knows from its command line alone (argv[0] is the subcommand's
 * name; *help set for --help). */
int render_parse(int argc, char **argv, render_opts *o, bool *help, diag *d);

#endif
