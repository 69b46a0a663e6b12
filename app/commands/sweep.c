/* railwave sweep: a grid of vehicles x foundations x speeds, on all cores. */
#define _GNU_SOURCE /* sched_getaffinity, CPU_COUNT */
#include "cli/diag.h"
#include "commands/commands.h"
#include "config/scenario_run.h"
#include "commands/sweep.h"
#include "cli/options.h"
#include "cli/output.h"
#include "cli/signals.h"
#include "commands/report.h"
#include "config/scenario.h"
#include "railwave/limits.h"
#include "railwave/units.h"

#include "cli/renderer.h"
#include "render.h"

#include "commands/journal.h"
#include "monotonic.h"

#include <errno.h>
#include <getopt.h>
#include <sched.h>
#include <inttypes.h>
#include <math.h>
#include <pthread.h>
#include <signal.h>
#include <stdio.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define SWEEP_MAX_SPEEDS       10001
#define SWEEP_MAX_CASES        200000L
#define SWEEP_DEFAULT_VEHICLES "A,C,D"
#define SWEEP_DEFAULT_SEASONS  "summer,winter"
#define SWEEP_DEFAULT_SPEEDS   "60:120:10"
#define SWEEP_DEFAULT_DISTANCE 200.0 /* m, --model vehicle */
/* --model vehicle: the field's metrics every this many metres of travel */
#define SWEEP_SAMPLE_M 0.5
/* --model vehicle: how long the vehicle runs before the measurement, at
 * most: four e-foldings of its least damped mode (its start's transient
 * down to 2 %), within these bounds, s */
#define SWEEP_SETTLE_MIN_S   1.0
#define SWEEP_SETTLE_MAX_S   20.0
#define SWEEP_SETTLE_LOADS_S 0.1 /* constant loads: at least, s */

static const num_spec NUM_SWEEP_DISTANCE = {"m", 0.0, 1e5, true};
static const num_spec NUM_REALISATIONS = {"realisations", 1.0, 100000.0, false};
static const num_spec NUM_THREADS = {"threads", 1.0, 256.0, false};

void sweep_help(FILE *f)
{
	fputs("Usage: railwave sweep [OPTIONS]\n"
	      "Metrics over a grid of vehicles x foundations x speeds on a uniform track, one\n"
	      "CSV row per case in a fixed order (vehicle, then foundation, then speed), all\n"
	      "cores used. Columns: vehicle,season,modulus_MPa,speed_kmh, then the metric keys\n"
	      "of railwave profile --format json.\n\n"
	      "  --method exact|fe      solver; default exact\n"
	      "  --vehicles A,C,D       vehicle presets or files; default A,C,D (or --vehicle)\n"
	      "  --seasons summer,winter  season default moduli; default summer,winter (or\n"
	      "                         --season / --modulus / the track's own modulus)\n"
	      "  --moduli MPA,MPA,...   custom moduli instead of seasons (season 'custom')\n"
	      "  --speeds FROM:TO:STEP  km/h, TO included; or one speed; default 60:120:10\n"
	      "                         (or --speed)\n"
	      "  --png FILE             also draw max deflection against speed, one line per\n"
	      "                         vehicle and foundation (paper Fig. 4), 1600x1000 px;\n"
	      "                         with --model vehicle beside the max contact force\n"
	      "                         and the dynamic factor, 2400x1000 px; with\n"
	      "                         --realisations each line the mean over them in a\n"
	      "                         band of +/- one standard deviation, and their max\n"
	      "  --out FILE             write the CSV to FILE (whole, when every unit is\n"
	      "                         done) instead of standard output; meanwhile\n"
	      "                         FILE.journal keeps each finished unit (synced within\n"
	      "                         a second), so a sweep killed at any point goes on\n"
	      "                         with --resume\n"
	      "  --resume               with --out: compute only the units FILE.journal does\n"
	      "                         not hold (the same command otherwise); the result\n"
	      "                         is the bytes of an uninterrupted sweep\n"
	      "  --shard I/N            compute only the units (cases) whose index is I mod N\n"
	      "                         (0 <= I < N), for job arrays; the CSV then starts\n"
	      "                         with a line '# railwave sweep shard I/N of ...' that\n"
	      "                         railwave merge checks\n"
	      "  --progress             units done, rate and time left on standard error\n"
	      "                         (shown anyway when it is a terminal)\n"
	      "  --threads N            worker threads (1 to 256); default: one per core this\n"
	      "                         process may use (its affinity: taskset, a cpuset);\n"
	      "                         under mpirun one per rank\n",
	      f);
	fputs("  --realisations N       Monte Carlo: N time-domain runs per case (1 to\n"
	      "                         100000), each over its own realisation of what is\n"
	      "                         random in the track (--random-stiffness, and with\n"
	      "                         --model vehicle --track-class); realisation r's\n"
	      "                         seed comes from --seed and r alone (the seed column),\n"
	      "                         the same whatever the grid or the shard. Rows per\n"
	      "                         case and realisation, with realisation,seed after\n"
	      "                         speed_kmh; the metrics are extremes over --distance\n"
	      "                         after a lead-in, as for --model vehicle. Needs\n"
	      "                         --method fe with constant loads\n"
	      "  --random-stiffness LO:HI:CORR_M:SEED  with --realisations: the foundation\n"
	      "                         is a random modulus field, uniform within LO..HI MPa\n"
	      "                         with correlation length CORR_M (season 'random',\n"
	      "                         modulus_MPa its mean); its SEED is replaced by each\n"
	      "                         realisation's\n"
	      "  --stats FILE           with --realisations 2 or more: one row per case\n"
	      "                         with realisations and, for every value K of the rows,\n"
	      "                         K_mean, K_std (sample), K_min, K_max and K_design\n"
	      "                         (mean + 2.5 std, the probable maximum of the\n"
	      "                         strength method), from the rows as printed\n"
	      "  -h, --help             this help\n\n"
	      "With --model vehicle every case runs in the time domain: the coupled vehicle\n"
	      "starts in static equilibrium, runs four e-foldings of its least damped mode\n"
	      "(1 to 20 s: its start's transient down to 2 %), and is measured over\n"
	      "--distance; the metrics are their extremes over that run (the field's every\n"
	      "0.5 m), and four columns follow: max_force_kN, min_force_kN, dynamic_factor\n"
	      "(largest force over the wheel's static load), contact_loss_s (time any wheel\n"
	      "was off the rail; with --contact linear, pulled).\n"
	      "  --distance M           the measured run, m; default 200 (--model vehicle)\n"
	      "  --joints SPACING       rail joints every SPACING m (--model vehicle; with\n"
	      "                         --joint-dip their dips)\n\n",
	      f);
	model_help(f);
	fputc('\n', f);
	phys_help(f);
}

/* An option that only says where the output goes: its words are left out
 * of the fingerprint (getopt has just consumed them: optind is past them). */
static void sweep_skip(sweep_opts *o, const char *arg, char **argv)
{
	int last = optind - 1;
	if (o->skip_count + 2 > (int)(sizeof o->skip / sizeof o->skip[0]) || last < 1)
		return; /* an output option given dozens of times: its words then count */
	if (arg && argv[last] == arg && last > 1)
		o->skip[o->skip_count++] = last - 1; /* "--out FILE": two words */
	o->skip[o->skip_count++] = last;
}

/* "I/N": 0 <= I < N <= 10^6. */
static int sweep_shard_option(sweep_opts *o, const char *arg, diag *d)
{
	char *end;
	errno = 0;
	long i = strtol(arg, &end, 10), n = -1;
	if (end != arg && *end == '/' && arg[0] >= '0' && arg[0] <= '9') {
		const char *p = end + 1;
		n = *p >= '0' && *p <= '9' ? strtol(p, &end, 10) : -1;
	}
	if (errno || n < 1 || *end != '\0' || n > 1000000 || i < 0 || i >= n)
		return diag_usage(d,
		                  "--shard '%s': expected I/N with whole numbers 0 <= I < N <= "
		                  "1000000",
		                  arg);
	o->has_shard = true;
	o->shard = i;
	o->shards = n;
	return EXIT_OK;
}

static int sweep_out_store(void *t, const opt_spec *s, const char *arg, const opt_words *w, diag *d)
{
	(void)s;
	sweep_opts *o = t;
	sweep_skip(o, arg, w->argv);
	return opt_out_file("--out", arg, &o->out, d);
}

static int sweep_resume_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                              diag *d)
{
	(void)s;
	(void)arg;
	(void)d;
	sweep_opts *o = t;
	sweep_skip(o, NULL, w->argv);
	o->resume = true;
	return EXIT_OK;
}

static int sweep_progress_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                                diag *d)
{
	(void)s;
	(void)arg;
	(void)d;
	sweep_opts *o = t;
	sweep_skip(o, NULL, w->argv);
	o->progress = true;
	return EXIT_OK;
}

static int sweep_shard_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                             diag *d)
{
	(void)s;
	sweep_opts *o = t;
	sweep_skip(o, arg, w->argv);
	return sweep_shard_option(o, arg, d);
}

