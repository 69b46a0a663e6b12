/* The Timoshenko rail (beam/timoshenko.c) and the Pasternak layer
 * (beam/pasternak.c) against what defines them: the element against the
 * exact cantilever and the exact clamped beam under a point load, whatever
 * its shear parameter (no locking); its mass against the rigid motions'
 * kinetic energy; the window's static field on a Winkler (and Pasternak)
 * foundation against the closed form by residues, converging at the
 * method's orders, and tending to the Euler-Bernoulli rail's as the shear
 * stiffness grows. */
#include "testutil.h"

#include "beam/structure.h"
#include "beam/window.h"
#include "numeric/band.h"

#include <complex.h>
#include <stdlib.h>

/* I is a float complex; J keeps every product in double. */
#define J ((double complex)I)

/* R65 as a Timoshenko rail on Winkler foundation k (N/m^2), with G_p. */
static rw_track timoshenko_track(double modulus, double pasternak, rw_rail_model model)
{
	rw_track_def d = rw_track_default_def();
	d.modulus = modulus;
	d.rail_model = model;
	d.pasternak = pasternak;
	rw_track t;
	assert_int_equal(rw_track_init(&t, &d), RW_OK);
	return t;
}

static double kga_of(const rw_track_def *d)
{
	double kga, rhoi;
	rw_track_timoshenko(d, &kga, &rhoi);
	return kga;
}

/* ------------------------------------------------------------ the element */

/* A cantilever of one element, clamped at its left node, a load P at its
 * tip: the exact Timoshenko tip deflection P h^3 / 3 EI + P h / kGA and
 * rotation P h^2 / 2 EI, for elements from 1e-3 to 1e3 times the shear
 * length sqrt(EI / kGA) (phi from 1e7 to 1e-5): the element neither locks
 * when slender nor stiffens when short. Within 1e-10 (rounding of a 2 x 2
 * solve of entries spanning phi). */
static void one_element_cantilever_is_exact_for_any_shear_parameter(void **state)
{
	(void)state;
	rw_track t = timoshenko_track(24e6, 0.0, RW_RAIL_TIMOSHENKO);
	const double ei = t.def.rail.ei, kga = kga_of(&t.def), r = sqrt(ei / kga), P = 1e5;
	for (double ratio = 1e-3; ratio <= 1e3; ratio *= 10.0) {
		const double h = ratio * r;
		double k[16], m[16];
		rw_timoshenko.matrices(&t.def, h, k, m);
		/* free node (w2, psi2): [k22 k23; k32 k33] q = [P; 0] */
		const double a = k[10], b = k[11], c = k[15], det = a * c - b * b;
		const double w = P * c / det, psi = -P * b / det;
		const double w_exact = P * h * h * h / (3.0 * ei) + P * h / kga;
		const double psi_exact = P * h * h / (2.0 * ei);
		print_message("h = %8.3g shear lengths: tip w off %.2e, psi off %.2e\n", ratio,
		              fabs(w / w_exact - 1.0), fabs(psi / psi_exact - 1.0));
		assert_close(w, w_exact, 1e-10 * w_exact);
		assert_close(psi, psi_exact, 1e-10 * psi_exact);
	}
}

/* The element's shapes solve the unloaded static equations: inside it the
 * shear strain gamma = w' - psi is constant and EI psi'' + kGA gamma = 0,
 * and they interpolate the nodal values; their stiffness is their energy,
 * the integral of EI psi'^2 + kGA gamma^2 (5-point Gauss, exact for these
 * degrees), to rounding. */
