/* railwave Python module, C side: the batch commands over librailwave.
 *
 * Each function takes the command line's words (the Python side turns
 * keyword arguments into them), so the module parses, validates and
 * computes exactly as the program does and fails with the program's
 * message; the results come back as numpy arrays in the units of the
 * program's columns, computed by the same functions that print them.
 * Numbers are read and written in the C locale whatever the caller's is,
 * as the program does.
 *
 *   _profile(words) -> dict     _run(words, snapshot_time, snapshot_file) -> dict
 *   _sweep(words) -> dict       _help(command) -> str       _model() -> str
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>

#include "cli/diag.h"
#include "cli/output.h"
#include "commands/report.h"
#include "commands/profile.h"
#include "commands/run.h"
#include "commands/sweep.h"
#include "railwave/units.h"
#include "railwave/alloc.h"

#include <locale.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAX_COLUMNS RUN_MAX_COLUMNS

static PyObject *error_base, *input_error, *compute_error;
static locale_t c_locale; /* for the calls, so "0.55" reads as the program reads it */

/* The diag as the exception the program's exit status stands for; a
 * message quoting bytes that are not UTF-8 keeps them as \xNN escapes. */
static PyObject *raise_diag(const diag *d)
{
	PyObject *msg =
	    PyUnicode_DecodeUTF8(d->msg, (Py_ssize_t)strlen(d->msg), "backslashreplace");
	if (msg) {
		PyErr_SetObject(d->code == EXIT_USAGE ? input_error : compute_error, msg);
		Py_DECREF(msg);
	}
	return NULL;
}

/* argv for a command: its name, then the words of a Python list of str,
 * encoded as file names are (so a name from os.fsdecode comes back as its
 * bytes). The bytes objects are kept until words_free. */
typedef struct words {
	int argc;
	char **argv;
	PyObject *keep; /* list of bytes */
} words;

static void words_free(words *w)
{
	rw_free(w->argv);
	Py_XDECREF(w->keep);
}

static bool words_from(const char *command, PyObject *list, words *w)
{
	memset(w, 0, sizeof *w);
	if (!PyList_Check(list)) {
		PyErr_SetString(PyExc_TypeError, "expected a list of str");
		return false;
	}
	Py_ssize_t n = PyList_GET_SIZE(list);
	w->argv = rw_alloc_zero((size_t)n + 2, sizeof *w->argv);
	w->keep = PyList_New(0);
	if (!w->argv || !w->keep) {
		words_free(w);
		PyErr_NoMemory();
		return false;
	}
	w->argv[0] = (char *)command;
	for (Py_ssize_t i = 0; i < n; i++) {
		PyObject *b = PyUnicode_EncodeFSDefault(PyList_GET_ITEM(list, i));
		if (!b || PyList_Append(w->keep, b) < 0) {
			Py_XDECREF(b);
			words_free(w);
			return false;
		}
		Py_DECREF(b);
		char *s;
		Py_ssize_t len;
		PyBytes_AsStringAndSize(b, &s, &len);
		if ((size_t)len != strlen(s)) {
			PyErr_Format(input_error, "'%s...': a value with a NUL character", s);
			words_free(w);
			return false;
		}
		w->argv[i + 1] = s;
	}
	w->argc = (int)n + 1;
	return true;
}

/* The help flag is not for the module: help(railwave.X) shows the text. */
static PyObject *no_help(const char *command)
{
	PyErr_Format(input_error, "%s: --help is for the command line; help(railwave.%s) shows it",
	             command, command);
	return NULL;
}

/* d[key] = value, consuming value; false (with the Python error) on failure. */
static bool put(PyObject *d, const char *key, PyObject *value)
{
	if (!value)
		return false;
	int rc = PyDict_SetItemString(d, key, value);
	Py_DECREF(value);
	return rc == 0;
}

/* Columns of doubles: made together, filled by the caller, then put into a
 * dict; every array not yet put is released on any failure. */
typedef struct columns {
	int n;
	PyObject *arr[MAX_COLUMNS];
	double *data[MAX_COLUMNS];
} columns;

