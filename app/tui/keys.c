/* railwave explorer: what each key does. */
#include "tui/keys.h"

#include <curses.h>
#include <stdio.h>
#include <string.h>

const char *const tui_help_lines[] = {
    "railwave explorer: keys",
    "  <- / ->    speed -/+ 5 km/h (the set value; the train ramps to it)",
    "  < / >      speed -/+ 1 km/h         PgDn / PgUp   speed -/+ 20 km/h",
    "  s          season: summer -> winter -> custom",
    "  [ / ]      modulus -/+: summer 2, winter 1 MPa steps inside the season's",
    "             range (paper Table 1); custom 2-300 MPa",
    "  a / A      axle load -/+ 5 kN (20-350 kN)         b   next vehicle",
    "  d          damping: 10, 20, 30, 45, 60, 100 kN s/m^2 (zeta = c / c_cr)",
    "  j          rail joints every 25 m on/off",
    "  n          random stiffness on/off: k within +/-40 % of the modulus",
    "  space      pause / run                  .   one time step while paused",
    "  + / -      simulation rate x2 / /2 (1 = real time)",
    "  v          views: the field -> max deflection vs speed (Fig. 4) and w(t)",
    "             under a wheel -> resonance: excitations vs speed, modes, P2",
    "  w / W      next / previous wheel for w(t)     0  reset     q  quit",
    "  r          record the next seconds as PNG frames (--record-*); r stops",
    "The coupled vehicle (masses and springs on the rail, Hertz contact):",
    "  m          model: constant loads <-> coupled vehicle (A, C, D, quarter)",
    "  e          wheel harmonic (eq. 2) on/off    k / K  its order -/+ (1-50)",
    "  u / U      harmonic amplitude -/+ (0.05-10 mm)",
    "  f          wheel flat on the leading wheel on/off",
    "  l / L      flat length -/+ 10 mm (10-500 mm)",
    "  i / I      joint dip -/+ (0 = none to 50 mrad; needs joints, j)",
    "  c / C      FRA class of a random rail profile: none, 6 (best) ... 1",
    "  t          support: linear -> tensionless -> hardening (either model)",
    "",
    "Model: constant wheel loads on an Euler-Bernoulli beam on a viscoelastic",
    "Winkler foundation, solved in time by finite elements (FE); or (m) the",
    "vehicle's bodies, bogies and wheelsets on it through the contact. Faint: the",
    "exact steady state (constant loads) of a uniform beam with the local k and c.",
    "The default track's v_cr is about 2300 km/h; to see the lag and the wave",
    "ahead at train speeds run  railwave tui --track soft  (v_cr about 234 km/h).",
    NULL,
};

const char *const tui_hint_keys[] = {
    "? help",   "q quit",    "r record",  "<-/-> speed", "s season", "[ ] modulus",
    "a/A load", "b vehicle", "d damping", "j joints",    "n random", "spc pause",
    "+/- rate", "v view",    "m model",   "0 reset",     NULL,
};

int tui_help_page_lines(int rows) { return rows - 2 > 1 ? rows - 2 : 1; }

int tui_help_pages(int rows)
{
	int n = 0;
	while (tui_help_lines[n])
		n++;
	int per = tui_help_page_lines(rows);
	return (n + per - 1) / per;
}

/* A change's note goes to the hint bar; a refused change still redraws:
 * the hint bar says why it stopped. */
static unsigned changed(tui_ui *ui, const tui_note *note, bool ok)
{
	(void)ok;
	tui_ui_say(ui, note);
	return TUI_REDRAW;
}

/* `0`: the new solver's clock starts again at 0, so a recording cannot go
 * on; the hint says where its frames are. */
static bool key_reset(tui_model *m, tui_ui *ui, tui_note *note)
{
	bool stopped = tui_record_stop(ui->record, true);
	bool ok = tui_model_reset(m, note);
	if (ok)
		tui_clock_reset(&ui->clock); /* the starting state runs in real time */
	if (ok && stopped) {
		size_t len = strlen(note->text);
		snprintf(note->text + len, sizeof note->text - len,
		         "; recording stopped, frames in %s", tui_record_dir(ui->record));
	}
	return ok;
}

