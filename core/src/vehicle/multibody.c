/* The vehicle on one rail as masses on springs: its degrees of freedom and
 * matrices from the axle formula and the masses, its statics on rigid
 * track, and its natural modes. Half of every whole-vehicle value acts on
 * one rail. */
#include "model/check.h"
#include "vehicle/multibody.h"

#include "railwave/alloc.h"

#include "numeric/dense.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A spring of the model between the points whose elongation is e. */
static void add_spring(rw_vehicle *v, const int dof[3], const double coef[3], double k, double c,
                       double friction)
{
	rw_spring *s = &v->springs[v->spring_count++];
	for (int i = 0; i < 3; i++) {
		s->dof[i] = dof[i];
		s->coef[i] = coef[i];
	}
	s->k = k;
	s->c = c;
	s->friction = friction;
}

void rw_vehicle_assemble(const rw_vehicle *v, double *k, double *c)
{
	const int n = v->n;
	for (int s = 0; s < v->spring_count; s++) {
		const rw_spring *sp = &v->springs[s];
		for (int a = 0; a < 3; a++)
			for (int b = 0; b < 3; b++) {
				if (sp->dof[a] < 0 || sp->dof[b] < 0)
					continue;
				double cc = sp->coef[a] * sp->coef[b];
				k[sp->dof[a] * n + sp->dof[b]] += sp->k * cc;
				c[sp->dof[a] * n + sp->dof[b]] += sp->c * cc;
			}
	}
}

/* One degree of freedom of `kind` for part `index`, with its mass and weight. */
static int add_dof(rw_vehicle *v, rw_dof_kind kind, int index, double mass, bool bounce)
{
	int i = v->n++;
	v->dofs[i] = (rw_dof){kind, index};
	v->mass[i] = mass;
	v->gravity[i] = bounce ? mass * RW_GRAVITY : 0.0;
	return i;
}

/* Statics on rigid track: the wheelsets held at z = 0, the bodies and
 * bogies in equilibrium under their weight; a wheel's load is its
 * primary spring's force plus the wheelset's weight. */
static rw_status statics(rw_vehicle *v)
{
	const int n = v->n, nf = n - v->wheels; /* the wheelsets are last */
	double *a = rw_alloc_zero((size_t)nf * (size_t)nf, sizeof *a);
	double *z = rw_alloc_zero((size_t)n, sizeof *z);
	int *piv = rw_alloc_zero((size_t)(nf > 0 ? nf : 1), sizeof *piv);
	rw_status st = a && z && piv ? RW_OK : RW_ERR_NOMEM;
	if (st == RW_OK) {
		for (int i = 0; i < nf; i++) {
			for (int j = 0; j < nf; j++)
				a[i * nf + j] = v->k[i * n + j];
			z[i] = v->gravity[i];
		}
		if (!rw_dense_lu(nf, a, piv))
			st = rw_range("the suspension's stiffness matrix is singular to working "
			              "precision (a spring far softer than the others?)");
		else
			rw_dense_lu_solve(nf, a, piv, z);
	}
	if (st == RW_OK)
		for (int j = 0; j < v->wheels; j++) {
			/* the wheelset's row of K z is minus the springs' push on it */
			int w = v->wheel_dof[j];
			double push = 0.0;
			for (int i = 0; i < nf; i++)
				push -= v->k[w * n + i] * z[i];
			v->static_load[j] = push + v->gravity[w];
		}
	rw_free(a);
	rw_free(z);
	rw_free(piv);
	return st;
}