static int sweep_png_store(void *t, const opt_spec *s, const char *arg, const opt_words *w, diag *d)
{
	(void)s;
	sweep_opts *o = t;
	sweep_skip(o, arg, w->argv);
	return opt_out_file("--png", arg, &o->png, d);
}

static int sweep_stats_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                             diag *d)
{
	(void)s;
	sweep_opts *o = t;
	sweep_skip(o, arg, w->argv);
	return opt_out_file("--stats", arg, &o->stats, d);
}

/* How the work is spread, not what it computes: not fingerprinted. */
static int sweep_threads_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                               diag *d)
{
	(void)s;
	sweep_opts *o = t;
	sweep_skip(o, arg, w->argv);
	double n = 1.0;
	int rc = opt_number("--threads", arg, &NUM_THREADS, &n, d);
	if (!rc && n != floor(n))
		rc = diag_usage(d, "--threads %s: expected a whole number, 1 to 256", arg);
	o->threads = (int)n;
	return rc;
}

static int sweep_realisations_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                                    diag *d)
{
	(void)s;
	(void)w;
	sweep_opts *o = t;
	double n = 1.0;
	int rc = opt_number("--realisations", arg, &NUM_REALISATIONS, &n, d);
	if (!rc && n != floor(n))
		rc = diag_usage(d, "--realisations %s: expected a whole number, 1 to 100000", arg);
	o->has_realisations = true;
	o->realisations = (long)n;
	return rc;
}

static int sweep_method_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                              diag *d)
{
	(void)s;
	(void)w;
	sweep_opts *o = t;
	o->has_method = true;
	return scenario_parse_method("--method", arg, &o->method, d);
}

/* The lists are parsed once the whole command line is known. */
static const opt_spec SWEEP_OPTIONS[] = {
    OPT_CUSTOM("method", sweep_method_store),
    OPT_TEXT("vehicles", sweep_opts, vehicles, NULL),
    OPT_TEXT("seasons", sweep_opts, seasons, NULL),
    OPT_TEXT("moduli", sweep_opts, moduli, NULL),
    OPT_TEXT("speeds", sweep_opts, speeds, NULL),
    OPT_CUSTOM("png", sweep_png_store),
    OPT_NUMBER("distance", sweep_opts, distance, has_distance, &NUM_SWEEP_DISTANCE),
    OPT_CUSTOM("out", sweep_out_store),
    OPT_CUSTOM_FLAG("resume", sweep_resume_store),
    OPT_CUSTOM_FLAG("progress", sweep_progress_store),
    OPT_CUSTOM("shard", sweep_shard_store),
    OPT_CUSTOM("realisations", sweep_realisations_store),
    OPT_CUSTOM("stats", sweep_stats_store),
    OPT_CUSTOM("threads", sweep_threads_store),
    OPT_END,
};

/* The variation options a sweep takes: the joints of --model vehicle, the
 * random field of --realisations. */
static const char *const SWEEP_VARIATION[] = {"joints", "random-stiffness", NULL};

/* Options that name the same axis twice. */
static int sweep_conflicts(const sweep_opts *o, diag *d)
{
	if (o->vehicles && (o->scn.phys.vehicle || o->scn.phys.loads))
		return diag_usage(d, "--vehicles '%s' with %s: give one of them", o->vehicles,
		                  o->scn.phys.vehicle ? "--vehicle" : "--loads");
	if (o->seasons && o->moduli)
		return diag_usage(d, "--seasons '%s' with --moduli '%s': give one of them",
		                  o->seasons, o->moduli);
	if ((o->seasons || o->moduli) && (o->scn.phys.season || o->scn.phys.has_modulus))
		return diag_usage(d, "%s with %s: give one of them",
		                  o->seasons ? "--seasons" : "--moduli",
		                  o->scn.phys.season ? "--season" : "--modulus");
	if (o->speeds && o->scn.phys.has_speed)
		return diag_usage(d, "--speeds '%s' with --speed: give one of them", o->speeds);
	if (o->has_realisations) {
		bool vehicle = o->scn.model.model == MODEL_VEHICLE;
		if (!vehicle && (!o->has_method || o->method != METHOD_FE))
			return diag_usage(
			    d,
			    "--realisations %ld with --method exact: the realisations "
			    "are time-domain runs (give --method fe, or --model "
			    "vehicle)",
			    o->realisations);
		if (!o->scn.var.random && !(vehicle && o->scn.irr.track_class > 0))
			return diag_usage(
			    d,
			    "--realisations %ld: nothing in the track is random (give "
			    "--random-stiffness LO:HI:CORR_M:SEED, or with --model "
			    "vehicle --track-class)",
			    o->realisations);
	} else if (o->scn.var.random) {
		return diag_usage(d,
		                  "--random-stiffness '%s' without --realisations: a sweep over a "
		                  "random track takes N realisations of it (--realisations N)",
		                  o->scn.var.random);
	}
	if (o->stats && (!o->has_realisations || o->realisations < 2))
		return diag_usage(d,
		                  "--stats '%s' needs --realisations 2 or more (a sample standard "
		                  "deviation)",
		                  o->stats);
	if (o->stats && o->has_shard)
		return diag_usage(d,
		                  "--stats '%s' with --shard %ld/%ld: a shard holds part of each "
		                  "case's realisations (railwave merge --stats FILE does them)",
		                  o->stats, o->shard, o->shards);
	if (o->scn.var.random &&
	    (o->seasons || o->moduli || o->scn.phys.season || o->scn.phys.has_modulus))
		return diag_usage(d,
		                  "--random-stiffness '%s' with %s: the random field is the "
		                  "foundation's modulus; give one of them",
		                  o->scn.var.random,
		                  o->seasons           ? "--seasons"
		                  : o->moduli          ? "--moduli"
		                  : o->scn.phys.season ? "--season"
		                                       : "--modulus");
	if (o->resume && !o->out)
		return diag_usage(d,
		                  "--resume without --out: the journal to resume is FILE.journal "
		                  "of --out FILE");
	if (o->png && o->has_shard)
		return diag_usage(
		    d,
		    "--png '%s' with --shard %ld/%ld: a shard holds part of the sweep "
		    "(merge the shards, or draw the whole sweep)",
		    o->png, o->shard, o->shards);
	if (o->scn.model.model != MODEL_VEHICLE) {
		if (o->has_distance && !o->has_realisations)
			return diag_usage(
			    d,
			    "--distance %g without --model vehicle: constant loads have a "
			    "steady state, the vehicle a run to measure",
			    o->distance);
		if (o->scn.var.has_joints)
			return diag_usage(
			    d,
			    "--joints %g without --model vehicle: a sweep of constant loads "
			    "needs uniform track",
			    o->scn.var.joint_spacing);
	} else if (o->has_method && o->method == METHOD_EXACT) {
		return diag_usage(d, "--method exact with --model vehicle: the coupled vehicle is "
		                     "swept in the time domain (give --method fe or no --method)");
	}
	return EXIT_OK;
}

static int sweep_vehicles(const sweep_opts *o, const scenario *base, sweep_grid *g, diag *d)
{
	if (!o->vehicles && (o->scn.phys.vehicle || o->scn.phys.loads)) {
		g->vehicles[0] = base->vehicle;
		g->vehicle_defs[0] = base->vehicle_def;
		g->models[0] = base->coupled;
		g->vehicle_count = 1;
		return EXIT_OK;
	}
	const char *list = o->vehicles ? o->vehicles : SWEEP_DEFAULT_VEHICLES;
	char buf[2048], *items[SWEEP_MAX_VEHICLES + 1];
	int n = text_split(list, ',', buf, sizeof buf, items, SWEEP_MAX_VEHICLES + 1);
	if (n < 0 || n > SWEEP_MAX_VEHICLES)
		return diag_usage(d, "--vehicles: at most %d vehicles", SWEEP_MAX_VEHICLES);
	for (int i = 0; i < n; i++) {
		if (items[i][0] == '\0')
			return diag_usage(d, "--vehicles '%s': item %d is empty", list, i + 1);
		int rc = scenario_load_vehicle("--vehicles", items[i], o->scn.phys.has_axle_load,
		                               o->scn.phys.axle_load, &g->vehicles[i], d);
		if (!rc && base->model == MODEL_VEHICLE) {
			rc = scenario_couple_vehicle(items[i], &o->scn, &g->vehicles[i],
			                             &g->vehicle_defs[i], &g->owned[i], d);
			g->models[i] = g->owned[i];
		}
		if (rc)
			return rc;
	}
	g->vehicle_count = n;
	return EXIT_OK;
}

