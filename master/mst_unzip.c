/* mst_unzip.c: zip extraction into a private mkdtemp directory with minizip. */
#include "mst_unzip.h"

#include <errno.h>
#include <fcntl.h>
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

/* The limits, with the environment's overrides; -1 with err naming a malformed variable. */
int mst_unzip_limits_get(mst_unzip_limits *l, char *err, size_t err_len)
{
    static const char *const names[3] = {"AEROCOSIM_UNZIP_MAX_ENTRIES", "AEROCOSIM_UNZIP_MAX_ENTRY_BYTES",
                                         "AEROCOSIM_UNZIP_MAX_TOTAL_BYTES"};
    unsigned long long *v[3] = {&l->max_entries, &l->max_entry_bytes, &l->max_total_bytes};
    l->max_entries = MST_UNZIP_MAX_ENTRIES;
    l->max_entry_bytes = MST_UNZIP_MAX_ENTRY_BYTES;
    l->max_total_bytes = MST_UNZIP_MAX_TOTAL_BYTES;
    for (int i = 0; i < 3; ++i) {
        const char *e = getenv(names[i]);
        if (!e || !e[0])
            continue;
        char *end = NULL;
        errno = 0;
        unsigned long long x = strtoull(e, &end, 10);
        if (*end || errno || x == 0 || e[0] == '-') {
            snprintf(err, err_len, "environment variable %s = \"%s\": must be a positive integer", names[i], e);
            return -1;
        }
        *v[i] = x;
    }
    return 0;
}

/* Extracts the current entry into dest, a new file (O_EXCL: a second entry of the same name is refused),
 * counting the bytes actually inflated against the limits (the header's sizes are not trusted). */
