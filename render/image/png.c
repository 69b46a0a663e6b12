/* railwave renderer: PNG through libpng into memory, whole-or-absent files,
 * and the animated PNG chunks (acTL, fcTL, fdAT) libpng does not write. */
#include "render.h"

#include <png.h>
#include <zlib.h>

#include "afile.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define PNG_ARENA_BYTES ((size_t)8 << 20) /* libpng + zlib state for one image */
#define PNG_ZBUF_BYTES  ((size_t)1 << 18) /* IDAT chunks of 256 KiB */

/* ----------------------------------------------------------------- image */

render_status render_image_alloc(render_image *img, int width, int height)
{
	memset(img, 0, sizeof *img);
	if (width < 1 || height < 1 || width > RENDER_MAX_SIZE || height > RENDER_MAX_SIZE)
		return RENDER_ERR_RANGE;
	img->width = width;
	img->height = height;
	img->stride = 3 * (size_t)width;
	img->px = calloc((size_t)height, img->stride);
	return img->px ? RENDER_OK : RENDER_ERR_NOMEM;
}

void render_image_free(render_image *img)
{
	free(img->px);
	memset(img, 0, sizeof *img);
}

/* ------------------------------------------------------------ PNG encoder */

struct render_png {
	int max_width, max_height;
	uint8_t *arena; /* libpng's and zlib's allocations for one image */
	size_t arena_used;
	uint8_t *out; /* the encoded file */
	size_t out_len, out_cap;
	bool overflow;
	jmp_buf jmp;
};

/* libpng's allocator: a bump pointer into the arena, reset per image. */
static png_voidp png_arena_alloc(png_structp p, png_alloc_size_t n)
{
	render_png *png = png_get_mem_ptr(p);
	size_t need = (n + 15) & ~(size_t)15;
	if (png->arena_used + need > PNG_ARENA_BYTES)
		return NULL;
	void *ptr = png->arena + png->arena_used;
	png->arena_used += need;
	return ptr;
}

static void png_arena_free(png_structp p, png_voidp ptr)
{
	(void)p;
	(void)ptr; /* released all at once by the next image */
}

static void png_mem_write(png_structp p, png_bytep data, size_t n)
{
	render_png *png = png_get_io_ptr(p);
	if (png->out_len + n > png->out_cap) {
		png->overflow = true;
		png_error(p, "output buffer full");
	}
	memcpy(png->out + png->out_len, data, n);
	png->out_len += n;
}

static void png_mem_flush(png_structp p) { (void)p; }

static void png_on_error(png_structp p, png_const_charp msg)
{
	(void)msg;
	render_png *png = png_get_error_ptr(p);
	longjmp(png->jmp, 1);
}

static void png_on_warning(png_structp p, png_const_charp msg)
{
	(void)p;
	(void)msg;
}

render_status render_png_create(render_png **out, int max_width, int max_height)
{
	*out = NULL;
	if (max_width < 1 || max_height < 1 || max_width > RENDER_MAX_SIZE ||
	    max_height > RENDER_MAX_SIZE)
		return RENDER_ERR_RANGE;
	render_png *png = calloc(1, sizeof *png);
	if (!png)
		return RENDER_ERR_NOMEM;
	size_t raw = (size_t)max_height * (3 * (size_t)max_width + 1);
	/* deflate's worst case on incompressible data, plus chunk framing */
	png->out_cap = raw + raw / 64 + ((size_t)64 << 10);
	png->arena = malloc(PNG_ARENA_BYTES);
	png->out = malloc(png->out_cap);
	png->max_width = max_width;
	png->max_height = max_height;
	if (!png->arena || !png->out) {
		render_png_destroy(png);
		return RENDER_ERR_NOMEM;
	}
	*out = png;
	return RENDER_OK;
}

void render_png_destroy(render_png *png)
{
	if (!png)
		return;
	free(png->arena);
	free(png->out);
	free(png);
}

