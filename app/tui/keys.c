/* railwave explorer: the key table, its actions and the help it writes. */
#include "tui/keys.h"

#include <assert.h>
#include <curses.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#define N_OF(a) ((int)(sizeof(a) / sizeof((a)[0])))

/* km/h a speed key changes the set speed by */
#define SPEED_STEP 5
#define SPEED_FINE 1
#define SPEED_FAST 20

/* The numbers the help states, each from where the model keeps it. */
enum help_value {
	V_NONE,
	V_SPEED_STEP,
	V_SPEED_FINE,
	V_SPEED_FAST,
	V_CUSTOM_MIN,
	V_CUSTOM_MAX,
	V_AXLE_STEP,
	V_AXLE_MIN,
	V_AXLE_MAX,
	V_JOINT_SPACING,
	V_RANDOM_PERCENT,
	V_ORDER_MAX,
	V_FLAT_STEP,
	V_FLAT_MIN,
	V_FLAT_MAX,
	V_DIP_MAX,
	V_SUMMER_STEP,
	V_WINTER_STEP,
	V_RATE_STEP,
	V_AMPLITUDE_MIN,
	V_AMPLITUDE_MAX,
	V_FRA_BEST,
	V_DAMPING_LIST, /* the whole list, "10, 20, ..." */
	V_COUNT
};

/* What an action is given: the model, the user interface's state, the
 * key's argument in the table, and a note for the model's answer (the
 * hint bar shows it). */
typedef struct key_ctx {
	tui_model *m;
	tui_ui *ui;
	int arg;
	tui_note note;
} key_ctx;

/* Returns the screen's reaction, a set of enum tui_action. */
typedef unsigned (*key_action)(key_ctx *k);

#define KEYS_PER_ROW 4

/* One row of the key table: its keys, each with the argument its action
 * gets, and what the help says of them. */
typedef struct key_row {
	key_action act; /* NULL: a heading of the help */
	struct {
		int key; /* ncurses code; 0 ends the list */
		int arg;
	} on[KEYS_PER_ROW];
	const char *label; /* the keys as the help writes them; NULL: not in it */
	const char *text;  /* what they do: each '#' is the next of values;
	                      after '\n' the text goes on under itself */
	enum help_value values[4];
	int beside; /* 0: a line of its own; else on the row before's, from this column */
	int gap;    /* beside: blanks between the label and the text */
} key_row;

/* The actions. A model change is told in the note, also a refusal: the
 * hint bar says why the value stopped. */
static unsigned act_quit(key_ctx *k) { return TUI_QUIT; }

static unsigned act_speed(key_ctx *k)
{
	tui_model_speed_step(k->m, k->arg, &k->note);
	return TUI_REDRAW;
}

static unsigned act_season(key_ctx *k)
{
	tui_model_season_next(k->m, &k->note);
	return TUI_REDRAW;
}

static unsigned act_modulus(key_ctx *k)
{
	tui_model_modulus_step(k->m, k->arg, &k->note);
	return TUI_REDRAW;
}

static unsigned act_axle(key_ctx *k)
{
	tui_model_axle_step(k->m, k->arg, &k->note);
	return TUI_REDRAW;
}

static unsigned act_vehicle(key_ctx *k)
{
	tui_model_vehicle_next(k->m, &k->note);
	return TUI_REDRAW;
}

static unsigned act_damping(key_ctx *k)
{
	tui_model_damping_next(k->m, &k->note);
	return TUI_REDRAW;
}

static unsigned act_joints(key_ctx *k)
{
	tui_model_joints_toggle(k->m, &k->note);
	return TUI_REDRAW;
}

static unsigned act_random(key_ctx *k)
{
	tui_model_random_toggle(k->m, &k->note);
	return TUI_REDRAW;
}

static unsigned act_pause(key_ctx *k)
{
	tui_clock_pause_toggle(&k->ui->clock, &k->note);
	return TUI_REDRAW;
}

static unsigned act_step(key_ctx *k)
{
	if (!k->ui->clock.paused) {
		tui_ui_hint(k->ui, true, ". steps only while paused (space pauses)");
		return TUI_REDRAW;
	}
	return TUI_STEP | TUI_REDRAW;
}

