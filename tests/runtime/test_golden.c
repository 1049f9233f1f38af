/*
 * Golden outputs: every diagram in diagrams/ and diagrams/examples/ run
 * at 1 Hz and compared with its reference in tests/golden/ (the time and
 * the first six columns of its log) at 1e-9 relative. A value below a
 * millionth of its column's largest is compared at 1e-9 of that millionth
 * instead, so that a roundoff-sized number that should be 0 does not fail
 * on its sign. The references are the Beaver model as verified against an
 * independent model (tests/model/test_beaver.c, beaver_reference.py): the
 * files freeze those results. They are written only by
 * tools/update_golden.sh; a diagram without one fails here.
 */
#define _POSIX_C_SOURCE 200809L
#include "rt_support.h"

#include <dirent.h>

/* A CSV read whole: the header's names and the numbers row by row. */
typedef struct csv {
  int ncols, nrows;
  char *names[64];
  double *v; /* nrows x ncols */
} csv;

static void csv_free(csv *c) {
  for (int i = 0; i < c->ncols; i++)
    free(c->names[i]);
  free(c->v);
  memset(c, 0, sizeof *c);
}

static void csv_parse(const char *text, csv *c, const char *what) {
  memset(c, 0, sizeof *c);
  const char *p = text;
  while (*p && *p != '\n') {
    size_t n = strcspn(p, ",\n");
    if (c->ncols == 64) fail_msg("%s: more than 64 columns", what);
    c->names[c->ncols] = strndup(p, n);
    c->ncols++;
    p += n;
    if (*p == ',') p++;
  }
  if (*p == '\n') p++;
  int cap = 0;
  while (*p) {
    if (c->nrows == cap) {
      cap = cap ? 2 * cap : 256;
      c->v = realloc(c->v, (size_t)cap * (size_t)c->ncols * sizeof *c->v);
    }
    for (int i = 0; i < c->ncols; i++) {
      char *end;
      c->v[(size_t)c->nrows * (size_t)c->ncols + (size_t)i] = strtod(p, &end);
      if (end == p)
        fail_msg("%s: row %d, column %d is not a number", what, c->nrows + 2, i);
      p = end;
      if (*p == ',') p++;
    }
    while (*p == '\r' || *p == '\n')
      p++;
    c->nrows++;
  }
}

static double at(const csv *c, int row, int col) {
  return c->v[(size_t)row * (size_t)c->ncols + (size_t)col];
}

/* Runs the diagram at path and compares with its golden file; the number
   of differences (each reported). */
static int compare_one(const char *dir, const char *path, const char *golden) {
  char *ref_text = rt_read_file(golden);
  if (!ref_text) {
    fprintf(stderr, "%s: no golden file %s (run tools/update_golden.sh)\n", path, golden);
    return 1;
  }
  char args[1200];
  snprintf(args, sizeof args, "'%s' --dt-out 1", path);
  rt_run_result r = rt_fdcrun(dir, args);
  if (r.status != 0) fail_msg("%s: fdcrun exited with %d: %s", path, r.status, r.err);
  csv ref, got;
  csv_parse(ref_text, &ref, golden);
  csv_parse(r.out, &got, path);
  int bad = 0;
  if (ref.nrows != got.nrows) {
    fprintf(stderr, "%s: %d rows, the golden file has %d\n", path, got.nrows, ref.nrows);
    bad++;
  }
  for (int j = 0; j < ref.ncols && !bad; j++) {
    if (j >= got.ncols || strcmp(ref.names[j], got.names[j]) != 0) {
      fprintf(stderr, "%s: column %d is '%s', the golden file's '%s'\n", path, j + 1,
              j < got.ncols ? got.names[j] : "(none)", ref.names[j]);
      bad++;
      break;
    }
    double scale = 0;
    for (int k = 0; k < ref.nrows; k++)
      scale = fmax(scale, fabs(at(&ref, k, j)));
    for (int k = 0; k < ref.nrows; k++) {
      double want = at(&ref, k, j), have = at(&got, k, j);
      double tol = 1e-9 * fmax(fabs(want), 1e-6 * scale);
      if (!(fabs(have - want) <= tol)) {
        if (bad < 5)
          fprintf(stderr, "%s: t = %g: %s = %.15g, golden %.15g\n", path, at(&ref, k, 0),
                  ref.names[j], have, want);
        bad++;
      }
    }
  }
  csv_free(&ref);
  csv_free(&got);
  free(ref_text);
  rt_run_free(&r);
  return bad;
}

/* Every diagram in folder (relative to the source tree): its golden file
   is tests/golden/<prefix><name>.csv. */
static int compare_folder(const char *dir, const char *folder, const char *prefix,
                          int *count) {
  DIR *d = opendir(folder);
  assert_non_null(d);
  int bad = 0;
  for (struct dirent *e; (e = readdir(d));) {
    size_t n = strlen(e->d_name);
    if (n < 5 || strcmp(e->d_name + n - 4, ".xml") != 0) continue;
    char path[600], golden[700];
    snprintf(path, sizeof path, "%s/%s", folder, e->d_name);
    snprintf(golden, sizeof golden, "tests/golden/%s%.*s.csv", prefix, (int)(n - 4),
             e->d_name);
    bad += compare_one(dir, path, golden);
    (*count)++;
  }
  closedir(d);
  return bad;
}

static void test_every_diagram_matches_its_golden_output(void **state) {
  (void)state;
  char dir[256];
  rt_tmpdir("golden", dir, sizeof dir);
  int count = 0;
  int bad = compare_folder(dir, "diagrams", "", &count) +
            compare_folder(dir, "diagrams/examples", "examples_", &count);
  rt_rm_rf(dir);
  assert_true(count >= 9); /* beaver, beaver_heavy and the seven examples */
  assert_int_equal(bad, 0);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_every_diagram_matches_its_golden_output),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
