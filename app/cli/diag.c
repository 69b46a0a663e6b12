/* railwave app: diagnostics recorded on the way up, printed by main. */
#include "cli/diag.h"

#include <stdarg.h>
#include <string.h>

void diag_init(diag *d)
{
	d->code = EXIT_OK;
	d->msg[0] = '\0';
	d->note[0] = '\0';
}

__attribute__((format(printf, 3, 0))) static int diag_vset(diag *d, int code, const char *fmt,
                                                           va_list ap)
{
	if (d->code == EXIT_OK) {
		vsnprintf(d->msg, sizeof d->msg, fmt, ap);
		/* one line: a value the user gave may hold a line break */
		for (char *p = d->msg; *p; p++)
			if (*p == '\n' || *p == '\r')
				*p = ' ';
		d->code = code;
	}
	return code;
}

int diag_set(diag *d, int code, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vset(d, code, fmt, ap);
	va_end(ap);
	return code;
}

int diag_usage(diag *d, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vset(d, EXIT_USAGE, fmt, ap);
	va_end(ap);
	return EXIT_USAGE;
}

int diag_fail(diag *d, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	diag_vset(d, EXIT_RUNTIME, fmt, ap);
	va_end(ap);
	return EXIT_RUNTIME;
}

void diag_note(diag *d, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(d->note, sizeof d->note, fmt, ap);
	va_end(ap);
}

void diag_print(const diag *d, FILE *f)
{
	if (d->note[0])
		fprintf(f, "%s\n", d->note);
	/* a failure with no message: said elsewhere (an MPI rank whose job
	 * rank 0 speaks for) */
	if (d->code != EXIT_OK && d->msg[0])
		fprintf(f, "railwave: %s\n", d->msg);
}
