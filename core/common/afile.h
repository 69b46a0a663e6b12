/* railwave common: files that are written whole or not at all.
 *
 * Not part of librailwave's API: a helper the program and the renderer
 * module share (libc only), so that every output of railwave goes through
 * one writer. A regular file (or a name not yet taken) is written to a
 * temporary file made with mkstemp in the same directory, synced, renamed
 * over the target and the directory synced: the target is the old file or
 * the new one, never half of either, and a symbolic link is followed so
 * that what it points to is replaced, not the link. A target that is not a
 * regular file (a terminal, /dev/null, a pipe) cannot be replaced and is
 * written in place; so is a name of one of the process's own descriptors
 * (/dev/stdout, /dev/fd/N, /proc/self/fd/N), through a copy of it, so that
 * it goes wherever the caller's shell pointed it. The temporary file is
 * created exclusively with mode 0666 (the umask applies); a file it
 * replaces keeps its mode and, where allowed, its owner. Nothing here
 * prints; failures return an errno value.
 */
#ifndef RAILWAVE_SUPPORT_AFILE_H
#define RAILWAVE_SUPPORT_AFILE_H

#include <stdbool.h>
#include <stddef.h>

#define AFILE_PATH 4096

typedef struct afile {
	int fd;                    /* -1 when closed */
	bool through;              /* written in place: the target is not a regular file */
	char target[AFILE_PATH];   /* where the data goes, symbolic links resolved */
	char tmp[AFILE_PATH + 32]; /* the temporary file; "" when through or done */
} afile;

/* Opens a writer for path; 0 or an errno value (ENAMETOOLONG, ELOOP for a
 * cycle of links, EISDIR, or what creating the temporary file met). After
 * a failure f->through tells whether the target itself could not be
 * opened (true) or a temporary file not be created beside f->target. */
int afile_open(afile *f, const char *path);
/* Appends n bytes; 0 or an errno value. */
int afile_write(afile *f, const void *data, size_t n);
/* Syncs and puts the file in place; on failure the temporary file is
 * removed. 0 or an errno value. f is closed either way. */
int afile_commit(afile *f);
/* Gives up: closes and removes the temporary file. Safe after commit. */
void afile_abort(afile *f);
/* open, write, commit in one call. */
int afile_write_all(const char *path, const void *data, size_t n);
/* The directory part of path ("." when there is none), for messages. */
void afile_dirname(const char *path, char *dir, size_t cap);

#endif
