/* LD_PRELOAD for tests/app/oom_program_test.py: makes the real program's
 * RW_FAIL_AT-th allocation fail (from 1; with RW_FAIL_ONWARD=1 every one
 * after it too), whoever asks: the core through its default hook, the
 * program, libc. At exit it writes how many allocations were made to
 * RW_COUNT_FILE. glibc's own entry points serve the rest, so nothing here
 * calls the malloc it replaces. Test-only: never installed, and the
 * program knows nothing of it. */
#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

void *__libc_malloc(size_t size);
void *__libc_calloc(size_t n, size_t size);
void *__libc_realloc(void *ptr, size_t size);
void __libc_free(void *ptr);

static long made, fail_at = -1;
static int onward;

/* True when this allocation is to fail (errno set, as malloc would). */
static int refused(void)
{
	if (fail_at < 0) { /* getenv allocates nothing */
		const char *at = getenv("RW_FAIL_AT"), *on = getenv("RW_FAIL_ONWARD");
		fail_at = at ? atol(at) : 0;
		onward = on && on[0] == '1';
	}
	long k = __atomic_add_fetch(&made, 1, __ATOMIC_SEQ_CST); /* the sweep's threads */
	if (fail_at > 0 && (k == fail_at || (onward && k > fail_at))) {
		errno = ENOMEM;
		return 1;
	}
	return 0;
}

void *malloc(size_t size) { return refused() ? NULL : __libc_malloc(size); }
void *calloc(size_t n, size_t size) { return refused() ? NULL : __libc_calloc(n, size); }
void *realloc(void *ptr, size_t size)
{
	return size > 0 && refused() ? NULL : __libc_realloc(ptr, size);
}
void free(void *ptr) { __libc_free(ptr); }

__attribute__((destructor)) static void report(void)
{
	const char *path = getenv("RW_COUNT_FILE");
	if (!path)
		return;
	int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
	if (fd < 0)
		return;
	char text[32];
	int len = snprintf(text, sizeof text, "%ld\n", __atomic_load_n(&made, __ATOMIC_SEQ_CST));
	if (write(fd, text, (size_t)len) != len)
		(void)0; /* the test then reads no count and fails */
	close(fd);
}
