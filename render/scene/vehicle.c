/* railwave renderer: the vehicle in the scene: wheels resting on the
 * displayed rail, axle boxes, bogies and car bodies that follow them, and
 * pantographs up to the contact wire. A coupled vehicle moves by its own
 * motion instead, at the scene's one vertical exaggeration: each wheel on
 * the displayed rail through its contact, its tyre's irregularity around
 * it, each bogie and body by its bounce and pitch since the reference (the
 * first frame), springs drawn between them; the bodies' and bogies' motion
 * may be magnified further (render_def.vehicle_exaggeration). */
#include "scene/mesh.h"

#include <math.h>

#define WHEEL_W 0.13

static const col3 C_TYRE = {0.30, 0.31, 0.33};
static const col3 C_DISC = {0.46, 0.47, 0.49};
static const col3 C_WEIGHT = {0.22, 0.23, 0.25};
static const col3 C_HUB = {0.70, 0.71, 0.73};
static const col3 C_FRAME = {0.16, 0.17, 0.18};
static const col3 C_BOX = {0.36, 0.37, 0.39};
static const col3 C_BODY = {0.33, 0.45, 0.40};
static const col3 C_STRIPE = {0.86, 0.82, 0.68};
static const col3 C_WINDOW = {0.18, 0.22, 0.27};
static const col3 C_ROOF = {0.55, 0.57, 0.58};
static const col3 C_TANK = {0.20, 0.21, 0.22};
static const col3 C_SPRING = {0.93, 0.62, 0.12};
static const col3 C_FLAT = {0.90, 0.12, 0.10};

/* Coupled vehicle, drawn heights at rest: the bogie frame's line above the
 * axle centres (room for the primary coils) and the body's floor above the
 * frame's line (room for the secondary ones), m. */
#define PRIMARY_H   0.30
#define SECONDARY_H 0.80
/* A displayed compression or irregularity stops at this share of the wheel
 * radius, so an extreme exaggeration still draws a vehicle. */
#define MAX_SHOWN 0.45

/* Where a wheel's centre stands when it rests on the displayed rail: the
 * highest circle over the running surface within one radius. */
static double wheel_centre_y(const builder *b, double xi)
{
	double best = -1e9;
	for (int i = -24; i <= 24; i++) {
		double u = SCENE_WHEEL_R * i / 24.0;
		double h = SCENE_RAIL_H + scene_track_disp(b, xi + u) +
		           sqrt(fmax(0.0, SCENE_WHEEL_R * SCENE_WHEEL_R - u * u));
		best = fmax(best, h);
	}
	return best;
}

/* A wheel's face towards +z: tyre, disc with its counterweight, hub. The
 * angle turns with the distance travelled over the radius. */
static void build_tyre(builder *b, double xc, double yc, double z, const float *tyre);

