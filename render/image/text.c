/* railwave renderer: FreeType glyphs rasterised once, drawn many times. */
#include "image/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Code points beyond ASCII the frames use. */
static const unsigned long text_extra[] = {
    0x00D7, /* multiplication sign */
    0x03BE, /* xi */
    0x03BC, /* mu */
    0x00B0, /* degree */
    0x00B2, /* superscript two */
    0x00B7, /* middle dot */
    0x00B1, /* plus-minus */
    0x2013, /* en dash */
    0x2212, /* minus */
    0x2191, /* up arrow */
    0x2193, /* down arrow */
    0x2190, /* left arrow */
    0x2192, /* right arrow */
    0x2248, /* almost equal */
    0x2264, /* less or equal */
};
#define TEXT_EXTRA  (sizeof text_extra / sizeof text_extra[0])
#define TEXT_GLYPHS (95 + TEXT_EXTRA)
#define TEXT_FAR_PX 1e6 /* beyond any image (8192 a side, supersampled) */

typedef struct glyph {
	int w, h;       /* bitmap size, px */
	int left, top;  /* bearing: bitmap origin relative to the pen, px (top: up) */
	double advance; /* px */
	size_t offset;  /* into the font's bitmap block */
} glyph;

typedef struct text_size {
	int px;
	double ascent;
	glyph glyphs[TEXT_GLYPHS];
} text_size;

struct text_font {
	int count;
	text_size sizes[TEXT_MAX_SIZES];
	uint8_t *bitmaps;
};

/* The glyph slot of a code point, or -1. */
static int text_slot(unsigned long cp)
{
	if (cp >= 32 && cp < 127)
		return (int)(cp - 32);
	for (size_t i = 0; i < TEXT_EXTRA; i++)
		if (text_extra[i] == cp)
			return (int)(95 + i);
	return -1;
}

static unsigned long text_codepoint(int slot)
{
	return slot < 95 ? (unsigned long)(slot + 32) : text_extra[slot - 95];
}

/* Decodes one UTF-8 character; advances *s. Invalid bytes give '?'. */
static unsigned long text_next(const char **s)
{
	const unsigned char *p = (const unsigned char *)*s;
	unsigned long cp;
	int n;
	if (p[0] < 0x80) {
		cp = p[0];
		n = 1;
	} else if ((p[0] & 0xE0) == 0xC0 && (p[1] & 0xC0) == 0x80) {
		cp = ((p[0] & 0x1Fu) << 6) | (p[1] & 0x3Fu);
		n = 2;
	} else if ((p[0] & 0xF0) == 0xE0 && (p[1] & 0xC0) == 0x80 && (p[2] & 0xC0) == 0x80) {
		cp = ((p[0] & 0x0Fu) << 12) | ((p[1] & 0x3Fu) << 6) | (p[2] & 0x3Fu);
		n = 3;
	} else {
		cp = '?';
		n = 1;
	}
	*s += n;
	return cp;
}

/* Rasterises every glyph of every size, twice: once to size the block,
 * once to fill it. */
static render_status text_rasterise(text_font *f, FT_Face face, bool fill, size_t *total)
{
	size_t off = 0;
	for (int k = 0; k < f->count; k++) {
		text_size *ts = &f->sizes[k];
		if (FT_Set_Pixel_Sizes(face, 0, (FT_UInt)ts->px))
			return RENDER_ERR_FONT;
		ts->ascent = (double)face->size->metrics.ascender / 64.0;
		for (int i = 0; i < (int)TEXT_GLYPHS; i++) {
			glyph *g = &ts->glyphs[i];
			FT_UInt gi = FT_Get_Char_Index(face, text_codepoint(i));
			FT_Error e = FT_Load_Glyph(face, gi, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT);
			if (e)
				return e == FT_Err_Out_Of_Memory ? RENDER_ERR_NOMEM
				                                 : RENDER_ERR_FONT;
			FT_GlyphSlot slot = face->glyph;
			if (slot->bitmap.pixel_mode != FT_PIXEL_MODE_GRAY)
				return RENDER_ERR_FONT;
			g->w = (int)slot->bitmap.width;
			g->h = (int)slot->bitmap.rows;
			g->left = slot->bitmap_left;
			g->top = slot->bitmap_top;
			g->advance = (double)slot->linearHoriAdvance / 65536.0;
			g->offset = off;
			if (fill)
				for (int r = 0; r < g->h; r++)
					memcpy(f->bitmaps + off + (size_t)r * (size_t)g->w,
					       slot->bitmap.buffer + r * slot->bitmap.pitch,
					       (size_t)g->w);
			off += (size_t)g->w * (size_t)g->h;
		}
	}
	*total = off;
	return RENDER_OK;
}

