/* mst_result_dir.c: result folders swapped in atomically (renameat2 RENAME_EXCHANGE), result files renamed over. */
#define _GNU_SOURCE
#include "mst_result_dir.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mst_cleanup.h"

struct mst_result_dir {
    char dir[MST_CLEANUP_PATH_MAX - 16]; /* the result's final place, trailing slashes removed */
    char tmp[MST_CLEANUP_PATH_MAX];     /* the temporary sibling being written */
    char command[32];
    int slot;                           /* mst_cleanup slot of tmp */
    int has_case;
    dev_t case_dev;
    ino_t case_ino;
};

struct mst_result_file {
    char path[MST_CLEANUP_PATH_MAX - 16];
    char tmp[MST_CLEANUP_PATH_MAX];
    FILE *f;
    int slot;
};

static const char *mst_kind(mode_t m)
{
    return S_ISDIR(m) ? "a folder" : S_ISREG(m) ? "a file" : S_ISLNK(m) ? "a symbolic link" : S_ISFIFO(m) ? "a FIFO"
           : S_ISSOCK(m) ? "a socket" : "a device";
}

/* mkdir -p of the parents of path */
static int mst_make_parents(const char *path)
{
    char p[MST_CLEANUP_PATH_MAX];
    snprintf(p, sizeof p, "%s", path);
    for (char *s = strchr(p + 1, '/'); s; s = strchr(s + 1, '/')) {
        *s = '\0';
        if (mkdir(p, 0777) != 0 && errno != EEXIST) return -1;
        *s = '/';
    }
    return 0;
}

/* 1: empty, 2: holds the marker, 0: holds other things, -1: cannot be read; *count (may be NULL) entries */
static int mst_dir_content(const char *dir, int *count)
{
    DIR *d = opendir(dir);
    if (!d) return -1;
    int any = 0, marker = 0;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        ++any;
        if (!strcmp(e->d_name, MST_RESULT_MARKER)) marker = 1;
    }
    closedir(d);
    if (count) *count = any;
    return marker ? 2 : any ? 0 : 1;
}

/* 1 if a is b or contains it (both exist) */
static int mst_contains(const char *a, const char *b)
{
    char ra[PATH_MAX], rb[PATH_MAX];
    if (!realpath(a, ra) || !realpath(b, rb)) return 0;
    size_t n = strlen(ra);
    if (n == 1) return 1; /* "/" */
    return strncmp(ra, rb, n) == 0 && (rb[n] == '\0' || rb[n] == '/');
}

/* Checks the existing DIR (lstat'ed as st): 0 if it may be replaced, else -1 with err. */
static int mst_check_existing(const mst_result_dir *r, const struct stat *st, const char *case_dir, char *err,
                              size_t err_len)
{
    if (!S_ISDIR(st->st_mode)) {
        snprintf(err, err_len, "%s: output %s is %s, not a result folder; choose another --out", r->command, r->dir,
                 mst_kind(st->st_mode));
        return -1;
    }
    if ((r->has_case && st->st_dev == r->case_dev && st->st_ino == r->case_ino) ||
        (case_dir && mst_contains(r->dir, case_dir))) {
        snprintf(err, err_len, "%s: output %s is or contains the case folder %s; choose another --out", r->command,
                 r->dir, case_dir ? case_dir : "");
        return -1;
    }
    int c = mst_dir_content(r->dir, NULL);
    if (c < 0) {
        snprintf(err, err_len, "%s: cannot read the output folder %s: %s", r->command, r->dir, strerror(errno));
        return -1;
    }
    if (c == 0) {
        snprintf(err, err_len, "%s: output folder %s is not empty and holds no aerocosim result (no %s): refusing "
                 "to replace it; choose another --out", r->command, r->dir, MST_RESULT_MARKER);
        return -1;
    }
    return 0;
}

/* Removes DIR.tmp-<pid>-XXXXXX siblings left by a killed run (the owner's pid in the name no longer exists),
 * and older-style DIR.tmp-XXXXXX ones that carry our marker with the pid of a process that no longer exists. */