static bool columns_new(columns *c, int n, npy_intp count)
{
	memset(c, 0, sizeof *c);
	c->n = n;
	for (int k = 0; k < n; k++) {
		c->arr[k] = PyArray_SimpleNew(1, &count, NPY_DOUBLE);
		if (!c->arr[k]) {
			for (int j = 0; j < k; j++)
				Py_DECREF(c->arr[j]);
			return false;
		}
		c->data[k] = (double *)PyArray_DATA((PyArrayObject *)c->arr[k]);
	}
	return true;
}

static bool columns_put(columns *c, PyObject *d, const char *const *keys)
{
	bool ok = true;
	for (int k = 0; k < c->n; k++) {
		if (ok)
			ok = put(d, keys[k], c->arr[k]);
		else
			Py_DECREF(c->arr[k]);
	}
	return ok;
}

/* A new dict, or NULL (with the Python error) when out of memory. */
static PyObject *fail(PyObject *d)
{
	Py_XDECREF(d);
	return NULL;
}

/* The metrics as floats in their printed units (full precision). */
static PyObject *metrics_dict(const rw_metrics *m)
{
	PyObject *d = PyDict_New();
	if (!d)
		return NULL;
	for (int i = 0; i < report_metric_count(); i++)
		if (!put(d, report_metric_key(i), PyFloat_FromDouble(report_metric_value(m, i))))
			return fail(d);
	if (!put(d, "lag_wheel", PyLong_FromLong(m->lag_wheel)))
		return fail(d);
	return d;
}

/* The text of a textbuf as str (the JSON the Python side decodes). */
static PyObject *textbuf_str(const textbuf *tb)
{
	if (tb->failed)
		return PyErr_NoMemory();
	return PyUnicode_DecodeUTF8(tb->data ? tb->data : "", (Py_ssize_t)tb->len,
	                            "backslashreplace");
}

static const char *const profile_keys[PROFILE_COLUMNS] = {
    "xi_m", "w_mm", "moment_kNm", "foot_stress_MPa", "head_stress_MPa", "pressure_kN_per_m"};

static PyObject *profile_dict(const profile_result *res)
{
	PyObject *out = PyDict_New();
	columns c;
	if (!out || !columns_new(&c, PROFILE_COLUMNS, res->count))
		return fail(out);
	for (int i = 0; i < res->count; i++) {
		double v[PROFILE_COLUMNS];
		profile_row_values(&res->rows[i], v);
		for (int k = 0; k < PROFILE_COLUMNS; k++)
			c.data[k][i] = v[k];
	}
	if (!columns_put(&c, out, profile_keys))
		return fail(out);
	textbuf tb;
	textbuf_init(&tb);
	profile_json(&tb, res);
	bool ok =
	    put(out, "metrics", metrics_dict(&res->metrics)) && put(out, "json", textbuf_str(&tb));
	textbuf_free(&tb);
	return ok ? out : fail(out);
}

/* What every command does around its own work: the words, the C locale,
 * the parse; NULL with the Python error set when it fails. */
typedef struct call {
	words w;
	diag d;
	locale_t old;
} call;

static bool call_begin(call *c, const char *command, PyObject *list)
{
	if (!words_from(command, list, &c->w))
		return false;
	diag_init(&c->d);
	c->old = uselocale(c_locale);
	return true;
}

static void call_end(call *c)
{
	uselocale(c->old);
	words_free(&c->w);
}

static PyObject *py_profile(PyObject *self, PyObject *args)
{
	PyObject *list;
	call c;
	if (!PyArg_ParseTuple(args, "O", &list) || !call_begin(&c, "profile", list))
		return NULL;
	profile_opts o;
	bool help = false;
	int rc = profile_parse(c.w.argc, c.w.argv, &o, &help, &c.d);
	PyObject *out = NULL;
	if (!rc && help) {
		out = no_help("profile");
	} else if (rc) {
		out = raise_diag(&c.d);
	} else if (o.json) {
		PyErr_SetString(input_error, "--format: the module returns the arrays and the "
		                             "metrics together; leave format out");
	} else {
		profile_result res;
		PyThreadState *ts = PyEval_SaveThread();
		rc = profile_compute(&o, &res, &c.d);
		PyEval_RestoreThread(ts);
		out = rc ? raise_diag(&c.d) : profile_dict(&res);
		profile_result_free(&res);
	}
	call_end(&c);
	return out;
}

