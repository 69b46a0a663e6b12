/* The rail seat's layers and the Timoshenko rail: checks and the seat's
 * dynamic stiffness in complex arithmetic (internal). */
#ifndef RW_MODEL_LAYERS_H
#define RW_MODEL_LAYERS_H

#include "railwave/track.h"

#include <complex.h>

/* The seat's point dynamic stiffness at omega, rad/s (as
 * rw_layers_stiffness). */
double complex rw_layers_dynamic(const rw_layers *l, double omega);

/* RW_OK, or the refusal of the first layer out of range; largest_modulus
 * (N/m^2) is the most the track's static modulus reaches, which the pads
 * must exceed over the spacing. */
rw_status rw_layers_check(const rw_layers *l, double spacing, double largest_modulus);

/* The rail model, the Timoshenko rail's area, shear modulus and
 * coefficient, and the Pasternak layer. */
rw_status rw_rail_model_check(const rw_track_def *d);

#endif
