/* UnitDelay: y_k = z_k, z_(k+1) = u_k, z_0 = x0; no direct feedthrough. */
#include "harness.h"

/* The sequence u = 1, 2, 3, 4 gives y = x0, 1, 2, 3 (by hand). */
static void test_delays_by_one_sample(void **state) {
  (void)state;
  fdc_test_block *tb =
      tb_new("UnitDelay", (const char *[]){"Ts", "0.5", "x0", "7", NULL});
  tb_input_width(tb, 0, 1);
  tb_start(tb);
  assert_int_equal(tb->b.nz, 1);
  assert_int_equal(tb->b.direct[0], 0);
  assert_near(tb->b.sample_period, 0.5, 0.0);
  assert_near(tb_z(tb)[0], 7.0, 0.0);
  const double u[] = {1, 2, 3, 4}, y[] = {7, 1, 2, 3};
  for (int k = 0; k < 4; k++) {
    tb_in(tb, 0)[0] = u[k];
    assert_int_equal(tb_output(tb, 0.5 * k), FDC_BLOCK_OK);
    assert_near(tb_out(tb, 0)[0], y[k], 0.0);
    assert_int_equal(tb_update(tb, 0.5 * k), FDC_BLOCK_OK);
    assert_near(tb_z(tb)[0], u[k], 0.0);
  }
  tb_free(tb);
}

static void test_vector_and_no_feedthrough(void **state) {
  (void)state;
  fdc_test_block *tb =
      tb_new("UnitDelay", (const char *[]){"Ts", "1", "x0", "1 2 3", NULL});
  tb_input_width(tb, 0, 3);
  tb_start(tb);
  assert_int_equal(tb->b.nz, 3);
  assert_int_equal(tb->b.out_width[0], 3);
  tb_output(tb, 0.0);
  for (int i = 0; i < 3; i++)
    assert_near(tb_out(tb, 0)[i], i + 1.0, 0.0);
  tb_assert_no_feedthrough(tb, 0, 0.0);
  tb_free(tb);
}

static void test_x0_width_checked(void **state) {
  (void)state;
  fdc_test_block *tb =
      tb_new("UnitDelay", (const char *[]){"Ts", "1", "x0", "1 2", NULL});
  tb_input_width(tb, 0, 3);
  char err[300];
  assert_int_equal(tb_try_start(tb, err, sizeof err), -1);
  if (!strstr(err, "x0 has 2 values but u has 3 elements")) fail_msg("message '%s'", err);
  tb_free(tb);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_delays_by_one_sample),
      cmocka_unit_test(test_vector_and_no_feedthrough),
      cmocka_unit_test(test_x0_width_checked),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
