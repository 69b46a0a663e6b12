/* The irregularity options: the values they store and the definition they
 * build (in SI), every refusal's message and exit status, and the measured
 * profile's file read and refused with its line. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "config/irregularity.h"
#include "config/rail_profile.h"

#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "scratch.h"

static const opt_spec *row_of(const char *name)
{
	for (const opt_spec *p = IRREGULARITY_OPTIONS; p->name; p++)
		if (strcmp(p->name, name) == 0)
			return p;
	fail_msg("no option --%s", name);
	return NULL;
}

/* Gives one option to o, as the option loop does; its exit status. */
static int give(irregularity_opts *o, const char *name, const char *arg, diag *d)
{
	const opt_spec *row = row_of(name);
	assert_false(row->flag);
	const opt_words none = {0, NULL};
	return row->store(o, row, arg, &none, d);
}

/* What irregularity_build makes: the core's definition and the measured
 * profile it points into. */
typedef struct built {
	rw_irregularity_def def;
	rail_profile profile;
} built;

static int build(const irregularity_opts *o, built *b, diag *d)
{
	return irregularity_build(o, &b->def, &b->profile, d);
}

static void built_free(built *b) { rail_profile_free(&b->profile); }

/* The option is refused with exactly this message, as bad usage. */
static void refused(const char *name, const char *arg, const char *message)
{
	irregularity_opts o;
	irregularity_opts_init(&o);
	diag d;
	diag_init(&d);
	assert_int_equal(give(&o, name, arg, &d), EXIT_USAGE);
	assert_int_equal(d.code, EXIT_USAGE);
	assert_string_equal(d.msg, message);
}

/* o builds, or fails with exactly this message (exit status 2). */
static void build_refused(const irregularity_opts *o, const char *message)
{
	built def;
	diag d;
	diag_init(&d);
	assert_int_equal(build(o, &def, &d), EXIT_USAGE);
	assert_int_equal(d.code, EXIT_USAGE);
	assert_string_equal(d.msg, message);
	assert_null(def.profile.x);
	assert_int_equal(def.def.profile_count, 0);
}

#define assert_near(a, b) assert_true(fabs((a) - (b)) <= 1e-12 * fabs(b) + 1e-300)

static void options_store_their_values_and_build_them_in_si(void **state)
{
	(void)state;
	irregularity_opts o;
	irregularity_opts_init(&o);
	diag d;
	diag_init(&d);
	assert_int_equal(give(&o, "wheel-harmonics", "1:0.1, 3:0.05:30,7:0.02:-90", &d), 0);
	assert_int_equal(give(&o, "wheel-flat", "2:50", &d), 0);
	assert_int_equal(give(&o, "rail-harmonic", "3.5:0.8", &d), 0);
	assert_int_equal(give(&o, "joint-dip", "4", &d), 0);
	assert_int_equal(give(&o, "track-class", "fra3", &d), 0);
	assert_int_equal(give(&o, "seed", "42", &d), 0);
	const char *csv = file_with("p.csv", "x_m,z_mm\n0,0.5\n0.5,-1\n1.5,2\n");
	assert_int_equal(give(&o, "irregularity", csv, &d), 0);
	assert_int_equal(d.code, EXIT_OK);
	built def;
	assert_int_equal(build(&o, &def, &d), 0);
	const rw_irregularity_def *r = &def.def;
	assert_int_equal(r->harmonic_count, 3);
	const int order[3] = {1, 3, 7};
	const double amp[3] = {1e-4, 5e-5, 2e-5}, phase[3] = {0.0, M_PI / 6.0, -M_PI / 2.0};
	for (int i = 0; i < 3; i++) {
		assert_int_equal(r->harmonics[i].order, order[i]);
		assert_near(r->harmonics[i].amplitude, amp[i]);
		assert_near(r->harmonics[i].phase, phase[i]);
	}
	assert_int_equal(r->flat_wheel, 1); /* the second wheel, counted from 0 */
	assert_near(r->flat_length, 0.05);
	assert_near(r->rail_wavelength, 3.5);
	assert_near(r->rail_amplitude, 0.8e-3);
	assert_near(r->joint_dip, 4e-3);
	assert_int_equal(r->track_class, 3);
	assert_true(r->seed == 42);
	assert_int_equal(r->profile_count, 3);
	const double px[3] = {0.0, 0.5, 1.5}, pz[3] = {0.5e-3, -1e-3, 2e-3};
	for (int i = 0; i < 3; i++) {
		assert_near(r->profile_x[i], px[i]);
		assert_near(r->profile_z[i], pz[i]);
	}
	assert_ptr_equal(r->profile_x, def.profile.x);
	assert_true(rw_irregularity_any(r));
	/* the checks that need the vehicle, the track and the run pass here */
	assert_int_equal(irregularity_check_vehicle(&o, 8, 0.625, &d), 0);
	assert_int_equal(irregularity_check_joints(&o, 25.0, &d), 0);
	assert_int_equal(irregularity_check_range(o.profile, &def.profile, 0.0, 1.5, &d), 0);
	built_free(&def);
	assert_null(def.profile.x);
	/* the other spellings of a class, the largest seed */
	assert_int_equal(give(&o, "track-class", "FRA6", &d), 0);
	assert_int_equal(o.track_class, 6);
	assert_int_equal(give(&o, "track-class", "5", &d), 0);
	assert_int_equal(o.track_class, 5);
	assert_int_equal(give(&o, "seed", "18446744073709551615", &d), 0);
	assert_true(o.seed == UINT64_MAX);
	assert_int_equal(d.code, EXIT_OK);
	/* nothing given: no irregularity, the seed's default */
	irregularity_opts_init(&o);
	assert_int_equal(build(&o, &def, &d), 0);
	assert_false(rw_irregularity_any(&def.def));
	assert_true(def.def.seed == 1);
	assert_int_equal(def.def.flat_wheel, -1);
	built_free(&def);
}

