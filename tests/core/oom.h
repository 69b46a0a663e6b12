/* The failing allocator of the out-of-memory tests (tests/core/test_oom.c,
 * tests/app/test_oom_readers.c), installed through rw_set_allocator: it
 * counts the blocks outstanding and refuses the k-th allocation of a call,
 * alone or with every one after it. Include after cmocka.h. */
#ifndef RW_TEST_OOM_H
#define RW_TEST_OOM_H

#include "railwave/alloc.h"

#include <stdbool.h>
#include <stdatomic.h>
#include <stdlib.h>

/* The test allocator. Atomic, though the calls under test run on this
 * thread alone, so that nothing here depends on that. */
static struct {
	atomic_long live;    /* blocks outstanding */
	atomic_long calls;   /* allocations (new or resized) since armed */
	atomic_long fail_at; /* the call that fails, from 1; 0: none */
	atomic_bool onward;  /* and every call after it: memory stays short */
	atomic_long failed;  /* how many were refused */
	atomic_bool armed;   /* counting calls (the setup of a case is not) */
} oom;

static inline void *oom_alloc(void *ud, void *ptr, size_t size)
{
	(void)ud;
	assert_true(ptr || size > 0); /* the hook's contract */
	if (size == 0) {
		free(ptr);
		atomic_fetch_sub(&oom.live, 1);
		return NULL;
	}
	if (atomic_load(&oom.armed)) {
		long k = atomic_fetch_add(&oom.calls, 1) + 1;
		long at = atomic_load(&oom.fail_at);
		if (at > 0 && (k == at || (k > at && atomic_load(&oom.onward)))) {
			atomic_fetch_add(&oom.failed, 1);
			return NULL;
		}
	}
	void *p = realloc(ptr, size);
	if (p && !ptr)
		atomic_fetch_add(&oom.live, 1);
	return p;
}

/* Around the call under test only. */
static inline void oom_arm(void) { atomic_store(&oom.armed, true); }
static inline void oom_disarm(void) { atomic_store(&oom.armed, false); }

/* One case: sets up what it needs, calls the function under test between
 * oom_arm() and oom_disarm(), checks what it can of the state left,
 * destroys all and returns the call's outcome (a status, an exit code). */
typedef int (*oom_case)(void);

/* Runs c once to count its allocations N, then for each k in 1..N twice:
 * with the k-th refused alone, and with it and every one after (memory
 * that stays short, so that a recovery that allocates fails too): each run
 * must come to `nomem` (0 is success) and leave no block behind; say
 * names an outcome in the messages. */
static inline void oom_every_allocation(oom_case c, const char *name, int nomem,
                                        const char *(*say)(int))
{
	rw_set_allocator(oom_alloc, NULL);
	atomic_store(&oom.live, 0);
	atomic_store(&oom.calls, 0);
	atomic_store(&oom.fail_at, 0);
	atomic_store(&oom.failed, 0);
	int st = c();
	long n = atomic_load(&oom.calls);
	if (st != 0)
		fail_msg("%s without failures: %s", name, say(st));
	if (atomic_load(&oom.live) != 0)
		fail_msg("%s without failures leaks %ld blocks", name, atomic_load(&oom.live));
	if (n == 0)
		fail_msg("%s allocates nothing: the case tests nothing", name);
	for (long i = 0; i < 2 * n; i++) {
		const long k = i / 2 + 1;
		const bool onward = i % 2;
		const char *which = onward ? "and those after refused" : "refused";
		atomic_store(&oom.calls, 0);
		atomic_store(&oom.fail_at, k);
		atomic_store(&oom.onward, onward);
		atomic_store(&oom.failed, 0);
		st = c();
		if (atomic_load(&oom.failed) < 1)
			fail_msg("%s: allocation %ld of %ld was never made", name, k, n);
		if (st != nomem)
			fail_msg("%s with allocation %ld of %ld %s: \"%s\", not \"%s\"", name, k, n,
			         which, say(st), say(nomem));
		if (atomic_load(&oom.live) != 0)
			fail_msg("%s with allocation %ld of %ld %s leaks %ld blocks", name, k, n,
			         which, atomic_load(&oom.live));
	}
	atomic_store(&oom.onward, false);
	rw_set_allocator(NULL, NULL);
	print_message("%s: %ld allocations, each refused alone and with all after\n", name, n);
}

#endif
