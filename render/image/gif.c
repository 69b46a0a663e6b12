/* railwave renderer: the animated GIF writer (giflib, with libimagequant for
 * the palette).
 *
 * A palette is kept from frame to frame: made from the first frame with the
 * colour map's own colours fixed in it (a palette chosen by pixel count
 * alone would give the thin colour bar and rails few entries and band the
 * scale the reader compares them with), and later frames are remapped to
 * it with Floyd-Steinberg dithering, so that the sky and the ballast do not
 * change colour from frame to frame (flicker). When a frame fits it
 * clearly worse than the frame the palette was made from (colours that
 * were not there: the rails' colours as the wave grows, a vehicle coming
 * into view), a new palette is made from that frame, written as the
 * frame's own colour table, and kept for the next frames. The file goes
 * through the one writer of whole-or-absent files (common/afile.h).
 */
#include "render.h"

#include "afile.h"

#include <errno.h>
#include <gif_lib.h>
#include <libimagequant.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct render_gif {
	afile file;    /* open from create to finish */
	int write_err; /* the first failed write's errno value */
	char path[4096];
	int width, height, frames, added;
	double fps;
	uint8_t fixed[RENDER_GIF_MAX_FIXED][3];
	int nfixed;
	GifFileType *gif;
	liq_attr *attr;
	liq_result *palette;      /* the palette kept, made from an earlier frame */
	long palette_off;         /* blocks of that frame visibly off with it (gif_blocks_off) */
	long off_margin;          /* how many more in a frame make a new palette: 0.2 % */
	long *sums;               /* a row of blocks' colour errors, 3 * width / 8 */
	GifColorType header[256]; /* the global colour table, the first frame's */
	ColorMapObject *local;    /* a frame's own colour table, 256 entries */
	uint8_t *rgba;            /* width * height * 4, the frame as libimagequant reads it */
	uint8_t *index;           /* width * height palette indices */
	bool failed;
};

/* giflib's output: into the temporary file, keeping the first error. */
static int gif_out(GifFileType *gif, const GifByteType *data, int n)
{
	render_gif *g = gif->UserData;
	if (g->write_err || n < 0)
		return 0;
	int e = afile_write(&g->file, data, (size_t)n);
	if (e) {
		g->write_err = e;
		return 0;
	}
	return n;
}

static render_status gif_fail(render_gif *g, char *err, size_t cap, const char *what, int gif_err)
{
	g->failed = true;
	if (g->write_err) {
		snprintf(err, cap, "cannot write '%s': %s", g->path, strerror(g->write_err));
		return RENDER_ERR_IO;
	}
	snprintf(err, cap, "'%s': %s: %s", g->path, what,
	         gif_err ? GifErrorString(gif_err) : "failed");
	return RENDER_ERR_ENCODE;
}

/* The delay of frame i in hundredths of a second, the GIF's unit: the
 * rounded end time minus the rounded start time, so that the frames'
 * delays add up to the animation's length without drift (30 fps: 3, 3, 4). */
static int gif_delay(double fps, int i)
{
	return (int)(lround(100.0 * (i + 1) / fps) - lround(100.0 * i / fps));
}

render_status render_gif_create(render_gif **out, const char *path, int width, int height,
                                int frames, double fps, const uint8_t (*fixed)[3], int nfixed,
                                char *err, size_t cap)
{
	*out = NULL;
	if (frames < 1 || !(fps > 0.0) || fps > RENDER_GIF_MAX_FPS || width < 1 || height < 1 ||
	    width > 65535 || height > 65535 || nfixed < 0 || nfixed > RENDER_GIF_MAX_FIXED) {
		snprintf(err, cap, "internal error: GIF of %dx%d, %d frames at %g fps", width,
		         height, frames, fps);
		return RENDER_ERR_RANGE;
	}
	render_gif *g = calloc(1, sizeof *g);
	if (!g)
		return RENDER_ERR_NOMEM;
	g->file.fd = -1; /* not open yet: destroy must not close descriptor 0 */
	snprintf(g->path, sizeof g->path, "%s", path);
	g->width = width;
	g->height = height;
	g->frames = frames;
	g->fps = fps;
	g->nfixed = nfixed;
	if (nfixed > 0)
		memcpy(g->fixed, fixed, (size_t)nfixed * sizeof g->fixed[0]);
	size_t px = (size_t)width * (size_t)height;
	g->rgba = malloc(4 * px);
	g->index = malloc(px);
	g->attr = liq_attr_create();
	g->local = GifMakeMapObject(256, NULL);
	g->sums = malloc(3 * (size_t)(width / 8 + 1) * sizeof g->sums[0]);
	g->off_margin = 1 + (long)(width / 8) * (height / 8) / 500;
	if (!g->rgba || !g->index || !g->attr || !g->local || !g->sums) {
		render_gif_destroy(g);
		return RENDER_ERR_NOMEM;
	}
	liq_set_max_colors(g->attr, 256);
	int e = afile_open(&g->file, path);
	if (e) {
		snprintf(err, cap, "cannot write '%s': %s", path, strerror(e));
		render_gif_destroy(g);
		return RENDER_ERR_IO;
	}
	int gif_err = 0;
	g->gif = EGifOpen(g, gif_out, &gif_err);
	if (!g->gif) {
		render_status st = gif_fail(g, err, cap, "giflib", gif_err);
		render_gif_destroy(g);
		return st;
	}
	EGifSetGifVersion(g->gif, true); /* the delays and the loop need GIF89a */
	*out = g;
	return RENDER_OK;
}

