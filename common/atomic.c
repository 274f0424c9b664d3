/* atomic.c · temporary file + rename, the one place files are replaced
 *
 * rename(2) within one directory replaces the target in a single step, so a
 * reader (or a crash, or Ctrl-C) sees either the old file or the complete new
 * one.  Everything that can fail (creating, writing, flushing on fclose)
 * happens before the rename; after a failure the temporary file is unlinked.
 * No fsync: surviving a power cut is not worth its cost for renders.
 */
#include "atomic.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* strerror_r (the POSIX one under _POSIX_C_SOURCE) because strerror may
 * share one buffer between threads. */
static const char *describe(int errnum, char *buf, size_t len)
{
    if (strerror_r(errnum, buf, len) != 0)
        snprintf(buf, len, "error %d", errnum);
    return buf;
}

static void fail(char *err, size_t errlen, const char *path, const char *what, int errnum)
{
    char why[128];
    if (err && errlen)
        snprintf(err, errlen, "%s: %s: %s", path, what, describe(errnum, why, sizeof why));
}

/* The umask, read without changing it: umask(2) can only be read by setting
 * it, which would race with other threads creating files.  Linux reports it
 * in /proc/self/status; elsewhere assume the common 022. */
static mode_t current_umask(void)
{
    mode_t mask = 022;
    FILE *f = fopen("/proc/self/status", "r");
    if (!f)
        return mask;
    char line[256];
    unsigned value;
    while (fgets(line, sizeof line, f))
        if (sscanf(line, "Umask: %o", &value) == 1) {
            mask = (mode_t)value & 0777;
            break;
        }
    fclose(f);
    return mask;
}

/* What mode the new file should have: what a plain fopen would give it. */
static mode_t new_file_mode(const char *path)
{
    struct stat st;
    if (stat(path, &st) == 0 && S_ISREG(st.st_mode))
        return st.st_mode & 07777;
    return 0666 & ~current_umask();
}

int atomic_open(atomic_file *af, const char *path, char *err, size_t errlen)
{
    static const char suffix[] = ".tmp.XXXXXX";
    af->fp = NULL;
    af->path = path;
    af->tmp_path = malloc(strlen(path) + sizeof suffix);
    if (!af->tmp_path) {
        fail(err, errlen, path, "cannot create temporary file", ENOMEM);
        return -1;
    }
    strcpy(af->tmp_path, path);
    strcat(af->tmp_path, suffix);

    int fd = mkstemp(af->tmp_path);
    if (fd < 0) {
        fail(err, errlen, path, "cannot create temporary file", errno);
        free(af->tmp_path);
        af->tmp_path = NULL;
        return -1;
    }
    /* A failed fchmod only leaves the file private (0600): not worth failing for. */
    (void)fchmod(fd, new_file_mode(path));
    af->fp = fdopen(fd, "wb");
    if (!af->fp) {
        fail(err, errlen, path, "cannot open temporary file", errno);
        close(fd);
        atomic_abort(af);
        return -1;
    }
    return 0;
}

int atomic_commit(atomic_file *af, char *err, size_t errlen)
{
    /* ferror catches a failed fwrite whose error stdio kept to itself;
     * fclose catches the final flush (a full disk shows up here). */
    int failed = ferror(af->fp);
    /* The failing fwrite set errno; later writes usually fail the same way. */
    int errnum = failed ? (errno ? errno : EIO) : 0;
    if (fclose(af->fp) != 0 && !failed) {
        failed = 1;
        errnum = errno;
    }
    af->fp = NULL;
    if (failed) {
        fail(err, errlen, af->path, "write failed", errnum);
        atomic_abort(af);
        return -1;
    }
    if (rename(af->tmp_path, af->path) != 0) {
        fail(err, errlen, af->path, "cannot replace", errno);
        atomic_abort(af);
        return -1;
    }
    free(af->tmp_path);
    af->tmp_path = NULL;
    return 0;
}

void atomic_abort(atomic_file *af)
{
    if (af->fp)
        fclose(af->fp);
    af->fp = NULL;
    if (af->tmp_path)
        unlink(af->tmp_path);
    free(af->tmp_path);
    af->tmp_path = NULL;
}
