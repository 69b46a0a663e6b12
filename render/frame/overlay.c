/* railwave renderer: the flat layers of a frame, drawn on the resolved
 * image: title, exaggeration badge, markers and labels in the scene,
 * colour bar, metrics and the inset chart of w(xi). */
#include "internal.h"

#include "image/chart.h"
#include "railwave/units.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define MIDDOT "\xc2\xb7"
#define TIMES  "\xc3\x97"
#define XI     "\xce\xbe"
#define SQ     "\xc2\xb2"

static const rgba INK = {24, 28, 34, 255};
static const rgba INK_SOFT = {70, 76, 86, 255};
static const rgba PAPER = {255, 255, 255, 232};
static const rgba BAND = {22, 28, 38, 215};
static const rgba WHITE = {255, 255, 255, 255};
static const rgba FE_BLUE = {28, 78, 170, 255};
static const rgba EXACT_ORANGE = {226, 118, 18, 255};
static const rgba BADGE = {255, 196, 40, 255};
static const rgba DEEP_RED = {200, 30, 45, 255};
static const rgba UP_BLUE = {30, 110, 220, 255};
static const rgba VBADGE = {255, 226, 150, 255};
static const rgba FLASH = {255, 214, 0, 255};
static const rgba LEAD_RED = {196, 32, 40, 255};

/* "2.40" for a millimetre value: 3 significant digits, at most 3 decimals. */
static void fmt_mm(double mm, char *buf, size_t cap)
{
	double a = fabs(mm);
	int dec = a >= 10.0 ? 1 : a >= 1.0 ? 2 : 3;
	snprintf(buf, cap, "%.*f", dec, mm);
}

/* A lag, in millimetres like every deflection on the frame. */
static void fmt_dist(double m, char *buf, size_t cap)
{
	double a = fabs(m);
	snprintf(buf, cap, a < 0.01 ? "%.1f mm" : "%.0f mm", rw_m_to_mm(a));
}

/* A label in a white box with a thin border; anchor (x, y) is the box's
 * top centre. Returns the box height. */
static double label_box(render_image *img, const text_font *f, int size, double x, double y,
                        const char *s, rgba border)
{
	double w = text_width(f, size, s), asc = text_ascent(f, size);
	double pad = 0.45 * asc, h = asc + 2.2 * pad;
	double x0 = x - 0.5 * w - pad, x1 = x + 0.5 * w + pad;
	if (x0 < 2.0) {
		x1 += 2.0 - x0;
		x0 = 2.0;
	}
	if (x1 > img->width - 2.0) {
		x0 -= x1 - (img->width - 2.0);
		x1 = img->width - 2.0;
	}
	cv_rect(img, x0, y, x1, y + h, PAPER);
	cv_frame(img, x0, y, x1, y + h, fmax(1.0, 0.1 * asc), border);
	text_draw(img, f, size, 0.5 * (x0 + x1), y + pad + asc, 0.5, s, INK);
	return h;
}

static double title_height(const render_renderer *r)
{
	double ta = text_ascent(r->font, FONT_TITLE), sa = text_ascent(r->font, FONT_SMALL);
	return 0.6 * ta + ta + 0.75 * ta + sa + 0.6 * ta;
}