unsigned tui_key(tui_model *m, tui_ui *ui, int key)
{
	tui_note note = {"", false};
	if (key == KEY_RESIZE)
		return TUI_RELAYOUT | TUI_REDRAW;
	if (ui->help && key != ERR) {
		/* ? and space turn a long help's pages; any other key closes it */
		if ((key == '?' || key == ' ') && ui->help_page + 1 < tui_help_pages(LINES)) {
			ui->help_page++;
			return TUI_REDRAW;
		}
		ui->help = false; /* q still quits */
		if (key != 'q' && key != 'Q')
			return TUI_REDRAW;
	}
	switch (key) {
	case 'q':
	case 'Q':
		return TUI_QUIT;
	case KEY_RIGHT:
		return changed(ui, &note, tui_model_speed_step(m, 5.0, &note));
	case KEY_LEFT:
		return changed(ui, &note, tui_model_speed_step(m, -5.0, &note));
	case '>':
		return changed(ui, &note, tui_model_speed_step(m, 1.0, &note));
	case '<':
		return changed(ui, &note, tui_model_speed_step(m, -1.0, &note));
	case KEY_PPAGE:
		return changed(ui, &note, tui_model_speed_step(m, 20.0, &note));
	case KEY_NPAGE:
		return changed(ui, &note, tui_model_speed_step(m, -20.0, &note));
	case 's':
	case 'S':
		return changed(ui, &note, tui_model_season_next(m, &note));
	case '[':
		return changed(ui, &note, tui_model_modulus_step(m, -1, &note));
	case ']':
		return changed(ui, &note, tui_model_modulus_step(m, +1, &note));
	case 'a':
		return changed(ui, &note, tui_model_axle_step(m, -1, &note));
	case 'A':
		return changed(ui, &note, tui_model_axle_step(m, +1, &note));
	case 'b':
	case 'B':
		return changed(ui, &note, tui_model_vehicle_next(m, &note));
	case 'd':
	case 'D':
		return changed(ui, &note, tui_model_damping_next(m, &note));
	case 'j':
	case 'J':
		return changed(ui, &note, tui_model_joints_toggle(m, &note));
	case 'n':
	case 'N':
		return changed(ui, &note, tui_model_random_toggle(m, &note));
	case ' ':
		tui_clock_pause_toggle(&ui->clock, &note);
		return changed(ui, &note, true);
	case '.':
		if (!ui->clock.paused) {
			tui_ui_hint(ui, true, ". steps only while paused (space pauses)");
			return TUI_REDRAW;
		}
		return TUI_STEP | TUI_REDRAW;
	case '+':
	case '=':
		return changed(ui, &note, tui_clock_rate_step(&ui->clock, +1, &note));
	case '-':
	case '_':
		return changed(ui, &note, tui_clock_rate_step(&ui->clock, -1, &note));
	case '0':
		return changed(ui, &note, key_reset(m, ui, &note));
	case 'r':
	case 'R':
		return changed(ui, &note, tui_record_toggle(ui->record, m, &note));
	case 'v':
	case 'V':
		ui->view = (ui->view + 1) % TUI_VIEWS;
		return TUI_REDRAW | TUI_RELAYOUT;
	case 'm':
	case 'M':
		return changed(ui, &note, tui_model_coupled_toggle(m, &note));
	case 'e':
	case 'E':
		return changed(ui, &note, tui_model_harmonic_toggle(m, &note));
	case 'k':
		return changed(ui, &note, tui_model_harmonic_order(m, -1, &note));
	case 'K':
		return changed(ui, &note, tui_model_harmonic_order(m, +1, &note));
	case 'u':
		return changed(ui, &note, tui_model_harmonic_amplitude(m, -1, &note));
	case 'U':
		return changed(ui, &note, tui_model_harmonic_amplitude(m, +1, &note));
	case 'f':
	case 'F':
		return changed(ui, &note, tui_model_flat_toggle(m, &note));
	case 'l':
		return changed(ui, &note, tui_model_flat_length(m, -1, &note));
	case 'L':
		return changed(ui, &note, tui_model_flat_length(m, +1, &note));
	case 'i':
		return changed(ui, &note, tui_model_dip_step(m, -1, &note));
	case 'I':
		return changed(ui, &note, tui_model_dip_step(m, +1, &note));
	case 'c':
		return changed(ui, &note, tui_model_fra_step(m, +1, &note));
	case 'C':
		return changed(ui, &note, tui_model_fra_step(m, -1, &note));
	case 't':
	case 'T':
		return changed(ui, &note, tui_model_support_next(m, &note));
	case 'w':
		return changed(ui, &note, tui_model_wheel_next(m, +1, &note));
	case 'W':
		return changed(ui, &note, tui_model_wheel_next(m, -1, &note));
	case '?':
	case 'h':
	case KEY_F(1):
		ui->help = true;
		ui->help_page = 0;
		return TUI_REDRAW;
	case 12: /* Ctrl-L: repaint everything */
		return TUI_RELAYOUT | TUI_REDRAW;
	default:
		return TUI_NONE;
	}
}
