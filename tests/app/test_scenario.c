/* The scenario layer (app/config/scenario.h, scenario_run.h) from the
 * command lines a user types: the same options through run's, render's
 * and sweep's paths give the same solver, step for step; every refusal of
 * the scenario and of opening a run is bad input that names its option;
 * the option tables give each command what its help lists and no more;
 * and the explorer's irregularities are the command line's. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "commands/commands.h"
#include "commands/modes.h"
#include "commands/profile.h"
#include "commands/run.h"
#include "commands/sweep.h"
#include "commands/sweep_internal.h"
#include "config/scenario.h"
#include "config/scenario_file.h"
#include "config/scenario_run.h"
#if RAILWAVE_TEST_TUI
#include "tui/model.h"
#endif

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scratch.h"

#define MAX_WORDS 32

/* argv of a command line: its words after the subcommand's name. */
typedef struct words {
	int argc;
	char *argv[MAX_WORDS + 2];
} words;

static words words_of(const char *command, const char *const *w)
{
	words out = {1, {(char *)command}};
	for (int i = 0; w[i]; i++)
		out.argv[out.argc++] = (char *)w[i];
	out.argv[out.argc] = NULL;
	return out;
}

/* The scenario of `run WORDS`, built; its status, d filled on failure. */
static int run_scenario(const char *const *w, run_opts *o, scenario *s, diag *d)
{
	words a = words_of("run", w);
	bool help = false;
	diag_init(d);
	memset(s, 0, sizeof *s);
	int rc = run_parse(a.argc, a.argv, o, &help, d);
	return rc ? rc : scenario_build(&o->scn, s, d);
}

/* The run's solver over its span, opened; its status. */
static int run_open(const run_opts *o, const scenario *s, scenario_run *r, diag *d)
{
	const scenario_span span = {
	    .start = o->start,
	    .by_duration = o->has_duration,
	    .duration = o->duration,
	    .distance = o->has_distance ? o->distance : 100.0,
	    .within = o->has_snapshot ? o->snapshot_t : -1.0,
	};
	return scenario_run_open(s, &span, r, d);
}

/* The window of fe, node for node, is the window of ref. */
static void same_field(const rw_fe *fe, const rw_fe *ref)
{
	rw_fe_view a, b;
	rw_fe_view_get(fe, &a);
	rw_fe_view_get(ref, &b);
	assert_int_equal(a.nodes, b.nodes);
	assert_true(a.x0 == b.x0 && a.h == b.h);
	assert_memory_equal(a.dof, b.dof, sizeof a.dof[0] * 2 * (size_t)a.nodes);
	assert_true(rw_fe_time(fe) == rw_fe_time(ref));
}

/* The time-domain case sweep makes of the same options as run's: the
 * case's track (its foundation from the grid), its vehicle and its speed
 * give the solver run opens, and the two step alike, bit for bit. */
static void run_and_sweep_make_one_solver(const char *const *common, const char *const *sweep_only)
{
	run_opts ro;
	scenario rs;
	diag d;
	const char *rw[MAX_WORDS];
	int n = 0;
	for (int i = 0; common[i]; i++)
		rw[n++] = common[i];
	rw[n++] = "--duration";
	rw[n++] = "0.05";
	rw[n] = NULL;
	assert_int_equal(run_scenario(rw, &ro, &rs, &d), EXIT_OK);
	scenario_run run;
	assert_int_equal(run_open(&ro, &rs, &run, &d), EXIT_OK);

	const char *sw[MAX_WORDS];
	n = 0;
	for (int i = 0; common[i]; i++)
		sw[n++] = common[i];
	for (int i = 0; sweep_only[i]; i++)
		sw[n++] = sweep_only[i];
	sw[n] = NULL;
	words a = words_of("sweep", sw);
	sweep_opts so;
	sweep_result res;
	bool help = false;
	diag_init(&d);
	assert_int_equal(sweep_parse(a.argc, a.argv, &so, &help, &d), EXIT_OK);
	assert_int_equal(sweep_prepare(&so, &res, &d), EXIT_OK);
	const sweep_grid *g = res.grid;
	assert_int_equal(g->unit_count, 1);
	rw_track_def def;
	rw_track track;
	assert_int_equal(sweep_track(g, 0, g->cases[0].seed, &def, &track), RW_OK);
	const scenario_case one = {&g->vehicles[0], g->models[0], g->speeds[0], false, 0};
	rw_fe *fe = NULL;
	assert_int_equal(scenario_fe_create(g->base, &track, &one, 0.0, &fe), RW_OK);

	const rw_fe_def rd = scenario_fe_def(&rs, 0.0), sd = scenario_fe_def(g->base, 0.0);
	assert_memory_equal(&rd, &sd, sizeof rd);
	assert_true(rw_fe_dt(fe) == rw_fe_dt(run.fe) && rw_fe_element(fe) == rw_fe_element(run.fe));
	same_field(fe, run.fe);
	for (int i = 0; i < 5; i++) {
		assert_int_equal(rw_fe_step(fe, 20), RW_OK);
		assert_int_equal(rw_fe_step(run.fe, 20), RW_OK);
		same_field(fe, run.fe);
	}
	rw_fe_destroy(fe);
	scenario_run_close(&run);
	scenario_free(&rs);
	sweep_result_free(&res);
}