static void build_wheel(builder *b, double xc, double yc, double z, double angle, double facing,
                        const float *tyre)
{
	static const double radii[4] = {0.0, 0.15, 0.55, SCENE_WHEEL_R};
	double n[3] = {0.0, 0.0, facing};
	int rings = tyre ? 2 : 3;
	if (tyre)
		build_tyre(b, xc, yc, z, tyre);
	for (int s = 0; s < SCENE_WHEEL_SEGS; s++) {
		double a0 = 2.0 * M_PI * s / SCENE_WHEEL_SEGS,
		       a1 = 2.0 * M_PI * (s + 1) / SCENE_WHEEL_SEGS;
		double amid = 0.5 * (a0 + a1);
		/* counterweight over 100 degrees opposite the crank pin */
		double rel = remainder(amid - angle, 2.0 * M_PI);
		bool weight = fabs(rel) < 50.0 * M_PI / 180.0;
		bool pin = fabs(fabs(rel) - M_PI) < 9.0 * M_PI / 180.0;
		col3 ring[3] = {C_HUB, weight ? C_WEIGHT : pin ? C_HUB : C_DISC, C_TYRE};
		for (int k = 0; k < rings; k++) {
			double r0 = radii[k], r1 = radii[k + 1];
			double p0[3] = {xc + r0 * cos(a0), yc + r0 * sin(a0), z};
			double p1[3] = {xc + r1 * cos(a0), yc + r1 * sin(a0), z};
			double p2[3] = {xc + r1 * cos(a1), yc + r1 * sin(a1), z};
			double p3[3] = {xc + r0 * cos(a1), yc + r0 * sin(a1), z};
			mesh_quad(b, p0, p1, p2, p3, n, ring[k]);
		}
		if (tyre)
			continue;
		/* the tread, for the views from above */
		double t0[3] = {xc + SCENE_WHEEL_R * cos(a0), yc + SCENE_WHEEL_R * sin(a0),
		                z - facing * WHEEL_W};
		double t1[3] = {xc + SCENE_WHEEL_R * cos(a0), yc + SCENE_WHEEL_R * sin(a0), z};
		double t2[3] = {xc + SCENE_WHEEL_R * cos(a1), yc + SCENE_WHEEL_R * sin(a1), z};
		double t3[3] = {xc + SCENE_WHEEL_R * cos(a1), yc + SCENE_WHEEL_R * sin(a1),
		                z - facing * WHEEL_W};
		double tn[3] = {cos(amid), sin(amid), 0.0};
		mesh_quad(b, t0, t1, t2, t3, tn, col3_shade(C_TYRE, 1.3));
	}
}

/* The displayed share of a wheel's irregularity, m. */
static double shown(const builder *b, double m)
{
	double e = b->scales->exaggeration * m;
	return fmax(-MAX_SHOWN * SCENE_WHEEL_R, fmin(MAX_SHOWN * SCENE_WHEEL_R, e));
}

/* A coupled wheel's tyre: its radius at each sample is R plus the
 * displayed irregularity there (the sample k / N of a turn ahead of the
 * contact meets the rail after rolling that far: it stands at the angle
 * 2 pi k / N from the bottom towards the front), red where the wheel has
 * lost material (a flat, a harmonic's troughs). */
static void build_tyre(builder *b, double xc, double yc, double z, const float *tyre)
{
	const int n = RENDER_TYRE_SAMPLES;
	double lo = 0.0;
	for (int k = 0; k < n; k++)
		lo = fmin(lo, tyre[k]);
	double nz[3] = {0.0, 0.0, 1.0};
	/* a flat is a few degrees of the rim, a pixel or two on a frame: a red
	 * wedge on the wheel's face shows where it is as the wheel turns */
	int lost = 0, deepest = 0;
	for (int k = 0; k < n; k++) {
		lost += lo < -1e-6 && (double)tyre[k] < 0.3 * lo;
		deepest = tyre[k] < tyre[deepest] ? k : deepest;
	}
	if (lost > 0 && lost < n / 8) {
		double a = 2.0 * M_PI * deepest / n, half = fmax(0.5 * lost, 4.0) * 2.0 * M_PI / n;
		for (int i = 0; i < 4; i++) {
			double a0 = a - half + i * 0.5 * half, a1 = a0 + 0.5 * half;
			double p0[3] = {xc + 0.30 * sin(a0), yc - 0.30 * cos(a0), z + 0.004};
			double p1[3] = {xc + 0.54 * sin(a0), yc - 0.54 * cos(a0), z + 0.004};
			double p2[3] = {xc + 0.54 * sin(a1), yc - 0.54 * cos(a1), z + 0.004};
			double p3[3] = {xc + 0.30 * sin(a1), yc - 0.30 * cos(a1), z + 0.004};
			mesh_quad(b, p0, p1, p2, p3, nz, C_FLAT);
		}
	}
	for (int k = 0; k < n; k++) {
		int k1 = (k + 1) % n;
		double a0 = 2.0 * M_PI * k / n, a1 = 2.0 * M_PI * (k + 1) / n;
		double q0 = SCENE_WHEEL_R + shown(b, tyre[k]),
		       q1 = SCENE_WHEEL_R + shown(b, tyre[k1]);
		bool red = lo < -1e-6 && 0.5 * ((double)tyre[k] + (double)tyre[k1]) < 0.3 * lo;
		col3 c = red ? C_FLAT : C_TYRE;
		double p0[3] = {xc + 0.55 * sin(a0), yc - 0.55 * cos(a0), z};
		double p1[3] = {xc + q0 * sin(a0), yc - q0 * cos(a0), z};
		double p2[3] = {xc + q1 * sin(a1), yc - q1 * cos(a1), z};
		double p3[3] = {xc + 0.55 * sin(a1), yc - 0.55 * cos(a1), z};
		mesh_quad(b, p0, p1, p2, p3, nz, c);
		double t0[3] = {p1[0], p1[1], z - WHEEL_W}, t3[3] = {p2[0], p2[1], z - WHEEL_W};
		double amid = 0.5 * (a0 + a1);
		double tn[3] = {sin(amid), -cos(amid), 0.0};
		mesh_quad(b, t0, p1, p2, t3, tn, col3_shade(c, 1.3));
	}
}