static int extract_current(unzFile uz, const char *dest, char *err, size_t err_len, const char *zip_path,
                           const char *name, const mst_unzip_limits *lim, unsigned long long *total)
{
    int rc = unzOpenCurrentFile(uz);
    if (rc != UNZ_OK) {
        snprintf(err, err_len, "%s: cannot open zip entry \"%s\" (minizip error %d)", zip_path, name, rc);
        return -1;
    }
    FILE *out = fopen(dest, "wbx");
    if (!out) {
        if (errno == EEXIST)
            snprintf(err, err_len, "%s: zip entry \"%s\" appears twice in the archive: refused (which one counts "
                     "is not defined)", zip_path, name);
        else
            snprintf(err, err_len, "%s: cannot create %s: %s", zip_path, dest, strerror(errno));
        unzCloseCurrentFile(uz);
        return -1;
    }
    char buf[16384];
    int n, fail = 0;
    unsigned long long size = 0;
    while ((n = unzReadCurrentFile(uz, buf, sizeof buf)) > 0) {
        size += (unsigned long long)n;
        *total += (unsigned long long)n;
        if (size > lim->max_entry_bytes || *total > lim->max_total_bytes) {
            snprintf(err, err_len, "%s: zip entry \"%s\": extracting it exceeds the limit of %llu bytes per entry or "
                     "%llu bytes in all (AEROCOSIM_UNZIP_MAX_ENTRY_BYTES, AEROCOSIM_UNZIP_MAX_TOTAL_BYTES)",
                     zip_path, name, lim->max_entry_bytes, lim->max_total_bytes);
            fail = 2;
            break;
        }
        if (fwrite(buf, 1, (size_t)n, out) != (size_t)n) {
            fail = 1;
            break;
        }
    }
    if (n < 0) {
        snprintf(err, err_len, "%s: zip entry \"%s\" is corrupt (minizip error %d)", zip_path, name, n);
        fail = 1;
    } else if (fail == 1)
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
    mst_unzip_limits lim;
    char lerr[512];
    if (mst_unzip_limits_get(&lim, lerr, sizeof lerr) != 0) {
        snprintf(err, err_len, "%s: %s", zip_path, lerr);
        return NULL;
    }
    /* only a regular file: a FIFO would block forever, a device could stream without end */
    int fd = open(zip_path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    struct stat st;
    if (fd < 0) {
        snprintf(err, err_len, "%s: cannot open: %s", zip_path, strerror(errno));
        return NULL;
    }
    int reg = fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
    close(fd);
    if (!reg) {
        snprintf(err, err_len, "%s: not a regular file (an FMU is a zip file)", zip_path);
        return NULL;
    }
    unzFile uz = unzOpen64(zip_path);
    if (!uz) {
        snprintf(err, err_len, "%s: not a zip archive (an FMU is a zip file)", zip_path);
        return NULL;
    }
    unz_global_info64 gi;
    if (unzGetGlobalInfo64(uz, &gi) == UNZ_OK && gi.number_entry > lim.max_entries) {
        snprintf(err, err_len, "%s: %llu zip entries: more than the limit of %llu (AEROCOSIM_UNZIP_MAX_ENTRIES)",
                 zip_path, (unsigned long long)gi.number_entry, lim.max_entries);
        unzClose(uz);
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
    /* created and registered for removal on SIGINT/SIGTERM/SIGHUP with those signals blocked */
    const int slot = mst_cleanup_make(dir, NULL);
    if (slot < 0) {
        snprintf(err, err_len, "%s: cannot create a temporary directory under %s: %s", zip_path, tmp,
                 slot == -2 ? "too many temporary paths" : strerror(errno));
        free(dir);
        unzClose(uz);
        return NULL;
    }
    int fail = 0;
    unsigned long long total = 0, count = 0;
    int rc = unzGoToFirstFile(uz);
    if (rc != UNZ_OK && rc != UNZ_END_OF_LIST_OF_FILE) {
        snprintf(err, err_len, "%s: cannot read the zip directory (minizip error %d)", zip_path, rc);
        fail = 1;
    }
    for (; rc == UNZ_OK && !fail; rc = unzGoToNextFile(uz)) {
        char name[4096];
        unz_file_info64 info;
        if (++count > lim.max_entries) {
            snprintf(err, err_len, "%s: more zip entries than the limit of %llu (AEROCOSIM_UNZIP_MAX_ENTRIES)",
                     zip_path, lim.max_entries);
            fail = 1;
            break;
        }
        /* the name's length first: minizip does not NUL-terminate a name that does not fit */
        if (unzGetCurrentFileInfo64(uz, &info, NULL, 0, NULL, 0, NULL, 0) != UNZ_OK) {
            snprintf(err, err_len, "%s: cannot read a zip entry header", zip_path);
            fail = 1;
            break;
        }
        if (info.size_filename >= sizeof name || info.size_filename == 0) {
            snprintf(err, err_len, "%s: zip entry %llu has a name of %lu bytes: must be 1 to %zu", zip_path, count,
                     (unsigned long)info.size_filename, sizeof name - 1);
            fail = 1;
            break;
        }
        if (unzGetCurrentFileInfo64(uz, &info, name, sizeof name, NULL, 0, NULL, 0) != UNZ_OK) {
            snprintf(err, err_len, "%s: cannot read a zip entry header", zip_path);
            fail = 1;
            break;
        }
        name[info.size_filename] = '\0';
        if (strlen(name) != info.size_filename) {
            snprintf(err, err_len, "%s: zip entry %llu: its name holds a NUL byte: refused", zip_path, count);
            fail = 1;
            break;
        }
        if (!mst_zip_name_safe(name)) {
            snprintf(err, err_len, "%s: zip entry \"%s\" would be written outside the FMU directory "
                     "(absolute path or \"..\"): refused", zip_path, name);
            fail = 1;
            break;
        }
        /* FMI 2.0 (section 2.1.2... "the FMU ... compressed with deflate or stored"): anything else would be
         * extracted as raw bytes or not at all */
        if (info.compression_method != 0 && info.compression_method != Z_DEFLATED) {
            snprintf(err, err_len, "%s: zip entry \"%s\" uses compression method %lu%s: only stored (0) and deflate "
                     "(8) are allowed in an FMU", zip_path, name, (unsigned long)info.compression_method,
                     info.compression_method == 12 ? " (bzip2)" : "");
            fail = 1;
            break;
        }
        if (info.flag & 1u) {
            snprintf(err, err_len, "%s: zip entry \"%s\" is encrypted: refused", zip_path, name);
            fail = 1;
            break;
        }
        if (info.uncompressed_size > lim.max_entry_bytes) {
            snprintf(err, err_len, "%s: zip entry \"%s\" declares %llu bytes: more than the limit of %llu per entry "
                     "(AEROCOSIM_UNZIP_MAX_ENTRY_BYTES)", zip_path, name, (unsigned long long)info.uncompressed_size,
                     lim.max_entry_bytes);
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
        } else if (extract_current(uz, dest, err, err_len, zip_path, name, &lim, &total) != 0)
            fail = 1;
        free(dest);
    }
    if (!fail && rc != UNZ_END_OF_LIST_OF_FILE) {
        snprintf(err, err_len, "%s: cannot read the zip directory (minizip error %d)", zip_path, rc);
        fail = 1;
    }
    unzClose(uz);
    if (fail) {
        mst_unzip_remove(&dir);
        return NULL;
    }
    return dir;
}

void mst_unzip_remove(char **dir)
{
    if (!dir || !*dir)
        return;
    mst_rmtree(*dir);
    mst_cleanup_forget_path(*dir);
    free(*dir);
    *dir = NULL;
}