static void element_shapes_solve_the_static_equations_and_give_their_energy(void **state)
{
	(void)state;
	rw_track t = timoshenko_track(24e6, 0.0, RW_RAIL_TIMOSHENKO);
	const double ei = t.def.rail.ei, kga = kga_of(&t.def);
	static const double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
	                             0.5384693101056831, 0.9061798459386640};
	static const double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
	                             0.4786286704993665, 0.2369268850561891};
	for (double h = 0.02; h <= 2.0; h *= 10.0) {
		double k[16], m[16], e[16] = {0.0};
		rw_timoshenko.matrices(&t.def, h, k, m);
		for (int a = 0; a < 4; a++) {
			double q[4] = {0.0, 0.0, 0.0, 0.0}, at0[RW_EVAL_COUNT], at1[RW_EVAL_COUNT];
			q[a] = 1.0;
			rw_timoshenko.eval(&t.def, q, 0.0, h, at0);
			rw_timoshenko.eval(&t.def, q, 1.0, h, at1);
			/* interpolation: w and psi at the nodes are the degrees of freedom */
			assert_close(at0[RW_EVAL_W], a == 0, 1e-15);
			assert_close(at0[RW_EVAL_PSI], a == 1, 1e-12);
			assert_close(at1[RW_EVAL_W], a == 2, 1e-12);
			assert_close(at1[RW_EVAL_PSI], a == 3, 1e-12);
			const double gamma0 = at0[RW_EVAL_DW] - at0[RW_EVAL_PSI];
			for (double s = 0.0; s <= 1.0; s += 0.125) {
				double o[RW_EVAL_COUNT];
				rw_timoshenko.eval(&t.def, q, s, h, o);
				const double gamma = o[RW_EVAL_DW] - o[RW_EVAL_PSI];
				const double scale = fabs(gamma) + fabs(o[RW_EVAL_DW]) + 1.0 / h;
				assert_close(gamma, gamma0, 1e-12 * scale);
				assert_close(ei * o[RW_EVAL_D2PSI] + kga * gamma, 0.0,
				             1e-11 * (kga * scale));
			}
		}
		for (int g = 0; g < 5; g++) {
			const double s = 0.5 + 0.5 * gx[g], wq = 0.5 * h * gw[g];
			double dpsi[4], gamma[4];
			for (int a = 0; a < 4; a++) {
				double q[4] = {0.0, 0.0, 0.0, 0.0}, o[RW_EVAL_COUNT];
				q[a] = 1.0;
				rw_timoshenko.eval(&t.def, q, s, h, o);
				dpsi[a] = o[RW_EVAL_DPSI];
				gamma[a] = o[RW_EVAL_DW] - o[RW_EVAL_PSI];
			}
			for (int a = 0; a < 4; a++)
				for (int b = 0; b < 4; b++)
					e[4 * a + b] +=
					    wq * (ei * dpsi[a] * dpsi[b] + kga * gamma[a] * gamma[b]);
		}
		for (int i = 0; i < 16; i++)
			assert_close(k[i], e[i], 1e-9 * fabs(k[0]) * (1.0 + h * h));
	}
}

/* The consistent mass gives a rigid translation the kinetic energy of m h
 * and a rigid rotation about the centre (w = psi (x - h/2), psi = 1)
 * m h^3 / 12 + rho I h; rho I = m I / A. */
static void element_mass_carries_the_rails_mass_and_rotary_inertia(void **state)
{
	(void)state;
	rw_track t = timoshenko_track(24e6, 0.0, RW_RAIL_TIMOSHENKO);
	double kga, rhoi;
	rw_track_timoshenko(&t.def, &kga, &rhoi);
	assert_close(rhoi, t.def.rail.mass * (t.def.rail.ei / 2.1e11) / t.def.rail.area, 1e-15);
	const double mass = t.def.rail.mass;
	for (double h = 0.05; h <= 0.8; h *= 2.0) {
		double k[16], m[16];
		rw_timoshenko.matrices(&t.def, h, k, m);
		const double trans[4] = {1.0, 0.0, 1.0, 0.0}, rot[4] = {-0.5 * h, 1.0, 0.5 * h, 1.0};
		double et = 0.0, er = 0.0;
		for (int a = 0; a < 4; a++)
			for (int b = 0; b < 4; b++) {
				et += trans[a] * m[4 * a + b] * trans[b];
				er += rot[a] * m[4 * a + b] * rot[b];
				assert_close(m[4 * a + b], m[4 * b + a], 1e-15 * m[0]);
			}
		assert_close(et, mass * h, 1e-13 * mass * h);
		const double want = mass * h * h * h / 12.0 + rhoi * h;
		assert_close(er, want, 1e-12 * want);
		/* the rigid motions strain nothing */
		for (int a = 0; a < 4; a++) {
			double ft = 0.0, fr = 0.0;
			for (int b = 0; b < 4; b++) {
				ft += k[4 * a + b] * trans[b];
				fr += k[4 * a + b] * rot[b];
			}
			assert_close(ft, 0.0, 1e-9 * k[0]);
			assert_close(fr, 0.0, 1e-9 * k[0] * h);
		}
	}
}