static void constant_loads_through_run_and_sweep_are_one_solver(void **state)
{
	(void)state;
	static const char *const common[] = {"--vehicle", "D",   "--season",  "winter",
	                                     "--speed",   "120", "--support", "tensionless",
	                                     "--damping", "45",  NULL};
	static const char *const sweep[] = {"--method", "fe", NULL};
	run_and_sweep_make_one_solver(common, sweep);
}

static void a_coupled_vehicle_through_run_and_sweep_is_one_solver(void **state)
{
	(void)state;
	static const char *const common[] = {"--model",
	                                     "vehicle",
	                                     "--vehicle",
	                                     "C",
	                                     "--season",
	                                     "summer",
	                                     "--speed",
	                                     "90",
	                                     "--wheel-harmonics",
	                                     "1:0.3,3:0.1:45",
	                                     "--wheel-flat",
	                                     "2:40",
	                                     "--track-class",
	                                     "FRA5",
	                                     "--contact",
	                                     "linear",
	                                     NULL};
	static const char *const sweep[] = {"--distance", "10", NULL};
	run_and_sweep_make_one_solver(common, sweep);
}

/* render opens its run as run does: the same scenario and span give the
 * same solver. */
static void render_opens_the_run_that_run_opens(void **state)
{
	(void)state;
	static const char *const w[] = {"--vehicle", "A",          "--joints", "25", "--start",
	                                "3",         "--duration", "0.2",      NULL};
	run_opts o;
	scenario s;
	diag d;
	assert_int_equal(run_scenario(w, &o, &s, &d), EXIT_OK);
	scenario_run a, b;
	assert_int_equal(run_open(&o, &s, &a, &d), EXIT_OK);
	const scenario_span span = {
	    .start = 3.0, .by_duration = true, .duration = 0.2, .within = -1};
	assert_int_equal(scenario_run_open(&s, &span, &b, &d), EXIT_OK);
	assert_string_equal(a.length, "--duration 0.2 s");
	assert_true(a.duration == b.duration);
	same_field(a.fe, b.fe);
	scenario_run_close(&a);
	scenario_run_close(&b);
	scenario_free(&s);
	/* a distance: the length the refusals name, from the speed */
	static const char *const w2[] = {"--speed", "80", "--distance", "40", NULL};
	assert_int_equal(run_scenario(w2, &o, &s, &d), EXIT_OK);
	assert_int_equal(run_open(&o, &s, &a, &d), EXIT_OK);
	assert_string_equal(a.length, "--distance 40 m at --speed 80 km/h");
	assert_true(fabs(a.duration - 40.0 / (80.0 / 3.6)) <= 1e-15 * a.duration);
	scenario_run_close(&a);
	scenario_free(&s);
}

/* A command line refused: bad input (exit 2), the message naming the
 * option the user gave. */
typedef struct refusal {
	const char *words[12];
	const char *names; /* in the message */
	bool at_open;      /* refused by scenario_run_open, not scenario_build */
} refusal;