static void bad_values_are_refused_with_the_option_and_what_is_allowed(void **state)
{
	(void)state;
	refused("wheel-harmonics", "0:0.1",
	        "--wheel-harmonics '0:0.1': K '0': expected a whole number, 1 to 50");
	refused("wheel-harmonics", "51:0.1",
	        "--wheel-harmonics '51:0.1': K '51': expected a whole number, 1 to 50");
	refused("wheel-harmonics", "1:0.1,+2:0.1",
	        "--wheel-harmonics '1:0.1,+2:0.1': K '+2': expected a whole number, 1 to 50");
	refused("wheel-harmonics", "1.5:0.1",
	        "--wheel-harmonics '1.5:0.1': K '1.5': expected a whole number, 1 to 50");
	refused("wheel-harmonics", "1:20",
	        "--wheel-harmonics '1:20': AMP_MM '20': out of range (expected mm, 0 to 10)");
	refused("wheel-harmonics", "1:x",
	        "--wheel-harmonics '1:x': AMP_MM 'x': not a number "
	        "(expected mm, 0 to 10)");
	refused("wheel-harmonics", "1:0.1:400",
	        "--wheel-harmonics '1:0.1:400': PHASE_DEG '400': out of range (expected degrees, "
	        "-360 to 360)");
	refused("wheel-harmonics", "1",
	        "--wheel-harmonics '1': item 1 '1': expected K:AMP_MM[:PHASE_DEG]");
	refused("wheel-harmonics", "1:0.1:0:5",
	        "--wheel-harmonics '1:0.1:0:5': item 1 '1:0.1:0:5': expected K:AMP_MM[:PHASE_DEG]");
	refused("wheel-harmonics", "1:0.1,",
	        "--wheel-harmonics '1:0.1,': item 2 '': expected K:AMP_MM[:PHASE_DEG]");
	refused("wheel-harmonics", "1:0.1,1:0.2",
	        "--wheel-harmonics '1:0.1,1:0.2': K 1 given twice");
	refused("wheel-harmonics", "",
	        "--wheel-harmonics '': empty value (expected K:AMP_MM[:PHASE_DEG],...)");
	refused("wheel-harmonics",
	        "1:0.1,2:0.1,3:0.1,4:0.1,5:0.1,6:0.1,7:0.1,8:0.1,9:0.1,10:0.1,11:0.1,12:0.1,"
	        "13:0.1,14:0.1,15:0.1,16:0.1,17:0.1",
	        "--wheel-harmonics '1:0.1,2:0.1,3:0.1,4:0.1,5:0.1,6:0.1,7:0....': at most 16 "
	        "harmonics");
	refused("wheel-flat", "0:50",
	        "--wheel-flat '0:50': WHEEL '0': expected a whole number, 1 to 64");
	refused("wheel-flat", "65:50",
	        "--wheel-flat '65:50': WHEEL '65': expected a whole number, 1 to 64");
	refused(
	    "wheel-flat", "1:0",
	    "--wheel-flat '1:0': LENGTH_MM '0': out of range (expected mm, greater than 0 up to "
	    "500)");
	refused("wheel-flat", "1:inf",
	        "--wheel-flat '1:inf': LENGTH_MM 'inf': not a finite number (expected mm, greater "
	        "than 0 up to 500)");
	refused("wheel-flat", "1", "--wheel-flat '1': expected WHEEL:LENGTH_MM");
	refused("wheel-flat", "1:50:3", "--wheel-flat '1:50:3': expected WHEEL:LENGTH_MM");
	refused("rail-harmonic", "0:1",
	        "--rail-harmonic '0:1': WAVELENGTH_M '0': out of range (expected m, greater than 0 "
	        "up to 1000)");
	refused("rail-harmonic", "3:x",
	        "--rail-harmonic '3:x': AMP_MM 'x': not a number (expected mm, 0 to 50)");
	refused("rail-harmonic", "3", "--rail-harmonic '3': expected WAVELENGTH_M:AMP_MM");
	refused("joint-dip", "0",
	        "--joint-dip '0': out of range (expected mrad, greater than 0 up to 50)");
	refused("joint-dip", "nan",
	        "--joint-dip 'nan': not a finite number (expected mrad, greater than 0 up to 50)");
	const char *classes[5] = {"FRA7", "0", "FRA", "fra12", "class1"};
	for (int i = 0; i < 5; i++) {
		char msg[128];
		snprintf(msg, sizeof msg, "--track-class '%s': expected FRA1 to FRA6 (or 1 to 6)",
		         classes[i]);
		refused("track-class", classes[i], msg);
	}
	const char *seeds[5] = {"-1", "1.5", "18446744073709551616", "", " 3"};
	for (int i = 0; i < 5; i++) {
		char msg[128];
		snprintf(msg, sizeof msg, "--seed '%s': expected a whole number, 0 or more",
		         seeds[i]);
		refused("seed", seeds[i], msg);
	}
	refused("irregularity", "",
	        "--irregularity '': empty value (expected a CSV file with the header x_m,z_mm)");
	/* one flat only */
	irregularity_opts o;
	irregularity_opts_init(&o);
	diag d;
	diag_init(&d);
	assert_int_equal(give(&o, "wheel-flat", "1:50", &d), 0);
	assert_int_equal(give(&o, "wheel-flat", "2:40", &d), EXIT_USAGE);
	assert_string_equal(d.msg, "--wheel-flat '2:40': one flat only (already '1:50')");
	/* a seed draws nothing without a class */
	irregularity_opts_init(&o);
	diag_init(&d);
	assert_int_equal(give(&o, "seed", "5", &d), 0);
	build_refused(&o, "--seed '5' without --track-class: the seed draws the random profile of "
	                  "a track class");
}

