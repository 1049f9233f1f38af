/* ZeroOrderHold: y = u at each hit, held; the sample time from Ts and offset. */
#include "harness.h"

static void test_sample_time_and_hold(void **state) {
  (void)state;
  fdc_test_block *tb =
      tb_new("ZeroOrderHold", (const char *[]){"Ts", "0.1", "offset", "0.05", NULL});
  tb_input_width(tb, 0, 2);
  tb_start(tb);
  assert_near(tb->b.sample_period, 0.1, 0.0);
  assert_near(tb->b.sample_offset, 0.05, 0.0);
  assert_int_equal(tb->b.direct[0], 1);
  assert_int_equal(tb->b.out_width[0], 2);
  /* The runtime calls output at hits only: y is u at the hit. */
  double u[3][2] = {{1, -1}, {2.5, 0}, {-3, 7}};
  for (int k = 0; k < 3; k++) {
    tb_in(tb, 0)[0] = u[k][0];
    tb_in(tb, 0)[1] = u[k][1];
    assert_int_equal(tb_output(tb, 0.05 + 0.1 * k), FDC_BLOCK_OK);
    assert_int_equal(tb_update(tb, 0.05 + 0.1 * k), FDC_BLOCK_OK);
    /* Between hits the input changes; nothing is called; y holds. */
    tb_in(tb, 0)[0] = 99;
    assert_near(tb_out(tb, 0)[0], u[k][0], 0.0);
    assert_near(tb_out(tb, 0)[1], u[k][1], 0.0);
  }
  tb_free(tb);
}

static void expect_refused(const char *const *params, const char *text) {
  char err[300];
  fdc_test_block *tb = tb_try_new("ZeroOrderHold", params, err, sizeof err);
  assert_null(tb);
  if (!strstr(err, text)) fail_msg("message '%s' lacks '%s'", err, text);
}

static void test_sample_time_checked(void **state) {
  (void)state;
  expect_refused((const char *[]){"Ts", "0", NULL}, "the sample period must be positive");
  expect_refused((const char *[]){"Ts", "-1", NULL}, "parameter 'Ts' is -1");
  expect_refused((const char *[]){"Ts", "1", "offset", "-0.5", NULL},
                 "the offset must be 0 or more");
  expect_refused((const char *[]){NULL}, "'Ts' is missing");
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_sample_time_and_hold),
      cmocka_unit_test(test_sample_time_checked),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
