/* railwave fuzz targets: the input as a file, for readers that take a name. */
#include "fuzz.h"

#include <dirent.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char fuzz_dir[256];

static void fuzz_cleanup(void)
{
	DIR *dir = opendir(fuzz_dir);
	if (dir) {
		struct dirent *e;
		while ((e = readdir(dir)))
			if (e->d_name[0] != '.')
				unlinkat(dirfd(dir), e->d_name, 0);
		closedir(dir);
	}
	rmdir(fuzz_dir);
}

const char *fuzz_path(const char *name)
{
	static char path[512];
	if (!fuzz_dir[0]) {
		/* tmpfs when there is one: the file is rewritten for every input */
		const char *base = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : getenv("TMPDIR");
		snprintf(fuzz_dir, sizeof fuzz_dir, "%s/railwave-fuzz-XXXXXX",
		         base ? base : "/tmp");
		if (!mkdtemp(fuzz_dir)) {
			perror("fuzz: mkdtemp");
			abort();
		}
		atexit(fuzz_cleanup);
	}
	snprintf(path, sizeof path, "%s/%s", fuzz_dir, name);
	return path;
}

const char *fuzz_file(const char *name, const uint8_t *data, size_t size)
{
	const char *path = fuzz_path(name);
	int fd = open(path, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
	if (fd < 0) {
		perror("fuzz: open");
		abort();
	}
	for (size_t done = 0; done < size;) {
		ssize_t w = write(fd, data + done, size - done);
		if (w <= 0) {
			perror("fuzz: write");
			abort();
		}
		done += (size_t)w;
	}
	close(fd);
	return path;
}
