/* fmu_mdgen_main.c: mdgen_<Id>, prints the modelDescription.xml of the unit it is linked with.
 * Usage: mdgen_<Id> [-o out.xml]   (stdout without -o). Exit status 1 with a message on stderr on failure;
 * with -o the file is written only on success (via a temporary file), so a build never sees half an XML. */
#include <stdio.h>
#include <string.h>

#include "fmu_md_write.h"

int main(int argc, char **argv)
{
    const char *path = NULL;
    if (argc == 3 && strcmp(argv[1], "-o") == 0)
        path = argv[2];
    else if (argc != 1) {
        fprintf(stderr, "usage: %s [-o modelDescription.xml]\n", argv[0]);
        return 2;
    }
    char err[9000], tmp[4096];
    FILE *out = stdout;
    if (path) {
        snprintf(tmp, sizeof tmp, "%s.tmp", path);
        out = fopen(tmp, "w");
        if (!out) {
            fprintf(stderr, "%s: cannot write '%s'\n", argv[0], tmp);
            return 1;
        }
    }
    int rc = fmu_md_write(&fmu_this_unit, out, err, sizeof err);
    if (path) {
        if (fclose(out) != 0 && rc == 0) {
            snprintf(err, sizeof err, "error closing '%s'", tmp);
            rc = -1;
        }
        if (rc == 0 && rename(tmp, path) != 0) {
            snprintf(err, sizeof err, "cannot rename '%s' to '%s'", tmp, path);
            rc = -1;
        }
        if (rc != 0)
            remove(tmp);
    }
    if (rc != 0) {
        fprintf(stderr, "%s: %s\n", argv[0], err);
        return 1;
    }
    return 0;
}