render_status render_png_encode(render_png *png, const render_image *img, const uint8_t **data,
                                size_t *size)
{
	if (img->width > png->max_width || img->height > png->max_height)
		return RENDER_ERR_RANGE;
	png->arena_used = 0;
	png->out_len = 0;
	png->overflow = false;
	png_structp p =
	    png_create_write_struct_2(PNG_LIBPNG_VER_STRING, png, png_on_error, png_on_warning, png,
	                              png_arena_alloc, png_arena_free);
	if (!p)
		return RENDER_ERR_NOMEM;
	png_infop info = png_create_info_struct(p);
	if (!info || setjmp(png->jmp)) {
		/* the arena is simply reused: nothing to free */
		return png->overflow ? RENDER_ERR_RANGE : RENDER_ERR_PNG;
	}
	png_set_write_fn(p, png, png_mem_write, png_mem_flush);
	png_set_IHDR(p, info, (png_uint_32)img->width, (png_uint_32)img->height, 8,
	             PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
	             PNG_FILTER_TYPE_DEFAULT);
	/* Fixed settings: the same image gives the same bytes. SUB costs
	 * little and halves the size of the smooth gradients of a frame. */
	png_set_filter(p, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
	png_set_compression_level(p, 2);
	png_set_compression_mem_level(p, 8);
	png_set_compression_window_bits(p, 15);
	png_set_compression_strategy(p, Z_DEFAULT_STRATEGY);
	png_set_compression_buffer_size(p, PNG_ZBUF_BYTES);
	png_write_info(p, info);
	for (int y = 0; y < img->height; y++)
		png_write_row(p, img->px + (size_t)y * img->stride);
	png_write_end(p, info);
	*data = png->out;
	*size = png->out_len;
	return RENDER_OK;
}

/* ------------------------------------------------------------------ files */

/* Files go through the one writer of whole-or-absent files (common/afile.h):
 * a temporary file beside the target, synced and renamed over it. */
static render_status io_error(char *err, size_t cap, const char *path, int e)
{
	snprintf(err, cap, "cannot write '%s': %s", path, strerror(e));
	return RENDER_ERR_IO;
}

render_status render_file_write_atomic(const char *path, const uint8_t *data, size_t size,
                                       char *err, size_t cap)
{
	int e = afile_write_all(path, data, size);
	return e ? io_error(err, cap, path, e) : RENDER_OK;
}

render_status render_png_write(const char *path, const render_image *img, char *err, size_t cap)
{
	render_png *png;
	render_status st = render_png_create(&png, img->width, img->height);
	if (st != RENDER_OK) {
		snprintf(err, cap, "%s", render_status_message(st));
		return st;
	}
	const uint8_t *data;
	size_t size;
	st = render_png_encode(png, img, &data, &size);
	if (st != RENDER_OK)
		snprintf(err, cap, "encoding '%s': %s", path, render_status_message(st));
	else
		st = render_file_write_atomic(path, data, size, err, cap);
	render_png_destroy(png);
	return st;
}

/* ------------------------------------------------------------------- APNG */

struct render_apng {
	afile file;    /* open from create to finish */
	int write_err; /* the first failed write's errno value */
	char path[4096];
	int frames, added;
	uint32_t seq; /* shared by fcTL and fdAT */
	uint32_t width, height;
	uint16_t delay_num, delay_den;
	bool failed;
};

static void put32(uint8_t *p, uint32_t v)
{
	p[0] = (uint8_t)(v >> 24);
	p[1] = (uint8_t)(v >> 16);
	p[2] = (uint8_t)(v >> 8);
	p[3] = (uint8_t)v;
}

static uint32_t get32(const uint8_t *p)
{
	return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* One chunk: length, type, [seq], data, CRC over type, seq and data. */
static bool apng_chunk(render_apng *a, const char *type, bool with_seq, uint32_t seq,
                       const uint8_t *data, size_t len)
{
	uint8_t head[12];
	size_t hl = with_seq ? 12 : 8;
	put32(head, (uint32_t)(len + (with_seq ? 4 : 0)));
	memcpy(head + 4, type, 4);
	if (with_seq)
		put32(head + 8, seq);
	uLong crc = crc32(0L, head + 4, (uInt)(hl - 4));
	if (len > 0) /* crc32 with no buffer would restart the CRC */
		crc = crc32(crc, data, (uInt)len);
	uint8_t tail[4];
	put32(tail, (uint32_t)crc);
	int e = afile_write(&a->file, head, hl);
	if (!e && len > 0)
		e = afile_write(&a->file, data, len);
	if (!e)
		e = afile_write(&a->file, tail, 4);
	if (e && !a->write_err)
		a->write_err = e;
	return e == 0;
}

render_status render_apng_create(render_apng **out, const char *path, int frames, double fps,
                                 char *err, size_t cap)
{
	*out = NULL;
	if (frames < 1 || !(fps > 0.0)) {
		snprintf(err, cap, "internal error: %d frames at %g fps", frames, fps);
		return RENDER_ERR_RANGE;
	}
	render_apng *a = calloc(1, sizeof *a);
	if (!a)
		return RENDER_ERR_NOMEM;
	snprintf(a->path, sizeof a->path, "%s", path);
	int e = afile_open(&a->file, path);
	if (e) {
		free(a);
		return io_error(err, cap, path, e);
	}
	a->frames = frames;
	/* the delay 1/fps as a fraction of 16-bit integers */
	double den = round(fps * 1000.0);
	if (den <= 65535.0 && fabs(den / 1000.0 - fps) < 1e-9) {
		a->delay_num = 1000;
		a->delay_den = (uint16_t)den;
	} else {
		a->delay_num = 1;
		a->delay_den = (uint16_t)fmin(65535.0, fmax(1.0, round(fps)));
	}
	*out = a;
	return RENDER_OK;
}

render_status render_apng_add(render_apng *a, const uint8_t *png, size_t size, char *err,
                              size_t cap)
{
	static const uint8_t sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
	if (a->failed || a->added >= a->frames || size < 8 + 25 || memcmp(png, sig, 8) != 0 ||
	    memcmp(png + 12, "IHDR", 4) != 0) {
		snprintf(err, cap, "internal error: not a PNG frame, or too many frames");
		return RENDER_ERR_PNG;
	}
	const uint8_t *ihdr = png + 16;
	bool ok = true;
	if (a->added == 0) {
		a->width = get32(ihdr);
		a->height = get32(ihdr + 4);
		uint8_t actl[8];
		put32(actl, (uint32_t)a->frames);
		put32(actl + 4, 0); /* loop forever */
		ok = afile_write(&a->file, sig, 8) == 0 &&
		     apng_chunk(a, "IHDR", false, 0, ihdr, 13) &&
		     apng_chunk(a, "acTL", false, 0, actl, 8);
	} else if (get32(ihdr) != a->width || get32(ihdr + 4) != a->height) {
		snprintf(err, cap, "internal error: APNG frames of different sizes");
		return RENDER_ERR_PNG;
	}
	uint8_t fctl[26];
	put32(fctl, a->width);
	put32(fctl + 4, a->height);
	put32(fctl + 8, 0);  /* x offset */
	put32(fctl + 12, 0); /* y offset */
	fctl[16] = (uint8_t)(a->delay_num >> 8);
	fctl[17] = (uint8_t)a->delay_num;
	fctl[18] = (uint8_t)(a->delay_den >> 8);
	fctl[19] = (uint8_t)a->delay_den;
	fctl[20] = 0; /* dispose: none */
	fctl[21] = 0; /* blend: source */
	memmove(fctl + 4, fctl, 22);
	put32(fctl, a->seq);
	ok = ok && apng_chunk(a, "fcTL", false, 0, fctl, 26);
	a->seq++;
	/* the frame's IDAT chunks, as IDAT (first frame) or fdAT */
	size_t pos = 8;
	while (ok && pos + 12 <= size) {
		uint32_t len = get32(png + pos);
		const uint8_t *type = png + pos + 4;
		if (pos + 12 + (size_t)len > size)
			break;
		if (memcmp(type, "IDAT", 4) == 0) {
			if (a->added == 0) {
				ok = apng_chunk(a, "IDAT", false, 0, png + pos + 8, len);
			} else {
				ok = apng_chunk(a, "fdAT", true, a->seq, png + pos + 8, len);
				a->seq++;
			}
		}
		pos += 12 + (size_t)len;
	}
	if (!ok) {
		a->failed = true;
		snprintf(err, cap, "cannot write '%s': %s", a->path, strerror(a->write_err));
		return RENDER_ERR_IO;
	}
	a->added++;
	return RENDER_OK;
}

render_status render_apng_finish(render_apng *a, char *err, size_t cap)
{
	if (a->failed || a->added != a->frames) {
		snprintf(err, cap, "'%s': %d of %d frames were added", a->path, a->added,
		         a->frames);
		return RENDER_ERR_IO;
	}
	int e = apng_chunk(a, "IEND", false, 0, NULL, 0) ? 0 : a->write_err;
	if (e) {
		afile_abort(&a->file);
	} else {
		e = afile_commit(&a->file);
	}
	if (e) {
		a->failed = true;
		return io_error(err, cap, a->path, e);
	}
	return RENDER_OK;
}

void render_apng_destroy(render_apng *a)
{
	if (!a)
		return;
	afile_abort(&a->file); /* nothing after a finish */
	free(a);
}