static int sweep_foundations(const sweep_opts *o, const scenario *base, sweep_grid *g, diag *d)
{
	if (base->track.random.enabled) {
		/* the field is the foundation: k uniform in [lo, hi], its mean */
		snprintf(g->foundations[0].season, sizeof g->foundations[0].season, "random");
		g->foundations[0].modulus = 0.5 * (base->track.random.lo + base->track.random.hi);
		g->foundation_count = 1;
		return EXIT_OK;
	}
	bool explicit_one = o->scn.phys.season || o->scn.phys.has_modulus || o->scn.phys.track;
	if (!o->seasons && !o->moduli && explicit_one) {
		snprintf(g->foundations[0].season, sizeof g->foundations[0].season, "%s",
		         base->season);
		g->foundations[0].modulus = base->track.modulus;
		g->foundation_count = 1;
		return EXIT_OK;
	}
	const char *list = o->moduli ? o->moduli : o->seasons ? o->seasons : SWEEP_DEFAULT_SEASONS;
	const char *what = o->moduli ? "--moduli" : "--seasons";
	char buf[2048], *items[SWEEP_MAX_FOUNDATIONS + 1];
	int n = text_split(list, ',', buf, sizeof buf, items, SWEEP_MAX_FOUNDATIONS + 1);
	if (n < 0 || n > SWEEP_MAX_FOUNDATIONS)
		return diag_usage(d, "%s: at most %d values", what, SWEEP_MAX_FOUNDATIONS);
	for (int i = 0; i < n; i++) {
		sweep_foundation *f = &g->foundations[i];
		if (o->moduli) {
			double mpa;
			int rc = opt_item_number(d, items[i], &NUM_MODULUS, &mpa,
			                         "--moduli '%s': item %d", list, i + 1);
			if (rc)
				return rc;
			snprintf(f->season, sizeof f->season, "custom");
			f->modulus = rw_mpa_to_pa(mpa);
		} else {
			const rw_season *s = rw_season_find(items[i]);
			if (!s)
				return diag_usage(
				    d,
				    "--seasons '%s': item %d '%s': unknown season (expected "
				    "summer or winter)",
				    list, i + 1, items[i]);
			snprintf(f->season, sizeof f->season, "%s", s->name);
			f->modulus = s->modulus;
		}
	}
	g->foundation_count = n;
	return EXIT_OK;
}

/* "FROM:TO:STEP" (TO included) or a single speed, km/h. */
static int sweep_speeds(const sweep_opts *o, const scenario *base, sweep_grid *g, diag *d)
{
	double v[3];
	int n;
	const char *text = o->speeds ? o->speeds : SWEEP_DEFAULT_SPEEDS;
	if (!o->speeds && o->scn.phys.has_speed) {
		n = 1;
		v[0] = rw_ms_to_kmh(base->speed);
	} else {
		char buf[256], *f[4];
		n = text_split(text, ':', buf, sizeof buf, f, 4);
		if (n != 1 && n != 3)
			return diag_usage(
			    d, "--speeds '%s': expected FROM:TO:STEP in km/h, or one speed", text);
		static const num_spec step = {"km/h", 0.0, (RW_SPEED_MAX * NUM_KMH_PER_MS), true};
		const char *names[3] = {"FROM", "TO", "STEP"};
		for (int i = 0; i < n; i++) {
			int rc = opt_item_number(d, f[i], i == 2 ? &step : &NUM_SPEED, &v[i],
			                         "--speeds '%s': %s", text, names[i]);
			if (rc)
				return rc;
		}
		if (n == 3 && v[0] > v[1])
			return diag_usage(d, "--speeds '%s': FROM %g is above TO %g", text, v[0],
			                  v[1]);
	}
	double count = n == 1 ? 1.0 : floor((v[1] - v[0]) / v[2] + 1e-9) + 1.0;
	if (count > SWEEP_MAX_SPEEDS)
		return diag_usage(d, "--speeds '%s': %.0f speeds, more than %d", text, count,
		                  SWEEP_MAX_SPEEDS);
	g->speed_count = (int)count;
	g->speeds = malloc(sizeof *g->speeds * (size_t)g->speed_count);
	if (!g->speeds)
		return diag_fail(d, "out of memory");
	for (int i = 0; i < g->speed_count; i++)
		g->speeds[i] = rw_kmh_to_ms(n == 1 ? v[0] : v[0] + i * v[2]);
	return EXIT_OK;
}

uint64_t sweep_realisation_seed(uint64_t seed, long r)
{
	/* splitmix64's output for the state seed + (r + 1) gamma: realisation
	 * r depends on the seed and r only, and neighbours are unrelated */
	uint64_t z = seed + (uint64_t)(r + 1) * 0x9e3779b97f4a7c15u;
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
	return z ^ (z >> 31);
}

static int sweep_build(const sweep_opts *o, const scenario *base, sweep_grid *g, diag *d)
{
	int rc = sweep_vehicles(o, base, g, d);
	if (!rc)
		rc = sweep_foundations(o, base, g, d);
	if (!rc)
		rc = sweep_speeds(o, base, g, d);
	if (rc)
		return rc;
	g->case_count = (long)g->vehicle_count * g->foundation_count * g->speed_count;
	g->realisations = o->has_realisations ? o->realisations : 1;
	g->monte_carlo = o->has_realisations;
	g->master_seed = o->master_seed;
	if (g->case_count * g->realisations > SWEEP_MAX_CASES)
		return diag_usage(d, "sweep: %ld cases x %ld realisations, more than %ld runs",
		                  g->case_count, g->realisations, SWEEP_MAX_CASES);
	g->unit_count = g->case_count * g->realisations;
	g->threads = o->threads;
	g->cases = calloc((size_t)g->unit_count, sizeof *g->cases);
	if (!g->cases)
		return diag_fail(d, "out of memory for %ld cases", g->unit_count);
	g->shards = o->has_shard ? o->shards : 1;
	g->shard = o->has_shard ? o->shard : 0;
	g->row = calloc((size_t)g->unit_count, sizeof *g->row);
	g->restored = calloc((size_t)g->unit_count, 1);
	if (!g->row || !g->restored)
		return diag_fail(d, "out of memory for %ld units", g->unit_count);
	long k = 0;
	for (int vi = 0; vi < g->vehicle_count; vi++)
		for (int fi = 0; fi < g->foundation_count; fi++)
			for (int si = 0; si < g->speed_count; si++)
				for (long r = 0; r < g->realisations; r++)
					g->cases[k++] = (sweep_case){
					    .vehicle = vi,
					    .foundation = fi,
					    .speed = si,
					    .realisation = r,
					    .seed = sweep_realisation_seed(g->master_seed, r)};
	return EXIT_OK;
}

/* The track of one foundation of the grid; a random field drawn from the
 * seed (a realisation's; the first one's for the checks before the run). */
static rw_status sweep_track(const sweep_grid *g, int foundation, uint64_t seed, rw_track_def *def,
                             rw_track *track)
{
	*def = g->base->track;
	def->modulus = g->foundations[foundation].modulus;
	if (def->random.enabled && g->monte_carlo)
		def->random.seed = sweep_realisation_seed(seed, 0); /* apart from the profile's */
	return rw_track_init(track, def);
}

/* c = 0 at or above the critical speed, refused before any case runs: the
 * FE would run the whole of its step budget and then not settle. */
static int sweep_check_undamped(const sweep_grid *g, diag *d)
{
	for (long k = 0; k < g->unit_count; k += g->realisations) {
		const sweep_case *c = &g->cases[k];
		rw_track_def def;
		rw_track track;
		if (sweep_track(g, c->foundation, c->seed, &def, &track) != RW_OK)
			continue; /* reported by sweep_check */
		rw_beam beam = rw_track_beam_at(&track, 0.0);
		double speed = g->speeds[c->speed];
		if (beam.damping > 0.0 || speed < rw_beam_critical_speed(&beam))
			continue;
		char where[64];
		snprintf(where, sizeof where, " at %g MPa", rw_pa_to_mpa(beam.modulus));
		return scenario_undamped_error("--speeds", speed, where, &beam, d);
	}
	return EXIT_OK;
}

/* How long the coupled vehicle runs after the rail settled before it is
 * measured: four e-foldings of its least damped rigid-track mode. NaN
 * when the modes found no memory. */
static double sweep_vehicle_settle(const rw_vehicle *v)
{
	rw_mode modes[RW_MAX_VEHICLE_DOFS];
	int n = rw_vehicle_modes(v, modes, RW_MAX_VEHICLE_DOFS);
	if (n == 0)
		return (double)NAN; /* out of memory (railwave/vehicle.h) */
	double rate = HUGE_VAL;     /* 1/s */
	for (int i = 0; i < n && i < RW_MAX_VEHICLE_DOFS; i++)
		rate = fmin(rate, 2.0 * M_PI * modes[i].frequency * modes[i].damping_ratio);
	double t = rate > 0.0 ? 4.0 / rate : HUGE_VAL;
	return fmin(fmax(t, SWEEP_SETTLE_MIN_S), SWEEP_SETTLE_MAX_S);
}

/* The coupled vehicles' lead-ins, each once from its modes. */
static int sweep_settle_times(sweep_grid *g, diag *d)
{
	for (int vi = 0; vi < g->vehicle_count; vi++)
		if (isnan(g->settle[vi] = sweep_vehicle_settle(g->models[vi])))
			return diag_fail(d, "out of memory");
	return EXIT_OK;
}

