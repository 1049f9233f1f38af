/*
 * Atmosph: ISA troposphere. Expected values: the ISA data sheet at sea level
 * and at the tropopause, and hand calculation (python3) from
 * ../shared/beaver-model.md:
 *   T = T0 + lambda H, g = g0 (Re/(Re+H))^2, ps = p0 (T/T0)^(-g/(lambda R)),
 *   rho = ps/(R T), mu = 1.458e-6 T^1.5/(T + 110.4).
 */
#include "harness.h"

enum { H = 11 };

static fdc_test_block *at_altitude(const char *const *params, double altitude) {
  fdc_test_block *tb = tb_new("Atmosph", params);
  tb_start(tb);
  tb_in(tb, 0)[0] = 35; /* V: must not matter */
  tb_in(tb, 0)[H] = altitude;
  tb_output(tb, 0.0);
  return tb;
}

static void test_ports(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("Atmosph", NULL);
  assert_int_equal(tb->b.nin, 1);
  assert_int_equal(tb->b.in_width[0], 12);
  assert_int_equal(tb->b.out_width[0], 5);
  assert_string_equal(tb->b.type->inputs[0].name, "x");
  assert_string_equal(tb->b.type->inputs[0].elements,
                      "V alpha beta p q r psi theta phi xe ye H");
  assert_string_equal(tb->b.type->outputs[0].name, "yatm");
  assert_string_equal(tb->b.type->outputs[0].elements, "rho ps T mu g");
  assert_int_equal(tb->b.direct[0], 1);
  tb_free(tb);
}

static void test_sea_level_isa(void **state) {
  (void)state;
  fdc_test_block *tb = at_altitude(NULL, 0.0);
  const double *y = tb_out(tb, 0);
  /* ISA data sheet: rho0 = 1.225 kg/m^3, mu0 = 1.7894e-5 kg/(m s) */
  assert_near(y[0], 1.225, 1e-4);
  assert_near(y[3], 1.7894e-5, 1e-9);
  /* hand: 101325 / (287.053 * 288.15) */
  assert_rel(y[0], 1.2249994633486807, 1e-14);
  assert_near(y[1], 101325.0, 1e-9);
  assert_near(y[2], 288.15, 1e-12);
  /* hand: 1.458e-6 * 288.15^1.5 / (288.15 + 110.4) */
  assert_rel(y[3], 1.7893802780775831e-05, 1e-14);
  assert_near(y[4], 9.80665, 1e-14);
  tb_free(tb);
}

static void test_1500_m(void **state) {
  (void)state;
  fdc_test_block *tb = at_altitude(NULL, 1500.0);
  const double *y = tb_out(tb, 0);
  /* hand: T = 288.15 - 0.0065*1500 = 278.4; g = 9.80665 (6371020/6372520)^2;
     ps = 101325 (278.4/288.15)^(-g/(-0.0065*287.053)); rho = ps/(287.053*278.4) */
  assert_rel(y[0], 1.0581569760031404, 1e-13);
  assert_rel(y[1], 84563.202226044028, 1e-13);
  assert_near(y[2], 278.4, 1e-12);
  assert_rel(y[3], 1.7419477098925786e-05, 1e-13);
  assert_rel(y[4], 9.8020338532507658, 1e-14);
  /* ISA table at 1500 m: rho 1.0581, p 84556 Pa (geopotential, g0): the local g
     makes ps a few pascal higher */
  assert_near(y[0], 1.0581, 2e-4);
  assert_near(y[1], 84556.0, 20.0);
  tb_free(tb);
}

static void test_tropopause_with_constant_g(void **state) {
  (void)state;
  /* A huge Earth radius makes g = g0 everywhere: the ISA formula itself.
     ISA data sheet at 11000 m: T 216.65 K, p 22632 Pa, rho 0.36392 kg/m^3. */
  fdc_test_block *tb = at_altitude((const char *[]){"Rearth", "1e30", NULL}, 11000.0);
  const double *y = tb_out(tb, 0);
  assert_near(y[2], 216.65, 1e-10);
  assert_near(y[1], 22632.06, 1.0);
  assert_near(y[0], 0.36392, 1e-4);
  assert_near(y[4], 9.80665, 1e-14);
  /* hand: 101325 (216.65/288.15)^(9.80665/(0.0065*287.053)) */
  assert_rel(y[1], 22632.055458751718, 1e-13);
  tb_free(tb);
}

/* T = 288.15 - 0.0065 H is 0 at H = 44330.77 m (hand): above it the
   formulas have no value, and the block asks for a retry. */
static void test_no_temperature_is_a_retry(void **state) {
  (void)state;
  fdc_test_block *tb = tb_new("Atmosph", NULL);
  tb_start(tb);
  tb_in(tb, 0)[11] = 44400.0; /* H */
  assert_int_equal(tb_output(tb, 0.0), FDC_BLOCK_RETRY);
  assert_non_null(strstr(tb->b.message, "K at H = 44400 m: not positive"));
  tb_in(tb, 0)[11] = 44300.0; /* T = 0.2 K: still a number */
  assert_int_equal(tb_output(tb, 0.0), FDC_BLOCK_OK);
  assert_near(tb_out(tb, 0)[2], 0.2, 1e-9);
  tb_free(tb);
}

static void test_parameters_used(void **state) {
  (void)state;
  /* closed form: H = Rearth halves the distance ratio, g = g0/4 */
  fdc_test_block *tb =
      at_altitude((const char *[]){"Rearth", "1000", "g0", "10", NULL}, 1000.0);
  assert_near(tb_out(tb, 0)[4], 2.5, 1e-14);
  tb_free(tb);
  /* closed form at H = 0 with other constants: T = T0, ps = p0, rho = p0/(R T0) */
  tb = at_altitude((const char *[]){"T0", "300", "p0", "1e5", "R", "250", "S", "0",
                                    "beta_s", "1e-6", NULL},
                   0.0);
  const double *y = tb_out(tb, 0);
  assert_near(y[2], 300.0, 1e-12);
  assert_near(y[1], 1e5, 1e-9);
  assert_rel(y[0], 1e5 / (250.0 * 300.0), 1e-15);
  /* S = 0: mu = beta_s T^0.5 */
  assert_rel(y[3], 1e-6 * sqrt(300.0), 1e-15);
  tb_free(tb);
  /* closed form: T = 400 K, beta_s = 1, S = 100: mu = 400^1.5 / 500 = 8000 / 500 = 16
     (T^1.5 exact in floating point, so the block's T sqrt(T) must give it exactly) */
  tb = at_altitude((const char *[]){"T0", "400", "beta_s", "1", "S", "100", NULL}, 0.0);
  assert_near(tb_out(tb, 0)[3], 16.0, 0.0);
  tb_free(tb);
}

static void test_bad_parameters(void **state) {
  (void)state;
  char err[300];
  assert_null(
      tb_try_new("Atmosph", (const char *[]){"lambda", "0", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "lambda"));
  assert_null(tb_try_new("Atmosph", (const char *[]){"T0", "-5", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "T0"));
  assert_non_null(strstr(err, "positive"));
  assert_null(
      tb_try_new("Atmosph", (const char *[]){"Rearth", "1 2", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "Rearth"));
  assert_non_null(strstr(err, "scalar"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_ports),
      cmocka_unit_test(test_sea_level_isa),
      cmocka_unit_test(test_1500_m),
      cmocka_unit_test(test_tropopause_with_constant_g),
      cmocka_unit_test(test_parameters_used),
      cmocka_unit_test(test_no_temperature_is_a_retry),
      cmocka_unit_test(test_bad_parameters),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
