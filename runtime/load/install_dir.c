/* install_dir.c: see install_dir.h. */
#define _GNU_SOURCE
#include "install_dir.h"

#include <dlfcn.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

/* The build gives the library directory relative to the directory that
   holds libfdc.so (FDC_LIB_FROM_LIBDIR) and to the one that holds fdcrun
   or a program linked with libfdc.a (FDC_LIB_FROM_BINDIR); both are
   computed from the GNUInstallDirs layout, so a libdir such as
   lib/x86_64-linux-gnu is handled too. */
#ifndef FDC_LIB_FROM_LIBDIR
#define FDC_LIB_FROM_LIBDIR "../share/fdc/lib"
#endif
#ifndef FDC_LIB_FROM_BINDIR
#define FDC_LIB_FROM_BINDIR "../share/fdc/lib"
#endif

static int is_directory(const char *p) {
  struct stat st;
  return stat(p, &st) == 0 && S_ISDIR(st.st_mode);
}

/* The real directory of the file this code was loaded from: libfdc.so
   when linked shared, the executable when linked static. */
static int own_directory(char *dir, size_t len, int *is_shared_object) {
  Dl_info info;
  if (!dladdr((void *)&fdc_installed_lib_dir, &info) || !info.dli_fname) return -1;
  char real[PATH_MAX];
  if (!realpath(info.dli_fname, real)) return -1;
  char *slash = strrchr(real, '/');
  if (!slash) return -1;
  *is_shared_object = strstr(slash, ".so") != NULL;
  *slash = '\0';
  if ((size_t)snprintf(dir, len, "%s", real) >= len) return -1;
  return 0;
}

const char *fdc_installed_lib_dir(void) {
  static char found[PATH_MAX];
  char dir[PATH_MAX];
  int shared = 0;
  if (own_directory(dir, sizeof dir, &shared) != 0) return NULL;
  const char *rel = shared ? FDC_LIB_FROM_LIBDIR : FDC_LIB_FROM_BINDIR;
  char joined[PATH_MAX];
  if ((size_t)snprintf(joined, sizeof joined, "%s/%s", dir, rel) >= sizeof joined)
    return NULL;
  if (!is_directory(joined) || !realpath(joined, found)) return NULL;
  return found;
}