static unsigned act_rate(key_ctx *k)
{
	tui_clock_rate_step(&k->ui->clock, k->arg, &k->note);
	return TUI_REDRAW;
}

static unsigned act_view(key_ctx *k)
{
	k->ui->view = (k->ui->view + 1) % TUI_VIEWS;
	return TUI_REDRAW | TUI_RELAYOUT;
}

static unsigned act_wheel(key_ctx *k)
{
	tui_model_wheel_next(k->m, k->arg, &k->note);
	return TUI_REDRAW;
}

/* `0`: the new solver's clock starts again at 0, so a recording cannot go
 * on; the hint says where its frames are. */
static unsigned act_reset(key_ctx *k)
{
	bool stopped = tui_record_stop(k->ui->record, true);
	if (!tui_model_reset(k->m, &k->note))
		return TUI_REDRAW;
	tui_clock_reset(&k->ui->clock); /* the starting state runs in real time */
	if (stopped) {
		size_t len = strlen(k->note.text);
		snprintf(k->note.text + len, sizeof k->note.text - len,
		         "; recording stopped, frames in %s", tui_record_dir(k->ui->record));
	}
	return TUI_REDRAW;
}

static unsigned act_record(key_ctx *k)
{
	tui_record_toggle(k->ui->record, k->m, &k->note);
	return TUI_REDRAW;
}

static unsigned act_coupled(key_ctx *k)
{
	tui_model_coupled_toggle(k->m, &k->note);
	return TUI_REDRAW;
}

static unsigned act_harmonic(key_ctx *k)
{
	tui_model_harmonic_toggle(k->m, &k->note);
	return TUI_REDRAW;
}

static unsigned act_order(key_ctx *k)
{
	tui_model_harmonic_order(k->m, k->arg, &k->note);
	return TUI_REDRAW;
}

static unsigned act_amplitude(key_ctx *k)
{
	tui_model_harmonic_amplitude(k->m, k->arg, &k->note);
	return TUI_REDRAW;
}

static unsigned act_flat(key_ctx *k)
{
	tui_model_flat_toggle(k->m, &k->note);
	return TUI_REDRAW;
}

static unsigned act_flat_length(key_ctx *k)
{
	tui_model_flat_length(k->m, k->arg, &k->note);
	return TUI_REDRAW;
}

static unsigned act_dip(key_ctx *k)
{
	tui_model_dip_step(k->m, k->arg, &k->note);
	return TUI_REDRAW;
}

static unsigned act_fra(key_ctx *k)
{
	tui_model_fra_step(k->m, k->arg, &k->note);
	return TUI_REDRAW;
}

static unsigned act_support(key_ctx *k)
{
	tui_model_support_next(k->m, &k->note);
	return TUI_REDRAW;
}

static unsigned act_help(key_ctx *k)
{
	k->ui->help.shown = true;
	k->ui->help.page = 0;
	return TUI_REDRAW;
}

static unsigned act_repaint(key_ctx *k) { return TUI_RELAYOUT | TUI_REDRAW; }

/* The keys, in the help's order; a key's arguments are steps (km/h for the
 * speed) or directions. */
