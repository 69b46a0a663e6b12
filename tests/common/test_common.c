/* The helpers the program and the renderer share: the writer of whole-or-
 * absent files (against the file system itself: modes, links, devices,
 * pipes, failures) and the nice axis numbers (against hand-worked values). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "afile.h"
#include "ticks.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

/* A fresh directory per test. */
static int setup_dir(void **state)
{
	char *dir = malloc(64);
	snprintf(dir, 64, "/tmp/railwave-afile-XXXXXX");
	if (!mkdtemp(dir))
		return -1;
	*state = dir;
	return 0;
}

static int teardown_dir(void **state)
{
	char cmd[128];
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", (char *)*state);
	int rc = system(cmd);
	free(*state);
	return rc == 0 ? 0 : -1;
}

static void path_in(char *out, size_t cap, const char *dir, const char *name)
{
	int n = snprintf(out, cap, "%s/%s", dir, name);
	assert_true(n > 0 && (size_t)n < cap);
}

static void read_all(const char *path, char *buf, size_t cap)
{
	FILE *f = fopen(path, "rb");
	assert_non_null(f);
	size_t n = fread(buf, 1, cap - 1, f);
	buf[n] = '\0';
	fclose(f);
}

/* The names in dir other than . and .., joined by spaces. */
static void list_dir(const char *dir, char *out, size_t cap)
{
	DIR *d = opendir(dir);
	assert_non_null(d);
	out[0] = '\0';
	for (struct dirent *e; (e = readdir(d)) != NULL;) {
		if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
			continue;
		size_t len = strlen(out);
		snprintf(out + len, cap - len, "%s%s", len ? " " : "", e->d_name);
	}
	closedir(d);
}

static void a_new_file_gets_the_umask_mode_and_nothing_else_is_left(void **state)
{
	const char *dir = *state;
	char p[256], got[64], names[256];
	path_in(p, sizeof p, dir, "new.csv");
	mode_t old = umask(027);
	assert_int_equal(afile_write_all(p, "a,b\n", 4), 0);
	umask(old);
	read_all(p, got, sizeof got);
	assert_string_equal(got, "a,b\n");
	struct stat st;
	assert_int_equal(stat(p, &st), 0);
	assert_int_equal(st.st_mode & 07777, 0640);
	list_dir(dir, names, sizeof names);
	assert_string_equal(names, "new.csv");
}

static void a_replaced_file_keeps_its_mode(void **state)
{
	const char *dir = *state;
	char p[256], got[64];
	path_in(p, sizeof p, dir, "old.csv");
	assert_int_equal(afile_write_all(p, "old", 3), 0);
	assert_int_equal(chmod(p, 0604), 0);
	assert_int_equal(afile_write_all(p, "new", 3), 0);
	read_all(p, got, sizeof got);
	assert_string_equal(got, "new");
	struct stat st;
	assert_int_equal(stat(p, &st), 0);
	assert_int_equal(st.st_mode & 07777, 0604);
}

static void a_symbolic_link_stays_and_its_target_is_replaced(void **state)
{
	const char *dir = *state;
	char target[256], link[256], dangling[256], made[256], got[64];
	path_in(target, sizeof target, dir, "target.csv");
	path_in(link, sizeof link, dir, "link.csv");
	assert_int_equal(afile_write_all(target, "before", 6), 0);
	assert_int_equal(symlink("target.csv", link), 0);
	assert_int_equal(afile_write_all(link, "after", 5), 0);
	struct stat st;
	assert_int_equal(lstat(link, &st), 0);
	assert_true(S_ISLNK(st.st_mode));
	read_all(target, got, sizeof got);
	assert_string_equal(got, "after");
	/* a dangling link: what it points to is created */
	path_in(dangling, sizeof dangling, dir, "dangling.csv");
	path_in(made, sizeof made, dir, "made.csv");
	assert_int_equal(symlink("made.csv", dangling), 0);
	assert_int_equal(afile_write_all(dangling, "x", 1), 0);
	assert_int_equal(lstat(dangling, &st), 0);
	assert_true(S_ISLNK(st.st_mode));
	read_all(made, got, sizeof got);
	assert_string_equal(got, "x");
}

