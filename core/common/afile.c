/* railwave common: the one writer of whole-or-absent files. */
#define _GNU_SOURCE
#include "afile.h"

#include "monotonic.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/random.h>
#include <unistd.h>

#define AFILE_MAX_LINKS 40 /* as the kernel's limit on nested links */

void afile_dirname(const char *path, char *dir, size_t cap)
{
	const char *slash = strrchr(path, '/');
	if (!slash)
		snprintf(dir, cap, ".");
	else if (slash == path)
		snprintf(dir, cap, "/");
	else
		snprintf(dir, cap, "%.*s", (int)(slash - path), path);
}

/* A path that names one of this process's open descriptors: /dev/stdout,
 * /dev/stderr, /dev/fd/N or /proc/self/fd/N; -1 for any other. Writing
 * through a copy of that descriptor goes where the caller pointed it (a
 * pipe, a terminal, a file opened for appending), which opening the path
 * anew or replacing what it links to would not. */
static int own_descriptor(const char *path)
{
	if (strcmp(path, "/dev/stdout") == 0)
		return STDOUT_FILENO;
	if (strcmp(path, "/dev/stderr") == 0)
		return STDERR_FILENO;
	const char *num = strncmp(path, "/dev/fd/", 8) == 0          ? path + 8
	                  : strncmp(path, "/proc/self/fd/", 14) == 0 ? path + 14
	                                                             : NULL;
	if (!num || *num < '0' || *num > '9')
		return -1;
	char *end;
	errno = 0;
	long n = strtol(num, &end, 10);
	return *end == '\0' && errno == 0 && n <= INT_MAX ? (int)n : -1;
}

/* Follows path through symbolic links (also a dangling last one, whose
 * target is to be created) into out; *fd is set to a descriptor of this
 * process when a link leads to one (else -1). */
static int resolve(const char *path, char *out, size_t cap, int *fd)
{
	char cur[AFILE_PATH], link[AFILE_PATH];
	*fd = -1;
	if (snprintf(cur, sizeof cur, "%s", path) >= (int)sizeof cur)
		return ENAMETOOLONG;
	for (int depth = 0; depth < AFILE_MAX_LINKS; depth++) {
		if ((*fd = own_descriptor(cur)) >= 0)
			return 0;
		struct stat st;
		if (lstat(cur, &st) != 0 || !S_ISLNK(st.st_mode)) {
			if (snprintf(out, cap, "%s", cur) >= (int)cap)
				return ENAMETOOLONG;
			return 0;
		}
		ssize_t n = readlink(cur, link, sizeof link - 1);
		if (n < 0)
			return errno;
		link[n] = '\0';
		char next[AFILE_PATH];
		if (link[0] == '/') {
			snprintf(next, sizeof next, "%s", link);
		} else {
			char dir[AFILE_PATH];
			afile_dirname(cur, dir, sizeof dir);
			if (snprintf(next, sizeof next, "%s/%s", dir, link) >= (int)sizeof next)
				return ENAMETOOLONG;
		}
		memcpy(cur, next, sizeof cur);
	}
	return ELOOP;
}

/* Random bits for a temporary name (the kernel's, or the clock's). */
static uint64_t random_bits(void)
{
	uint64_t r;
	if (getrandom(&r, sizeof r, GRND_NONBLOCK) == (ssize_t)sizeof r)
		return r;
	return monotonic_ns() * 0x9E3779B97F4A7C15u ^ (uint64_t)getpid() << 32;
}

/* A new temporary file beside the target, ".NAME.part-XXXXXX" (the name
 * cut so that the whole stays within NAME_MAX), created exclusively with
 * mode 0666 so the process's umask applies as to any new file. */
