/* The figures of sweep --png and run --png (render_plot_*), read back from
 * their pixels: a line is drawn where its data maps through the panel box
 * the plot reports, in its palette colour; panels of a grid lie apart and
 * inside the image; the y axis holds zero unless the panel asks for the
 * data's own range; points that are not finite are left out; and a
 * figure the plot cannot draw is refused with a reason. */
#include "render.h"

#include "image/canvas.h"
#include "image/text.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define WIDTH  1200
#define HEIGHT 800
#define POINTS 41

/* The first palette colour (render/image/plot.c), which series 0 takes. */
static const uint8_t BLUE[3] = {31, 96, 180};

static const uint8_t *pixel(const render_image *img, int x, int y)
{
	return img->px + (size_t)y * img->stride + 3 * (size_t)x;
}

/* True when a pixel within r of (x, y) has the colour c to within a few
 * levels (the line's core is opaque; its antialiased rim is not). */
static bool colour_near(const render_image *img, double x, double y, double r, const uint8_t c[3])
{
	for (int py = (int)floor(y - r); py <= (int)ceil(y + r); py++)
		for (int px = (int)floor(x - r); px <= (int)ceil(x + r); px++) {
			if (px < 0 || py < 0 || px >= img->width || py >= img->height)
				continue;
			const uint8_t *p = pixel(img, px, py);
			if (abs(p[0] - c[0]) <= 3 && abs(p[1] - c[1]) <= 3 && abs(p[2] - c[2]) <= 3)
				return true;
		}
	return false;
}

static double box_px(const render_plot_box *b, double x)
{
	return b->x0 + (x - b->xmin) / (b->xmax - b->xmin) * (b->x1 - b->x0);
}

static double box_py(const render_plot_box *b, double y)
{
	return b->y1 - (y - b->ymin) / (b->ymax - b->ymin) * (b->y1 - b->y0);
}

typedef struct fixture {
	double x[POINTS], y[POINTS], z[POINTS];
	render_series s[2];
	render_panel panel[2];
	render_plot_def def;
	render_image img;
} fixture;

/* Panel 1: y = 50 + 20 sin(x/3) over x in 0..40 (from its data: no zero);
 * panel 2: z = 2x - 10 (with zero), in two columns. */
static fixture *make(void)
{
	fixture *f = calloc(1, sizeof *f);
	assert_non_null(f);
	for (int i = 0; i < POINTS; i++) {
		f->x[i] = i;
		f->y[i] = 50.0 + 20.0 * sin(i / 3.0);
		f->z[i] = 2.0 * i - 10.0;
	}
	f->s[0] = (render_series){"sine", POINTS, f->x, f->y, 0, false, -1, NULL, NULL};
	f->s[1] = (render_series){"line", POINTS, f->x, f->z, 0, false, 1, NULL, NULL};
	f->panel[0] = (render_panel){"x, m", "y, kN", &f->s[0], 1, true};
	f->panel[1] = (render_panel){"x, m", "z, mm", &f->s[1], 1, false};
	f->def =
	    (render_plot_def){WIDTH, HEIGHT, "title", "model; inputs", "series", 2, f->panel, 2};
	assert_int_equal(render_image_alloc(&f->img, WIDTH, HEIGHT), RENDER_OK);
	return f;
}

static void destroy(fixture *f)
{
	render_image_free(&f->img);
	free(f);
}

/* Every sample point of both lines is drawn where the reported box maps it
 * (within the line's half width and a pixel), and the line is not drawn
 * where the data is not (above the sine's trough in its column). */
static void lines_lie_where_their_data_maps(void **state)
{
	(void)state;
	fixture *f = make();
	render_plot_box box[2];
	char err[RENDER_ERROR_CAP] = "";
	assert_int_equal(render_plot_draw(&f->img, &f->def, box, err, sizeof err), RENDER_OK);
	double lw = fmax(2.0, HEIGHT * 0.0035);
	for (int i = 0; i < POINTS; i++) {
		if (!colour_near(&f->img, box_px(&box[0], f->x[i]), box_py(&box[0], f->y[i]),
		                 0.5 * lw + 1.0, BLUE))
			fail_msg("sine point %d not drawn at (%.1f, %.1f)", i,
			         box_px(&box[0], f->x[i]), box_py(&box[0], f->y[i]));
		if (!colour_near(&f->img, box_px(&box[1], f->x[i]), box_py(&box[1], f->z[i]),
		                 0.5 * lw + 1.0, BLUE))
			fail_msg("line point %d not drawn", i);
	}
	/* the sine's trough (30 at x = 9 pi / 2): nothing blue above it in its
	 * column, though the line reaches 70 elsewhere */
	double x = box_px(&box[0], 4.5 * M_PI);
	double y30 = box_py(&box[0], 30.0);
	for (double y = box[0].y0 + 2.0; y < y30 - lw - 2.0; y += 1.0)
		assert_false(colour_near(&f->img, x, y, 0.0, BLUE));
	destroy(f);
}

