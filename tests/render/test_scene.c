/* The scene on its own, without GL: the matrices against hand-computed
 * products, the side camera against the orthographic projection worked
 * out by hand, the rails' displayed height against w times the
 * exaggeration, and the vertex buffer's size against the largest scenes.
 * Linked against scene/ and the core only. */
#include "scene/mat.h"
#include "scene/scene.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Fails with both values printed when |a - b| > tol. */
#define assert_close(a, b, tol)                                                                    \
	do {                                                                                       \
		double a_ = (a), b_ = (b), t_ = (tol);                                             \
		if (!(fabs(a_ - b_) <= t_))                                                        \
			fail_msg("%s = %.12g, expected %s = %.12g within %.3g (off by %.3g)", #a,  \
			         a_, #b, b_, t_, fabs(a_ - b_));                                   \
	} while (0)

/* Matrix entries are sums of a few products of numbers of order 1..100:
 * a few ulps of the largest, far below anything a pixel would show. */
#define MAT_TOL 1e-12

#define WIDTH  640
#define HEIGHT 360

/* A 640 x 360 frame of one camera; nothing else in render_def matters to
 * the scene but the sections and the trackside camera's place. */
static render_def def_for(render_camera camera)
{
	render_def d;
	memset(&d, 0, sizeof d);
	d.width = WIDTH;
	d.height = HEIGHT;
	d.camera = camera;
	d.supersample = 2;
	return d;
}

/* A locomotive like the paper's C: two bogies of three axles. */
static rw_loads six_axles(void)
{
	rw_formula f = {1, 2, 3, 3.7, 9.0, 0.0, 230e3};
	rw_loads v;
	assert_int_equal(rw_loads_from_formula(&v, "C", &f), RW_OK);
	return v;
}

/* A snapshot with Zimmermann's static line under every wheel (L = 0.85 m,
 * 2 mm each), sampled like render_snapshot_take samples the FE field:
 * from the last wheel 7 m behind to 9 m ahead. */
static void fill_snapshot(render_snapshot *s, const rw_loads *v, double position)
{
	memset(s, 0, sizeof *s);
	s->loads = *v;
	s->position = position;
	s->speed = 200.0 / 3.6;
	s->from = -(rw_loads_length(v) + 7.0);
	s->to = 9.0;
	s->count = RENDER_SAMPLES;
	s->sleeper_spacing = 0.55;
	double dx = (s->to - s->from) / (s->count - 1);
	for (int i = 0; i < s->count; i++) {
		double x = s->from + i * dx, w = 0.0;
		for (int k = 0; k < v->wheel_count; k++) {
			double u = fabs(x - v->wheels[k].offset) / 0.85;
			w += 2e-3 * exp(-u) * (cos(u) + sin(u));
		}
		s->w[i] = w;
	}
}

static const scene_scales SCALES = {.exaggeration = 100.0, .w_lo = -0.5e-3, .w_hi = 4e-3};

/* ---------------------------------------------------------------- matrices */

/* A translation by (1, 2, 3) times a scaling by (2, 3, 4), and the other
 * way round: the products worked out by hand, and out may alias a. */
static void mat_mul_matches_hand_products_of_translation_and_scaling(void **state)
{
	(void)state;
	double t[16], s[16], ts[16], st[16];
	mat_identity(t);
	t[12] = 1.0, t[13] = 2.0, t[14] = 3.0;
	mat_identity(s);
	s[0] = 2.0, s[5] = 3.0, s[10] = 4.0;
	mat_mul(t, s, ts);
	mat_mul(s, t, st);
	/* T S p = S p + (1, 2, 3); S T p = S p + (2, 6, 12) */
	const double want_ts[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1};
	const double want_st[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 2, 6, 12, 1};
	for (int i = 0; i < 16; i++) {
		assert_close(ts[i], want_ts[i], MAT_TOL);
		assert_close(st[i], want_st[i], MAT_TOL);
	}
	mat_mul(t, s, t);
	for (int i = 0; i < 16; i++)
		assert_close(t[i], want_ts[i], MAT_TOL);
}

/* lookat: the eye goes to the origin, the target onto -z at its distance,
 * the rotation is orthonormal and the camera's x axis stays horizontal
 * (no roll), for each camera's own eye and target. */
static void lookat_maps_the_eye_to_the_origin_and_the_target_onto_minus_z(void **state)
{
	(void)state;
	const double eyes[][3] = {{12.0, 7.0, 15.0}, {-40.0, 4.2, 16.0}, {0.0, 0.0, 5.0}};
	const double ats[][3] = {{-12.0, -0.4, 0.0}, {-52.0, -0.6, 0.0}, {3.0, -1.0, 0.0}};
	for (int c = 0; c < 3; c++) {
		double m[16], p[4];
		mat_lookat(m, eyes[c], ats[c]);
		mat_apply(m, eyes[c][0], eyes[c][1], eyes[c][2], p);
		for (int i = 0; i < 3; i++)
			assert_close(p[i], 0.0, MAT_TOL * 100.0);
		assert_close(p[3], 1.0, 0.0);
		double d = sqrt(pow(ats[c][0] - eyes[c][0], 2) + pow(ats[c][1] - eyes[c][1], 2) +
		                pow(ats[c][2] - eyes[c][2], 2));
		mat_apply(m, ats[c][0], ats[c][1], ats[c][2], p);
		assert_close(p[0], 0.0, MAT_TOL * 100.0);
		assert_close(p[1], 0.0, MAT_TOL * 100.0);
		assert_close(p[2], -d, MAT_TOL * 100.0);
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++) {
				double dot = 0.0;
				for (int k = 0; k < 3; k++)
					dot += m[k * 4 + i] * m[k * 4 + j];
				assert_close(dot, i == j ? 1.0 : 0.0, MAT_TOL);
			}
		assert_close(m[1 * 4 + 0], 0.0, MAT_TOL); /* world y has no part in eye x */
	}
}