/* A coil spring seen from the side: a zigzag of bars from (x, y0) up to
 * (x, y1) in the plane z; a spring compressed below its bars' thickness is
 * drawn as a plate. */
static void build_spring(builder *b, double x, double y0, double y1, double z, double half_w)
{
	const int turns = 6;
	const double t = 0.022, dz = 0.025;
	col3 top = col3_shade(C_SPRING, 1.15);
	mesh_box(b, x - half_w - 0.02, x + half_w + 0.02, -t, 0.0, y0 + t, y0 + t, z - dz, z + dz,
	         C_SPRING, top);
	mesh_box(b, x - half_w - 0.02, x + half_w + 0.02, 0.0, t, y1 - t, y1 - t, z - dz, z + dz,
	         C_SPRING, top);
	if (y1 - y0 < 3.0 * t)
		return;
	double step = (y1 - y0) / turns;
	for (int i = 0; i < turns; i++) {
		double xa = i % 2 ? x + half_w : x - half_w, xb = i % 2 ? x - half_w : x + half_w;
		double ya = y0 + i * step, yb = ya + step;
		double lo = fmin(xa, xb), hi = fmax(xa, xb);
		double ylo = xa < xb ? ya : yb, yhi = xa < xb ? yb : ya;
		mesh_box(b, lo, hi, -0.5 * t, 0.5 * t, ylo, yhi, z - dz, z + dz, C_SPRING, top);
	}
}

/* Bogies: consecutive wheels closer than this are one bogie, m. */
#define BOGIE_GAP 3.4

/* Side frames outside the wheels and a transom between them, on the line
 * from y_back at the back wheel to y_front at the front one. */
static void build_bogie(builder *b, double front, double back, double y_front, double y_back)
{
	double len = front - back;
	double k = len > 1e-9 ? (y_front - y_back) / len : 0.0;
	double x0 = back - 0.75, x1 = front + 0.75;
	double y0 = y_back + k * (x0 - back), y1 = y_back + k * (x1 - back);
	for (int s = -1; s <= 1; s += 2) {
		double za = s * (SCENE_RAIL_Z + 0.16), zb = s * (SCENE_RAIL_Z + 0.28);
		mesh_box(b, x0, x1, 0.08, 0.46, y0, y1, fmin(za, zb), fmax(za, zb), C_FRAME,
		         col3_shade(C_FRAME, 1.4));
	}
	/* the transom and the bolster between the side frames */
	mesh_box(b, x0 + 0.4, x1 - 0.4, 0.22, 0.46, y0, y1, -SCENE_RAIL_Z - 0.16,
	         SCENE_RAIL_Z + 0.16, C_FRAME, col3_shade(C_FRAME, 1.4));
}

