/* railwave renderer: antialiased 2D drawing on an RGB image. */
#include "image/canvas.h"

#include <math.h>

static double clamp01(double v) { return v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v; }

void cv_blend(render_image *img, int x, int y, rgba c, double coverage)
{
	if (x < 0 || y < 0 || x >= img->width || y >= img->height)
		return;
	double a = clamp01(coverage) * (double)c.a / 255.0;
	if (a <= 0.0)
		return;
	uint8_t *p = img->px + (size_t)y * img->stride + 3 * (size_t)x;
	/* fixed-point blend: the same result on every machine */
	unsigned ai = (unsigned)lround(a * 256.0);
	unsigned bi = 256u - ai;
	p[0] = (uint8_t)((p[0] * bi + c.r * ai + 128u) >> 8);
	p[1] = (uint8_t)((p[1] * bi + c.g * ai + 128u) >> 8);
	p[2] = (uint8_t)((p[2] * bi + c.b * ai + 128u) >> 8);
}

void cv_clear(render_image *img, rgba c)
{
	for (int y = 0; y < img->height; y++) {
		uint8_t *p = img->px + (size_t)y * img->stride;
		for (int x = 0; x < img->width; x++, p += 3) {
			p[0] = c.r;
			p[1] = c.g;
			p[2] = c.b;
		}
	}
}

/* Pixel bounds of [a, b], clipped to [0, n) before the conversion: a
 * coordinate far off the image (1e300 overflowed the int, and in practice
 * hid the whole shape) is its edge, and one not a number draws nothing. */
static void cv_span(double a, double b, int n, int *lo, int *hi)
{
	if (!(a <= b)) {
		*lo = *hi = 0;
		return;
	}
	*lo = a <= 0.0 ? 0 : a >= n ? n : (int)floor(a);
	*hi = b >= n ? n : b <= 0.0 ? 0 : (int)ceil(b);
}

void cv_rect(render_image *img, double x0, double y0, double x1, double y1, rgba c)
{
	if (x1 < x0) {
		double t = x0;
		x0 = x1;
		x1 = t;
	}
	if (y1 < y0) {
		double t = y0;
		y0 = y1;
		y1 = t;
	}
	int xa, xb, ya, yb;
	cv_span(x0, x1, img->width, &xa, &xb);
	cv_span(y0, y1, img->height, &ya, &yb);
	for (int y = ya; y < yb; y++) {
		double cy = fmin(y1, y + 1.0) - fmax(y0, (double)y);
		for (int x = xa; x < xb; x++) {
			double cx = fmin(x1, x + 1.0) - fmax(x0, (double)x);
			cv_blend(img, x, y, c, cx * cy);
		}
	}
}

void cv_frame(render_image *img, double x0, double y0, double x1, double y1, double lw, rgba c)
{
	cv_rect(img, x0, y0, x1, y0 + lw, c);
	cv_rect(img, x0, y1 - lw, x1, y1, c);
	cv_rect(img, x0, y0 + lw, x0 + lw, y1 - lw, c);
	cv_rect(img, x1 - lw, y0 + lw, x1, y1 - lw, c);
}

/* Distance from p to the segment ab, and the parameter of the nearest point. */
static double seg_dist(double px, double py, double ax, double ay, double bx, double by, double *u)
{
	double dx = bx - ax, dy = by - ay;
	double l2 = dx * dx + dy * dy;
	double t = l2 > 0.0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0.0;
	t = clamp01(t);
	*u = t;
	double qx = ax + t * dx - px, qy = ay + t * dy - py;
	return sqrt(qx * qx + qy * qy);
}

void cv_line(render_image *img, double x0, double y0, double x1, double y1, double lw, rgba c)
{
	double xy[4] = {x0, y0, x1, y1};
	cv_polyline(img, xy, 2, lw, 0.0, c);
}

