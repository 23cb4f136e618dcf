/* fuzz_state_sweep.c: every 4-byte word of the Trim and Mission state payloads set to hostile values (-3,
 * 100000, a NaN pattern), checksum recomputed, through the fuzz_state target: no crash.
 *
 * Regression of issue 14 item 3: Mission read out of bounds with segment index -3, 25 or 100000 (SIGSEGV);
 * Trim accepted a NaN time base. The target itself aborts on nothing here; a crash, a sanitizer report or
 * an instance left unusable (the target aborts if the genuine state cannot be set back) fails the test.
 */
#include <stdio.h>
#include <string.h>

#include "fuzz_target.h"

extern int fuzz_state_step;

int main(void)
{
    static const unsigned vals[3] = {0xfffffffdu /* -3 */, 100000u, 0x7ff80000u /* NaN high word */};
    long runs = 0;
    /* outputs are read after every accepted state; steps (1,000 times dearer) are left to fuzz.state */
    fuzz_state_step = 0;
    for (int unit = 0; unit < 2; ++unit)     /* Trim, Mission */
        for (int w = 1; w < 2; ++w)          /* the state after one step (segment indices set) */
            for (size_t word = 0; word < fuzz_state_words(unit); ++word)
                for (int v = 0; v < 3; ++v) {
                    unsigned char in[7] = {(unsigned char)(unit | w << 2), (unsigned char)word,
                                           (unsigned char)(word >> 8)};
                    memcpy(in + 3, &vals[v], 4);
                    LLVMFuzzerTestOneInput(in, sizeof in);
                    ++runs;
                }
    printf("fuzz_state_sweep: %ld deserialisations of edited Trim and Mission states, 0 crashes\n", runs);
    return 0;
}