/* How many 8 x 8 blocks of the remapped frame are visibly off in their
 * mean colour (by more than GIF_OFF levels of 255 in a channel): dithering
 * averages out over a block, a colour the palette lacks does not, and a
 * whole-frame error would hide a small region gone wrong (the rails).
 * libimagequant's own error figure is not made when it dithers. */
#define GIF_BLOCK 8
#define GIF_OFF   4.0

static long gif_blocks_off(render_gif *g, const liq_palette *pal)
{
	int bw = g->width / GIF_BLOCK;
	long off = 0;
	for (int by = 0; by + GIF_BLOCK <= g->height; by += GIF_BLOCK) {
		memset(g->sums, 0, (size_t)bw * 3 * sizeof g->sums[0]);
		for (int y = by; y < by + GIF_BLOCK; y++) {
			size_t row = (size_t)y * (size_t)g->width;
			for (int x = 0; x < bw * GIF_BLOCK; x++) {
				const liq_color *c = &pal->entries[g->index[row + (size_t)x]];
				const uint8_t *s = g->rgba + 4 * (row + (size_t)x);
				long *d = g->sums + 3 * (x / GIF_BLOCK);
				d[0] += c->r - s[0];
				d[1] += c->g - s[1];
				d[2] += c->b - s[2];
			}
		}
		for (int k = 0; k < 3 * bw; k += 3)
			off += labs(g->sums[k]) > GIF_OFF * GIF_BLOCK * GIF_BLOCK ||
			       labs(g->sums[k + 1]) > GIF_OFF * GIF_BLOCK * GIF_BLOCK ||
			       labs(g->sums[k + 2]) > GIF_OFF * GIF_BLOCK * GIF_BLOCK;
	}
	return off;
}

/* The palette as a GIF colour table (its size a power of two: unused
 * entries stay black). */
static void gif_colours(ColorMapObject *map, const liq_palette *pal)
{
	memset(map->Colors, 0, (size_t)map->ColorCount * sizeof map->Colors[0]);
	for (unsigned i = 0; i < pal->count && i < (unsigned)map->ColorCount; i++) {
		map->Colors[i].Red = pal->entries[i].r;
		map->Colors[i].Green = pal->entries[i].g;
		map->Colors[i].Blue = pal->entries[i].b;
	}
}

/* The header written with the first frame's palette (in g->local): the screen, the
 * global colour table and the loop-forever application block. */
static bool gif_header(render_gif *g)
{
	bool ok = EGifPutScreenDesc(g->gif, g->width, g->height, 8, 0, g->local) == GIF_OK;
	static const GifByteType app[11] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
	static const GifByteType loop[3] = {1, 0, 0}; /* sub-block 1: loop count 0, forever */
	ok = ok && EGifPutExtensionLeader(g->gif, APPLICATION_EXT_FUNC_CODE) == GIF_OK &&
	     EGifPutExtensionBlock(g->gif, 11, app) == GIF_OK &&
	     EGifPutExtensionBlock(g->gif, 3, loop) == GIF_OK &&
	     EGifPutExtensionTrailer(g->gif) == GIF_OK;
	return ok;
}

