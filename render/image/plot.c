/* railwave renderer: the figures of sweep --png and run --png: panels of
 * lines against a common legend (max deflection against speed, the paper's
 * Fig. 4; the coupled vehicle's forces; time histories) with the frames'
 * text and chart code. CPU only: no OpenGL context is needed. */
#include "image/chart.h"
#include "render.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Twelve colours that stay apart on white and in print (Tableau-like): a
 * locomotive of twelve wheels gets one each. */
static const rgba PLOT_COLOURS[RENDER_PLOT_COLOURS] = {
    {31, 96, 180, 255},  {214, 80, 30, 255},  {40, 150, 70, 255},  {140, 70, 170, 255},
    {180, 140, 20, 255}, {20, 150, 160, 255}, {200, 50, 120, 255}, {110, 110, 110, 255},
    {120, 170, 40, 255}, {90, 60, 30, 255},   {240, 150, 40, 255}, {60, 200, 220, 255},
};

static rgba series_colour(const render_series *s)
{
	int k = s->colour % RENDER_PLOT_COLOURS;
	return PLOT_COLOURS[k < 0 ? k + RENDER_PLOT_COLOURS : k];
}

/* text in one line, or in two broken after a `sep` (", " or "; ") when it
 * is wider than `width` px; returns the baseline of the last line drawn. */
static double plot_text(render_image *img, const text_font *f, int size, double x, double y,
                        double width, const char *text, const char *sep, rgba col)
{
	char first[512];
	size_t best = 0, k = strlen(sep) - 1; /* the separator's mark stays on line one */
	if (text_width(f, size, text) > width && strlen(text) < sizeof first) {
		for (const char *p = strstr(text, sep); p; p = strstr(p + 2, sep)) {
			size_t n = (size_t)(p - text) + k;
			memcpy(first, text, n);
			first[n] = '\0';
			if (text_width(f, size, first) > width && best > 0)
				break;
			best = n;
		}
	}
	if (best == 0) {
		text_draw(img, f, size, x, y, 0.0, text, col);
		return y;
	}
	memcpy(first, text, best);
	first[best] = '\0';
	text_draw(img, f, size, x, y, 0.0, first, col);
	y += 1.35 * text_ascent(f, size);
	text_draw(img, f, size, x, y, 0.0, text + best + 1, col);
	return y;
}

static render_status plot_check(const render_plot_def *def, char *err, size_t cap)
{
	if (def->width < RENDER_MIN_SIZE || def->height < RENDER_MIN_SIZE ||
	    def->width > RENDER_MAX_SIZE || def->height > RENDER_MAX_SIZE) {
		snprintf(err, cap, "plot size %d x %d out of range %d to %d px", def->width,
		         def->height, RENDER_MIN_SIZE, RENDER_MAX_SIZE);
		return RENDER_ERR_RANGE;
	}
	if (def->count < 1 || def->count > RENDER_PLOT_MAX_PANELS || def->columns < 1) {
		snprintf(err, cap, "%d panels in %d columns: 1 to %d panels allowed", def->count,
		         def->columns, RENDER_PLOT_MAX_PANELS);
		return RENDER_ERR_RANGE;
	}
	for (int p = 0; p < def->count; p++) {
		const render_panel *pn = &def->panels[p];
		if (pn->count < 1 || (p > 0 && pn->count > def->panels[0].count)) {
			snprintf(err, cap, "panel %d has %d series (1 to the first panel's %d)",
			         p + 1, pn->count, def->panels[0].count);
			return RENDER_ERR_RANGE;
		}
	}
	return RENDER_OK;
}

/* The data range of a panel; a line with no finite point adds nothing, and
 * a panel with none spans 0 to 1. */
static void panel_range(const render_panel *pn, double r[4])
{
	r[0] = r[2] = HUGE_VAL;
	r[1] = r[3] = -HUGE_VAL;
	for (int i = 0; i < pn->count; i++)
		for (int k = 0; k < pn->series[i].count; k++) {
			double x = pn->series[i].x[k], y = pn->series[i].y[k];
			if (!isfinite(x) || !isfinite(y))
				continue;
			r[0] = fmin(r[0], x);
			r[1] = fmax(r[1], x);
			r[2] = fmin(r[2], y);
			r[3] = fmax(r[3], y);
			if (pn->series[i].band_lo && isfinite(pn->series[i].band_lo[k]))
				r[2] = fmin(r[2], pn->series[i].band_lo[k]);
			if (pn->series[i].band_hi && isfinite(pn->series[i].band_hi[k]))
				r[3] = fmax(r[3], pn->series[i].band_hi[k]);
		}
	if (!(r[0] <= r[1])) {
		r[0] = r[2] = 0.0;
		r[1] = r[3] = 1.0;
	}
	if (!pn->y_from_data) {
		r[2] = fmin(r[2], 0.0);
		r[3] = fmax(r[3], 0.0);
	}
	/* a constant line still gets an axis around it */
	if (r[1] - r[0] <= 1e-12 * fmax(1.0, fabs(r[0]))) {
		r[0] -= 0.5;
		r[1] += 0.5;
	}
	double span = r[3] - r[2];
	if (span <= 1e-9 * fmax(1.0, fabs(r[3]))) {
		double pad = fmax(0.05 * fabs(r[3]), 1e-3);
		r[2] -= pad;
		r[3] += pad;
	} else {
		/* room above and below the extremes, but an axis that starts at 0
		 * stays at 0 */
		if (r[3] > 0.0 || pn->y_from_data)
			r[3] += 0.05 * span;
		if (r[2] < 0.0 || pn->y_from_data)
			r[2] -= 0.05 * span;
	}
}