/* A relative link into another directory: what it points to is replaced,
 * in that directory, and the link's own directory gets no stray file. */
static void a_relative_link_into_another_directory(void **state)
{
	const char *dir = *state;
	char sub[256], target[256], link[256], got[64], names[256];
	path_in(sub, sizeof sub, dir, "sub");
	assert_int_equal(mkdir(sub, 0700), 0);
	path_in(target, sizeof target, sub, "t.csv");
	path_in(link, sizeof link, dir, "l.csv");
	assert_int_equal(afile_write_all(target, "before", 6), 0);
	assert_int_equal(symlink("sub/t.csv", link), 0);
	assert_int_equal(afile_write_all(link, "after", 5), 0);
	read_all(target, got, sizeof got);
	assert_string_equal(got, "after");
	list_dir(dir, names, sizeof names);
	assert_true(strcmp(names, "sub l.csv") == 0 || strcmp(names, "l.csv sub") == 0);
	list_dir(sub, names, sizeof names);
	assert_string_equal(names, "t.csv");
}

/* A name of 255 bytes, the most a directory entry takes, is written: the
 * temporary name is cut to fit, not refused. */
static void the_longest_name_is_written(void **state)
{
	char p[600], got[8];
	int n = snprintf(p, sizeof p, "%s/", (const char *)*state);
	memset(p + n, 'y', 255);
	p[n + 255] = '\0';
	assert_int_equal(afile_write_all(p, "ok", 2), 0);
	read_all(p, got, sizeof got);
	assert_string_equal(got, "ok");
}

/* /dev/stdout, /dev/fd/N and /proc/self/fd/N write through the process's
 * own descriptor: to a file opened for appending, the bytes are appended
 * where the shell's `>>` would put them, and the file is not replaced. */
static void own_descriptors_are_written_through(void **state)
{
	const char *dir = *state;
	char p[256], got[64], fdpath[64];
	path_in(p, sizeof p, dir, "log");
	assert_int_equal(afile_write_all(p, "head,", 5), 0);
	struct stat before, after;
	assert_int_equal(stat(p, &before), 0);
	int fd = open(p, O_WRONLY | O_APPEND);
	assert_true(fd >= 0);
	for (int i = 0; i < 2; i++) {
		if (i == 0)
			snprintf(fdpath, sizeof fdpath, "/dev/fd/%d", fd);
		else
			snprintf(fdpath, sizeof fdpath, "/proc/self/fd/%d", fd);
		afile f;
		assert_int_equal(afile_open(&f, fdpath), 0);
		assert_true(f.through);
		assert_int_equal(afile_write(&f, i ? "b," : "a,", 2), 0);
		assert_int_equal(afile_commit(&f), 0);
	}
	/* /dev/stdout of a child whose standard output is that file */
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		dup2(fd, STDOUT_FILENO);
		_exit(afile_write_all("/dev/stdout", "c", 1) == 0 ? 0 : 1);
	}
	int status;
	assert_int_equal(waitpid(pid, &status, 0), pid);
	assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
	close(fd);
	read_all(p, got, sizeof got);
	assert_string_equal(got, "head,a,b,c");
	assert_int_equal(stat(p, &after), 0);
	assert_true(after.st_ino == before.st_ino); /* the same file, not a replacement */
}

static void a_cycle_of_links_is_refused(void **state)
{
	const char *dir = *state;
	char a[256], b[256];
	path_in(a, sizeof a, dir, "a");
	path_in(b, sizeof b, dir, "b");
	assert_int_equal(symlink("b", a), 0);
	assert_int_equal(symlink("a", b), 0);
	assert_int_equal(afile_write_all(a, "x", 1), ELOOP);
}