static void what_needs_the_vehicle_track_or_run_is_refused_then(void **state)
{
	(void)state;
	irregularity_opts o;
	irregularity_opts_init(&o);
	diag d;
	diag_init(&d);
	assert_int_equal(give(&o, "wheel-flat", "9:50", &d), 0);
	assert_int_equal(irregularity_check_vehicle(&o, 9, 0.625, &d), 0);
	assert_int_equal(irregularity_check_vehicle(&o, 8, 0.625, &d), EXIT_USAGE);
	assert_string_equal(d.msg,
	                    "--wheel-flat '9:50': wheel 9 of a vehicle with 8 wheels (expected 1 "
	                    "to 8)");
	diag_init(&d);
	assert_int_equal(irregularity_check_vehicle(&o, 1, 0.625, &d), EXIT_USAGE);
	assert_string_equal(d.msg,
	                    "--wheel-flat '9:50': wheel 9 of a vehicle with 1 wheel (expected 1)");
	irregularity_opts_init(&o);
	diag_init(&d);
	assert_int_equal(give(&o, "wheel-flat", "1:500", &d), 0);
	assert_int_equal(irregularity_check_vehicle(&o, 4, 0.05, &d), EXIT_USAGE);
	assert_string_equal(d.msg, "--wheel-flat '1:500': 500 mm is not shorter than the wheel's "
	                           "circumference, 314 mm");
	/* dips need joints */
	irregularity_opts_init(&o);
	diag_init(&d);
	assert_int_equal(irregularity_check_joints(&o, 0.0, &d), 0); /* no dip, no check */
	assert_int_equal(give(&o, "joint-dip", "5", &d), 0);
	assert_int_equal(irregularity_check_joints(&o, 0.0, &d), EXIT_USAGE);
	assert_string_equal(d.msg, "--joint-dip '5': the track has no joints (give --joints or a "
	                           "jointed track)");
	diag_init(&d);
	assert_int_equal(irregularity_check_joints(&o, 1.5, &d), EXIT_USAGE);
	assert_string_equal(d.msg, "--joint-dip '5': joints every 1.5 m: the dips, 1 m either "
	                           "side, would overlap (expected joints at least 2 m apart)");
	/* a run that leaves the measured profile */
	irregularity_opts_init(&o);
	diag_init(&d);
	const char *csv = file_with("range.csv", "x_m,z_mm\n0,0\n1,0\n2,0\n3,0\n");
	assert_int_equal(give(&o, "irregularity", csv, &d), 0);
	built def;
	assert_int_equal(build(&o, &def, &d), 0);
	assert_int_equal(irregularity_check_range(o.profile, &def.profile, 0.0, 3.0, &d), 0);
	assert_int_equal(irregularity_check_range(o.profile, &def.profile, -1.0, 2.0, &d),
	                 EXIT_USAGE);
	char msg[512];
	snprintf(msg, sizeof msg,
	         "--irregularity '%s': the profile covers x = 0 to 3 m, the wheels pass x = -1 to "
	         "2 m (expected a profile over the whole run)",
	         csv);
	assert_string_equal(d.msg, msg);
	built_free(&def);
}