/* The axle boxes, outside the wheels, at the axle's height. */
static void build_axle_box(builder *b, double x, double yc)
{
	for (int s = -1; s <= 1; s += 2) {
		double za = s * (SCENE_RAIL_Z + 0.12), zb = s * (SCENE_RAIL_Z + 0.31);
		mesh_box(b, x - 0.19, x + 0.19, -0.17, 0.17, yc, yc, fmin(za, zb), fmax(za, zb),
		         C_BOX, col3_shade(C_BOX, 1.3));
	}
}

/* A flat panel on a body side (z = +-zs), sheared like the body. */
static void panel(builder *b, double x0, double x1, double y0, double y1, double dy0, double dy1,
                  double zs, col3 c)
{
	double n[3] = {0.0, 0.0, zs > 0.0 ? 1.0 : -1.0};
	double p0[3] = {x0, y0 + dy0, zs}, p1[3] = {x1, y0 + dy1, zs};
	double p2[3] = {x1, y1 + dy1, zs}, p3[3] = {x0, y1 + dy0, zs};
	mesh_quad(b, p0, p1, p2, p3, n, c);
}

/* One car body of the pose: underframe, body, stripe, cab windows at
 * both ends, roof, pantographs, and the equipment between its bogies. */
static void build_body(builder *b, const scene_pose *p, int s)
{
	double front = p->body_front_x[s], back = p->body_back_x[s];
	double yb = p->body_back_y[s], yf = p->body_front_y[s];
	double hgt = p->body_height, hw = 1.58;
	double len = front - back, k = (yf - yb) / len;
#define DY(x) (yb + k * ((x)-back))
	mesh_box(b, back, front, 0.0, hgt, yb, yf, -hw, hw, C_BODY, C_ROOF);
	for (int side = -1; side <= 1; side += 2) {
		double zs = side * (hw + 0.004);
		panel(b, back, front, 0.55, 0.75, yb, yf, zs, C_STRIPE);
		/* cab side windows and the machine-room louvres */
		panel(b, front - 1.45, front - 0.35, 1.45, 2.25, DY(front - 1.45), DY(front - 0.35),
		      zs, C_WINDOW);
		panel(b, back + 0.35, back + 1.45, 1.45, 2.25, DY(back + 0.35), DY(back + 1.45), zs,
		      C_WINDOW);
		int louvres = (int)((len - 4.6) / 1.6);
		for (int i = 0; i < louvres; i++) {
			double x0 = back + 2.3 + i * (len - 4.6) / louvres + 0.25;
			double x1 = x0 + (len - 4.6) / louvres - 0.5;
			panel(b, x0, x1, 1.6, 2.1, DY(x0), DY(x1), zs, col3_shade(C_BODY, 0.78));
		}
	}
	/* pantographs near both ends, raised to the contact wire */
	if (len > 10.0) {
		for (int e = 0; e < 2; e++) {
			double px = e ? back + 3.2 : front - 3.2;
			double dir = e ? 1.0 : -1.0;
			double roof = DY(px) + hgt;
			mesh_box(b, px - 0.7, px + 0.7, 0.0, 0.18, roof, roof, -0.55, 0.55, C_FRAME,
			         C_FRAME);
			double knee_x = px + dir * 0.95, head_x = px - dir * 0.1;
			/* the pantograph's spring keeps the head on the wire */
			double head_y = SCENE_CATENARY_Y - 0.012,
			       knee_y = 0.5 * (roof + 0.18 + head_y);
			for (int side = -1; side <= 1; side += 2) {
				double z0 = side * 0.45 - 0.025, z1 = side * 0.45 + 0.025;
				double xa = fmin(px, knee_x), xb = fmax(px, knee_x);
				double ya = xa == px ? roof + 0.18 : knee_y,
				       yb2 = xa == px ? knee_y : roof + 0.18;
				mesh_box(b, xa, xb, 0.0, 0.05, ya, yb2, z0, z1, C_FRAME, C_FRAME);
				xa = fmin(knee_x, head_x);
				xb = fmax(knee_x, head_x);
				ya = xa == knee_x ? knee_y : head_y;
				yb2 = xa == knee_x ? head_y : knee_y;
				mesh_box(b, xa, xb, 0.0, 0.05, ya, yb2, z0, z1, C_FRAME, C_FRAME);
			}
			mesh_box(b, head_x - 0.12, head_x + 0.12, -0.06, 0.0, head_y, head_y, -0.95,
			         0.95, C_FRAME, C_FRAME);
		}
	}
	/* windscreens on both ends */
	for (int e = 0; e < 2; e++) {
		double x = e ? back - 0.004 : front + 0.004;
		double dy = e ? yb : yf;
		double n[3] = {e ? -1.0 : 1.0, 0.0, 0.0};
		double p0[3] = {x, 1.45 + dy, -1.25}, p1[3] = {x, 1.45 + dy, 1.25};
		double p2[3] = {x, 2.3 + dy, 1.25}, p3[3] = {x, 2.3 + dy, -1.25};
		mesh_quad(b, p0, p1, p2, p3, n, C_WINDOW);
		double q0[3] = {x, 0.55 + dy, -hw}, q1[3] = {x, 0.55 + dy, hw};
		double q2[3] = {x, 0.75 + dy, hw}, q3[3] = {x, 0.75 + dy, -hw};
		mesh_quad(b, q0, q1, q2, q3, n, C_STRIPE);
	}
	/* equipment under the frame between the bogies */
	int first = p->body_first[s], last = p->body_last[s];
	if (last > first) {
		double x0 = p->wheel_x[p->bogie_first[last]] + 1.2;
		double x1 = p->wheel_x[p->bogie_last[first]] - 1.2;
		if (x1 > x0 + 0.5)
			mesh_box(b, x0, x1, -0.55, 0.0, DY(x0), DY(x1), -1.15, 1.15, C_TANK,
			         C_TANK);
	}
#undef DY
}

