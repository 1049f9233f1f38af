/*
 * rt_common.h: what the tests of whole diagrams share, whichever kind they
 * are (tests/runtime's rt_support.h, hard_support.h and analysis_support.h,
 * tests/model's model_util.h build on it): reading and writing files, a
 * private scratch directory, loading a diagram that must build, and a sink
 * that records signal elements at every output time.
 *
 * Each helper fails the test when it cannot do its job, except
 * rt_read_file, whose callers decide what a missing file means.
 *
 * It needs POSIX 2008 (mkdtemp) and asks for it when it comes before any
 * system header; a test that includes system headers first defines
 * _POSIX_C_SOURCE 200809L (or _GNU_SOURCE) itself.
 */
#ifndef FDC_RT_COMMON_H
#define FDC_RT_COMMON_H

#if !defined(_POSIX_C_SOURCE) && !defined(_GNU_SOURCE)
#define _POSIX_C_SOURCE 200809L
#endif

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "build.h"
#include "model.h"
#include "solver.h"

/* ---- files -------------------------------------------------------------- */

/* The whole file as a NUL-terminated string (caller frees), or NULL if it
   cannot be opened. */
static inline char *rt_read_file(const char *path) {
  FILE *f = fopen(path, "rb");
  if (!f) return NULL;
  size_t cap = 4096, n = 0;
  char *buf = malloc(cap);
  for (;;) {
    if (n + 1 >= cap) {
      cap *= 2;
      buf = realloc(buf, cap);
    }
    size_t got = fread(buf + n, 1, cap - n - 1, f);
    n += got;
    if (got == 0) break;
  }
  fclose(f);
  buf[n] = '\0';
  return buf;
}

/* Writes text to path, replacing what was there (its directory must
   exist). */
static inline void rt_write_file(const char *path, const char *text) {
  FILE *f = fopen(path, "w");
  assert_non_null(f);
  assert_int_equal(fputs(text, f) < 0, 0);
  assert_int_equal(fclose(f), 0);
}

/* ---- scratch directories ------------------------------------------------ */

/* A fresh directory /tmp/fdc-<name>-XXXXXX (its path into buf), which the
   test removes with rt_rm_rf. */
static inline const char *rt_tmpdir(const char *name, char *buf, size_t len) {
  snprintf(buf, len, "/tmp/fdc-%s-XXXXXX", name);
  assert_non_null(mkdtemp(buf));
  return buf;
}

/* Removes dir and everything in it: 0, or -1 (with a note on standard
   error). Only what rt_tmpdir makes is removed, so that a wrong path in a
   test cannot delete anything else. */
static inline int rt_rm_rf(const char *dir) {
  char cmd[1200];
  if (strncmp(dir, "/tmp/fdc-", 9) != 0) {
    fprintf(stderr, "not removing %s: not a directory rt_tmpdir made\n", dir);
    return -1;
  }
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd) == 0) return 0;
  fprintf(stderr, "could not remove %s\n", dir);
  return -1;
}

/* ---- diagrams ----------------------------------------------------------- */

/* Loads and builds the diagram at path (opt may be NULL), its messages on
   standard error; fails the test, with the first error, if it does not
   build. */
static inline fdc_model *rt_load(const char *path, const fdc_build_options *opt) {
  fdc_diag d;
  fdc_diag_init(&d, stderr);
  fdc_model *m = fdc_model_load(path, NULL, 0, opt, &d);
  if (!m) fail_msg("%s did not build (%d errors): %s", path, d.errors, d.first);
  return m;
}

/* ---- a sink that records every row -------------------------------------- */

#define RT_RECORD_MAX 64

/*
 * The time and chosen signal elements of every row; run with
 *   fdc_sink sink = {NULL, rt_record_row, &r};
 * after rt_record_signals or rt_record_log, and free with rt_record_free.
 */
typedef struct rt_record {
  int nvars;
  const double *src[RT_RECORD_MAX];
  int rows, cap;
  double *t;
  double *v; /* rows x nvars */
} rt_record;

static inline void rt_record_add(rt_record *r, const double *src) {
  if (r->nvars == RT_RECORD_MAX)
    fail_msg("more than %d elements to record", RT_RECORD_MAX);
  r->src[r->nvars++] = src;
}

/* Records the signals named in refs (NULL-terminated), one column each: a
   named element, or a whole signal's first element. */
static inline void rt_record_signals(rt_record *r, const fdc_model *m,
                                     const char *const *refs) {
  memset(r, 0, sizeof *r);
  for (int i = 0; refs[i]; i++) {
    int s, e;
    char err[600];
    if (fdc_model_find_signal(m, refs[i], &s, &e, err, sizeof err) != 0)
      fail_msg("%s", err);
    rt_record_add(r, m->signals[s].data + (e < 0 ? 0 : e));
  }
}

/* Records what the diagram logs, in the columns of fdcrun's CSV: every
   element of a logged signal, or the one element logged. */
static inline void rt_record_log(rt_record *r, const fdc_model *m) {
  memset(r, 0, sizeof *r);
  for (int i = 0; i < m->nlog; i++) {
    const fdc_signal *s = &m->signals[m->log[i].signal];
    int first = m->log[i].element < 0 ? 0 : m->log[i].element;
    int last = m->log[i].element < 0 ? s->width : m->log[i].element + 1;
    for (int e = first; e < last; e++)
      rt_record_add(r, s->data + e);
  }
}

/* The sink's row function (ctx: the rt_record). */
static inline int rt_record_row(void *ctx, const fdc_model *m, double t) {
  (void)m;
  rt_record *r = ctx;
  if (r->rows == r->cap) {
    r->cap = r->cap ? 2 * r->cap : 1024;
    r->t = realloc(r->t, (size_t)r->cap * sizeof *r->t);
    r->v = realloc(r->v, (size_t)r->cap * (size_t)r->nvars * sizeof *r->v);
  }
  r->t[r->rows] = t;
  for (int i = 0; i < r->nvars; i++)
    r->v[(size_t)r->rows * (size_t)r->nvars + (size_t)i] = *r->src[i];
  r->rows++;
  return 0;
}

/* Column i of row `row`. */
static inline double rt_at(const rt_record *r, int row, int i) {
  return r->v[(size_t)row * (size_t)r->nvars + (size_t)i];
}

/* Column i of the row nearest to time t. */
static inline double rt_at_time(const rt_record *r, double t, int i) {
  int best = 0;
  for (int k = 1; k < r->rows; k++)
    if (fabs(r->t[k] - t) < fabs(r->t[best] - t)) best = k;
  return rt_at(r, best, i);
}

static inline void rt_record_free(rt_record *r) {
  free(r->t);
  free(r->v);
  memset(r, 0, sizeof *r);
}

#endif
