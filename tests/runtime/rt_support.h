/*
 * rt_support.h: small helpers shared by the runtime tests, on top of
 * rt_common.h (files, scratch directories, rt_load, the recording sink):
 * running the fdcrun binary with its output captured, lines of text, and
 * loading a diagram with every diagnostic kept.
 *
 * Include after harness.h. The tests run with the source tree as their
 * working directory (tests/CMakeLists.txt), so diagram paths are written
 * relative to it, as a user would type them.
 */
#ifndef FDC_RT_SUPPORT_H
#define FDC_RT_SUPPORT_H

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "rt_common.h"

#include "build.h"
#include "diag.h"

static inline int rt_exists(const char *path) {
  struct stat st;
  return stat(path, &st) == 0;
}

/* A scratch directory in the build tree for test `name` (made if it is
   missing); each test removes the files it writes there. Only
   test_loader.c still uses it; the other tests take rt_tmpdir. */
static inline const char *rt_scratch(const char *name, char *buf, size_t len) {
  snprintf(buf, len, "%s/tests/scratch", FDC_BINARY_DIR);
  mkdir(buf, 0777);
  snprintf(buf, len, "%s/tests/scratch/%s", FDC_BINARY_DIR, name);
  mkdir(buf, 0777);
  return buf;
}

/* What one fdcrun run printed and returned. */
typedef struct rt_run_result {
  int status; /* exit code, or -1 if it did not exit normally */
  char *out;  /* standard output */
  char *err;  /* standard error */
} rt_run_result;

/*
 * Runs `fdcrun ARGS` through the shell (ARGS is shell text: quote what
 * needs quoting) with stdout and stderr captured in scratch directory dir.
 */
static inline rt_run_result rt_fdcrun(const char *dir, const char *args) {
  char out[1100], err[1100], cmd[8192];
  snprintf(out, sizeof out, "%.1000s/fdcrun.stdout", dir);
  snprintf(err, sizeof err, "%.1000s/fdcrun.stderr", dir);
  snprintf(cmd, sizeof cmd, "'%.1000s' %.3000s >'%s' 2>'%s' </dev/null", FDCRUN, args,
           out, err);
  int rc = system(cmd);
  rt_run_result r;
  r.status = rc != -1 && WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = rt_read_file(out);
  r.err = rt_read_file(err);
  if (!r.out) r.out = calloc(1, 1);
  if (!r.err) r.err = calloc(1, 1);
  remove(out);
  remove(err);
  return r;
}

static inline void rt_run_free(rt_run_result *r) {
  free(r->out);
  free(r->err);
  r->out = r->err = NULL;
}

/* Number of lines of text (a last line without '\n' counts). */
static inline int rt_count_lines(const char *text) {
  int n = 0;
  const char *c = text;
  for (; *c; c++)
    if (*c == '\n') n++;
  if (c > text && c[-1] != '\n') n++;
  return n;
}

/* Line k (0-based) of text into buf; 0, or -1 if there is no such line. */
static inline int rt_line(const char *text, int k, char *buf, size_t len) {
  const char *c = text;
  for (int i = 0; i < k; i++) {
    c = strchr(c, '\n');
    if (!c) return -1;
    c++;
  }
  if (!*c) return -1;
  const char *end = strchr(c, '\n');
  size_t n = end ? (size_t)(end - c) : strlen(c);
  if (n >= len) n = len - 1;
  memcpy(buf, c, n);
  buf[n] = '\0';
  return 0;
}

/*
 * A diagnostics sink whose every line is kept in memory, so a test can
 * look at notes as well as errors: rt_diag_open, load, rt_diag_text.
 */
typedef struct rt_diag {
  fdc_diag d;
  char *text;
  size_t len;
} rt_diag;

static inline void rt_diag_open(rt_diag *rd) {
  rd->text = NULL;
  rd->len = 0;
  fdc_diag_init(&rd->d, open_memstream(&rd->text, &rd->len));
}

/* Everything printed so far (valid until rt_diag_close). */
static inline const char *rt_diag_text(rt_diag *rd) {
  fflush(rd->d.stream);
  return rd->text ? rd->text : "";
}

static inline void rt_diag_close(rt_diag *rd) {
  fclose(rd->d.stream);
  free(rd->text);
  rd->text = NULL;
}

/* Loads a diagram that must fail with exactly one error; everything
   printed (errors and notes) is in rt_diag_text(rd) until rt_diag_close. */
static inline const char *rt_load_fails(const char *path, rt_diag *rd) {
  rt_diag_open(rd);
  fdc_model *m = fdc_model_load(path, NULL, 0, NULL, &rd->d);
  assert_null(m);
  assert_int_equal(rd->d.errors, 1);
  return rt_diag_text(rd);
}

#endif