/* The clamped-clamped Timoshenko beam [0, L] under P at a, in closed form
 * from its two redundants (left moment M0 and shear Q0, M' = Q,
 * psi' = -M / EI, w' - psi = Q / kGA, psi and w zero at both ends): w at
 * x <= a. */
static double clamped_w(double ei, double kga, double L, double a, double P, double x)
{
	const double b = L - a;
	/* psi(L) = 0: M0 L + Q0 L^2/2 = P b^2/2;
	 * w(L) = 0: -(M0 L^2/2 + Q0 L^3/6 - P b^3/6) / EI + (Q0 L - P b) / kGA = 0 */
	const double a11 = L, a12 = 0.5 * L * L, r1 = 0.5 * P * b * b;
	const double a21 = -0.5 * L * L / ei, a22 = -L * L * L / (6.0 * ei) + L / kga;
	const double r2 = -P * b * b * b / (6.0 * ei) + P * b / kga;
	const double det = a11 * a22 - a12 * a21;
	const double m0 = (r1 * a22 - a12 * r2) / det, q0 = (a11 * r2 - a21 * r1) / det;
	return -(m0 * x * x / 2.0 + q0 * x * x * x / 6.0) / ei + q0 * x / kga;
}

/* What a point load inside an element adds to the nodes' field (the
 * moment's cusp under a wheel) is the clamped element's exact solution:
 * against the closed form, at the load and between it and the left end,
 * for slender and short elements; and it tends to the Euler-Bernoulli
 * element's as kGA grows. */
static void point_load_inside_is_the_exact_clamped_beam(void **state)
{
	(void)state;
	rw_track t = timoshenko_track(24e6, 0.0, RW_RAIL_TIMOSHENKO);
	const double ei = t.def.rail.ei, kga = kga_of(&t.def), P = 1e5;
	for (double h = 0.05; h <= 3.2; h *= 4.0)
		for (double share = 0.2; share < 0.9; share += 0.3) {
			const double a = share * h;
			for (int i = 1; i < 8; i++) {
				const double x = 0.125 * i * h;
				double out[RW_EVAL_COUNT] = {0.0};
				rw_timoshenko.load_inside(&t.def, h, a, P, x, out);
				/* beyond the load, the mirror image's */
				const double want = x <= a ? clamped_w(ei, kga, h, a, P, x)
				                           : clamped_w(ei, kga, h, h - a, P, h - x);
				assert_close(out[RW_EVAL_W], want, 1e-9 * fabs(want));
			}
		}
	/* the shear stiffness 1e6 and 1e7 times the rail's: the difference from
	 * the Euler-Bernoulli element's solution is the shear's, falling as
	 * 1 / kGA (within 2 % of tenfold), and at 1e7 below 1e-4 of it */
	const double h = 0.1, a = 0.037;
	double diff[2] = {0.0, 0.0};
	for (int k = 0; k < 2; k++) {
		rw_track_def d = t.def;
		d.shear_modulus *= pow(10.0, 6 + k);
		for (int i = 1; i < 10; i++) {
			const double x = 0.1 * i * h;
			double ti[RW_EVAL_COUNT] = {0.0}, eb[RW_EVAL_COUNT] = {0.0};
			rw_timoshenko.load_inside(&d, h, a, P, x, ti);
			rw_euler_bernoulli.load_inside(&d, h, a, P, x, eb);
			diff[k] = fmax(diff[k], fabs(ti[RW_EVAL_W] / eb[RW_EVAL_W] - 1.0));
		}
	}
	print_message("kGA x 1e6: %.3e of the Euler-Bernoulli deflection, x 1e7: %.3e\n", diff[0],
	              diff[1]);
	assert_close(diff[0] / diff[1], 10.0, 0.2);
	assert_true(diff[1] < 1e-4);
}

