/* railwave commands: the durable record of a sweep's finished units. */
#include "commands/journal.h"
#include "afile.h"
#include "railwave/alloc.h"

#include <errno.h>
#include <fcntl.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

/* Syncs the journal once a second while lines wait: a finished unit is on
 * disk within JOURNAL_SYNC_S whenever the next one comes. */
static void *journal_syncer(void *arg)
{
	journal *j = arg;
	pthread_mutex_lock(&j->lock);
	while (!j->closing) {
		struct timespec until;
		clock_gettime(CLOCK_REALTIME, &until);
		until.tv_sec += (time_t)JOURNAL_SYNC_S;
		pthread_cond_timedwait(&j->wake, &j->lock, &until);
		if (j->dirty && !j->error) {
			j->dirty = false;
			if (fdatasync(j->fd) != 0)
				j->error = errno;
		}
	}
	pthread_mutex_unlock(&j->lock);
	return NULL;
}

static int write_all(int fd, const char *p, size_t n)
{
	while (n > 0) {
		ssize_t w = write(fd, p, n);
		if (w < 0) {
			if (errno == EINTR)
				continue;
			return errno;
		}
		p += w;
		n -= (size_t)w;
	}
	return 0;
}

/* The directory's entry for a created or removed journal is durable too. */
static void sync_dir(const char *path)
{
	char dir[4200];
	afile_dirname(path, dir, sizeof dir);
	int fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	if (fd >= 0) {
		fsync(fd);
		close(fd);
	}
}

/* The whole file in memory (a journal is a few rows a unit). */
static int read_whole(int fd, char **out, size_t *len)
{
	size_t cap = 1 << 16, n = 0;
	char *buf = rw_alloc_array(cap + 1, 1);
	if (!buf)
		return ENOMEM;
	for (;;) {
		if (n == cap) {
			char *b =
			    cap > ((size_t)1 << 40) ? NULL : rw_realloc_array(buf, 2 * cap + 1, 1);
			if (!b) {
				rw_free(buf);
				return ENOMEM;
			}
			buf = b;
			cap *= 2;
		}
		ssize_t r = read(fd, buf + n, cap - n);
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0) {
			int e = errno;
			rw_free(buf);
			return e;
		}
		if (r == 0)
			break;
		n += (size_t)r;
	}
	buf[n] = '\0';
	*out = buf;
	*len = n;
	return 0;
}

/* Hands the whole lines after the header to fn; returns the length of the
 * part that holds (header and accepted lines). */
static size_t journal_replay(const char *buf, size_t len, size_t header_len, journal_fn fn,
                             void *ctx, long *restored)
{
	size_t good = header_len;
	*restored = 0;
	while (good < len) {
		const char *line = buf + good;
		const char *nl = memchr(line, '\n', len - good);
		if (!nl)
			break; /* torn: the sweep was stopped while writing it */
		size_t n = (size_t)(nl - line);
		if (memchr(line, '\0', n))
			break; /* a block of zeros after a power loss */
		char *end;
		errno = 0;
		long unit = strtol(line, &end, 10);
		if (errno || end == line || *end != ',' || end >= nl || unit < 0)
			break;
		if (!fn(ctx, unit, end + 1, (size_t)(nl - end - 1)))
			break;
		++*restored;
		good += n + 1;
	}
	return good;
}

