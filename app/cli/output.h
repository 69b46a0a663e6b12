/* railwave app: output that is whole or absent.
 *
 * Every command renders its complete output into a text buffer first and
 * writes it only when nothing can fail any more, so an error never leaves
 * half a table on the screen or in a file. Files go through the one
 * writer of whole-or-absent files (common/afile.h).
 */
#ifndef RAILWAVE_APP_OUTPUT_H
#define RAILWAVE_APP_OUTPUT_H

#include "cli/diag.h"

#include <stdbool.h>
#include <stddef.h>

typedef struct textbuf {
	char *data;
	size_t len;
	size_t cap;
	bool failed; /* an allocation failed: the content is incomplete */
} textbuf;

void textbuf_init(textbuf *tb);
void textbuf_free(textbuf *tb);
/* Appends formatted text; on allocation failure sets tb->failed. */
void textbuf_printf(textbuf *tb, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Appends one character. */
void textbuf_putc(textbuf *tb, char c);
/* Appends a JSON string literal (quoted and escaped). */
void textbuf_json_string(textbuf *tb, const char *s);

/* Writes the buffer to standard output and flushes it. Exit status: 0, or
 * 1 with d filled when the buffer is incomplete or the write fails. */
int output_stdout(const textbuf *tb, diag *d);
/* Writes the buffer to `path` whole or not at all (common/afile.h).
 * `what` names the option for the message. Exit status 0 or 1. */
int output_file(const textbuf *tb, const char *path, const char *what, diag *d);

#endif