/* How long a case runs before it is measured: its vehicle's lead-in; with
 * constant loads over a random track (a Monte Carlo sweep), eight
 * e-foldings of the rail's own transient, whose amplitude decays as
 * exp(-c t / 2m). */
static double sweep_settle_time(const sweep_grid *g, const rw_fe *fe, int vehicle)
{
	if (g->base->model == MODEL_VEHICLE)
		return g->settle[vehicle];
	rw_beam b = rw_track_beam_at(rw_fe_track(fe), rw_fe_position(fe));
	double t = b.damping > 0.0 ? 16.0 * b.mass / b.damping : HUGE_VAL;
	return fmin(fmax(t, SWEEP_SETTLE_LOADS_S), SWEEP_SETTLE_MAX_S);
}

/* Set by a stop signal (cli/signals.h, cmd_sweep): the workers stop within a
 * step, the unit in progress abandoned. */
static atomic_int sweep_stop; /* lock-free: safe in the handler and across threads */

static void sweep_on_signal(int sig)
{
	(void)sig;
	sweep_stop = 1;
}

/* A time-domain case (--model vehicle, or constant loads over a random
 * track with --realisations): its own lead-in, then measured over the
 * distance, the field's metrics every SWEEP_SAMPLE_M. */
static rw_status sweep_run_measured(const sweep_grid *g, rw_fe *fe, sweep_case *c)
{
	const double dt = rw_fe_dt(fe), speed = g->speeds[c->speed];
	rw_status st = RW_OK;
	/* the lead-in in pieces of about 0.1 s, so a signal is heard */
	const double settle = sweep_settle_time(g, fe, c->vehicle);
	for (long left = lround(settle / dt); st == RW_OK && left > 0 && !sweep_stop;) {
		long n = lround(0.1 / dt) > 0 ? lround(0.1 / dt) : 1;
		n = n < left ? n : left;
		st = scenario_fe_step(fe, n);
		left -= n;
	}
	long steps = lround(g->distance / (speed * dt));
	long every = lround(SWEEP_SAMPLE_M / (speed * dt));
	if (every < 1)
		every = 1;
	extremes_init(&c->ext);
	extremes_step(&c->ext, fe);
	if (st == RW_OK)
		st = extremes_sample(&c->ext, fe, true);
	for (long i = 1; st == RW_OK && i <= steps && !sweep_stop; i++) {
		st = rw_fe_step(fe, 1);
		extremes_step(&c->ext, fe);
		if (st == RW_OK && (i % every == 0 || i == steps))
			st = extremes_sample(&c->ext, fe, true);
	}
	c->metrics = c->ext.metrics;
	c->x_end = rw_fe_position(fe);
	return st;
}

/* --model vehicle or --realisations (the runs sweep_run_measured makes),
 * before any case runs: every speed above 0 (the run is a distance), and
 * the slowest case of each vehicle and foundation (the longest run) within
 * the work a run may take, so that its step counts are known to fit. */
static int sweep_check_vehicle_runs(const sweep_grid *g, diag *d)
{
	double slowest = HUGE_VAL;
	for (int i = 0; i < g->speed_count; i++)
		slowest = fmin(slowest, g->speeds[i]);
	if (!(slowest > 0.0))
		return diag_usage(d,
		                  "--speeds: 0 km/h with %s: the measured run of "
		                  "--distance %g m needs a speed above 0",
		                  g->base->model == MODEL_VEHICLE ? "--model vehicle"
		                                                  : "--realisations",
		                  g->distance);
	for (int vi = 0; vi < g->vehicle_count; vi++)
		for (int fi = 0; fi < g->foundation_count; fi++) {
			rw_track_def def;
			rw_track track;
			if (sweep_track(g, fi, g->cases[0].seed, &def, &track) != RW_OK)
				continue; /* reported by the case */
			const scenario_case one = {&g->vehicles[vi], &g->vehicle_defs[vi], slowest,
			                           false, 0};
			rw_fe *fe = NULL;
			if (scenario_fe_create(g->base, &track, &one, 0.0, &fe) != RW_OK)
				continue; /* reported by the case */
			char length[160];
			const double settle = sweep_settle_time(g, fe, vi);
			double duration = settle + g->distance / slowest;
			snprintf(length, sizeof length,
			         "--distance %g m at %g km/h (after %.3g s of settling)",
			         g->distance, rw_ms_to_kmh(slowest), settle);
			int rc = scenario_check_work(g->base, fe, duration, length, d);
			rw_fe_destroy(fe);
			if (rc)
				return rc;
		}
	return EXIT_OK;
}

/* One case. A fresh solver per case, owned by the worker that runs it:
 * reusing one across cases would make a case's result depend on which
 * case its worker ran before, and the output on the scheduling. */
static rw_status sweep_solve_case(const sweep_grid *g, sweep_case *c)
{
	rw_track_def def;
	rw_track track;
	rw_status st = sweep_track(g, c->foundation, c->seed, &def, &track);
	if (st != RW_OK)
		return st;
	const rw_loads *vehicle = &g->vehicles[c->vehicle].loads;
	double speed = g->speeds[c->speed];
	if (g->method == METHOD_EXACT) {
		rw_beam beam = rw_track_beam_at(&track, 0.0);
		rw_steady steady;
		st = rw_steady_init(&steady, &beam, speed);
		return st == RW_OK ? rw_steady_metrics(&steady, &def, vehicle, &c->metrics) : st;
	}
	const scenario_case one = {&g->vehicles[c->vehicle], &g->vehicle_defs[c->vehicle], speed,
	                           g->monte_carlo, c->seed};
	rw_fe *fe = NULL;
	st = scenario_fe_create(g->base, &track, &one, 0.0, &fe);
	if (st != RW_OK)
		return st;
	if (g->base->model == MODEL_VEHICLE || g->monte_carlo) {
		/* its own settling: irregularities never settle */
		st = sweep_run_measured(g, fe, c);
	} else {
		st = rw_fe_settle(fe);
		if (st == RW_OK)
			st = rw_fe_metrics(fe, &c->metrics);
	}
	rw_fe_destroy(fe);
	return st;
}

/* Progress on standard error: units done of this run's, their rate and
 * the time left, redrawn in place on a terminal at most 4 times a second,
 * a line every 10 s otherwise (--progress). */
typedef struct sweep_progress {
	bool tty;
	long total, done;
	double t0, shown;
	pthread_mutex_t lock;
} sweep_progress;

static void sweep_progress_show(sweep_progress *p, bool last)
{
	double now = monotonic_seconds();
	if (!last && now - p->shown < (p->tty ? 0.25 : 10.0))
		return;
	p->shown = now;
	double rate = (double)p->done / fmax(now - p->t0, 1e-9);
	char left[48] = "";
	if (!last && p->done > 0)
		snprintf(left, sizeof left, ", about %.0f s left",
		         (double)(p->total - p->done) / rate);
	fprintf(stderr, "%ssweep: %ld/%ld units, %.3g units/s%s%s", p->tty ? "\r\033[K" : "",
	        p->done, p->total, rate, left, p->tty && !last ? "" : "\n");
	fflush(stderr);
}

/* Unit u's row, formatted once it is computed; NULL when out of memory
 * (the sweep then fails). */
static char *sweep_format_row(const sweep_grid *g, long u)
{
	textbuf tb;
	textbuf_init(&tb);
	sweep_csv_row(&tb, g, u);
	if (tb.failed || !tb.data) {
		textbuf_free(&tb);
		return NULL;
	}
	tb.data[tb.len - 1] = '\0'; /* the line break */
	return tb.data;
}

bool sweep_stopping(void) { return sweep_stop != 0; }

long sweep_claim(sweep_grid *g)
{
	for (;;) {
		long u = atomic_fetch_add(&g->next, 1);
		if (u >= g->unit_count || sweep_stop)
			return -1;
		if (u % g->shards == g->shard && !g->row[u])
			return u; /* this shard's, and not done before an interruption */
	}
}

void sweep_compute_unit(sweep_grid *g, long u)
{
	sweep_case *c = &g->cases[u];
	c->status = sweep_solve_case(g, c);
	if (sweep_stop)
		return; /* abandoned part-way */
	if (c->status == RW_OK && !report_metrics_finite(&c->metrics))
		c->status = RW_ERR_NONFINITE;
	/* a run beyond its measured profile is refused (sweep_check says so)
	 * and so never journalled as done */
	if (c->status == RW_OK && g->profile_hi > g->profile_lo &&
	    (-rw_loads_length(&g->vehicles[c->vehicle].loads) < g->profile_lo ||
	     c->x_end > g->profile_hi))
		c->status = RW_ERR_RANGE;
	if (c->status == RW_OK) /* a failure is reported in row order once all have run */
		c->status = (g->row[u] = sweep_format_row(g, u)) ? RW_OK : RW_ERR_NOMEM;
}

