/* mst_unzip.h: extracts a zip archive into a fresh private temporary directory, and removes such a directory.
 *
 * Entries with an absolute path, a drive letter, a backslash or a ".." component are rejected (zip-slip):
 * nothing can be written outside the directory. On any failure the directory is removed again.
 */
#ifndef MST_UNZIP_H
#define MST_UNZIP_H

#include <stddef.h>

#include "mst_cleanup.h" /* mst_rmtree */

/* Creates $TMPDIR/aerocosim-XXXXXX (TMPDIR defaults to /tmp) with mkdtemp, extracts zip_path into it and
 * returns the malloc'd directory path (caller frees, after mst_rmtree). NULL on failure with a message in
 * err naming the archive, the entry and the problem; then no directory remains. */
char *mst_unzip_to_tmp(const char *zip_path, char *err, size_t err_len);


/* 1 if a zip entry name is safe to extract (relative, no "..", no backslash, no drive letter). */
int mst_zip_name_safe(const char *name);

#endif
