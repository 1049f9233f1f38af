/* DiscreteGust: MIL-F-8785C's 1-cosine, v = (Vm/2)(1 - cos(pi x/d)). */
#include "wind_support.h"

/* Along the East (psi_g = pi/2) from (100, 200), d = 40 m, Vm = [1 2 -4]. */
static fdc_test_block *gust(const char *shape) {
  fdc_test_block *tb = tb_new(
      "DiscreteGust", (const char *[]){"start", "100 200", "psi_g", "1.5707963267948966",
                                       "d", "40", "Vm", "1 2 -4", "shape", shape, NULL});
  tb_start(tb);
  return tb;
}

static void expect_fraction(fdc_test_block *tb, double ye, double f) {
  wind_state(tb, 100.0, ye, 300.0);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 1.0 * f, 1e-12);
  assert_near(tb_out(tb, 0)[1], 2.0 * f, 1e-12);
  assert_near(tb_out(tb, 0)[2], -4.0 * f, 1e-12);
}

static void test_ramp(void **state) {
  (void)state;
  fdc_test_block *tb = gust("ramp");
  expect_fraction(tb, 150.0, 0.0); /* before the start */
  expect_fraction(tb, 210.0, 0.5 * (1.0 - cos(3.141592653589793 * 10.0 / 40.0)));
  /* x = d/2 = 20 m: half the amplitude, slope (1/2)(pi/d) = 0.039270 per m
     along ye (and 0 along xe: the gust builds East) */
  expect_fraction(tb, 220.0, 0.5);
  assert_near(tb_out(tb, 1)[3], 1.0 * 0.039269908, 1e-9); /* dwx/dye */
  assert_near(tb_out(tb, 1)[5], -4.0 * 0.039269908, 1e-9);
  assert_near(tb_out(tb, 1)[0], 0.0, 1e-15); /* dwx/dxe */
  expect_fraction(tb, 240.0, 1.0);
  expect_fraction(tb, 900.0, 1.0); /* stays */
  wind_check_grad(tb, 100.0, 213.0, 300.0, 1e-4, 1e-8);
  tb_free(tb);
}

static void test_bump(void **state) {
  (void)state;
  fdc_test_block *tb = gust("bump");
  expect_fraction(tb, 220.0, 0.5);
  expect_fraction(tb, 240.0, 1.0);
  /* x = 1.5 d: halfway back down, slope -0.039270 */
  expect_fraction(tb, 260.0, 0.5);
  assert_near(tb_out(tb, 1)[4], -2.0 * 0.039269908, 1e-9);
  expect_fraction(tb, 280.0, 0.0);
  expect_fraction(tb, 900.0, 0.0);
  wind_check_grad(tb, 100.0, 253.0, 300.0, 1e-4, 1e-8);
  tb_free(tb);
}

static void test_refusals(void **state) {
  (void)state;
  char err[300];
  assert_null(tb_try_new("DiscreteGust", (const char *[]){"shape", "sine", NULL}, err,
                         sizeof err));
  assert_non_null(strstr(err, "shape 'sine' is not ramp or bump"));
  assert_null(
      tb_try_new("DiscreteGust", (const char *[]){"d", "0", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "parameter 'd' is 0; d must be positive"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ramp),
      cmocka_unit_test(test_bump),
      cmocka_unit_test(test_refusals),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