static const char *const snapshot_keys[2] = {"x_m", "w_mm"};

/* The CSV's columns, by their headers: t_s, x_m, w_mm and, for the coupled
 * vehicle, the forces and motions; with a summary, its JSON too. */
static PyObject *run_dict(const run_result *res, bool summary)
{
	PyObject *out = PyDict_New();
	columns c;
	if (!out || !columns_new(&c, res->cols, res->count))
		return fail(out);
	for (long i = 0; i < res->count; i++) {
		double v[RUN_MAX_COLUMNS];
		run_row_values(res, i, v);
		for (int k = 0; k < res->cols; k++)
			c.data[k][i] = v[k];
	}
	char names[RUN_MAX_COLUMNS][32];
	const char *keys[RUN_MAX_COLUMNS];
	for (int k = 0; k < res->cols; k++) {
		run_column_name(res, k, names[k], sizeof names[k]);
		keys[k] = names[k];
	}
	if (!columns_put(&c, out, keys))
		return fail(out);
	char model[REPORT_MODEL_TEXT_CAP];
	if (!put(out, "model",
	         PyUnicode_FromString(report_model_text(res->scn, model, sizeof model))))
		return fail(out);
	if (summary) {
		textbuf tb;
		textbuf_init(&tb);
		run_summary_json(&tb, res);
		bool ok = put(out, "summary", textbuf_str(&tb));
		textbuf_free(&tb);
		if (!ok)
			return fail(out);
	}
	if (res->snap) {
		PyObject *snap = PyDict_New();
		if (!snap || !columns_new(&c, 2, res->snap_count))
			return fail(snap), fail(out);
		for (int i = 0; i < res->snap_count; i++) {
			double v[2];
			run_snapshot_values(res, i, v);
			c.data[0][i] = v[0];
			c.data[1][i] = v[1];
		}
		if (!columns_put(&c, snap, snapshot_keys)) {
			Py_DECREF(snap);
			return fail(out);
		}
		if (!put(out, "snapshot", snap))
			return fail(out);
	}
	return out;
}

static PyObject *py_run(PyObject *self, PyObject *args)
{
	PyObject *list;
	const char *snap_t = NULL, *snap_file = NULL;
	call c;
	if (!PyArg_ParseTuple(args, "O|zz", &list, &snap_t, &snap_file) ||
	    !call_begin(&c, "run", list))
		return NULL;
	run_opts o;
	bool help = false;
	int rc = run_parse(c.w.argc, c.w.argv, &o, &help, &c.d);
	if (!rc && !help && snap_t)
		rc = run_set_snapshot(&o, snap_t, snap_file, &c.d);
	PyObject *out = NULL;
	if (!rc && help) {
		out = no_help("run");
	} else if (rc) {
		out = raise_diag(&c.d);
	} else {
		run_result res;
		PyThreadState *ts = PyEval_SaveThread();
		rc = run_compute(&o, &res, &c.d);
		if (!rc)
			rc = run_write(&o, &res, false, &c.d); /* the files asked for, not stdout */
		PyEval_RestoreThread(ts);
		out = rc ? raise_diag(&c.d) : run_dict(&res, o.summary != NULL);
		run_result_free(&res);
	}
	call_end(&c);
	return out;
}

/* Two str columns (vehicle, season), the rest numbers. */
static const char *const sweep_keys[2] = {"modulus_MPa", "speed_kmh"};

