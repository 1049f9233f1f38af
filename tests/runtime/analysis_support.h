/*
 * analysis_support.h: what the trim and lin tests share: a scratch
 * directory made by the group setup and removed by its teardown, paths in
 * it, and loading a diagram that must load.
 *
 *   #define SCRATCH_NAME "trim"
 *   #include "analysis_support.h"
 */
#ifndef FDC_ANALYSIS_SUPPORT_H
#define FDC_ANALYSIS_SUPPORT_H

#include <stdio.h>
#include <stdlib.h>

#include "harness.h"

#include "build.h"

static char tmpdir[256];

enum { TMP_PATH_MAX = 512 };

/* dir/name in the scratch directory, written into the caller's buf (which
   it returns), so that each path stays what it was made for. */
static const char *tmp_path(char buf[TMP_PATH_MAX], const char *name) {
  snprintf(buf, TMP_PATH_MAX, "%s/%s", tmpdir, name);
  return buf;
}

static int setup(void **state) {
  (void)state;
  snprintf(tmpdir, sizeof tmpdir, "/tmp/fdc_test_" SCRATCH_NAME "_XXXXXX");
  return mkdtemp(tmpdir) ? 0 : -1;
}

static int teardown(void **state) {
  (void)state;
  char cmd[600];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", tmpdir);
  return system(cmd) == 0 ? 0 : -1;
}

static fdc_model *load(const char *path) {
  fdc_diag d;
  fdc_diag_init(&d, stderr);
  fdc_model *m = fdc_model_load(path, NULL, 0, NULL, &d);
  if (!m) fail_msg("%s: %s", path, d.first);
  return m;
}

#endif