/* perspective: a point on the near plane goes to z = -1, on the far plane
 * to +1, and the top and right edges of the field of view to y, x = 1. */
static void perspective_maps_near_and_far_to_minus_and_plus_one(void **state)
{
	(void)state;
	const double fov = 52.0, aspect = 16.0 / 9.0, n = 0.5, f = 600.0;
	double m[16], p[4];
	mat_perspective(m, fov, aspect, n, f);
	double half = tan(0.5 * fov * M_PI / 180.0);
	const double depths[2] = {n, f}, want_z[2] = {-1.0, 1.0};
	for (int k = 0; k < 2; k++) {
		double z = depths[k];
		mat_apply(m, aspect * half * z, half * z, -z, p);
		assert_close(p[3], z, MAT_TOL * z);
		assert_close(p[0] / p[3], 1.0, MAT_TOL * 10.0);
		assert_close(p[1] / p[3], 1.0, MAT_TOL * 10.0);
		/* the depth of the far plane is a difference of numbers near f / n */
		assert_close(p[2] / p[3], want_z[k], MAT_TOL * f / n);
	}
}

/* ortho: the corners of the box go to the corners of the cube. */
static void ortho_maps_the_box_onto_the_unit_cube(void **state)
{
	(void)state;
	double m[16], p[4];
	const double l = -27.5, r = 9.0, b = -10.3, t = 13.4, n = 1.0, f = 100.0;
	mat_ortho(m, l, r, b, t, n, f);
	for (int i = 0; i < 8; i++) {
		double x = i & 1 ? r : l, y = i & 2 ? t : b, z = i & 4 ? -f : -n;
		mat_apply(m, x, y, z, p);
		assert_close(p[0], i & 1 ? 1.0 : -1.0, MAT_TOL * 10.0);
		assert_close(p[1], i & 2 ? 1.0 : -1.0, MAT_TOL * 10.0);
		assert_close(p[2], i & 4 ? 1.0 : -1.0, MAT_TOL * 10.0);
		assert_close(p[3], 1.0, 0.0);
	}
}

/* ------------------------------------------------------------- side camera */

/* By hand: the side view spans the samples across the width, so
 * ppm = W / (to - from), x_px = (xi - from) ppm; vertically the same scale
 * with the rail head at rest 55 % down the frame, y_px = 0.55 H +
 * (SCENE_RAIL_H - y) ppm. */
