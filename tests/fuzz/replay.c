/* railwave fuzz targets without libFuzzer: every file of the directories
 * (or files) named on the command line through LLVMFuzzerTestOneInput,
 * in name order. A crash, a sanitizer finding or a hang (the test's
 * timeout) fails the test; an empty corpus fails too, so a corpus that
 * went missing is seen. */
#include "fuzz.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static int replay_file(const char *path)
{
	FILE *f = fopen(path, "rb");
	if (!f) {
		perror(path);
		return 1;
	}
	size_t cap = 4096, len = 0;
	uint8_t *data = malloc(cap);
	size_t r;
	while (data && (r = fread(data + len, 1, cap - len, f)) > 0) {
		len += r;
		if (len == cap) {
			uint8_t *more = realloc(data, 2 * cap);
			if (!more)
				free(data);
			data = more;
			cap *= 2;
		}
	}
	fclose(f);
	if (!data) {
		fprintf(stderr, "%s: out of memory\n", path);
		return 1;
	}
	/* a copy of exactly the input's size, as libFuzzer passes it, so
	 * AddressSanitizer sees a read past its end */
	uint8_t *exact = malloc(len ? len : 1);
	if (!exact) {
		free(data);
		return 1;
	}
	memcpy(exact, data, len);
	free(data);
	LLVMFuzzerTestOneInput(exact, len);
	free(exact);
	return 0;
}

int main(int argc, char **argv)
{
	int files = 0, failed = 0;
	for (int i = 1; i < argc; i++) {
		struct stat st;
		if (stat(argv[i], &st) != 0) {
			perror(argv[i]);
			return 1;
		}
		if (!S_ISDIR(st.st_mode)) {
			failed += replay_file(argv[i]);
			files++;
			continue;
		}
		struct dirent **names;
		int n = scandir(argv[i], &names, NULL, alphasort);
		if (n < 0) {
			perror(argv[i]);
			return 1;
		}
		for (int k = 0; k < n; k++) {
			char path[4096];
			snprintf(path, sizeof path, "%s/%s", argv[i], names[k]->d_name);
			if (names[k]->d_name[0] != '.' && stat(path, &st) == 0 &&
			    S_ISREG(st.st_mode)) {
				failed += replay_file(path);
				files++;
			}
			free(names[k]);
		}
		free(names);
	}
	printf("%d inputs replayed\n", files);
	if (files == 0) {
		fprintf(stderr, "no inputs found\n");
		return 1;
	}
	return failed ? 1 : 0;
}
