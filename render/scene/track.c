/* railwave renderer: the track in the scene: ballast and ground, sleepers,
 * the contact wire and both rails, bent by the displayed deflection. */
#include "scene/mesh.h"

#include <math.h>

#define HEAD_Y       0.135 /* bottom of the head above the rail foot */
#define WEB_W        0.020
#define FOOT_W       0.150
#define FOOT_H       0.030
#define SLEEPER_W    0.26 /* along the track */
#define SLEEPER_H    0.19
#define SLEEPER_L    2.70
#define BALLAST_TOP  -0.10 /* crib ballast: the sleepers' upper 10 cm show */
#define BALLAST_HW   1.55  /* half width of the ballast top */
#define BALLAST_BASE -0.70
#define BALLAST_BW   3.40

static const col3 C_BALLAST = {0.56, 0.53, 0.49};
static const col3 C_BALLAST_SIDE = {0.50, 0.47, 0.43};
static const col3 C_GROUND = {0.47, 0.52, 0.42};
static const col3 C_SLEEPER = {0.74, 0.73, 0.70};
static const col3 C_WIRE = {0.16, 0.17, 0.18};

/* The scene and the overlay read w between the samples the same way, so a
 * marker sits on the rail as drawn. */
/* Samples v (the snapshot's count, from `from` to `to`) linearly at xi;
 * 0 outside the span. */
static double sample_at(const render_snapshot *snap, const double *v, double xi)
{
	double dx = (snap->to - snap->from) / (snap->count - 1);
	double u = (xi - snap->from) / dx;
	if (u < 0.0 || u > snap->count - 1)
		return 0.0;
	int i = (int)u;
	if (i >= snap->count - 1)
		return v[snap->count - 1];
	double t = u - i;
	return (1.0 - t) * v[i] + t * v[i + 1];
}

double scene_w_at(const render_snapshot *snap, double xi) { return sample_at(snap, snap->w, xi); }

/* Everything on the track moves with it by this much: w is positive
 * downward, the world's y upward. */
static double track_disp(const scene_scales *scales, const render_snapshot *snap, double xi)
{
	double d = -scales->exaggeration * scene_w_at(snap, xi);
	if (snap->vehicle.coupled && snap->vehicle.has_rail_irregularity)
		d += scales->exaggeration * scene_r_at(snap, xi);
	return d;
}

double scene_track_disp(const builder *b, double xi) { return track_disp(b->scales, b->snap, xi); }

/* r(x) like w between the samples; the whole track stands on it, as the
 * rail's top level it is. */
double scene_r_at(const render_snapshot *snap, double xi)
{
	const render_vehicle *v = &snap->vehicle;
	return v->coupled && v->has_rail_irregularity ? sample_at(snap, v->r, xi) : 0.0;
}

/* Where the overlay's markers meet the rail. */
double scene_rail_top(const scene_scales *scales, const render_snapshot *snap, double xi)
{
	return SCENE_RAIL_H + track_disp(scales, snap, xi);
}

/* The rails' colour, on the scale the colour bar shows. */
static col3 wcolour(const builder *b, double w)
{
	double rgb[3];
	scene_colormap((w - b->scales->w_lo) / (b->scales->w_hi - b->scales->w_lo), rgb);
	return (col3){rgb[0], rgb[1], rgb[2]};
}

/* The track is built on every SPAN_STRIDE-th sample (6 to 8 cm, against a
 * characteristic length of about a metre): half the vertices, the same
 * curve to well under a pixel. */
#define SPAN_STRIDE 2

/* How many points the track's polyline has: every SPAN_STRIDE-th sample
 * and the last one. */
static int span_points(const render_snapshot *snap) { return (snap->count - 2) / SPAN_STRIDE + 2; }

/* The j-th point of the track's polyline, the last sample included. */
static double span_x(const render_snapshot *snap, int j)
{
	int i = j * SPAN_STRIDE;
	if (i > snap->count - 1)
		i = snap->count - 1;
	return snap->from + i * (snap->to - snap->from) / (snap->count - 1);
}