/* The file is refused with exactly "--irregularity 'PATH': WHY". */
static void file_refused(const char *path, const char *why)
{
	irregularity_opts o;
	irregularity_opts_init(&o);
	diag d;
	diag_init(&d);
	assert_int_equal(give(&o, "irregularity", path, &d), 0);
	char msg[1024];
	snprintf(msg, sizeof msg, "--irregularity '%s': %s", path, why);
	build_refused(&o, msg);
}

static void profile_files_are_refused_with_the_line_and_the_reason(void **state)
{
	(void)state;
	static const struct {
		const char *text, *why;
	} bad[] = {
	    {"x,z\n0,0\n1,0\n", "line 1: expected the header 'x_m,z_mm', got 'x,z'"},
	    {"x_m,z_mm,w\n0,0\n1,0\n", "line 1: expected the header 'x_m,z_mm', got 'x_m,z_mm,w'"},
	    {"0,0\n1,0\n", "line 1: expected the header 'x_m,z_mm', got '0,0'"},
	    {"x_m,z_mm\n0,0\n1,0\n0.5,0\n",
	     "line 4: x_m 0.5 is not after 1 on line 3 (expected rows sorted by x, each further "
	     "along)"},
	    {"x_m,z_mm\n0,0\n0,1\n",
	     "line 3: x_m 0 is not after 0 on line 2 (expected rows sorted by x, each further "
	     "along)"},
	    {"x_m,z_mm\n0,0\n\n1.5,0\n",
	     "line 4: x_m 1.5 is 1.5 m after 0 on line 2 (expected at most 1 m between rows)"},
	    {"x_m,z_mm\n0,0\n1,nan\n",
	     "line 3: z_mm 'nan': not a finite number (expected mm, -1000 to 1000)"},
	    {"x_m,z_mm\ninf,0\n1,0\n",
	     "line 2: x_m 'inf': not a finite number (expected m, -1e+07 to 1e+07)"},
	    {"x_m,z_mm\n0,0\n1,2000\n",
	     "line 3: z_mm '2000': out of range (expected mm, -1000 to 1000)"},
	    {"x_m,z_mm\nabc,1\n", "line 2: x_m 'abc': not a number (expected m, -1e+07 to 1e+07)"},
	    {"x_m,z_mm\n0;0\n", "line 2: '0;0': expected X_M,Z_MM"},
	    {"x_m,z_mm\n0,1,2\n", "line 2: '0,1,2': expected X_M,Z_MM"},
	    {"x_m,z_mm\n0,\n", "line 2: z_mm '': not a number (expected mm, -1000 to 1000)"},
	    {"x_m,z_mm\n0,0\n", "1 row (a profile needs two or more)"},
	    {"x_m,z_mm\n", "0 rows (a profile needs two or more)"},
	    {"", "empty (expected the header 'x_m,z_mm' and rows)"},
	};
	for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
		char name[32];
		snprintf(name, sizeof name, "bad%zu.csv", i);
		file_refused(file_with(name, bad[i].text), bad[i].why);
	}
	/* a NUL byte */
	char path[128];
	snprintf(path, sizeof path, "%s/nul.csv", dir);
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fwrite("x_m,z_mm\n0,0\n1\0,0\n", 1, 18, f);
	assert_int_equal(fclose(f), 0);
	file_refused(path, "line 3: a NUL byte (expected text)");
	/* not a regular file, or none at all, or too large */
	file_refused(dir, "cannot read: a directory, not a file");
	file_refused("/dev/null", "cannot read: not a regular file");
	snprintf(path, sizeof path, "%s/fifo", dir);
	assert_int_equal(mkfifo(path, 0600), 0);
	alarm(20); /* opened without waiting for a writer, or the test dies here */
	file_refused(path, "cannot read: not a regular file");
	alarm(0);
	snprintf(path, sizeof path, "%s/missing.csv", dir);
	file_refused(path, "cannot open: No such file or directory");
	snprintf(path, sizeof path, "%s/large.csv", dir);
	int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0600);
	assert_true(fd >= 0);
	assert_int_equal(ftruncate(fd, RAIL_PROFILE_MAX_BYTES + 1), 0); /* sparse */
	assert_int_equal(close(fd), 0);
	file_refused(path, "cannot read: larger than 64 MiB, too large for a profile");
}

