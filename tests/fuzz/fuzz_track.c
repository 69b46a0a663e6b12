/* Fuzz target: a track INI file (app/config/track_ini.c), read as the
 * program reads --track FILE, and the track built from it as every
 * command builds it. */
#include "fuzz.h"

#include "config/scenario.h"
#include "config/scenario_run.h"
#include "config/track_ini.h"

#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *path = fuzz_file("track.ini", data, size);
	static track_desc t;
	char err[512];
	if (track_load(path, &t, err, sizeof err) != CONFIG_OK)
		return 0;
	static scenario s;
	memset(&s, 0, sizeof s);
	s.track = t.def;
	snprintf(s.track_name, sizeof s.track_name, "%s", t.name);
	static rw_track track;
	static diag d;
	diag_init(&d);
	if (scenario_track_init(&s, &track, &d) == EXIT_OK) {
		rw_track_modulus_at(&track, 0.0);
		rw_track_damping_at(&track, 12.5);
		if (track.def.layers.enabled)
			rw_track_layers_at(&track, 7.5); /* the ballast scaled to k(x) */
	}
	return 0;
}
