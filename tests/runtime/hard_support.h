/*
 * hard_support.h: small helpers for the untrusted-input tests
 * (test_untrusted_*.c, test_run_endings.c), on top of rt_common.h (whose
 * rt_tmpdir and rt_rm_rf give them a private scratch directory): files
 * written into a directory by name, a diagram loaded with its first error
 * kept, and fdcrun run as a child process with its output captured.
 */
#ifndef FDC_HARD_SUPPORT_H
#define FDC_HARD_SUPPORT_H

#define _GNU_SOURCE
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <setjmp.h>
#include <signal.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmocka.h>

#include "rt_common.h"

#include "build.h"
#include "oppoint.h"

/* Writes text to dir/name (sub-directories must exist); returns the path
   in a static buffer that the next call reuses. */
static inline const char *hs_write(const char *dir, const char *name, const char *text) {
  static char path[1024];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  rt_write_file(path, text);
  return path;
}

/* Loads and builds dir/name with -I dirs; returns the model (or NULL) and
   keeps every message in *d. */
static inline fdc_model *hs_load(const char *dir, const char *name,
                                 const char *const *inc, int ninc, fdc_diag *d) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  fdc_diag_init(d, NULL);
  return fdc_model_load(path, inc, ninc, NULL, d);
}

/* Asserts that dir/name is refused and that the first message is located
   at file:line (line 0: any line, or none) and holds fragment. */
static inline void hs_refused_at(const char *dir, const char *name, const char *file,
                                 long line, const char *fragment) {
  fdc_diag d;
  fdc_model *m = hs_load(dir, name, NULL, 0, &d);
  if (m) fdc_model_free(m);
  char where[1200];
  if (line > 0)
    snprintf(where, sizeof where, "%s/%s:%ld: error: ", dir, file, line);
  else
    snprintf(where, sizeof where, "%s/%s", dir, file);
  if (m || d.errors == 0 || strncmp(d.first, where, strlen(where)) != 0 ||
      !strstr(d.first, fragment)) {
    fprintf(stderr, "%s: expected a refusal at '%s' saying '%s'; got: %s\n", name, where,
            fragment, m ? "(it built)" : d.first);
    fail();
  }
}

typedef struct hs_run {
  int status; /* exit status, or 128 + signal */
  char err[8192];
} hs_run;

/*
 * Runs fdcrun with argv (NULL-terminated, without the program name),
 * standard output to out_path (NULL: /dev/null), standard error captured.
 * fsize_limit > 0 sets RLIMIT_FSIZE in the child (with SIGXFSZ ignored,
 * so writes past it fail with EFBIG like a full disk).
 */
static inline hs_run hs_fdcrun_to(const char *const *args, long fsize_limit,
                                  const char *out_path) {
  hs_run r;
  memset(&r, 0, sizeof r);
  char errpath[] = "/tmp/fdc-stderr-XXXXXX";
  int efd = mkstemp(errpath);
  assert_true(efd >= 0);
  pid_t pid = fork();
  assert_true(pid >= 0);
  if (pid == 0) {
    const char *argv[64] = {FDCRUN};
    for (int i = 0; args[i] && i < 62; i++)
      argv[i + 1] = args[i];
    int out = open(out_path ? out_path : "/dev/null", O_WRONLY);
    dup2(out, 1);
    dup2(efd, 2);
    if (fsize_limit > 0) {
      struct rlimit rl = {(rlim_t)fsize_limit, (rlim_t)fsize_limit};
      signal(SIGXFSZ, SIG_IGN);
      setrlimit(RLIMIT_FSIZE, &rl);
    }
    execv(FDCRUN, (char *const *)argv);
    _exit(127);
  }
  int st;
  assert_int_equal(waitpid(pid, &st, 0), pid);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  ssize_t n = pread(efd, r.err, sizeof r.err - 1, 0);
  r.err[n > 0 ? n : 0] = '\0';
  close(efd);
  unlink(errpath);
  return r;
}

static inline hs_run hs_fdcrun(const char *const *args, long fsize_limit) {
  return hs_fdcrun_to(args, fsize_limit, NULL);
}

/*
 * Checks a CSV file fdcrun wrote: a header, then rows of as many numbers
 * as the header has names, each line complete (ends in a newline), times
 * increasing. Returns the number of data rows; *last_t the last time,
 * *last_col the last row's column col (1-based after time; 0: none).
 */
static inline long hs_check_csv(const char *path, int col, double *last_t,
                                double *last_col) {
  FILE *f = fopen(path, "r");
  assert_non_null(f);
  char *line = NULL;
  size_t cap = 0;
  ssize_t len;
  long rows = -1;
  int ncols = 0;
  double prev = -INFINITY;
  while ((len = getline(&line, &cap, f)) != -1) {
    if (len == 0 || line[len - 1] != '\n') {
      fprintf(stderr, "%s: line %ld is not complete: '%s'\n", path, rows + 2, line);
      fail();
    }
    line[len - 1] = '\0';
    int n = 1;
    for (char *c = line; *c; c++)
      n += *c == ',';
    if (rows < 0) {
      assert_int_equal(strncmp(line, "time", 4), 0);
      ncols = n;
      rows = 0;
      continue;
    }
    assert_int_equal(n, ncols);
    char *s = line, *end;
    for (int k = 0; k < n; k++) {
      double v = strtod(s, &end);
      if (end == s || (*end != ',' && *end != '\0')) {
        fprintf(stderr, "%s: row %ld, column %d is not a number: '%s'\n", path, rows + 1,
                k + 1, line);
        fail();
      }
      if (k == 0) {
        assert_true(v > prev);
        prev = v;
        if (last_t) *last_t = v;
      }
      if (k == col && last_col) *last_col = v;
      s = end + 1;
    }
    rows++;
  }
  free(line);
  fclose(f);
  assert_true(rows >= 0); /* at least the header */
  return rows;
}

#endif
