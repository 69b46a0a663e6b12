/* Fuzz target: a vehicle INI file (app/config/vehicle_ini.c), read as the
 * program reads --vehicle FILE. */
#include "fuzz.h"

#include "config/vehicle_ini.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	const char *path = fuzz_file("vehicle.ini", data, size);
	vehicle_desc v;
	char err[512], what[160];
	if (vehicle_load(path, &v, err, sizeof err) == CONFIG_OK)
		vehicle_masses_missing(&v, what, sizeof what);
	return 0;
}
