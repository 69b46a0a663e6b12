/* Failure injection in the program's readers (tests/core/oom.h): the
 * vehicle and track INI files, the scenario built from them, the modulus
 * profile, the measured irregularity profile and the shards of a sweep to
 * merge take their memory through the core's hook, and with their k-th
 * allocation refused, for every k, each says "out of memory" and fails as a
 * run does (exit status 1, not 2: the input was fine), holding no block.
 * inih takes none: Debian's keeps its line on the stack (ini_use_stack). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "../core/oom.h"

#include "commands/commands.h"
#include "config/assets.h"
#include "config/ini_read.h"
#include "config/irregularity.h"
#include "config/scenario.h"
#include "config/track_ini.h"
#include "config/vehicle_ini.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "scratch.h"

/* A preset's text as a file, so that the file reader is what runs. */
static const char *preset_file(const char *kind, const char *name)
{
	const asset *a = assets_find(kind, name);
	assert_non_null(a);
	char file[64];
	snprintf(file, sizeof file, "%s-%s.ini", kind, name);
	return file_with(file, a->text);
}

/* The last case's message, for the harness's. */
static char said[DIAG_CAP];

/* Two buffers: the harness names the outcome seen and the one expected in
 * one message. */
static const char *exit_text(int code)
{
	static char text[2][DIAG_CAP + 32];
	static int next;
	char *t = text[next++ % 2];
	if (code == EXIT_RUNTIME)
		snprintf(t, sizeof text[0], "exit 1: out of memory");
	else
		snprintf(t, sizeof text[0], "exit %d: %s", code, code ? said : "success");
	return t;
}

/* A reader's status and err as an exit status: 1 for out of memory, whose
 * err must say exactly that, 2 for any other refusal. */
static int reader_outcome(config_status st, const char *err)
{
	snprintf(said, sizeof said, "%s", st == CONFIG_OK ? "" : err);
	if (st == CONFIG_NOMEM && strcmp(err, "out of memory") != 0)
		fail_msg("out of memory, but its message says: %s", err);
	return st == CONFIG_OK ? EXIT_OK : config_exit(st);
}

/* A diag's failure, which must say what ran out when it is a runtime one. */
static int diag_outcome(int rc, const diag *d)
{
	snprintf(said, sizeof said, "%s", d->msg);
	assert_int_equal(rc, d->code);
	if (rc == EXIT_RUNTIME && !strstr(d->msg, "out of memory"))
		fail_msg("exit 1 without saying it ran out of memory: %s", d->msg);
	return rc;
}

#define CHECK(c) oom_every_allocation(c, #c, EXIT_RUNTIME, exit_text)

/* --------------------------------------------------------------- cases */

static int vehicle_file(void)
{
	const char *path = preset_file("vehicles", "A");
	vehicle_desc v;
	char err[320];
	oom_arm();
	config_status st = vehicle_load(path, &v, err, sizeof err);
	oom_disarm();
	return reader_outcome(st, err);
}

static int track_file(void)
{
	const char *path = preset_file("tracks", "jointed");
	track_desc t;
	char err[320];
	oom_arm();
	config_status st = track_load(path, &t, err, sizeof err);
	oom_disarm();
	return reader_outcome(st, err);
}

/* --track FILE --vehicle FILE --speed 80, then --modulus-profile. */
static int scenario_files(void)
{
	scenario_opts o;
	scenario_opts_init(&o);
	o.phys.track = preset_file("tracks", "soft");
	o.phys.vehicle = preset_file("vehicles", "D");
	o.phys.has_speed = true;
	o.phys.speed = 80.0;
	o.var.modulus_profile = "0:50,10:80,20:40";
	scenario s;
	diag d;
	diag_init(&d);
	oom_arm();
	int rc = scenario_build(&o, &s, &d);
	oom_disarm();
	scenario_free(&s);
	return diag_outcome(rc, &d);
}

/* A measured profile long enough that its rows and its line buffer grow
 * (more than 1024 rows), then the core's check of it. */