double scene_vehicle_exaggeration(const scene_scales *scales)
{
	return scales->vehicle_exaggeration > 0.0 ? scales->vehicle_exaggeration
	                                          : scales->exaggeration;
}

/* Whether snap holds a coupled vehicle whose layout the pose can follow. */
static bool coupled_layout(const render_snapshot *snap)
{
	const render_vehicle *v = &snap->vehicle;
	return v->coupled && v->sections >= 1 && v->sections <= RENDER_MAX_SECTIONS &&
	       v->bogies >= 1 && v->axles >= 1 &&
	       v->sections * v->bogies * v->axles == snap->loads.wheel_count;
}

/* The coupled vehicle's spring compressions now, m: the primary of each
 * wheelset (the bogie frame at the axle minus the wheelset) and the
 * secondary of each bogie (the body at the bogie centre minus the bogie);
 * the centres are the means of the axles' and bogies' offsets. */
static void compressions(const render_snapshot *snap, double *primary, double *secondary)
{
	const render_vehicle *v = &snap->vehicle;
	const rw_loads *l = &snap->loads;
	for (int s = 0; s < v->sections; s++) {
		double xs = 0.0, xg[RW_MAX_WHEELS];
		for (int b = 0; b < v->bogies; b++) {
			int g = s * v->bogies + b;
			xg[b] = 0.0;
			for (int a = 0; a < v->axles; a++)
				xg[b] += l->wheels[g * v->axles + a].offset / v->axles;
			xs += xg[b] / v->bogies;
		}
		for (int b = 0; b < v->bogies; b++) {
			int g = s * v->bogies + b;
			secondary[g] =
			    v->body_z[s] + v->body_pitch[s] * (xg[b] - xs) - v->bogie_z[g];
			for (int a = 0; a < v->axles; a++) {
				int j = g * v->axles + a;
				primary[j] = v->bogie_z[g] +
				             v->bogie_pitch[g] * (l->wheels[j].offset - xg[b]) -
				             v->wheel[j].wheel_z;
			}
		}
	}
}

