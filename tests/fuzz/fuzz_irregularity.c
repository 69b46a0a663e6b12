/* Fuzz target: a measured irregularity profile (--irregularity FILE, the
 * CSV read in app/config/rail_profile.c), and the core's irregularities
 * built from it. */
#include "fuzz.h"

#include "config/irregularity.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	irregularity_opts o;
	irregularity_opts_init(&o);
	o.profile = fuzz_file("profile.csv", data, size);
	static diag d;
	diag_init(&d);
	rw_irregularity_def def;
	rail_profile profile;
	if (irregularity_build(&o, &def, &profile, &d) == EXIT_OK)
		irregularity_check_range(o.profile, &profile, 0.0, 10.0, &d);
	rail_profile_free(&profile);
	return 0;
}
