/* railwave app: inih with line numbers for every error. */
#include "config/ini_read.h"

#include "cli/diag.h"
#include "cli/numbers.h"

#include <errno.h>
#include <fcntl.h>
#include <ini.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* Where a reader takes its lines from. */
typedef struct ini_source {
	FILE *file;       /* or */
	const char *text; /* the rest of an in-memory document */
	ini_doc *doc;
	bool too_long; /* a line did not fit inih's buffer */
	int too_long_line;
	long bytes;   /* read from file so far */
	bool too_big; /* file grew past INI_MAX_FILE_BYTES while read */
} ini_source;

bool ini_doc_error(ini_doc *doc, const char *fmt, ...)
{
	if (doc->error_line == 0) {
		va_list ap;
		va_start(ap, fmt);
		vsnprintf(doc->error, sizeof doc->error, fmt, ap);
		va_end(ap);
		doc->error_line = doc->line;
	}
	return false;
}

int ini_doc_section_line(const ini_doc *doc, const char *section)
{
	for (int i = 0; i < doc->section_count; i++)
		if (strncmp(doc->sections[i], section, sizeof doc->sections[i] - 1) == 0)
			return doc->section_lines[i];
	return 0;
}

bool ini_doc_number(ini_doc *doc, const char *name, const char *value, const struct num_spec *spec,
                    double *out)
{
	num_result r = num_parse(value, spec, out);
	if (r == NUM_OK)
		return true;
	char why[160];
	num_explain(r, spec, why, sizeof why);
	return ini_doc_error(doc, "%s '%s': %s", name, value, why);
}

void ini_key_given(void *target, const ini_key *k)
{
	if (k->given != INI_NONE)
		*(bool *)((char *)target + k->given) = true;
}

bool ini_key_number(ini_doc *doc, void *target, const ini_key *k, const char *value)
{
	bool ok = ini_doc_number(doc, k->name, value, k->range, (double *)((char *)target + k->at));
	if (ok)
		ini_key_given(target, k);
	return ok;
}

bool ini_key_section_number(ini_doc *doc, void *target, const ini_key *k, const char *value)
{
	char what[48];
	snprintf(what, sizeof what, "[%s] %s", k->section, k->name);
	bool ok = ini_doc_number(doc, what, value, k->range, (double *)((char *)target + k->at));
	if (ok)
		ini_key_given(target, k);
	return ok;
}

bool ini_key_text(ini_doc *doc, void *target, const ini_key *k, const char *value)
{
	if (strlen(value) >= k->cap)
		return ini_doc_error(doc, "%s: longer than %zu characters", k->name, k->cap - 1);
	memcpy((char *)target + k->at, value, strlen(value) + 1);
	ini_key_given(target, k);
	return true;
}

bool ini_key_read(ini_doc *doc, const ini_key *keys, void *target, const char *section,
                  const char *name, const char *value)
{
	char expected[256] = "";
	size_t len = 0;
	for (const ini_key *k = keys; k->section; k++) {
		if (strcmp(k->section, section) != 0)
			continue;
		if (strcmp(k->name, name) == 0)
			return k->read(doc, target, k, value);
		int n = snprintf(expected + len, sizeof expected - len, "%s%s", len ? ", " : "",
		                 k->name);
		if (n > 0 && (size_t)n < sizeof expected - len)
			len += (size_t)n;
	}
	return ini_doc_error(doc, "unknown key '%s' in [%s] (expected %s)", name, section,
	                     expected);
}

/* A line longer than INI_LINE_MAX_CHARS (or than inih's buffer, which
 * would hand it over in pieces and shift every later line number) is
 * refused. str is the whole line, len its bytes with its line break, if
 * any (not only what fits inih's buffer). */
static bool ini_source_check_length(ini_source *src, const char *str, size_t len)
{
	size_t chars = len;
	if (chars && str[chars - 1] == '\n')
		chars--;
	if (chars && str[chars - 1] == '\r')
		chars--;
	if (chars <= INI_LINE_MAX_CHARS)
		return true;
	src->too_long = true;
	src->too_long_line = src->doc->line;
	return false;
}

/* Copies at most cap - 1 bytes of a name into out, as inih keeps it. */
static void ini_seen_copy(char *out, size_t cap, const char *from, size_t len)
{
	if (len > cap - 1)
		len = cap - 1;
	memcpy(out, from, len);
	out[len] = '\0';
}

/* What inih will make of a line, looked at before it does (inih tells no
 * handler where a section starts): a "[section]" given before is refused,
 * and so is an indented line after a key, which inih would take as the
 * key's value continued and hand to the handler as the key given again. */
