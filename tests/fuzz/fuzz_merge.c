/* Fuzz target: the shard files of railwave merge (app/commands/merge.c),
 * read, checked and put together, with the Monte Carlo statistics
 * (--stats) written when the shards hold a Monte Carlo sweep.
 *
 * The input is up to FUZZ_MAX_SHARDS files, one after the other, each
 * ending at a line that is "%%" alone (the dictionary has it). */
#include "fuzz.h"

#include "commands/merge.h"

#include <stdio.h>
#include <string.h>

#define FUZZ_MAX_SHARDS 8

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static char names[FUZZ_MAX_SHARDS][512];
	const char *paths[FUZZ_MAX_SHARDS];
	static const char sep[] = "%%\n";
	int n = 0;
	size_t at = 0;
	while (n < FUZZ_MAX_SHARDS) {
		size_t end = size;
		for (size_t i = at; i + 3 <= size; i++)
			if ((i == at || data[i - 1] == '\n') && memcmp(data + i, sep, 3) == 0) {
				end = i;
				break;
			}
		if (n == FUZZ_MAX_SHARDS - 1)
			end = size;
		char name[32];
		snprintf(name, sizeof name, "shard%d.csv", n);
		snprintf(names[n], sizeof names[n], "%s", fuzz_file(name, data + at, end - at));
		paths[n] = names[n];
		n++;
		if (end == size)
			break;
		at = end + 3;
	}
	static diag d;
	diag_init(&d);
	textbuf tb;
	textbuf_init(&tb);
	merge_shards(n, paths, fuzz_path("stats.csv"), &tb, &d);
	textbuf_free(&tb);
	return 0;
}
