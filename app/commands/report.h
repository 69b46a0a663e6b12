/* railwave commands: the names, units and formats of what railwave reports.
 *
 * The metric keys are one table, used by profile's JSON and by sweep's CSV
 * columns, so the two can never disagree on a name or a unit.
 */
#ifndef RAILWAVE_APP_REPORT_H
#define RAILWAVE_APP_REPORT_H

#include "cli/output.h"
#include "railwave/railwave.h"
#include "config/scenario.h"

#include <stdbool.h>

#define REPORT_MODEL                                                                               \
	"constant moving loads on Euler-Bernoulli beam on viscoelastic Winkler foundation"

/* Which model produced a figure: REPORT_MODEL for constant loads on a
 * linear support of today's track (report_track_plain), else a sentence
 * naming the coupled vehicle, its contact, the rail's model and what it
 * rests on: the support's law, a shear layer, the layers and their
 * sleepers (written into text, REPORT_MODEL_TEXT_CAP). */
#define REPORT_MODEL_TEXT_CAP 200
const char *report_model_text(const scenario *s, char *text, size_t cap);
/* True for the track before its structure: an Euler-Bernoulli rail on the
 * Winkler layer, no shear layer. Its reports gain nothing. */
bool report_track_plain(const rw_track_def *t);
/* The track's structure as "key": value lines of the inputs (each followed
 * by ",\n"), none for a plain track: a Timoshenko rail's rail_model,
 * shear_modulus_GPa, shear_coefficient, rail_area_cm2; a shear layer's
 * pasternak_shear_MN; a layered track's sleepers (and sleeper_offset_m when
 * discrete), each layer as used (pad_, ballast_, subgrade_ stiffness_MN_per_m
 * and damping_kNs_per_m or loss_factor; sleeper_mass_kg, ballast_mass_kg),
 * layers_modulus_MPa (the layers' own static modulus, as given) and, when a
 * season or a modulus scaled them, ballast_scaled_from_MN_per_m (and
 * subgrade_scaled_from_MN_per_m): the stiffness the file gave. */
void report_structure_json(textbuf *tb, const scenario *s, const char *indent);

/* The coupled model's irregularities in a few words ("FRA class 4 profile
 * (seed 1), 2 wheel harmonics"; "smooth track and wheels"), for a plot. */
void report_irregularity_text(const scenario *s, char *text, size_t cap);

/* "key": value, lines of a JSON object (followed by ",\n"). */
void report_key_number(textbuf *tb, const char *indent, const char *key, double v);
void report_key_string(textbuf *tb, const char *indent, const char *key, const char *v);

/* The CSV header of profile. */
#define REPORT_PROFILE_HEADER                                                                      \
	"xi_m,w_mm,moment_kNm,foot_stress_MPa,head_stress_MPa,pressure_kN_per_m"

/* How many metric columns, and their keys in order. */
int report_metric_count(void);
const char *report_metric_key(int i);
/* Metric i of m in its user unit. */
double report_metric_value(const rw_metrics *m, int i);
/* True when every metric is finite. */
bool report_metrics_finite(const rw_metrics *m);

/* A number as railwave prints it (CSV and JSON): %.6g, "-0" as "0". */
void report_number(textbuf *tb, double v);

/* The metrics as "key": value lines of a JSON object (no braces), each
 * followed by ",\n". */
void report_metrics_json(textbuf *tb, const rw_metrics *m, const char *indent);
/* The "inputs" object: everything the computation used. element and dt
 * are those the FE solver actually used (ignored for exact). */
void report_inputs_json(textbuf *tb, const scenario *s, scenario_method method, double element,
                        double dt, const char *indent);

#endif