static void hand_side(const render_snapshot *s, double xi, double y, double out[2])
{
	double ppm = WIDTH / (s->to - s->from);
	out[0] = (xi - s->from) * ppm;
	out[1] = 0.55 * HEIGHT + (SCENE_RAIL_H - y) * ppm;
}

/* A projected pixel is a few operations on numbers below 10^3 px. */
#define PX_TOL 1e-9

/* The leading wheel's contact point and the rail top at samples and
 * between them land where the hand projection puts them; the deflection
 * moves the rail down the frame by exaggeration w ppm. */
static void side_camera_puts_the_lead_contact_and_rail_top_at_hand_computed_pixels(void **state)
{
	(void)state;
	static render_snapshot s;
	rw_loads v = six_axles();
	fill_snapshot(&s, &v, 123.4);
	render_def d = def_for(RENDER_CAMERA_SIDE);
	scene_camera cam;
	scene_camera_make(&cam, &d, &s);
	double ppm = WIDTH / (s.to - s.from);
	assert_close(cam.px_per_m, ppm, 1e-12 * ppm);

	/* the leading wheel's contact point: xi = 0 lies between two samples,
	 * where w is their linear interpolation */
	double dx = (s.to - s.from) / (s.count - 1);
	double u = -s.from / dx;
	int i0 = (int)floor(u);
	double w0 = (1.0 - (u - i0)) * s.w[i0] + (u - i0) * s.w[i0 + 1];
	double p[2], want[2];
	scene_project(&cam, 0.0, scene_rail_top(&SCALES, &s, 0.0), SCENE_RAIL_Z, p);
	hand_side(&s, 0.0, SCENE_RAIL_H - SCALES.exaggeration * w0, want);
	assert_close(p[0], want[0], PX_TOL);
	assert_close(p[1], want[1], PX_TOL);

	const int samples[] = {0, 17, 500, 700, 1023};
	for (size_t k = 0; k < sizeof samples / sizeof samples[0]; k++) {
		int i = samples[k];
		double xi = s.from + i * dx;
		double top = scene_rail_top(&SCALES, &s, xi);
		assert_close(top, SCENE_RAIL_H - SCALES.exaggeration * s.w[i], 1e-12);
		scene_project(&cam, xi, top, SCENE_RAIL_Z, p);
		hand_side(&s, xi, top, want);
		assert_close(p[0], want[0], PX_TOL);
		assert_close(p[1], want[1], PX_TOL);
		/* w > 0 is down: below the rest line by exaggeration w ppm */
		assert_close(p[1] - 0.55 * HEIGHT, SCALES.exaggeration * s.w[i] * ppm, PX_TOL);
	}
	/* halfway between two samples the rail is the mean of both */
	for (int i = 100; i < 1000; i += 111) {
		double xi = s.from + (i + 0.5) * dx;
		double top = scene_rail_top(&SCALES, &s, xi);
		double mean = 0.5 * (s.w[i] + s.w[i + 1]);
		assert_close(top, SCENE_RAIL_H - SCALES.exaggeration * mean, 1e-12);
	}
	/* the side camera does not depend on z: the near rail's head and a
	 * point behind the far rail share a pixel */
	double q[2];
	scene_project(&cam, -3.0, SCENE_RAIL_H, SCENE_RAIL_Z, p);
	scene_project(&cam, -3.0, SCENE_RAIL_H, -SCENE_RAIL_Z - 2.0, q);
	assert_close(p[0], q[0], PX_TOL);
	assert_close(p[1], q[1], PX_TOL);
	assert_close(p[1], 0.55 * HEIGHT, PX_TOL);
}

/* The follow camera keeps every wheel in the frame, in front of the eye,
 * and the trackside camera sees the vehicle's middle when it stands there. */