static void draw_title(render_renderer *r, const render_snapshot *snap, render_image *img,
                       double *band_h)
{
	const text_font *f = r->font;
	double ta = text_ascent(f, FONT_TITLE), sa = text_ascent(f, FONT_SMALL);
	double pad = 0.6 * ta, h = title_height(r);
	cv_rect(img, 0, 0, img->width, h, BAND);
	const render_vehicle *v = &snap->vehicle;
	/* a coupled vehicle's loads move: its axle load is the static one */
	double axle = snap->loads.wheel_count ? 2.0 * snap->loads.wheels[0].load : 0.0;
	if (v->coupled && v->wheels > 0)
		axle = 2.0 * v->wheel[0].static_load;
	char line[512], slow[64] = "";
	if (r->def.slow_motion > 1.0)
		snprintf(slow, sizeof slow, "  " MIDDOT "  slow motion " TIMES "%g",
		         r->def.slow_motion);
	snprintf(line, sizeof line,
	         "Locomotive %s  " MIDDOT "  %.0f km/h  " MIDDOT "  %s, U = %.0f MPa  " MIDDOT
	         "  axle load %.0f kN  " MIDDOT "  t = %.3f s%s",
	         r->def.vehicle_label[0] ? r->def.vehicle_label : snap->loads.name,
	         rw_ms_to_kmh(snap->speed), r->def.season_label[0] ? r->def.season_label : "custom",
	         rw_pa_to_mpa(snap->beam.modulus), rw_n_to_kn(axle), snap->time, slow);
	text_draw(img, f, FONT_TITLE, pad, pad + ta, 0.0, line, WHITE);
	/* the model that produced the frames: the caller's words, else what
	 * the snapshot shows of it */
	const char *model = r->def.model_label[0] ? r->def.model_label
	                    : v->coupled ? "Coupled vehicle (masses and springs) on a rail on a "
	                                   "viscoelastic Winkler foundation"
	                                 : "Rail on a viscoelastic Winkler foundation";
	/* the exaggeration, on every frame, where the eye meets it */
	char badge[96];
	snprintf(badge, sizeof badge, "vertical deflection " TIMES "%g",
	         r->scales.scene.exaggeration);
	double bw = text_width(f, FONT_LABEL, badge), la = text_ascent(f, FONT_LABEL);
	double bx1 = img->width - pad, bx0 = bx1 - bw - 1.2 * la;
	/* the subtitle left of the badge: the method's words go first when a
	 * long model's sentence needs the room */
	int sub = FONT_SMALL;
	for (int pass = 0; pass < 3; pass++) {
		snprintf(line, sizeof line,
		         "%s%s " MIDDOT " c = %.0f kN" MIDDOT "s/m" SQ " " MIDDOT
		         " v/v_cr = %.3f " MIDDOT " track %s",
		         model, pass ? "" : ", moving-window finite elements",
		         rw_n_to_kn(snap->beam.damping), snap->metrics.speed_ratio,
		         r->def.track_label[0] ? r->def.track_label : "uniform");
		sub = pass == 2 ? FONT_TICK : FONT_SMALL;
		if (text_width(f, sub, line) < bx0 - 2.0 * pad)
			break;
	}
	text_draw(img, f, sub, pad, pad + ta + 0.75 * ta + sa, 0.0, line,
	          rgba_make(205, 212, 222, 255));
	double by0 = 0.5 * h - 0.95 * la, by1 = 0.5 * h + 0.95 * la;
	cv_rect(img, bx0, by0, bx1, by1, BADGE);
	text_draw(img, f, FONT_LABEL, 0.5 * (bx0 + bx1), 0.5 * h + 0.5 * la, 0.5, badge, INK);
	/* the vehicle's own, under it, when it differs */
	double ve = scene_vehicle_exaggeration(&r->scales.scene);
	if (v->coupled && ve != r->scales.scene.exaggeration) {
		snprintf(badge, sizeof badge, "bodies' and bogies' motion " TIMES "%g", ve);
		bw = text_width(f, FONT_LABEL, badge);
		bx0 = bx1 - bw - 1.2 * la;
		double y0 = h + 0.35 * la, y1 = y0 + 1.9 * la;
		cv_rect(img, bx0, y0, bx1, y1, VBADGE);
		text_draw(img, f, FONT_LABEL, 0.5 * (bx0 + bx1), y0 + 1.45 * la, 0.5, badge, INK);
	}
	*band_h = h;
}

/* Markers in the scene: the deepest point (below the rail, with its lag
 * behind its wheel) and the uplift wave ahead of the leading wheel. */