static PyObject *sweep_dict(const sweep_grid *g)
{
	PyObject *out = PyDict_New();
	PyObject *veh = PyList_New(g->unit_count), *season = PyList_New(g->unit_count);
	if (!out || !veh || !season) {
		Py_XDECREF(veh);
		Py_XDECREF(season);
		return fail(out);
	}
	for (long k = 0; k < g->unit_count; k++) {
		const sweep_case *c = &g->cases[k];
		PyObject *vn = PyUnicode_DecodeUTF8(
		    g->vehicles[c->vehicle].loads.name,
		    (Py_ssize_t)strlen(g->vehicles[c->vehicle].loads.name), "backslashreplace");
		PyObject *sn = PyUnicode_FromString(g->foundations[c->foundation].season);
		if (!vn || !sn) {
			Py_XDECREF(vn);
			Py_XDECREF(sn);
			Py_DECREF(veh);
			Py_DECREF(season);
			return fail(out);
		}
		PyList_SET_ITEM(veh, k, vn);
		PyList_SET_ITEM(season, k, sn);
	}
	if (!put(out, "vehicle", veh)) {
		Py_DECREF(season);
		return fail(out);
	}
	if (!put(out, "season", season))
		return fail(out);
	columns c;
	if (!columns_new(&c, 2, g->unit_count))
		return fail(out);
	for (long k = 0; k < g->unit_count; k++) {
		c.data[0][k] = rw_pa_to_mpa(g->foundations[g->cases[k].foundation].modulus);
		c.data[1][k] = rw_ms_to_kmh(g->speeds[g->cases[k].speed]);
	}
	if (!columns_put(&c, out, sweep_keys))
		return fail(out);
	if (g->monte_carlo) {
		/* the seeds are 64-bit: as Python ints, not doubles */
		static const char *const mc_keys[1] = {"realisation"};
		if (!columns_new(&c, 1, g->unit_count))
			return fail(out);
		PyObject *seeds = PyList_New(g->unit_count);
		if (!seeds)
			return fail(out);
		for (long k = 0; k < g->unit_count; k++) {
			c.data[0][k] = (double)g->cases[k].realisation;
			PyObject *sd = PyLong_FromUnsignedLongLong(g->cases[k].seed);
			if (!sd) {
				Py_DECREF(seeds);
				return fail(out);
			}
			PyList_SET_ITEM(seeds, k, sd);
		}
		if (!columns_put(&c, out, mc_keys) || !put(out, "seed", seeds))
			return fail(out);
	}
	for (int i = 0; i < report_metric_count(); i++) {
		if (!columns_new(&c, 1, g->unit_count))
			return fail(out);
		for (long k = 0; k < g->unit_count; k++)
			c.data[0][k] = report_metric_value(&g->cases[k].metrics, i);
		const char *key = report_metric_key(i);
		if (!columns_put(&c, out, &key))
			return fail(out);
	}
	if (g->base->model == MODEL_VEHICLE) {
		static const char *const keys[4] = {"max_force_kN", "min_force_kN",
		                                    "dynamic_factor", "contact_loss_s"};
		if (!columns_new(&c, 4, g->unit_count))
			return fail(out);
		for (long k = 0; k < g->unit_count; k++) {
			const run_extremes *e = &g->cases[k].ext;
			c.data[0][k] = rw_n_to_kn(e->max_force);
			c.data[1][k] = rw_n_to_kn(e->min_force);
			c.data[2][k] = e->dynamic_factor;
			c.data[3][k] = e->contact_loss;
		}
		if (!columns_put(&c, out, keys))
			return fail(out);
	}
	char model[REPORT_MODEL_TEXT_CAP];
	if (!put(out, "method", PyUnicode_FromString(scenario_method_name(g->method))) ||
	    !put(out, "model",
	         PyUnicode_FromString(report_model_text(g->base, model, sizeof model))))
		return fail(out);
	return out;
}