void sweep_record(sweep_grid *g, long u)
{
	if (g->journal)
		journal_add(g->journal, u, g->row[u]);
	if (g->progress) {
		pthread_mutex_lock(&g->progress->lock);
		g->progress->done++;
		sweep_progress_show(g->progress, false);
		pthread_mutex_unlock(&g->progress->lock);
	}
}

void *sweep_worker(void *arg)
{
	sweep_grid *g = arg;
	long u;
	while ((u = sweep_claim(g)) >= 0) {
		sweep_compute_unit(g, u);
		if (g->row[u])
			sweep_record(g, u); /* finished, even as a signal comes: kept */
		if (sweep_stop)
			return NULL;
	}
	return NULL;
}

/* The cores this process may run on: its affinity (taskset, a batch
 * system's cpuset), not the machine's count. */
static long sweep_cores(void)
{
	cpu_set_t set;
	if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0)
		return CPU_COUNT(&set);
	long cpus = sysconf(_SC_NPROCESSORS_ONLN);
	return cpus < 1 ? 1 : cpus;
}

static void sweep_run(sweep_grid *g)
{
	long n = g->threads > 0 ? g->threads : sweep_cores();
	if (n > g->unit_count)
		n = g->unit_count;
	if (n > 256)
		n = 256;
	pthread_t threads[256];
	long started = 0;
	atomic_store(&g->next, 0);
	/* the main thread is one of the workers */
	for (long i = 1; i < n; i++) {
		if (pthread_create(&threads[started], NULL, sweep_worker, g) != 0)
			break; /* fewer threads: the others take the cases */
		started++;
	}
	sweep_worker(g);
	for (long i = 0; i < started; i++)
		pthread_join(threads[i], NULL);
}

/* The first failed case in row order, so the message is deterministic;
 * then a measured profile the runs went beyond. */
static int sweep_check_cases(const sweep_grid *g, diag *d);

static int sweep_check(const sweep_grid *g, diag *d)
{
	int rc = EXIT_OK;
	const char *file = g->base->profile_file;
	for (long k = g->shard; !rc && file && k < g->unit_count; k += g->shards) {
		const sweep_case *c = &g->cases[k];
		if (g->restored[k] == 1 || (c->status != RW_OK && c->status != RW_ERR_RANGE))
			continue; /* checked by the run that computed it, or failed otherwise */
		double from = -rw_loads_length(&g->vehicles[c->vehicle].loads);
		rc = irregularity_check_range(file, &g->base->profile, from, c->x_end, d);
	}
	return rc ? rc : sweep_check_cases(g, d);
}

static int sweep_check_cases(const sweep_grid *g, diag *d)
{
	for (long k = g->shard; k < g->unit_count; k += g->shards) {
		const sweep_case *c = &g->cases[k];
		if (c->status == RW_OK)
			continue;
		const sweep_foundation *f = &g->foundations[c->foundation];
		double kmh = rw_ms_to_kmh(g->speeds[c->speed]);
		if (c->status == RW_ERR_UNDAMPED_CRITICAL) {
			int rc = sweep_check_undamped(g, d);
			if (rc)
				return rc;
		}
		if (c->status == RW_ERR_COARSE) {
			rw_track_def def = g->base->track;
			def.modulus = f->modulus;
			return scenario_coarse_error(&def, &g->vehicles[c->vehicle].loads,
			                             g->speeds[c->speed], g->base->element,
			                             g->base->dt, d);
		}
		const char *msg = rw_status_message(c->status);
		if (c->status == RW_ERR_SETTLE_BUDGET) {
			char dt[64] = "the automatic step";
			if (g->base->dt > 0.0)
				snprintf(dt, sizeof dt, "--dt %g s", g->base->dt);
			return diag_usage(d,
			                  "sweep case vehicle %s, %s %g MPa, %g km/h: %s with %s "
			                  "(railwave profile --method fe with this case gives the "
			                  "figures): give a larger --dt, more --damping or a lower "
			                  "speed, or use --method exact",
			                  g->vehicles[c->vehicle].loads.name, f->season,
			                  rw_pa_to_mpa(f->modulus), kmh, msg, dt);
		}
		if (!rw_status_is_input(c->status))
			return diag_fail(
			    d, "sweep case vehicle %s, %s %g MPa, %g km/h: %s; nothing was printed",
			    g->vehicles[c->vehicle].loads.name, f->season, rw_pa_to_mpa(f->modulus),
			    kmh, msg);
		return diag_usage(d, "sweep case vehicle %s, %s %g MPa, %g km/h: %s",
		                  g->vehicles[c->vehicle].loads.name, f->season,
		                  rw_pa_to_mpa(f->modulus), kmh, msg);
	}
	return EXIT_OK;
}

/* A CSV field: quoted when it holds a comma, quote or line break. */
static void sweep_csv_text(textbuf *tb, const char *s)
{
	if (!strpbrk(s, ",\"\n\r")) {
		textbuf_printf(tb, "%s", s);
		return;
	}
	textbuf_printf(tb, "\"");
	for (; *s; s++)
		textbuf_printf(tb, *s == '"' ? "\"\"" : "%c", *s);
	textbuf_printf(tb, "\"");
}

static void sweep_csv_header(textbuf *tb, const sweep_grid *g)
{
	textbuf_printf(tb, "vehicle,season,modulus_MPa,speed_kmh%s",
	               g->monte_carlo ? ",realisation,seed" : "");
	for (int i = 0; i < report_metric_count(); i++)
		textbuf_printf(tb, ",%s", report_metric_key(i));
	if (g->base->model == MODEL_VEHICLE)
		textbuf_printf(tb, ",max_force_kN,min_force_kN,dynamic_factor,contact_loss_s");
	textbuf_putc(tb, '\n');
}

void sweep_csv_row(textbuf *tb, const sweep_grid *g, long u)
{
	const sweep_case *c = &g->cases[u];
	const sweep_foundation *f = &g->foundations[c->foundation];
	sweep_csv_text(tb, g->vehicles[c->vehicle].loads.name);
	textbuf_printf(tb, ",%s,", f->season);
	report_number(tb, rw_pa_to_mpa(f->modulus));
	textbuf_putc(tb, ',');
	report_number(tb, rw_ms_to_kmh(g->speeds[c->speed]));
	if (g->monte_carlo)
		textbuf_printf(tb, ",%ld,%" PRIu64, c->realisation, c->seed);
	for (int i = 0; i < report_metric_count(); i++) {
		textbuf_putc(tb, ',');
		report_number(tb, report_metric_value(&c->metrics, i));
	}
	if (g->base->model == MODEL_VEHICLE) {
		const double v[4] = {rw_n_to_kn(c->ext.max_force), rw_n_to_kn(c->ext.min_force),
		                     c->ext.dynamic_factor, c->ext.contact_loss};
		for (int i = 0; i < 4; i++) {
			textbuf_putc(tb, ',');
			report_number(tb, v[i]);
		}
	}
	textbuf_putc(tb, '\n');
}

/* The first line of a shard's CSV. */
static void sweep_shard_line(textbuf *tb, const sweep_grid *g, const char *fingerprint)
{
	textbuf_printf(tb, "# railwave sweep shard %ld/%ld of %s; units %ld\n", g->shard, g->shards,
	               fingerprint, g->unit_count);
}

void sweep_csv(textbuf *tb, const sweep_grid *g)
{
	sweep_csv_header(tb, g);
	for (long u = g->shard; u < g->unit_count; u += g->shards) {
		if (g->row[u]) {
			textbuf_printf(tb, "%s\n", g->row[u]);
		} else {
			sweep_csv_row(tb, g, u);
		}
	}
}

void sweep_fingerprint(const sweep_opts *o, char out[17])
{
	/* FNV-1a, 64 bits, over the version and the words, each ended by a 0 */
	uint64_t h = 0xcbf29ce484222325u;
	const char *version = rw_version();
	for (const char *p = version;; p++) {
		h = (h ^ (unsigned char)*p) * 0x100000001b3u;
		if (!*p)
			break;
	}
	for (int i = 0; i < o->argc; i++) {
		bool skip = false;
		for (int k = 0; k < o->skip_count; k++)
			skip |= o->skip[k] == i;
		if (skip)
			continue;
		for (const char *p = o->argv[i];; p++) {
			h = (h ^ (unsigned char)*p) * 0x100000001b3u;
			if (!*p)
				break;
		}
	}
	snprintf(out, 17, "%016" PRIx64, h);
}

/* The number of fields of a CSV row (a quoted field may hold commas). */
static int sweep_row_fields(const char *row, size_t len)
{
	int n = 1;
	bool quoted = false;
	for (size_t i = 0; i < len; i++) {
		if (row[i] == '"')
			quoted = !quoted;
		else if (row[i] == ',' && !quoted)
			n++;
		else if (row[i] == '\n' || row[i] == '\r')
			return -1;
	}
	return quoted ? -1 : n;
}