static void follow_and_trackside_cameras_keep_the_vehicle_in_the_frame(void **state)
{
	(void)state;
	static render_snapshot s;
	rw_loads v = six_axles();
	fill_snapshot(&s, &v, 500.0);
	render_def d = def_for(RENDER_CAMERA_FOLLOW);
	scene_camera cam;
	scene_camera_make(&cam, &d, &s);
	assert_true(cam.px_per_m == 0.0);
	for (int i = 0; i < v.wheel_count; i++) {
		double c[4], p[2];
		mat_apply(cam.mvp, v.wheels[i].offset, SCENE_RAIL_H, SCENE_RAIL_Z, c);
		assert_true(c[3] > 0.0);
		scene_project(&cam, v.wheels[i].offset, SCENE_RAIL_H, SCENE_RAIL_Z, p);
		assert_true(p[0] > 0.0 && p[0] < WIDTH && p[1] > 0.0 && p[1] < HEIGHT);
	}
	d = def_for(RENDER_CAMERA_PERSPECTIVE);
	double mid = -0.5 * rw_loads_length(&v);
	d.camera_x = s.position + mid;
	scene_camera_make(&cam, &d, &s);
	double p[2];
	scene_project(&cam, mid, SCENE_RAIL_H, SCENE_RAIL_Z, p);
	assert_true(p[0] > 0.0 && p[0] < WIDTH && p[1] > 0.0 && p[1] < HEIGHT);
}

/* ---------------------------------------------------------------- geometry */

/* The near rail's head top: the highest of the vertices at |z -
 * SCENE_RAIL_Z| <= half the head width, where nothing but the near rail
 * lies (the wheels' faces and treads are outside that band). At every
 * sample it is built on it stands at SCENE_RAIL_H - exaggeration w, to the
 * float precision of the vertex array. */
static void rail_head_top_is_drawn_exaggeration_times_w_down_at_the_samples(void **state)
{
	(void)state;
	static render_snapshot s;
	rw_loads v = six_axles();
	fill_snapshot(&s, &v, 77.0);
	render_def d = def_for(RENDER_CAMERA_SIDE);
	scene_mesh mesh = {NULL, scene_vertex_capacity(&d), 0, 0};
	mesh.v = malloc(mesh.cap * sizeof *mesh.v);
	assert_non_null(mesh.v);
	scene_build(&mesh, &d, &SCALES, &s);
	assert_true(mesh.count > 0 && mesh.count <= mesh.cap);

	static double top[RENDER_SAMPLES];
	for (int i = 0; i < s.count; i++)
		top[i] = -HUGE_VAL;
	double dx = (s.to - s.from) / (s.count - 1);
	for (size_t k = 0; k < mesh.count; k++) {
		double x = (double)mesh.v[k].p[0], y = (double)mesh.v[k].p[1],
		       z = (double)mesh.v[k].p[2];
		if (fabs(z - SCENE_RAIL_Z) > 0.5 * SCENE_HEAD_W + 1e-6)
			continue;
		int i = (int)lround((x - s.from) / dx);
		assert_true(i >= 0 && i < s.count);
		/* floats of numbers below 32 m: half an ulp is under 2 um */
		assert_close(x, s.from + i * dx, 2e-6);
		top[i] = fmax(top[i], y);
	}
	int built = 0;
	for (int i = 0; i < s.count; i++) {
		if (top[i] == -HUGE_VAL)
			continue;
		/* a float near 0.5 m: half an ulp is 3e-8 m */
		assert_close(top[i], SCENE_RAIL_H - SCALES.exaggeration * s.w[i], 1e-7);
		built++;
	}
	/* the whole span, both ends and at least every other sample */
	assert_true(top[0] > -HUGE_VAL && top[s.count - 1] > -HUGE_VAL);
	assert_true(built >= s.count / 2);
	/* near the leading wheel (w about 2 mm) the head is drawn 0.2 m low */
	int lead = (int)lround(-s.from / dx);
	double near_lead = top[lead] > -HUGE_VAL ? top[lead] : top[lead + 1];
	assert_true(near_lead > -HUGE_VAL);
	assert_true(near_lead < SCENE_RAIL_H - SCALES.exaggeration * 1e-3);
	free(mesh.v);
}

/* A coupled vehicle over a snapshot: sections x bogies x axles, every
 * wheel in contact by 0.1 mm under 115 kN, everything else at rest. */