/* Two columns: boxes inside the image, side by side at the same height,
 * apart; the data range spans the data (and zero where asked). */
static void panels_lie_apart_and_span_their_data(void **state)
{
	(void)state;
	fixture *f = make();
	render_plot_box box[2];
	char err[RENDER_ERROR_CAP] = "";
	assert_int_equal(render_plot_draw(&f->img, &f->def, box, err, sizeof err), RENDER_OK);
	for (int p = 0; p < 2; p++) {
		assert_true(box[p].x0 > 0.0 && box[p].x1 < WIDTH && box[p].x0 < box[p].x1);
		assert_true(box[p].y0 > 0.0 && box[p].y1 < HEIGHT && box[p].y0 < box[p].y1);
		assert_true(box[p].xmin <= 0.0 && box[p].xmax >= 40.0);
	}
	assert_true(box[0].x1 < box[1].x0);
	assert_true(fabs(box[0].y0 - box[1].y0) < 1e-9 && fabs(box[0].y1 - box[1].y1) < 1e-9);
	/* the sine's axis from its data (30..70, not from 0), the line's with 0 */
	assert_true(box[0].ymin > 0.0 && box[0].ymin <= 30.0 && box[0].ymax >= 70.0);
	assert_true(box[1].ymin <= -10.0 && box[1].ymax >= 70.0);
	/* one column: the same panels stacked, the first above the second */
	f->def.columns = 1;
	assert_int_equal(render_plot_draw(&f->img, &f->def, box, err, sizeof err), RENDER_OK);
	assert_true(box[0].y1 < box[1].y0);
	assert_true(fabs(box[0].x0 - box[1].x0) < 1e-9);
	destroy(f);
}

/* A point that is not finite (a failed sweep case) is skipped: the rest
 * of the line is still drawn and the axis spans only the finite ones. */
static void points_that_are_not_finite_are_left_out(void **state)
{
	(void)state;
	fixture *f = make();
	f->y[20] = NAN;
	f->y[21] = INFINITY;
	f->def.count = 1;
	render_plot_box box;
	char err[RENDER_ERROR_CAP] = "";
	assert_int_equal(render_plot_draw(&f->img, &f->def, &box, err, sizeof err), RENDER_OK);
	assert_true(isfinite(box.ymin) && isfinite(box.ymax) && box.ymax < 100.0);
	assert_true(
	    colour_near(&f->img, box_px(&box, f->x[30]), box_py(&box, f->y[30]), 3.0, BLUE));
	destroy(f);
}

/* A band (mean +/- std) is shaded in the line's colour, translucent, from
 * its lower to its upper value and nowhere beyond; the axis spans it. */
static void a_band_is_shaded_between_its_bounds(void **state)
{
	(void)state;
	fixture *f = make();
	double lo[POINTS], hi[POINTS];
	for (int i = 0; i < POINTS; i++) {
		lo[i] = f->y[i] - 8.0;
		hi[i] = f->y[i] + 8.0;
	}
	f->s[0].band_lo = lo;
	f->s[0].band_hi = hi;
	f->def.count = 1;
	render_plot_box box;
	char err[RENDER_ERROR_CAP] = "";
	assert_int_equal(render_plot_draw(&f->img, &f->def, &box, err, sizeof err), RENDER_OK);
	assert_true(box.ymin <= 30.0 - 8.0 && box.ymax >= 70.0 + 8.0);
	/* the shade: the palette's first colour at alpha 56 over white */
	const double a = 56.0 / 255.0;
	uint8_t shade[3];
	for (int k = 0; k < 3; k++)
		shade[k] = (uint8_t)lround(255.0 * (1.0 - a) + BLUE[k] * a);
	int inside = 0, outside = 0;
	for (int i = 2; i < POINTS - 2; i++) {
		double x = box_px(&box, f->x[i] + 0.5);
		double y = 0.5 * (f->y[i] + f->y[i + 1]);
		/* halfway between the line and the band's edge, both sides */
		inside += colour_near(&f->img, x, box_py(&box, y + 4.0), 0.0, shade);
		inside += colour_near(&f->img, x, box_py(&box, y - 4.0), 0.0, shade);
		/* well beyond the edge */
		outside += colour_near(&f->img, x, box_py(&box, y + 12.0), 0.0, shade);
		outside += colour_near(&f->img, x, box_py(&box, y - 12.0), 0.0, shade);
	}
	assert_true(inside >= 2 * (POINTS - 4) - 4); /* a grid line may cross a few */
	assert_int_equal(outside, 0);
	destroy(f);
}