static int sweep_field_count(const sweep_grid *g)
{
	return 4 + (g->monte_carlo ? 2 : 0) + report_metric_count() +
	       (g->base->model == MODEL_VEHICLE ? 4 : 0);
}

/* A journal line of an interrupted run: a unit of this shard not seen
 * yet, with a row of this sweep's shape. */
static bool sweep_restore(void *ctx, long u, const char *row, size_t len)
{
	sweep_grid *g = ctx;
	if (u >= g->unit_count || u % g->shards != g->shard || g->row[u] ||
	    sweep_row_fields(row, len) != sweep_field_count(g))
		return false;
	g->row[u] = strndup(row, len);
	if (!g->row[u])
		return false;
	g->restored[u] = 1;
	return true;
}

/* The numbers of a row after its first `skip` fields (the case's words);
 * returns how many, at most cap. *text_end: where field `skip` starts. */
static int sweep_row_numbers(const char *row, int skip, double *v, int cap, size_t *text_end)
{
	const char *p = row;
	int field = 0;
	bool quoted = false;
	for (; *p && field < skip; p++) {
		if (*p == '"')
			quoted = !quoted;
		else if (*p == ',' && !quoted)
			field++;
	}
	if (text_end)
		*text_end = (size_t)(p - row);
	int n = 0;
	while (n < cap && *p) {
		char *end;
		v[n++] = strtod(p, &end);
		if (*end != ',')
			break;
		p = end + 1;
	}
	return n;
}

/* The case's words: vehicle, season, modulus, speed (the realisation's
 * own two follow in a Monte Carlo sweep). */
#define SWEEP_CASE_FIELDS 4
#define SWEEP_MAX_VALUES  64

/* The numbers the plot draws of a unit restored from the journal, read
 * back from its row (which holds them to the CSV's precision). */
static void sweep_case_from_row(const sweep_grid *g, long u)
{
	sweep_case *c = &g->cases[u];
	double v[SWEEP_MAX_VALUES];
	int n = sweep_row_numbers(g->row[u], SWEEP_CASE_FIELDS + (g->monte_carlo ? 2 : 0), v,
	                          SWEEP_MAX_VALUES, NULL);
	for (int i = 0; i < report_metric_count() && i < n; i++)
		if (strcmp(report_metric_key(i), "max_deflection_mm") == 0)
			c->metrics.max_deflection = rw_mm_to_m(v[i]);
	int k = report_metric_count();
	if (g->base->model == MODEL_VEHICLE && k + 2 < n) {
		c->ext.max_force = rw_kn_to_n(v[k]);
		c->ext.dynamic_factor = v[k + 2];
	}
	c->status = RW_OK;
}

/* --stats: per case, over its realisations, of every value its rows hold
 * (so a recomputation from the CSV gives the same): the mean, the sample
 * standard deviation, the extremes and the design value mean + 2.5 std,
 * the probable maximum of the Russian strength method. */
int sweep_stats_write(const char *path, char *const *rows, long cases, long R,
                      const char *const *keys, int m, diag *d)
{
	static const char *const stat[5] = {"mean", "std", "min", "max", "design"};
	if (m > SWEEP_MAX_VALUES)
		return diag_usage(d, "--stats: %d values a row, more than %d", m, SWEEP_MAX_VALUES);
	textbuf tb;
	textbuf_init(&tb);
	textbuf_printf(&tb, "vehicle,season,modulus_MPa,speed_kmh,realisations");
	for (int j = 0; j < m; j++)
		for (int q = 0; q < 5; q++)
			textbuf_printf(&tb, ",%s_%s", keys[j], stat[q]);
	textbuf_putc(&tb, '\n');
	for (long k = 0; k < cases; k++) {
		double sum[SWEEP_MAX_VALUES] = {0}, lo[SWEEP_MAX_VALUES], hi[SWEEP_MAX_VALUES];
		double v[SWEEP_MAX_VALUES], all[SWEEP_MAX_VALUES];
		size_t words = 0;
		for (long r = 0; r < R; r++) {
			int n =
			    sweep_row_numbers(rows[k * R + r], SWEEP_CASE_FIELDS + 2, v, m, NULL);
			for (int j = 0; j < m; j++) {
				double x = j < n ? v[j] : (double)NAN;
				sum[j] += x;
				lo[j] = r == 0 ? x : fmin(lo[j], x);
				hi[j] = r == 0 ? x : fmax(hi[j], x);
			}
		}
		/* two passes for the variance: no cancellation */
		double ss[SWEEP_MAX_VALUES] = {0};
		for (int j = 0; j < m; j++)
			all[j] = sum[j] / (double)R;
		for (long r = 0; r < R; r++) {
			int n =
			    sweep_row_numbers(rows[k * R + r], SWEEP_CASE_FIELDS + 2, v, m, NULL);
			for (int j = 0; j < m && j < n; j++)
				ss[j] += (v[j] - all[j]) * (v[j] - all[j]);
		}
		/* the case's words as its rows have them, less the trailing comma */
		sweep_row_numbers(rows[k * R], SWEEP_CASE_FIELDS, v, 0, &words);
		textbuf_printf(&tb, "%.*s,%ld", (int)(words > 0 ? words - 1 : 0), rows[k * R], R);
		for (int j = 0; j < m; j++) {
			double sd = sqrt(ss[j] / (double)(R - 1));
			const double out[5] = {all[j], sd, lo[j], hi[j], all[j] + 2.5 * sd};
			for (int q = 0; q < 5; q++) {
				textbuf_putc(&tb, ',');
				report_number(&tb, out[q]);
			}
		}
		textbuf_putc(&tb, '\n');
	}
	int rc = output_file(&tb, path, "--stats", d);
	textbuf_free(&tb);
	return rc;
}

/* --stats of a whole sweep: the metric keys (and the coupled vehicle's). */
static int sweep_stats(const sweep_grid *g, const char *path, diag *d)
{
	const char *keys[SWEEP_MAX_VALUES];
	int m = 0;
	for (int i = 0; i < report_metric_count(); i++)
		keys[m++] = report_metric_key(i);
	static const char *const extra[4] = {"max_force_kN", "min_force_kN", "dynamic_factor",
	                                     "contact_loss_s"};
	for (int i = 0; g->base->model == MODEL_VEHICLE && i < 4; i++)
		keys[m++] = extra[i];
	return sweep_stats_write(path, g->row, g->case_count, g->realisations, keys, m, d);
}

/* The subtitle of the sweep plot: the model and what all cases share. */
static void sweep_plot_subtitle(const sweep_grid *g, char *sub, size_t cap)
{
	const rw_track_def *t = &g->base->track;
	if (g->base->model == MODEL_VEHICLE) {
		snprintf(sub, cap,
		         "coupled vehicle (masses and springs), %s contact, %s support; rail %s, "
		         "damping %g kN\xc2\xb7s/m\xc2\xb2; extremes over %g m after the lead-in",
		         g->base->coupling.contact == RW_CONTACT_HERTZ ? "Hertz" : "linearised",
		         model_law_name(t->support.law), t->rail.name, rw_ns_to_kns(t->damping),
		         g->distance);
	} else if (t->support.law != RW_SUPPORT_LINEAR || t->support.friction > 0.0) {
		snprintf(sub, cap,
		         "constant moving loads, beam on a %s foundation%s; rail %s, damping %g "
		         "kN\xc2\xb7s/m\xc2\xb2, added mass %g kg/m",
		         model_law_name(t->support.law),
		         t->support.friction > 0.0 ? " with dry friction" : "", t->rail.name,
		         rw_ns_to_kns(t->damping), t->added_mass);
	} else {
		snprintf(
		    sub, cap,
		    "constant moving loads, beam on a viscoelastic Winkler foundation; rail %s, "
		    "damping %g kN\xc2\xb7s/m\xc2\xb2, added mass %g kg/m",
		    t->rail.name, rw_ns_to_kns(t->damping), t->added_mass);
	}
}

/* The value of case c that panel p of the plot shows, in its unit; NAN for
 * a case that failed. */
static double sweep_plot_value(const sweep_case *c, int p, bool vehicle)
{
	if (c->status != RW_OK)
		return NAN;
	if (!vehicle || p == 2)
		return rw_m_to_mm(c->metrics.max_deflection);
	return p == 0 ? rw_n_to_kn(c->ext.max_force) : c->ext.dynamic_factor;
}

/* A line's legend: vehicle and foundation (a random one is its range, not
 * a modulus), then what the line is. */
static void sweep_plot_label(const sweep_grid *g, const sweep_case *c, const char *what, char *out,
                             size_t cap)
{
	const sweep_foundation *f = &g->foundations[c->foundation];
	const rw_random *r = &g->base->track.random;
	if (r->enabled)
		snprintf(out, cap, "%s, %g-%g MPa%s", g->vehicles[c->vehicle].loads.name,
		         rw_pa_to_mpa(r->lo), rw_pa_to_mpa(r->hi), what);
	else
		snprintf(out, cap, "%s, %s %g MPa%s", g->vehicles[c->vehicle].loads.name, f->season,
		         rw_pa_to_mpa(f->modulus), what);
}