static void mst_remove_stale(const mst_result_dir *r)
{
    char parent[MST_CLEANUP_PATH_MAX], prefix[MST_CLEANUP_PATH_MAX];
    const char *slash = strrchr(r->dir, '/');
    if (slash) snprintf(parent, sizeof parent, "%.*s", (int)(slash - r->dir), r->dir);
    else snprintf(parent, sizeof parent, ".");
    if (!parent[0]) snprintf(parent, sizeof parent, "/");
    snprintf(prefix, sizeof prefix, "%s.tmp-", slash ? slash + 1 : r->dir);
    DIR *d = opendir(parent);
    if (!d) return;
    struct dirent *e;
    while ((e = readdir(d)) != NULL) {
        if (strncmp(e->d_name, prefix, strlen(prefix))) continue;
        char sib[MST_CLEANUP_PATH_MAX + 300], marker[MST_CLEANUP_PATH_MAX + 400];
        snprintf(sib, sizeof sib, "%s/%s", parent, e->d_name);
        /* DIR.tmp-<pid>-XXXXXX: the name says which process owns it, whatever it holds (after the exchange
         * of a commit it holds the previous result, whose marker names that result's writer) */
        char *end = NULL;
        const long owner = strtol(e->d_name + strlen(prefix), &end, 10);
        if (owner > 0 && end && *end == '-' && strlen(end + 1) == 6) {
            struct stat so;
            if (lstat(sib, &so) == 0 && S_ISDIR(so.st_mode) && kill((pid_t)owner, 0) != 0 && errno == ESRCH)
                mst_rmtree(sib);
            continue;
        }
        if (strlen(e->d_name) != strlen(prefix) + 6) continue;
        snprintf(marker, sizeof marker, "%s/%s", sib, MST_RESULT_MARKER);
        struct stat st;
        if (lstat(sib, &st) != 0 || !S_ISDIR(st.st_mode)) continue;
        if (rmdir(sib) == 0) continue; /* killed between mkdtemp and the marker: empty */
        FILE *f = fopen(marker, "r");
        long pid = 0;
        if (!f) continue;
        int ok = fscanf(f, "aerocosim %*31s result of process %ld", &pid) == 1;
        long size = fseek(f, 0, SEEK_END) == 0 ? ftell(f) : -1;
        fclose(f);
        /* killed while writing the marker: an empty marker alone in the folder */
        int n = 0;
        if (!ok && size == 0 && mst_dir_content(sib, &n) == 2) {
            if (n == 1) mst_rmtree(sib);
            continue;
        }
        if (ok && pid > 0 && kill((pid_t)pid, 0) != 0 && errno == ESRCH) mst_rmtree(sib);
    }
    closedir(d);
}

