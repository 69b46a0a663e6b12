/* railwave app: tracks from preset or user INI files: [track], a varying
 * track's [segments], [joints] and [random], and the track's structure,
 * [rail], [pad], [sleeper], [ballast], [subgrade], [pasternak] and
 * [support] (config/track_structure.h). The file format is in
 * config/README.md; the keys are track_ini.c's and track_structure.c's
 * tables. What a file leaves out keeps the value of
 * rw_track_default_def().
 */
#ifndef RAILWAVE_APP_TRACK_INI_H
#define RAILWAVE_APP_TRACK_INI_H

#include "config/ini_read.h"
#include "config/track_structure.h"
#include "railwave/railwave.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct track_desc {
	rw_track_def def;
	char name[64];
	char description[160];
	char source[240];
	char season[16]; /* the season whose modulus the track uses, or "custom" */
	track_lines lines; /* where the file gave what later refusals name */
} track_desc;

/* Loads a preset (name, case-insensitive) or a file (see
 * assets_is_file_spec). On failure err holds the reason, without the spec. */
config_status track_load(const char *spec, track_desc *out, char *err, size_t cap);

/* The built-in default track (assets/tracks/default.ini). */
config_status track_load_default(track_desc *out, char *err, size_t cap);

/* Checks a modulus (Pa) against a season's range; on failure err says
 * which range. */
bool track_modulus_in_season(const rw_season *season, double modulus, char *err, size_t cap);

#endif
