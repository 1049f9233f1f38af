/*
 * Dimless: pb2V = p b/(2V), qcV = q cbar/V, rb2V = r b/(2V), Beaver
 * b = 14.63 m, cbar = 1.5875 m. Expected values by hand (python3).
 */
#include "harness.h"

#include "beaver_data.h"

static const char *const beaver[] = {"GM1", BEAVER_GM1, NULL};

static void test_ports(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("Dimless", beaver);
  assert_int_equal(tb->b.nin, 1);
  tb_assert_input(tb, 0, "x", 12, "V alpha beta p q r psi theta phi xe ye H");
  tb_assert_output(tb, 0, "ydl", 3, "pb2V qcV rb2V");
  assert_int_equal(tb->b.direct[0], 1);
  tb_free(tb);
}

static void test_manoeuvre(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("Dimless", beaver);
  tb_start(tb);
  /* V 45, alpha 0.1, beta 0.05, p 0.2, q -0.1, r 0.15, psi .. H arbitrary */
  const double x[12] = {45, 0.1, 0.05, 0.2, -0.1, 0.15, 0.5, 0.1, 0.3, 100, 200, 1500};
  memcpy(tb_in(tb, 0), x, sizeof x);
  tb_output(tb, 0.0);
  const double *y = tb_out(tb, 0);
  /* hand: 0.2*14.63/90, -0.1*1.5875/45, 0.15*14.63/90 */
  assert_rel(y[0], 0.032511111111111116, 1e-15);
  assert_rel(y[1], -0.0035277777777777777, 1e-15);
  assert_rel(y[2], 0.024383333333333333, 1e-15);
  tb_free(tb);
}

/* V = 0 is outside the block's domain: a retry, not a division by zero. */
static void test_zero_airspeed_is_a_retry(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("Dimless", beaver);
  tb_start(tb);
  memset(tb_in(tb, 0), 0, 12 * sizeof(double));
  assert_int_equal(tb_output(tb, 0.0), FDC_BLOCK_RETRY);
  assert_non_null(strstr(tb->b.message, "airspeed V is 0"));
  tb_free(tb);
}

static void test_closed_form(void **state) {
  (void)state;
  /* cbar = 1, b = 2, V = 10, p = q = r = 1: b/2V = 0.1, cbar/V = 0.1 (not
     cbar/2V) */
  fdc_test_block *tb =
      tb_new("Dimless", (const char *[]){"GM1", "1 2 3 1 1 1 0 0 0 1", NULL});
  tb_start(tb);
  double *x = tb_in(tb, 0);
  x[0] = 10;
  x[3] = x[4] = x[5] = 1;
  tb_output(tb, 0.0);
  for (int i = 0; i < 3; i++)
    assert_near(tb_out(tb, 0)[i], 0.1, 1e-16);
  /* no rates: all zero (the FDC 1.2 check case) */
  x[0] = 35;
  x[3] = x[4] = x[5] = 0;
  tb_output(tb, 0.0);
  for (int i = 0; i < 3; i++)
    assert_near(tb_out(tb, 0)[i], 0.0, 0.0);
  tb_free(tb);
}

static void test_bad_parameters(void **state) {
  (void)state;
  char err[300];
  assert_null(tb_try_new("Dimless", NULL, err, sizeof err));
  assert_non_null(strstr(err, "GM1"));
  assert_null(tb_try_new("Dimless",
                         (const char *[]){"GM1", "1 2 3 4 5 6 7 8 9 10 11", NULL}, err,
                         sizeof err));
  assert_non_null(strstr(err, "vector of 10"));
  assert_null(tb_try_new("Dimless",
                         (const char *[]){"GM1", "1.5 -14 23 1 1 1 0 0 0 1", NULL}, err,
                         sizeof err));
  assert_non_null(strstr(err, "span"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ports),
      cmocka_unit_test(test_manoeuvre),
      cmocka_unit_test(test_closed_form),
      cmocka_unit_test(test_zero_airspeed_is_a_retry),
      cmocka_unit_test(test_bad_parameters),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