/* --------------------------------------------------- on a foundation */

/* The static field of a point load P at 0 on the infinite rail on a
 * Winkler foundation k with a Pasternak layer G_p, by residues: the
 * transform's denominator cleared of its own, d2 z^2 + d1 z + d0 in
 * z = kappa^2 (Euler-Bernoulli: EI z^2 + G_p z + k, numerator 1;
 * Timoshenko: (EI kGA + G_p EI) z^2 + (G_p kGA + k EI) z + k kGA, numerator
 * EI z + kGA), its roots kappa in the upper half plane: w(x) = i P sum
 * n(kappa) e^(i kappa |x|) / D'(kappa), and the moment -EI psi' likewise
 * with the numerator EI kGA z (EI z on Euler-Bernoulli). */
typedef struct exact {
	double complex kappa[2];
	double d2, d1, n1, n0, m1; /* m1: the moment's numerator over z */
	double p1;                 /* the rotation's over i kappa: kGA (1 on Euler-Bernoulli) */
} exact;

static exact exact_of(const rw_track_def *d, bool timoshenko)
{
	const double ei = d->rail.ei, k = d->modulus, gp = d->pasternak;
	exact e;
	double d0;
	if (timoshenko) {
		const double kga = kga_of(d);
		e.d2 = ei * kga + gp * ei;
		e.d1 = gp * kga + k * ei;
		d0 = k * kga;
		e.n1 = ei;
		e.n0 = kga;
		e.m1 = ei * kga;
		e.p1 = kga;
	} else {
		e.d2 = ei;
		e.d1 = gp;
		d0 = k;
		e.n1 = 0.0;
		e.n0 = 1.0;
		e.m1 = ei;
		e.p1 = 1.0;
	}
	const double complex disc = csqrt((double complex)(e.d1 * e.d1 - 4.0 * e.d2 * d0));
	const double complex z[2] = {(-e.d1 + disc) / (2.0 * e.d2), (-e.d1 - disc) / (2.0 * e.d2)};
	for (int j = 0; j < 2; j++) {
		double complex kappa = csqrt(z[j]);
		e.kappa[j] = cimag(kappa) > 0.0 ? kappa : -kappa;
	}
	return e;
}

/* w, the moment and (for x >= 0) the rotation psi at x. */
static void exact_at(const exact *e, double P, double x, double *w, double *m, double *psi)
{
	double complex sw = 0.0, sm = 0.0, sp = 0.0;
	for (int j = 0; j < 2; j++) {
		const double complex kp = e->kappa[j], z = kp * kp;
		const double complex dd = 4.0 * e->d2 * kp * z + 2.0 * e->d1 * kp;
		const double complex ex = cexp(J * kp * fabs(x));
		sw += (e->n1 * z + e->n0) * ex / dd;
		sm += e->m1 * z * ex / dd;
		sp += J * kp * e->p1 * ex / dd;
	}
	*w = creal(J * P * sw);
	*m = creal(J * P * sm);
	*psi = creal(J * P * sp);
}

/* The window's static field of P at x on track, element h, reaching 30
 * characteristic lengths each side (its ends then leave the field at
 * rounding level), at x and at x + off. */
