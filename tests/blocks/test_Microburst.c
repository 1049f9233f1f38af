/* Microburst: Oseguera and Bowles's downburst, by hand at two points, and
   its derivatives against differences and mass continuity. */
#include "wind_support.h"

/* The defaults: R = 1000 m, zstar = 600 m, eps = 30 m, lambda = 0.02 1/s;
   centre moved to (500, -200). */
static fdc_test_block *burst(void) {
  fdc_test_block *tb = tb_new("Microburst", (const char *[]){"centre", "500 -200", NULL});
  tb_start(tb);
  return tb;
}

/* Centre, H = 300 m: no outflow; downflow lambda (eps (e^-10 - 1) - zstar
   (e^-0.5 - 1)) = 0.02 (30 (4.54e-5 - 1) - 600 (0.606531 - 1)) = 4.121659. */
static void test_centre(void **state) {
  (void)state;
  fdc_test_block *tb = burst();
  wind_state(tb, 500.0, -200.0, 300.0);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 0.0, 1e-15);
  assert_near(tb_out(tb, 0)[1], 0.0, 1e-15);
  assert_near(tb_out(tb, 0)[2], 4.121659, 1e-6);
  /* at the centre dwx/dxe = dwy/dye = (lambda/2)(e^-0.5 - e^-10) */
  assert_near(tb_out(tb, 1)[0], 0.01 * (exp(-0.5) - exp(-10.0)), 1e-12);
  assert_near(tb_out(tb, 1)[4], 0.01 * (exp(-0.5) - exp(-10.0)), 1e-12);
  tb_free(tb);
}

/* r = R North of the centre at Hm = zstar eps ln(zstar/eps)/(zstar - eps) =
   94.602072 m, where f = e^{-Hm/600} - e^{-Hm/30} = 0.811425: outflow
   (lambda R/2)(1 - e^-1) f = 10 * 0.632121 * 0.811425 = 5.129184 m/s
   northward; downflow 0.02 (30 (e^{-Hm/30} - 1) - 600 (e^{-Hm/600} - 1))
   e^-1. */
static void test_outflow(void **state) {
  (void)state;
  fdc_test_block *tb = burst();
  double Hm = 94.60207179644182;
  wind_state(tb, 1500.0, -200.0, Hm);
  tb_output(tb, 0.0);
  assert_near(tb_out(tb, 0)[0], 5.129184, 1e-6);
  assert_near(tb_out(tb, 0)[1], 0.0, 1e-15);
  double wd = 0.02 * (30.0 * expm1(-Hm / 30.0) - 600.0 * expm1(-Hm / 600.0)) * exp(-1.0);
  assert_near(tb_out(tb, 0)[2], wd, 1e-12);
  /* the outflow is strongest at this height: dwx/dH = 0 */
  assert_near(tb_out(tb, 1)[6], 0.0, 1e-12);
  tb_free(tb);
}

/* dwx/dxe + dwy/dye + dwz/dz = 0 with z = -H (incompressible), and the
   derivatives agree with central differences, near and far from the
   centre (and at a point where the series for small r is used). */
static void test_derivatives(void **state) {
  (void)state;
  fdc_test_block *tb = burst();
  static const double at[][3] = {{500.0, -200.0, 50.0},
                                 {500.05, -199.97, 80.0},
                                 {900.0, 400.0, 20.0},
                                 {-700.0, -1500.0, 400.0},
                                 {2500.0, -200.0, 5.0}};
  for (size_t k = 0; k < sizeof at / sizeof at[0]; k++) {
    wind_state(tb, at[k][0], at[k][1], at[k][2]);
    tb_output(tb, 0.0);
    const double *g = tb_out(tb, 1);
    double scale = fabs(g[0]) + fabs(g[4]) + fabs(g[8]);
    assert_near(g[0] + g[4] - g[8], 0.0, 1e-12 * scale);
    wind_check_grad(tb, at[k][0], at[k][1], at[k][2], 1e-3, 1e-9);
  }
  tb_free(tb);
}

static void test_refusals(void **state) {
  (void)state;
  char err[300];
  assert_null(
      tb_try_new("Microburst", (const char *[]){"zstar", "20", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "parameter 'zstar' is 20; zstar must be greater than 30"));
  assert_null(
      tb_try_new("Microburst", (const char *[]){"R", "0", NULL}, err, sizeof err));
  assert_non_null(strstr(err, "parameter 'R' is 0; R must be positive"));
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_centre),
      cmocka_unit_test(test_outflow),
      cmocka_unit_test(test_derivatives),
      cmocka_unit_test(test_refusals),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
