/* mst_test_zip.h: writes small zip archives with minizip, for the importer's error-path tests. */
#ifndef MST_TEST_ZIP_H
#define MST_TEST_ZIP_H

#include <string.h>
#include <zip.h>

/* Writes a zip with the given (name, content) entries. Returns 0 on success. */
static inline int mst_test_write_zip(const char *path, const char *const *names, const char *const *contents, int n)
{
    zipFile z = zipOpen64(path, APPEND_STATUS_CREATE);
    if (!z)
        return -1;
    for (int i = 0; i < n; ++i) {
        if (zipOpenNewFileInZip64(z, names[i], NULL, NULL, 0, NULL, 0, NULL, Z_DEFLATED, Z_DEFAULT_COMPRESSION, 0) !=
            ZIP_OK) {
            zipClose(z, NULL);
            return -1;
        }
        zipWriteInFileInZip(z, contents[i], (unsigned)strlen(contents[i]));
        zipCloseFileInZip(z);
    }
    return zipClose(z, NULL) == ZIP_OK ? 0 : -1;
}

#endif