/* Case k's value in panel p over its realisations: the mean, the sample
 * standard deviation (0 for one) and the largest. */
static void sweep_plot_stats(const sweep_grid *g, long k, int p, bool vehicle, double *mean,
                             double *sd, double *max)
{
	const long R = g->realisations;
	double sum = 0.0, top = -HUGE_VAL, ss = 0.0;
	for (long r = 0; r < R; r++) {
		double v = sweep_plot_value(&g->cases[k * R + r], p, vehicle);
		sum += v;
		top = fmax(top, v);
	}
	*mean = sum / (double)R;
	for (long r = 0; r < R; r++) {
		double v = sweep_plot_value(&g->cases[k * R + r], p, vehicle) - *mean;
		ss += v * v;
	}
	*sd = R > 1 ? sqrt(ss / (double)(R - 1)) : 0.0;
	*max = top;
}

/* --png: max deflection against speed, one line per vehicle and
 * foundation (the paper's Fig. 4); for the coupled vehicle beside the max
 * contact force and the dynamic factor. A Monte Carlo sweep draws each
 * line's mean over the realisations with a band of +/- one standard
 * deviation, and their largest value dashed. Drawn by the renderer's chart
 * code (render_plot_write). */
int sweep_plot(const char *path, const sweep_grid *g, diag *d)
{
	const render_api *rm = renderer_open("--png", d);
	if (!rm)
		return EXIT_RUNTIME;
	const bool vehicle = g->base->model == MODEL_VEHICLE, mc = g->monte_carlo;
	const int panels = vehicle ? 3 : 1, n = g->vehicle_count * g->foundation_count;
	const int per = mc ? 2 * n : n; /* lines a panel: the means, then the maxima */
	const size_t cases = (size_t)g->case_count;
	render_series *series = calloc((size_t)(per * panels), sizeof *series);
	/* the speeds, then per panel: the values (means), lower and upper band, maxima */
	double *xy = malloc(sizeof *xy * cases * (1 + 4 * (size_t)panels));
	if (!series || !xy) {
		free(series);
		free(xy);
		return diag_fail(d, "out of memory for the plot");
	}
	/* the cases are ordered vehicle, foundation, speed: one run per line */
	double *speed = xy;
	for (long k = 0; k < g->case_count; k++)
		speed[k] = rw_ms_to_kmh(g->speeds[g->cases[k * g->realisations].speed]);
	for (int p = 0; p < panels; p++) {
		double *val = xy + cases * (1 + 4 * (size_t)p), *lo = val + cases, *hi = lo + cases,
		       *top = hi + cases;
		for (long k = 0; k < g->case_count; k++) {
			double sd;
			sweep_plot_stats(g, k, p, vehicle, &val[k], &sd, &top[k]);
			lo[k] = val[k] - sd;
			hi[k] = val[k] + sd;
		}
		for (int j = 0; j < n; j++) {
			const long first = (long)j * g->speed_count;
			const sweep_case *c0 = &g->cases[first * g->realisations];
			render_series *s = &series[p * per + j];
			*s = (render_series){.count = g->speed_count,
			                     .x = speed + first,
			                     .y = val + first,
			                     .colour = c0->vehicle,
			                     .dashed = !mc && c0->foundation % 2,
			                     .marker = c0->foundation % 4,
			                     .band_lo = mc ? lo + first : NULL,
			                     .band_hi = mc ? hi + first : NULL};
			sweep_plot_label(g, c0, mc ? ": mean \xc2\xb1 std" : "", s->label,
			                 sizeof s->label);
			if (!mc)
				continue;
			render_series *m = &series[p * per + n + j];
			*m = (render_series){.count = g->speed_count,
			                     .x = speed + first,
			                     .y = top + first,
			                     .colour = c0->vehicle,
			                     .dashed = true,
			                     .marker = 2 + c0->foundation % 2};
			sweep_plot_label(g, c0, ": max", m->label, sizeof m->label);
		}
	}
	char title[320], irr[160], sub[320], err[RENDER_ERROR_CAP] = "";
	render_panel panel[3] = {
	    {"speed, km/h", "max deflection w, mm", series, per, false},
	};
	char what[64] = "";
	if (mc)
		snprintf(what, sizeof what, ", %ld realisations each", g->realisations);
	if (vehicle) {
		report_irregularity_text(g->base, irr, sizeof irr);
		snprintf(title, sizeof title, "Coupled vehicle against speed, time domain%s: %s",
		         what, irr);
		panel[0] =
		    (render_panel){"speed, km/h", "max wheel-rail force, kN", series, per, true};
		panel[1] = (render_panel){"speed, km/h", "dynamic factor (max force / static)",
		                          series + per, per, true};
		panel[2] = (render_panel){"speed, km/h", "max deflection w, mm", series + 2 * per,
		                          per, false};
	} else {
		snprintf(title, sizeof title, "Max rail deflection against speed (%s%s)",
		         mc                          ? "finite elements over a random track"
		         : g->method == METHOD_EXACT ? "exact steady-state solver"
		                                     : "finite-element solver",
		         what);
	}
	sweep_plot_subtitle(g, sub, sizeof sub);
	render_plot_def def = {vehicle ? 2400 : 1600, 1000,   title, sub,
	                       "vehicle, foundation", panels, panel, panels};
	render_status st = rm->plot_write(path, &def, err, sizeof err);
	free(series);
	free(xy);
	return st == RENDER_OK ? EXIT_OK : diag_fail(d, "--png '%s': %s", path, err);
}

/* The grid of the options on the scenario base, checked before any case
 * runs. */
static int sweep_build_grid(const sweep_opts *o, const scenario *base, sweep_grid *g, diag *d)
{
	rw_track track;
	int rc = scenario_track_init(base, &track, d);
	if (rc)
		return rc;
	bool random_only = base->track.random.enabled && base->track.segment_count == 0 &&
	                   base->track.joints.spacing == 0.0;
	if (base->model != MODEL_VEHICLE && !rw_track_is_uniform(&track) &&
	    !(o->has_realisations && random_only))
		return diag_usage(d,
		                  "sweep: track '%s' is not uniform (segments, joints or a random "
		                  "field); a sweep needs uniform track",
		                  base->track_name);
	if (base->model == MODEL_VEHICLE && base->track.random.enabled && !o->has_realisations)
		return diag_usage(d,
		                  "sweep --model vehicle: track '%s' has a random modulus field, "
		                  "which would replace the grid's foundations",
		                  base->track_name);
	if (base->model != MODEL_VEHICLE && o->method == METHOD_EXACT &&
	    !rw_track_is_linear(&track))
		return diag_usage(
		    d,
		    "sweep --method exact with --support %s%s: the exact steady state "
		    "needs a linear support without friction (give --method fe)",
		    model_law_name(base->track.support.law),
		    base->track.support.friction > 0.0 ? " and --support-friction" : "");
	g->base = base;
	g->method = base->model == MODEL_VEHICLE || o->has_realisations ? METHOD_FE : o->method;
	g->distance = o->has_distance ? o->distance : SWEEP_DEFAULT_DISTANCE;
	rc = sweep_build(o, base, g, d);
	if (!rc && base->model == MODEL_VEHICLE)
		rc = sweep_settle_times(g, d);
	if (!rc)
		rc = sweep_check_undamped(g, d);
	if (!rc && (base->model == MODEL_VEHICLE || g->monte_carlo))
		rc = sweep_check_vehicle_runs(g, d);
	return rc;
}

int sweep_parse(int argc, char **argv, sweep_opts *o, bool *help, diag *d)
{
	memset(o, 0, sizeof *o);
	o->argc = argc;
	o->argv = argv;
	scenario_opts_init(&o->scn);
	const opt_group groups[] = {
	    {PHYS_OPTIONS, &o->scn.phys, NULL},
	    {SWEEP_OPTIONS, o, NULL},
	    {VARIATION_OPTIONS, &o->scn.var, SWEEP_VARIATION},
	    {MODEL_OPTIONS, &o->scn.model, NULL},
	    {IRREGULARITY_OPTIONS, &o->scn.irr, NULL},
	};
	int rc = opt_parse("sweep", argc, argv, groups, 5, help, d);
	if (!rc && !*help)
		rc = sweep_conflicts(o, d);
	/* a Monte Carlo sweep's --seed draws its realisations, whatever the
	 * model: with constant loads it is not the coupled model's option */
	o->master_seed = o->scn.irr.seed;
	if (!rc && o->has_realisations && o->scn.model.model != MODEL_VEHICLE)
		o->scn.irr.seed_text = NULL;
	return rc;
}

