/*
 * analysis_support.h: what the trim and lin tests share: a scratch
 * directory (rt_common.h's rt_tmpdir) made by the group setup and removed
 * by its teardown, and paths in it. Diagrams that must load are loaded
 * with rt_load.
 *
 *   #define SCRATCH_NAME "trim"
 *   #include "analysis_support.h"
 */
#ifndef FDC_ANALYSIS_SUPPORT_H
#define FDC_ANALYSIS_SUPPORT_H

#include <stdio.h>
#include <stdlib.h>

#include "harness.h"
#include "rt_common.h"

#include "build.h"

static char tmpdir[256];

enum { TMP_PATH_MAX = 512 };

/* dir/name in the scratch directory, written into the caller's buf (which
   it returns), so that each path stays what it was made for. */
static const char *tmp_path(char buf[TMP_PATH_MAX], const char *name) {
  snprintf(buf, TMP_PATH_MAX, "%s/%s", tmpdir, name);
  return buf;
}

/* Writes text to the scratch file name (its path into buf) and loads it,
   a diagram that must build. */
static fdc_model *tmp_load(char buf[TMP_PATH_MAX], const char *name, const char *text) {
  rt_write_file(tmp_path(buf, name), text);
  return rt_load(buf, NULL);
}

static int setup(void **state) {
  (void)state;
  rt_tmpdir(SCRATCH_NAME, tmpdir, sizeof tmpdir);
  return 0;
}

static int teardown(void **state) {
  (void)state;
  return rt_rm_rf(tmpdir);
}

#endif
