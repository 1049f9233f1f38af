/* wholefile.c: files that are whole or absent (see wholefile.h). */
#define _POSIX_C_SOURCE 200809L
#include "wholefile.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int fdc_wholefile_open(fdc_wholefile *w, const char *path) {
  memset(w, 0, sizeof *w);
  struct stat st;
  if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
    w->f = fopen(path, "w");
    return w->f ? 0 : -1;
  }
  w->path = strdup(path);
  size_t n = strlen(path);
  const char *slash = strrchr(path, '/');
  size_t dir = slash ? (size_t)(slash - path) + 1 : 0;
  w->temporary = malloc(n + 16);
  if (!w->path || !w->temporary) {
    free(w->path);
    free(w->temporary);
    memset(w, 0, sizeof *w);
    errno = ENOMEM;
    return -1;
  }
  /* dir/.name.XXXXXX: hidden, and on the same file system as the target. */
  snprintf(w->temporary, n + 16, "%.*s.%s.XXXXXX", (int)dir, path, path + dir);
  int fd = mkstemp(w->temporary);
  if (fd >= 0) {
    /* mkstemp makes it 0600; the file gets what fopen would have given. */
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    w->f = fdopen(fd, "w");
    if (!w->f) {
      int e = errno;
      close(fd);
      unlink(w->temporary);
      errno = e;
    }
  }
  if (!w->f) {
    int e = errno;
    free(w->path);
    free(w->temporary);
    memset(w, 0, sizeof *w);
    errno = e;
    return -1;
  }
  return 0;
}

int fdc_wholefile_close(fdc_wholefile *w, int ok) {
  int failed = !ok || ferror(w->f);
  int e = failed ? (errno ? errno : EIO) : 0;
  if (fclose(w->f) != 0 && !failed) {
    failed = 1;
    e = errno;
  }
  if (w->temporary) {
    if (!failed && rename(w->temporary, w->path) != 0) {
      failed = 1;
      e = errno;
    }
    if (failed) unlink(w->temporary);
  }
  free(w->path);
  free(w->temporary);
  memset(w, 0, sizeof *w);
  errno = e;
  return failed ? -1 : 0;
}