static void couple(render_snapshot *s, int sections, int bogies, int axles)
{
	render_vehicle *v = &s->vehicle;
	v->coupled = true;
	v->sections = sections;
	v->bogies = bogies;
	v->axles = axles;
	v->wheels = s->loads.wheel_count;
	v->wheel_radius = SCENE_WHEEL_R;
	for (int j = 0; j < v->wheels; j++)
		v->wheel[j] =
		    (rw_wheel_state){.force = 115e3, .compression = 1e-4, .static_load = 115e3};
}

/* The vertex buffer is made once from scene_vertex_capacity; a scene that
 * needed more would lose its last vertices (the vehicle). The largest
 * scenes: 64 wheels as a formula (8 sections of 2 bogies of 4 axles) and
 * as 64 lone axles 3.5 m apart (64 bogies, a 228 m span) under one body
 * and under 64; every camera; sleepers at the densest spacing drawn; the
 * trackside camera 100 m beyond either end of the samples. Built into a
 * buffer four times larger, so the count is what the scene needs. */
static void vertex_count_stays_within_capacity_for_every_camera_and_64_wheels(void **state)
{
	(void)state;
	static render_snapshot s;
	rw_loads vehicles[2];
	rw_formula f = {8, 2, 4, 2.9, 9.0, 20.0, 230e3};
	assert_int_equal(rw_loads_from_formula(&vehicles[0], "8x2x4", &f), RW_OK);
	rw_wheel w[RW_MAX_WHEELS];
	for (int i = 0; i < RW_MAX_WHEELS; i++)
		w[i] = (rw_wheel){-3.5 * i, 115e3};
	assert_int_equal(rw_loads_from_wheels(&vehicles[1], "64x1", w, RW_MAX_WHEELS), RW_OK);
	render_def d0 = def_for(RENDER_CAMERA_SIDE);
	size_t cap = scene_vertex_capacity(&d0);
	scene_mesh mesh = {malloc(4 * cap * sizeof(scene_vertex)), 4 * cap, 0, 0};
	assert_non_null(mesh.v);
	size_t most = 0;
	for (int k = 0; k < 2; k++) {
		assert_int_equal(vehicles[k].wheel_count, RW_MAX_WHEELS);
		fill_snapshot(&s, &vehicles[k], 1000.0);
		s.sleeper_spacing = 0.0501;
		for (int c = 0; c < RENDER_CAMERA_COUNT; c++)
			for (int sections = 0; sections <= RW_MAX_WHEELS; sections += RW_MAX_WHEELS)
				for (int end = 0; end < 2; end++) {
					render_def d = def_for((render_camera)c);
					d.sections = sections;
					d.camera_x =
					    s.position + (end ? s.to + 100.0 : s.from - 100.0);
					assert_int_equal(scene_vertex_capacity(&d), cap);
					scene_build(&mesh, &d, &SCALES, &s);
					if (mesh.count > cap)
						fail_msg(
						    "camera %d, vehicle %d, sections %d: %zu > %zu",
						    c, k, sections, mesh.count, cap);
					assert_true(mesh.opaque <= mesh.count);
					assert_true(c != RENDER_CAMERA_SIDE ||
					            mesh.opaque == mesh.count);
					most = mesh.count > most ? mesh.count : most;
				}
	}
	/* the test reaches near the bound, so it would see it shrink */
	assert_true(most > cap / 2);
	/* the same 64 wheels as a coupled vehicle with a profile on every
	 * tyre: the profiled tyres, the flats' wedges and the springs */
	fill_snapshot(&s, &vehicles[0], 1000.0);
	s.sleeper_spacing = 0.0501;
	couple(&s, 8, 2, 4);
	for (int j = 0; j < RW_MAX_WHEELS; j++)
		s.vehicle.tyre[j][3] = -1e-4f;
	s.vehicle.has_wheel_irregularity = true;
	for (int c = 0; c < RENDER_CAMERA_COUNT; c++) {
		render_def d = def_for((render_camera)c);
		d.camera_x = s.position + s.to + 100.0;
		scene_build(&mesh, &d, &SCALES, &s);
		if (mesh.count > cap)
			fail_msg("coupled, camera %d: %zu > %zu", c, mesh.count, cap);
	}
	free(mesh.v);
}

