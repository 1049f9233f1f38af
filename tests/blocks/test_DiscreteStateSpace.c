/* DiscreteStateSpace: x_(k+1) = A x_k + B u_k, y_k = C x_k + D u_k. */
#include "harness.h"

/*
 * A = [0 1; -0.5 1], B = [0; 1], C = [1 0], D = 0, x0 = [1; 0], u = 1:
 *   k = 0: x = (1, 0)      y = 1   next (0, -0.5 + 0 + 1) = (0, 0.5)
 *   k = 1: x = (0, 0.5)    y = 0   next (0.5, 0 + 0.5 + 1) = (0.5, 1.5)
 *   k = 2: x = (0.5, 1.5)  y = 0.5 next (1.5, -0.25 + 1.5 + 1) = (1.5, 2.25)
 *   k = 3: x = (1.5, 2.25) y = 1.5 next (2.25, -0.75 + 2.25 + 1) = (2.25, 2.5)
 */
static void test_sequence_by_hand(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("DiscreteStateSpace",
                              (const char *[]){"A", "0 1; -0.5 1", "B", "0; 1", "C",
                                               "1 0", "Ts", "0.2", "x0", "1 0", NULL});
  tb_start(tb);
  assert_int_equal(tb->b.nz, 2);
  assert_int_equal(tb->b.nx, 0);
  assert_int_equal(tb->b.direct[0], 0);
  assert_near(tb->b.sample_period, 0.2, 0.0);
  const double y[] = {1, 0, 0.5, 1.5};
  const double z1[] = {0.5, 1.5, 2.25, 2.5}; /* x2 after each update */
  for (int k = 0; k < 4; k++) {
    tb_in(tb, 0)[0] = 1.0;
    assert_int_equal(tb_output(tb, 0.2 * k), FDC_BLOCK_OK);
    assert_near(tb_out(tb, 0)[0], y[k], 1e-15);
    assert_int_equal(tb_update(tb, 0.2 * k), FDC_BLOCK_OK);
    assert_near(tb_z(tb)[1], z1[k], 1e-15);
  }
  tb_assert_no_feedthrough(tb, 0, 0.0);
  tb_free(tb);
}

/* With D = [2]: y_0 = C x0 + 2 u = 3 + 2 * 0.5 = 4; direct feedthrough. */
static void test_feedthrough_with_D(void **state) {
  (void)state;
  fdc_test_block *tb =
      tb_new("DiscreteStateSpace",
             (const char *[]){"A", "0.5", "B", "1", "C", "1", "D", "2", "Ts", "1",
                              "offset", "0.5", "x0", "3", NULL});
  tb_start(tb);
  assert_int_equal(tb->b.direct[0], 1);
  assert_near(tb->b.sample_offset, 0.5, 0.0);
  tb_in(tb, 0)[0] = 0.5;
  tb_output(tb, 0.5);
  assert_near(tb_out(tb, 0)[0], 4.0, 1e-15);
  tb_update(tb, 0.5);
  assert_near(tb_z(tb)[0], 2.0, 1e-15); /* 0.5 * 3 + 0.5 */
  tb_free(tb);
}

static void expect_refused(const char *const *params, const char *text) {
  char err[300];
  fdc_test_block *tb = tb_try_new("DiscreteStateSpace", params, err, sizeof err);
  assert_null(tb);
  if (!strstr(err, text)) fail_msg("message '%s' lacks '%s'", err, text);
}

static void test_shapes_checked(void **state) {
  (void)state;
  expect_refused((const char *[]){"A", "1 2", "B", "1", "C", "1", "Ts", "1", NULL},
                 "A must be square, got 1x2");
  expect_refused((const char *[]){"A", "1 0; 0 1", "B", "1", "C", "1 0", "Ts", "1", NULL},
                 "B has 1 rows but A is 2x2");
  expect_refused(
      (const char *[]){"A", "1 0; 0 1", "B", "1; 1", "C", "1 0 0", "Ts", "1", NULL},
      "C has 3 columns but A is 2x2");
  expect_refused(
      (const char *[]){"A", "1", "B", "1 1", "C", "1", "D", "3", "Ts", "1", NULL},
      "D must be 1x2");
  expect_refused(
      (const char *[]){"A", "1", "B", "1", "C", "1", "x0", "1 2", "Ts", "1", NULL},
      "x0 has 2 values but A has 1 states");
  expect_refused((const char *[]){"A", "1", "B", "1", "C", "1", "Ts", "0", NULL},
                 "the sample period must be positive");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_sequence_by_hand),
      cmocka_unit_test(test_feedthrough_with_D),
      cmocka_unit_test(test_shapes_checked),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
