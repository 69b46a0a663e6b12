/* railwave app: INI documents read with inih, with the line of every error.
 *
 * inih reports the first line it could not parse, but a handler is not told
 * which line it is looking at (Debian builds inih without
 * INI_HANDLER_LINENO). These wrappers feed inih one line per reader call
 * and count the calls, so a handler can say "line 7: bogie_base_m 'x': not
 * a number" and a syntax error gets its own line number too.
 */
#ifndef RAILWAVE_APP_INI_READ_H
#define RAILWAVE_APP_INI_READ_H

#include "config/assets.h"

#include <ini.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

typedef struct ini_doc ini_doc;

/* Returns true to accept the entry; false after ini_doc_error. */
typedef bool (*ini_doc_handler)(ini_doc *doc, void *user, const char *section, const char *name,
                                const char *value);

/* The longest line read, in characters without its line break ("\n" or
 * "\r\n"): what inih's buffer of INI_MAX_LINE bytes holds with either. */
#define INI_LINE_MAX_CHARS (INI_MAX_LINE - 3)

/* What a document has given so far, so that a section or key given twice is
 * refused (inih would let the last one win). inih keeps 49 characters of a
 * section's name; so do these, and of a key (which inih hands over whole)
 * its hash too. The readers accept far fewer keys than the room here
 * (a track's 256 segments are the most); a file of more sections than this
 * holds has none a reader knows. */
#define INI_SEEN_NAME     50
#define INI_SEEN_SECTIONS 64
#define INI_SEEN_KEYS     320
typedef struct ini_seen_key {
	char section[INI_SEEN_NAME], name[INI_SEEN_NAME];
	uint64_t hash; /* of the whole name */
	int line;
} ini_seen_key;

struct ini_doc {
	int line;        /* the line inih is handling now */
	int error_line;  /* first line a handler rejected; 0: none */
	char error[256]; /* why */
	ini_doc_handler handler;
	void *user;
	/* a handler sets this for an entry whose key may be given again (a
	 * wheel of [wheels]); cleared before every entry */
	bool repeatable;
	bool after_key; /* since the last section: an indented line continues a value */
	char last_key[INI_SEEN_NAME];
	int section_count, key_count;
	char sections[INI_SEEN_SECTIONS][INI_SEEN_NAME];
	int section_lines[INI_SEEN_SECTIONS];
	ini_seen_key keys[INI_SEEN_KEYS];
};

/* The line the section [section] began on; 0 when it has not (yet). */
int ini_doc_section_line(const ini_doc *doc, const char *section);

/* Records the first error at the current line; returns false. */
bool ini_doc_error(ini_doc *doc, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Parses a number value with num_parse, recording the error. */
struct num_spec;
bool ini_doc_number(ini_doc *doc, const char *name, const char *value, const struct num_spec *spec,
                    double *out);

/* A section's keys as a reader's table: each row names its section and
 * key, the function that reads the value and where it goes in the
 * reader's struct (the target), with its range or size. A reader hands
 * each entry to ini_key_read, which finds its row or refuses the key,
 * listing the section's keys in the table's order. */
typedef struct ini_key ini_key;
/* Reads value into target for row k; false after ini_doc_error. */
typedef bool (*ini_read_fn)(ini_doc *doc, void *target, const ini_key *k, const char *value);
#define INI_NONE ((size_t)-1)
struct ini_key {
	const char *section; /* without the brackets; NULL ends a table */
	const char *name;
	ini_read_fn read;
	size_t at;                    /* offset of the value in the target */
	size_t given;                 /* offset of a bool set when read; INI_NONE: none */
	const struct num_spec *range; /* a number's */
	size_t cap;                   /* a text's field, bytes */
};
/* A number in its range ("NAME 'V': REASON"), the same naming its
 * section ("[SECTION] NAME 'V': REASON"), a text that fits its field
 * ("NAME: longer than N characters"). */
bool ini_key_number(ini_doc *doc, void *target, const ini_key *k, const char *value);
bool ini_key_section_number(ini_doc *doc, void *target, const ini_key *k, const char *value);
bool ini_key_text(ini_doc *doc, void *target, const ini_key *k, const char *value);
/* Marks row k's value given in target. */
void ini_key_given(void *target, const ini_key *k);
/* The row of keys for name in section, read into target; an unknown key
 * is refused: "unknown key 'NAME' in [SECTION] (expected a, b, c)". */
bool ini_key_read(ini_doc *doc, const ini_key *keys, void *target, const char *section,
                  const char *name, const char *value);

/* The largest INI file read, bytes: a vehicle or track file is a few
 * kilobytes; anything near this is not one. */
#define INI_MAX_FILE_BYTES (1024L * 1024L)

/* How a reader ended. Every reader of config/ returns one, with err
 * holding one line for anything but CONFIG_OK: why the input is refused
 * ("line 7: ...", "cannot open: ..."), or "out of memory", which the
 * program reports with exit status 1, not 2 (config_exit). */
typedef enum config_status {
	CONFIG_OK,
	CONFIG_BAD,   /* the input is refused */
	CONFIG_NOMEM, /* the reader ran out of memory: the input may be fine */
} config_status;

/* The exit status for a reader's failure: EXIT_RUNTIME for CONFIG_NOMEM,
 * EXIT_USAGE for CONFIG_BAD. */
int config_exit(config_status st);
/* Sets err to "out of memory"; returns CONFIG_NOMEM. */
config_status config_nomem(char *err, size_t cap);

/* Opens path for reading if it is a regular file of at most max_bytes (a
 * device or a pipe would never end; O_NONBLOCK keeps the open of a FIFO
 * from waiting for a writer); NULL with *st and err set otherwise
 * ("cannot open: ...", "cannot read: a directory, not a file", "cannot
 * read: " and too_large for a file over the size; CONFIG_NOMEM when out
 * of memory). For every file the program reads. */
FILE *config_open_regular(const char *path, long max_bytes, const char *too_large,
                          config_status *st, char *err, size_t cap);

/* On failure err holds one line without the file's name ("line 7: ..." or
 * "cannot open: No such file or directory"); the caller names the file.
 * Both refuse a line longer than INI_LINE_MAX_CHARS and a section, or a
 * key within a section, given twice (naming the line of the first);
 * ini_read_file also refuses a NUL byte, anything but a regular file (a
 * device or a pipe would never end) and files over INI_MAX_FILE_BYTES,
 * and stops reading at the first error. */
config_status ini_read_file(const char *path, ini_doc_handler handler, void *user, char *err,
                            size_t cap);
config_status ini_read_text(const char *text, ini_doc_handler handler, void *user, char *err,
                            size_t cap);
/* A --vehicle or --track value: the built-in preset of `kind` it names
 * (*preset), or NULL when it names a file. An unknown preset name is
 * refused naming the presets there are (noun: "vehicle", "track"). */
config_status ini_resolve_spec(const char *kind, const char *noun, const char *spec,
                               const asset **preset, char *err, size_t cap);
/* Reads the preset, or the file spec when preset is NULL. */
config_status ini_read_spec(const asset *preset, const char *spec, ini_doc_handler handler,
                            void *user, char *err, size_t cap);

#endif