static void profile_files_may_have_blanks_crlf_and_a_byte_order_mark(void **state)
{
	(void)state;
	const char *csv = file_with(
	    "ok.csv", "\xEF\xBB\xBFx_m, z_mm\r\n-1.5, 0.25\r\n-0.5,-0.5\r\n\r\n0 ,1\r\n\n");
	irregularity_opts o;
	irregularity_opts_init(&o);
	diag d;
	diag_init(&d);
	assert_int_equal(give(&o, "irregularity", csv, &d), 0);
	built def;
	assert_int_equal(build(&o, &def, &d), 0);
	assert_int_equal(def.def.profile_count, 3);
	const double px[3] = {-1.5, -0.5, 0.0}, pz[3] = {0.25e-3, -0.5e-3, 1e-3};
	for (int i = 0; i < 3; i++) {
		assert_near(def.def.profile_x[i], px[i]);
		assert_near(def.def.profile_z[i], pz[i]);
	}
	/* and the core interpolates what was read */
	rw_irregularity *ir = NULL;
	assert_int_equal(rw_irregularity_create(&ir, &def.def, NULL), RW_OK);
	assert_near(rw_irregularity_rail(ir, -1.0), -0.125e-3);
	rw_irregularity_destroy(ir);
	built_free(&def);
}

static void help_says_the_sign_convention_and_the_units(void **state)
{
	(void)state;
	char *text = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&text, &len);
	assert_non_null(f);
	irregularity_help(f);
	assert_int_equal(fclose(f), 0);
	assert_non_null(strstr(text, "positive where it presses\nwheel and rail together"));
	assert_non_null(strstr(text, "track positions x"));
	assert_non_null(strstr(text, "rolled since t = 0"));
	for (const opt_spec *p = IRREGULARITY_OPTIONS; p->name; p++) {
		char name[40];
		snprintf(name, sizeof name, "  --%s ", p->name);
		assert_non_null(strstr(text, name));
	}
	const char *units[5] = {"AMP_MM", "PHASE_DEG", "LENGTH_MM", "WAVELENGTH_M", "MRAD"};
	for (int i = 0; i < 5; i++)
		assert_non_null(strstr(text, units[i]));
	for (char *line = text; *line;) {
		char *end = strchr(line, '\n');
		assert_non_null(end);
		assert_true(end - line <= 80);
		line = end + 1;
	}
	free(text);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(options_store_their_values_and_build_them_in_si),
	    cmocka_unit_test(bad_values_are_refused_with_the_option_and_what_is_allowed),
	    cmocka_unit_test(what_needs_the_vehicle_track_or_run_is_refused_then),
	    cmocka_unit_test(profile_files_are_refused_with_the_line_and_the_reason),
	    cmocka_unit_test(profile_files_may_have_blanks_crlf_and_a_byte_order_mark),
	    cmocka_unit_test(help_says_the_sign_convention_and_the_units),
	};
	return cmocka_run_group_tests_name("irregularity options", tests, make_dir, remove_dir);
}