static void window_field(const rw_track *track, double h, double x, double P, double off,
                         rw_point *at, rw_point *away)
{
	const rw_beam b = rw_track_beam_at(track, x);
	const double L = rw_beam_char_length(&b);
	rw_window w;
	rw_window_reach r = {30.0 * L, 30.0 * L, L};
	assert_int_equal(rw_window_lay_out(&w, track, &r, 0.0, 0.0, h, 1e-4, x), RW_OK);
	assert_int_equal(rw_window_alloc(&w), RW_OK);
	assert_int_equal(rw_window_assemble(&w, true), RW_OK);
	rw_nodal f;
	rw_window_point_loads(&w, &x, &P, 1, &f);
	double *u = calloc((size_t)w.n + 2 * RW_BAND_PAD, sizeof *u);
	assert_non_null(u);
	for (int i = 0; i < f.count; i++)
		u[RW_BAND_PAD + f.idx[i]] += f.val[i];
	rw_twisted_solve(&w.tw, u + RW_BAND_PAD);
	rw_window_eval(&w, u + RW_BAND_PAD, &x, &P, 1, x, at);
	rw_window_eval(&w, u + RW_BAND_PAD, &x, &P, 1, x + off, away);
	free(u);
	rw_window_free(&w);
}

/* Against the closed form on 24 MPa, the load at a node: the error of w
 * under the load and 0.4 L away, of the moment under it and of the
 * section's rotation psi 0.4 L away (rw_point.rotation; not w', which the
 * shear strain makes differ from it by some 10 % there), from h = L/5 to
 * L/40. The element's shear strain is constant inside it, the exact one
 * varies with the foundation's load, so w converges as h^2 (the bending
 * as Hermite cubics', h^4, hidden behind it), the moment at a node and
 * the rotation likewise: observed orders within 0.3 of 2 over each
 * halving. */
static void static_field_converges_to_the_exact_timoshenko_rail_at_order_two(void **state)
{
	(void)state;
	rw_track t = timoshenko_track(24e6, 0.0, RW_RAIL_TIMOSHENKO);
	const rw_beam b = rw_track_beam_at(&t, 0.0);
	const double L = rw_beam_char_length(&b), P = WHEEL_LOAD;
	const exact ex = exact_of(&t.def, true);
	double w0, m0, wq, mq, p0_, pq_;
	exact_at(&ex, P, 0.0, &w0, &m0, &p0_);
	exact_at(&ex, P, 0.4 * L, &wq, &mq, &pq_);
	double err[4][4];
	for (int k = 0; k < 4; k++) {
		const double h = L / (5.0 * pow(2.0, k));
		rw_point p0, pq;
		window_field(&t, h, 0.0, P, 0.4 * L, &p0, &pq);
		err[k][0] = fabs(p0.w - w0) / w0;
		err[k][1] = fabs(pq.w - wq) / w0;
		err[k][2] = fabs(-t.def.rail.ei * p0.curvature - m0) / m0;
		err[k][3] = fabs(pq.rotation - pq_) / fabs(pq_);
		print_message("h = L/%-3.0f w0 off %.3e, w(0.4 L) off %.3e, M0 off %.3e, psi(0.4 L) "
		              "off %.3e (w' there %.3e of psi)\n",
		              L / h, err[k][0], err[k][1], err[k][2], err[k][3],
		              fabs(pq.dw - pq.rotation) / fabs(pq_));
		assert_true(fabs(pq.dw - pq.rotation) > 0.01 * fabs(pq_));
	}
	for (int q = 0; q < 4; q++)
		for (int k = 1; k < 4; k++) {
			const double order = log2(err[k - 1][q] / err[k][q]);
			print_message("quantity %d, h = L/%.0f: observed order %.2f\n", q,
			              5.0 * pow(2.0, k), order);
			assert_true(fabs(order - 2.0) <= 0.3);
		}
	/* and the finest is within (h/L)^2 of the peak */
	for (int q = 0; q < 4; q++)
		assert_true(err[3][q] <= pow(1.0 / 40.0, 2.0));
}

