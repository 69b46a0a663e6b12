/* Rail sections, season moduli and the uniform-beam formulas that follow from them. */
#include "railwave/railwave.h"

#include "model/check.h"

#include <math.h>
#include <stddef.h>
#include <strings.h>

/* R65: GOST 8161-75. UIC60: UIC 861-3 (I as in PHYSICS.md); the 60E1 profile
 * of EN 13674-1 differs slightly (3038.3 cm^4, W 375.5 foot, 333.6 head).
 * E = 2.1e11 Pa for both. Areas: R65 82.65 cm^2 (GOST 8161-75), UIC60
 * 76.9 cm^2 (PHYSICS.md section 3). */
static const rw_rail rails[] = {
    {"R65", 2.1e11 * 3540e-8, 64.72, 435e-6, 358e-6, 82.65e-4},
    {"UIC60", 2.1e11 * 3055e-8, 60.21, 377.4e-6, 335.5e-6, 76.9e-4},
};

/* Paper Table 1. The default is the lower end of each range: the softest
 * track of the season, which gives the largest deflection and moment. */
static const rw_season seasons[] = {
    {"summer", 24e6, 56e6, 24e6},
    {"winter", 92e6, 100e6, 92e6},
};

#define COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))

int rw_rail_preset_count(void) { return COUNT(rails); }

const rw_rail *rw_rail_preset(int i) { return i >= 0 && i < COUNT(rails) ? &rails[i] : NULL; }

const rw_rail *rw_rail_find(const char *name)
{
	for (int i = 0; i < COUNT(rails); i++)
		if (strcasecmp(name, rails[i].name) == 0)
			return &rails[i];
	return NULL;
}

int rw_season_count(void) { return COUNT(seasons); }

const rw_season *rw_season_preset(int i)
{
	return i >= 0 && i < COUNT(seasons) ? &seasons[i] : NULL;
}

const rw_season *rw_season_find(const char *name)
{
	for (int i = 0; i < COUNT(seasons); i++)
		if (strcasecmp(name, seasons[i].name) == 0)
			return &seasons[i];
	return NULL;
}

double rw_beam_char_length(const rw_beam *b) { return pow(4.0 * b->ei / b->modulus, 0.25); }

double rw_beam_critical_speed(const rw_beam *b)
{
	return pow(4.0 * b->modulus * b->ei / (b->mass * b->mass), 0.25);
}

double rw_beam_critical_damping(const rw_beam *b) { return 2.0 * sqrt(b->modulus * b->mass); }

rw_status rw_beam_check(const rw_beam *b)
{
	if (rw_need_positive(b->ei, "EI, N*m^2") || rw_need_positive(b->mass, "mass, kg/m") ||
	    rw_need_positive(b->modulus, "foundation modulus, N/m^2") ||
	    rw_need_nonnegative(b->damping, "damping, N*s/m^2"))
		return RW_ERR_RANGE;
	return RW_OK;
}