static bool ini_source_check_line(ini_source *src, const char *str)
{
	ini_doc *doc = src->doc;
	if (doc->line == 1 && strncmp(str, "\xEF\xBB\xBF", 3) == 0)
		str += 3; /* a byte order mark, which inih skips */
	const char *p = str + strspn(str, " \t\r\n\v\f");
	if (*p == '\0' || *p == ';' || *p == '#')
		return true;
	if (p > str && doc->after_key)
		return ini_doc_error(doc,
		                     "an indented line after '%s': a value continued on "
		                     "another line is not read (remove the blanks before it)",
		                     doc->last_key);
	const char *end = *p == '[' ? strchr(p + 1, ']') : NULL;
	if (!end)
		return true;
	doc->after_key = false;
	char name[INI_SEEN_NAME];
	ini_seen_copy(name, sizeof name, p + 1, (size_t)(end - p - 1));
	for (int i = 0; i < doc->section_count; i++)
		if (strcmp(doc->sections[i], name) == 0)
			return ini_doc_error(doc, "[%s] given twice (first on line %d)", name,
			                     doc->section_lines[i]);
	if (doc->section_count < INI_SEEN_SECTIONS) {
		memcpy(doc->sections[doc->section_count], name, sizeof name);
		doc->section_lines[doc->section_count++] = doc->line;
	}
	return true;
}

/* One line of a file, as fgets would read it, but counting its bytes so
 * that a NUL byte cannot cut it short unseen. */
static char *ini_file_reader(char *str, int num, void *stream)
{
	ini_source *src = stream;
	/* only the first error is reported: stop reading there */
	if (src->doc->error_line || src->too_long || src->too_big)
		return NULL;
	size_t len = 0;
	int c = 0;
	while (len < (size_t)num - 1 && c != '\n' && (c = getc(src->file)) != EOF)
		str[len++] = (char)c;
	if (len == 0)
		return NULL;
	str[len] = '\0';
	src->bytes += (long)len;
	if (src->bytes > INI_MAX_FILE_BYTES) {
		src->too_big = true;
		return NULL;
	}
	src->doc->line++;
	if (!ini_source_check_length(src, str, len))
		return NULL;
	if (memchr(str, '\0', len)) {
		ini_doc_error(src->doc, "a NUL byte in the line (expected text)");
		return NULL;
	}
	return ini_source_check_line(src, str) ? str : NULL;
}

/* fgets for a string, one line per call. */
static char *ini_text_reader(char *str, int num, void *stream)
{
	ini_source *src = stream;
	if (!src->text || *src->text == '\0' || src->doc->error_line || src->too_long)
		return NULL;
	const char *nl = strchr(src->text, '\n');
	size_t len = nl ? (size_t)(nl - src->text) + 1 : strlen(src->text);
	size_t take = len < (size_t)num - 1 ? len : (size_t)num - 1;
	memcpy(str, src->text, take);
	str[take] = '\0';
	src->doc->line++;
	/* the whole line, from the text: str holds only what fits */
	bool fits = ini_source_check_length(src, src->text, len);
	src->text += len;
	if (!fits)
		return NULL;
	return ini_source_check_line(src, str) ? str : NULL;
}

/* FNV-1a of a whole key: inih hands a handler the whole name (a segment's
 * position may be long), and only its first characters are kept. */
static uint64_t ini_name_hash(const char *name)
{
	uint64_t h = 14695981039346656037u;
	for (const unsigned char *p = (const unsigned char *)name; *p; p++)
		h = (h ^ *p) * 1099511628211u;
	return h;
}

/* A key given twice in one section is refused, unless the handler took it
 * as one that repeats. */
static bool ini_doc_check_key(ini_doc *doc, const char *section, const char *name)
{
	if (doc->repeatable)
		return true;
	uint64_t hash = ini_name_hash(name);
	for (int i = 0; i < doc->key_count; i++) {
		const ini_seen_key *k = &doc->keys[i];
		if (k->hash == hash && strcmp(k->section, section) == 0 &&
		    strncmp(k->name, name, sizeof k->name - 1) == 0) {
			if (section[0])
				return ini_doc_error(doc,
				                     "%s given twice in [%s] (first on line %d)",
				                     name, section, k->line);
			return ini_doc_error(doc, "%s given twice (first on line %d)", name,
			                     k->line);
		}
	}
	if (doc->key_count < INI_SEEN_KEYS) {
		ini_seen_key *k = &doc->keys[doc->key_count++];
		ini_seen_copy(k->section, sizeof k->section, section, strlen(section));
		ini_seen_copy(k->name, sizeof k->name, name, strlen(name));
		k->hash = hash;
		k->line = doc->line;
	}
	return true;
}

static int ini_trampoline(void *user, const char *section, const char *name, const char *value)
{
	ini_doc *doc = user;
	if (doc->error_line)
		return 0; /* only the first error is reported */
	doc->repeatable = false;
	doc->after_key = true;
	ini_seen_copy(doc->last_key, sizeof doc->last_key, name, strlen(name));
	if (!doc->handler(doc, doc->user, section, name, value))
		return 0;
	return ini_doc_check_key(doc, section, name) ? 1 : 0;
}