static int irregularity_profile(void)
{
	static char text[64 * 1024];
	size_t at = (size_t)snprintf(text, sizeof text, "x_m,z_mm\n");
	for (int i = 0; i < 1500; i++)
		at += (size_t)snprintf(text + at, sizeof text - at, "%d.5,%g\n", i, 0.1 * (i % 7));
	/* a line longer than the buffer's first size */
	at += (size_t)snprintf(text + at, sizeof text - at, "1500.5,  %300s0.2\n", "");
	assert_true(at < sizeof text);
	irregularity_opts o;
	irregularity_opts_init(&o);
	o.profile = file_with("profile.csv", text);
	rw_irregularity_def def;
	rail_profile profile;
	diag d;
	diag_init(&d);
	oom_arm();
	int rc = irregularity_build(&o, &def, &profile, &d);
	oom_disarm();
	if (!rc)
		assert_int_equal(def.profile_count, 1501);
	rail_profile_free(&profile); /* empty after a failure (irregularity.h) */
	return diag_outcome(rc, &d);
}

/* Two shards of a sweep of three units, merged to a file. */
static int merge_shards(void)
{
	const char *a =
	    file_with("a.csv", "# railwave sweep shard 0/2 of 0123456789abcdef; units 3\n"
	                       "vehicle,speed_kmh,w_mm\nD,60,1.5\nD,100,1.7\n");
	const char *b =
	    file_with("b.csv", "# railwave sweep shard 1/2 of 0123456789abcdef; units 3\n"
	                       "vehicle,speed_kmh,w_mm\nD,80,1.6\n");
	char out[128];
	snprintf(out, sizeof out, "%s/merged.csv", dir);
	char *argv[] = {"merge", "--out", out, (char *)a, (char *)b, NULL};
	diag d;
	diag_init(&d);
	oom_arm();
	const command_env env = {NULL};
	int rc = command_run(&merge_command, &env, 5, argv, &d);
	oom_disarm();
	if (rc)
		assert_int_equal(access(out, F_OK), -1); /* nothing half-written */
	unlink(out);
	return diag_outcome(rc, &d);
}

/* A Monte Carlo sweep's shards merged with --stats: every row is copied. */
static int merge_stats(void)
{
	const char *a =
	    file_with("ma.csv", "# railwave sweep shard 0/2 of 00000000000000aa; units 4\n"
	                        "vehicle,season,modulus_MPa,speed_kmh,realisation,seed,w_mm\n"
	                        "D,summer,50,60,0,1,1.5\nD,summer,50,80,0,1,1.7\n");
	const char *b =
	    file_with("mb.csv", "# railwave sweep shard 1/2 of 00000000000000aa; units 4\n"
	                        "vehicle,season,modulus_MPa,speed_kmh,realisation,seed,w_mm\n"
	                        "D,summer,50,60,1,2,1.6\nD,summer,50,80,1,2,1.8\n");
	char out[128], stats[128];
	snprintf(out, sizeof out, "%s/merged.csv", dir);
	snprintf(stats, sizeof stats, "%s/stats.csv", dir);
	char *argv[] = {"merge", "--out", out, "--stats", stats, (char *)a, (char *)b, NULL};
	diag d;
	diag_init(&d);
	oom_arm();
	const command_env env = {NULL};
	int rc = command_run(&merge_command, &env, 7, argv, &d);
	oom_disarm();
	if (rc) {
		assert_int_equal(access(out, F_OK), -1);
		assert_int_equal(access(stats, F_OK), -1);
	}
	unlink(out);
	unlink(stats);
	return diag_outcome(rc, &d);
}

static void every_reader_fails_with_exit_1_and_frees_all(void **state)
{
	(void)state;
	CHECK(vehicle_file);
	CHECK(track_file);
	CHECK(scenario_files);
	CHECK(irregularity_profile);
	CHECK(merge_shards);
	CHECK(merge_stats);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test(every_reader_fails_with_exit_1_and_frees_all),
	};
	return cmocka_run_group_tests(tests, make_dir, remove_dir);
}
