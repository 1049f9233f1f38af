/*
 * Every diagram in diagrams/examples loads and flies its whole experiment,
 * each responds the way its input says it should (signs from the
 * aerodynamic derivatives, numbers from hand calculation), and fdcrun
 * prints a plottable CSV.
 */
#define _POSIX_C_SOURCE 200809L /* popen */
#include <dirent.h>

#include "model_util.h"

/* Loads and runs it; the record holds the signals named (NULL: none). */
static void fly(const char *rel, const char *const *refs, rt_record *r) {
  fdc_model *m = mu_load(rel, NULL);
  rt_record_signals(r, m, refs ? refs : (const char *const[]){NULL});
  mu_run(m, r);
  fdc_model_free(m);
}

static void test_every_example_flies(void **state) {
  (void)state;
  char dir[1024];
  snprintf(dir, sizeof dir, "%s/diagrams/examples", FDC_SOURCE_DIR);
  DIR *d = opendir(dir);
  assert_non_null(d);
  int n = 0;
  for (struct dirent *e; (e = readdir(d));) {
    size_t len = strlen(e->d_name);
    if (len < 5 || strcmp(e->d_name + len - 4, ".xml") != 0) continue;
    char rel[512];
    snprintf(rel, sizeof rel, "diagrams/examples/%s", e->d_name);
    fdc_model *m = mu_load(rel, NULL);
    rt_record r;
    rt_record_signals(&r, m, (const char *const[]){NULL});
    mu_run(m, &r);
    /* Every output time from start to stop, every logged value finite. */
    assert_int_equal(r.rows,
                     (int)floor((m->run.stop - m->run.start) / m->run.dt_out + 0.5) + 1);
    for (int k = 0; k < m->nsig; k++)
      if (!isfinite(m->sig[k])) fail_msg("%s: a signal is %g at the end", rel, m->sig[k]);
    rt_record_free(&r);
    fdc_model_free(m);
    n++;
  }
  closedir(d);
  assert_true(n >= 7);
}

/* Elevator up (de more negative): Cmde < 0, the nose rises. */
static void test_elevator_step_pitches_up(void **state) {
  (void)state;
  rt_record r;
  fly("diagrams/examples/elevator_step.xml",
      (const char *const[]){"beaver.x.q", "beaver.x.theta", "beaver.x.V", NULL}, &r);
  assert_near(rt_at_time(&r, 0.5, 0), 0.0, 1e-6); /* trimmed until the step */
  assert_true(rt_at_time(&r, 1.5, 0) > 0.01);
  assert_true(rt_at_time(&r, 3.0, 1) > 0.218893146 + 0.01);
  assert_true(rt_at_time(&r, 5.0, 2) < 35.0 - 0.5); /* and trades speed for it */
  rt_record_free(&r);
}

/* Aileron doublet: Clda < 0, so +da rolls left first. */
static void test_aileron_doublet_rolls_left_first(void **state) {
  (void)state;
  rt_record r;
  fly("diagrams/examples/aileron_doublet.xml", (const char *const[]){"beaver.x.p", NULL},
      &r);
  assert_true(rt_at_time(&r, 1.5, 0) < -0.01);
  rt_record_free(&r);
}

/* Rudder doublet: Cndr < 0, so +dr yaws left first. */
static void test_rudder_doublet_yaws_left_first(void **state) {
  (void)state;
  rt_record r;
  fly("diagrams/examples/rudder_doublet.xml",
      (const char *const[]){"beaver.x.r", "beaver.x.beta", NULL}, &r);
  assert_true(rt_at_time(&r, 1.5, 0) < -0.01);
  assert_true(rt_at_time(&r, 1.5, 1) > -0.0225956102 + 0.003);
  rt_record_free(&r);
}

/* Flaps down: more lift (CZdf < 0) and nose up (Cmdf > 0), it balloons. */
static void test_flap_step_balloons(void **state) {
  (void)state;
  rt_record r;
  fly("diagrams/examples/flap_step.xml",
      (const char *const[]){"beaver.x.q", "beaver.x.H", NULL}, &r);
  assert_true(rt_at_time(&r, 1.5, 0) > 0.01);
  assert_true(rt_at_time(&r, 5.0, 1) > 609.6 + 3);
  rt_record_free(&r);
}

/* More manifold pressure: more power, the aircraft climbs. */
static void test_power_step_climbs(void **state) {
  (void)state;
  rt_record r;
  fly("diagrams/examples/power_step.xml",
      (const char *const[]){"beaver.x.H", "beaver.ypow.P", NULL}, &r);
  /* Power: dP/dpz = c1 c3 (n + c5) = 0.7355 * 0.00412 * 3810 = 11.545 kW
     per inch Hg, so the 3 inch step adds 34.64 kW (P does not depend on V,
     and rho hardly changes in 0.2 s). */
  assert_near(rt_at_time(&r, 1.1, 1) - rt_at_time(&r, 0.9, 1),
              3 * 0.7355 * 0.00412 * 3810, 0.01);
  assert_true(rt_at_time(&r, 60.0, 0) > 609.6 + 10);
  rt_record_free(&r);
}

