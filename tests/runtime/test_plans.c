/*
 * The fast plan against the reference plan (plan.h): every diagram under
 * diagrams/ and tests/ that builds is run both ways, and the CSV each
 * writes must be the same bytes. The reference plan must also be what it
 * says: every block's output called (a sampled block's in the pass at its
 * hits), nothing copied or redirected by the runtime in a block's place.
 */
#define _XOPEN_SOURCE 700
#include "harness.h"
#include "rt_support.h"

#include <ftw.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "build.h"
#include "csvout.h"
#include "solver.h"

/* The CSV a run writes, in memory (free it); NULL when it does not build. */
static char *run_csv(const char *path, fdc_plan_kind kind, size_t *len) {
  fdc_diag d;
  fdc_diag_init(&d, NULL);
  fdc_build_options opt = {.plan = kind};
  fdc_model *m = fdc_model_load(path, NULL, 0, &opt, &d);
  if (!m) return NULL;
  if (kind == FDC_PLAN_REFERENCE) {
    /* A sampled block's output is called at its hits only, in either plan. */
    assert_int_equal(m->plan.nout_calls, m->nblocks - m->nsampled);
    assert_int_equal(m->plan.nrhs_calls, m->nblocks - m->nsampled + m->nstateful);
    assert_int_equal(m->plan.nhit_calls, m->nblocks);
    assert_int_equal(m->plan.nstate_outs, 0);
    assert_int_equal(m->plan.nderivative_ins, 0);
    assert_int_equal(m->plan.nwriters, 0);
  }
  char *text = NULL;
  FILE *f = open_memstream(&text, len);
  assert_non_null(f);
  fdc_csv csv;
  fdc_csv_init(&csv, f);
  fdc_sink sink = {fdc_csv_begin, fdc_csv_row, &csv};
  fdc_run_result res;
  fdc_simulate(m, NULL, &sink, NULL, &res);
  fdc_csv_finish(&csv);
  fclose(f);
  fdc_model_free(m);
  return text;
}

static int compared;

static int visit(const char *path, const struct stat *st, int kind, struct FTW *ftw) {
  (void)st;
  (void)ftw;
  size_t n = strlen(path);
  if (kind != FTW_F || n < 4 || strcmp(path + n - 4, ".xml") != 0) return 0;
  size_t lf, lr;
  char *fast = run_csv(path, FDC_PLAN_FAST, &lf);
  if (!fast) return 0; /* a library, a data file, a bad diagram */
  char *ref = run_csv(path, FDC_PLAN_REFERENCE, &lr);
  assert_non_null(ref);
  if (lf != lr || memcmp(fast, ref, lf) != 0)
    fail_msg("%s: the reference plan's CSV differs from the fast plan's", path);
  free(fast);
  free(ref);
  compared++;
  return 0;
}

static void test_every_diagram_both_ways(void **state) {
  (void)state;
  assert_int_equal(nftw("diagrams", visit, 16, FTW_PHYS), 0);
  assert_int_equal(nftw("tests", visit, 16, FTW_PHYS), 0);
  /* diagrams/ alone has nine that run, tests/runtime/diagrams many more. */
  assert_true(compared >= 25);
  print_message("%d diagrams, the same CSV both ways\n", compared);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_every_diagram_both_ways),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