static const key_row key_table[] = {
    {.text = "railwave explorer: keys"},
    {.act = act_speed,
     .on = {{KEY_LEFT, -SPEED_STEP}, {KEY_RIGHT, SPEED_STEP}},
     .label = "<- / ->",
     .text = "speed -/+ # km/h (the set value; the train ramps to it)",
     .values = {V_SPEED_STEP}},
    {.act = act_speed,
     .on = {{'<', -SPEED_FINE}, {'>', SPEED_FINE}},
     .label = "< / >",
     .text = "speed -/+ # km/h",
     .values = {V_SPEED_FINE}},
    {.act = act_speed,
     .on = {{KEY_NPAGE, -SPEED_FAST}, {KEY_PPAGE, SPEED_FAST}},
     .label = "PgDn / PgUp",
     .text = "speed -/+ # km/h",
     .values = {V_SPEED_FAST},
     .beside = 38,
     .gap = 3},
    {.act = act_season,
     .on = {{'s', 0}, {'S', 0}},
     .label = "s",
     .text = "season: summer -> winter -> custom"},
    {.act = act_modulus,
     .on = {{'[', -1}, {']', +1}},
     .label = "[ / ]",
     .text = "modulus -/+: summer #, winter # MPa steps inside the season's\n"
             "range (paper Table 1); custom #-# MPa",
     .values = {V_SUMMER_STEP, V_WINTER_STEP, V_CUSTOM_MIN, V_CUSTOM_MAX}},
    {.act = act_axle,
     .on = {{'a', -1}, {'A', +1}},
     .label = "a / A",
     .text = "axle load -/+ # kN (#-# kN)",
     .values = {V_AXLE_STEP, V_AXLE_MIN, V_AXLE_MAX}},
    {.act = act_vehicle,
     .on = {{'b', 0}, {'B', 0}},
     .label = "b",
     .text = "next vehicle",
     .beside = 52,
     .gap = 3},
    {.act = act_damping,
     .on = {{'d', 0}, {'D', 0}},
     .label = "d",
     .text = "damping: # kN s/m^2 (zeta = c / c_cr)",
     .values = {V_DAMPING_LIST}},
    {.act = act_joints,
     .on = {{'j', 0}, {'J', 0}},
     .label = "j",
     .text = "rail joints every # m on/off",
     .values = {V_JOINT_SPACING}},
    {.act = act_random,
     .on = {{'n', 0}, {'N', 0}},
     .label = "n",
     .text = "random stiffness on/off: k within +/-# % of the modulus",
     .values = {V_RANDOM_PERCENT}},
    {.act = act_pause, .on = {{' ', 0}}, .label = "space", .text = "pause / run"},
    {.act = act_step,
     .on = {{'.', 0}},
     .label = ".",
     .text = "one time step while paused",
     .beside = 42,
     .gap = 3},
    {.act = act_rate,
     .on = {{'+', +1}, {'=', +1}, {'-', -1}, {'_', -1}},
     .label = "+ / -",
     .text = "simulation rate x# / /# (1 = real time)",
     .values = {V_RATE_STEP, V_RATE_STEP}},
    {.act = act_view,
     .on = {{'v', 0}, {'V', 0}},
     .label = "v",
     .text = "views: the field -> max deflection vs speed (Fig. 4) and w(t)\n"
             "under a wheel -> resonance: excitations vs speed, modes, P2"},
    {.act = act_wheel,
     .on = {{'w', +1}, {'W', -1}},
     .label = "w / W",
     .text = "next / previous wheel for w(t)"},
    {.act = act_reset, .on = {{'0', 0}}, .label = "0", .text = "reset", .beside = 48, .gap = 2},
    {.act = act_quit,
     .on = {{'q', 0}, {'Q', 0}},
     .label = "q",
     .text = "quit",
     .beside = 61,
     .gap = 2},
    {.act = act_record,
     .on = {{'r', 0}, {'R', 0}},
     .label = "r",
     .text = "record the next seconds as PNG frames (--record-*); r stops"},
    {.text = "The coupled vehicle (masses and springs on the rail, Hertz contact):"},
    {.act = act_coupled,
     .on = {{'m', 0}, {'M', 0}},
     .label = "m",
     .text = "model: constant loads <-> coupled vehicle (A, C, D, quarter)"},
    {.act = act_harmonic,
     .on = {{'e', 0}, {'E', 0}},
     .label = "e",
     .text = "wheel harmonic (eq. 2) on/off"},
    {.act = act_order,
     .on = {{'k', -1}, {'K', +1}},
     .label = "k / K",
     .text = "its order -/+ (1-#)",
     .values = {V_ORDER_MAX},
     .beside = 46,
     .gap = 2},
    {.act = act_amplitude,
     .on = {{'u', -1}, {'U', +1}},
     .label = "u / U",
     .text = "harmonic amplitude -/+ (#-# mm)",
     .values = {V_AMPLITUDE_MIN, V_AMPLITUDE_MAX}},
    {.act = act_flat,
     .on = {{'f', 0}, {'F', 0}},
     .label = "f",
     .text = "wheel flat on the leading wheel on/off"},
    {.act = act_flat_length,
     .on = {{'l', -1}, {'L', +1}},
     .label = "l / L",
     .text = "flat length -/+ # mm (#-# mm)",
     .values = {V_FLAT_STEP, V_FLAT_MIN, V_FLAT_MAX}},
    {.act = act_dip,
     .on = {{'i', -1}, {'I', +1}},
     .label = "i / I",
     .text = "joint dip -/+ (0 = none to # mrad; needs joints, j)",
     .values = {V_DIP_MAX}},
    {.act = act_fra,
     .on = {{'c', +1}, {'C', -1}},
     .label = "c / C",
     .text = "FRA class of a random rail profile: none, # (best) ... 1",
     .values = {V_FRA_BEST}},
    {.act = act_support,
     .on = {{'t', 0}, {'T', 0}},
     .label = "t",
     .text = "support: linear -> tensionless -> hardening (either model)"},
    /* not in the help */
    {.act = act_help, .on = {{'?', 0}, {'h', 0}, {KEY_F(1), 0}}},
    {.act = act_repaint, .on = {{12, 0}}}, /* Ctrl-L */
};