static void every_refusal_names_its_option(void **state)
{
	(void)state;
	const char *profile = file_with("p.csv", "x_m,z_mm\n0,0.1\n1,0.2\n2,0\n");
	static const refusal cases[] = {
	    {{"--track", "nosuch.ini"}, "--track 'nosuch.ini'", false},
	    {{"--rail", "R99"}, "--rail 'R99'", false},
	    {{"--season", "summer", "--modulus", "200"},
	     "--modulus '200' with --season summer",
	     false},
	    {{"--vehicle", "Z"}, "--vehicle 'Z'", false},
	    {{"--loads", "0:100,-2:x"}, "--loads '0:100,-2:x': item 2", false},
	    {{"--loads", "0:100", "--vehicle", "A"}, "--loads '0:100' with --vehicle 'A'", false},
	    {{"--loads", "0:100", "--axle-load", "200"}, "--axle-load '200' with --loads", false},
	    {{"--modulus-profile", "0:24,0:30"}, "--modulus-profile '0:24,0:30'", false},
	    {{"--modulus-profile", "0:24", "--random-stiffness", "40:120:2:7"},
	     "--modulus-profile '0:24' with --random-stiffness",
	     false},
	    {{"--random-stiffness", "40:30:3:1"}, "--random-stiffness '40:30:3:1'", false},
	    {{"--random-stiffness", "40:60:3:x"}, "--random-stiffness '40:60:3:x': SEED", false},
	    {{"--support-k0", "5"}, "--support-k0 5 with --support linear", false},
	    {{"--support", "hardening", "--support-k0", "5"},
	     "--support hardening without --support-w0",
	     false},
	    {{"--support", "hardening", "--support-k0", "900", "--support-w0", "1"},
	     "--support-k0 900",
	     false},
	    {{"--wheel-flat", "1:40"}, "--wheel-flat without --model vehicle", false},
	    {{"--contact", "linear"}, "--contact without --model vehicle", false},
	    {{"--model", "vehicle", "--loads", "0:100"}, "--model vehicle with --loads", false},
	    {{"--model", "vehicle", "--vehicle", "single"},
	     "--model vehicle: vehicle 'single'",
	     false},
	    {{"--model", "vehicle", "--axle-load", "1"}, "--axle-load 1: below", false},
	    {{"--model", "vehicle", "--joint-dip", "5"}, "--joint-dip '5'", false},
	    {{"--model", "vehicle", "--joints", "1.5", "--joint-dip", "5"},
	     "--joint-dip '5'",
	     false},
	    {{"--model", "vehicle", "--seed", "3"}, "--seed '3' without --track-class", false},
	    {{"--model", "vehicle", "--wheel-flat", "9:40"}, "--wheel-flat '9:40'", false},
	    {{"--model", "vehicle", "--irregularity", "nosuch.csv"},
	     "--irregularity 'nosuch.csv'",
	     false},
	    /* opening the run */
	    {{"--speed", "0"}, "--speed 0 without --duration", true},
	    {{"--duration", "0.5", "--snapshot", "2", "s.csv"}, "--snapshot 2", true},
	    {{"--joints", "1"}, "(--joints or spacing_m)", true},
	    {{"--damping", "0", "--track", "soft", "--speed", "300"}, "--speed 300 km/h", true},
	    {{"--element", "5"}, "--element 5 m", true},
	    {{"--dt", "1e-20", "--distance", "100"}, "--distance 100 m at --speed 100 km/h", true},
	    {{"--model", "vehicle", "--vehicle", "D", "--irregularity", "@p.csv", "--distance",
	      "50"},
	     "--irregularity '",
	     true},
	};
	for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
		const refusal *c = &cases[i];
		const char *w[12] = {NULL};
		for (int k = 0; k < 11 && c->words[k]; k++)
			w[k] = strcmp(c->words[k], "@p.csv") == 0 ? profile : c->words[k];
		run_opts o;
		scenario s;
		diag d;
		int rc = run_scenario(w, &o, &s, &d);
		if (c->at_open) {
			if (rc != EXIT_OK)
				fail_msg("case %zu refused before the run opened: %s", i, d.msg);
			scenario_run r;
			rc = run_open(&o, &s, &r, &d);
			scenario_run_close(&r);
		}
		scenario_free(&s);
		if (rc != EXIT_USAGE || d.code != EXIT_USAGE || !strstr(d.msg, c->names))
			fail_msg("case %zu: exit %d, '%s' (expected exit 2 naming '%s')", i, rc,
			         d.msg, c->names);
	}
}

/* The command's table takes the rows its help lists, and refuses the rest
 * as unknown: sweep two of the variation options, modes ten of the
 * physical ones (not the damping: P2 and the modes are undamped), profile
 * none of the variation's. */
