/* railwave app: the irregularity options and the core's definition built
 * from them. */
#include "config/irregularity.h"

#include "cli/numbers.h"
#include "config/rail_profile.h"
#include "railwave/alloc.h"
#include "railwave/limits.h"
#include "railwave/units.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* The ranges, in the units typed. Out-of-round wheels measure tenths of a
 * millimetre, flats tens of millimetres, dipped joints a few mrad: the
 * bounds only keep out what no wheel or rail in service has. */
static const num_spec irr_harmonic_amplitude = {"mm", 0.0, 10.0, false};
static const num_spec irr_phase = {"degrees", -360.0, 360.0, false};
static const num_spec irr_flat_length = {"mm", 0.0, (RW_FLAT_LENGTH_MAX * NUM_MM_PER_M), true};
static const num_spec irr_rail_wavelength = {"m", 0.0, 1000.0, true};
static const num_spec irr_rail_amplitude = {"mm", 0.0, 50.0, false};
static const num_spec irr_joint_dip = {"mrad", 0.0, (RW_JOINT_DIP_MAX * NUM_MRAD_PER_RAD), true};

#define HARMONICS_FORM "K:AMP_MM[:PHASE_DEG]"

/* Degrees and milliradians are this module's alone: the conversions live
 * here rather than in railwave/units.h. */
static double degrees_to_rad(double deg) { return deg * (M_PI / 180.0); }
static double mrad_to_rad(double mrad) { return mrad * 1e-3; }

void irregularity_opts_init(irregularity_opts *o)
{
	memset(o, 0, sizeof *o);
	o->seed = 1;
}

/* A whole number written with digits only, at most hi. */
static bool whole_number(const char *text, unsigned long long hi, unsigned long long *out)
{
	if (text[0] < '0' || text[0] > '9')
		return false;
	char *end = NULL;
	errno = 0;
	unsigned long long v = strtoull(text, &end, 10);
	if (*end != '\0' || errno == ERANGE || v > hi)
		return false;
	*out = v;
	return true;
}

/* One "K:AMP_MM[:PHASE_DEG]" item, the index'th. */
static int harmonic_item(irregularity_opts *o, const char *text, int index, char *item, diag *d)
{
	char buf[256], *f[4];
	int n = text_split(item, ':', buf, sizeof buf, f, 4);
	if (n < 2 || n > 3)
		return diag_usage(d, "--wheel-harmonics '%s': item %d '%s': expected %s", text,
		                  index + 1, item, HARMONICS_FORM);
	unsigned long long k;
	char *ks = text_trim(f[0]);
	if (!whole_number(ks, RW_HARMONIC_ORDER_MAX, &k) || k < 1)
		return diag_usage(
		    d, "--wheel-harmonics '%s': K '%s': expected a whole number, 1 to %d", text, ks,
		    RW_HARMONIC_ORDER_MAX);
	for (int i = 0; i < index; i++)
		if (o->order[i] == (int)k)
			return diag_usage(d, "--wheel-harmonics '%s': K %llu given twice", text, k);
	o->order[index] = (int)k;
	int rc = opt_item_number(d, text_trim(f[1]), &irr_harmonic_amplitude,
	                         &o->amplitude_mm[index], "--wheel-harmonics '%s': AMP_MM", text);
	o->phase_deg[index] = 0.0;
	if (!rc && n == 3)
		rc = opt_item_number(d, text_trim(f[2]), &irr_phase, &o->phase_deg[index],
		                     "--wheel-harmonics '%s': PHASE_DEG", text);
	return rc;
}