/* After the keys, what the help says of the model. */
static const char *const help_model[] = {
    "",
    "Model: constant wheel loads on an Euler-Bernoulli beam on a viscoelastic",
    "Winkler foundation, solved in time by finite elements (FE); or (m) the",
    "vehicle's bodies, bogies and wheelsets on it through the contact. Faint: the",
    "exact steady state (constant loads) of a uniform beam with the local k and c.",
    "The default track's v_cr is about 2300 km/h; to see the lag and the wave",
    "ahead at train speeds run  railwave tui --track soft  (v_cr about 234 km/h).",
};

/* The hint bar's own list, in its order: it keeps the most wanted keys
 * when the bar is short. */
const char *const tui_hint_keys[] = {
    "? help",   "q quit",    "r record",  "<-/-> speed", "s season", "[ ] modulus",
    "a/A load", "b vehicle", "d damping", "j joints",    "n random", "spc pause",
    "+/- rate", "v view",    "m model",   "0 reset",     NULL,
};

unsigned tui_key(tui_model *m, tui_ui *ui, int key)
{
	if (key == KEY_RESIZE)
		return TUI_RELAYOUT | TUI_REDRAW;
	if (ui->help.shown && key != ERR) {
		/* ? and space turn a long help's pages; any other key closes it */
		if ((key == '?' || key == ' ') &&
		    ui->help.page + 1 < tui_help_pages(&ui->help, LINES)) {
			ui->help.page++;
			return TUI_REDRAW;
		}
		ui->help.shown = false; /* q still quits */
		if (key != 'q' && key != 'Q')
			return TUI_REDRAW;
	}
	for (int i = 0; i < N_OF(key_table); i++) {
		const key_row *r = &key_table[i];
		for (int j = 0; j < KEYS_PER_ROW && r->on[j].key; j++) {
			if (r->on[j].key != key)
				continue;
			key_ctx k = {m, ui, r->on[j].arg, {"", false}};
			unsigned flags = r->act(&k);
			tui_ui_say(ui, &k.note);
			return flags;
		}
	}
	return TUI_NONE;
}