/* The longest series: the scratch one curve needs. */
static int plot_max_points(const render_plot_def *def)
{
	int n = 1;
	for (int p = 0; p < def->count; p++)
		for (int i = 0; i < def->panels[p].count; i++)
			n = def->panels[p].series[i].count > n ? def->panels[p].series[i].count : n;
	return n;
}

/* A series' band, one translucent trapezoid a segment, clamped to the
 * plot area; under every line. */
static void plot_band(render_image *img, const chart *c, const render_series *s)
{
	rgba col = series_colour(s);
	col.a = 56;
	for (int k = 0; k + 1 < s->count; k++) {
		const double x0 = s->x[k], x1 = s->x[k + 1];
		const double v[4] = {s->band_hi[k], s->band_hi[k + 1], s->band_lo[k + 1],
		                     s->band_lo[k]};
		bool ok = isfinite(x0) && isfinite(x1) && x1 > x0;
		for (int q = 0; q < 4; q++)
			ok = ok && isfinite(v[q]);
		if (!ok)
			continue;
		double q4[8];
		for (int q = 0; q < 4; q++) {
			q4[2 * q] = chart_px(c, q == 0 || q == 3 ? x0 : x1);
			q4[2 * q + 1] = fmin(fmax(chart_py(c, v[q]), c->y0), c->y1);
		}
		cv_polygon(img, q4, 4, col);
	}
}

/* Lines with a marker at every point when they have few, else none. */
static void plot_lines(render_image *img, const chart *c, const render_panel *pn, double lw,
                       double *xy)
{
	for (int i = 0; i < pn->count; i++)
		if (pn->series[i].band_lo && pn->series[i].band_hi)
			plot_band(img, c, &pn->series[i]);
	for (int i = 0; i < pn->count; i++) {
		const render_series *s = &pn->series[i];
		rgba col = series_colour(s);
		chart_curve(img, c, s->x, s->y, s->count, lw, s->dashed ? 3.0 * lw : 0.0, col, xy);
		if (s->marker < 0)
			continue;
		for (int k = 0; k < s->count; k++)
			if (isfinite(s->x[k]) && isfinite(s->y[k]))
				chart_marker(img, chart_px(c, s->x[k]), chart_py(c, s->y[k]),
				             1.7 * lw, s->marker % 4, col);
	}
}

static void plot_legend(render_image *img, const text_font *f, const render_plot_def *def,
                        double lx, double ly, double lw, rgba text)
{
	const render_panel *pn = &def->panels[0];
	double a1 = text_ascent(f, 1);
	if (def->legend_title)
		text_draw(img, f, 1, lx, ly, 0.0, def->legend_title, text);
	/* a long legend (twelve wheels) closes up; long labels take the
	 * smaller size when the larger would run off the image */
	double pitch = pn->count > 8 ? 1.6 * a1 : 2.0 * a1;
	int size = 2;
	for (int i = 0; i < pn->count; i++)
		if (lx + 3.6 * a1 + text_width(f, 2, pn->series[i].label) > img->width - 4)
			size = 4;
	for (int i = 0; i < pn->count; i++) {
		const render_series *s = &pn->series[i];
		rgba col = series_colour(s);
		double y = ly + (i + 1) * pitch;
		double seg[4] = {lx, y - 0.4 * a1, lx + 3.0 * a1, y - 0.4 * a1};
		cv_polyline(img, seg, 2, lw, s->dashed ? 3.0 * lw : 0.0, col);
		if (s->marker >= 0)
			chart_marker(img, lx + 1.5 * a1, y - 0.4 * a1, 1.7 * lw, s->marker % 4,
			             col);
		text_draw(img, f, size, lx + 3.6 * a1, y, 0.0, s->label, text);
	}
}

