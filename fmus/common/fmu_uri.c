/* fmu_uri.c: fmuResourceLocation (a file URI, RFC 8089) to a local path for fmu_env.resource_dir.
 *
 * Accepted: "file:///abs/path", "file:/abs/path", "file://localhost/abs/path", each with or without a
 * trailing slash, with %XX escapes (e.g. %20 for a space). The result has no trailing slash ("/" stays).
 * Rejected: any other scheme or authority, a relative path, malformed or NUL (%00) escapes.
 */
#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "fmu_instance.h"

static int hex_value(char c)
{
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

char *fmu_uri_to_path(const char *uri, char *err, size_t err_len)
{
    if (strncasecmp(uri, "file:", 5) != 0) {
        snprintf(err, err_len, "resource location '%s' is not a file URI (expected file:///path)", uri);
        return NULL;
    }
    const char *p = uri + 5;
    if (strncmp(p, "//", 2) == 0) {
        p += 2;
        if (strncasecmp(p, "localhost/", 10) == 0)
            p += 9;
        else if (*p != '/') {
            snprintf(err, err_len, "resource location '%s': only an empty or 'localhost' host is supported", uri);
            return NULL;
        }
    }
    if (*p != '/') {
        snprintf(err, err_len, "resource location '%s' is not an absolute file URI", uri);
        return NULL;
    }
    size_t n = strlen(p);
    char *out = malloc(n + 1);
    if (!out) {
        snprintf(err, err_len, "resource location '%s': out of memory", uri);
        return NULL;
    }
    size_t j = 0;
    for (size_t i = 0; i < n; ++i) {
        if (p[i] == '%') {
            int a = i + 1 < n ? hex_value(p[i + 1]) : -1, b = i + 2 < n ? hex_value(p[i + 2]) : -1;
            if (a < 0 || b < 0 || (a == 0 && b == 0)) {
                snprintf(err, err_len, "resource location '%s': bad percent escape at position %zu", uri,
                         (size_t)(p - uri) + i);
                free(out);
                return NULL;
            }
            out[j++] = (char)(a * 16 + b);
            i += 2;
        } else {
            out[j++] = p[i];
        }
    }
    while (j > 1 && out[j - 1] == '/')
        --j;
    out[j] = '\0';
    return out;
}
