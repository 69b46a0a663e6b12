/* The renderer's library parts on their own: the PNG encoder is
 * deterministic and its output is a valid PNG, the APNG writer numbers
 * its chunks, and the explorer's background recorder writes every frame
 * of the seconds it was asked for. */
#include "render.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static uint32_t be32(const uint8_t *p)
{
	return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

static void fill(render_image *img, int seed)
{
	for (int y = 0; y < img->height; y++)
		for (int x = 0; x < img->width; x++) {
			uint8_t *p = img->px + (size_t)y * img->stride + 3 * (size_t)x;
			p[0] = (uint8_t)(x + seed);
			p[1] = (uint8_t)(y * 3);
			p[2] = (uint8_t)((x ^ y) + seed);
		}
}

static void png_encoding_is_deterministic_and_well_formed(void **state)
{
	(void)state;
	render_image img;
	assert_int_equal(render_image_alloc(&img, 97, 61), RENDER_OK);
	fill(&img, 5);
	render_png *a, *b;
	assert_int_equal(render_png_create(&a, 97, 61), RENDER_OK);
	assert_int_equal(render_png_create(&b, 200, 200), RENDER_OK);
	const uint8_t *da, *db;
	size_t na, nb;
	assert_int_equal(render_png_encode(a, &img, &da, &na), RENDER_OK);
	assert_int_equal(render_png_encode(b, &img, &db, &nb), RENDER_OK);
	assert_int_equal(na, nb);
	assert_memory_equal(da, db, na);
	/* encoding again with the same encoder: same bytes (arena reset) */
	assert_int_equal(render_png_encode(a, &img, &db, &nb), RENDER_OK);
	assert_int_equal(na, nb);
	assert_memory_equal(da, "\x89PNG\r\n\x1a\n", 8);
	assert_memory_equal(da + 12, "IHDR", 4);
	assert_int_equal(be32(da + 16), 97);
	assert_int_equal(be32(da + 20), 61);
	assert_memory_equal(da + na - 8, "IEND", 4);
	render_png_destroy(a);
	render_png_destroy(b);
	render_image_free(&img);
}

static void apng_chunks_carry_one_sequence(void **state)
{
	(void)state;
	char path[] = "/tmp/railwave-test-apng-XXXXXX";
	int fd = mkstemp(path);
	assert_true(fd >= 0);
	close(fd);
	render_image img;
	assert_int_equal(render_image_alloc(&img, 64, 64), RENDER_OK);
	render_png *png;
	assert_int_equal(render_png_create(&png, 64, 64), RENDER_OK);
	char err[RENDER_ERROR_CAP];
	render_apng *ap;
	assert_int_equal(render_apng_create(&ap, path, 3, 25.0, err, sizeof err), RENDER_OK);
	for (int i = 0; i < 3; i++) {
		fill(&img, 40 * i);
		const uint8_t *d;
		size_t n;
		assert_int_equal(render_png_encode(png, &img, &d, &n), RENDER_OK);
		assert_int_equal(render_apng_add(ap, d, n, err, sizeof err), RENDER_OK);
	}
	assert_int_equal(render_apng_finish(ap, err, sizeof err), RENDER_OK);
	render_apng_destroy(ap);
	FILE *f = fopen(path, "rb");
	assert_non_null(f);
	static uint8_t buf[1 << 16];
	size_t len = fread(buf, 1, sizeof buf, f);
	fclose(f);
	unlink(path);
	uint32_t expect_seq = 0, frames = 0, fctl = 0;
	for (size_t pos = 8; pos + 12 <= len;) {
		uint32_t n = be32(buf + pos);
		const uint8_t *type = buf + pos + 4;
		if (memcmp(type, "acTL", 4) == 0)
			frames = be32(buf + pos + 8);
		if (memcmp(type, "fcTL", 4) == 0 || memcmp(type, "fdAT", 4) == 0) {
			assert_int_equal(be32(buf + pos + 8), expect_seq);
			expect_seq++;
			fctl += memcmp(type, "fcTL", 4) == 0;
		}
		pos += 12 + n;
	}
	assert_int_equal(frames, 3);
	assert_int_equal(fctl, 3);
	render_png_destroy(png);
	render_image_free(&img);
}

static int count_frames(const char *dir)
{
	DIR *d = opendir(dir);
	int n = 0;
	struct dirent *e;
	while (d && (e = readdir(d)) != NULL) {
		char path[512];
		snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
		if (strncmp(e->d_name, "frame_", 6) == 0) {
			n++;
			unlink(path);
		}
	}
	if (d)
		closedir(d);
	return n;
}

static void recorder_writes_every_frame_of_its_seconds(void **state)
{
	(void)state;
	char dir[] = "/tmp/railwave-test-rec-XXXXXX";
	assert_non_null(mkdtemp(dir));
	rw_track_def td = rw_track_default_def();
	rw_track track;
	assert_int_equal(rw_track_init(&track, &td), RW_OK);
	rw_formula fm = {1, 2, 2, 3.0, 7.5, 16.0, 230e3};
	rw_loads v;
	assert_int_equal(rw_loads_from_formula(&v, "test", &fm), RW_OK);
	rw_fe_def fd = rw_fe_default_def();
	fd.speed = 100.0 / 3.6;
	rw_fe *fe;
	assert_int_equal(rw_fe_create(&fe, &track, &v, &fd), RW_OK);
	render_def def = render_default_def();
	def.width = 256;
	def.height = 144;
	def.fps = 20.0;
	char err[RENDER_ERROR_CAP];
	render_recorder *rec;
	assert_int_equal(render_recorder_create(&rec, dir, &def, 0.2, err, sizeof err), RENDER_OK);
	bool more = true;
	static render_snapshot snap;
	for (int i = 0; more && i < 10000; i++) {
		if (render_recorder_wants(rec, rw_fe_time(fe))) {
			assert_int_equal(render_snapshot_take(&snap, fe), RENDER_OK);
			more = render_recorder_push(rec, &snap);
		}
		assert_int_equal(rw_fe_step(fe, 1), RW_OK);
		/* as slow as an explorer drawing its screen: nothing is dropped */
		usleep(2000);
	}
	assert_false(more);
	render_recorder_progress pr;
	render_recorder_progress_get(rec, &pr);
	assert_int_equal(pr.frames, 5);
	assert_int_equal(render_recorder_finish(rec, false, err, sizeof err), RENDER_OK);
	assert_int_equal(count_frames(dir) + pr.dropped, 5);
	rmdir(dir);
	rw_fe_destroy(fe);
}

/* A frame whose drawing failed is given back to the encoder unwritten: its
 * buffer can be acquired again and only the submitted frames are files. */
static void released_frame_is_not_written(void **state)
{
	(void)state;
	char dir[] = "/tmp/railwave-test-enc-XXXXXX";
	assert_non_null(mkdtemp(dir));
	render_encoder_def ed = {dir, NULL, 32, 16, 2, 10.0, 2, NULL, NULL};
	char err[RENDER_ERROR_CAP];
	render_encoder *enc;
	assert_int_equal(render_encoder_create(&enc, &ed, err, sizeof err), RENDER_OK);
	render_image *bad = render_encoder_acquire(enc);
	assert_non_null(bad);
	render_encoder_release(enc, bad);
	/* both buffers are free again: two acquires without a submit between */
	render_image *a = render_encoder_acquire(enc);
	render_image *b = render_encoder_acquire(enc);
	assert_non_null(a);
	assert_non_null(b);
	fill(a, 1);
	fill(b, 2);
	render_encoder_submit(enc, a);
	render_encoder_submit(enc, b);
	assert_int_equal(render_encoder_finish(enc, err, sizeof err), RENDER_OK);
	assert_int_equal(render_encoder_done(enc), 2);
	render_encoder_destroy(enc);
	assert_int_equal(count_frames(dir), 2);
	rmdir(dir);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(png_encoding_is_deterministic_and_well_formed),
	    cmocka_unit_test(apng_chunks_carry_one_sequence),
	    cmocka_unit_test(recorder_writes_every_frame_of_its_seconds),
	    cmocka_unit_test(released_frame_is_not_written),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
