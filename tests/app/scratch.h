/* A scratch directory for the app's cmocka tests: made before the group
 * (group setup make_dir), removed after it (remove_dir), and files in it
 * with a given text (file_with). Included by one test file each. */
#ifndef RAILWAVE_TEST_SCRATCH_H
#define RAILWAVE_TEST_SCRATCH_H

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char dir[64]; /* a fresh directory for the files */

static int make_dir(void **state)
{
	(void)state;
	strcpy(dir, "/tmp/railwave-test-XXXXXX");
	return mkdtemp(dir) ? 0 : -1;
}

static int remove_dir(void **state)
{
	(void)state;
	char cmd[128];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	return system(cmd) == 0 ? 0 : -1;
}

/* dir/name holding text; its path, in one of a few static buffers (the
 * last eight stay valid). */
static const char *file_with(const char *name, const char *text)
{
	static char paths[8][128];
	static int next;
	char *path = paths[next++ % 8];
	snprintf(path, sizeof paths[0], "%s/%s", dir, name);
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fputs(text, f);
	assert_int_equal(fclose(f), 0);
	return path;
}

#endif