mst_result_dir *mst_result_begin(const char *dir, const char *case_dir, const char *command, char *err,
                                 size_t err_len)
{
    if (!command) command = "aerocosim";
    if (!dir || !dir[0]) {
        snprintf(err, err_len, "%s: empty output folder name", command);
        return NULL;
    }
    mst_result_dir *r = calloc(1, sizeof *r);
    if (!r) {
        snprintf(err, err_len, "%s: out of memory", command);
        return NULL;
    }
    r->slot = -1;
    snprintf(r->command, sizeof r->command, "%s", command);
    size_t n = strlen(dir);
    while (n > 1 && dir[n - 1] == '/') --n;
    const char *base = memrchr(dir, '/', n);
    base = base ? base + 1 : dir;
    const size_t nb = (size_t)(dir + n - base);
    if (n + 16 >= sizeof r->dir || nb == 0 || (nb == 1 && base[0] == '.') ||
        (nb == 2 && base[0] == '.' && base[1] == '.') || (n == 1 && dir[0] == '/')) {
        snprintf(err, err_len, "%s: output folder \"%s\" cannot hold a result (too long, \"/\", \".\" or \"..\"); "
                 "name a folder", command, dir);
        free(r);
        return NULL;
    }
    memcpy(r->dir, dir, n);
    r->dir[n] = '\0';
    struct stat st;
    if (case_dir && stat(case_dir, &st) == 0) {
        r->has_case = 1;
        r->case_dev = st.st_dev;
        r->case_ino = st.st_ino;
    }
    if (lstat(r->dir, &st) == 0) {
        if (mst_check_existing(r, &st, case_dir, err, err_len)) {
            free(r);
            return NULL;
        }
    } else if (errno != ENOENT) {
        snprintf(err, err_len, "%s: cannot use the output folder %s: %s", command, r->dir, strerror(errno));
        free(r);
        return NULL;
    }
    if (mst_make_parents(r->dir) != 0) {
        snprintf(err, err_len, "%s: cannot create the parents of %s: %s", command, r->dir, strerror(errno));
        free(r);
        return NULL;
    }
    mst_remove_stale(r);
    const int w = snprintf(r->tmp, sizeof r->tmp, "%s.tmp-%ld-XXXXXX", r->dir, (long)getpid());
    if (w < 0 || (size_t)w >= sizeof r->tmp) {
        snprintf(err, err_len, "%s: the folder name %s is too long", command, r->dir);
        free(r);
        return NULL;
    }
    /* registered with the signals blocked: an interrupt between mkdtemp and the registration would leave it */
    r->slot = mst_cleanup_make(r->tmp, NULL);
    if (r->slot < 0) {
        snprintf(err, err_len, "%s: cannot create a temporary folder beside %s: %s", command, r->dir,
                 r->slot == -2 ? "too many temporary paths" : strerror(errno));
        free(r);
        return NULL;
    }
    char marker[MST_CLEANUP_PATH_MAX + 32];
    snprintf(marker, sizeof marker, "%s/%s", r->tmp, MST_RESULT_MARKER);
    FILE *f = fopen(marker, "w");
    int bad = !f;
    if (f) {
        fprintf(f, "aerocosim %s result of process %ld\n", r->command, (long)getpid());
        bad = fclose(f) != 0;
    }
    if (bad) {
        snprintf(err, err_len, "%s: cannot write %s: %s", command, marker, strerror(errno));
        mst_result_abort(&r);
        return NULL;
    }
    return r;
}

const char *mst_result_path(const mst_result_dir *r)
{
    return r ? r->tmp : NULL;
}

int mst_result_file_path(const mst_result_dir *r, const char *name, char *path_out, size_t len)
{
    int w = snprintf(path_out, len, "%s/%s", r->tmp, name);
    return w < 0 || (size_t)w >= len ? -1 : 0;
}

void mst_result_abort(mst_result_dir **r)
{
    if (!r || !*r) return;
    mst_rmtree((*r)->tmp);
    mst_cleanup_forget((*r)->slot);
    free(*r);
    *r = NULL;
}

int mst_result_commit(mst_result_dir **rp, char *err, size_t err_len)
{
    mst_result_dir *r = *rp;
    struct stat st;
    int rc = -1;
    if (lstat(r->dir, &st) != 0) {
        if (errno != ENOENT) {
            snprintf(err, err_len, "%s: cannot use %s: %s", r->command, r->dir, strerror(errno));
        } else if (rename(r->tmp, r->dir) != 0) {
            snprintf(err, err_len, "%s: cannot rename %s to %s: %s", r->command, r->tmp, r->dir, strerror(errno));
        } else {
            rc = 0;
        }
    } else if (mst_check_existing(r, &st, NULL, err, err_len) == 0) {
        /* one system call: at every moment DIR is the old or the new complete folder */
        if (renameat2(AT_FDCWD, r->tmp, AT_FDCWD, r->dir, RENAME_EXCHANGE) == 0) {
            rc = 0; /* r->tmp now holds the previous result, removed below */
        } else if (errno == EINVAL || errno == ENOSYS) {
            /* a file system without exchange: rename onto an empty folder is atomic; otherwise move the
             * old result aside (DIR is absent for the time of two renames) */
            char old[MST_CLEANUP_PATH_MAX + 16];
            snprintf(old, sizeof old, "%s.old-XXXXXX", r->dir);
            if (rename(r->tmp, r->dir) == 0) {
                rc = 0;
            } else if (mkdtemp(old) && rename(r->dir, old) == 0) {
                if (rename(r->tmp, r->dir) == 0) rc = 0;
                else rename(old, r->dir);
                mst_rmtree(old);
            }
            if (rc) snprintf(err, err_len, "%s: cannot replace %s: %s", r->command, r->dir, strerror(errno));
        } else {
            snprintf(err, err_len, "%s: cannot replace %s: %s", r->command, r->dir, strerror(errno));
        }
    }
    mst_result_abort(rp);
    return rc;
}

