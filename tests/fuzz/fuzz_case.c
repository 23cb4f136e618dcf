/* fuzz_case.c: fuzz target of the case files (case.json, load_cases.json, mission.json, jig.json).
 *
 * The first input byte chooses the file (mod 4) that the rest replaces in a copy of the a320 case
 * (FUZZ_CASE_DIR, compiled in); then the case is loaded (mst_case_load) and the mission file parsed
 * (mst_mission_program_load), as every coupled command does.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "fuzz_target.h"
#include "mst_case.h"
#include "mst_mission_program.h"

static const char *const fuzz_files[4] = {"case.json", "load_cases.json", "mission.json", "jig.json"};

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char dir[4200], path[4400], err[2048];
    snprintf(dir, sizeof dir, "%s/case", fuzz_scratch());
    if (size < 1)
        return 0;
    for (int k = 0; k < 4; ++k) { /* a fresh copy of the four files each time (a few kB) */
        char src[4200];
        snprintf(src, sizeof src, "%s/%s", FUZZ_CASE_DIR, fuzz_files[k]);
        FILE *f = fopen(src, "rb");
        if (!f)
            abort();
        static unsigned char buf[1 << 16];
        size_t n = fread(buf, 1, sizeof buf, f);
        fclose(f);
        mkdir(dir, 0700);
        snprintf(path, sizeof path, "%s/%s", dir, fuzz_files[k]);
        if (fuzz_write(path, buf, n) != 0)
            abort();
    }
    snprintf(path, sizeof path, "%s/%s", dir, fuzz_files[data[0] % 4]);
    if (fuzz_write(path, data + 1, size - 1) != 0)
        return 0;
    mst_case *c = mst_case_load(dir, err, sizeof err);
    mst_case_free(&c);
    mst_mission_program prog;
    snprintf(path, sizeof path, "%s/mission.json", dir);
    mst_mission_program_load(path, &prog, err, sizeof err);
    return 0;
}