/* Turns inih's result and the handler's first error into one message. */
static config_status ini_finish(int rc, const ini_source *src, const ini_doc *doc, char *err,
                                size_t cap)
{
	if (src->too_long) {
		snprintf(err, cap, "line %d: line too long (at most %d characters)",
		         src->too_long_line, INI_LINE_MAX_CHARS);
		return CONFIG_BAD;
	}
	if (rc == 0 && doc->error_line == 0)
		return CONFIG_OK;
	if (rc == -2)
		return config_nomem(err, cap);
	if (doc->error_line && (rc <= 0 || doc->error_line <= rc)) {
		snprintf(err, cap, "line %d: %s", doc->error_line, doc->error);
		return CONFIG_BAD;
	}
	snprintf(err, cap, "line %d: not a '[section]' or 'name = value' line", rc);
	return CONFIG_BAD;
}

static void ini_doc_start(ini_doc *doc, ini_doc_handler handler, void *user)
{
	memset(doc, 0, sizeof *doc);
	doc->handler = handler;
	doc->user = user;
}

int config_exit(config_status st) { return st == CONFIG_NOMEM ? EXIT_RUNTIME : EXIT_USAGE; }

config_status config_nomem(char *err, size_t cap)
{
	snprintf(err, cap, "out of memory");
	return CONFIG_NOMEM;
}

FILE *config_open_regular(const char *path, long max_bytes, const char *too_large,
                          config_status *st, char *err, size_t cap)
{
	*st = CONFIG_BAD;
	int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
	if (fd < 0) {
		if (errno == ENOMEM)
			*st = config_nomem(err, cap);
		else
			snprintf(err, cap, "cannot open: %s", strerror(errno));
		return NULL;
	}
	struct stat sb;
	const char *why = NULL;
	if (fstat(fd, &sb) != 0)
		why = strerror(errno);
	else if (!S_ISREG(sb.st_mode))
		why = S_ISDIR(sb.st_mode) ? "a directory, not a file" : "not a regular file";
	else if (sb.st_size > max_bytes)
		why = too_large;
	FILE *f = NULL;
	bool nomem = false;
	if (!why) {
		int flags = fcntl(fd, F_GETFL);
		if (flags < 0 || fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0 ||
		    !(f = fdopen(fd, "r"))) {
			nomem = errno == ENOMEM; /* fdopen's FILE: exit 1, not bad input */
			why = strerror(errno);
		}
	}
	if (why) {
		if (nomem)
			*st = config_nomem(err, cap);
		else
			snprintf(err, cap, "cannot read: %s", why);
		close(fd);
		return NULL;
	}
	*st = CONFIG_OK;
	return f;
}

config_status ini_read_file(const char *path, ini_doc_handler handler, void *user, char *err,
                            size_t cap)
{
	config_status st;
	FILE *f =
	    config_open_regular(path, INI_MAX_FILE_BYTES,
	                        "larger than 1 MiB, too large for an INI file", &st, err, cap);
	if (!f)
		return st;
	ini_doc doc;
	ini_doc_start(&doc, handler, user);
	ini_source src = {.file = f, .doc = &doc};
	int rc = ini_parse_stream(ini_file_reader, &src, ini_trampoline, &doc);
	int read_errno = ferror(f) ? errno : 0;
	fclose(f);
	if (read_errno) {
		snprintf(err, cap, "cannot read: %s", strerror(read_errno));
		return CONFIG_BAD;
	}
	if (src.too_big) {
		snprintf(err, cap, "cannot read: larger than 1 MiB, too large for an INI file");
		return CONFIG_BAD;
	}
	return ini_finish(rc, &src, &doc, err, cap);
}

config_status ini_read_text(const char *text, ini_doc_handler handler, void *user, char *err,
                            size_t cap)
{
	ini_doc doc;
	ini_doc_start(&doc, handler, user);
	ini_source src = {.text = text, .doc = &doc};
	int rc = ini_parse_stream(ini_text_reader, &src, ini_trampoline, &doc);
	return ini_finish(rc, &src, &doc, err, cap);
}

config_status ini_resolve_spec(const char *kind, const char *noun, const char *spec,
                               const asset **preset, char *err, size_t cap)
{
	*preset = NULL;
	if (assets_is_file_spec(spec))
		return CONFIG_OK;
	*preset = assets_find(kind, spec);
	if (*preset)
		return CONFIG_OK;
	char names[128];
	assets_names(kind, names, sizeof names);
	snprintf(err, cap, "unknown %s preset (expected %s, or a .ini file)", noun, names);
	return CONFIG_BAD;
}

config_status ini_read_spec(const asset *preset, const char *spec, ini_doc_handler handler,
                            void *user, char *err, size_t cap)
{
	return preset ? ini_read_text(preset->text, handler, user, err, cap)
	              : ini_read_file(spec, handler, user, err, cap);
}