static void draw_markers(render_renderer *r, const render_snapshot *snap, render_image *img,
                         render_frame_info *info, double top_y, double bottom_y)
{
	const rw_metrics *m = &snap->metrics;
	const text_font *f = r->font;
	double H = img->height, la = text_ascent(f, FONT_LABEL);
	double z = SCENE_RAIL_Z + 0.075;
	char a[64], b[64], line[256];

	/* deepest point: a triangle pointing up at the rail foot */
	double xd = m->max_deflection_xi;
	double foot = scene_rail_top(&r->scales.scene, snap, xd) - SCENE_RAIL_H;
	double p[2], top[2];
	scene_project(&r->cam, xd, foot, z, p);
	scene_project(&r->cam, xd, scene_rail_top(&r->scales.scene, snap, xd), SCENE_RAIL_Z, top);
	info->deepest_px[0] = top[0];
	info->deepest_px[1] = top[1];
	info->lag_marker_x = p[0];
	double s = fmax(4.0, 0.011 * H);
	/* the outline's tip stops a pixel short of the rail, which stays visible */
	double gap = 1.0 + 0.9 * s;
	p[1] += gap;
	double tri[6] = {p[0], p[1] + 0.25 * s, p[0] + s, p[1] + 1.9 * s, p[0] - s, p[1] + 1.9 * s};
	double out[6] = {p[0],           p[1] - 0.9 * s, p[0] + 1.7 * s, p[1] + 2.35 * s,
	                 p[0] - 1.7 * s, p[1] + 2.35 * s};
	bool seen = p[0] >= 0.0 && p[0] < img->width && p[1] > top_y && p[1] < bottom_y;
	if (seen) {
		cv_polygon(img, out, 3, INK);
		cv_polygon(img, tri, 3, WHITE);
	}
	double ly = p[1] + 2.35 * s + 0.9 * la;
	fmt_mm(rw_m_to_mm(m->max_deflection), a, sizeof a);
	fmt_dist(m->lag, b, sizeof b);
	snprintf(line, sizeof line, "deepest %s mm, %s %s wheel %d", a, b,
	         m->lag >= 0.0 ? "behind" : "ahead of", m->lag_wheel + 1);
	if (seen && ly + 2.0 * la < bottom_y) {
		cv_line(img, p[0], p[1] + 2.35 * s, p[0], ly, fmax(1.0, 0.0018 * H), INK);
		label_box(img, f, FONT_LABEL, p[0], ly, line, DEEP_RED);
	}

	/* uplift ahead of the leading wheel: a triangle pointing down at the head */
	double xu = m->max_uplift_xi;
	scene_project(&r->cam, xu, scene_rail_top(&r->scales.scene, snap, xu), SCENE_RAIL_Z, p);
	info->uplift_marker_x = p[0];
	p[1] -= gap;
	if (m->max_uplift > 0.0 && p[0] >= 0.0 && p[0] < img->width && p[1] > top_y + 4.0 * la &&
	    p[1] < bottom_y) {
		double t2[6] = {p[0],           p[1] - 0.25 * s, p[0] + s,
		                p[1] - 1.9 * s, p[0] - s,        p[1] - 1.9 * s};
		double o2[6] = {p[0],           p[1] + 0.9 * s, p[0] + 1.7 * s, p[1] - 2.35 * s,
		                p[0] - 1.7 * s, p[1] - 2.35 * s};
		cv_polygon(img, o2, 3, INK);
		cv_polygon(img, t2, 3, WHITE);
		double uy = p[1] - 2.35 * s - 0.9 * la;
		cv_line(img, p[0], p[1] - 2.35 * s, p[0], uy, fmax(1.0, 0.0018 * H), INK);
		fmt_mm(rw_m_to_mm(m->max_uplift), a, sizeof a);
		snprintf(line, sizeof line, "uplift %s mm, %.2f m ahead of wheel 1", a, xu);
		double bh = text_ascent(f, FONT_LABEL) * (1.0 + 2.2 * 0.45);
		label_box(img, f, FONT_LABEL, p[0], uy - bh, line, UP_BLUE);
	}
	double lead[2];
	scene_project(&r->cam, 0.0, scene_rail_top(&r->scales.scene, snap, 0.0), SCENE_RAIL_Z,
	              lead);
	info->lead_x = lead[0];
}

/* A contact force's colour against its wheel's static load: blue when
 * unloaded, grey at the static load, red at twice it and beyond. */
static rgba force_colour(double ratio)
{
	static const double lo[3] = {40, 90, 200}, mid[3] = {150, 154, 160}, hi[3] = {210, 30, 30};
	double t = fmin(fmax(ratio, 0.0), 2.0);
	const double *a = t < 1.0 ? lo : mid, *b = t < 1.0 ? mid : hi;
	double u = t < 1.0 ? t : t - 1.0;
	return rgba_make((int)lround(a[0] + u * (b[0] - a[0])),
	                 (int)lround(a[1] + u * (b[1] - a[1])),
	                 (int)lround(a[2] + u * (b[2] - a[2])), 255);
}

/* A wheel is off the rail when it carries nothing or its contact opens. */
static bool wheel_lifted(const rw_wheel_state *w)
{
	return w->force <= 0.0 || w->compression < 0.0;
}