static void dev_null_is_written_through_and_stays_a_device(void **state)
{
	(void)state;
	afile f;
	assert_int_equal(afile_open(&f, "/dev/null"), 0);
	assert_true(f.through);
	assert_string_equal(f.tmp, "");
	assert_int_equal(afile_write(&f, "abc", 3), 0);
	assert_int_equal(afile_commit(&f), 0);
	struct stat st;
	assert_int_equal(stat("/dev/null", &st), 0);
	assert_true(S_ISCHR(st.st_mode));
}

static void a_pipe_gets_the_bytes_and_without_a_reader_fails_at_once(void **state)
{
	const char *dir = *state;
	char fifo[256];
	path_in(fifo, sizeof fifo, dir, "fifo");
	assert_int_equal(mkfifo(fifo, 0600), 0);
	/* no reader: ENXIO at once, the pipe is still a pipe */
	assert_int_equal(afile_write_all(fifo, "x", 1), ENXIO);
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) { /* the reader: exit 0 when it read exactly "hello" */
		int fd = open(fifo, O_RDONLY);
		char buf[16] = "";
		ssize_t n = 0, r;
		while ((r = read(fd, buf + n, sizeof buf - 1 - (size_t)n)) > 0)
			n += r;
		_exit(n == 5 && memcmp(buf, "hello", 5) == 0 ? 0 : 1);
	}
	int e = -1;
	for (int i = 0; i < 2000 && e != 0; i++) { /* until the reader has opened it */
		e = afile_write_all(fifo, "hello", 5);
		if (e == ENXIO)
			usleep(1000);
	}
	assert_int_equal(e, 0);
	int status;
	assert_int_equal(waitpid(pid, &status, 0), pid);
	assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
	struct stat st;
	assert_int_equal(stat(fifo, &st), 0);
	assert_true(S_ISFIFO(st.st_mode));
}

static void a_directory_is_refused(void **state)
{
	assert_int_equal(afile_write_all(*state, "x", 1), EISDIR);
}

static void abort_and_a_failed_write_leave_the_old_file_and_no_temporary(void **state)
{
	const char *dir = *state;
	char p[256], got[64], names[256];
	path_in(p, sizeof p, dir, "keep.csv");
	assert_int_equal(afile_write_all(p, "old", 3), 0);
	afile f;
	assert_int_equal(afile_open(&f, p), 0);
	assert_int_equal(afile_write(&f, "half", 4), 0);
	afile_abort(&f);
	read_all(p, got, sizeof got);
	assert_string_equal(got, "old");
	/* a write past the file-size limit fails with EFBIG in a child */
	pid_t pid = fork();
	assert_true(pid >= 0);
	if (pid == 0) {
		signal(SIGXFSZ, SIG_IGN);
		struct rlimit rl = {4096, 4096};
		setrlimit(RLIMIT_FSIZE, &rl);
		static char big[8192];
		_exit(afile_write_all(p, big, sizeof big) == EFBIG ? 0 : 1);
	}
	int status;
	assert_int_equal(waitpid(pid, &status, 0), pid);
	assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
	read_all(p, got, sizeof got);
	assert_string_equal(got, "old");
	list_dir(dir, names, sizeof names);
	assert_string_equal(names, "keep.csv");
}

static void a_missing_directory_reports_enoent(void **state)
{
	char p[256];
	path_in(p, sizeof p, *state, "no/such/dir.csv");
	assert_int_equal(afile_write_all(p, "x", 1), ENOENT);
	char dir[256];
	afile_dirname(p, dir, sizeof dir);
	char want[256];
	path_in(want, sizeof want, *state, "no/such");
	assert_string_equal(dir, want);
	afile_dirname("plain.csv", dir, sizeof dir);
	assert_string_equal(dir, ".");
	afile_dirname("/top.csv", dir, sizeof dir);
	assert_string_equal(dir, "/");
}