/* ---- result files ---- */

mst_result_file *mst_result_file_begin(const char *path, const char *protect, char *err, size_t err_len)
{
    struct stat st, sp;
    if (!path || !path[0] || strlen(path) + 16 >= MST_CLEANUP_PATH_MAX) {
        snprintf(err, err_len, "output file name empty or too long");
        return NULL;
    }
    if (lstat(path, &st) == 0) {
        if (!S_ISREG(st.st_mode)) {
            snprintf(err, err_len, "output %s is %s, not a regular file: refusing to replace it", path,
                     mst_kind(st.st_mode));
            return NULL;
        }
        if (protect && stat(protect, &sp) == 0 && sp.st_dev == st.st_dev && sp.st_ino == st.st_ino) {
            snprintf(err, err_len, "output %s is the input %s: refusing to overwrite it", path, protect);
            return NULL;
        }
    } else if (errno != ENOENT) {
        snprintf(err, err_len, "cannot use the output %s: %s", path, strerror(errno));
        return NULL;
    }
    mst_result_file *f = calloc(1, sizeof *f);
    if (!f) {
        snprintf(err, err_len, "out of memory");
        return NULL;
    }
    snprintf(f->path, sizeof f->path, "%s", path);
    snprintf(f->tmp, sizeof f->tmp, "%s.tmp-XXXXXX", path);
    int fd = -1;
    f->slot = mst_cleanup_make(f->tmp, &fd);
    const int e = errno;
    if (f->slot >= 0) {
        /* mkstemp makes 0600; the result is an ordinary file, 0666 less the umask like fopen's */
        mode_t um = umask(0);
        umask(um);
        fchmod(fd, 0666 & ~um);
        f->f = fdopen(fd, "w");
    }
    if (!f->f) {
        snprintf(err, err_len, "cannot create a temporary file beside %s: %s", path,
                 f->slot == -2 ? "too many temporary paths" : strerror(fd < 0 ? e : errno));
        if (fd >= 0) {
            close(fd);
            unlink(f->tmp);
        }
        mst_cleanup_forget(f->slot);
        free(f);
        return NULL;
    }
    return f;
}

FILE *mst_result_file_stream(mst_result_file *f)
{
    return f ? f->f : NULL;
}

void mst_result_file_abort(mst_result_file **f)
{
    if (!f || !*f) return;
    if ((*f)->f) fclose((*f)->f);
    unlink((*f)->tmp);
    mst_cleanup_forget((*f)->slot);
    free(*f);
    *f = NULL;
}

int mst_result_file_commit(mst_result_file **fp, char *err, size_t err_len)
{
    mst_result_file *f = *fp;
    int bad = ferror(f->f);
    if (fclose(f->f) != 0) bad = 1;
    f->f = NULL;
    struct stat st;
    if (bad) {
        snprintf(err, err_len, "writing %s failed: %s", f->tmp, strerror(errno));
    } else if (lstat(f->path, &st) == 0 && !S_ISREG(st.st_mode)) {
        snprintf(err, err_len, "output %s became %s: not replaced", f->path, mst_kind(st.st_mode));
        bad = 1;
    } else if (rename(f->tmp, f->path) != 0) {
        snprintf(err, err_len, "cannot rename %s to %s: %s", f->tmp, f->path, strerror(errno));
        bad = 1;
    }
    mst_result_file_abort(fp);
    return bad ? -1 : 0;
}