rw_status rw_vehicle_create(rw_vehicle **out, const rw_vehicle_def *def)
{
	*out = NULL;
	rw_status st = rw_vehicle_def_check(def);
	if (st != RW_OK)
		return st;
	rw_vehicle *v = rw_alloc_zero(1, sizeof *v);
	if (!v)
		return RW_ERR_NOMEM;
	v->def = *def;
	const rw_formula *f = &def->formula;
	v->sections = f->sections;
	v->bogies = f->sections * f->bogies;
	v->wheels = v->bogies * f->axles;
	v->wheel_radius = def->wheel_radius;
	v->hertz = def->hertz > 0.0 ? def->hertz : rw_hertz_constant(def->wheel_radius);
	const double spacing = f->axles > 1 ? f->bogie_base / (f->axles - 1) : 0.0;
	/* positions as rw_loads_from_formula lays them out, then relative to
	 * the leading wheel */
	const double lead =
	    0.5 * (f->bogies - 1) * f->bogie_centres + 0.5 * (f->axles - 1) * spacing;
	const double motor_axle = def->motor_axle_share * def->motor_mass;
	const double motor_frame = def->motor_mass - motor_axle;
	int body_z[8], body_p[8], bog_z[RW_MAX_BOGIES], bog_p[RW_MAX_BOGIES];
	double sec_x[8], bog_x[RW_MAX_BOGIES];
	for (int s = 0; s < f->sections; s++) {
		sec_x[s] = -s * f->section_pitch - lead;
		body_z[s] = add_dof(v, RW_DOF_BODY_BOUNCE, s, 0.5 * def->body_mass, true);
		body_p[s] = f->bogies > 1 ? add_dof(v, RW_DOF_BODY_PITCH, s,
		                                    0.5 * def->body_pitch_inertia, false)
		                          : -1;
	}
	for (int s = 0, g = 0; s < f->sections; s++)
		for (int b = 0; b < f->bogies; b++, g++) {
			bog_x[g] = sec_x[s] + (0.5 * (f->bogies - 1) - b) * f->bogie_centres;
			double m = def->bogie_mass + f->axles * motor_frame,
			       j = def->bogie_pitch_inertia;
			for (int a = 0; a < f->axles; a++) {
				double d = (0.5 * (f->axles - 1) - a) * spacing;
				j += motor_frame * d *
				     d; /* the frame-borne motors sit at the axles */
			}
			bog_z[g] = add_dof(v, RW_DOF_BOGIE_BOUNCE, g, 0.5 * m, true);
			bog_p[g] =
			    f->axles > 1 ? add_dof(v, RW_DOF_BOGIE_PITCH, g, 0.5 * j, false) : -1;
		}
	for (int g = 0, w = 0; g < v->bogies; g++)
		for (int a = 0; a < f->axles; a++, w++) {
			v->wheel_offset[w] = bog_x[g] + (0.5 * (f->axles - 1) - a) * spacing;
			v->wheel_dof[w] = add_dof(v, RW_DOF_WHEELSET, w,
			                          0.5 * (def->wheelset_mass + motor_axle), true);
		}
	/* secondary: body at the bogie centre over the bogie; primary: bogie at
	 * the axle over the wheelset */
	for (int g = 0; g < v->bogies; g++) {
		int s = g / f->bogies;
		int dof[3] = {body_z[s], body_p[s], bog_z[g]};
		double coef[3] = {1.0, bog_x[g] - sec_x[s], -1.0};
		add_spring(v, dof, coef, 0.5 * def->secondary_stiffness,
		           0.5 * def->secondary_damping, 0.5 * def->secondary_friction);
	}
	for (int w = 0; w < v->wheels; w++) {
		int g = w / f->axles;
		int dof[3] = {bog_z[g], bog_p[g], v->wheel_dof[w]};
		double coef[3] = {1.0, v->wheel_offset[w] - bog_x[g], -1.0};
		add_spring(v, dof, coef, 0.5 * def->primary_stiffness, 0.5 * def->primary_damping,
		           0.0);
	}
	const size_t nn = (size_t)v->n * (size_t)v->n;
	v->k = rw_alloc_zero(nn, sizeof *v->k);
	v->c = rw_alloc_zero(nn, sizeof *v->c);
	if (!v->k || !v->c) {
		rw_vehicle_destroy(v);
		return RW_ERR_NOMEM;
	}
	rw_vehicle_assemble(v, v->k, v->c);
	if ((st = statics(v)) != RW_OK) {
		rw_vehicle_destroy(v);
		return st;
	}
	*out = v;
	return RW_OK;
}

void rw_vehicle_destroy(rw_vehicle *v)
{
	if (!v)
		return;
	rw_free(v->k);
	rw_free(v->c);
	rw_free(v);
}

rw_status rw_vehicle_copy(rw_vehicle **out, const rw_vehicle *v)
{
	*out = NULL;
	rw_vehicle *c = rw_alloc_zero(1, sizeof *c);
	if (!c)
		return RW_ERR_NOMEM;
	*c = *v;
	const size_t nn = (size_t)v->n * (size_t)v->n;
	c->k = rw_alloc_array(nn, sizeof *c->k);
	c->c = rw_alloc_array(nn, sizeof *c->c);
	if (!c->k || !c->c) {
		rw_free(c->k);
		rw_free(c->c);
		rw_free(c);
		return RW_ERR_NOMEM;
	}
	memcpy(c->k, v->k, nn * sizeof *c->k);
	memcpy(c->c, v->c, nn * sizeof *c->c);
	*out = c;
	return RW_OK;
}

const rw_vehicle_def *rw_vehicle_get_def(const rw_vehicle *v) { return &v->def; }
int rw_vehicle_dof_count(const rw_vehicle *v) { return v->n; }
rw_dof rw_vehicle_dof(const rw_vehicle *v, int i) { return v->dofs[i]; }
int rw_vehicle_bogie_count(const rw_vehicle *v) { return v->bogies; }
int rw_vehicle_section_count(const rw_vehicle *v) { return v->sections; }