/* The ballast bed and the ground: its top follows the rails. */
static void build_ballast(builder *b, double a, double e)
{
	const render_snapshot *snap = b->snap;
	static const double up[3] = {0, 1, 0};
	double ground[4][3] = {{a, BALLAST_BASE, 400.0},
	                       {e, BALLAST_BASE, 400.0},
	                       {e, BALLAST_BASE, -400.0},
	                       {a, BALLAST_BASE, -400.0}};
	mesh_quad(b, ground[0], ground[1], ground[2], ground[3], up, C_GROUND);
	/* the ground's cross-section behind the track, for the side view */
	static const double toward[3] = {0, 0, 1};
	double earth[4][3] = {{a, -40.0, -BALLAST_BW - 0.5},
	                      {e, -40.0, -BALLAST_BW - 0.5},
	                      {e, BALLAST_BASE, -BALLAST_BW - 0.5},
	                      {a, BALLAST_BASE, -BALLAST_BW - 0.5}};
	mesh_quad(b, earth[0], earth[1], earth[2], earth[3], toward, col3_shade(C_GROUND, 0.8));
	/* samples plus the straight track beyond them */
	int n = span_points(snap) + 2;
	for (int k = 0; k + 1 < n; k++) {
		double x0 = k == 0 ? a : span_x(snap, k - 1);
		double x1 = k + 1 == n - 1 ? e : span_x(snap, k);
		if (k == 0 && a >= snap->from)
			continue;
		if (k + 1 == n - 1 && e <= snap->to)
			continue;
		if (x1 <= x0)
			continue;
		double d0 = scene_track_disp(b, x0), d1 = scene_track_disp(b, x1);
		double t0 = BALLAST_TOP + d0, t1 = BALLAST_TOP + d1;
		double slope = (d1 - d0) / (x1 - x0);
		double nt[3] = {-slope, 1.0, 0.0};
		double l = sqrt(1.0 + slope * slope);
		nt[0] /= l;
		nt[1] /= l;
		double p0[3] = {x0, t0, BALLAST_HW}, p1[3] = {x1, t1, BALLAST_HW};
		double p2[3] = {x1, t1, -BALLAST_HW}, p3[3] = {x0, t0, -BALLAST_HW};
		mesh_quad(b, p0, p1, p2, p3, nt, C_BALLAST);
		for (int s = -1; s <= 1; s += 2) {
			double h = BALLAST_TOP - BALLAST_BASE;
			double w = BALLAST_BW - BALLAST_HW;
			double ns[3] = {0.0, w / sqrt(w * w + h * h), s * h / sqrt(w * w + h * h)};
			/* the whole bed moves with the rail, so at any exaggeration
			 * its shoulder stays below the sleepers */
			double q0[3] = {x0, BALLAST_BASE + d0, s * BALLAST_BW};
			double q1[3] = {x1, BALLAST_BASE + d1, s * BALLAST_BW};
			double q2[3] = {x1, t1, s * BALLAST_HW};
			double q3[3] = {x0, t0, s * BALLAST_HW};
			mesh_quad(b, q0, q1, q2, q3, ns, C_BALLAST_SIDE);
		}
	}
}

/* Sleepers at their spacing, fixed on the track: they move through the
 * frame as the vehicle advances. */
static void build_sleepers(builder *b, double spacing, double a, double e)
{
	const render_snapshot *snap = b->snap;
	if (!(spacing > 0.05))
		spacing = 0.55;
	double first = ceil((snap->position + a) / spacing);
	double last = floor((snap->position + e) / spacing);
	for (double k = first; k <= last; k += 1.0) {
		double x = k * spacing - snap->position;
		double d = scene_track_disp(b, x);
		mesh_box(b, x - 0.5 * SLEEPER_W, x + 0.5 * SLEEPER_W, -SLEEPER_H, 0.0, d, d,
		         -0.5 * SLEEPER_L, 0.5 * SLEEPER_L, col3_shade(C_SLEEPER, 0.92), C_SLEEPER);
	}
}