static int make_temp(afile *f, const char *dir, const char *base)
{
	for (int attempt = 0; attempt < 64; attempt++) {
		unsigned r = (unsigned)(random_bits() & 0xffffffu);
		if (snprintf(f->tmp, sizeof f->tmp, "%s/.%.200s.part-%06x", dir, base, r) >=
		    (int)sizeof f->tmp)
			return ENAMETOOLONG;
		f->fd = open(f->tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
		if (f->fd >= 0)
			return 0;
		if (errno != EEXIST)
			break;
	}
	int e = errno;
	f->tmp[0] = '\0';
	return e;
}

int afile_open(afile *f, const char *path)
{
	memset(f, 0, sizeof *f);
	f->fd = -1;
	int own;
	int e = resolve(path, f->target, sizeof f->target, &own);
	if (e)
		return e;
	if (own >= 0) {
		snprintf(f->target, sizeof f->target, "%s", path);
		f->through = true;
		f->fd = fcntl(own, F_DUPFD_CLOEXEC, 0);
		return f->fd < 0 ? errno : 0;
	}
	struct stat st;
	bool exists = stat(f->target, &st) == 0;
	if (exists && S_ISDIR(st.st_mode))
		return EISDIR;
	if (exists && !S_ISREG(st.st_mode)) {
		/* a device, a pipe or a socket: it cannot be replaced, only
		 * written to (O_NONBLOCK: a pipe without a reader fails at once
		 * with ENXIO instead of waiting for one) */
		f->through = true;
		f->fd = open(f->target, O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
		if (f->fd < 0)
			return errno;
		int flags = fcntl(f->fd, F_GETFL);
		if (flags >= 0)
			(void)fcntl(f->fd, F_SETFL, flags & ~O_NONBLOCK);
		return 0;
	}
	char dir[AFILE_PATH];
	afile_dirname(f->target, dir, sizeof dir);
	const char *base = strrchr(f->target, '/');
	base = base ? base + 1 : f->target;
	if ((e = make_temp(f, dir, base)) != 0)
		return e;
	if (exists) {
		/* the result is the old file's: its owner (where we may) and mode */
		(void)fchown(f->fd, st.st_uid, st.st_gid);
		(void)fchmod(f->fd, st.st_mode & 07777);
	}
	return 0;
}

int afile_write(afile *f, const void *data, size_t n)
{
	const char *p = data;
	while (n > 0) {
		ssize_t w = write(f->fd, p, n);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0)
			return w == 0 ? EIO : errno;
		p += w;
		n -= (size_t)w;
	}
	return 0;
}

/* The bytes of file `from` into the existing file `to`, in place. */
static int copy_into(const char *from, const char *to)
{
	int in = open(from, O_RDONLY | O_CLOEXEC), out = open(to, O_WRONLY | O_TRUNC | O_CLOEXEC);
	int e = in < 0 || out < 0 ? errno : 0;
	char buf[1 << 16];
	for (ssize_t n; !e && (n = read(in, buf, sizeof buf)) != 0;) {
		if (n < 0) {
			if (errno != EINTR)
				e = errno;
			continue;
		}
		afile sink = {.fd = out};
		e = afile_write(&sink, buf, (size_t)n);
	}
	if (!e && fsync(out) != 0)
		e = errno;
	if (in >= 0)
		close(in);
	if (out >= 0 && close(out) != 0 && !e)
		e = errno;
	return e;
}

/* fsync of the directory holding path, so the rename itself is durable. */
static int sync_dir(const char *path)
{
	char dir[AFILE_PATH];
	afile_dirname(path, dir, sizeof dir);
	int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	if (fd < 0)
		return errno;
	int e = fsync(fd) != 0 ? errno : 0;
	close(fd);
	return e;
}

int afile_commit(afile *f)
{
	if (f->fd < 0)
		return EBADF;
	int e = 0;
	/* a device or a pipe may not sync (EINVAL): that is no failure */
	if (fsync(f->fd) != 0 && !(f->through && (errno == EINVAL || errno == EROFS)))
		e = errno;
	if (close(f->fd) != 0 && !e)
		e = errno;
	f->fd = -1;
	if (f->through)
		return e;
	if (!e && rename(f->tmp, f->target) != 0) {
		e = errno;
		/* a file that is a mount point of its own cannot be renamed over:
		 * the one case written in place, from the whole temporary file */
		if ((e == EBUSY || e == EXDEV) && (e = copy_into(f->tmp, f->target)) == 0)
			unlink(f->tmp);
	}
	if (e) {
		unlink(f->tmp);
		f->tmp[0] = '\0';
		return e;
	}
	f->tmp[0] = '\0';
	/* the file is whole and in place; a directory that cannot be synced
	 * (some file systems refuse it) only weakens the promise after a
	 * power loss, so it is not reported as a failure to write */
	(void)sync_dir(f->target);
	return 0;
}

void afile_abort(afile *f)
{
	if (f->fd >= 0)
		close(f->fd);
	f->fd = -1;
	if (f->tmp[0])
		unlink(f->tmp);
	f->tmp[0] = '\0';
}

int afile_write_all(const char *path, const void *data, size_t n)
{
	afile f;
	int e = afile_open(&f, path);
	if (e)
		return e;
	e = afile_write(&f, data, n);
	if (e) {
		afile_abort(&f);
		return e;
	}
	return afile_commit(&f);
}
