/* mst_unzip.c: zip extraction into a private mkdtemp directory with minizip. */
#include "mst_unzip.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <unzip.h>

int mst_zip_name_safe(const char *name)
{
    if (!name || !name[0] || name[0] == '/' || strchr(name, '\\'))
        return 0;
    if (((name[0] >= 'A' && name[0] <= 'Z') || (name[0] >= 'a' && name[0] <= 'z')) && name[1] == ':')
        return 0;
    /* No path component may be "..": check every component between slashes. */
    for (const char *s = name; *s;) {
        const char *e = strchr(s, '/');
        size_t n = e ? (size_t)(e - s) : strlen(s);
        if (n == 2 && s[0] == '.' && s[1] == '.')
            return 0;
        s += n;
        if (*s == '/')
            ++s;
    }
    return 1;
}

/* mkdir -p for every parent directory of path (which lies under an existing root). */
static int make_parents(char *path)
{
    for (char *s = strchr(path + 1, '/'); s; s = strchr(s + 1, '/')) {
        *s = '\0';
        int r = mkdir(path, 0700);
        int e = errno;
        *s = '/';
        if (r != 0 && e != EEXIST)
            return -1;
    }
    return 0;
}

static int extract_current(unzFile uz, const char *dest, char *err, size_t err_len, const char *zip_path,
                           const char *name)
{
    int rc = unzOpenCurrentFile(uz);
    if (rc != UNZ_OK) {
        snprintf(err, err_len, "%s: cannot open zip entry \"%s\" (minizip error %d)", zip_path, name, rc);
        return -1;
    }
    FILE *out = fopen(dest, "wb");
    if (!out) {
        snprintf(err, err_len, "%s: cannot create %s: %s", zip_path, dest, strerror(errno));
        unzCloseCurrentFile(uz);
        return -1;
    }
    char buf[16384];
    int n, fail = 0;
    while ((n = unzReadCurrentFile(uz, buf, sizeof buf)) > 0)
        if (fwrite(buf, 1, (size_t)n, out) != (size_t)n) {
            fail = 1;
            break;
        }
    if (n < 0) {
        snprintf(err, err_len, "%s: zip entry \"%s\" is corrupt (minizip error %d)", zip_path, name, n);
        fail = 1;
    } else if (fail)
        snprintf(err, err_len, "%s: cannot write %s: %s", zip_path, dest, strerror(errno));
    if (fclose(out) != 0 && !fail) {
        snprintf(err, err_len, "%s: cannot write %s: %s", zip_path, dest, strerror(errno));
        fail = 1;
    }
    /* unzCloseCurrentFile checks the CRC of a fully read entry. */
    rc = unzCloseCurrentFile(uz);
    if (!fail && rc != UNZ_OK) {
        snprintf(err, err_len, "%s: zip entry \"%s\" fails its CRC check (minizip error %d)", zip_path, name, rc);
        fail = 1;
    }
    return fail ? -1 : 0;
}

char *mst_unzip_to_tmp(const char *zip_path, char *err, size_t err_len)
{
    char dummy[1];
    if (!err || err_len == 0) {
        err = dummy;
        err_len = sizeof dummy;
    }
    err[0] = '\0';
    FILE *probe = fopen(zip_path, "rb");
    if (!probe) {
        snprintf(err, err_len, "%s: cannot open: %s", zip_path, strerror(errno));
        return NULL;
    }
    fclose(probe);
    unzFile uz = unzOpen64(zip_path);
    if (!uz) {
        snprintf(err, err_len, "%s: not a zip archive (an FMU is a zip file)", zip_path);
        return NULL;
    }
    const char *tmp = getenv("TMPDIR");
    if (!tmp || !tmp[0])
        tmp = "/tmp";
    size_t dn = strlen(tmp) + sizeof "/aerocosim-XXXXXX";
    char *dir = malloc(dn);
    if (!dir) {
        snprintf(err, err_len, "%s: out of memory", zip_path);
        unzClose(uz);
        return NULL;
    }
    snprintf(dir, dn, "%s/aerocosim-XXXXXX", tmp);
    if (!mkdtemp(dir)) {
        snprintf(err, err_len, "%s: cannot create a temporary directory under %s: %s", zip_path, tmp,
                 strerror(errno));
        free(dir);
        unzClose(uz);
        return NULL;
    }
    int fail = 0;
    int rc = unzGoToFirstFile(uz);
    if (rc != UNZ_OK && rc != UNZ_END_OF_LIST_OF_FILE) {
        snprintf(err, err_len, "%s: cannot read the zip directory (minizip error %d)", zip_path, rc);
        fail = 1;
    }
    for (; rc == UNZ_OK && !fail; rc = unzGoToNextFile(uz)) {
        char name[4096];
        unz_file_info64 info;
        if (unzGetCurrentFileInfo64(uz, &info, name, sizeof name, NULL, 0, NULL, 0) != UNZ_OK) {
            snprintf(err, err_len, "%s: cannot read a zip entry header", zip_path);
            fail = 1;
            break;
        }
        if (!mst_zip_name_safe(name)) {
            snprintf(err, err_len, "%s: zip entry \"%s\" would be written outside the FMU directory "
                     "(absolute path or \"..\"): refused", zip_path, name);
            fail = 1;
            break;
        }
        size_t pn = strlen(dir) + 1 + strlen(name) + 1;
        char *dest = malloc(pn);
        if (!dest) {
            snprintf(err, err_len, "%s: out of memory", zip_path);
            fail = 1;
            break;
        }
        snprintf(dest, pn, "%s/%s", dir, name);
        size_t ln = strlen(dest);
        if (make_parents(dest) != 0) {
            snprintf(err, err_len, "%s: cannot create the directories of %s: %s", zip_path, dest, strerror(errno));
            fail = 1;
        } else if (ln > 0 && dest[ln - 1] == '/') {
            /* A directory entry. */
            dest[ln - 1] = '\0';
            if (mkdir(dest, 0700) != 0 && errno != EEXIST) {
                snprintf(err, err_len, "%s: cannot create %s: %s", zip_path, dest, strerror(errno));
                fail = 1;
            }
        } else if (extract_current(uz, dest, err, err_len, zip_path, name) != 0)
            fail = 1;
        free(dest);
    }
    if (!fail && rc != UNZ_END_OF_LIST_OF_FILE) {
        snprintf(err, err_len, "%s: cannot read the zip directory (minizip error %d)", zip_path, rc);
        fail = 1;
    }
    unzClose(uz);
    if (fail) {
        mst_rmtree(dir);
        free(dir);
        return NULL;
    }
    return dir;
}
