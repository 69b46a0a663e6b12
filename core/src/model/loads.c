/* Vehicles as lists of wheel loads on one rail, built from an axle formula
 * (sections x bogies x axles) or given directly. */
#include "railwave/railwave.h"

#include "model/check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int by_offset_desc(const void *pa, const void *pb)
{
	const rw_wheel *a = pa, *b = pb;
	return (a->offset < b->offset) - (a->offset > b->offset);
}

rw_status rw_loads_from_wheels(rw_loads *v, const char *name, const rw_wheel *wheels, int count)
{
	if (count <= 0)
		return RW_ERR_NO_WHEELS;
	if (count > RW_MAX_WHEELS)
		return RW_ERR_TOO_MANY;
	for (int i = 0; i < count; i++)
		if (!isfinite(wheels[i].offset) || !rw_nonnegative(wheels[i].load))
			return rw_range("wheel %d: offset %g m, load %g N: the offset must be "
			                "finite, the load zero or positive and finite",
			                i + 1, wheels[i].offset, wheels[i].load);
	memset(v, 0, sizeof *v);
	snprintf(v->name, sizeof v->name, "%s", name ? name : "");
	memcpy(v->wheels, wheels, (size_t)count * sizeof *wheels);
	v->wheel_count = count;
	qsort(v->wheels, (size_t)count, sizeof *wheels, by_offset_desc);
	double lead = v->wheels[0].offset;
	for (int i = 0; i < count; i++)
		v->wheels[i].offset -= lead;
	return RW_OK;
}

rw_status rw_formula_geometry_check(const rw_formula *f)
{
	if (rw_need_nonnegative(f->bogie_base, "bogie base, m") ||
	    rw_need_nonnegative(f->bogie_centres, "bogie centres, m") ||
	    rw_need_nonnegative(f->section_pitch, "section pitch, m"))
		return RW_ERR_RANGE;
	if (f->axles > 1 && !(f->bogie_base > 0.0))
		return rw_range("bogie base 0 m with %d axles a bogie: must be positive", f->axles);
	if (f->bogies > 1 && !(f->bogie_centres > f->bogie_base))
		return rw_range("bogie centres %g m: must exceed the bogie base %g m",
		                f->bogie_centres, f->bogie_base);
	const double length = (f->bogies - 1) * f->bogie_centres + f->bogie_base;
	if (f->sections > 1 && !(f->section_pitch > length))
		return rw_range("section pitch %g m: must exceed a section's wheelbase %g m",
		                f->section_pitch, length);
	return RW_OK;
}

rw_status rw_loads_from_formula(rw_loads *v, const char *name, const rw_formula *f)
{
	if (f->sections < 1 || f->bogies < 1 || f->axles < 1)
		return rw_range("formula %d sections x %d bogies x %d axles: each at least 1",
		                f->sections, f->bogies, f->axles);
	if (f->sections * f->bogies * f->axles > RW_MAX_WHEELS)
		return RW_ERR_TOO_MANY;
	if (rw_formula_geometry_check(f) || rw_need_positive(f->axle_load, "axle load, N"))
		return RW_ERR_RANGE;
	rw_wheel w[RW_MAX_WHEELS];
	int n = 0;
	double spacing = f->axles > 1 ? f->bogie_base / (f->axles - 1) : 0.0;
	for (int s = 0; s < f->sections; s++) {
		double cs = -s * f->section_pitch;
		for (int b = 0; b < f->bogies; b++) {
			double cb = cs + (0.5 * (f->bogies - 1) - b) * f->bogie_centres;
			for (int a = 0; a < f->axles; a++) {
				w[n].offset = cb + (0.5 * (f->axles - 1) - a) * spacing;
				w[n].load = 0.5 * f->axle_load;
				n++;
			}
		}
	}
	return rw_loads_from_wheels(v, name, w, n);
}

void rw_loads_set_axle_load(rw_loads *v, double axle_load)
{
	for (int i = 0; i < v->wheel_count; i++)
		v->wheels[i].load = 0.5 * axle_load;
}

double rw_loads_length(const rw_loads *v)
{
	return v->wheel_count > 0 ? -v->wheels[v->wheel_count - 1].offset : 0.0;
}