void rw_vehicle_static_loads(const rw_vehicle *v, rw_loads *out)
{
	rw_wheel w[RW_MAX_WHEELS];
	for (int j = 0; j < v->wheels; j++) {
		w[j].offset = v->wheel_offset[j];
		w[j].load = v->static_load[j];
	}
	rw_loads_from_wheels(out, v->def.name, w, v->wheels);
}

/* "body bounce", "bogie 2 pitch", "bogies bounce in phase", ...: the part
 * that holds most of the mode's kinetic energy. */
static void mode_name(const rw_vehicle *v, const double *phi, char *name, size_t cap)
{
	static const char *const group[] = {"body", "body", "bogie", "bogie", "wheelset"};
	static const char *const motion[] = {"bounce", "pitch", "bounce", "pitch", "bounce"};
	double e[5] = {0}, total = 0.0;
	for (int i = 0; i < v->n; i++) {
		double ei = v->mass[i] * phi[i] * phi[i];
		e[v->dofs[i].kind] += ei;
		total += ei;
	}
	int kind = 0;
	for (int k = 1; k < 5; k++)
		if (e[k] > e[kind])
			kind = k;
	/* within that kind: one part, or several in or out of phase */
	int count = 0, best = -1, sign = 0;
	bool mixed = false;
	double top = 0.0;
	for (int i = 0; i < v->n; i++) {
		if ((int)v->dofs[i].kind != kind)
			continue;
		double ei = v->mass[i] * phi[i] * phi[i];
		if (ei > 0.05 * e[kind]) {
			count++;
			int sg = phi[i] > 0.0 ? 1 : -1;
			if (sign && sg != sign)
				mixed = true;
			sign = sign ? sign : sg;
		}
		if (ei > top) {
			top = ei;
			best = v->dofs[i].index;
		}
	}
	int parts = kind <= RW_DOF_BODY_PITCH    ? v->sections
	            : kind <= RW_DOF_BOGIE_PITCH ? v->bogies
	                                         : v->wheels;
	if (parts == 1)
		snprintf(name, cap, "%s %s", group[kind], motion[kind]);
	else if (count <= 1 || top > 0.8 * e[kind])
		snprintf(name, cap, "%s %d %s", group[kind], best + 1, motion[kind]);
	else
		snprintf(name, cap, "%ss %s %s", group[kind], motion[kind],
		         mixed ? "out of phase" : "in phase");
	(void)total;
}

int rw_vehicle_modes(const rw_vehicle *v, rw_mode *out, int cap)
{
	const int n = v->n;
	const size_t nn = (size_t)n * (size_t)n;
	double *a = rw_alloc_zero(nn, sizeof *a), *vec = rw_alloc_zero(nn, sizeof *vec);
	double *w = rw_alloc_zero((size_t)n, sizeof *w),
	       *phi = rw_alloc_zero((size_t)n, sizeof *phi);
	if (!a || !vec || !w || !phi) {
		rw_free(a);
		rw_free(vec);
		rw_free(w);
		rw_free(phi);
		return 0;
	}
	/* K with the contact springs to rigid ground, linearised at the static
	 * loads, then M^-1/2 K M^-1/2 */
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			a[i * n + j] = v->k[i * n + j];
	for (int j = 0; j < v->wheels; j++) {
		int d = v->wheel_dof[j];
		a[d * n + d] += rw_hertz_linear_stiffness(v->hertz, v->static_load[j]);
	}
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			a[i * n + j] /= sqrt(v->mass[i] * v->mass[j]);
	rw_dense_eigen_sym(n, a, w, vec);
	for (int m = 0; m < n && m < cap; m++) {
		double omega = sqrt(fmax(w[m], 0.0));
		double mm = 0.0, cc = 0.0;
		for (int i = 0; i < n; i++)
			phi[i] = vec[i * n + m] / sqrt(v->mass[i]);
		for (int i = 0; i < n; i++) {
			mm += v->mass[i] * phi[i] * phi[i];
			for (int j = 0; j < n; j++)
				cc += phi[i] * v->c[i * n + j] * phi[j];
		}
		out[m].frequency = omega / (2.0 * M_PI);
		out[m].damping_ratio = omega > 0.0 ? cc / (2.0 * omega * mm) : 0.0;
		mode_name(v, phi, out[m].name, sizeof out[m].name);
	}
	rw_free(a);
	rw_free(vec);
	rw_free(w);
	rw_free(phi);
	return n;
}