void scene_vehicle_reference(scene_scales *scales, const render_snapshot *snap)
{
	scales->has_ref = false;
	if (!coupled_layout(snap))
		return;
	const render_vehicle *v = &snap->vehicle;
	double primary[RW_MAX_WHEELS];
	for (int j = 0; j < snap->loads.wheel_count; j++) {
		scales->ref_contact[j] = v->wheel[j].compression;
		scales->ref_wheel_z[j] = v->wheel[j].wheel_z;
	}
	for (int g = 0; g < v->sections * v->bogies; g++) {
		scales->ref_bogie_z[g] = v->bogie_z[g];
		scales->ref_bogie_pitch[g] = v->bogie_pitch[g];
	}
	compressions(snap, primary, scales->ref_secondary);
	scales->has_ref = true;
}

/* The least-squares line through (x[i], y[i]): its value at x0 and slope. */
static void fit_line(const double *x, const double *y, int n, double *mean_x, double *mean_y,
                     double *slope)
{
	double mx = 0.0, my = 0.0, sxy = 0.0, sxx = 0.0;
	for (int i = 0; i < n; i++) {
		mx += x[i] / n;
		my += y[i] / n;
	}
	for (int i = 0; i < n; i++) {
		sxy += (x[i] - mx) * (y[i] - my);
		sxx += (x[i] - mx) * (x[i] - mx);
	}
	*mean_x = mx;
	*mean_y = my;
	*slope = sxx > 1e-12 ? sxy / sxx : 0.0;
}

/* The coupled vehicle, built up from the rail at the scene's exaggeration
 * E: each wheel's centre a radius above the displayed rail, plus its
 * tyre's irregularity at the contact, minus its contact's added
 * compression (z_w = w + delta - r - eta, all at E). Each bogie's frame
 * stands where its axles' reference heights put it, moved by its own
 * bounce and pitch since the reference at the vehicle's exaggeration E_v;
 * each body's floor on its secondary springs, drawn shorter by E_v times
 * their added compression. With E_v = E every spring is drawn shortened
 * by E times its added compression. The lines are least-squares fits,
 * exact for two axles or two bogies: a rigid frame through three axles. */
