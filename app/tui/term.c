/* railwave explorer: the terminal, its colours and its restoration. */
#include "tui/term.h"

#include "cli/signals.h"

#include <curses.h>
#include <langinfo.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>

volatile sig_atomic_t tui_quit_signal = 0;

/* For the crash handler, which may not call into ncurses. */
static struct termios saved_modes;
static volatile sig_atomic_t saved_modes_ok = 0;
static volatile sig_atomic_t screen_active = 0;

static void on_quit_signal(int sig) { tui_quit_signal = sig; }

/* Leaves the alternate screen, resets attributes, shows the cursor and
 * restores the saved modes: what endwin would do, with async-signal-safe
 * calls only. Then the default action (a core dump) happens. */
static void on_crash_signal(int sig)
{
	if (screen_active) {
		/* ?1l and ESC > leave the application cursor and keypad modes
		 * that keypad(TRUE) turned on */
		static const char reset[] = "\033[0m\033[?1049l\033[?25h\033[?1l\033>\r\n";
		ssize_t w = write(STDOUT_FILENO, reset, sizeof reset - 1);
		(void)w;
	}
	if (saved_modes_ok)
		tcsetattr(STDIN_FILENO, TCSANOW, &saved_modes);
	signal(sig, SIG_DFL);
	raise(sig);
}

void tui_term_prepare(void)
{
	if (tcgetattr(STDIN_FILENO, &saved_modes) == 0)
		saved_modes_ok = 1;
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sigemptyset(&sa.sa_mask);
	/* no SA_RESTART: poll returns EINTR */
	stop_signals_catch(on_quit_signal, NULL);
	sa.sa_handler = on_crash_signal;
	sa.sa_flags = (int)SA_RESETHAND;
	sigaction(SIGSEGV, &sa, NULL);
	sigaction(SIGABRT, &sa, NULL);
	sigaction(SIGBUS, &sa, NULL);
	sigaction(SIGFPE, &sa, NULL);
	/* SIGXFSZ is ignored in main: a recording that hits a file-size limit
	 * fails with EFBIG and says so */
}

/* Colours that read on an 8-colour terminal: the eight basic colours on
 * the terminal's own background. */
static void term_colours(tui_term *t)
{
	const char *no = getenv("NO_COLOR");
	t->colour = !(no && no[0]) && has_colors();
	if (!t->colour)
		return;
	start_color();
	use_default_colors();
	init_pair(TUI_PAIR_FE, COLOR_CYAN, -1);
	init_pair(TUI_PAIR_REF, COLOR_BLUE, -1);
	init_pair(TUI_PAIR_MARK, COLOR_YELLOW, -1);
	init_pair(TUI_PAIR_TRAIN, COLOR_RED, -1);
	init_pair(TUI_PAIR_TRACK, COLOR_YELLOW, -1);
	init_pair(TUI_PAIR_BAR, COLOR_BLACK, COLOR_CYAN);
	init_pair(TUI_PAIR_WARN, COLOR_WHITE, COLOR_RED);
	init_pair(TUI_PAIR_LABEL, COLOR_GREEN, -1);
	init_pair(TUI_PAIR_ALT, COLOR_MAGENTA, -1);
}

bool tui_term_open(tui_term *t)
{
	const char *cs = nl_langinfo(CODESET);
	t->utf8 = cs && strcmp(cs, "UTF-8") == 0;
	t->screen = newterm(NULL, stdout, stdin);
	if (!t->screen)
		return false;
	t->open = true;
	screen_active = 1;
	cbreak(); /* Ctrl-C still raises SIGINT, which quits cleanly */
	noecho();
	nonl();
	keypad(stdscr, TRUE);
	nodelay(stdscr, TRUE);
	curs_set(0);
	set_escdelay(25);
	term_colours(t);
	return true;
}

void tui_term_restore(tui_term *t)
{
	if (!t->open)
		return;
	t->open = false;
	curs_set(1);
	endwin();
	delscreen(t->screen);
	t->screen = NULL;
	screen_active = 0;
	if (saved_modes_ok)
		tcsetattr(STDIN_FILENO, TCSANOW, &saved_modes);
}

int tui_attr(const tui_term *t, enum tui_pair pair)
{
	if (t->colour) {
		attr_t a = COLOR_PAIR(pair);
		if (pair == TUI_PAIR_REF)
			a |= A_DIM;
		if (pair == TUI_PAIR_MARK || pair == TUI_PAIR_TRAIN || pair == TUI_PAIR_WARN)
			a |= A_BOLD;
		return (int)a;
	}
	switch (pair) { /* monochrome: attributes only */
	case TUI_PAIR_REF:
		return (int)A_DIM;
	case TUI_PAIR_MARK:
	case TUI_PAIR_TRAIN:
		return (int)A_BOLD;
	case TUI_PAIR_BAR:
	case TUI_PAIR_WARN:
		return (int)A_REVERSE;
	default:
		return (int)A_NORMAL;
	}
}