/* The coupled vehicle's marks in the scene: under each wheel its contact
 * force, an arrow into the rail as long as the force (the static load's
 * length marked) and coloured against the static load; a flash where a
 * wheel has left the rail. Also where the bodies were drawn. */
static void draw_vehicle_marks(render_renderer *r, const render_snapshot *snap, render_image *img,
                               render_frame_info *info, double top_y, double bottom_y)
{
	scene_pose pose;
	scene_vehicle_pose(&r->def, &r->scales.scene, snap, &pose);
	info->bodies = pose.bodies < RENDER_MAX_SECTIONS ? pose.bodies : RENDER_MAX_SECTIONS;
	for (int s = 0; s < info->bodies; s++) {
		double x = 0.5 * (pose.body_front_x[s] + pose.body_back_x[s]);
		double y =
		    0.5 * (pose.body_front_y[s] + pose.body_back_y[s]) + 0.5 * pose.body_height;
		scene_project(&r->cam, x, y, 1.58, info->body_px[s]);
	}
	const render_vehicle *v = &snap->vehicle;
	if (!v->coupled)
		return;
	const text_font *f = r->font;
	double H = img->height, la = text_ascent(f, FONT_LABEL);
	double unit = 0.04 * H; /* px of arrow for the static load */
	for (int j = 0; j < v->wheels; j++) {
		const rw_wheel_state *w = &v->wheel[j];
		double x = snap->loads.wheels[j].offset, p[2], foot[2];
		scene_project(&r->cam, x, scene_rail_top(&r->scales.scene, snap, x), SCENE_RAIL_Z,
		              p);
		scene_project(&r->cam, x, scene_rail_top(&r->scales.scene, snap, x) - SCENE_RAIL_H,
		              SCENE_RAIL_Z, foot);
		if (p[0] < 0.0 || p[0] >= img->width || p[1] < top_y || p[1] > bottom_y)
			continue;
		double ratio = w->static_load > 0.0 ? w->force / w->static_load : 0.0;
		bool lifted = wheel_lifted(w);
		info->lifted += lifted;
		double y0 = foot[1] + 0.5 * la, len = unit * fmin(fmax(ratio, 0.0), 3.0);
		double hw = fmax(2.0, 0.006 * H), head = fmin(len, 2.2 * hw);
		rgba c = force_colour(ratio);
		/* an arrow longer than the room left stops at the inset's edge,
		 * its force written beside it like every notable one's */
		len = fmin(len, bottom_y - y0 - 2.0);
		if (len > 0.5) {
			cv_rect(img, p[0] - 0.5 * hw, y0, p[0] + 0.5 * hw, y0 + len - head, c);
			double tri[6] = {p[0] - 1.1 * hw,
			                 y0 + len - head,
			                 p[0] + 1.1 * hw,
			                 y0 + len - head,
			                 p[0],
			                 y0 + len};
			cv_polygon(img, tri, 3, c);
			/* the static load's length, a tick across the arrow */
			if (unit < len)
				cv_rect(img, p[0] - 1.6 * hw, y0 + unit - 0.6, p[0] + 1.6 * hw,
				        y0 + unit + 0.6, INK);
		}
		if (ratio >= 1.5 || (ratio <= 0.5 && !lifted)) {
			char kn[32];
			snprintf(kn, sizeof kn, "%.0f kN", rw_n_to_kn(w->force));
			double ta = text_ascent(f, FONT_TICK), tw = text_width(f, FONT_TICK, kn);
			double tx = p[0] + 1.8 * hw, ty = y0 + fmax(len, 2.0 * ta) - 0.3 * ta;
			cv_rect(img, tx - 0.3 * ta, ty - 1.3 * ta, tx + tw + 0.3 * ta,
			        ty + 0.4 * ta, PAPER);
			text_draw(img, f, FONT_TICK, tx, ty, 0.0, kn, INK);
		}
		if (lifted) {
			/* a burst at the contact, on every frame the wheel is off: rays
			 * round the gap, the wheel and its flat left to be seen */
			double rad = 0.011 * H, lw = fmax(1.5, 0.0035 * H);
			cv_disc(img, p[0], p[1], 0.45 * rad, FLASH);
			for (int k = 0; k < 10; k++) {
				double a = M_PI * (k + 0.5) / 5.0, c0 = cos(a), s0 = sin(a);
				double r0 = 1.2 * rad, r1 = (k % 2 ? 2.4 : 3.2) * rad;
				cv_line(img, p[0] + r0 * c0, p[1] + r0 * s0, p[0] + r1 * c0,
				        p[1] + r1 * s0, 2.2 * lw, DEEP_RED);
				cv_line(img, p[0] + r0 * c0, p[1] + r0 * s0, p[0] + r1 * c0,
				        p[1] + r1 * s0, lw, FLASH);
			}
			/* its label under the rail, where its arrow would be */
			char line[64];
			snprintf(line, sizeof line, "wheel %d off the rail", j + 1);
			if (foot[1] + 3.6 * rad + 2.5 * la < bottom_y)
				label_box(img, f, FONT_LABEL, p[0], foot[1] + 3.6 * rad, line,
				          DEEP_RED);
		}
	}
}