static PyObject *py_sweep(PyObject *self, PyObject *args)
{
	PyObject *list;
	call c;
	if (!PyArg_ParseTuple(args, "O", &list) || !call_begin(&c, "sweep", list))
		return NULL;
	sweep_opts o;
	bool help = false;
	int rc = sweep_parse(c.w.argc, c.w.argv, &o, &help, &c.d);
	/* the result is the returned dict: files, journals and shards are the
	 * command line's */
	if (!rc && !help && (o.out || o.resume || o.has_shard || o.progress || o.stats))
		rc = diag_usage(&c.d,
		                "sweep: %s is the command line's (railwave sweep), not the "
		                "Python module's, which returns the table",
		                o.out         ? "out"
		                : o.stats     ? "stats"
		                : o.resume    ? "resume"
		                : o.has_shard ? "shard"
		                              : "progress");
	PyObject *out = NULL;
	if (!rc && help) {
		out = no_help("sweep");
	} else if (rc) {
		out = raise_diag(&c.d);
	} else {
		sweep_result res;
		PyThreadState *ts = PyEval_SaveThread();
		rc = sweep_compute(&o, &res, &c.d);
		if (!rc && o.png)
			rc = sweep_plot(o.png, res.grid, &c.d);
		PyEval_RestoreThread(ts);
		out = rc ? raise_diag(&c.d) : sweep_dict(res.grid);
		sweep_result_free(&res);
	}
	call_end(&c);
	return out;
}

/* The command's --help text, for the docstrings and the keyword check. */
static PyObject *py_help(PyObject *self, PyObject *args)
{
	const char *command;
	if (!PyArg_ParseTuple(args, "s", &command))
		return NULL;
	char *text = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&text, &len);
	if (!f)
		return PyErr_NoMemory();
	if (strcmp(command, "profile") == 0)
		profile_help(f);
	else if (strcmp(command, "run") == 0)
		run_help(f);
	else if (strcmp(command, "sweep") == 0)
		sweep_help(f);
	fclose(f);
	PyObject *s = PyUnicode_FromStringAndSize(text ? text : "", (Py_ssize_t)len);
	free(text); /* open_memstream's, which libc allocated */
	return s;
}

static PyObject *py_model(PyObject *self, PyObject *args)
{
	return PyUnicode_FromString(REPORT_MODEL);
}

static PyMethodDef methods[] = {
    {"_profile", py_profile, METH_VARARGS, "profile(words): the profile command"},
    {"_run", py_run, METH_VARARGS, "run(words, snapshot_time, snapshot_file): the run command"},
    {"_sweep", py_sweep, METH_VARARGS, "sweep(words): the sweep command"},
    {"_help", py_help, METH_VARARGS, "help(command): the command's --help text"},
    {"_model", py_model, METH_NOARGS, "the model constant loads are computed with"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT,
    "railwave._railwave",
    "railwave's commands over librailwave",
    -1,
    methods,
    NULL,
    NULL,
    NULL,
    NULL,
};

/* An exception class of the module, a subclass of base and of also. */
static PyObject *new_error(const char *name, const char *doc, PyObject *base, PyObject *also)
{
	PyObject *bases = also ? PyTuple_Pack(2, base, also) : NULL;
	if (also && !bases)
		return NULL;
	PyObject *e = PyErr_NewExceptionWithDoc(name, doc, also ? bases : base, NULL);
	Py_XDECREF(bases);
	return e;
}

PyMODINIT_FUNC PyInit__railwave(void);

PyMODINIT_FUNC PyInit__railwave(void)
{
	import_array();
	if (!c_locale && !(c_locale = newlocale(LC_ALL_MASK, "C", (locale_t)0)))
		return PyErr_NoMemory();
	PyObject *m = PyModule_Create(&module);
	if (!m)
		return NULL;
	error_base = new_error("railwave.Error",
	                       "A railwave command failed; the message is the command line's.",
	                       PyExc_Exception, NULL);
	input_error = error_base
	                  ? new_error("railwave.InputError",
	                              "Bad input: the command line would exit with status 2.",
	                              error_base, PyExc_ValueError)
	                  : NULL;
	compute_error = error_base
	                    ? new_error("railwave.ComputeError",
	                                "The computation or the output failed: the command line "
	                                "would exit with status 1.",
	                                error_base, PyExc_RuntimeError)
	                    : NULL;
	if (!input_error || !compute_error || PyModule_AddObjectRef(m, "Error", error_base) < 0 ||
	    PyModule_AddObjectRef(m, "InputError", input_error) < 0 ||
	    PyModule_AddObjectRef(m, "ComputeError", compute_error) < 0) {
		Py_DECREF(m);
		return NULL;
	}
	return m;
}
