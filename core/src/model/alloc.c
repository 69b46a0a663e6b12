/* The allocation hook (railwave/alloc.h): every block the core takes comes
 * from here, so that a program can count, limit or fail them. */
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "railwave/alloc.h"

static void *libc_alloc(void *ud, void *ptr, size_t size)
{
	(void)ud;
	if (size == 0) {
		free(ptr);
		return NULL;
	}
	return realloc(ptr, size);
}

/* Plain globals, set before any work starts (see rw_set_allocator): an
 * atomic pair would not make a change in the middle of a run safe anyway,
 * since blocks of the old hook would be freed by the new one. */
static rw_alloc_fn hook = libc_alloc;
static void *hook_ud;

void rw_set_allocator(rw_alloc_fn fn, void *ud)
{
	hook = fn ? fn : libc_alloc;
	hook_ud = fn ? ud : NULL;
}

rw_alloc_fn rw_get_allocator(void **ud)
{
	if (ud)
		*ud = hook_ud;
	return hook;
}

/* n * size in *bytes (at least 1, so that a block of nothing is still a
 * block to free), false when it overflows. */
static bool bytes_of(size_t n, size_t size, size_t *bytes)
{
	if (size != 0 && n > SIZE_MAX / size)
		return false;
	*bytes = n * size;
	if (*bytes == 0)
		*bytes = 1;
	return true;
}

void *rw_alloc_array(size_t n, size_t size)
{
	size_t bytes;
	return bytes_of(n, size, &bytes) ? hook(hook_ud, NULL, bytes) : NULL;
}

void *rw_alloc_zero(size_t n, size_t size)
{
	size_t bytes;
	if (!bytes_of(n, size, &bytes))
		return NULL;
	/* libc's calloc maps large blocks already zeroed: keep it for the
	 * default hook, which frees with free() too */
	if (hook == libc_alloc)
		return calloc(bytes, 1);
	void *p = hook(hook_ud, NULL, bytes);
	if (p)
		memset(p, 0, bytes);
	return p;
}

void *rw_realloc_array(void *p, size_t n, size_t size)
{
	size_t bytes;
	return bytes_of(n, size, &bytes) ? hook(hook_ud, p, bytes) : NULL;
}

void rw_free(void *p)
{
	if (p)
		hook(hook_ud, p, 0);
}