static void ticks_match_hand_worked_values(void **state)
{
	(void)state;
	/* floor: the largest 1, 2, 5 x 10^n at most v */
	assert_true(ticks_floor125(0.37) == 0.2);
	assert_true(ticks_floor125(7.0) == 5.0);
	assert_true(fabs(ticks_floor125(1999.0) - 1000.0) < 1e-9);
	/* ceil: the smallest 1, 2, 5, 10 x 10^n at least v */
	assert_true(ticks_ceil125(0.37) == 0.5);
	assert_true(fabs(ticks_ceil125(6.0) - 10.0) < 1e-12);
	assert_true(ticks_ceil125(2.0) == 2.0);
	/* the finer ladder */
	assert_true(fabs(ticks_ceil_fine(1.3) - 1.5) < 1e-12);
	assert_true(fabs(ticks_ceil_fine(7.1) - 8.0) < 1e-12);
	assert_true(ticks_ceil_fine(-1.0) == 1.0);
	assert_true(ticks_ceil_fine((double)NAN) == 1.0);
	/* a range: 0.3 .. 2.7 mm with five ticks: step 0.5, limits 0 .. 3 */
	double lo, hi, step;
	ticks_range(0.3, 2.7, 5, &lo, &hi, &step);
	assert_true(fabs(step - 0.5) < 1e-12 && fabs(lo) < 1e-12 && fabs(hi - 3.0) < 1e-12);
	/* an empty range widens by 10 % either way: 1.8 .. 2.2 over four
	 * ticks is a step of 0.1 and those very limits */
	ticks_range(2.0, 2.0, 4, &lo, &hi, &step);
	assert_true(fabs(step - 0.1) < 1e-12 && fabs(lo - 1.8) < 1e-9 && fabs(hi - 2.2) < 1e-9);
	/* the decimals a label of a 1-2-5 step needs: 0.05 two, 0.5 one, 2 none */
	assert_int_equal(ticks_decimals(0.05, 6), 2);
	assert_int_equal(ticks_decimals(0.5, 6), 1);
	assert_int_equal(ticks_decimals(1.0, 6), 0);
	assert_int_equal(ticks_decimals(20.0, 6), 0);
	assert_int_equal(ticks_decimals(1e-9, 4), 4);
	/* never more than 1.5 x the intervals asked for: the step is chosen so
	 * that span / step <= 1.5 ticks, and rounding the limits out to whole
	 * steps adds at most one more interval */
	for (double span = 0.011; span < 1e4; span *= 1.37) {
		ticks_range(0.0, span, 6, &lo, &hi, &step);
		assert_true((hi - lo) / step <= 1.5 * 6 + 1.0 + 1e-9);
		assert_true(lo <= 0.0 && hi >= span);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
	    cmocka_unit_test_setup_teardown(a_new_file_gets_the_umask_mode_and_nothing_else_is_left,
	                                    setup_dir, teardown_dir),
	    cmocka_unit_test_setup_teardown(a_replaced_file_keeps_its_mode, setup_dir,
	                                    teardown_dir),
	    cmocka_unit_test_setup_teardown(a_symbolic_link_stays_and_its_target_is_replaced,
	                                    setup_dir, teardown_dir),
	    cmocka_unit_test_setup_teardown(a_relative_link_into_another_directory, setup_dir,
	                                    teardown_dir),
	    cmocka_unit_test_setup_teardown(the_longest_name_is_written, setup_dir, teardown_dir),
	    cmocka_unit_test_setup_teardown(own_descriptors_are_written_through, setup_dir,
	                                    teardown_dir),
	    cmocka_unit_test_setup_teardown(a_cycle_of_links_is_refused, setup_dir, teardown_dir),
	    cmocka_unit_test(dev_null_is_written_through_and_stays_a_device),
	    cmocka_unit_test_setup_teardown(
	        a_pipe_gets_the_bytes_and_without_a_reader_fails_at_once, setup_dir, teardown_dir),
	    cmocka_unit_test_setup_teardown(a_directory_is_refused, setup_dir, teardown_dir),
	    cmocka_unit_test_setup_teardown(
	        abort_and_a_failed_write_leave_the_old_file_and_no_temporary, setup_dir,
	        teardown_dir),
	    cmocka_unit_test_setup_teardown(a_missing_directory_reports_enoent, setup_dir,
	                                    teardown_dir),
	    cmocka_unit_test(ticks_match_hand_worked_values),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
