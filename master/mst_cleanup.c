/* mst_cleanup.c: removal of registered temporary paths on SIGINT/SIGTERM/SIGHUP, with async-signal-safe calls only. */
#define _GNU_SOURCE
#include "mst_cleanup.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <string.h>
#include <sys/syscall.h>
#include <stdlib.h>
#include <unistd.h>

/* The registry is written with the signals blocked, so the handler never sees a half-copied path. */
static char mst_cleanup_paths[MST_CLEANUP_SLOTS][MST_CLEANUP_PATH_MAX];
static volatile sig_atomic_t mst_cleanup_used[MST_CLEANUP_SLOTS];
static int mst_cleanup_installed;
static const int mst_cleanup_signals[3] = {SIGINT, SIGTERM, SIGHUP};

/* Linux's getdents64 record (the kernel ABI; glibc exposes no async-signal-safe readdir) */
struct mst_dirent64 {
    unsigned long long d_ino;
    long long d_off;
    unsigned short d_reclen;
    unsigned char d_type;
    char d_name[];
};

/* Empties the directory open as fd, depth levels at most (a bound against a hostile deep tree). */
static int mst_empty_dir(int fd, int depth)
{
    char buf[4096] __attribute__((aligned(8)));
    int failed = 0;
    for (;;) {
        long n = syscall(SYS_getdents64, fd, buf, sizeof buf);
        if (n < 0) return -1;
        if (n == 0) break;
        for (long off = 0; off < n;) {
            struct mst_dirent64 *d = (struct mst_dirent64 *)(void *)(buf + off);
            off += d->d_reclen;
            if (!strcmp(d->d_name, ".") || !strcmp(d->d_name, "..")) continue;
            if (unlinkat(fd, d->d_name, 0) == 0) continue;
            if (errno != EISDIR && errno != EPERM) { failed = 1; continue; }
            int sub = depth > 0 ? openat(fd, d->d_name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC) : -1;
            if (sub < 0) { failed = 1; continue; }
            if (mst_empty_dir(sub, depth - 1) != 0) failed = 1;
            close(sub);
            if (unlinkat(fd, d->d_name, AT_REMOVEDIR) != 0) failed = 1;
        }
    }
    return failed ? -1 : 0;
}

int mst_rmtree(const char *path)
{
    if (!path) return 0;
    if (unlink(path) == 0 || errno == ENOENT) return 0;
    if (errno != EISDIR && errno != EPERM) return -1;
    int fd = open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return errno == ENOENT ? 0 : -1;
    int rc = mst_empty_dir(fd, 64);
    close(fd);
    if (rmdir(path) != 0 && errno != ENOENT) rc = -1;
    return rc;
}

static void mst_cleanup_handler(int sig)
{
    const int saved = errno;
    for (int i = 0; i < MST_CLEANUP_SLOTS; ++i)
        if (mst_cleanup_used[i]) mst_rmtree(mst_cleanup_paths[i]);
    /* die of the same signal, so the parent sees what happened */
    signal(sig, SIG_DFL);
    errno = saved;
    raise(sig);
}

static void mst_cleanup_block(sigset_t *old)
{
    sigset_t s;
    sigemptyset(&s);
    for (int i = 0; i < 3; ++i) sigaddset(&s, mst_cleanup_signals[i]);
    sigprocmask(SIG_BLOCK, &s, old);
}

int mst_cleanup_add(const char *path)
{
    if (!path || strlen(path) >= MST_CLEANUP_PATH_MAX) return -1;
    sigset_t old;
    mst_cleanup_block(&old);
    if (!mst_cleanup_installed) {
        for (int i = 0; i < 3; ++i) {
            struct sigaction cur;
            if (sigaction(mst_cleanup_signals[i], NULL, &cur) == 0 && cur.sa_handler == SIG_DFL) {
                struct sigaction sa;
                memset(&sa, 0, sizeof sa);
                sa.sa_handler = mst_cleanup_handler;
                sigfillset(&sa.sa_mask); /* one handler run at a time */
                sigaction(mst_cleanup_signals[i], &sa, NULL);
            }
        }
        mst_cleanup_installed = 1;
    }
    int slot = -1;
    for (int i = 0; i < MST_CLEANUP_SLOTS && slot < 0; ++i)
        if (!mst_cleanup_used[i]) {
            memcpy(mst_cleanup_paths[i], path, strlen(path) + 1);
            mst_cleanup_used[i] = 1;
            slot = i;
        }
    sigprocmask(SIG_SETMASK, &old, NULL);
    return slot;
}

int mst_cleanup_make(char *templ, int *fd)
{
    sigset_t old;
    mst_cleanup_block(&old);
    int made = fd ? (*fd = mkstemp(templ)) >= 0 : mkdtemp(templ) != NULL;
    const int e = errno;
    int slot = made ? mst_cleanup_add(templ) : -1;
    if (made && slot < 0) {
        if (fd) {
            close(*fd);
            *fd = -1;
            unlink(templ);
        } else {
            rmdir(templ);
        }
        slot = -2;
    }
    sigprocmask(SIG_SETMASK, &old, NULL);
    errno = e;
    return slot;
}

void mst_cleanup_forget(int slot)
{
    if (slot < 0 || slot >= MST_CLEANUP_SLOTS) return;
    sigset_t old;
    mst_cleanup_block(&old);
    mst_cleanup_used[slot] = 0;
    sigprocmask(SIG_SETMASK, &old, NULL);
}

void mst_cleanup_forget_path(const char *path)
{
    if (!path) return;
    for (int i = 0; i < MST_CLEANUP_SLOTS; ++i)
        if (mst_cleanup_used[i] && strcmp(mst_cleanup_paths[i], path) == 0) {
            mst_cleanup_forget(i);
            return;
        }
}