/* The coupled vehicle stands on the displayed rail through its contacts:
 * a wheel's centre is a radius above the rail top (which carries the rail
 * irregularity r at the exaggeration E), plus E eta at the contact, less E
 * times the contact's compression added since the reference; a bogie
 * bounced by dz with its wheels where they were is drawn dz E_v lower,
 * E_v the vehicle's own exaggeration. */
static void coupled_wheels_and_bogies_stand_where_their_motion_puts_them(void **state)
{
	(void)state;
	static render_snapshot s;
	rw_loads v = six_axles();
	fill_snapshot(&s, &v, 77.0);
	couple(&s, 1, 2, 3);
	render_def d = def_for(RENDER_CAMERA_SIDE);
	scene_scales sc = SCALES;
	sc.vehicle_exaggeration = 3.0 * SCALES.exaggeration;
	scene_vehicle_reference(&sc, &s);
	scene_pose rest, now;
	scene_vehicle_pose(&d, &sc, &s, &rest);
	const double r0 = 2e-3, eta = -3e-4, ddelta = 5e-5, dz = 5e-4;
	for (int i = 0; i < s.count; i++)
		s.vehicle.r[i] = r0;
	s.vehicle.has_rail_irregularity = true;
	s.vehicle.wheel[0].wheel_irregularity = eta;
	s.vehicle.wheel[0].compression += ddelta;
	/* the wheels as the contacts place them: z_w = w + delta - r - eta */
	for (int j = 0; j < s.vehicle.wheels; j++)
		s.vehicle.wheel[j].wheel_z -= r0;
	s.vehicle.wheel[0].wheel_z += ddelta - eta;
	s.vehicle.bogie_z[1] += dz;
	scene_vehicle_pose(&d, &sc, &s, &now);
	double e = SCALES.exaggeration, x0 = v.wheels[0].offset;
	assert_close(scene_rail_top(&sc, &s, x0), SCENE_RAIL_H - e * scene_w_at(&s, x0) + e * r0,
	             1e-12);
	assert_close(now.wheel_y[0],
	             SCENE_RAIL_H - e * scene_w_at(&s, x0) + e * r0 + SCENE_WHEEL_R +
	                 e * (eta - ddelta),
	             1e-12);
	/* the rear bogie's wheels rise with the rail by e r0; the bogie itself,
	 * whose frame was not lifted, sinks by E_v dz at both its ends */
	assert_close(now.wheel_y[5] - rest.wheel_y[5], e * r0, 1e-12);
	assert_close(now.bogie_front[1] - rest.bogie_front[1], -3.0 * e * dz, 1e-12);
	assert_close(now.bogie_back[1] - rest.bogie_back[1], -3.0 * e * dz, 1e-12);
	/* the front bogie, and the body, whose own bounce did not change,
	 * stay where they were: the springs under them take it all */
	assert_close(now.bogie_front[0] - rest.bogie_front[0], 0.0, 1e-12);
	assert_close(now.body_back_y[0] - rest.body_back_y[0], 0.0, 1e-12);
	assert_close(now.body_front_y[0] - rest.body_front_y[0], 0.0, 1e-12);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(mat_mul_matches_hand_products_of_translation_and_scaling),
	    cmocka_unit_test(lookat_maps_the_eye_to_the_origin_and_the_target_onto_minus_z),
	    cmocka_unit_test(perspective_maps_near_and_far_to_minus_and_plus_one),
	    cmocka_unit_test(ortho_maps_the_box_onto_the_unit_cube),
	    cmocka_unit_test(
	        side_camera_puts_the_lead_contact_and_rail_top_at_hand_computed_pixels),
	    cmocka_unit_test(follow_and_trackside_cameras_keep_the_vehicle_in_the_frame),
	    cmocka_unit_test(rail_head_top_is_drawn_exaggeration_times_w_down_at_the_samples),
	    cmocka_unit_test(vertex_count_stays_within_capacity_for_every_camera_and_64_wheels),
	    cmocka_unit_test(coupled_wheels_and_bogies_stand_where_their_motion_puts_them),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
