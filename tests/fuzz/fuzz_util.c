/* fuzz_util.c: scratch folder and file writing shared by the fuzz targets (libFuzzer and bounded driver). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "fuzz_target.h"
#include "mst_cleanup.h"

static char fuzz_dir[4096];

static void fuzz_remove_scratch(void)
{
    mst_rmtree(fuzz_dir);
}

const char *fuzz_scratch(void)
{
    if (!fuzz_dir[0]) {
        const char *t = getenv("TMPDIR");
        snprintf(fuzz_dir, sizeof fuzz_dir, "%s/aerocosim-fuzz-XXXXXX", t && t[0] ? t : "/tmp");
        if (!mkdtemp(fuzz_dir)) {
            perror("fuzz: mkdtemp");
            abort();
        }
        mst_cleanup_add(fuzz_dir);
        atexit(fuzz_remove_scratch);
    }
    return fuzz_dir;
}

int fuzz_write(const char *path, const uint8_t *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    if (!f)
        return -1;
    int ok = fwrite(data, 1, size, f) == size;
    return fclose(f) == 0 && ok ? 0 : -1;
}