void cv_polyline(render_image *img, const double *xy, int n, double lw, double dash, rgba c)
{
	if (n < 2)
		return;
	double hw = 0.5 * lw;
	double pad = hw + 1.0;
	double along = 0.0; /* arc length at the start of each segment */
	for (int s = 0; s + 1 < n; s++) {
		double ax = xy[2 * s], ay = xy[2 * s + 1], bx = xy[2 * s + 2], by = xy[2 * s + 3];
		double len = hypot(bx - ax, by - ay);
		int xa, xb, ya, yb;
		cv_span(fmin(ax, bx) - pad, fmax(ax, bx) + pad, img->width, &xa, &xb);
		cv_span(fmin(ay, by) - pad, fmax(ay, by) + pad, img->height, &ya, &yb);
		for (int y = ya; y < yb; y++) {
			for (int x = xa; x < xb; x++) {
				double px = x + 0.5, py = y + 0.5, u;
				double d = seg_dist(px, py, ax, ay, bx, by, &u);
				double cov = clamp01(hw + 0.5 - d);
				if (cov <= 0.0)
					continue;
				/* a pixel belongs to its nearest segment, so a joint is
				 * not blended twice */
				double u2;
				if (s > 0 && seg_dist(px, py, xy[2 * s - 2], xy[2 * s - 1], ax, ay,
				                      &u2) <= d)
					continue;
				if (s + 2 < n &&
				    seg_dist(px, py, bx, by, xy[2 * s + 4], xy[2 * s + 5], &u2) < d)
					continue;
				if (dash > 0.0) {
					double pos = along + u * len;
					if (fmod(pos, 2.0 * dash) > dash)
						continue;
				}
				cv_blend(img, x, y, c, cov);
			}
		}
		along += len;
	}
}

void cv_polygon(render_image *img, const double *xy, int n, rgba c)
{
	if (n < 3 || n > 8)
		return;
	double area = 0.0, xmin = xy[0], xmax = xy[0], ymin = xy[1], ymax = xy[1];
	for (int i = 0; i < n; i++) {
		int j = (i + 1) % n;
		area += xy[2 * i] * xy[2 * j + 1] - xy[2 * j] * xy[2 * i + 1];
		xmin = fmin(xmin, xy[2 * i]);
		xmax = fmax(xmax, xy[2 * i]);
		ymin = fmin(ymin, xy[2 * i + 1]);
		ymax = fmax(ymax, xy[2 * i + 1]);
	}
	double sign = area > 0.0 ? 1.0 : -1.0;
	/* inward unit normals of the edges */
	double nx[8], ny[8], off[8];
	for (int i = 0; i < n; i++) {
		int j = (i + 1) % n;
		double ex = xy[2 * j] - xy[2 * i], ey = xy[2 * j + 1] - xy[2 * i + 1];
		double l = hypot(ex, ey);
		if (l <= 0.0)
			l = 1.0;
		nx[i] = -sign * ey / l;
		ny[i] = sign * ex / l;
		off[i] = nx[i] * xy[2 * i] + ny[i] * xy[2 * i + 1];
	}
	int xa, xb, ya, yb;
	cv_span(xmin - 1.0, xmax + 1.0, img->width, &xa, &xb);
	cv_span(ymin - 1.0, ymax + 1.0, img->height, &ya, &yb);
	for (int y = ya; y < yb; y++) {
		for (int x = xa; x < xb; x++) {
			double px = x + 0.5, py = y + 0.5, cov = 1.0;
			for (int i = 0; i < n; i++)
				cov = fmin(cov, clamp01(0.5 + nx[i] * px + ny[i] * py - off[i]));
			if (cov > 0.0)
				cv_blend(img, x, y, c, cov);
		}
	}
}

void cv_disc(render_image *img, double cx, double cy, double radius, rgba c)
{
	int xa, xb, ya, yb;
	cv_span(cx - radius - 1.0, cx + radius + 1.0, img->width, &xa, &xb);
	cv_span(cy - radius - 1.0, cy + radius + 1.0, img->height, &ya, &yb);
	for (int y = ya; y < yb; y++)
		for (int x = xa; x < xb; x++) {
			double d = hypot(x + 0.5 - cx, y + 0.5 - cy);
			cv_blend(img, x, y, c, radius + 0.5 - d);
		}
}
