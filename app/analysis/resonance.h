/* railwave analysis: where a vehicle's run meets its resonances.
 *
 * The periodic excitations of a run, each a wavelength along the track
 * (wheel harmonics, joint, sleeper, bogie base, axle spacing and bogie
 * centres passing); what they can meet, the vehicle's body and bogie modes
 * on rigid track (those of one frequency as one: identical parts) and P2
 * of each distinct wheelset; and the speeds where an excitation's
 * frequency v / wavelength is a target's. `railwave modes` prints it, the
 * explorer's resonance view draws it.
 */
#ifndef RAILWAVE_APP_RESONANCE_H
#define RAILWAVE_APP_RESONANCE_H

#include "railwave/limits.h"
#include "railwave/railwave.h"

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Relative difference below which two frequencies are one: the same mode
 * of identical parts (the sections of a vehicle are not coupled, nor are
 * a bogie's pitch and its body), where the eigenvectors are any mix and
 * their names arbitrary. The modes of the presets that are one differ by
 * 4e-11 at most; those that are not, by 5e-8 (a vehicle's wheelsets
 * bouncing in and out of phase) and more. */
#define RESONANCE_SAME 1e-9
bool resonance_same_frequency(double a, double b);

/* Modes of one frequency in the order of their names ("bogie 2" before
 * "bogie 10"), so that an output does not depend on which mix of them the
 * eigensolver returned. */
void resonance_order_ties(rw_mode *modes, int count);

/* The body and bogie modes as groups of one frequency (the modes first ..
 * last, in order); the wheelset modes, which become P2 once the rail
 * gives, are left out. Returns the groups, at most count. */
typedef struct resonance_group {
	int first, last;
} resonance_group;
int resonance_groups(const rw_mode *modes, int count, resonance_group *out);
/* One name for a group: "bogies 1-4 pitch" for the same motion of
 * numbered parts, "bogies bounce in phase (2 modes)" for one name
 * repeated, else the names one after the other. */
void resonance_group_name(const rw_mode *modes, resonance_group g, char *out, size_t cap);
/* "1-4, 7" for the wheelsets of a mask, numbered from 1. */
void resonance_wheel_list(uint64_t mask, char *buf, size_t cap);

/* P2 of the wheelsets in the mask (bit j: wheelset j, leading first),
 * which share these values: the unsprung mass on one rail and the contact
 * spring linearised at the static wheel load, on beam. */
typedef struct resonance_p2 {
	uint64_t wheels;
	double mass;      /* kg, unsprung, on one rail */
	double load;      /* N, static wheel load */
	double k_contact; /* N/m, Hertz linearised at the load */
	double frequency; /* Hz */
} resonance_p2;
/* One entry per distinct P2 of the vehicle def whose static loads are
 * loads, in the order of their first wheelset (entry 0: the leading
 * wheelset's); returns how many (at most RW_MAX_WHEELS). */
int resonance_p2s(const rw_beam *beam, const rw_vehicle_def *def, const rw_loads *loads,
                  resonance_p2 *out);

typedef enum resonance_kind {
	RESONANCE_HARMONIC, /* of the wheel's circumference, order k */
	RESONANCE_JOINTS,
	RESONANCE_SLEEPERS,
	RESONANCE_BOGIE_BASE,   /* the end axles of a bogie meet one irregularity */
	RESONANCE_AXLE_SPACING, /* bogies of three or more axles */
	RESONANCE_BOGIE_CENTRES,
} resonance_kind;

typedef struct resonance_excitation {
	resonance_kind kind;
	int order;         /* RESONANCE_HARMONIC: k */
	double wavelength; /* m */
} resonance_excitation;

/* The excitations of a run: the wheel harmonics 1..harmonics of a wheel of
 * radius (m; 0: none) and one more of order extra (0: none; the
 * explorer's live one above them), joint passing (joint_spacing m; 0:
 * welded), sleeper passing, and with a formula its bogie base, axle
 * spacing and bogie centres passing (none without). No section passing:
 * the model's sections are not coupled, so no mode feels the wheels of
 * two sections. Returns how many, at most RESONANCE_MAX_EXCITATIONS. */
#define RESONANCE_MAX_EXCITATIONS (RW_HARMONIC_ORDER_MAX + 6)
int resonance_excitations(double radius, int harmonics, int extra, double joint_spacing,
                          double sleeper_spacing, const rw_formula *formula,
                          resonance_excitation *out);

/* The speed, m/s, at which the excitation meets a target of frequency f
 * (Hz): v = f wavelength. */
double resonance_speed(const resonance_excitation *e, double f);

/* Every (excitation, target) whose frequencies meet between vmin and vmax
 * (m/s, the range's own ends included), sorted by speed, then
 * excitation, then target; at most nx x nt into out. Returns how many. */
typedef struct resonance_hit {
	int excitation, target; /* indices into the tables given */
	double speed;           /* m/s */
} resonance_hit;
int resonance_hits(const resonance_excitation *x, int nx, const double *f, int nt, double vmin,
                   double vmax, resonance_hit *out);

#endif
