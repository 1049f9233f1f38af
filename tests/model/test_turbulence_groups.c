/*
 * lib/turbulence.xml: the Dryden groups give [ug vg wg ugdot vgdot wgdot]
 * in that order, each axis its own filter with its own L and sigma, at
 * the group's V (Group 1) or the V input (Group 2): checked against the
 * transfer functions' step responses (tests/blocks/dryden_support.h) for
 * a constant w = [1 -2 0.5] from rest. The Turbulence groups, noise
 * included, against the same step responses summed over the staircase
 * their own noise (logged from inside them) makes.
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

/*
 * The noise over [t_j, t_j + Ts) is the row at t_j (a row at a hit shows
 * the new sample): the gust at a row time t is then
 *   sum over hits t_j <= t of (w_j - w_(j-1)) s(t - t_j),
 * s the filter's unit-step response (and its rate), w_(-1) = 0. The rows
 * come every 0.01 s, so every sample is seen.
 */
static void check_against_noise(const rt_record *r, int gust, int noise, double V,
                                double Ts) {
  const dryden_case axis[3] = {
      {"u", 1, 0, V, 50.0, 1.5}, {"v", 2, 0, V, 100.0, 2.0}, {"w", 2, 0, V, 150.0, 0.5}};
  int per = (int)lround(Ts / 0.01);
  for (int k = 0; k < r->rows; k++) {
    /* held between hits, so a row off a hit repeats the one before */
    if (k % per != 0)
      for (int a = 0; a < 3; a++)
        assert_true(rt_at(r, k, noise + a) == rt_at(r, k - 1, noise + a));
    for (int a = 0; a < 3; a++) {
      double y = 0.0, ydot = 0.0, before = 0.0;
      for (int j = 0; j <= k; j += per) {
        double w = rt_at(r, j, noise + a), s, sdot;
        dryden_step_response(&axis[a], r->t[k] - r->t[j], &s, &sdot);
        y += (w - before) * s;
        ydot += (w - before) * sdot;
        before = w;
      }
      assert_near(rt_at(r, k, gust + a), y, 1e-6 * (1.0 + fabs(y)));
      assert_near(rt_at(r, k, gust + 3 + a), ydot, 1e-6 * (1.0 + fabs(ydot)));
    }
  }
}

static void test_groups_with_noise(void **state) {
  (void)state;
  fdc_model *m = mu_load("tests/model/diagrams/turbulence_groups_noise.xml", NULL);
  rt_record r;
  rt_record_log(&r, m);
  assert_int_equal(r.nvars, 24); /* t1.gust t1.noise.y t2.gust t2.noise.y other.gust */
  mu_run(m, &r);
  assert_int_equal(r.rows, 201);
  check_against_noise(&r, 0, 6, 50.0, 0.02);
  check_against_noise(&r, 9, 15, 35.0, 0.01);
  /* the noise is there (a sample is 0 with probability 0) */
  for (int a = 0; a < 3; a++)
    assert_true(rt_at(&r, 0, 15 + a) != 0.0);
  /* the second Group 2, same parameters at another path: its own stream */
  int same = 0;
  for (int k = 1; k < r.rows; k++)
    same += rt_at(&r, k, 18 + 2) == rt_at(&r, k, 9 + 2);
  assert_int_equal(same, 0);
  rt_record_free(&r);
  fdc_model_free(m);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_groups),
      cmocka_unit_test(test_groups_with_noise),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
