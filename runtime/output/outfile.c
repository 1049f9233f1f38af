/* outfile.c: whole result files or none (see outfile.h). */
#define _POSIX_C_SOURCE 200809L
#include "outfile.h"

#include <ctype.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int fdc_outfile_begin(fdc_outfile *o, const char *path, char *err, size_t len) {
  memset(o, 0, sizeof *o);
  size_t n = strlen(path);
  o->path = malloc(n + 1);
  o->tmp = malloc(n + 16);
  if (!o->path || !o->tmp) {
    snprintf(err, len, "out of memory");
    fdc_outfile_abandon(o);
    return -1;
  }
  memcpy(o->path, path, n + 1);
  /* Next to the final file: "dir/.name.XXXXXX" keeps the directory. */
  const char *slash = strrchr(path, '/');
  size_t dir = slash ? (size_t)(slash - path) + 1 : 0;
  snprintf(o->tmp, n + 16, "%.*s.%s.XXXXXX", (int)dir, path, path + dir);
  int fd = mkstemp(o->tmp);
  if (fd < 0) {
    snprintf(err, len, "%s: cannot write: %s", path, strerror(errno));
    o->tmp[0] = '\0';
    fdc_outfile_abandon(o);
    return -1;
  }
  /* mkstemp makes the file private; a result file gets the usual mode. */
  mode_t mask = umask(0);
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  close(fd);
  return 0;
}

int fdc_outfile_commit(fdc_outfile *o, char *err, size_t len) {
  if (rename(o->tmp, o->path) != 0) {
    snprintf(err, len, "%s: cannot write: %s", o->path, strerror(errno));
    fdc_outfile_abandon(o);
    return -1;
  }
  o->tmp[0] = '\0';
  fdc_outfile_abandon(o);
  return 0;
}

void fdc_outfile_abandon(fdc_outfile *o) {
  if (o->tmp && o->tmp[0]) unlink(o->tmp);
  free(o->tmp);
  free(o->path);
  o->tmp = o->path = NULL;
}

const char *fdc_file_extension(const char *path, char *buf, size_t len) {
  const char *slash = strrchr(path, '/');
  const char *dot = strrchr(slash ? slash + 1 : path, '.');
  size_t k = 0;
  if (dot && strlen(dot + 1) < 8)
    for (const char *p = dot + 1; *p && k + 1 < len; p++)
      buf[k++] = (char)tolower((unsigned char)*p);
  if (len) buf[k] = '\0';
  return buf;
}

const char *fdc_format_for(const char *path, const char *const *table, char *err,
                           size_t len) {
  char ext[8];
  fdc_file_extension(path, ext, sizeof ext);
  for (int i = 0; table[i]; i += 2)
    if (strcmp(ext, table[i]) == 0) return table[i + 1];
  int n = snprintf(err, len, "%s: cannot tell the format: give a name ending in", path);
  for (int i = 0; table[i] && n >= 0 && (size_t)n < len; i += 2)
    n += snprintf(err + n, len - (size_t)n, "%s .%s",
                  i == 0         ? ""
                  : table[i + 2] ? ","
                                 : " or",
                  table[i]);
  return NULL;
}