/* The horizontal colour bar and the metrics under it, bottom right. */
static void draw_colorbar(render_renderer *r, const render_snapshot *snap, render_image *img,
                          double x0, double y0, double x1, double y1)
{
	const text_font *f = r->font;
	const frame_scales *sc = &r->scales;
	double la = text_ascent(f, FONT_LABEL), ta = text_ascent(f, FONT_TICK);
	cv_rect(img, x0, y0, x1, y1, PAPER);
	cv_frame(img, x0, y0, x1, y1, 1.0, rgba_make(150, 156, 166, 255));
	double pad = 0.9 * la;
	double bx0 = x0 + 1.6 * pad, bx1 = x1 - 1.6 * pad;
	double by0 = y0 + pad + 1.6 * la, by1 = by0 + 1.3 * la;
	text_draw(img, f, FONT_LABEL, x0 + pad, y0 + pad + la, 0.0,
	          "rail colour: deflection w, mm (+ down)", INK);
	for (int x = (int)floor(bx0); x < (int)ceil(bx1); x++) {
		double t = (x + 0.5 - bx0) / (bx1 - bx0), rgb[3];
		scene_colormap(t, rgb);
		cv_rect(img, fmax(x, bx0), by0, fmin(x + 1.0, bx1), by1,
		        rgba_make((int)lround(255 * rgb[0]), (int)lround(255 * rgb[1]),
		                  (int)lround(255 * rgb[2]), 255));
	}
	cv_frame(img, bx0, by0, bx1, by1, 1.0, INK_SOFT);
	double lo = rw_m_to_mm(sc->scene.w_lo), hi = rw_m_to_mm(sc->scene.w_hi), nlo, nhi, step;
	ticks_range(lo, hi, 5, &nlo, &nhi, &step);
	char buf[32];
	for (double v = nlo; v <= hi + 1e-9 * step; v += step) {
		if (v < lo - 1e-9 * step)
			continue;
		double x = bx0 + (v - lo) / (hi - lo) * (bx1 - bx0);
		cv_rect(img, x - 0.6, by1, x + 0.6, by1 + 0.5 * ta, INK);
		chart_format(v, step, buf, sizeof buf);
		text_draw(img, f, FONT_TICK, x, by1 + 0.6 * ta + ta, 0.5, buf, INK);
	}
	/* the metrics */
	const rw_metrics *m = &snap->metrics;
	char a[32], b[32], line[256];
	double y = by1 + 2.4 * ta + 1.5 * la;
	double step_y = 1.75 * text_ascent(f, FONT_SMALL);
	fmt_mm(rw_m_to_mm(m->max_deflection), a, sizeof a);
	fmt_dist(m->lag, b, sizeof b);
	snprintf(line, sizeof line, "deepest point  %s mm, %s %s wheel %d", a, b,
	         m->lag >= 0.0 ? "behind" : "ahead of", m->lag_wheel + 1);
	text_draw(img, f, FONT_SMALL, x0 + pad, y, 0.0, line, INK);
	fmt_mm(rw_m_to_mm(m->max_uplift), a, sizeof a);
	snprintf(line, sizeof line, "uplift ahead  %s mm at %.2f m", a, m->max_uplift_xi);
	text_draw(img, f, FONT_SMALL, x0 + pad, y + step_y, 0.0, line, INK);
	snprintf(line, sizeof line, "critical speed  %.0f km/h  (v/v_cr = %.3f)",
	         rw_ms_to_kmh(m->critical_speed), m->speed_ratio);
	text_draw(img, f, FONT_SMALL, x0 + pad, y + 2.0 * step_y, 0.0, line, INK);
	snprintf(line, sizeof line, "max moment  %.1f kN" MIDDOT "m,  rail seat load %.1f kN",
	         rw_n_to_kn(m->max_moment), rw_n_to_kn(m->max_seat_load));
	const render_vehicle *v = &snap->vehicle;
	if (v->coupled && v->wheels > 0) {
		/* the contact forces replace the moment: what the frame's arrows show */
		int jh = 0, jl = 0;
		for (int j = 1; j < v->wheels; j++) {
			jh = v->wheel[j].force > v->wheel[jh].force ? j : jh;
			jl = v->wheel[j].force < v->wheel[jl].force ? j : jl;
		}
		double st = v->wheel[jh].static_load;
		snprintf(line, sizeof line,
		         "contact force  %.0f kN (wheel %d, %.2f" TIMES
		         " static) .. %.0f kN (wheel %d)",
		         rw_n_to_kn(v->wheel[jh].force), jh + 1,
		         st > 0.0 ? v->wheel[jh].force / st : 0.0, rw_n_to_kn(v->wheel[jl].force),
		         jl + 1);
	}
	if (y + 3.0 * step_y < y1 - 0.3 * la)
		text_draw(img, f, FONT_SMALL, x0 + pad, y + 3.0 * step_y, 0.0, line, INK);
	if (v->coupled && y + 4.0 * step_y < y1 - 0.3 * la)
		text_draw(
		    img, f, FONT_SMALL, x0 + pad, y + 4.0 * step_y, 0.0,
		    "arrows: contact force, the tick at the static load; blue less, red twice",
		    INK_SOFT);
}

