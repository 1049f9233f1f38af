/*
 * model_util.h: helpers shared by the whole-model tests (tests/model), on
 * top of rt_common.h (rt_load, the recording sink rt_record): loading a
 * diagram of the source tree with --set overrides, setting a Constant
 * input by name, the position of a block in the evaluation order, and a
 * run recorded from start to stop.
 */
#ifndef FDC_TEST_MODEL_UTIL_H
#define FDC_TEST_MODEL_UTIL_H

#include "rt_common.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "harness.h"

#include "build.h"
#include "model.h"
#include "oppoint.h"
#include "solver.h"

/* Loads FDC_SOURCE_DIR/rel with the --set overrides given (key, value pairs,
   NULL-terminated; NULL for none) and the run settings run (NULL: the
   diagram's), exactly as fdcrun would: the library and the aircraft data
   come from the library path (lib/). */
static inline fdc_model *mu_load_run(const char *rel, const char *const *sets,
                                     const fdc_run_overrides *run) {
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", FDC_SOURCE_DIR, rel);
  fdc_override ov[8];
  int n = 0;
  for (; sets && sets[2 * n] && n < 8; n++) {
    ov[n].key = sets[2 * n];
    ov[n].value = sets[2 * n + 1];
    ov[n].used = 0;
  }
  fdc_build_options opt = {.overrides = ov, .noverrides = n, .run = run};
  return rt_load(path, &opt);
}

/* mu_load_run with the diagram's run settings. */
static inline fdc_model *mu_load(const char *rel, const char *const *sets) {
  return mu_load_run(rel, sets, NULL);
}

/* Sets the Constant element called name (e.g. "uaero.y.de"). */
static inline void mu_set_input(fdc_model *m, const char *name, double v) {
  double *slot;
  char err[600];
  if (fdc_input_slot(m, name, &slot, err, sizeof err) != 0) fail_msg("%s", err);
  *slot = v;
}

/* Position of the block at path in m->order, failing if there is none. */
static inline int mu_position(const fdc_model *m, const char *path) {
  for (int k = 0; k < m->nblocks; k++)
    if (strcmp(m->blocks[m->order[k]].path, path) == 0) return k;
  fail_msg("no block '%s' in the model", path);
  return -1;
}

/* Runs m's experiment into r; fails the test unless the run completes. */
static inline void mu_run(fdc_model *m, rt_record *r) {
  fdc_sink sink = {NULL, rt_record_row, r};
  fdc_run_result res;
  int rc = fdc_simulate(m, NULL, &sink, NULL, &res);
  if (rc != 0) fail_msg("run failed (status %d): %s", rc, res.message);
  assert_near(res.t_end, m->run.stop, 1e-9);
}

#endif