/* What cannot be drawn is refused with RENDER_ERR_RANGE and a reason: no
 * panel, more than the maximum, a panel with more lines than the legend
 * (the first panel's) names, a size out of range, an image of another size. */
static void a_figure_that_cannot_be_drawn_is_refused(void **state)
{
	(void)state;
	fixture *f = make();
	char err[RENDER_ERROR_CAP];
	render_plot_def bad = f->def;
	bad.count = 0;
	assert_int_equal(render_plot_draw(&f->img, &bad, NULL, err, sizeof err), RENDER_ERR_RANGE);
	assert_non_null(strstr(err, "panels"));
	bad.count = RENDER_PLOT_MAX_PANELS + 1;
	assert_int_equal(render_plot_draw(&f->img, &bad, NULL, err, sizeof err), RENDER_ERR_RANGE);
	bad = f->def;
	f->panel[1].count = 2;
	assert_int_equal(render_plot_draw(&f->img, &bad, NULL, err, sizeof err), RENDER_ERR_RANGE);
	assert_non_null(strstr(err, "panel 2"));
	f->panel[1].count = 1;
	bad.width = RENDER_MIN_SIZE - 1;
	assert_int_equal(render_plot_write("/nonexistent/p.png", &bad, err, sizeof err),
	                 RENDER_ERR_RANGE);
	bad = f->def;
	bad.height = HEIGHT / 2;
	assert_int_equal(render_plot_draw(&f->img, &bad, NULL, err, sizeof err), RENDER_ERR_RANGE);
	/* an unwritable path fails as I/O, after drawing */
	assert_int_equal(render_plot_write("/nonexistent/p.png", &f->def, err, sizeof err),
	                 RENDER_ERR_IO);
	destroy(f);
}

static bool image_is(const render_image *img, uint8_t v)
{
	for (int y = 0; y < img->height; y++)
		for (int x = 0; x < 3 * img->width; x++)
			if (img->px[(size_t)y * img->stride + (size_t)x] != v)
				return false;
	return true;
}

/* Shapes and text placed far off the image (the data of a plot far out of
 * its box, 1e300 px): a coordinate overflowed the int on conversion, which
 * in practice hid a rectangle that covers the image and drew text placed
 * far below it at its top. Clipped to the edge now; not a number draws
 * nothing. */
static void coordinates_far_off_the_image_are_clipped(void **state)
{
	(void)state;
	render_image img;
	assert_int_equal(render_image_alloc(&img, 64, 48), RENDER_OK);
	const rgba ink = rgba_make(0, 0, 0, 255);
	cv_clear(&img, rgba_make(255, 255, 255, 255));
	cv_rect(&img, -1e300, -1e300, 1e300, 1e300, ink);
	assert_true(image_is(&img, 0));

	cv_clear(&img, rgba_make(255, 255, 255, 255));
	cv_rect(&img, NAN, 0.0, 10.0, 10.0, ink);
	cv_line(&img, 1e300, 1e300, 2e300, 2e300, 2.0, ink);
	cv_line(&img, -1e300, 20.0, -2e300, 30.0, 2.0, ink);
	assert_true(image_is(&img, 255));

	const int sizes[1] = {12};
	text_font *f = NULL;
	char err[256];
	assert_int_equal(text_font_create(&f, RENDER_DEFAULT_FONT, sizes, 1, err, sizeof err),
	                 RENDER_OK);
	text_draw(&img, f, 0, 4.0, 1e300, 0.0, "far below", ink);
	text_draw(&img, f, 0, -1e300, 20.0, 0.0, "far left", ink);
	text_draw(&img, f, 0, NAN, NAN, 0.0, "nowhere", ink);
	text_draw_vertical(&img, f, 0, 1e300, 20.0, "far right", ink);
	assert_true(image_is(&img, 255));
	text_draw(&img, f, 0, 4.0, 20.0, 0.0, "here", ink); /* the check can fail */
	assert_false(image_is(&img, 255));
	text_font_destroy(f);
	render_image_free(&img);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(lines_lie_where_their_data_maps),
	    cmocka_unit_test(panels_lie_apart_and_span_their_data),
	    cmocka_unit_test(points_that_are_not_finite_are_left_out),
	    cmocka_unit_test(a_band_is_shaded_between_its_bounds),
	    cmocka_unit_test(a_figure_that_cannot_be_drawn_is_refused),
	    cmocka_unit_test(coordinates_far_off_the_image_are_clipped),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