/* An inset's paper and frame, and its chart's style and plot area inside
 * it (room on the left for the tick labels and the y title, below for the
 * x ones, above for the title row). */
static chart inset_chart(const render_renderer *r, render_image *img, double x0, double y0,
                         double x1, double y1)
{
	const text_font *f = r->font;
	double la = text_ascent(f, FONT_LABEL), ta = text_ascent(f, FONT_TICK);
	cv_rect(img, x0, y0, x1, y1, PAPER);
	cv_frame(img, x0, y0, x1, y1, 1.0, rgba_make(150, 156, 166, 255));
	chart c;
	memset(&c, 0, sizeof c);
	c.font = f;
	c.tick_size = FONT_TICK;
	c.label_size = FONT_SMALL;
	c.lw = fmax(1.0, 0.0011 * img->height);
	c.axis = INK_SOFT;
	c.grid = rgba_make(220, 224, 230, 255);
	c.text = INK;
	c.x0 = x0 + 4.2 * la + 3.0 * ta;
	c.x1 = x1 - 1.0 * la;
	c.y0 = y0 + 2.4 * la;
	c.y1 = y1 - 2.2 * ta - 2.4 * la;
	return c;
}

/* The inset chart of w(xi): the FE field, the exact steady state on the
 * local uniform beam, the wheels, the deepest point and the uplift. */
