/* The layered track the tests and the benchmark of the frequency domain
 * share (header only): R65 on pads 150 MN/m, 30 kN s/m; sleepers 135 kg a
 * rail seat; ballast 60 MN/m, 50 kN s/m; 0.55 m apart, PHYSICS.md section
 * 5's example (78 MPa static). */
#ifndef RW_TEST_LAYERED_H
#define RW_TEST_LAYERED_H

#include "railwave/railwave.h"

static inline rw_track_def layered_track_def(rw_sleepers where, rw_rail_model model)
{
	rw_track_def d = rw_track_default_def();
	d.rail_model = model;
	d.layers.enabled = true;
	d.layers.sleepers = where;
	d.layers.pad = (rw_layer){150e6, 30e3, 0.0};
	d.layers.sleeper_mass = 135.0;
	d.layers.ballast = (rw_layer){60e6, 50e3, 0.0};
	d.modulus = rw_layers_modulus(&d.layers, d.sleeper_spacing);
	return d;
}

#endif
