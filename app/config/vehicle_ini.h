/* railwave app: vehicles from preset or user INI files: a [vehicle], and
 * a [formula] (with the masses and springs of the coupled model in their
 * own sections) or a list of [wheels]. The file format, key by key, is in
 * config/README.md; the keys themselves are vehicle_ini.c's table.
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