static void draw_inset(render_renderer *r, const render_snapshot *snap, render_image *img,
                       double x0, double y0, double x1, double y1)
{
	const text_font *f = r->font;
	double la = text_ascent(f, FONT_LABEL);
	double H = img->height;
	chart c = inset_chart(r, img, x0, y0, x1, y1);
	double step, lo, hi;
	ticks_range(snap->from, snap->to, snap->vehicle.coupled ? 6 : 9, &lo, &hi, &step);
	c.xmin = snap->from;
	c.xmax = snap->to;
	c.xstep = step;
	c.ymin = r->scales.chart_lo;
	c.ymax = r->scales.chart_hi;
	c.ystep = r->scales.chart_step;
	c.y_down = true;
	chart_axes(img, &c, XI ", m  (from the leading wheel, + ahead)", "w, mm  (+ down)");
	text_draw(img, f, FONT_LABEL, x0 + 0.8 * la, y0 + 1.5 * la, 0.0,
	          snap->vehicle.coupled ? "w(" XI ")" : "w(" XI ") under the vehicle", INK);
	int n = snap->count;
	double dx = (snap->to - snap->from) / (n - 1);
	for (int i = 0; i < n; i++) {
		r->xi[i] = snap->from + i * dx;
		r->wmm[i] = rw_m_to_mm(snap->w[i]);
		r->wref_mm[i] = rw_m_to_mm(snap->w_ref[i]);
	}
	/* the wheels, as load arrows on the top edge */
	for (int i = 0; i < snap->loads.wheel_count; i++) {
		double px = chart_px(&c, snap->loads.wheels[i].offset), s = 0.45 * la;
		double t[6] = {px, c.y0 + 1.6 * s, px + s, c.y0 + 0.2 * s, px - s, c.y0 + 0.2 * s};
		cv_polygon(img, t, 3, INK_SOFT);
	}
	double lw = fmax(1.2, 0.0016 * H);
	if (snap->has_ref)
		chart_curve(img, &c, r->xi, r->wref_mm, n, 2.6 * lw, 4.0 * lw, EXACT_ORANGE,
		            r->scratch);
	chart_curve(img, &c, r->xi, r->wmm, n, lw, 0.0, FE_BLUE, r->scratch);
	const rw_metrics *m = &snap->metrics;
	chart_marker(img, chart_px(&c, m->max_deflection_xi),
	             chart_py(&c, rw_m_to_mm(m->max_deflection)), 0.38 * la, 0, DEEP_RED);
	if (m->max_uplift > 0.0)
		chart_marker(img, chart_px(&c, m->max_uplift_xi),
		             chart_py(&c, -rw_m_to_mm(m->max_uplift)), 0.38 * la, 0, UP_BLUE);
	/* the legend, on the title row (shorter when the inset shares its room) */
	bool narrow = snap->vehicle.coupled;
	const char *ref = !snap->has_ref ? "no steady state here"
	                  : narrow       ? "exact steady, static loads"
	                                 : "exact steady state, local beam";
	double lx = c.x1 - text_width(f, FONT_SMALL, ref) - 3.0 * la;
	double ly = y0 + 1.5 * la;
	double seg[4] = {lx, ly - 0.35 * la, lx + 2.2 * la, ly - 0.35 * la};
	cv_polyline(img, seg, 2, 2.6 * lw, 4.0 * lw, EXACT_ORANGE);
	text_draw(img, f, FONT_SMALL, lx + 2.6 * la, ly, 0.0, ref, INK);
	const char *fe = narrow ? "this run" : "finite elements, this run";
	lx -= text_width(f, FONT_SMALL, fe) + (narrow ? 4.0 : 5.5) * la;
	cv_line(img, lx, ly - 0.35 * la, lx + 2.2 * la, ly - 0.35 * la, lw, FE_BLUE);
	text_draw(img, f, FONT_SMALL, lx + 2.6 * la, ly, 0.0, fe, INK);
}

/* Seconds of simulated time the force history shows. */
#define FORCE_WINDOW_S 1.0
/* ... and at least this much, so the first frames have a readable axis. */
#define FORCE_MIN_WINDOW_S 0.05

/* The coupled vehicle's contact forces over the last second drawn: every
 * wheel thin, the leading wheel bold, the static load dashed. */