/* One rail: head, web and foot extruded along the samples, each vertex
 * coloured by the deflection there. */
static void build_rail(builder *b, double zc, double a, double e)
{
	const render_snapshot *snap = b->snap;
	/* the cross-section as (z offset, y) faces: outline from the foot up */
	static const double prof[][4] = {
	    /* z0, y0, z1, y1 of each face, outward normal follows */
	    {0.5 * FOOT_W, 0.0, 0.5 * FOOT_W, FOOT_H},                      /* foot edge */
	    {0.5 * FOOT_W, FOOT_H, 0.5 * WEB_W, FOOT_H + 0.02},             /* foot top */
	    {0.5 * WEB_W, FOOT_H + 0.02, 0.5 * WEB_W, HEAD_Y},              /* web */
	    {0.5 * WEB_W, HEAD_Y, 0.5 * SCENE_HEAD_W, HEAD_Y},              /* under the head */
	    {0.5 * SCENE_HEAD_W, HEAD_Y, 0.5 * SCENE_HEAD_W, SCENE_RAIL_H}, /* head side */
	};
	int n = span_points(snap) + 2;
	for (int k = 0; k + 1 < n; k++) {
		double x0 = k == 0 ? a : span_x(snap, k - 1);
		double x1 = k + 1 == n - 1 ? e : span_x(snap, k);
		if ((k == 0 && a >= snap->from) || (k + 1 == n - 1 && e <= snap->to) || x1 <= x0)
			continue;
		double w0 = scene_w_at(snap, x0), w1 = scene_w_at(snap, x1);
		double d0 = scene_track_disp(b, x0), d1 = scene_track_disp(b, x1);
		col3 c0 = wcolour(b, w0), c1 = wcolour(b, w1);
		for (int s = -1; s <= 1; s += 2) {
			for (size_t f = 0; f < sizeof prof / sizeof prof[0]; f++) {
				double za = zc + s * prof[f][0], ya = prof[f][1];
				double zb = zc + s * prof[f][2], yb = prof[f][3];
				double nz = yb - ya, ny = -(zb - za);
				double l = sqrt(nz * nz + ny * ny);
				double nrm[3] = {0.0, fabs(ny / l), s * fabs(nz / l)};
				double p0[3] = {x0, ya + d0, za}, p1[3] = {x1, ya + d1, za};
				double p2[3] = {x1, yb + d1, zb}, p3[3] = {x0, yb + d0, zb};
				mesh_quad2(b, p0, p1, p2, p3, nrm, col3_shade(c0, 0.9),
				           col3_shade(c1, 0.9));
			}
		}
		/* the running surface */
		double slope = (d1 - d0) / (x1 - x0), l = sqrt(1.0 + slope * slope);
		double nt[3] = {-slope / l, 1.0 / l, 0.0};
		double p0[3] = {x0, SCENE_RAIL_H + d0, zc + 0.5 * SCENE_HEAD_W};
		double p1[3] = {x1, SCENE_RAIL_H + d1, zc + 0.5 * SCENE_HEAD_W};
		double p2[3] = {x1, SCENE_RAIL_H + d1, zc - 0.5 * SCENE_HEAD_W};
		double p3[3] = {x0, SCENE_RAIL_H + d0, zc - 0.5 * SCENE_HEAD_W};
		mesh_quad2(b, p0, p1, p2, p3, nt, c0, c1);
	}
}

/* The track's pieces in a fixed order: the backend's depth test lets the
 * later of two coincident faces win, so the order is part of the picture. */
void scene_track_build(builder *b, double a, double e)
{
	build_ballast(b, a, e);
	build_sleepers(b, b->snap->sleeper_spacing, a, e);
	/* the contact wire, straight (its own sag is not modelled) */
	mesh_box(b, a, e, -0.012, 0.012, SCENE_CATENARY_Y, SCENE_CATENARY_Y, -0.012, 0.012, C_WIRE,
	         C_WIRE);
	build_rail(b, SCENE_RAIL_Z, a, e);
	build_rail(b, -SCENE_RAIL_Z, a, e);
}
