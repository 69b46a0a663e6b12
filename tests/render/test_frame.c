/* The whole renderer with the null backend, so it runs without OSMesa or a
 * display: the frame info the sidecar reports lies where the side camera
 * projects the solver's deepest point, the automatic exaggeration is what
 * render_def promises, the scene is the backend's sky, frames are
 * deterministic to the byte, and the encoder writes every one of them. */
#include "render.h"
#include "scene/scene.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Fails with both values printed when |a - b| > tol. */
#define assert_close(a, b, tol)                                                                    \
	do {                                                                                       \
		double a_ = (a), b_ = (b), t_ = (tol);                                             \
		if (!(fabs(a_ - b_) <= t_))                                                        \
			fail_msg("%s = %.12g, expected %s = %.12g within %.3g (off by %.3g)", #a,  \
			         a_, #b, b_, t_, fabs(a_ - b_));                                   \
	} while (0)

/* A projected pixel is a few operations on numbers below 10^3 px. */
#define PX_TOL 1e-9

#define WIDTH  640
#define HEIGHT 360

/* The paper's locomotive C at 200 km/h on the default track, a few steps
 * after the start: a real field with its metrics, as the program draws it. */
static rw_fe *make_run(void)
{
	rw_track_def td = rw_track_default_def();
	rw_track track;
	assert_int_equal(rw_track_init(&track, &td), RW_OK);
	rw_formula fm = {1, 2, 3, 3.7, 9.0, 0.0, 230e3};
	rw_loads v;
	assert_int_equal(rw_loads_from_formula(&v, "C", &fm), RW_OK);
	rw_fe_def fd = rw_fe_default_def();
	fd.speed = 200.0 / 3.6;
	rw_fe *fe;
	assert_int_equal(rw_fe_create(&fe, &track, &v, &fd), RW_OK);
	assert_int_equal(rw_fe_step(fe, 40), RW_OK);
	return fe;
}

/* The program's defaults at a small size, side camera. */
static render_def side_def(void)
{
	render_def d = render_default_def();
	d.width = WIDTH;
	d.height = HEIGHT;
	d.camera = RENDER_CAMERA_SIDE;
	return d;
}

/* The info the sidecar prints, against the side view worked out by hand:
 * ppm = W / (to - from), x = (xi - from) ppm, y = 0.55 H + (displayed
 * drop) ppm. The deepest point's height comes from the snapshot's samples,
 * linear between them, while the metric is the FE field's own maximum:
 * they differ by at most dx^2 / 8 max|w''| = dx^2 / 8 max|M| / EI. */
static void side_frame_info_lies_on_the_projected_deepest_point(void **state)
{
	(void)state;
	rw_fe *fe = make_run();
	static render_snapshot snap;
	assert_int_equal(render_snapshot_take(&snap, fe), RENDER_OK);
	render_def def = side_def();
	char err[RENDER_ERROR_CAP];
	render_renderer *r;
	assert_int_equal(render_renderer_create(&r, &def, err, sizeof err), RENDER_OK);
	render_image img;
	assert_int_equal(render_image_alloc(&img, WIDTH, HEIGHT), RENDER_OK);
	render_frame_info info;
	assert_int_equal(render_renderer_draw(r, &snap, &img, &info), RENDER_OK);

	const rw_metrics *m = &snap.metrics;
	double ppm = WIDTH / (snap.to - snap.from);
	double x_of = -snap.from * ppm; /* xi = 0 */
	assert_close(info.px_per_m, ppm, 1e-12 * ppm);
	assert_close(info.rail_rest_y, 0.55 * HEIGHT, PX_TOL);
	assert_close(info.lead_x, x_of, PX_TOL);
	assert_close(info.deepest_px[0], (m->max_deflection_xi - snap.from) * ppm, PX_TOL);
	assert_close(info.lag_marker_x, info.deepest_px[0], PX_TOL);
	assert_close(info.uplift_marker_x, (m->max_uplift_xi - snap.from) * ppm, PX_TOL);

	double dx = (snap.to - snap.from) / (snap.count - 1);
	double curv = fmax(m->max_moment, -m->min_moment) / snap.beam.ei;
	double tol = info.exaggeration * ppm * dx * dx / 8.0 * curv + PX_TOL;
	double drop = info.exaggeration * m->max_deflection * ppm;
	assert_close(info.deepest_px[1], 0.55 * HEIGHT + drop, tol);
	/* a real test: the bound is well under the drop it checks */
	assert_true(drop > 5.0 && tol < 0.01 * drop);

	render_image_free(&img);
	render_renderer_destroy(r);
	rw_fe_destroy(fe);
}

/* render_def: the automatic exaggeration is a 1, 2 or 5 x 10^n chosen
 * from the first frame so its peak (the FE field's or the steady state's)
 * spans at most AUTO_PEAK_FRACTION = 5 % of the frame height, and more
 * than 5 % / 2.5, the widest gap between those steps. */
static void automatic_exaggeration_spans_2_to_5_percent_of_the_height(void **state)
{
	(void)state;
	rw_fe *fe = make_run();
	static render_snapshot snap;
	assert_int_equal(render_snapshot_take(&snap, fe), RENDER_OK);
	render_def def = side_def();
	char err[RENDER_ERROR_CAP];
	render_renderer *r;
	assert_int_equal(render_renderer_create(&r, &def, err, sizeof err), RENDER_OK);
	render_image img;
	assert_int_equal(render_image_alloc(&img, WIDTH, HEIGHT), RENDER_OK);
	render_frame_info info;
	assert_int_equal(render_renderer_draw(r, &snap, &img, &info), RENDER_OK);
	double peak = fabs(snap.metrics.max_deflection);
	for (int i = 0; snap.has_ref && i < snap.count; i++)
		peak = fmax(peak, snap.w_ref[i]);
	double span = info.exaggeration * peak * info.px_per_m / HEIGHT;
	assert_true(span <= 0.05 * (1.0 + 1e-12));
	assert_true(span > 0.05 / 2.5);
	double mant = info.exaggeration / pow(10.0, floor(log10(info.exaggeration)));
	assert_true(fabs(mant - 1.0) < 1e-9 || fabs(mant - 2.0) < 1e-9 || fabs(mant - 5.0) < 1e-9);
	/* and it stays for the next frames */
	assert_int_equal(rw_fe_step(fe, 40), RW_OK);
	assert_int_equal(render_snapshot_take(&snap, fe), RENDER_OK);
	double first = info.exaggeration;
	assert_int_equal(render_renderer_draw(r, &snap, &img, &info), RENDER_OK);
	assert_close(info.exaggeration, first, 0.0);
	render_image_free(&img);
	render_renderer_destroy(r);
	rw_fe_destroy(fe);
}

/* The null backend is the one linked, and it leaves the sky where the
 * overlay draws nothing: between the title band and the inset most of
 * each row is the sky's gradient at that row (from sky_high at the top to
 * sky_low at the bottom), to the one level of rounding the backend's
 * supersampled rows and box filter may add. */
static void null_backend_frame_is_the_sky_under_the_overlay(void **state)
{
	(void)state;
	rw_fe *fe = make_run();
	static render_snapshot snap;
	assert_int_equal(render_snapshot_take(&snap, fe), RENDER_OK);
	render_def def = side_def();
	char err[RENDER_ERROR_CAP];
	render_renderer *r;
	assert_int_equal(render_renderer_create(&r, &def, err, sizeof err), RENDER_OK);
	assert_non_null(strstr(render_renderer_gl_info(r), "null backend"));
	render_image img;
	assert_int_equal(render_image_alloc(&img, WIDTH, HEIGHT), RENDER_OK);
	assert_int_equal(render_renderer_draw(r, &snap, &img, NULL), RENDER_OK);
	scene_look look;
	scene_look_make(&look, def.camera);
	for (int y = (int)(0.2 * HEIGHT); y < (int)(0.7 * HEIGHT); y++) {
		double t = (y + 0.5) / HEIGHT;
		int want[3], sky = 0;
		for (int k = 0; k < 3; k++)
			want[k] = (int)lround(255.0 * ((1.0 - t) * (double)look.sky_high[k] +
			                               t * (double)look.sky_low[k]));
		for (int x = 0; x < WIDTH; x++) {
			const uint8_t *p = img.px + (size_t)y * img.stride + 3 * (size_t)x;
			sky += abs(p[0] - want[0]) <= 1 && abs(p[1] - want[1]) <= 1 &&
			       abs(p[2] - want[2]) <= 1;
		}
		if (sky < WIDTH / 2)
			fail_msg("row %d: %d of %d px are the sky (%d %d %d)", y, sky, WIDTH,
			         want[0], want[1], want[2]);
	}
	render_image_free(&img);
	render_renderer_destroy(r);
	rw_fe_destroy(fe);
}

/* Everything after the scene is deterministic: the same snapshot drawn
 * twice, or by a second renderer, gives the same pixels and PNG bytes. */
static void same_snapshot_gives_the_same_pixels_and_png_bytes(void **state)
{
	(void)state;
	rw_fe *fe = make_run();
	static render_snapshot snap;
	assert_int_equal(render_snapshot_take(&snap, fe), RENDER_OK);
	render_def def = side_def();
	char err[RENDER_ERROR_CAP];
	render_renderer *a, *b;
	assert_int_equal(render_renderer_create(&a, &def, err, sizeof err), RENDER_OK);
	assert_int_equal(render_renderer_create(&b, &def, err, sizeof err), RENDER_OK);
	render_image ia, ib;
	assert_int_equal(render_image_alloc(&ia, WIDTH, HEIGHT), RENDER_OK);
	assert_int_equal(render_image_alloc(&ib, WIDTH, HEIGHT), RENDER_OK);
	assert_int_equal(render_renderer_draw(a, &snap, &ia, NULL), RENDER_OK);
	assert_int_equal(render_renderer_draw(b, &snap, &ib, NULL), RENDER_OK);
	assert_memory_equal(ia.px, ib.px, ia.stride * (size_t)HEIGHT);
	memset(ib.px, 0, ib.stride * (size_t)HEIGHT);
	assert_int_equal(render_renderer_draw(a, &snap, &ib, NULL), RENDER_OK);
	assert_memory_equal(ia.px, ib.px, ia.stride * (size_t)HEIGHT);
	render_png *png;
	assert_int_equal(render_png_create(&png, WIDTH, HEIGHT), RENDER_OK);
	const uint8_t *d;
	size_t n, n2;
	assert_int_equal(render_png_encode(png, &ia, &d, &n), RENDER_OK);
	uint8_t *copy = malloc(n);
	assert_non_null(copy);
	memcpy(copy, d, n);
	assert_int_equal(render_png_encode(png, &ib, &d, &n2), RENDER_OK);
	assert_int_equal(n, n2);
	assert_memory_equal(copy, d, n);
	free(copy);
	render_png_destroy(png);
	render_image_free(&ia);
	render_image_free(&ib);
	render_renderer_destroy(a);
	render_renderer_destroy(b);
	rw_fe_destroy(fe);
}

/* PNG chunk lengths and sizes are big-endian. */
static uint32_t be32(const uint8_t *p)
{
	return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

/* The program's pipeline without OSMesa: snapshot, draw into an encoder
 * buffer, submit; every frame is a PNG of the frame size on disk, and the
 * APNG declares them all. */
static void null_renderer_and_encoder_write_every_frame(void **state)
{
	(void)state;
	enum { FRAMES = 3 };
	char dir[] = "/tmp/railwave-test-null-XXXXXX";
	assert_non_null(mkdtemp(dir));
	char apng[600];
	snprintf(apng, sizeof apng, "%s/run.apng", dir);
	rw_fe *fe = make_run();
	static render_snapshot snap;
	render_def def = side_def();
	def.supersample = 1;
	char err[RENDER_ERROR_CAP];
	render_renderer *r;
	assert_int_equal(render_renderer_create(&r, &def, err, sizeof err), RENDER_OK);
	render_encoder_def ed = {dir, apng, WIDTH, HEIGHT, FRAMES, 30.0, 2, NULL, NULL};
	render_encoder *enc;
	assert_int_equal(render_encoder_create(&enc, &ed, err, sizeof err), RENDER_OK);
	for (int i = 0; i < FRAMES; i++) {
		assert_int_equal(render_snapshot_take(&snap, fe), RENDER_OK);
		render_image *img = render_encoder_acquire(enc);
		assert_non_null(img);
		assert_int_equal(render_renderer_draw(r, &snap, img, NULL), RENDER_OK);
		render_encoder_submit(enc, img);
		assert_int_equal(rw_fe_step(fe, 10), RW_OK);
	}
	assert_int_equal(render_encoder_finish(enc, err, sizeof err), RENDER_OK);
	assert_int_equal(render_encoder_done(enc), FRAMES);
	render_encoder_destroy(enc);
	for (int i = 0; i < FRAMES; i++) {
		char path[700];
		snprintf(path, sizeof path, "%s/frame_%05d.png", dir, i);
		FILE *f = fopen(path, "rb");
		assert_non_null(f);
		uint8_t head[24];
		assert_int_equal(fread(head, 1, sizeof head, f), sizeof head);
		fclose(f);
		assert_memory_equal(head, "\x89PNG\r\n\x1a\n", 8);
		assert_int_equal(be32(head + 16), WIDTH);
		assert_int_equal(be32(head + 20), HEIGHT);
		unlink(path);
	}
	FILE *f = fopen(apng, "rb");
	assert_non_null(f);
	static uint8_t buf[1 << 22];
	size_t len = fread(buf, 1, sizeof buf, f);
	fclose(f);
	unlink(apng);
	uint32_t frames = 0;
	for (size_t pos = 8; pos + 12 <= len; pos += 12 + be32(buf + pos))
		if (memcmp(buf + pos + 4, "acTL", 4) == 0)
			frames = be32(buf + pos + 8);
	assert_int_equal(frames, FRAMES);
	assert_int_equal(rmdir(dir), 0);
	render_renderer_destroy(r);
	rw_fe_destroy(fe);
}

/* RENDER_STATUS_LIST keeps the values and texts callers and scripts see. */
static void status_messages_are_the_documented_ones(void **state)
{
	(void)state;
	static const char *const want[] = {
	    "success",
	    "out of memory",
	    "a size, rate or count outside the supported range",
	    "OSMesa (off-screen OpenGL) failed",
	    "the font could not be loaded",
	    "a file could not be written",
	    "the PNG encoder failed",
	    "a worker thread could not be started",
	    "the solver state is not finite",
	    "the GIF or video encoder failed",
	};
	assert_int_equal(RENDER_STATUS_COUNT, sizeof want / sizeof want[0]);
	assert_int_equal(RENDER_OK, 0);
	assert_int_equal(RENDER_ERR_SOLVER, 8);
	for (int i = 0; i < RENDER_STATUS_COUNT; i++)
		assert_string_equal(render_status_message((render_status)i), want[i]);
	assert_string_equal(render_status_message(RENDER_STATUS_COUNT), "unknown status");
	assert_string_equal(render_status_message((render_status)-1), "unknown status");
}

/* Locomotive D's masses and springs (assets/vehicles/D.ini) at 100 km/h on
 * the default track, coupled, a few steps after the start; a flat on the
 * leading wheel when flat_mm > 0. */
static rw_fe *make_coupled_run(double flat_mm)
{
	rw_track_def td = rw_track_default_def();
	rw_track track;
	assert_int_equal(rw_track_init(&track, &td), RW_OK);
	rw_vehicle_def v;
	memset(&v, 0, sizeof v);
	snprintf(v.name, sizeof v.name, "D");
	v.formula = (rw_formula){2, 2, 2, 3.0, 7.5, 16.42, 0.0};
	v.body_mass = 53.6e3;
	v.body_pitch_inertia = 1204e3;
	v.bogie_mass = 9065.0;
	v.bogie_pitch_inertia = 17.4e3;
	v.wheelset_mass = 5520.0;
	v.wheel_radius = 0.625;
	v.primary_stiffness = 2.275e6;
	v.primary_damping = 60e3;
	v.secondary_stiffness = 5.68e6;
	v.secondary_damping = 90e3;
	rw_coupling_def c = rw_coupling_default_def();
	if (flat_mm > 0.0) {
		c.irregularity.flat_wheel = 0;
		c.irregularity.flat_length = flat_mm * 1e-3;
	}
	rw_fe_def fd = rw_fe_default_def();
	fd.speed = 100.0 / 3.6;
	rw_fe *fe;
	assert_int_equal(rw_fe_create_coupled(&fe, &track, &v, &c, &fd), RW_OK);
	assert_int_equal(rw_fe_step(fe, 40), RW_OK);
	return fe;
}

/* A coupled vehicle is drawn by its own motion: a body that bounces by dz
 * (its secondary springs compressed by dz, nothing else moved) is drawn
 * lower by the vehicle's exaggeration times dz in the side view's scale,
 * the other body stays; the snapshot carries the vehicle by itself. */
static void coupled_body_is_drawn_lower_by_its_exaggerated_bounce(void **state)
{
	(void)state;
	rw_fe *fe = make_coupled_run(0.0);
	static render_snapshot snap, moved;
	assert_int_equal(render_snapshot_take(&snap, fe), RENDER_OK);
	assert_true(snap.vehicle.coupled);
	assert_int_equal(snap.vehicle.sections, 2);
	assert_int_equal(snap.vehicle.wheels, 8);
	render_def def = side_def();
	def.vehicle_exaggeration = 200.0;
	char err[RENDER_ERROR_CAP];
	render_renderer *r;
	assert_int_equal(render_renderer_create(&r, &def, err, sizeof err), RENDER_OK);
	render_image img;
	assert_int_equal(render_image_alloc(&img, WIDTH, HEIGHT), RENDER_OK);
	render_frame_info a, b;
	assert_int_equal(render_renderer_draw(r, &snap, &img, &a), RENDER_OK);
	assert_int_equal(a.bodies, 2);
	assert_close(a.vehicle_exaggeration, 200.0, 0.0);
	const double dz = 1e-3;
	moved = snap;
	moved.time += 1e-3;
	moved.vehicle.body_z[0] += dz;
	assert_int_equal(render_renderer_draw(r, &moved, &img, &b), RENDER_OK);
	double ppm = WIDTH / (snap.to - snap.from);
	assert_close(b.body_px[0][1] - a.body_px[0][1], 200.0 * dz * ppm, PX_TOL);
	assert_close(b.body_px[0][0], a.body_px[0][0], PX_TOL);
	assert_close(b.body_px[1][1], a.body_px[1][1], PX_TOL);
	/* the drop is worth testing: pixels, not rounding */
	assert_true(200.0 * dz * ppm > 2.0);
	render_image_free(&img);
	render_renderer_destroy(r);
	rw_fe_destroy(fe);
}

/* The flash's yellow within a few pixels of the leading wheel's contact. */
static int flash_pixels(const render_image *img, const render_frame_info *info)
{
	int n = 0, x0 = (int)floor(info->lead_x);
	for (int y = (int)info->rail_rest_y - 30; y < (int)info->rail_rest_y + 30; y++)
		for (int x = x0 - 3; x <= x0 + 3; x++) {
			const uint8_t *p = img->px + (size_t)y * img->stride + 3 * (size_t)x;
			n += p[0] > 235 && p[1] > 195 && p[1] < 230 && p[2] < 40;
		}
	return n;
}

/* A wheel with no force and an open contact is off the rail: counted, and
 * a burst drawn at its contact; the same wheel in contact has none. */
static void lifted_wheel_flashes_and_is_counted(void **state)
{
	(void)state;
	rw_fe *fe = make_coupled_run(0.0);
	static render_snapshot snap;
	assert_int_equal(render_snapshot_take(&snap, fe), RENDER_OK);
	render_def def = side_def();
	char err[RENDER_ERROR_CAP];
	render_renderer *r;
	assert_int_equal(render_renderer_create(&r, &def, err, sizeof err), RENDER_OK);
	render_image img;
	assert_int_equal(render_image_alloc(&img, WIDTH, HEIGHT), RENDER_OK);
	render_frame_info info;
	assert_int_equal(render_renderer_draw(r, &snap, &img, &info), RENDER_OK);
	assert_int_equal(info.lifted, 0);
	assert_int_equal(flash_pixels(&img, &info), 0);
	snap.time += 1e-3;
	snap.vehicle.wheel[0].force = 0.0;
	snap.vehicle.wheel[0].compression = -2e-5;
	assert_int_equal(render_renderer_draw(r, &snap, &img, &info), RENDER_OK);
	assert_int_equal(info.lifted, 1);
	assert_true(flash_pixels(&img, &info) >= 4);
	render_image_free(&img);
	render_renderer_destroy(r);
	rw_fe_destroy(fe);
}

/* Under constant loads the snapshot has no vehicle and the frame counts
 * no wheel off the rail; with a flat, the snapshot's tyre of that wheel
 * dips by the flat's depth l^2 / (16 R) somewhere and the others are
 * round. */
static void snapshot_carries_the_flat_of_its_wheel(void **state)
{
	(void)state;
	static render_snapshot snap;
	rw_fe *fe = make_run();
	assert_int_equal(render_snapshot_take(&snap, fe), RENDER_OK);
	assert_false(snap.vehicle.coupled);
	rw_fe_destroy(fe);
	fe = make_coupled_run(60.0);
	assert_int_equal(render_snapshot_take(&snap, fe), RENDER_OK);
	assert_true(snap.vehicle.has_wheel_irregularity);
	assert_false(snap.vehicle.has_rail_irregularity);
	double lo = 0.0;
	for (int k = 0; k < RENDER_TYRE_SAMPLES; k++)
		lo = fmin(lo, (double)snap.vehicle.tyre[0][k]);
	double depth = 0.06 * 0.06 / (16.0 * 0.625);
	/* the samples are 2 pi R / N = 22 mm apart on a (1 - cos) of 60 mm: the
	 * deepest sample is within (pi 11 / 60)^2 / 2 of the bottom's depth */
	assert_true(-lo <= depth * (1.0 + 1e-6) && -lo > 0.8 * depth);
	for (int j = 1; j < snap.vehicle.wheels; j++)
		for (int k = 0; k < RENDER_TYRE_SAMPLES; k++)
			assert_true(snap.vehicle.tyre[j][k] == 0.0f);
	rw_fe_destroy(fe);
}

/* With a coupled vehicle the one vertical scale also keeps its
 * irregularities in the picture: a 60 mm flat (0.36 mm deep) is drawn at
 * most 12 cm deep, and more than 12 / 2.5 cm (the widest gap between the
 * 1, 2, 5 steps); without one the rail's automatic scale stands. */
static void automatic_exaggeration_keeps_a_flat_within_12_cm(void **state)
{
	(void)state;
	static render_snapshot snap;
	double e[2];
	for (int k = 0; k < 2; k++) {
		rw_fe *fe = make_coupled_run(k ? 60.0 : 0.0);
		assert_int_equal(render_snapshot_take(&snap, fe), RENDER_OK);
		render_def def = side_def();
		char err[RENDER_ERROR_CAP];
		render_renderer *r;
		assert_int_equal(render_renderer_create(&r, &def, err, sizeof err), RENDER_OK);
		render_image img;
		assert_int_equal(render_image_alloc(&img, WIDTH, HEIGHT), RENDER_OK);
		render_frame_info info;
		assert_int_equal(render_renderer_draw(r, &snap, &img, &info), RENDER_OK);
		e[k] = info.exaggeration;
		assert_close(info.vehicle_exaggeration, info.exaggeration, 0.0);
		render_image_free(&img);
		render_renderer_destroy(r);
		rw_fe_destroy(fe);
	}
	double depth = 0.06 * 0.06 / (16.0 * 0.625);
	assert_true(e[1] * depth <= 0.12 && e[1] * depth > 0.12 / 2.5);
	/* the flat, not the rail, set it here */
	assert_true(e[1] < e[0]);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(side_frame_info_lies_on_the_projected_deepest_point),
	    cmocka_unit_test(automatic_exaggeration_spans_2_to_5_percent_of_the_height),
	    cmocka_unit_test(null_backend_frame_is_the_sky_under_the_overlay),
	    cmocka_unit_test(same_snapshot_gives_the_same_pixels_and_png_bytes),
	    cmocka_unit_test(null_renderer_and_encoder_write_every_frame),
	    cmocka_unit_test(status_messages_are_the_documented_ones),
	    cmocka_unit_test(coupled_body_is_drawn_lower_by_its_exaggerated_bounce),
	    cmocka_unit_test(lifted_wheel_flashes_and_is_counted),
	    cmocka_unit_test(snapshot_carries_the_flat_of_its_wheel),
	    cmocka_unit_test(automatic_exaggeration_keeps_a_flat_within_12_cm),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