/* --wheel-harmonics "K:AMP_MM[:PHASE_DEG],...": replaces any given before. */
static int wheel_harmonics(void *target, const opt_spec *s, const char *text, const opt_words *w,
                           diag *d)
{
	(void)s;
	(void)w;
	irregularity_opts *o = target;
	if (text[0] == '\0')
		return diag_usage(d, "--wheel-harmonics '': empty value (expected %s,...)",
		                  HARMONICS_FORM);
	char buf[1024], *items[RW_MAX_HARMONICS + 1];
	int n = text_split(text, ',', buf, sizeof buf, items, RW_MAX_HARMONICS + 1);
	if (n < 0 || n > RW_MAX_HARMONICS)
		return diag_usage(d, "--wheel-harmonics '%.40s...': at most %d harmonics", text,
		                  RW_MAX_HARMONICS);
	o->wheel_harmonics = text;
	o->harmonic_count = 0;
	for (int i = 0; i < n; i++) {
		int rc = harmonic_item(o, text, i, text_trim(items[i]), d);
		if (rc)
			return rc;
	}
	o->harmonic_count = n;
	return EXIT_OK;
}

/* --wheel-flat WHEEL:LENGTH_MM. The core carries one flat: a second one is
 * refused rather than silently replacing the first. */
static int wheel_flat(void *target, const opt_spec *s, const char *text, const opt_words *w,
                      diag *d)
{
	(void)s;
	(void)w;
	irregularity_opts *o = target;
	if (o->wheel_flat)
		return diag_usage(d, "--wheel-flat '%s': one flat only (already '%s')", text,
		                  o->wheel_flat);
	char buf[128], *f[3];
	int n = text_split(text, ':', buf, sizeof buf, f, 3);
	if (n != 2)
		return diag_usage(d, "--wheel-flat '%s': expected WHEEL:LENGTH_MM", text);
	unsigned long long wheel;
	char *ws = text_trim(f[0]);
	if (!whole_number(ws, RW_MAX_WHEELS, &wheel) || wheel < 1)
		return diag_usage(d,
		                  "--wheel-flat '%s': WHEEL '%s': expected a whole number, 1 to %d",
		                  text, ws, RW_MAX_WHEELS);
	int rc = opt_item_number(d, text_trim(f[1]), &irr_flat_length, &o->flat_length_mm,
	                         "--wheel-flat '%s': LENGTH_MM", text);
	if (rc)
		return rc;
	o->flat_wheel = (int)wheel;
	o->wheel_flat = text;
	return EXIT_OK;
}

/* --rail-harmonic WAVELENGTH_M:AMP_MM */
static int rail_harmonic(void *target, const opt_spec *s, const char *text, const opt_words *w,
                         diag *d)
{
	(void)s;
	(void)w;
	irregularity_opts *o = target;
	char buf[128], *f[3];
	int n = text_split(text, ':', buf, sizeof buf, f, 3);
	if (n != 2)
		return diag_usage(d, "--rail-harmonic '%s': expected WAVELENGTH_M:AMP_MM", text);
	int rc = opt_item_number(d, text_trim(f[0]), &irr_rail_wavelength, &o->rail_wavelength_m,
	                         "--rail-harmonic '%s': WAVELENGTH_M", text);
	if (!rc)
		rc = opt_item_number(d, text_trim(f[1]), &irr_rail_amplitude, &o->rail_amplitude_mm,
		                     "--rail-harmonic '%s': AMP_MM", text);
	if (!rc)
		o->rail_harmonic = text;
	return rc;
}

/* --track-class FRA1..FRA6 or 1..6 (RW_FRA_CLASS_MAX), in any case. */
static int track_class(void *target, const opt_spec *s, const char *text, const opt_words *w,
                       diag *d)
{
	(void)s;
	(void)w;
	irregularity_opts *o = target;
	const char *digits = strncasecmp(text, "FRA", 3) == 0 ? text + 3 : text;
	if (digits[0] >= '1' && digits[0] - '0' <= RW_FRA_CLASS_MAX && digits[1] == '\0') {
		o->track_class = digits[0] - '0';
		return EXIT_OK;
	}
	return diag_usage(d, "--track-class '%s': expected FRA1 to FRA%d (or 1 to %d)", text,
	                  RW_FRA_CLASS_MAX, RW_FRA_CLASS_MAX);
}

