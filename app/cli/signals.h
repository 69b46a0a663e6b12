/* railwave app: the signals that ask a command to stop.
 *
 * Ctrl-C (SIGINT), kill (SIGTERM), a closed terminal or ssh session
 * (SIGHUP) and Ctrl-\ (SIGQUIT) all mean "stop": a command that writes
 * files catches the four alike, finishes or removes what it is writing
 * and exits 1, so none of them leaves a temporary file behind. A signal
 * the program was started with ignored (nohup, a background job of a
 * script) stays ignored, as the one who started it asked.
 */
#ifndef RAILWAVE_APP_SIGNALS_H
#define RAILWAVE_APP_SIGNALS_H

#include <signal.h>

#define STOP_SIGNAL_COUNT 4

typedef struct stop_signals {
	struct sigaction old[STOP_SIGNAL_COUNT];
} stop_signals;

/* Installs handler (no SA_RESTART: a blocking call returns EINTR) for
 * each stop signal that is not ignored; the previous actions go to saved
 * (may be NULL when they are never restored). */
void stop_signals_catch(void (*handler)(int), stop_signals *saved);
void stop_signals_restore(const stop_signals *saved);
/* Adds the stop signals to set (to block them around a rename). */
void stop_signals_add(sigset_t *set);

#endif