static void each_command_takes_the_options_its_help_lists(void **state)
{
	(void)state;
	diag d;
	bool help;
	char *sweep_ok[] = {"sweep", "--joints", "25", "--random-stiffness", "40:120:2:7", NULL};
	sweep_opts so;
	diag_init(&d);
	assert_int_equal(sweep_parse(5, sweep_ok, &so, &help, &d),
	                 EXIT_USAGE); /* no --realisations */
	assert_non_null(strstr(d.msg, "--random-stiffness '40:120:2:7' without --realisations"));
	assert_true(so.scn.var.has_joints && so.scn.var.joint_spacing == 25.0);
	char *sweep_bad[] = {"sweep", "--modulus-profile", "0:30", NULL};
	diag_init(&d);
	assert_int_equal(sweep_parse(3, sweep_bad, &so, &help, &d), EXIT_USAGE);
	assert_string_equal(d.msg, "sweep: unknown or ambiguous option '--modulus-profile' (see "
	                           "railwave sweep --help)");
	modes_opts mo;
	char *modes_ok[] = {"modes", "--track",  "soft", "--axle-load",
	                    "200",   "--joints", "12",   NULL};
	diag_init(&d);
	assert_int_equal(modes_parse(7, modes_ok, &mo, &help, &d), EXIT_OK);
	assert_string_equal(mo.scn.phys.track, "soft");
	assert_true(mo.has_joints && mo.joints == 12.0 && mo.scn.phys.axle_load == 200.0);
	char *modes_bad[] = {"modes", "--damping", "80", NULL};
	diag_init(&d);
	assert_int_equal(modes_parse(3, modes_bad, &mo, &help, &d), EXIT_USAGE);
	assert_string_equal(d.msg, "modes: unknown or ambiguous option '--damping' (see railwave "
	                           "modes --help)");
	profile_opts po;
	char *profile_bad[] = {"profile", "--joints", "25", NULL};
	diag_init(&d);
	assert_int_equal(profile_parse(3, profile_bad, &po, &help, &d), EXIT_USAGE);
	assert_string_equal(d.msg, "profile: unknown or ambiguous option '--joints' (see railwave "
	                           "profile --help)");
}

/* The scenario owns the measured profile its irregularities point into,
 * and gives it back. */
static void the_scenario_owns_its_measured_profile(void **state)
{
	(void)state;
	const char *csv = file_with("own.csv", "x_m,z_mm\n-1,0\n0,0.5\n1,0\n");
	const char *w[] = {"--model",        "vehicle", "--vehicle", "quarter",
	                   "--irregularity", csv,       NULL};
	run_opts o;
	scenario s;
	diag d;
	assert_int_equal(run_scenario(w, &o, &s, &d), EXIT_OK);
	const rw_irregularity_def *ir = &s.coupling.irregularity;
	assert_int_equal(ir->profile_count, 3);
	assert_ptr_equal(ir->profile_x, s.profile.x);
	assert_ptr_equal(ir->profile_z, s.profile.z);
	assert_true(s.profile.z[1] == 0.5e-3);
	assert_string_equal(s.profile_file, csv);
	assert_non_null(s.coupled); /* the vehicle's model, built once */
	scenario_free(&s);
	assert_null(s.profile.x);
	assert_null(s.coupled);
	assert_int_equal(s.coupling.irregularity.profile_count, 0);
}

/* A scenario file's keys are the options' whole names, read through the
 * command's rows as through its getopt table: the value stored, a bad
 * one refused naming its line. */
typedef struct accel_opts {
	double accel;
	bool has_accel;
} accel_opts;

