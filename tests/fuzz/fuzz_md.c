/* fuzz_md.c: fuzz target of the modelDescription parser and checker (mst_md_parse, mst_check_md). */
#include <stdio.h>

#include "fuzz_target.h"
#include "mst_check.h"
#include "mst_md.h"

static void fuzz_quiet(void *user, const char *where, const char *rule)
{
    (void)user, (void)where, (void)rule;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char path[4200], err[1024];
    snprintf(path, sizeof path, "%s/modelDescription.xml", fuzz_scratch());
    if (fuzz_write(path, data, size) != 0)
        return 0;
    mst_md *md = mst_md_parse(path, err, sizeof err);
    if (md) {
        mst_check_md(md, fuzz_quiet, NULL);
        for (size_t i = 0; i < md->n_vars; ++i) /* every name must be found again by the index */
            if (mst_md_find(md, md->vars[i].name) < 0)
                __builtin_trap();
    }
    mst_md_free(&md);
    return 0;
}
