/*
 * The Beaver's evaluation order (fdcrun check diagrams/beaver.xml):
 * the dependencies between FDC's blocks, FDC's own group order, and the
 * command itself.
 */
#define _POSIX_C_SOURCE 200809L /* popen */
#include "model_util.h"

/* Position in the evaluation order of the Beaver's block at path. */
static int pos(const fdc_model *m, const char *path) {
  char full[256];
  snprintf(full, sizeof full, "beaver.%s", path);
  return mu_position(m, full);
}

static void before(const fdc_model *m, const char *a, const char *b) {
  if (!(pos(m, a) < pos(m, b)))
    fail_msg("'%s' (position %d) should come before '%s' (position %d)", a, pos(m, a) + 1,
             b, pos(m, b) + 1);
}
#define BEFORE(a, b) before(m, (a), (b))
#define POS(path)    pos(m, (path))

static int load_beaver(void **state) {
  *state = mu_load("diagrams/beaver.xml", NULL);
  return 0;
}

/* Runs whether the test passed or not, so a failure leaks nothing. */
static int free_beaver(void **state) {
  fdc_model_free(*state);
  return 0;
}

static const char *const airdata_group[] = {"airdata.atmosph", "airdata.airdata1",
                                            "airdata.airdata2", "airdata.airdata3", NULL};
static const char *const twelve_odes[] = {"eom.odes.vabdot",   "eom.odes.pqrdot",
                                          "eom.odes.eulerdot", "eom.odes.xyhdot",
                                          "eom.odes.mux",      NULL};

/* What every block reads is computed before it. */
static void test_data_flow(void **state) {
  const fdc_model *m = *state;
  /* The integrator has no direct feedthrough: it comes before every block
     that reads x, i.e. all of the aircraft. */
  for (int k = 0; k < m->nblocks; k++) {
    const char *path = m->blocks[m->order[k]].path;
    if (strncmp(path, "beaver.", 7) == 0 && strcmp(path, "beaver.eom.integrator") != 0)
      BEFORE("eom.integrator", path + 7);
  }
  BEFORE("airdata.atmosph", "airdata.airdata1");
  BEFORE("airdata.airdata1", "airdata.airdata2");
  BEFORE("airdata.airdata1", "airdata.airdata3");
  BEFORE("aero.dimless", "aero.aeromod");
  BEFORE("aero.aeromod", "aero.fmdims");
  BEFORE("airdata.airdata1", "aero.fmdims");
  BEFORE("airdata.atmosph", "engine.power");
  BEFORE("engine.power", "engine.engmod");
  BEFORE("engine.engmod", "engine.fmdims");
  BEFORE("airdata.atmosph", "gravity");
  for (const char *const *f = (const char *const[]){"aero.fmdims", "engine.fmdims",
                                                    "gravity", "fwind", NULL};
       *f; f++)
    BEFORE(*f, "fmsort");
  BEFORE("fmsort", "eom.odes.vabdot");
  BEFORE("fmsort", "eom.odes.pqrdot");
  BEFORE("eom.uvw", "eom.odes.xyhdot");
  for (int i = 0; i < 4; i++)
    BEFORE(twelve_odes[i], "eom.odes.mux");
  BEFORE("eom.odes.mux", "eom.xdotcorr");
  BEFORE("eom.xdotcorr", "eom.xfix");
  BEFORE("eom.xfix", "addout.flpath");
  BEFORE("fmsort", "addout.accel");
}

/*
 * FDC's order, as the issue asks for it: the whole Airdata Group before
 * the aerodynamic model, FMsort before every block of the 12 ODEs, and
 * xdotcorr directly followed by xfix. Aeromod does not read air data and
 * Eulerdot and xyHdot do not read forces, so this holds only if the
 * runtime keeps the diagram's order among blocks the data flow leaves
 * free (beaver.xml declares the groups in FDC's order).
 */
static void test_fdc_group_order(void **state) {
  const fdc_model *m = *state;
  for (const char *const *a = airdata_group; *a; a++)
    BEFORE(*a, "aero.aeromod");
  for (const char *const *o = twelve_odes; *o; o++)
    BEFORE("fmsort", *o);
  assert_int_equal(POS("eom.xfix"), POS("eom.xdotcorr") + 1);
}

/* fdcrun check: succeeds, says there is no algebraic loop, lists the
   blocks and the twelve states. */
static void test_fdcrun_check(void **state) {
  (void)state;
  char cmd[2048];
  snprintf(cmd, sizeof cmd, "'%s' check '%s/diagrams/beaver.xml' 2>&1", FDCRUN,
           FDC_SOURCE_DIR);
  FILE *p = popen(cmd, "r");
  assert_non_null(p);
  char line[512];
  int loop_free = 0, listed = 0, states = 0;
  while (fgets(line, sizeof line, p)) {
    if (strstr(line, "no algebraic loop")) loop_free = 1;
    /* An order line: position, block path, block type. */
    int position;
    char path[256], type[64];
    if (sscanf(line, "%d %255s %63s", &position, path, type) == 3 &&
        strcmp(path, "beaver.eom.xdotcorr") == 0 && strcmp(type, "xdotcorr") == 0)
      listed = 1;
    if (strstr(line, "beaver.x.")) states++;
  }
  int status = pclose(p);
  assert_int_equal(status, 0);
  assert_true(loop_free);
  assert_true(listed);
  assert_int_equal(states, 12);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test_setup_teardown(test_data_flow, load_beaver, free_beaver),
      cmocka_unit_test_setup_teardown(test_fdc_group_order, load_beaver, free_beaver),
      cmocka_unit_test(test_fdcrun_check),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