/* The rows' stores: target is the irregularity_opts. */
static int dip_store(void *t, const opt_spec *s, const char *arg, const opt_words *w, diag *d)
{
	(void)s;
	(void)w;
	irregularity_opts *o = t;
	int rc = opt_number("--joint-dip", arg, &irr_joint_dip, &o->joint_dip_mrad, d);
	if (!rc)
		o->joint_dip = arg;
	return rc;
}

static int seed_store(void *t, const opt_spec *s, const char *arg, const opt_words *w, diag *d)
{
	(void)s;
	(void)w;
	irregularity_opts *o = t;
	unsigned long long seed;
	if (!whole_number(arg, UINT64_MAX, &seed))
		return diag_usage(d, "--seed '%s': expected a whole number, 0 or more", arg);
	o->seed = (uint64_t)seed;
	o->seed_text = arg;
	return EXIT_OK;
}

/* In the order the help text lists them. */
const opt_spec IRREGULARITY_OPTIONS[] = {
    OPT_CUSTOM("wheel-harmonics", wheel_harmonics),
    OPT_CUSTOM("wheel-flat", wheel_flat),
    OPT_CUSTOM("rail-harmonic", rail_harmonic),
    OPT_CUSTOM("joint-dip", dip_store),
    OPT_CUSTOM("track-class", track_class),
    OPT_CUSTOM("seed", seed_store),
    OPT_TEXT("irregularity", irregularity_opts, profile, "a CSV file with the header x_m,z_mm"),
    OPT_END,
};

void irregularity_help(FILE *f)
{
	fprintf(f,
	        "Irregularities (the coupled vehicle model). Each is positive where it presses\n"
	        "wheel and rail together (a higher rail top, more wheel material); rail ones\n"
	        "are at track positions x (as --start and x_m), wheel ones at the distance the\n"
	        "wheel has rolled since t = 0:\n"
	        "  --wheel-harmonics \"K:AMP_MM[:PHASE_DEG],...\"\n"
	        "                         out-of-round wheels, on every wheel: harmonic K (1 to\n"
	        "                         %d) of the circumference, amplitude in mm, phase in\n"
	        "                         degrees (default 0)\n",
	        RW_HARMONIC_ORDER_MAX);
	fputs("  --wheel-flat WHEEL:LENGTH_MM\n"
	      "                         a flat on wheel WHEEL (1: leading), LENGTH^2/(16 R)\n"
	      "                         deep; it first meets the rail half a turn after t = 0\n"
	      "  --rail-harmonic WAVELENGTH_M:AMP_MM\n"
	      "                         a rail top of AMP cos(2 pi x / WAVELENGTH)\n"
	      "  --joint-dip MRAD       a V dip of half angle MRAD over 1 m either side of\n"
	      "                         every joint (needs --joints or a jointed track)\n",
	      f);
	fprintf(f,
	        "  --track-class FRA1..FRA%d\n"
	        "                         a random vertical profile of that FRA track class\n"
	        "                         (%d: the best), wavelengths %g to %g m\n",
	        RW_FRA_CLASS_MAX, RW_FRA_CLASS_MAX, RW_FRA_LAMBDA_MIN, RW_FRA_LAMBDA_MAX);
	fputs("  --seed N               draws the random profile (0 or more); default 1\n"
	      "  --irregularity FILE    a measured rail profile: CSV with the header x_m,z_mm,\n",
	      f);
	fprintf(f,
	        "                         rows sorted by x at most %g m apart; the run must stay\n"
	        "                         within it\n",
	        RW_PROFILE_GAP_MAX);
}

void irregularity_to_def(const irregularity_opts *o, rw_irregularity_def *def)
{
	*def = rw_irregularity_default_def();
	def->harmonic_count = o->harmonic_count;
	for (int i = 0; i < o->harmonic_count; i++)
		def->harmonics[i] = (rw_harmonic){o->order[i], rw_mm_to_m(o->amplitude_mm[i]),
		                                  degrees_to_rad(o->phase_deg[i])};
	if (o->wheel_flat) {
		def->flat_wheel = o->flat_wheel - 1; /* the core counts from 0 */
		def->flat_length = rw_mm_to_m(o->flat_length_mm);
	}
	if (o->rail_harmonic) {
		def->rail_wavelength = o->rail_wavelength_m;
		def->rail_amplitude = rw_mm_to_m(o->rail_amplitude_mm);
	}
	if (o->joint_dip)
		def->joint_dip = mrad_to_rad(o->joint_dip_mrad);
	def->track_class = o->track_class;
	def->seed = o->seed;
}

