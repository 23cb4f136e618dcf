/* fuzz_target.h: the libFuzzer entry point every fuzz target defines, and what the bounded driver offers it.
 *
 * Under clang with -fsanitize=fuzzer a target links with libFuzzer, which calls LLVMFuzzerTestOneInput;
 * in the normal suite it links with fuzz_driver.c, which replays the committed corpus and a fixed number
 * of seeded mutations of it. A target must never crash, leak or hang on any input.
 */
#ifndef FUZZ_TARGET_H
#define FUZZ_TARGET_H

#include <stddef.h>
#include <stdint.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* A private scratch folder for the process (created on first use, under $TMPDIR or /tmp). */
const char *fuzz_scratch(void);

/* Writes data to path; 0 or -1. */
int fuzz_write(const char *path, const uint8_t *data, size_t size);

/* fuzz_state.c only: the number of 4-byte payload words of unit k's serialised state (0 Trim, 1 Mission,
 * 2 Aerodynamics, 3 Structure). */
size_t fuzz_state_words(int k);

#endif
