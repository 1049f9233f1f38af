/*
 * lib/turbulence.xml: the Dryden groups give [ug vg wg ugdot vgdot wgdot]
 * in that order, each axis its own filter with its own L and sigma, at
 * the group's V (Group 1) or the V input (Group 2): checked against the
 * transfer functions' step responses (tests/blocks/dryden_support.h) for
 * a constant w = [1 -2 0.5] from rest.
 */
#include "model_util.h"

#include "../blocks/dryden_support.h"

static void check_group(const rt_record *r, int first_col, double V) {
  static const double w[3] = {1.0, -2.0, 0.5};
  const dryden_case axis[3] = {
      {"u", 1, 0, V, 50.0, 1.5}, {"v", 2, 0, V, 100.0, 2.0}, {"w", 2, 0, V, 150.0, 0.5}};
  assert_true(r->rows == 9);
  for (int k = 1; k < r->rows; k++)
    for (int a = 0; a < 3; a++) {
      double y, ydot;
      dryden_step_response(&axis[a], r->t[k], &y, &ydot);
      assert_near(rt_at(r, k, first_col + a), w[a] * y, 1e-8);
      assert_near(rt_at(r, k, first_col + 3 + a), w[a] * ydot, 1e-8);
    }
}

static void test_groups(void **state) {
  (void)state;
  fdc_model *m = mu_load("tests/model/diagrams/dryden_groups_step.xml", NULL);
  rt_record r;
  rt_record_log(&r, m);
  assert_int_equal(r.nvars, 12);
  mu_run(m, &r);
  check_group(&r, 0, 50.0);
  check_group(&r, 6, 35.0);
  rt_record_free(&r);
  fdc_model_free(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_groups),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
