/* railwave fuzz targets: what they share.
 *
 * Each target is one LLVMFuzzerTestOneInput, linked either with libFuzzer
 * (-Dfuzz=enabled, clang) or with replay.c, a plain main() that feeds it
 * every file of the corpora, so the corpora are regression tests in every
 * build.
 */
#ifndef RAILWAVE_FUZZ_H
#define RAILWAVE_FUZZ_H

#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Writes data to the file `name` in a directory of this process's own (in
 * /dev/shm, or $TMPDIR without it; removed at exit) and returns its path,
 * for the readers that take a file name. Aborts when it cannot: a broken
 * harness, not a finding. */
const char *fuzz_file(const char *name, const uint8_t *data, size_t size);
/* The path of `name` in that directory, without writing it. */
const char *fuzz_path(const char *name);

#endif