/* The shear stiffness 10, 100, 1000 times the rail's: the Timoshenko
 * rail's static field tends to the Euler-Bernoulli rail's on the same
 * mesh, the difference falling as 1 / kGA (the shear's share of the
 * deflection): within 15 % of a tenfold fall each time, and at 1000
 * times within 1e-4 of the peak. */
static void timoshenko_rail_tends_to_euler_bernoulli_as_the_shear_stiffens(void **state)
{
	(void)state;
	rw_track eb = timoshenko_track(24e6, 0.0, RW_RAIL_EULER_BERNOULLI);
	const double h = 0.05, P = WHEEL_LOAD;
	rw_point e0, eq;
	window_field(&eb, h, 0.0, P, 0.5, &e0, &eq);
	double prev = 0.0;
	for (int k = 0; k <= 3; k++) {
		rw_track t = timoshenko_track(24e6, 0.0, RW_RAIL_TIMOSHENKO);
		t.def.shear_modulus *= pow(10.0, k);
		assert_int_equal(rw_track_init(&t, &t.def), RW_OK);
		rw_point t0, tq;
		window_field(&t, h, 0.0, P, 0.5, &t0, &tq);
		const double diff = fmax(fabs(t0.w - e0.w), fabs(tq.w - eq.w)) / e0.w;
		const double mdiff = fabs(t0.curvature - e0.curvature) / fabs(e0.curvature);
		print_message("kGA x %-5.0f w differs by %.3e of the peak, M0 by %.3e\n", pow(10.0, k),
		              diff, mdiff);
		if (k > 0)
			assert_close(prev / diff, 10.0, 1.5);
		prev = diff;
		if (k == 3) {
			assert_true(diff < 1e-4);
			assert_true(mdiff < 1e-3);
		}
	}
}

/* A Pasternak layer over the Winkler layer, G_p = 20 MN (it stiffens the
 * static response on 24 MPa by a third), on Euler-Bernoulli and
 * Timoshenko rails:
 * against the closed form, at the orders of each rail (h^4 and h^2), the
 * layer's share of the stiffness seen (the field differs from the
 * Winkler layer's alone by more than a hundred times the finest error). */
static void pasternak_layer_converges_to_its_closed_form(void **state)
{
	(void)state;
	for (int timo = 0; timo < 2; timo++) {
		rw_track t = timoshenko_track(24e6, 20e6,
		                              timo ? RW_RAIL_TIMOSHENKO : RW_RAIL_EULER_BERNOULLI);
		rw_track plain = timoshenko_track(24e6, 0.0, t.def.rail_model);
		const rw_beam b = rw_track_beam_at(&t, 0.0);
		const double L = rw_beam_char_length(&b), P = WHEEL_LOAD;
		const exact ex = exact_of(&t.def, timo), ex0 = exact_of(&plain.def, timo);
		double w0, m0, w00, m00, psi;
		exact_at(&ex, P, 0.0, &w0, &m0, &psi);
		exact_at(&ex0, P, 0.0, &w00, &m00, &psi);
		double err[3];
		for (int k = 0; k < 3; k++) {
			const double h = L / (5.0 * pow(2.0, k));
			rw_point p0, pq;
			window_field(&t, h, 0.0, P, 0.4 * L, &p0, &pq);
			err[k] = fabs(p0.w - w0) / w0;
			print_message("%s, h = L/%-3.0f: w0 off %.3e (the layer changes it by %.3e)\n",
			              timo ? "Timoshenko" : "Euler-Bernoulli", L / h, err[k],
			              fabs(w0 - w00) / w0);
		}
		const double want = timo ? 2.0 : 4.0;
		for (int k = 1; k < 3; k++) {
			const double order = log2(err[k - 1] / err[k]);
			print_message("observed order %.2f\n", order);
			assert_true(fabs(order - want) <= 0.3);
		}
		assert_true(fabs(w0 - w00) / w0 > 100.0 * err[2]);
	}
}


