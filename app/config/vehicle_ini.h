/* railwave app: vehicles from preset or user INI files.
 *
 * A vehicle file has a [vehicle] section (name, description, source) and
 * either a [formula] section, the description of rw_formula with units in
 * the key names:
 *   sections, bogies_per_section, axles_per_bogie, bogie_base_m,
 *   bogie_centres_m, section_pitch_m, axle_load_kN
 * or a [wheels] section with one line per wheel on this rail:
 *   wheel_m_kN = OFFSET : LOAD   (m from the leading wheel, negative
 *                                 behind; kN on this rail)
 *
 * A [formula] vehicle may also give its masses and springs, for the coupled
 * model (rw_vehicle_def; whole-vehicle values, both rails together):
 *   [body]       mass_t, pitch_inertia_tm2        one car body per section
 *   [bogie]      mass_t, pitch_inertia_tm2        each bogie frame
 *   [wheelset]   mass_t, radius_m                 unsprung mass per wheelset
 *                                                 (with the axle's share of
 *                                                 the motor)
 *   [primary]    stiffness_kN_per_mm, damping_kNs_per_m     per wheelset
 *   [secondary]  stiffness_kN_per_mm, damping_kNs_per_m, friction_kN
 *                                                 per bogie
 *   [contact]    hertz_GN_per_m1_5                default: Zhai's constant
 *                                                 for the wheel radius
 *   [motor]      mass_t, axle_share               a nose-suspended motor per
 *                                                 axle; [wheelset] and
 *                                                 [bogie] masses are then
 *                                                 without it
 * The coupled model needs the body and bogie masses (their pitch inertias
 * where they pitch: a body on more than one bogie, a bogie of more than
 * one axle), the wheelset mass and radius and both stiffnesses; damping and
 * friction default to 0. With masses, axle_load_kN may be left out (the
 * masses give it) and must otherwise agree with them within 1 %.
 */
#ifndef RAILWAVE_APP_VEHICLE_INI_H
#define RAILWAVE_APP_VEHICLE_INI_H

#include "config/ini_read.h"
#include "railwave/railwave.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct vehicle_desc {
	rw_loads loads;
	bool has_formula;
	rw_formula formula; /* SI, when has_formula */
	char description[160];
	char source[240];
	/* the coupled model's vehicle: complete (and checked) when has_masses */
	bool has_masses;
	rw_vehicle_def body_def;  /* SI; its formula is the one above */
	char masses_missing[160]; /* why not has_masses */
} vehicle_desc;

/* Loads a preset (name, case-insensitive) or a file (see
 * assets_is_file_spec). On failure err holds the reason, without the spec. */
config_status vehicle_load(const char *spec, vehicle_desc *out, char *err, size_t cap);

/* True when the vehicle lacks what the coupled model needs; what then says
 * which ("[body] mass_t is missing"), for `--model vehicle` to refuse it. */
bool vehicle_masses_missing(const vehicle_desc *v, char *what, size_t cap);

/* The units of the vehicle files and of `railwave presets`, converted here
 * only (railwave/units.h has no mass or spring units yet). */
/* t <-> kg, and so t m^2 <-> kg m^2 */
static inline double vehicle_t_to_kg(double t) { return t * 1e3; }
static inline double vehicle_kg_to_t(double kg) { return kg * 1e-3; }
static inline double vehicle_knpmm_to_npm(double kn_per_mm) { return kn_per_mm * 1e6; }
static inline double vehicle_npm_to_knpmm(double n_per_m) { return n_per_m * 1e-6; }
static inline double vehicle_knspm_to_nspm(double kns_per_m) { return kns_per_m * 1e3; }
static inline double vehicle_nspm_to_knspm(double ns_per_m) { return ns_per_m * 1e-3; }
static inline double vehicle_gn_to_n(double gn) { return gn * 1e9; }
static inline double vehicle_n_to_gn(double n) { return n * 1e-9; }

#endif