int irregularity_build(const irregularity_opts *o, rw_irregularity_def *def, rail_profile *profile,
                       diag *d)
{
	memset(profile, 0, sizeof *profile);
	*def = rw_irregularity_default_def();
	if (o->seed_text && !o->track_class)
		return diag_usage(d,
		                  "--seed '%s' without --track-class: the seed draws the random "
		                  "profile of a track class",
		                  o->seed_text);
	irregularity_to_def(o, def);
	if (o->profile) {
		char err[512];
		config_status st = rail_profile_read(o->profile, profile, err, sizeof err);
		if (st != CONFIG_OK)
			return diag_set(d, config_exit(st), "--irregularity '%s': %s", o->profile,
			                err);
		def->profile_count = profile->count;
		def->profile_x = profile->x;
		def->profile_z = profile->z;
	}
	/* what the options allow, the core accepts (the joints are checked
	 * with the track, irregularity_check_joints) */
	rw_irregularity *ir = NULL;
	rw_status st = rw_irregularity_create(&ir, def, NULL);
	rw_irregularity_destroy(ir);
	if (st != RW_OK) {
		rail_profile_free(profile);
		*def = rw_irregularity_default_def();
		return diag_set(d, st == RW_ERR_NOMEM ? EXIT_RUNTIME : EXIT_USAGE,
		                "irregularities: %s", rw_status_why(st));
	}
	return EXIT_OK;
}

int irregularity_check_vehicle(const irregularity_opts *o, int wheel_count, double radius, diag *d)
{
	if (!o->wheel_flat)
		return EXIT_OK;
	if (o->flat_wheel > wheel_count) {
		if (wheel_count == 1)
			return diag_usage(d,
			                  "--wheel-flat '%s': wheel %d of a vehicle with 1 wheel "
			                  "(expected 1)",
			                  o->wheel_flat, o->flat_wheel);
		return diag_usage(
		    d,
		    "--wheel-flat '%s': wheel %d of a vehicle with %d wheels (expected "
		    "1 to %d)",
		    o->wheel_flat, o->flat_wheel, wheel_count, wheel_count);
	}
	double turn_mm = rw_m_to_mm(2.0 * M_PI * radius);
	if (!(o->flat_length_mm < turn_mm))
		return diag_usage(d,
		                  "--wheel-flat '%s': %g mm is not shorter than the wheel's "
		                  "circumference, %.0f mm",
		                  o->wheel_flat, o->flat_length_mm, turn_mm);
	return EXIT_OK;
}

int irregularity_check_joints(const irregularity_opts *o, double joint_spacing, diag *d)
{
	if (!o->joint_dip)
		return EXIT_OK;
	if (!(joint_spacing > 0.0))
		return diag_usage(d,
		                  "--joint-dip '%s': the track has no joints (give --joints or a "
		                  "jointed track)",
		                  o->joint_dip);
	if (joint_spacing < 2.0)
		return diag_usage(d,
		                  "--joint-dip '%s': joints every %g m: the dips, 1 m either side, "
		                  "would overlap (expected joints at least 2 m apart)",
		                  o->joint_dip, joint_spacing);
	return EXIT_OK;
}

int irregularity_check_range(const char *file, const rail_profile *profile, double from, double to,
                             diag *d)
{
	if (!file || profile->count < 2)
		return EXIT_OK;
	double lo = profile->x[0], hi = profile->x[profile->count - 1];
	if (from < lo || to > hi)
		return diag_usage(
		    d,
		    "--irregularity '%s': the profile covers x = %g to %g m, the wheels "
		    "pass x = %g to %g m (expected a profile over the whole run)",
		    file, lo, hi, from, to);
	return EXIT_OK;
}
