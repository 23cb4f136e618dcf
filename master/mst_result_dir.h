/* mst_result_dir.h: result folders and result files written completely or not at all, never over data that is
 * not ours.
 *
 * A result folder DIR is written into a temporary sibling DIR.tmp-<pid>-XXXXXX that carries the marker file
 * MST_RESULT_MARKER; the commit swaps it in atomically (renameat2 RENAME_EXCHANGE when DIR exists, rename
 * when it does not) and then removes the previous result. Rules for DIR:
 *   - it may be absent (its parents are created), an empty folder, or a folder holding the marker (a
 *     previous aerocosim result, which is replaced as a whole);
 *   - refused: the case folder or a folder containing it, a non-empty folder without the marker, a file, a
 *     device, a FIFO, a socket, a symbolic link (nothing is followed and nothing outside DIR is touched).
 * Interrupts: the temporary sibling is registered with mst_cleanup, so SIGINT/SIGTERM/SIGHUP leave nothing
 * beside DIR. SIGKILL at any moment leaves at DIR either the old or the new complete result (the swap is
 * one system call); a DIR.tmp-* sibling can then remain, and the next begin on DIR removes such siblings
 * when their marker names a process that no longer exists.
 *
 * A result file (for example `simulate --output FILE`) is written into FILE.tmp-XXXXXX beside it and
 * renamed over FILE on commit; FILE must be absent or a regular file, and not the same file as `protect`
 * (the FMU being simulated, an input).
 */
#ifndef MST_RESULT_DIR_H
#define MST_RESULT_DIR_H

#include <stddef.h>
#include <stdio.h>

#define MST_RESULT_MARKER ".aerocosim-result"

typedef struct mst_result_dir mst_result_dir;

/* Starts a result at dir for `command` (for the marker and messages, e.g. "loads"). case_dir (may be
 * NULL) is the input folder that must not be replaced. Returns NULL with a message naming dir and the
 * reason in err. The caller owns the handle and ends it with commit or abort. */
mst_result_dir *mst_result_begin(const char *dir, const char *case_dir, const char *command, char *err,
                                 size_t err_len);

/* The folder to write the files into (the temporary sibling); valid until commit or abort. */
const char *mst_result_path(const mst_result_dir *r);

/* Writes path_out = mst_result_path(r) + "/" + name. Returns 0, or -1 if it does not fit. */
int mst_result_file_path(const mst_result_dir *r, const char *name, char *path_out, size_t len);

/* Swaps the written folder in atomically and removes the previous result. Frees *r and sets it to NULL
 * in every case; on failure the temporary folder is removed, DIR is as it was, and err says why. */
int mst_result_commit(mst_result_dir **r, char *err, size_t err_len);

/* Removes everything begin made and frees *r (NULL is fine). DIR stays as it was. */
void mst_result_abort(mst_result_dir **r);

typedef struct mst_result_file mst_result_file;

/* Starts a result file at path; protect (may be NULL) is a file path must not be. NULL with a message in
 * err when path is a folder, a device, a FIFO, a socket, a symbolic link, or the protected file. */
mst_result_file *mst_result_file_begin(const char *path, const char *protect, char *err, size_t err_len);

/* The stream to write into; owned by the handle. */
FILE *mst_result_file_stream(mst_result_file *f);

/* Closes the stream, renames it over path. Frees *f in every case; on failure path is as it was. */
int mst_result_file_commit(mst_result_file **f, char *err, size_t err_len);

/* Removes the temporary file and frees *f (NULL is fine). */
void mst_result_file_abort(mst_result_file **f);

#endif