render_status text_font_create(text_font **out, const char *path, const int *sizes, int count,
                               char *err, size_t cap)
{
	*out = NULL;
	if (count < 1 || count > TEXT_MAX_SIZES) {
		snprintf(err, cap, "internal error: %d font sizes", count);
		return RENDER_ERR_RANGE;
	}
	text_font *f = calloc(1, sizeof *f);
	if (!f)
		return RENDER_ERR_NOMEM;
	f->count = count;
	for (int i = 0; i < count; i++)
		f->sizes[i].px = sizes[i] < 6 ? 6 : sizes[i];
	FT_Library lib;
	if (FT_Init_FreeType(&lib)) { /* it allocates, and opens nothing */
		free(f);
		snprintf(err, cap, "cannot initialise FreeType: out of memory");
		return RENDER_ERR_NOMEM;
	}
	FT_Face face;
	FT_Error fe = FT_New_Face(lib, path, 0, &face);
	if (fe) {
		FT_Done_FreeType(lib);
		free(f);
		/* Debian's FreeType is built without FT_Error_String's texts */
		const char *why = fe == FT_Err_Unknown_File_Format
		                      ? "not a font file FreeType knows"
		                  : fe == FT_Err_Cannot_Open_Resource ? "cannot be opened"
		                  : fe == FT_Err_Invalid_File_Format  ? "a damaged font file"
		                                                      : "FreeType cannot read it";
		if (fe == FT_Err_Out_Of_Memory) {
			snprintf(err, cap, "loading the font '%s': out of memory", path);
			return RENDER_ERR_NOMEM;
		}
		snprintf(err, cap, "cannot load the font '%s': %s (FreeType error %d)%s", path, why,
		         (int)fe,
		         strcmp(path, RENDER_DEFAULT_FONT) == 0 ? "; install fonts-dejavu-core"
		                                                : "");
		return RENDER_ERR_FONT;
	}
	size_t total = 0;
	render_status st = text_rasterise(f, face, false, &total);
	if (st == RENDER_OK) {
		f->bitmaps = malloc(total ? total : 1);
		st = f->bitmaps ? text_rasterise(f, face, true, &total) : RENDER_ERR_NOMEM;
	}
	FT_Done_Face(face);
	FT_Done_FreeType(lib);
	if (st != RENDER_OK) {
		if (st == RENDER_ERR_FONT)
			snprintf(err, cap, "the font '%s' lacks glyphs railwave needs", path);
		text_font_destroy(f);
		return st;
	}
	*out = f;
	return RENDER_OK;
}

void text_font_destroy(text_font *f)
{
	if (!f)
		return;
	free(f->bitmaps);
	free(f);
}

static const text_size *text_sz(const text_font *f, int size)
{
	if (size < 0)
		size = 0;
	if (size >= f->count)
		size = f->count - 1;
	return &f->sizes[size];
}

double text_width(const text_font *f, int size, const char *s)
{
	const text_size *ts = text_sz(f, size);
	double w = 0.0;
	while (*s) {
		int slot = text_slot(text_next(&s));
		if (slot < 0)
			slot = '?' - 32;
		w += ts->glyphs[slot].advance;
	}
	return w;
}

double text_ascent(const text_font *f, int size) { return 0.73 * text_sz(f, size)->px; }

/* One glyph at integer pixel position (pen x rounded). */
static void text_glyph(render_image *img, const text_font *f, const glyph *g, int x, int y, rgba c)
{
	const uint8_t *bm = f->bitmaps + g->offset;
	for (int r = 0; r < g->h; r++)
		for (int q = 0; q < g->w; q++) {
			uint8_t a = bm[r * g->w + q];
			if (a)
				cv_blend(img, x + g->left + q, y - g->top + r, c, a / 255.0);
		}
}

/* A pen position in whole pixels, bounded before the conversion: text placed
 * far off the image (or at no number) stays off it, clear of int overflow
 * in text_glyph's sums. */
static int text_px(double v) { return (int)lround(fmin(fmax(v, -TEXT_FAR_PX), TEXT_FAR_PX)); }

double text_draw(render_image *img, const text_font *f, int size, double x, double y, double align,
                 const char *s, rgba c)
{
	const text_size *ts = text_sz(f, size);
	double w = text_width(f, size, s);
	double pen = x - align * w;
	int base = text_px(y);
	while (*s) {
		int slot = text_slot(text_next(&s));
		if (slot < 0)
			slot = '?' - 32;
		const glyph *g = &ts->glyphs[slot];
		text_glyph(img, f, g, text_px(pen), base, c);
		pen += g->advance;
	}
	return w;
}

void text_draw_vertical(render_image *img, const text_font *f, int size, double x, double y,
                        const char *s, rgba c)
{
	const text_size *ts = text_sz(f, size);
	double w = text_width(f, size, s);
	/* pen runs upward from y + w/2; a glyph's column q maps to row -q */
	double pen = y + 0.5 * w;
	int base = text_px(x);
	while (*s) {
		int slot = text_slot(text_next(&s));
		if (slot < 0)
			slot = '?' - 32;
		const glyph *g = &ts->glyphs[slot];
		const uint8_t *bm = f->bitmaps + g->offset;
		int py = text_px(pen);
		for (int r = 0; r < g->h; r++)
			for (int q = 0; q < g->w; q++) {
				uint8_t a = bm[r * g->w + q];
				if (a)
					cv_blend(img, base - g->top + r, py - g->left - q, c,
					         a / 255.0);
			}
		pen -= g->advance;
	}
}
