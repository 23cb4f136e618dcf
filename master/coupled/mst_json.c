/* mst_json.c: JSON input files read safely (regular files only, bounded size, error line and column). */
#include "mst_json.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int mst_json_file_exists(const char *path, char *err, size_t err_len)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        if (errno == ENOENT) return 0;
        snprintf(err, err_len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    if (!S_ISREG(st.st_mode)) {
        snprintf(err, err_len, "%s: not a regular file", path);
        return -1;
    }
    return 1;
}

cJSON *mst_json_parse(const char *path, const char *text, size_t len, char *err, size_t err_len)
{
    const char *end = NULL;
    cJSON *root = cJSON_ParseWithLengthOpts(text, len, &end, 0);
    if (!root) {
        int line = 1, col = 1;
        const char *at = end && end >= text && end <= text + len ? end : text;
        for (const char *p = text; p < at; ++p) {
            if (*p == '\n') ++line, col = 1;
            else ++col;
        }
        snprintf(err, err_len, "%s: line %d, column %d: not valid JSON", path, line, col);
        return NULL;
    }
    /* trailing text after the value is an error too (cJSON stops at the end of the first value) */
    for (const char *p = end; p && p < text + len; ++p)
        if (*p != ' ' && *p != '\t' && *p != '\n' && *p != '\r' && *p != '\0') {
            snprintf(err, err_len, "%s: text after the end of the JSON value", path);
            cJSON_Delete(root);
            return NULL;
        }
    if (!cJSON_IsObject(root)) {
        snprintf(err, err_len, "%s: the top level must be a JSON object", path);
        cJSON_Delete(root);
        return NULL;
    }
    return root;
}

char *mst_json_read_text(const char *path, size_t *len, char *err, size_t err_len)
{
    int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
        snprintf(err, err_len, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    struct stat st;
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        snprintf(err, err_len, "%s: not a regular file", path);
        close(fd);
        return NULL;
    }
    if (st.st_size > MST_JSON_MAX_BYTES) {
        snprintf(err, err_len, "%s: %lld bytes: larger than the limit of %ld bytes", path, (long long)st.st_size,
                 MST_JSON_MAX_BYTES);
        close(fd);
        return NULL;
    }
    size_t n = (size_t)st.st_size, got = 0;
    char *buf = malloc(n + 1);
    if (!buf) {
        snprintf(err, err_len, "%s: out of memory", path);
        close(fd);
        return NULL;
    }
    while (got < n) {
        ssize_t r = read(fd, buf + got, n - got);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break;
        got += (size_t)r;
    }
    close(fd);
    if (got != n) {
        snprintf(err, err_len, "%s: cannot read (%zu of %zu bytes)", path, got, n);
        free(buf);
        return NULL;
    }
    buf[n] = '\0';
    if (len) *len = n;
    return buf;
}

cJSON *mst_json_load(const char *path, char *err, size_t err_len)
{
    size_t n = 0;
    char *buf = mst_json_read_text(path, &n, err, err_len);
    if (!buf) return NULL;
    cJSON *root = mst_json_parse(path, buf, n, err, err_len);
    free(buf);
    return root;
}

int mst_json_check_keys(const cJSON *obj, const char *const *allowed, const char *file, const char *where, char *err,
                        size_t err_len)
{
    for (const cJSON *it = obj->child; it; it = it->next) {
        if (it->string && it->string[0] == '_') continue;
        int ok = 0;
        for (const char *const *a = allowed; *a && it->string; ++a) ok |= strcmp(*a, it->string) == 0;
        if (!ok) {
            snprintf(err, err_len, "%s: %s: unknown key \"%s\"", file, where, it->string ? it->string : "");
            return -1;
        }
    }
    return 0;
}
