/* mst_cleanup.h: paths a command removes on SIGINT, SIGTERM and SIGHUP, and the one tree removal.
 *
 * A command registers every temporary folder or file it makes (FMU extraction folders, result folders
 * being written); if the process is interrupted by one of these signals, the handler removes all of them
 * with async-signal-safe system calls only (open, getdents64, unlinkat, close) and then dies of the same
 * signal (default disposition restored, signal raised), so the exit status still says "killed by SIGINT".
 * Handlers are installed on the first registration, and only for signals whose disposition is the
 * default (a signal the caller ignores stays ignored). At most MST_CLEANUP_SLOTS paths at once.
 */
#ifndef MST_CLEANUP_H
#define MST_CLEANUP_H

#define MST_CLEANUP_SLOTS 64
#define MST_CLEANUP_PATH_MAX 4096

/* Registers path (copied) for removal on an interrupt. Returns a slot id >= 0, or -1 (no slot left or the
 * path is too long: the caller should refuse to go on, the removal could not be guaranteed). */
int mst_cleanup_add(const char *path);

/* Makes a temporary folder (fd NULL: mkdtemp) or file (mkstemp, its descriptor in *fd) from templ, which
 * ends in XXXXXX and is completed in place, and registers it, with the three signals blocked between the
 * two so that no interrupt can leave it behind. Returns the slot >= 0; -1 if it could not be made (errno
 * says why); -2 if it was made but no slot was left (it is removed again). */
int mst_cleanup_make(char *templ, int *fd);

/* Forgets slot (after the caller removed or kept the path itself); -1 is ignored. */
void mst_cleanup_forget(int slot);

/* Forgets the slot registered with this path (for owners that keep the path, not the slot). */
void mst_cleanup_forget_path(const char *path);

/* Removes a file or a directory tree completely without following symbolic links (a link is removed, its
 * target is not touched). Async-signal-safe. Returns 0 on success or if path does not exist. */
int mst_rmtree(const char *path);

#endif