static void a_scenario_file_goes_through_the_commands_rows(void **state)
{
	(void)state;
	static const num_spec accel = {"m/s^2", 0.0, 100.0, false};
	const opt_spec rows[] = {OPT_NUMBER("accel", accel_opts, accel, has_accel, &accel),
	                         OPT_END};
	accel_opts a = {0};
	const opt_group own = {rows, &a, NULL};
	static scenario_words w;
	diag d;
	diag_init(&d);
	const char *ok = file_with("s.ini", "[scenario]\nspeed = 180\naccel = 0.5\ntrack = soft\n");
	assert_int_equal(scenario_file_read_groups(ok, "tui", &own, 1, &w, &d), EXIT_OK);
	assert_int_equal(w.count, 3);
	assert_string_equal(w.word[1], "--accel=0.5");
	assert_true(a.has_accel && a.accel == 0.5);
	const char *bad = file_with("b.ini", "[scenario]\nspeed = 180\naccel = 500\n");
	assert_int_equal(scenario_file_read_groups(bad, "tui", &own, 1, &w, &d), EXIT_USAGE);
	char want[256];
	snprintf(want, sizeof want,
	         "--scenario '%s': line 3: accel '500': out of range (expected m/s^2, 0 to 100)",
	         bad);
	assert_string_equal(d.msg, want);
	const char *unknown = file_with("u.ini", "[scenario]\naccelerate = 1\n");
	diag_init(&d);
	assert_int_equal(scenario_file_read_groups(unknown, "tui", &own, 1, &w, &d), EXIT_USAGE);
	assert_non_null(strstr(d.msg, "line 2: 'accelerate': not an option of the explorer"));
}

#if RAILWAVE_TEST_TUI
/* The explorer's keys give the irregularities the command line's options
 * give: j, m, e, i and c (joints, the coupled vehicle, a wheel harmonic, a
 * dip, an FRA profile) against run --joints 25 --model vehicle
 * --wheel-harmonics 1:0.5 --joint-dip 1 --track-class FRA6, read along the
 * track and along each wheel's roll. */
static void the_explorers_irregularities_are_the_command_lines(void **state)
{
	(void)state;
	const char *w[] = {"--vehicle",   "D",       "--joints",          "25",
	                   "--model",     "vehicle", "--wheel-harmonics", "1:0.5",
	                   "--joint-dip", "1",       "--track-class",     "FRA6",
	                   NULL};
	run_opts o;
	scenario s;
	diag d;
	assert_int_equal(run_scenario(w, &o, &s, &d), EXIT_OK);
	scenario_run r;
	o.has_duration = true;
	o.duration = 0.1;
	assert_int_equal(run_open(&o, &s, &r, &d), EXIT_OK);

	phys_opts p;
	phys_opts_init(&p);
	p.vehicle = "D";
	scenario start;
	assert_int_equal(scenario_resolve(&p, &start, &d), EXIT_OK);
	static tui_model m;
	assert_int_equal(tui_model_init(&m, &start, 2.0, &d), EXIT_OK);
	tui_note note;
	assert_true(tui_model_joints_toggle(&m, &note));
	assert_true(tui_model_coupled_toggle(&m, &note));
	assert_true(tui_model_harmonic_toggle(&m, &note));
	assert_true(tui_model_dip_step(&m, +1, &note));
	assert_true(tui_model_fra_step(&m, +1, &note));
	assert_true(tui_model_commit(&m, &note));
	assert_true(m.coupled);

	rw_irregularity *a = rw_fe_irregularity(m.fe), *b = rw_fe_irregularity(r.fe);
	assert_non_null(a);
	assert_non_null(b);
	double largest = 0.0;
	for (int i = 0; i <= 500; i++) {
		double x = -20.0 + 0.1 * i;
		double ra = rw_irregularity_rail(a, x), rb = rw_irregularity_rail(b, x);
		assert_true(ra == rb);
		largest = fmax(largest, fabs(ra));
		for (int j = 0; j < m.veh.wheel_count; j++)
			assert_true(rw_irregularity_wheel(a, j, x + 20.0, 0.625) ==
			            rw_irregularity_wheel(b, j, x + 20.0, 0.625));
	}
	assert_true(largest > 1e-4); /* a dip of 1 mrad over 1 m, and the profile */
	tui_model_free(&m);
	scenario_run_close(&r);
	scenario_free(&s);
}
#endif

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(constant_loads_through_run_and_sweep_are_one_solver),
		cmocka_unit_test(a_coupled_vehicle_through_run_and_sweep_is_one_solver),
		cmocka_unit_test(render_opens_the_run_that_run_opens),
		cmocka_unit_test(every_refusal_names_its_option),
		cmocka_unit_test(each_command_takes_the_options_its_help_lists),
		cmocka_unit_test(the_scenario_owns_its_measured_profile),
		cmocka_unit_test(a_scenario_file_goes_through_the_commands_rows),
#if RAILWAVE_TEST_TUI
		cmocka_unit_test(the_explorers_irregularities_are_the_command_lines),
#endif
	};
	return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
