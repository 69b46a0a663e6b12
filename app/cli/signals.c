/* railwave app: the signals that ask a command to stop. */
#include "cli/signals.h"

#include <string.h>

static const int stop_signal[STOP_SIGNAL_COUNT] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

void stop_signals_catch(void (*handler)(int), stop_signals *saved)
{
	struct sigaction sa;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = handler;
	sigemptyset(&sa.sa_mask);
	for (int i = 0; i < STOP_SIGNAL_COUNT; i++) {
		struct sigaction old;
		sigaction(stop_signal[i], NULL, &old);
		if (saved)
			saved->old[i] = old;
		if (old.sa_handler != SIG_IGN)
			sigaction(stop_signal[i], &sa, NULL);
	}
}

void stop_signals_restore(const stop_signals *saved)
{
	for (int i = 0; i < STOP_SIGNAL_COUNT; i++)
		sigaction(stop_signal[i], &saved->old[i], NULL);
}

void stop_signals_add(sigset_t *set)
{
	for (int i = 0; i < STOP_SIGNAL_COUNT; i++)
		sigaddset(set, stop_signal[i]);
}