int sweep_prepare(const sweep_opts *o, sweep_result *res, diag *d)
{
	memset(res, 0, sizeof *res);
	res->base = calloc(1, sizeof *res->base);
	res->grid = calloc(1, sizeof *res->grid);
	if (!res->base || !res->grid)
		return diag_fail(d, "out of memory");
	int rc = scenario_build(&o->scn, res->base, d);
	if (!rc)
		rc = sweep_build_grid(o, res->base, res->grid, d);
	/* where a measured profile ends: every run must stay on it */
	res->grid->profile_lo = res->grid->profile_hi = 0.0;
	const rail_profile *p = &res->base->profile;
	if (!rc && res->base->profile_file && p->count >= 2) {
		res->grid->profile_lo = p->x[0];
		res->grid->profile_hi = p->x[p->count - 1];
	}
	return rc;
}

int sweep_solve(sweep_result *res, diag *d)
{
	sweep_grid *g = res->grid;
	if (g->ranks > 1)
		g->parallel->run(g, 0, g->ranks);
	else
		sweep_run(g);
	return sweep_check(res->grid, d);
}

int sweep_compute(const sweep_opts *o, sweep_result *res, diag *d)
{
	int rc = sweep_prepare(o, res, d);
	return rc ? rc : sweep_solve(res, d);
}

void sweep_result_free(sweep_result *res)
{
	if (res->grid) {
		free(res->grid->speeds);
		free(res->grid->cases);
		for (long u = 0; res->grid->row && u < res->grid->unit_count; u++)
			free(res->grid->row[u]);
		free(res->grid->row);
		free(res->grid->restored);
		for (int i = 0; i < SWEEP_MAX_VEHICLES; i++)
			rw_vehicle_destroy(res->grid->owned[i]);
	}
	free(res->grid);
	if (res->base)
		scenario_free(res->base);
	free(res->base);
	memset(res, 0, sizeof *res);
}

/* Writes the finished sweep to --out or standard output. */
static int sweep_write(const sweep_opts *o, const sweep_grid *g, diag *d)
{
	textbuf tb;
	textbuf_init(&tb);
	if (o->has_shard) {
		char fp[17];
		sweep_fingerprint(o, fp);
		sweep_shard_line(&tb, g, fp);
	}
	sweep_csv(&tb, g);
	int rc = o->out ? output_file(&tb, o->out, "--out", d) : output_stdout(&tb, d);
	textbuf_free(&tb);
	return rc;
}

/* --out FILE names a file that can be replaced (not a device or a pipe):
 * only then is there a journal beside it. */
static bool sweep_out_is_file(const char *path)
{
	struct stat st;
	return stat(path, &st) != 0 ? errno == ENOENT : S_ISREG(st.st_mode);
}

static int sweep_start_journal(const sweep_opts *o, sweep_grid *g, journal *j, bool *created,
                               diag *d)
{
	struct stat st;
	if (o->out && stat(o->out, &st) == 0 && S_ISDIR(st.st_mode))
		return diag_usage(d, "--out '%s': a directory (expected the name of a file)",
		                  o->out);
	if (!o->out || !sweep_out_is_file(o->out)) {
		if (o->resume)
			return diag_usage(d,
			                  "--resume with --out '%s': not a regular file, which has "
			                  "no journal",
			                  o->out);
		return EXIT_OK;
	}
	char fp[17], header[160];
	sweep_fingerprint(o, fp);
	snprintf(header, sizeof header,
	         "# railwave sweep journal of %s; shard %ld/%ld; units %ld\n", fp, g->shard,
	         g->shards, g->unit_count);
	long restored = 0;
	int rc = journal_open(j, o->out, header, o->resume, sweep_restore, g, &restored, d);
	*created = !rc && restored == 0 && !j->existed;
	if (!rc)
		g->journal = j;
	return rc;
}

static int sweep_main(const sweep_parallel *par, int argc, char **argv, int rank, int ranks,
                      diag *d)
{
	sweep_opts o;
	sweep_result res;
	journal j;
	bool help = false;
	memset(&res, 0, sizeof res);
	/* bad input first, then a missing renderer, then the grid runs */
	int rc = sweep_parse(argc, argv, &o, &help, d);
	if (!rc && help && rank == 0)
		sweep_help(stdout);
	else if (!rc && !help)
		rc = sweep_prepare(&o, &res, d);
	/* rank 0's own checks come before the ranks agree, so that a refusal
	 * here (a journal to resume, no renderer) leaves no worker waiting */
	bool journal_new = false;
	if (!rc && !help && rank == 0 && o.png && !renderer_open("--png", d))
		rc = EXIT_RUNTIME;
	if (!rc && !help && rank == 0)
		rc = sweep_start_journal(&o, res.grid, &j, &journal_new, d);
	if (ranks > 1) {
		/* every rank must run this very sweep (an MPMD launch, or another
		 * railwave on some node, would mix sweeps), and none may be left
		 * waiting for one that could not start */
		char fp[17] = "help", why[DIAG_CAP] = "";
		if (!rc && !help)
			sweep_fingerprint(&o, fp);
		int root_rc = 0;
		int job = par->agree(fp, rc, rank, why, sizeof why, &root_rc);
		/* a worker's own failure, unless rank 0 failed too and says it */
		if (rc && rank > 0 && !root_rc) {
			fprintf(stderr, "railwave: rank %d: %s\n", rank, d->msg);
			fflush(stderr);
		}
		if (job && !rc)
			rc = diag_set(d, job, "%s", why);
		if (res.grid) {
			res.grid->ranks = ranks;
			res.grid->parallel = par;
		}
		if (rc && res.grid && res.grid->journal)
			journal_close(res.grid->journal, journal_new); /* refused: as it was */
	}
	if (rc || help || rank > 0) {
		/* a worker computes the units rank 0 hands out, and says nothing:
		 * rank 0 speaks for the job */
		if (!rc && !help)
			par->run(res.grid, rank, ranks);
		sweep_result_free(&res);
		if (rank > 0)
			d->msg[0] = '\0';
		return rc;
	}
	sweep_grid *g = res.grid;
	sweep_progress prog = {isatty(STDERR_FILENO) != 0, 0,   0,
	                       monotonic_seconds(),        0.0, PTHREAD_MUTEX_INITIALIZER};
	for (long u = g->shard; u < g->unit_count; u += g->shards)
		prog.total += g->row[u] == NULL;
	/* a sweep of a few seconds says nothing, unless asked */
	if (o.progress || (prog.tty && prog.total > 1))
		g->progress = &prog;
	stop_signals saved;
	stop_signals_catch(sweep_on_signal, &saved);
	rc = sweep_solve(&res, d);
	if (g->progress && prog.done > 0)
		sweep_progress_show(&prog, true);
	stop_signals_restore(&saved);
	if (sweep_stop) {
		long kept = 0;
		for (long u = g->shard; u < g->unit_count; u += g->shards)
			kept += g->row[u] != NULL;
		int e = g->journal ? journal_close(g->journal, false) : 0;
		if (e)
			rc = diag_fail(
			    d,
			    "interrupted; the journal '%s' could not be written whole (%s): "
			    "its whole lines still count for --resume",
			    j.path, strerror(e));
		else
			rc = g->journal
			         ? diag_fail(
			               d,
			               "interrupted: %ld of %ld units are done and kept in '%s'; "
			               "the same command with --resume goes on from there",
			               kept, (g->unit_count - g->shard + g->shards - 1) / g->shards,
			               j.path)
			         : diag_fail(d, "interrupted; nothing was written");
		sweep_result_free(&res);
		return rc;
	}
	/* the plot from the rows, as printed: an interrupted, resumed or MPI
	 * sweep draws the very numbers an uninterrupted one does */
	for (long u = 0; !rc && o.png && u < g->unit_count; u++)
		if (g->row[u])
			sweep_case_from_row(g, u);
	if (!rc && o.png)
		rc = sweep_plot(o.png, g, d);
	if (!rc && o.stats)
		rc = sweep_stats(g, o.stats, d);
	if (!rc)
		rc = sweep_write(&o, g, d);
	if (g->journal) {
		/* kept when the output failed: its units are still good; once the
		 * output is in place its errors no longer matter */
		(void)journal_close(g->journal, rc == EXIT_OK);
	}
	sweep_result_free(&res);
	return rc;
}

/* Under MPI (a program built with -Dmpi=enabled, launched by mpirun) every
 * rank runs the same sweep: rank 0 hands out the units and writes, the
 * others compute (commands/sweep_mpi.c). The whole command, its parse
 * too, runs between the runner's begin and end. */
static int sweep_command_run(const command_env *env, int argc, char **argv, diag *d)
{
	const sweep_parallel *par = env->parallel;
	int rank = 0, ranks = 1;
	if (!par || !par->begin(&rank, &ranks))
		return sweep_main(NULL, argc, argv, 0, 1, d);
	int rc = sweep_main(par, argc, argv, rank, ranks, d);
	/* rank 0 speaks before any rank leaves: mpirun ends the job as soon as
	 * one exits with a failure, which would cut rank 0's line off */
	if (rank == 0) {
		diag_print(d, stderr);
		fflush(stderr);
		d->msg[0] = d->note[0] = '\0';
	}
	par->end();
	return rc;
}

const command_steps sweep_command = {.run = sweep_command_run};