int journal_open(journal *j, const char *out, const char *header, bool resume, journal_fn fn,
                 void *ctx, long *restored, diag *d)
{
	memset(j, 0, sizeof *j);
	j->fd = -1;
	*restored = 0;
	if ((size_t)snprintf(j->path, sizeof j->path, "%s.journal", out) >= sizeof j->path)
		return diag_usage(d, "--out '%s': the name is too long for its journal", out);
	/* never through a symbolic link: a planted one must not redirect it */
	int fd = open(j->path, O_RDWR | O_NOFOLLOW | O_CLOEXEC);
	if (fd < 0 && errno != ENOENT)
		return diag_fail(d, "--out '%s': cannot open its journal '%s': %s", out, j->path,
		                 strerror(errno));
	/* one sweep at a time: two writers would overwrite each other's lines */
	if (fd >= 0 && flock(fd, LOCK_EX | LOCK_NB) != 0) {
		close(fd);
		return diag_usage(d, "--out '%s': '%s' is in use by another sweep", out, j->path);
	}
	if (fd >= 0 && !resume) {
		close(fd);
		return diag_usage(d,
		                  "--out '%s': '%s' holds the finished units of an interrupted "
		                  "sweep: give --resume to continue it, or remove it",
		                  out, j->path);
	}
	const size_t header_len = strlen(header);
	if (fd >= 0) {
		struct stat st;
		char *buf = NULL;
		size_t len = 0;
		int e = fstat(fd, &st) ? errno : !S_ISREG(st.st_mode) ? EINVAL : 0;
		if (!e)
			e = read_whole(fd, &buf, &len);
		if (e) {
			close(fd);
			return diag_fail(d, "--resume: cannot read '%s': %s", j->path, strerror(e));
		}
		/* a header cut short (or zeros) by a crash as the journal was
		 * made holds no unit: start it again */
		bool torn = len < header_len &&
		            (memcmp(buf, header, len) == 0 || memchr(buf, '\0', len) != NULL);
		if (torn) {
			if (ftruncate(fd, 0) != 0 || lseek(fd, 0, SEEK_SET) < 0 ||
			    write_all(fd, header, header_len) != 0 || fsync(fd) != 0) {
				int e2 = errno;
				rw_free(buf);
				close(fd);
				return diag_fail(d, "--resume: cannot start '%s' again: %s",
				                 j->path, strerror(e2));
			}
			len = 0; /* nothing to replay */
		} else if (len < header_len || memcmp(buf, header, header_len) != 0) {
			char first[160];
			const char *nl = memchr(buf, '\n', len);
			size_t k = nl ? (size_t)(nl - buf) : len;
			k = k < sizeof first - 1 ? k : sizeof first - 1;
			memcpy(first, buf, k);
			first[k] = '\0';
			rw_free(buf);
			close(fd);
			return diag_usage(
			    d,
			    "--resume: '%s' is the journal of another sweep ('%s'; this "
			    "one's is '%.*s'): give the command it was made by, or "
			    "remove it",
			    j->path, first, (int)header_len - 1, header);
		}
		size_t good =
		    torn ? header_len : journal_replay(buf, len, header_len, fn, ctx, restored);
		rw_free(buf);
		j->existed = true;
		/* what does not hold is cut off, so new lines follow a whole one */
		if ((!torn && good < len && ftruncate(fd, (off_t)good) != 0) ||
		    lseek(fd, (off_t)good, SEEK_SET) < 0) {
			int e2 = errno;
			close(fd);
			return diag_fail(d, "--resume: cannot cut '%s' to its whole lines: %s",
			                 j->path, strerror(e2));
		}
	} else {
		fd = open(j->path, O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
		int e = fd < 0 ? errno : flock(fd, LOCK_EX | LOCK_NB) != 0 ? errno : 0;
		if (!e)
			e = write_all(fd, header, header_len);
		if (!e && fsync(fd) != 0)
			e = errno;
		if (e) {
			if (fd >= 0) {
				close(fd);
				unlink(j->path);
			}
			return diag_fail(d, "--out '%s': cannot start its journal '%s': %s", out,
			                 j->path, strerror(e));
		}
		sync_dir(j->path);
	}
	j->fd = fd;
	pthread_mutex_init(&j->lock, NULL);
	pthread_cond_init(&j->wake, NULL);
	j->has_syncer = pthread_create(&j->syncer, NULL, journal_syncer, j) == 0;
	return 0;
}

void journal_add(journal *j, long unit, const char *row)
{
	char head[24];
	int n = snprintf(head, sizeof head, "%ld,", unit);
	pthread_mutex_lock(&j->lock);
	if (!j->error) {
		/* one write per line where it fits, so a kill tears at most one */
		size_t len = strlen(row);
		char stack[4096];
		if ((size_t)n + len + 1 <= sizeof stack) {
			memcpy(stack, head, (size_t)n);
			memcpy(stack + n, row, len);
			stack[(size_t)n + len] = '\n';
			j->error = write_all(j->fd, stack, (size_t)n + len + 1);
		} else {
			j->error = write_all(j->fd, head, (size_t)n);
			if (!j->error)
				j->error = write_all(j->fd, row, len);
			if (!j->error)
				j->error = write_all(j->fd, "\n", 1);
		}
		j->dirty = true;
		if (!j->has_syncer && fdatasync(j->fd) != 0) /* no thread: at once */
			j->error = errno;
	}
	pthread_mutex_unlock(&j->lock);
}

int journal_close(journal *j, bool remove)
{
	if (j->fd < 0)
		return j->error;
	if (j->has_syncer) {
		pthread_mutex_lock(&j->lock);
		j->closing = true;
		pthread_cond_signal(&j->wake);
		pthread_mutex_unlock(&j->lock);
		pthread_join(j->syncer, NULL);
	}
	if (!j->error && j->dirty && fdatasync(j->fd) != 0)
		j->error = errno;
	close(j->fd);
	j->fd = -1;
	pthread_mutex_destroy(&j->lock);
	pthread_cond_destroy(&j->wake);
	if (remove) {
		unlink(j->path);
		sync_dir(j->path);
	}
	return j->error;
}
