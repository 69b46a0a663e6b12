/* railwave sweep: its options, its help and the refusals of their
 * combinations. */
#include "cli/diag.h"
#include "cli/options.h"
#include "commands/sweep_internal.h"
#include "config/scenario.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

/* An option that says where the output goes or how it is shown (--out,
 * --resume, --progress, --png, --stats): left out of the fingerprint,
 * then stored as a flag or a file to write. */
static int sweep_aside_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                             diag *d)
{
	sweep_skip(t, s->flag ? NULL : arg, w->argv);
	return s->flag ? opt_store_flag(t, s, arg, w, d) : opt_store_out_file(t, s, arg, w, d);
}

static int sweep_shard_store(void *t, const opt_spec *s, const char *arg, const opt_words *w,
                             diag *d)
{
	(void)s;
	sweep_opts *o = t;
	sweep_skip(o, arg, w->argv);
	return sweep_shard_option(o, arg, d);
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
    {"png", false, sweep_aside_store, offsetof(sweep_opts, png), OPT_NONE, NULL, NULL},
    OPT_NUMBER("distance", sweep_opts, distance, has_distance, &NUM_SWEEP_DISTANCE),
    {"out", false, sweep_aside_store, offsetof(sweep_opts, out), OPT_NONE, NULL, NULL},
    {"resume", true, sweep_aside_store, offsetof(sweep_opts, resume), OPT_NONE, NULL, NULL},
    {"progress", true, sweep_aside_store, offsetof(sweep_opts, progress), OPT_NONE, NULL, NULL},
    OPT_CUSTOM("shard", sweep_shard_store),
    OPT_CUSTOM("realisations", sweep_realisations_store),
    {"stats", false, sweep_aside_store, offsetof(sweep_opts, stats), OPT_NONE, NULL, NULL},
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
