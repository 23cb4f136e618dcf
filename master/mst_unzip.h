/* mst_unzip.h: extracts a zip archive into a fresh private temporary directory, and removes such a directory.
 *
 * Entries with an absolute path, a drive letter, a backslash or a ".." component are rejected (zip-slip):
 * nothing can be written outside the directory. On any failure the directory is removed again, and it is
 * registered with mst_cleanup, so SIGINT/SIGTERM/SIGHUP remove it too.
 * Also refused: a path that is not a regular file (FIFO, device, folder), entry names of 4,096 bytes or more
 * or with a NUL byte, compression other than stored and deflate (bzip2 entries would otherwise come out
 * as raw bytes), encrypted entries, the same entry name twice, and more than the limits below.
 */
#ifndef MST_UNZIP_H
#define MST_UNZIP_H

#include <stddef.h>

#include "mst_cleanup.h" /* mst_rmtree */

/* Limits against archives that expand without bound (a 353 KB archive can inflate to 2 GiB). Defaults, each
 * overridable by a positive integer in the environment variable named beside it: */
#define MST_UNZIP_MAX_ENTRIES 10000ULL               /* AEROCOSIM_UNZIP_MAX_ENTRIES */
#define MST_UNZIP_MAX_ENTRY_BYTES (512ULL << 20)     /* AEROCOSIM_UNZIP_MAX_ENTRY_BYTES: 512 MiB */
#define MST_UNZIP_MAX_TOTAL_BYTES (1ULL << 30)       /* AEROCOSIM_UNZIP_MAX_TOTAL_BYTES: 1 GiB */

typedef struct mst_unzip_limits {
    unsigned long long max_entries;      /* entries */
    unsigned long long max_entry_bytes;  /* bytes extracted from one entry */
    unsigned long long max_total_bytes;  /* bytes extracted in all */
} mst_unzip_limits;

/* The limits in force (defaults and environment); -1 with err naming a malformed variable and its value. */
int mst_unzip_limits_get(mst_unzip_limits *l, char *err, size_t err_len);

/* Creates $TMPDIR/aerocosim-XXXXXX (TMPDIR defaults to /tmp) with mkdtemp, extracts zip_path into it and
 * returns the malloc'd directory path (the caller ends it with mst_unzip_remove). NULL on failure with a message in
 * err naming the archive, the entry and the problem; then no directory remains. */
char *mst_unzip_to_tmp(const char *zip_path, char *err, size_t err_len);


/* Removes the extracted tree, forgets its interrupt registration, frees *dir and sets it to NULL. */
void mst_unzip_remove(char **dir);

/* 1 if a zip entry name is safe to extract (relative, no "..", no backslash, no drive letter). */
int mst_zip_name_safe(const char *name);

#endif