render_status render_gif_add(render_gif *g, const render_image *img, char *err, size_t cap)
{
	if (g->failed || g->added >= g->frames || img->width != g->width ||
	    img->height != g->height) {
		snprintf(err, cap, "internal error: '%s': a GIF frame of another size, or too many",
		         g->path);
		return RENDER_ERR_RANGE;
	}
	for (int y = 0; y < g->height; y++) {
		const uint8_t *s = img->px + (size_t)y * img->stride;
		uint8_t *d = g->rgba + (size_t)y * (size_t)g->width * 4;
		for (int x = 0; x < g->width; x++, s += 3, d += 4) {
			d[0] = s[0];
			d[1] = s[1];
			d[2] = s[2];
			d[3] = 255;
		}
	}
	liq_image *li = liq_image_create_rgba(g->attr, g->rgba, g->width, g->height, 0.0);
	if (!li)
		return gif_fail(g, err, cap, "libimagequant could not take the frame", 0);
	size_t n = (size_t)g->width * (size_t)g->height;
	liq_error le = LIQ_OK;
	bool fresh = !g->palette;
	if (!fresh) {
		le = liq_write_remapped_image(g->palette, li, g->index, n);
		/* more blocks visibly off than in the palette's own frame, by
		 * 0.2 % of the blocks: colours it lacks have come in */
		long off = gif_blocks_off(g, liq_get_palette(g->palette));
		fresh = le == LIQ_OK && off > g->palette_off + g->off_margin;
	}
	if (le == LIQ_OK && fresh) {
		for (int i = 0; le == LIQ_OK && i < g->nfixed; i++)
			le = liq_image_add_fixed_color(
			    li, (liq_color){g->fixed[i][0], g->fixed[i][1], g->fixed[i][2], 255});
		liq_result *res = NULL;
		if (le == LIQ_OK)
			le = liq_image_quantize(li, g->attr, &res);
		if (le == LIQ_OK)
			le = liq_set_dithering_level(res, 1.0f);
		if (le == LIQ_OK)
			le = liq_write_remapped_image(res, li, g->index, n);
		if (le == LIQ_OK) {
			if (g->palette)
				liq_result_destroy(g->palette);
			g->palette = res;
			g->palette_off = gif_blocks_off(g, liq_get_palette(res));
		} else if (res) {
			liq_result_destroy(res);
		}
	}
	liq_image_destroy(li);
	if (le != LIQ_OK)
		return gif_fail(g, err, cap, "libimagequant could not make the palette", 0);
	/* remapping refines the palette to the frame it remaps: what the frame
	 * was written with goes with it, as its own table when it is not the
	 * header's */
	gif_colours(g->local, liq_get_palette(g->palette));
	if (g->added == 0) {
		memcpy(g->header, g->local->Colors, sizeof g->header);
		if (!gif_header(g))
			return gif_fail(g, err, cap, "the header", g->gif->Error);
	}
	bool global = memcmp(g->header, g->local->Colors, sizeof g->header) == 0;
	GraphicsControlBlock gcb = {DISPOSE_DO_NOT, false, gif_delay(g->fps, g->added),
	                            NO_TRANSPARENT_COLOR};
	GifByteType ext[4];
	EGifGCBToExtension(&gcb, ext);
	if (EGifPutExtension(g->gif, GRAPHICS_EXT_FUNC_CODE, 4, ext) != GIF_OK ||
	    EGifPutImageDesc(g->gif, 0, 0, g->width, g->height, false, global ? NULL : g->local) !=
	        GIF_OK ||
	    EGifPutLine(g->gif, g->index, g->width * g->height) != GIF_OK)
		return gif_fail(g, err, cap, "a frame", g->gif->Error);
	g->added++;
	return RENDER_OK;
}

render_status render_gif_finish(render_gif *g, char *err, size_t cap)
{
	if (g->failed || g->added != g->frames) {
		snprintf(err, cap, "'%s': %d of %d frames were added", g->path, g->added,
		         g->frames);
		return RENDER_ERR_IO;
	}
	/* writes the trailer and frees giflib's state; our file stays open */
	int gif_err = 0;
	int rc = EGifCloseFile(g->gif, &gif_err);
	g->gif = NULL;
	if (rc != GIF_OK || g->write_err) {
		render_status st = gif_fail(g, err, cap, "the trailer", gif_err);
		afile_abort(&g->file);
		return st;
	}
	int e = afile_commit(&g->file);
	if (e) {
		g->failed = true;
		snprintf(err, cap, "cannot write '%s': %s", g->path, strerror(e));
		return RENDER_ERR_IO;
	}
	return RENDER_OK;
}

void render_gif_destroy(render_gif *g)
{
	if (!g)
		return;
	if (g->gif) {
		int gif_err;
		g->write_err = g->write_err ? g->write_err : EPIPE; /* nothing more to the file */
		EGifCloseFile(g->gif, &gif_err);
	}
	afile_abort(&g->file); /* nothing after a finish */
	if (g->palette)
		liq_result_destroy(g->palette);
	if (g->attr)
		liq_attr_destroy(g->attr);
	GifFreeMapObject(g->local);
	free(g->sums);
	free(g->rgba);
	free(g->index);
	free(g);
}