static void draw_force_inset(render_renderer *r, const render_snapshot *snap, render_image *img,
                             double x0, double y0, double x1, double y1)
{
	const text_font *f = r->font;
	const render_vehicle *v = &snap->vehicle;
	double la = text_ascent(f, FONT_LABEL);
	double H = img->height;
	chart c = inset_chart(r, img, x0, y0, x1, y1);
	/* the last second, or all of it while the run is younger */
	double now = snap->time, lo, hi, step, oldest = now;
	if (r->hist_count > 0)
		oldest = r->hist_t[(r->hist_next - r->hist_count + FORCE_HISTORY) % FORCE_HISTORY];
	double window = fmin(FORCE_WINDOW_S, fmax(now - oldest, FORCE_MIN_WINDOW_S));
	c.xmin = now - window;
	c.xmax = now;
	ticks_range(c.xmin, c.xmax, 4, &lo, &hi, &step);
	c.xstep = step;
	double st = v->wheels > 0 ? v->wheel[0].static_load : 1.0;
	ticks_range(0.0, rw_n_to_kn(fmax(2.5 * st, 1.05 * r->hist_max)), 4, &lo, &hi, &step);
	c.ymin = 0.0;
	c.ymax = hi;
	c.ystep = step;
	chart_axes(img, &c, "t, s", "F, kN");
	text_draw(img, f, FONT_LABEL, x0 + 0.8 * la, y0 + 1.5 * la, 0.0, "contact force F(t)", INK);
	double lw = fmax(1.2, 0.0016 * H);
	/* the static load of the leading wheel */
	double sy = chart_py(&c, rw_n_to_kn(st));
	double seg[4] = {c.x0, sy, c.x1, sy};
	cv_polyline(img, seg, 2, lw, 3.0 * lw, INK_SOFT);
	/* the frames of the window, oldest first */
	int n = 0, count = r->hist_count;
	for (int i = 0; i < count; i++) {
		int k = (r->hist_next - count + i + FORCE_HISTORY) % FORCE_HISTORY;
		if (r->hist_t[k] >= c.xmin - 1e-9)
			r->hx[n++] = r->hist_t[k];
	}
	int first = (r->hist_next - n + FORCE_HISTORY) % FORCE_HISTORY;
	int shown_wheels = v->wheels < 24 ? v->wheels : 24;
	for (int j = shown_wheels - 1; j >= 0; j--) {
		for (int i = 0; i < n; i++)
			r->hy[i] = rw_n_to_kn((double)r->hist_f[(first + i) % FORCE_HISTORY][j]);
		if (j == 0)
			chart_curve(img, &c, r->hx, r->hy, n, 1.6 * lw, 0.0, LEAD_RED, r->hscratch);
		else
			chart_curve(img, &c, r->hx, r->hy, n, 0.7 * lw, 0.0,
			            rgba_make(120, 128, 140, 170), r->hscratch);
	}
	/* the legend, in the plot's top left corner (the forces stay low there
	 * but for impacts, which it does not hide for long) */
	static const char *const names[3] = {"wheel 1", "other wheels", "static load"};
	double sa = text_ascent(f, FONT_SMALL), row = 1.6 * sa, wmax = 0.0;
	for (int i = 0; i < 3; i++)
		wmax = fmax(wmax, text_width(f, FONT_SMALL, names[i]));
	double bx = c.x0 + 0.6 * sa, by = c.y0 + 0.5 * sa;
	cv_rect(img, bx, by, bx + wmax + 4.2 * sa, by + 3.0 * row + 0.4 * sa, PAPER);
	for (int i = 0; i < 3; i++) {
		double ly = by + (i + 1) * row, lx = bx + 0.5 * sa;
		double sg[4] = {lx, ly - 0.35 * sa, lx + 2.6 * sa, ly - 0.35 * sa};
		if (i == 0)
			cv_polyline(img, sg, 2, 1.6 * lw, 0.0, LEAD_RED);
		else if (i == 1)
			cv_polyline(img, sg, 2, 0.7 * lw, 0.0, rgba_make(120, 128, 140, 255));
		else
			cv_polyline(img, sg, 2, lw, 3.0 * lw, INK_SOFT);
		text_draw(img, f, FONT_SMALL, lx + 3.2 * sa, ly, 0.0, names[i], INK);
	}
}

void overlay_draw(render_renderer *r, const render_snapshot *snap, render_image *img,
                  render_frame_info *info)
{
	double W = img->width, H = img->height;
	memset(info, 0, sizeof *info);
	info->exaggeration = r->scales.scene.exaggeration;
	info->px_per_m = r->cam.px_per_m;
	if (r->def.camera == RENDER_CAMERA_SIDE) {
		double p[2];
		scene_project(&r->cam, 0.0, SCENE_RAIL_H, SCENE_RAIL_Z, p);
		info->rail_rest_y = p[1];
	}
	double m = 0.012 * H;
	double py0 = 0.715 * H, py1 = H - m;
	double band = title_height(r);
	info->vehicle_exaggeration = scene_vehicle_exaggeration(&r->scales.scene);
	/* the arrows first: the markers' labels stay readable over them */
	draw_vehicle_marks(r, snap, img, info, band, py0);
	draw_markers(r, snap, img, info, band, py0);
	draw_title(r, snap, img, &band); /* over any label that reached it */
	if (snap->vehicle.coupled) {
		draw_inset(r, snap, img, m, py0, 0.355 * W, py1);
		draw_force_inset(r, snap, img, 0.355 * W + m, py0, 0.60 * W, py1);
	} else {
		draw_inset(r, snap, img, m, py0, 0.60 * W, py1);
	}
	draw_colorbar(r, snap, img, 0.60 * W + m, py0, W - m, py1);
}
