/* railwave app: buffered output, written whole or not at all. */
#define _GNU_SOURCE
#include "cli/output.h"
#include "railwave/alloc.h"

#include "cli/diag.h"
#include "cli/signals.h"
#include "afile.h"

#include <errno.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void textbuf_init(textbuf *tb)
{
	tb->data = NULL;
	tb->len = 0;
	tb->cap = 0;
	tb->failed = false;
}

void textbuf_free(textbuf *tb)
{
	rw_free(tb->data);
	textbuf_init(tb);
}

/* Makes room for `extra` more bytes plus the terminating NUL. */
static bool textbuf_reserve(textbuf *tb, size_t extra)
{
	if (tb->failed)
		return false;
	if (tb->len + extra + 1 <= tb->cap)
		return true;
	size_t cap = tb->cap ? tb->cap : 4096;
	while (cap < tb->len + extra + 1)
		cap *= 2;
	char *data = rw_realloc_array(tb->data, cap, 1);
	if (!data) {
		tb->failed = true;
		return false;
	}
	tb->data = data;
	tb->cap = cap;
	return true;
}

/* One formatting pass into the free space, which is nearly always enough
 * (tables are built from many short pieces); a second only when it is not. */
void textbuf_printf(textbuf *tb, const char *fmt, ...)
{
	if (!textbuf_reserve(tb, 64))
		return;
	va_list ap;
	va_start(ap, fmt);
	int n = vsnprintf(tb->data + tb->len, tb->cap - tb->len, fmt, ap);
	va_end(ap);
	if (n < 0) {
		tb->failed = true;
		return;
	}
	if ((size_t)n >= tb->cap - tb->len) {
		if (!textbuf_reserve(tb, (size_t)n))
			return;
		va_start(ap, fmt);
		vsnprintf(tb->data + tb->len, (size_t)n + 1, fmt, ap);
		va_end(ap);
	}
	tb->len += (size_t)n;
}

void textbuf_putc(textbuf *tb, char c)
{
	if (!textbuf_reserve(tb, 1))
		return;
	tb->data[tb->len++] = c;
	tb->data[tb->len] = '\0';
}

void textbuf_json_string(textbuf *tb, const char *s)
{
	textbuf_printf(tb, "\"");
	for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
		if (*p == '"' || *p == '\\')
			textbuf_printf(tb, "\\%c", *p);
		else if (*p < 0x20)
			textbuf_printf(tb, "\\u%04x", *p);
		else
			textbuf_printf(tb, "%c", *p);
	}
	textbuf_printf(tb, "\"");
}

int output_stdout(const textbuf *tb, diag *d)
{
	if (tb->failed)
		return diag_fail(d, "out of memory while building the output");
	if (tb->len && fwrite(tb->data, 1, tb->len, stdout) != tb->len)
		return diag_fail(d, "cannot write to standard output: %s", strerror(errno));
	if (fflush(stdout) != 0)
		return diag_fail(d, "cannot write to standard output: %s", strerror(errno));
	return EXIT_OK;
}

static int output_file_blocked(const textbuf *tb, const char *path, const char *what, diag *d)
{
	afile f;
	int e = afile_open(&f, path);
	if (e) {
		char dir[AFILE_PATH];
		afile_dirname(f.target[0] ? f.target : path, dir, sizeof dir);
		if (e == ENAMETOOLONG)
			return diag_fail(d, "%s '%s': path too long", what, path);
		if (e == EISDIR)
			return diag_fail(d, "%s '%s': cannot write: %s", what, path, strerror(e));
		if (f.through)
			return diag_fail(d, "%s '%s': cannot open for writing: %s", what, path,
			                 strerror(e));
		return diag_fail(d, "%s '%s': cannot create a file in '%s': %s", what, path, dir,
		                 strerror(e));
	}
	e = tb->len ? afile_write(&f, tb->data, tb->len) : 0;
	if (e) {
		afile_abort(&f);
		return diag_fail(d, "%s '%s': cannot write: %s", what, path, strerror(e));
	}
	e = afile_commit(&f);
	if (e)
		return diag_fail(d, "%s '%s': cannot write: %s", what, path, strerror(e));
	return EXIT_OK;
}

int output_file(const textbuf *tb, const char *path, const char *what, diag *d)
{
	if (tb->failed)
		return diag_fail(d, "out of memory while building the output for %s '%s'", what,
		                 path);
	/* A stop signal while the temporary file exists would leave it
	 * behind: they wait until it is renamed or removed. */
	sigset_t quit, old;
	sigemptyset(&quit);
	stop_signals_add(&quit);
	pthread_sigmask(SIG_BLOCK, &quit, &old);
	int rc = output_file_blocked(tb, path, what, d);
	pthread_sigmask(SIG_SETMASK, &old, NULL);
	return rc;
}