render_status render_plot_draw(render_image *img, const render_plot_def *def,
                               render_plot_box *boxes, char *err, size_t cap)
{
	render_status st = plot_check(def, err, cap);
	if (st != RENDER_OK)
		return st;
	if (img->width != def->width || img->height != def->height) {
		snprintf(err, cap, "image %d x %d for a plot of %d x %d", img->width, img->height,
		         def->width, def->height);
		return RENDER_ERR_RANGE;
	}
	double H = def->height, W = def->width;
	/* title, axis titles, legend, ticks and subtitle, a compact legend */
	int sizes[5] = {(int)lround(fmax(10.0, H * 0.034)), (int)lround(fmax(9.0, H * 0.026)),
	                (int)lround(fmax(8.0, H * 0.023)), (int)lround(fmax(8.0, H * 0.022)),
	                (int)lround(fmax(7.0, H * 0.018))};
	text_font *f;
	st = text_font_create(&f, RENDER_DEFAULT_FONT, sizes, 5, err, cap);
	if (st != RENDER_OK)
		return st;
	double *xy = malloc(sizeof *xy * 2 * (size_t)plot_max_points(def));
	if (!xy) {
		text_font_destroy(f);
		snprintf(err, cap, "out of memory for the plot");
		return RENDER_ERR_NOMEM;
	}
	cv_clear(img, rgba_make(255, 255, 255, 255));
	chart c;
	memset(&c, 0, sizeof c);
	c.font = f;
	c.tick_size = 3;
	c.label_size = 1;
	c.lw = fmax(1.0, H * 0.0013);
	c.axis = rgba_make(60, 64, 72, 255);
	c.grid = rgba_make(226, 229, 234, 255);
	c.text = rgba_make(24, 28, 34, 255);
	/* the panels' grid between the title and the legend; each cell keeps
	 * room on its left for the tick labels and the y title, below for the
	 * x ones */
	const double left = 0.035 * W, right = 0.76 * W, bottom = 0.965 * H;
	const int cols = def->columns < def->count ? def->columns : def->count;
	const int rows = (def->count + cols - 1) / cols;
	const double cw = (right - left) / cols;
	const double ml = 5.2 * text_ascent(f, 3) + 2.0 * text_ascent(f, 1),
	             mb = 2.2 * text_ascent(f, 3) + 2.0 * text_ascent(f, 1), mt = 0.02 * H;
	const double lw = fmax(2.0, H * 0.0035);
	/* a long title (many irregularities) takes a smaller size, then two
	 * lines; the panels start below whatever the title and subtitle took */
	const double tx = left + ml, tw = 0.97 * W - tx;
	int ts = 0;
	while (ts < 2 && text_width(f, ts, def->title) > tw)
		ts++;
	double y = plot_text(img, f, ts, tx, 0.062 * H, tw, def->title, ", ", c.text);
	if (def->subtitle)
		y = plot_text(img, f, 3, tx, y + 1.9 * text_ascent(f, 3), tw, def->subtitle, "; ",
		              rgba_make(90, 96, 106, 255));
	const double top = fmax(0.13 * H, y + 0.035 * H);
	const double ch = (bottom - top) / rows;
	for (int p = 0; p < def->count; p++) {
		const render_panel *pn = &def->panels[p];
		double r[4];
		panel_range(pn, r);
		ticks_range(r[0], r[1], cols > 1 ? 5 : 7, &c.xmin, &c.xmax, &c.xstep);
		ticks_range(r[2], r[3], rows > 1 ? 4 : 6, &c.ymin, &c.ymax, &c.ystep);
		int row = p / cols, col = p % cols;
		c.x0 = left + col * cw + ml;
		c.x1 = left + (col + 1) * cw - 0.02 * W;
		c.y0 = top + row * ch + mt;
		c.y1 = top + (row + 1) * ch - mb;
		chart_axes(img, &c, pn->xlabel, pn->ylabel);
		plot_lines(img, &c, pn, lw, xy);
		if (boxes)
			boxes[p] = (render_plot_box){c.x0,   c.y0,   c.x1,   c.y1,
			                             c.xmin, c.xmax, c.ymin, c.ymax};
	}
	plot_legend(img, f, def, 0.78 * W, top + mt + text_ascent(f, 1), lw, c.text);
	free(xy);
	text_font_destroy(f);
	return RENDER_OK;
}

render_status render_plot_write(const char *path, const render_plot_def *def, char *err, size_t cap)
{
	render_status st = plot_check(def, err, cap);
	if (st != RENDER_OK)
		return st;
	render_image img;
	st = render_image_alloc(&img, def->width, def->height);
	if (st != RENDER_OK) {
		snprintf(err, cap, "out of memory for a plot of %d x %d px", def->width,
		         def->height);
		return st;
	}
	st = render_plot_draw(&img, def, NULL, err, cap);
	if (st == RENDER_OK)
		st = render_png_write(path, &img, err, cap);
	render_image_free(&img);
	return st;
}
