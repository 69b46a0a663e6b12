/* railwave core: the one place every allocation goes through.
 *
 * As in Lua (lua_Alloc), one function does all of it: the core, and the
 * program's readers, allocate, grow and free through rw_alloc_array,
 * rw_alloc_zero, rw_realloc_array and rw_free, and these call the hook.
 * A program may install its own (a pool, a limit, a test that makes the
 * k-th allocation fail); every create or init then returns RW_ERR_NOMEM
 * when it fails, having freed what it took.
 */
#ifndef RAILWAVE_ALLOC_H
#define RAILWAVE_ALLOC_H

#include <stddef.h>

#include "railwave/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The hook. ptr NULL, size > 0: a new block of size bytes (uninitialised);
 * ptr not NULL, size > 0: ptr resized to size bytes, its contents kept
 * (realloc); ptr not NULL, size 0: ptr freed, return NULL. NULL for a
 * failure, leaving ptr as it was. It is never called with ptr NULL and
 * size 0, and size is never 0 for a block in use (a request of 0 bytes
 * asks for 1). The old size is not passed: an allocator that needs it keeps
 * its own header. ud is what rw_set_allocator was given. */
typedef void *(*rw_alloc_fn)(void *ud, void *ptr, size_t size);

/* Installs fn (NULL: the default, on malloc, realloc and free) and ud.
 * Not thread-safe, and blocks outlive it: set it once, before the first
 * allocation of the core (before any create, and before the sweep starts its
 * threads), and never while a block the old hook gave is still in use. An
 * fn called from several threads (a sweep's) must be thread-safe itself. */
RW_API void rw_set_allocator(rw_alloc_fn fn, void *ud);
/* The hook installed, and its ud in *ud unless ud is NULL. */
RW_API rw_alloc_fn rw_get_allocator(void **ud);

/* n blocks of size bytes from the hook: uninitialised, or zeroed; NULL when
 * n * size overflows or the hook fails. */
RW_API void *rw_alloc_array(size_t n, size_t size);
RW_API void *rw_alloc_zero(size_t n, size_t size);
/* p (NULL: a new block) resized to n blocks of size bytes, its contents
 * kept; NULL when n * size overflows or the hook fails, p then unchanged. */
RW_API void *rw_realloc_array(void *p, size_t n, size_t size);
/* Frees p (nothing for NULL). */
RW_API void rw_free(void *p);

#ifdef __cplusplus
}
#endif
#endif
