/* MIL8785C: the standard's formulas and its Figure 7, evaluated by hand. */
#include "harness.h"

#define FT 0.3048 /* m */

static fdc_test_block *at(const char *level, const char *W20, double h_m) {
  fdc_test_block *tb =
      tb_new("MIL8785C", (const char *[]){"level", level, "W20", W20, NULL});
  tb_start(tb);
  tb_in(tb, 0)[0] = h_m;
  tb_output(tb, 0.0);
  return tb;
}

static void expect3(const double *y, double a, double b, double c, double tol) {
  assert_near(y[0], a, tol);
  assert_near(y[1], b, tol);
  assert_near(y[2], c, tol);
}

static void test_ports(void **state) {
  (void)state;
  fdc_test_block *tb = at("moderate", "0", 100.0);
  tb_assert_input(tb, 0, "h", 1, NULL);
  tb_assert_output(tb, 0, "sigma", 3, "sigma_u sigma_v sigma_w");
  tb_assert_output(tb, 1, "L", 3, "L_u L_v L_w");
  tb_free(tb);
}

/* h = 500 ft = 152.4 m, moderate: W20 = 30 kt = 15.4333 m/s, sigma_w =
   1.54333 m/s; d = 0.177 + 0.000823*500 = 0.5885, d^0.4 = 0.808907,
   sigma_u = 1.907924 m/s; d^1.2 = 0.529293, L_u = 944.657 ft = 287.9315 m,
   L_w = 500 ft. */
static void test_low_altitude(void **state) {
  (void)state;
  fdc_test_block *tb = at("moderate", "0", 152.4);
  expect3(tb_out(tb, 0), 1.907924, 1.907924, 1.543333, 2e-6);
  expect3(tb_out(tb, 1), 287.9315, 287.9315, 152.4, 1e-4);
  tb_free(tb);
  /* W20 given: 10 m/s makes sigma_w 1 m/s, sigma_u 1/0.808907 = 1.236236 */
  tb = at("severe", "10", 152.4);
  expect3(tb_out(tb, 0), 1.236236, 1.236236, 1.0, 2e-6);
  tb_free(tb);
  /* the ground is taken as 10 ft: L_w = 3.048 m */
  tb = at("light", "0", 0.0);
  assert_near(tb_out(tb, 1)[2], 3.048, 1e-12);
  tb_free(tb);
}

/* Figure 7 between its points: 5000 ft moderate lies a third of the way
   from 3750 ft (10.6 ft/s) to 7500 ft (10.1): 10.4333 ft/s = 3.18008 m/s;
   20000 ft severe halfway from 15000 (22.1) to 25000 (20.0): 21.05 ft/s =
   6.41604 m/s; 50000 ft light: 0; above 80000 ft severe: 5.1 ft/s =
   1.55448 m/s. L = 1750 ft = 533.4 m throughout. */
static void test_high_altitude(void **state) {
  (void)state;
  fdc_test_block *tb = at("moderate", "0", 5000 * FT);
  expect3(tb_out(tb, 0), 3.18008, 3.18008, 3.18008, 1e-9);
  expect3(tb_out(tb, 1), 533.4, 533.4, 533.4, 1e-9);
  tb_free(tb);
  tb = at("severe", "0", 20000 * FT);
  expect3(tb_out(tb, 0), 6.41604, 6.41604, 6.41604, 1e-9);
  tb_free(tb);
  tb = at("light", "0", 50000 * FT);
  expect3(tb_out(tb, 0), 0.0, 0.0, 0.0, 0.0);
  tb_free(tb);
  tb = at("severe", "0", 90000 * FT);
  expect3(tb_out(tb, 0), 1.55448, 1.55448, 1.55448, 1e-9);
  tb_free(tb);
}

/* 1500 ft moderate, halfway through the blend: at 1000 ft d = 1, so
   L = 1000 ft and sigma_u = sigma_w = 3 kt = 5.063430 ft/s; at 2000 ft
   L = 1750 ft and sigma = 9.6 + (250/2000)(10.6 - 9.6) = 9.725 ft/s.
   Halfway: L = 1375 ft = 419.1 m, sigma = 7.394215 ft/s = 2.253757 m/s. */
static void test_blend(void **state) {
  (void)state;
  fdc_test_block *tb = at("moderate", "0", 1500 * FT);
  expect3(tb_out(tb, 0), 2.253757, 2.253757, 2.253757, 1e-6);
  expect3(tb_out(tb, 1), 419.1, 419.1, 419.1, 1e-9);
  tb_free(tb);
  /* continuous at both ends of the blend */
  tb = at("moderate", "0", 1000 * FT);
  expect3(tb_out(tb, 1), 304.8, 304.8, 304.8, 1e-9);
  tb_free(tb);
  tb = at("moderate", "0", 2000 * FT);
  expect3(tb_out(tb, 0), 9.725 * FT, 9.725 * FT, 9.725 * FT, 1e-9);
  tb_free(tb);
}

static void test_refusals(void **state) {
  (void)state;
  char err[300];
  assert_null(
      tb_try_new("MIL8785C", (const char *[]){"level", "strong", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "level 'strong' is not light, moderate or severe"));
  assert_null(
      tb_try_new("MIL8785C", (const char *[]){"W20", "-1", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "parameter 'W20' is -1; W20 must not be negative"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ports),         cmocka_unit_test(test_low_altitude),
      cmocka_unit_test(test_high_altitude), cmocka_unit_test(test_blend),
      cmocka_unit_test(test_refusals),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