/* A damping acting on w (the support's friction's share of the step
 * matrix) takes the pattern of w's shapes, not the mass matrix's, which
 * carries the rotary inertia: the integral of N_a N_b against 5-point
 * Gauss, and the Euler-Bernoulli mass over m as the shear stiffens (1e6
 * times the rail's: within 1e-5); and a Timoshenko rail on a support with
 * 1 kN/m of friction at 100 km/h steps as the Euler-Bernoulli one does
 * (solve/README.md's iterations: at most 8 a step over 0.1 s), w under
 * the load within their static difference (4 %). */
static void friction_damping_takes_the_pattern_of_w(void **state)
{
	(void)state;
	rw_track t = timoshenko_track(24e6, 0.0, RW_RAIL_TIMOSHENKO);
	static const double gx[5] = {-0.9061798459386640, -0.5384693101056831, 0.0,
	                             0.5384693101056831, 0.9061798459386640};
	static const double gw[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
	                             0.4786286704993665, 0.2369268850561891};
	const double h = 0.1;
	double g[16], want[16] = {0.0};
	rw_timoshenko.w_gram(&t.def, h, g);
	for (int q = 0; q < 5; q++) {
		double n[4];
		rw_timoshenko.shape(&t.def, 0.5 + 0.5 * gx[q], h, n);
		for (int a = 0; a < 16; a++)
			want[a] += 0.5 * h * gw[q] * n[a / 4] * n[a % 4];
	}
	for (int a = 0; a < 16; a++)
		assert_close(g[a], want[a], 1e-15 * h);
	rw_track_def stiff = t.def;
	stiff.shear_modulus *= 1e6;
	double k[16], m[16];
	rw_timoshenko.w_gram(&stiff, h, g);
	rw_euler_bernoulli.matrices(&stiff, h, k, m);
	for (int a = 0; a < 16; a++)
		assert_close(g[a], m[a] / stiff.rail.mass, 1e-5 * h);
	double wf[2];
	for (int rail = 0; rail < 2; rail++) {
		rw_track f = timoshenko_track(24e6, 0.0, rail ? RW_RAIL_TIMOSHENKO : RW_RAIL_EULER_BERNOULLI);
		f.def.support.friction = 1e3;
		assert_int_equal(rw_track_init(&f, &f.def), RW_OK);
		rw_loads l = single_wheel();
		rw_fe_def d = rw_fe_default_def();
		d.speed = 100.0 / 3.6;
		rw_fe *fe;
		assert_int_equal(rw_fe_create(&fe, &f, &l, &d), RW_OK);
		assert_int_equal(rw_fe_step(fe, (int)(0.1 / rw_fe_dt(fe))), RW_OK);
		rw_fe_stats st;
		rw_fe_stats_get(fe, &st);
		rw_point p;
		rw_fe_eval(fe, rw_fe_position(fe), &p);
		wf[rail] = p.w;
		print_message("%s with friction: %.2f iterations a step (most %d), w %.6e\n",
		              rail ? "Timoshenko" : "Euler-Bernoulli",
		              (double)st.support_iters / (double)st.support_steps, st.support_most, p.w);
		assert_true(st.support_most <= 8);
		rw_fe_destroy(fe);
	}
	assert_close(wf[1], wf[0], 0.04 * wf[0]);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(one_element_cantilever_is_exact_for_any_shear_parameter),
	    cmocka_unit_test(element_shapes_solve_the_static_equations_and_give_their_energy),
	    cmocka_unit_test(element_mass_carries_the_rails_mass_and_rotary_inertia),
	    cmocka_unit_test(point_load_inside_is_the_exact_clamped_beam),
	    cmocka_unit_test(static_field_converges_to_the_exact_timoshenko_rail_at_order_two),
	    cmocka_unit_test(timoshenko_rail_tends_to_euler_bernoulli_as_the_shear_stiffens),
	    cmocka_unit_test(pasternak_layer_converges_to_its_closed_form),
	    cmocka_unit_test(friction_damping_takes_the_pattern_of_w),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
