/*
 * hard_support.h: small helpers for the untrusted-input tests
 * (test_untrusted_*.c, test_run_endings.c), on top of rt_common.h (whose
 * rt_tmpdir and rt_rm_rf give them a private scratch directory): files
 * written into a directory by name, a diagram loaded with its first error
 * kept, generated texts (hs_text), and fdcrun run as a child process
 * with its output captured.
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

/* A scratch directory for one case (rt_tmpdir(name)) into dir, with the
   paths of its diagram d.xml and, unless csv is NULL, its output out.csv. */
static inline void hs_scratch(const char *name, char dir[256], char diagram[512],
                              char csv[512]) {
  rt_tmpdir(name, dir, 256);
  snprintf(diagram, 512, "%s/d.xml", dir);
  if (csv) snprintf(csv, 512, "%s/out.csv", dir);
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

/* A growing text buffer for generated files: hs_put appends printf-style,
   hs_repeat appends text n times. Free t->s. */
typedef struct hs_text {
  char *s;
  size_t n, cap;
} hs_text;

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static inline void
hs_put(hs_text *t, const char *fmt, ...) {
  va_list ap;
  for (;;) {
    va_start(ap, fmt);
    size_t room = t->cap - t->n;
    int k = vsnprintf(t->s ? t->s + t->n : NULL, t->s ? room : 0, fmt, ap);
    va_end(ap);
    if (t->s && (size_t)k < room) {
      t->n += (size_t)k;
      return;
    }
    t->cap = t->cap * 2 + (size_t)k + 4096;
    t->s = realloc(t->s, t->cap);
    assert_non_null(t->s);
  }
}

static inline void hs_repeat(hs_text *t, const char *text, long n) {
  for (long i = 0; i < n; i++)
    hs_put(t, "%s", text);
}

/* A Constant block called name whose value is `count` copies of
   element (e.g. "1 "), on one line. */
static inline void hs_constant(hs_text *t, const char *name, const char *element,
                               long count) {
  hs_put(t, "  <block type=\"Constant\" name=\"%s\"><param name=\"value\">", name);
  hs_repeat(t, element, count);
  hs_put(t, "</param></block>\n");
}

/* An undamped oscillator x'' = -x from x = 1 (blocks v, x, k), with the
   given <experiment> element. */
static inline const char *hs_oscillator(const char *experiment) {
  static char text[2048];
  snprintf(
      text, sizeof text,
      "<diagram name=\"an oscillator\">\n"
      "  %s\n"
      "  <block type=\"Integrator\" name=\"v\"><param name=\"x0\">0</param></block>\n"
      "  <block type=\"Integrator\" name=\"x\"><param name=\"x0\">1</param></block>\n"
      "  <block type=\"Gain\" name=\"k\"><param name=\"K\">-1</param></block>\n"
      "  <connect from=\"v.y\" to=\"x.u\"/>\n"
      "  <connect from=\"x.y\" to=\"k.u\"/>\n"
      "  <connect from=\"k.y\" to=\"v.u\"/>\n"
      "</diagram>\n",
      experiment);
  return text;
}

typedef struct hs_run {
  int status; /* exit status, or 128 + signal; -1: still running, killed */
  char err[8192];
} hs_run;

/* fdcrun started as a child process, its standard error going to a
   temporary file. */
typedef struct hs_child {
  pid_t pid;
  int efd;
  char errpath[32];
} hs_child;

/*
 * Starts fdcrun with args (NULL-terminated, without the program name),
 * standard output to out_path (NULL: /dev/null), standard error captured.
 * fsize_limit > 0 sets RLIMIT_FSIZE in the child, with SIGXFSZ ignored
 * (so writes past it fail with EFBIG like a full disk) unless sig_default
 * is SIGXFSZ; sig_default > 0 is reset to its default action, as a shell
 * leaves it.
 */
static inline hs_child hs_fdcrun_start(const char *const *args, const char *out_path,
                                       long fsize_limit, int sig_default) {
  hs_child c;
  snprintf(c.errpath, sizeof c.errpath, "/tmp/fdc-stderr-XXXXXX");
  c.efd = mkstemp(c.errpath);
  assert_true(c.efd >= 0);
  c.pid = fork();
  assert_true(c.pid >= 0);
  if (c.pid == 0) {
    const char *argv[64] = {FDCRUN};
    for (int i = 0; args[i] && i < 62; i++)
      argv[i + 1] = args[i];
    int out = open(out_path ? out_path : "/dev/null", O_WRONLY);
    dup2(out, 1);
    dup2(c.efd, 2);
    if (fsize_limit > 0) {
      struct rlimit rl = {(rlim_t)fsize_limit, (rlim_t)fsize_limit};
      signal(SIGXFSZ, SIG_IGN);
      setrlimit(RLIMIT_FSIZE, &rl);
    }
    if (sig_default > 0) signal(sig_default, SIG_DFL);
    execv(FDCRUN, (char *const *)argv);
    _exit(127);
  }
  return c;
}

/* Waits for the child (at most `seconds`, then kills it: status -1; 0:
   no limit) and collects its standard error. */
static inline hs_run hs_fdcrun_finish(hs_child *c, double seconds) {
  hs_run r;
  memset(&r, 0, sizeof r);
  int st = 0;
  pid_t done = 0;
  if (seconds > 0) {
    for (long i = 0; i < (long)(seconds * 100) && done == 0; i++) {
      done = waitpid(c->pid, &st, WNOHANG);
      if (done == 0) usleep(10000);
    }
    if (done == 0) {
      kill(c->pid, SIGKILL);
      waitpid(c->pid, &st, 0);
      r.status = -1;
    }
  } else {
    assert_int_equal(waitpid(c->pid, &st, 0), c->pid);
  }
  if (r.status == 0) r.status = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
  ssize_t n = pread(c->efd, r.err, sizeof r.err - 1, 0);
  r.err[n > 0 ? n : 0] = '\0';
  close(c->efd);
  unlink(c->errpath);
  return r;
}

/* fdcrun run to its end (see hs_fdcrun_start). */
static inline hs_run hs_fdcrun_to(const char *const *args, long fsize_limit,
                                  const char *out_path) {
  hs_child c = hs_fdcrun_start(args, out_path, fsize_limit, 0);
  return hs_fdcrun_finish(&c, 0);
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
