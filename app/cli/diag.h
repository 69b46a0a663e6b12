/* railwave app: diagnostics, the way every failure travels up to main.
 *
 * Nothing below main prints an error or chooses the exit status by itself:
 * option, configuration and command code fills a diag (the exit status and
 * one line naming the value and what is allowed) and returns the status;
 * main prints it as "railwave: MESSAGE" on standard error. The first
 * failure recorded is the one reported.
 */
#ifndef RAILWAVE_APP_DIAG_H
#define RAILWAVE_APP_DIAG_H

#include <stdio.h>

enum {
	EXIT_OK = 0,
	EXIT_RUNTIME = 1, /* the computation or the output failed */
	EXIT_USAGE = 2,   /* bad usage or bad input */
};

#define DIAG_CAP 8192

typedef struct diag {
	int code;            /* EXIT_OK until a failure is recorded */
	char msg[DIAG_CAP];  /* one line, without the "railwave: " prefix */
	char note[DIAG_CAP]; /* a line for the user that is no failure; "": none */
} diag;

void diag_init(diag *d);
/* Records bad input; returns EXIT_USAGE. */
int diag_usage(diag *d, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Records a runtime failure; returns EXIT_RUNTIME. */
int diag_fail(diag *d, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Records a failure with an explicit status (EXIT_USAGE or EXIT_RUNTIME). */
int diag_set(diag *d, int code, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
/* Records a line for the user that is not a failure (what a run left
 * behind, say), printed as it is after the command; the last one counts. */
void diag_note(diag *d, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* The note, then "railwave: MESSAGE\n" when a failure was recorded, on f
 * (main only). */
void diag_print(const diag *d, FILE *f);

#endif
