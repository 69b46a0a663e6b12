/* Fuzz target: a measured irregularity profile (--irregularity FILE, the
 * CSV read in app/config/irregularity.c), and the core's irregularities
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
	irregularity_def def;
	if (irregularity_build(&o, &def, &d) == EXIT_OK)
		irregularity_check_range(&o, &def, 0.0, 10.0, &d);
	irregularity_def_free(&def);
	return 0;
}