static void pose_coupled(const scene_scales *sc, const render_snapshot *snap, scene_pose *p)
{
	const render_vehicle *v = &snap->vehicle;
	const rw_loads *l = &snap->loads;
	double prim[RW_MAX_WHEELS], sec[RW_MAX_WHEELS];
	compressions(snap, prim, sec);
	double e = sc->exaggeration, ev = scene_vehicle_exaggeration(sc);
	double lim = MAX_SHOWN * SCENE_WHEEL_R;
#define SHOWN(f, m) fmax(-lim, fmin(lim, (f) * (m)))
	p->wheels = l->wheel_count;
	double wref[RW_MAX_WHEELS]; /* each wheel's centre at its reference */
	for (int j = 0; j < p->wheels; j++) {
		const rw_wheel_state *w = &v->wheel[j];
		double ref = sc->has_ref ? sc->ref_contact[j] : w->compression;
		p->wheel_x[j] = l->wheels[j].offset;
		p->wheel_y[j] = scene_rail_top(sc, snap, p->wheel_x[j]) + SCENE_WHEEL_R +
		                SHOWN(e, w->wheel_irregularity) - SHOWN(e, w->compression - ref);
		wref[j] = p->wheel_y[j] +
		          e * (w->wheel_z - (sc->has_ref ? sc->ref_wheel_z[j] : w->wheel_z));
	}
	p->bogies = v->sections * v->bogies;
	double gx[RW_MAX_WHEELS], gy[RW_MAX_WHEELS], gk[RW_MAX_WHEELS];
	for (int g = 0; g < p->bogies; g++) {
		double xs[RW_MAX_WHEELS], ys[RW_MAX_WHEELS], c = 0.0;
		int j0 = g * v->axles;
		for (int a = 0; a < v->axles; a++)
			c += l->wheels[j0 + a].offset / v->axles;
		double dz = sc->has_ref ? v->bogie_z[g] - sc->ref_bogie_z[g] : 0.0;
		double dp = sc->has_ref ? v->bogie_pitch[g] - sc->ref_bogie_pitch[g] : 0.0;
		for (int a = 0; a < v->axles; a++) {
			int j = j0 + a;
			xs[a] = p->wheel_x[j];
			ys[a] = wref[j] + PRIMARY_H - SHOWN(ev, dz + dp * (xs[a] - c));
		}
		fit_line(xs, ys, v->axles, &gx[g], &gy[g], &gk[g]);
		p->bogie_first[g] = j0;
		p->bogie_last[g] = j0 + v->axles - 1;
		p->bogie_front[g] = gy[g] + gk[g] * (xs[0] - gx[g]);
		p->bogie_back[g] = gy[g] + gk[g] * (xs[v->axles - 1] - gx[g]);
	}
	p->bodies = v->sections;
	for (int s = 0; s < p->bodies; s++) {
		double xs[RW_MAX_WHEELS], ys[RW_MAX_WHEELS], mx, my, k;
		int g0 = s * v->bogies;
		for (int i = 0; i < v->bogies; i++) {
			int g = g0 + i;
			double ref = sc->has_ref ? sc->ref_secondary[g] : sec[g];
			xs[i] = gx[g];
			ys[i] = gy[g] + SECONDARY_H - SHOWN(ev, sec[g] - ref);
		}
		fit_line(xs, ys, v->bogies, &mx, &my, &k);
		p->body_first[s] = g0;
		p->body_last[s] = g0 + v->bogies - 1;
		p->body_front_x[s] = p->wheel_x[p->bogie_first[g0]] + 2.0;
		p->body_back_x[s] = p->wheel_x[p->bogie_last[g0 + v->bogies - 1]] - 2.0;
		p->body_front_y[s] = my + k * (p->body_front_x[s] - mx);
		p->body_back_y[s] = my + k * (p->body_back_x[s] - mx);
	}
#undef SHOWN
	p->body_height = 2.85;
}

/* Constant loads: each wheel rests on the displayed rail, each bogie on
 * its wheels (read off the gaps between them, so any vehicle the core
 * accepts can be drawn), the bodies on the bogies shared among
 * def->sections. */
static void pose_loads(const render_def *def, const scene_scales *sc, const render_snapshot *snap,
                       scene_pose *p)
{
	const rw_loads *v = &snap->loads;
	builder tb = {NULL, 0, 0, def, sc, snap};
	p->wheels = v->wheel_count;
	p->bogies = 0;
	for (int i = 0; i < v->wheel_count; i++) {
		p->wheel_x[i] = v->wheels[i].offset;
		p->wheel_y[i] = wheel_centre_y(&tb, p->wheel_x[i]);
		if (i == 0 || v->wheels[i - 1].offset - v->wheels[i].offset > BOGIE_GAP)
			p->bogie_first[p->bogies++] = i;
		p->bogie_last[p->bogies - 1] = i;
	}
	for (int g = 0; g < p->bogies; g++) {
		p->bogie_front[g] = p->wheel_y[p->bogie_first[g]];
		p->bogie_back[g] = p->wheel_y[p->bogie_last[g]];
	}
	int sections = def->sections > 0 ? def->sections : 1;
	if (sections > p->bogies)
		sections = p->bogies;
	int per = p->bogies / sections;
	double base = SCENE_RAIL_H + SCENE_WHEEL_R + 0.62;
	p->bodies = sections;
	for (int s = 0; s < sections; s++) {
		int first = s * per, last = s == sections - 1 ? p->bogies - 1 : first + per - 1;
		p->body_first[s] = first;
		p->body_last[s] = last;
		p->body_front_x[s] = p->wheel_x[p->bogie_first[first]] + 2.0;
		p->body_back_x[s] = p->wheel_x[p->bogie_last[last]] - 2.0;
		/* heights above the rail top at rest, sheared by the bogies' heights */
		p->body_front_y[s] = base + 0.5 * (p->bogie_front[first] + p->bogie_back[first]) -
		                     SCENE_WHEEL_R - SCENE_RAIL_H;
		p->body_back_y[s] = base + 0.5 * (p->bogie_front[last] + p->bogie_back[last]) -
		                    SCENE_WHEEL_R - SCENE_RAIL_H;
	}
	p->body_height = 2.85;
}

