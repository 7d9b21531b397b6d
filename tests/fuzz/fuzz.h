/*
 * fuzz.h -- the libFuzzer entry point shared by the fuzz targets and by
 * replay_main.c, which runs the same targets over the corpus as ordinary
 * tests in builds without libFuzzer.
 */
#ifndef HYDROKIT_FUZZ_H
#define HYDROKIT_FUZZ_H

#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* Stops the process so that both libFuzzer and a replay test see a crash;
 * used when an input breaks a property the library promises. */
void fuzz_fail(const char *what, const uint8_t *data, size_t size);

#endif /* HYDROKIT_FUZZ_H */