/*
 * A steady 5 m/s headwind: nothing changes relative to the air; over the
 * ground the aircraft is 5 m/s slower. In still air xedot = V cos(beta)
 * cos(alpha - theta) = 35 cos(-0.0225956102) = 34.99106555213644; the
 * wind (uw, ww) = -5 (cos theta, sin theta) adds
 * uw cos(theta) + ww sin(theta) = -5 to it and nothing to Hdot.
 */
static void test_constant_wind_slows_the_ground_speed(void **state) {
  (void)state;
  rt_record r;
  fly("diagrams/examples/constant_wind.xml",
      (const char *const[]){"beaver.xdot.xedot", "beaver.xdot.Hdot", "beaver.x.V", NULL},
      &r);
  assert_near(rt_at_time(&r, 0.0, 0), 35 * cos(-0.0225956102) - 5, 1e-8);
  assert_near(rt_at_time(&r, 0.0, 1), 0.0, 1e-8);
  for (int k = 0; k < r.rows; k++)
    assert_near(r.v[3 * k + 2], 35.0, 0.01);
  rt_record_free(&r);
  /* The same in still air, for comparison. */
  fly("diagrams/beaver.xml", (const char *const[]){"beaver.xdot.xedot", NULL}, &r);
  assert_near(rt_at_time(&r, 0.0, 0), 35 * cos(-0.0225956102), 1e-8);
  rt_record_free(&r);
}

/*
 * The nested-subsystem oscillator against its closed form:
 * x'' + 0.4 x' + 4 x = 0, x(0) = 1, v(0) = 0; omega = 2, zeta = 0.1,
 * wd = 2 sqrt(0.99): x = e^(-0.2 t)(cos(wd t) + 0.2/wd sin(wd t)),
 * v = -(4/wd) e^(-0.2 t) sin(wd t). At t = 20 (python3, 17 digits):
 * x = -0.0076640458287025159, v = -0.031772590121624533.
 */
static void test_hierarchy_matches_the_closed_form(void **state) {
  (void)state;
  fdc_model *m = mu_load("diagrams/examples/hierarchy.xml", NULL);
  assert_int_equal(m->nblocks, 5);
  assert_int_equal(m->nx, 2);
  assert_non_null(fdc_model_find_block(m, "osc.force.spring"));
  rt_record r;
  rt_record_signals(&r, m, (const char *const[]){"osc.x", "osc.v", NULL});
  mu_run(m, &r);
  assert_near(rt_at_time(&r, 20.0, 0), -0.0076640458287025159, 1e-8);
  assert_near(rt_at_time(&r, 20.0, 1), -0.031772590121624533, 1e-8);
  for (int k = 0; k < r.rows; k++) {
    double t = r.t[k], wd = 2 * sqrt(0.99);
    double x = exp(-0.2 * t) * (cos(wd * t) + 0.2 / wd * sin(wd * t));
    assert_near(r.v[2 * k], x, 1e-8);
  }
  rt_record_free(&r);
  fdc_model_free(m);
}

/* Reads the command's standard output; returns its exit status. */
static int run_command(const char *args, char *first_line, size_t len, int *lines) {
  char cmd[2048];
  snprintf(cmd, sizeof cmd, "cd '%s' && '%s' %s", FDC_SOURCE_DIR, FDCRUN, args);
  FILE *p = popen(cmd, "r");
  assert_non_null(p);
  char line[8192];
  *lines = 0;
  first_line[0] = '\0';
  while (fgets(line, sizeof line, p)) {
    if (*lines == 0) snprintf(first_line, len, "%s", line);
    (*lines)++;
  }
  return pclose(p);
}

/* fdcrun prints a CSV: a header naming each column, then one row per 0.1 s. */
static void test_fdcrun_prints_a_csv(void **state) {
  (void)state;
  char head[8192];
  int lines;
  assert_int_equal(run_command("diagrams/beaver.xml", head, sizeof head, &lines), 0);
  assert_int_equal(lines, 1 + 601);
  assert_int_equal(strncmp(head, "time,beaver.x.V,beaver.x.alpha,", 31), 0);
  assert_non_null(strstr(head, "beaver.yfp.gamma"));
  assert_non_null(strstr(head, "beaver.yad2.Vc"));

  assert_int_equal(
      run_command("check diagrams/examples/hierarchy.xml", head, sizeof head, &lines), 0);
  assert_non_null(strstr(head, "no algebraic loop"));
  assert_int_equal(
      run_command("diagrams/examples/hierarchy.xml", head, sizeof head, &lines), 0);
  assert_string_equal(head, "time,osc.x,osc.v\n");
  assert_int_equal(lines, 1 + 201);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_every_example_flies),
      cmocka_unit_test(test_elevator_step_pitches_up),
      cmocka_unit_test(test_aileron_doublet_rolls_left_first),
      cmocka_unit_test(test_rudder_doublet_yaws_left_first),
      cmocka_unit_test(test_flap_step_balloons),
      cmocka_unit_test(test_power_step_climbs),
      cmocka_unit_test(test_constant_wind_slows_the_ground_speed),
      cmocka_unit_test(test_hierarchy_matches_the_closed_form),
      cmocka_unit_test(test_fdcrun_prints_a_csv),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