/* The help's next line. */
static void help_add(tui_help_overlay *h, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void help_add(tui_help_overlay *h, const char *fmt, ...)
{
	assert(h->count < TUI_HELP_LINES);
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(h->line[h->count++], TUI_HELP_COLS, fmt, ap);
	va_end(ap);
}

/* A row's text with its numbers in place of the '#'. */
static void help_text(const key_row *r, const double *value, char *out, size_t cap)
{
	size_t len = 0;
	int next = 0;
	for (const char *s = r->text; *s && len + 1 < cap; s++) {
		if (*s != '#') {
			out[len++] = *s;
			continue;
		}
		assert(next < N_OF(r->values) && r->values[next] != V_NONE);
		const int v = r->values[next++];
		for (int i = 0; i < (v == V_DAMPING_LIST ? TUI_DAMPING_STEPS : 1); i++) {
			int n = snprintf(out + len, cap - len, "%s%g", i ? ", " : "",
			                 v == V_DAMPING_LIST ? tui_damping_steps_kns[i] : value[v]);
			if (n > 0)
				len = len + (size_t)n < cap ? len + (size_t)n : cap - 1;
		}
	}
	out[len] = '\0';
	assert(next == N_OF(r->values) || r->values[next] == V_NONE); /* one '#' each */
}

/* Label and text at 2 and 13 columns in; continuation lines under the text. */
#define HELP_LABEL_W 11

/* A row's lines of the help (text: its text, the numbers in): a heading as
 * it is, keys with their label, or beside those of the row before. */
static void help_row(tui_help_overlay *h, const key_row *r, char *text)
{
	if (!r->label) {
		help_add(h, "%s", text);
		return;
	}
	if (r->beside) {
		assert(h->count > 0);
		char *line = h->line[h->count - 1];
		size_t len = strlen(line);
		assert(len < (size_t)r->beside); /* a blank at least before it */
		snprintf(line + len, TUI_HELP_COLS - len, "%*s%s%*s%s", r->beside - (int)len, "",
		         r->label, r->gap, "", text);
		return;
	}
	const char *label = r->label;
	for (char *s = text, *next; s; s = next, label = "") {
		if ((next = strchr(s, '\n')))
			*next++ = '\0';
		help_add(h, "  %-*s%s", HELP_LABEL_W, label, s);
	}
}

void tui_help_build(tui_help_overlay *h)
{
	const double value[V_COUNT] = {
	    [V_SPEED_STEP] = SPEED_STEP,
	    [V_SPEED_FINE] = SPEED_FINE,
	    [V_SPEED_FAST] = SPEED_FAST,
	    [V_CUSTOM_MIN] = TUI_CUSTOM_MIN_MPA,
	    [V_CUSTOM_MAX] = TUI_CUSTOM_MAX_MPA,
	    [V_AXLE_STEP] = TUI_AXLE_LOAD_STEP,
	    [V_AXLE_MIN] = TUI_AXLE_LOAD_MIN_KN,
	    [V_AXLE_MAX] = TUI_AXLE_LOAD_MAX_KN,
	    [V_JOINT_SPACING] = TUI_JOINT_SPACING,
	    [V_RANDOM_PERCENT] = 100.0 * TUI_RANDOM_SPREAD,
	    [V_ORDER_MAX] = TUI_HARMONIC_MAX_ORDER,
	    [V_FLAT_STEP] = TUI_FLAT_STEP_MM,
	    [V_FLAT_MIN] = TUI_FLAT_MIN_MM,
	    [V_FLAT_MAX] = TUI_FLAT_MAX_MM,
	    [V_DIP_MAX] = TUI_DIP_MAX_MRAD,
	    [V_SUMMER_STEP] = TUI_SUMMER_STEP_MPA,
	    [V_WINTER_STEP] = TUI_WINTER_STEP_MPA,
	    [V_RATE_STEP] = TUI_RATE_STEP,
	    [V_AMPLITUDE_MIN] = tui_amplitude_steps_mm[0],
	    [V_AMPLITUDE_MAX] = tui_amplitude_steps_mm[TUI_AMPLITUDE_STEPS - 1],
	    [V_FRA_BEST] = RW_FRA_CLASS_MAX,
	};
	h->count = 0;
	for (int i = 0; i < N_OF(key_table); i++) {
		char text[4 * TUI_HELP_COLS]; /* all its lines */
		if (!key_table[i].text)
			continue; /* a key the help does not name */
		help_text(&key_table[i], value, text, sizeof text);
		help_row(h, &key_table[i], text);
	}
	for (int i = 0; i < N_OF(help_model); i++)
		help_add(h, "%s", help_model[i]);
}

int tui_help_page_lines(int rows) { return rows - 2 > 1 ? rows - 2 : 1; }

int tui_help_pages(const tui_help_overlay *h, int rows)
{
	int per = tui_help_page_lines(rows);
	return (h->count + per - 1) / per;
}
