/* mst_json.h: the one reader of the coupled master's JSON input files (case, load cases, jig, mission).
 *
 * Only a regular file is opened (a folder, FIFO or device is refused before any read), at most
 * MST_JSON_MAX_BYTES are read, and a syntax error is reported with its line and column, computed while the
 * text is still alive (cJSON's global error pointer is not used: it points into a freed buffer once the
 * text is freed).
 */
#ifndef MST_JSON_H
#define MST_JSON_H

#include <stddef.h>

#include <cjson/cJSON.h>

#define MST_JSON_MAX_BYTES (16L << 20) /* 16 MiB: the largest case file is a few kB */

/* The file at path as NUL-terminated text (regular files only, at most MST_JSON_MAX_BYTES; the caller frees
 * it), its length in *len (may be NULL); NULL with err naming the file and the problem. */
char *mst_json_read_text(const char *path, size_t *len, char *err, size_t err_len);

/* Parses the file at path, whose top level must be an object. Returns the tree (the caller frees it with
 * cJSON_Delete) or NULL with err naming the file and the problem. */
cJSON *mst_json_load(const char *path, char *err, size_t err_len);

/* The file's text (regular files only, at most MST_JSON_MAX_BYTES; malloc'ed, NUL-terminated, its length in
 * *len if len is not NULL), or NULL with err naming the file. */
char *mst_json_read_text(const char *path, size_t *len, char *err, size_t err_len);

/* Parses text of len bytes (need not be NUL-terminated) as mst_json_load does; path names it in errors. */
cJSON *mst_json_parse(const char *path, const char *text, size_t len, char *err, size_t err_len);

/* 0 if every key of obj is in the NULL-terminated list allowed (keys starting with '_' are comments);
 * else -1 with err "<file>: <where>: unknown key "k"". */
int mst_json_check_keys(const cJSON *obj, const char *const *allowed, const char *file, const char *where, char *err,
                        size_t err_len);

/* 1 if path exists as a regular file, 0 if it does not exist, -1 (with err) if it is something else. */
int mst_json_file_exists(const char *path, char *err, size_t err_len);

#endif
