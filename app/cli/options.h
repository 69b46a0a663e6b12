/* railwave app: options as tables, and the one option loop.
 *
 * An option is a row of a table (opt_spec): its long name, whether it
 * takes a value, and the function that stores the value into the struct
 * the table is given with (opt_group), with what the function needs (an
 * offset, a range). A command parses with the groups it takes: the
 * scenario's tables (config/scenario_options.h), all or some of their
 * rows, and its own; opt_parse builds getopt_long's table from them and
 * dispatches each option to its row. Values are checked the moment they are
 * read, so a bad number is refused with the option that carried it.
 */
#ifndef RAILWAVE_APP_OPTIONS_H
#define RAILWAVE_APP_OPTIONS_H

#include "cli/diag.h"
#include "cli/numbers.h"

#include <getopt.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

/* The command line, for a row whose option takes a second word (--snapshot
 * T FILE, by advancing getopt's optind) or that records where its words
 * are (sweep's fingerprint). */
typedef struct opt_words {
	int argc;
	char **argv;
} opt_words;

typedef struct opt_spec opt_spec;

/* Stores the option of row s (arg its value; NULL for a flag) into target,
 * the struct of its group. Returns 0 or EXIT_USAGE with d filled. */
typedef int (*opt_store_fn)(void *target, const opt_spec *s, const char *arg, const opt_words *w,
                            diag *d);

/* OPT_NONE as a row's `given`: no bool records that the option was given. */
#define OPT_NONE ((size_t)-1)

struct opt_spec {
	const char *name; /* without "--"; NULL ends a table */
	bool flag;        /* takes no value */
	opt_store_fn store;
	size_t at;             /* offset of the value in the target (the stores below) */
	size_t given;          /* offset of a bool set when given; OPT_NONE: none */
	const num_spec *range; /* opt_store_number */
	const char *expected;  /* opt_store_text: what an empty value should be; NULL: none */
};

/* Rows of a table, one line each: a number in a range, a string that may
 * not be empty (expected: what it should be), a file to read, a file to
 * write, a flag. T is the target's type, F the field, G its bool. */
#define OPT_NUMBER(N, T, F, G, R)                                                                  \
	{                                                                                          \
		(N), false, opt_store_number, offsetof(T, F), offsetof(T, G), (R), NULL            \
	}
#define OPT_NUMBER_ONLY(N, T, F, R)                                                                \
	{                                                                                          \
		(N), false, opt_store_number, offsetof(T, F), OPT_NONE, (R), NULL                  \
	}
#define OPT_TEXT(N, T, F, E)                                                                       \
	{                                                                                          \
		(N), false, opt_store_text, offsetof(T, F), OPT_NONE, NULL, (E)                    \
	}
#define OPT_FILE(N, T, F)                                                                          \
	{                                                                                          \
		(N), false, opt_store_file, offsetof(T, F), OPT_NONE, NULL, NULL                   \
	}
#define OPT_OUT_FILE(N, T, F)                                                                      \
	{                                                                                          \
		(N), false, opt_store_out_file, offsetof(T, F), OPT_NONE, NULL, NULL               \
	}
#define OPT_FLAG(N, T, F)                                                                          \
	{                                                                                          \
		(N), true, opt_store_flag, offsetof(T, F), OPT_NONE, NULL, NULL                    \
	}
/* A row with a store of its own (the offsets unused unless it reads them). */
#define OPT_CUSTOM(N, FN)                                                                          \
	{                                                                                          \
		(N), false, (FN), 0, OPT_NONE, NULL, NULL                                          \
	}
#define OPT_CUSTOM_FLAG(N, FN)                                                                     \
	{                                                                                          \
		(N), true, (FN), 0, OPT_NONE, NULL, NULL                                           \
	}
#define OPT_END                                                                                    \
	{                                                                                          \
		NULL, false, NULL, 0, OPT_NONE, NULL, NULL                                         \
	}

/* The stores of those rows. A number: "--NAME 'TEXT': REASON" when it is
 * refused (opt_number); a text: "--NAME '': empty value (expected
 * EXPECTED)"; a file: opt_file and opt_out_file. */
int opt_store_number(void *target, const opt_spec *s, const char *arg, const opt_words *w, diag *d);
int opt_store_text(void *target, const opt_spec *s, const char *arg, const opt_words *w, diag *d);
int opt_store_file(void *target, const opt_spec *s, const char *arg, const opt_words *w, diag *d);
int opt_store_out_file(void *target, const opt_spec *s, const char *arg, const opt_words *w,
                       diag *d);
int opt_store_flag(void *target, const opt_spec *s, const char *arg, const opt_words *w, diag *d);

/* "--NAME" of a row, for a store's messages. */
const char *opt_dashed(const opt_spec *s, char *buf, size_t cap);
/* The field at offset `at` of a target. */
static inline void *opt_field(void *target, size_t at) { return (char *)target + at; }

/* A table and the struct its rows store into; only: NULL for every row, or
 * the names of the rows taken, ending in NULL (sweep takes two of the
 * variation options, modes ten of the physical ones). */
typedef struct opt_group {
	const opt_spec *specs;
	void *target;
	const char *const *only;
} opt_group;

/* True when the table has a row of this name that takes a value. */
bool opt_table_has_value(const opt_spec *specs, const char *name);

/* The one option loop of every subcommand: getopt_long over the rows of
 * the groups (and -h/--help), unknown options and stray operands reported
 * in d as one line naming the command. Sets *help and stops at -h.
 * Returns 0 or EXIT_USAGE. */
int opt_parse(const char *command, int argc, char **argv, const opt_group *groups, int count,
              bool *help, diag *d);

/* Parses an option's number; on failure records
 * "--what 'text': REASON" and returns EXIT_USAGE. */
int opt_number(const char *what, const char *text, const num_spec *spec, double *out, diag *d);
/* A file name option's value: stored in *out; an empty one refused (exit
 * 2, "WHAT '': empty file name"). */
int opt_file(const char *what, const char *arg, const char **out, diag *d);
/* The same for a file the command will write: also refused, before any
 * work, a directory and a name whose directory does not exist, which
 * would fail only once everything is computed. Whether the file can be
 * written is known only when it is (afile.h). */
int opt_out_file(const char *what, const char *arg, const char **out, diag *d);
/* The same for a value inside a list option, the text before the value
 * formatted from fmt: "railwave: --speeds '60:x:10': TO 'x': REASON". */
int opt_item_number(diag *d, const char *text, const num_spec *spec, double *out, const char *fmt,
                    ...) __attribute__((format(printf, 5, 6)));

#endif