void scene_vehicle_pose(const render_def *def, const scene_scales *scales,
                        const render_snapshot *snap, scene_pose *pose)
{
	if (coupled_layout(snap))
		pose_coupled(scales, snap, pose);
	else
		pose_loads(def, scales, snap, pose);
}

/* The bodies come last, from *body_first on, so the views from above can
 * draw them translucent over the bogies and rails they would hide. */
void scene_vehicle_build(builder *b, size_t *body_first)
{
	const render_snapshot *snap = b->snap;
	const render_vehicle *v = &snap->vehicle;
	bool coupled = coupled_layout(snap);
	scene_pose p;
	scene_vehicle_pose(b->def, b->scales, snap, &p);
	/* rolling without slipping: angle = distance / radius, clockwise
	 * seen from +z when moving towards +x */
	double angle = coupled ? -v->rolled / v->wheel_radius : -snap->position / SCENE_WHEEL_R;
	for (int i = 0; i < p.wheels; i++) {
		double x = p.wheel_x[i], yc = p.wheel_y[i];
		const float *tyre = coupled && v->has_wheel_irregularity ? v->tyre[i] : NULL;
		build_wheel(b, x, yc, SCENE_RAIL_Z + 0.5 * WHEEL_W + 0.02, angle, 1.0, tyre);
		build_wheel(b, x, yc, -SCENE_RAIL_Z + 0.5 * WHEEL_W - 0.02, angle, 1.0, tyre);
		build_axle_box(b, x, yc);
	}
	for (int g = 0; g < p.bogies; g++) {
		double front = p.wheel_x[p.bogie_first[g]], back = p.wheel_x[p.bogie_last[g]];
		build_bogie(b, front, back, p.bogie_front[g], p.bogie_back[g]);
		if (!coupled)
			continue;
		/* the primary coils from the axle boxes to the frame, the secondary
		 * ones from the frame to the body's floor */
		double k = front - back > 1e-9
		               ? (p.bogie_front[g] - p.bogie_back[g]) / (front - back)
		               : 0.0;
		for (int j = p.bogie_first[g]; j <= p.bogie_last[g]; j++) {
			double frame = p.bogie_back[g] + k * (p.wheel_x[j] - back) + 0.08;
			for (int side = -1; side <= 1; side += 2)
				build_spring(b, p.wheel_x[j], p.wheel_y[j] + 0.17, frame,
				             side * (SCENE_RAIL_Z + 0.22), 0.09);
		}
		int s = g / v->bogies;
		double bk =
		    (p.body_front_y[s] - p.body_back_y[s]) / (p.body_front_x[s] - p.body_back_x[s]);
		double xc = 0.5 * (front + back);
		for (int e = -1; e <= 1; e += 2) {
			double x = xc + e * 0.55;
			double top = p.bogie_back[g] + k * (x - back) + 0.46;
			double floor = p.body_back_y[s] + bk * (x - p.body_back_x[s]);
			for (int side = -1; side <= 1; side += 2)
				build_spring(b, x, top, floor, side * (SCENE_RAIL_Z + 0.22), 0.13);
		}
	}
	*body_first = b->n;
	for (int s = 0; s < p.bodies; s++)
		build_body(b, &p, s);
}
